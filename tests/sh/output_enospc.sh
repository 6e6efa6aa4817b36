#!/bin/sh
# output_enospc.sh - a picture written onto a full disk: strahl says so
# ("No space left on device"), exits 3, keeps the old file and leaves no
# temporary file.  The full disk is a 16 KiB tmpfs mounted in a private
# mount namespace (needs root and unshare); elsewhere it only checks
# /dev/full.  The picture is written by `strahl compare --diff`, which goes
# through the same img_write as `strahl render -o`.
. "$(dirname "$0")/lib/prelude.sh"
[ -x "$STRAHL" ] || { echo "no strahl binary at $STRAHL" >&2; exit 1; }
cd "$T" || exit 1
convert -size 256x192 xc:gray50 -seed 5 +noise Random a.png &&
	convert -size 256x192 xc:gray50 -seed 6 +noise Random b.png || exit 1

out=$("$STRAHL" compare --quiet --diff /dev/full a.png b.png 2>&1); rc=$?
if [ "$rc" != 3 ] || ! printf '%s' "$out" | grep -qF "cannot write '/dev/full': No space left on device"; then
	fail "/dev/full: exit $rc: $out"
else echo "ok   /dev/full: $out"; fi
[ -c /dev/full ] || fail "/dev/full is no longer a device"

if [ "$(id -u)" = 0 ] && command -v unshare >/dev/null 2>&1 &&
	unshare -m sh -c "mount -t tmpfs -o size=16k tmpfs '$T' 2>/dev/null" 2>/dev/null; then
	mkdir -p full
	unshare -m sh -c '
		mount -t tmpfs -o size=16k tmpfs full || exit 9
		echo precious > full/d.png
		out=$("$0" compare --quiet --diff full/d.png a.png b.png 2>&1); rc=$?
		echo "exit $rc: $out"
		[ "$rc" = 3 ] || exit 1
		printf "%s" "$out" | grep -qF "cannot write '\''full/d.png'\'': No space left on device" || exit 2
		[ "$(cat full/d.png)" = precious ] || exit 4
		[ -z "$(ls -A full | grep -v "^d.png$")" ] || { ls -la full; exit 5; }
		exit 0' "$STRAHL"
	rc=$?
	if [ "$rc" = 0 ]; then echo "ok   full tmpfs"; else fail "full tmpfs (check $rc)"; fi
else
	echo "skip full tmpfs: needs root and mount namespaces"
fi
[ $fails -eq 0 ]
