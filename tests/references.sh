#!/bin/sh
# references.sh - render every feature scene with POV-Ray 3.7 (the reference).
#   sh tests/references.sh BUILD_DIR
#
# For each SCENES_DIR/NAME.scene this writes REF_DIR/NAME.png, rendered with
#   povray +I.. +O.. -D -GA +FN8 -UA +WT2 +L<include dir> <the scene's switches>
# and with POVINI pointing at tools/conformance/povray.ini, so neither
# Debian's /etc/povray/3.7/povray.ini nor a user's or the current folder's
# povray.ini can change a reference.  The scene's first line gives its
# switches: "// strahl: +W320 +H240 +A0.3 min-psnr=40" (words with '=' are
# harness keys and are not passed on).
#
# Cached: REF_DIR/NAME.stamp holds a checksum of the scene file, this
# script, the INI and the POV-Ray version; a reference is rendered again only
# when that changes.  A POV-Ray failure is recorded as REF_DIR/NAME.fail
# (the command and POV-Ray's full messages) and no NAME.png is left, so the
# conformance run reports the scene as failed.
#
# Knobs (environment): SCENES_DIR (tests/scenes), REF_DIR (BUILD/references),
# POVRAY (povray), POV_INCLUDE (/usr/share/povray-3.7/include),
# POV_THREADS (2).  Exit status: 0 when every scene has a reference,
# 1 when any failed (each failure is also printed).
set -u
B=${1:-build}
ROOT=$(pwd)
SCENES_DIR=${SCENES_DIR:-$ROOT/tests/scenes}
REF_DIR=${REF_DIR:-$ROOT/$B/references}
POVRAY=${POVRAY:-povray}
POV_INCLUDE=${POV_INCLUDE:-/usr/share/povray-3.7/include}
POV_THREADS=${POV_THREADS:-2}
INI="$ROOT/tools/conformance/povray.ini"
SELF="$ROOT/tests/references.sh"
OPTS_AWK="$ROOT/tools/conformance/options.awk"

case $SCENES_DIR in /*) ;; *) SCENES_DIR="$ROOT/$SCENES_DIR" ;; esac
case $REF_DIR in /*) ;; *) REF_DIR="$ROOT/$REF_DIR" ;; esac
mkdir -p "$REF_DIR" || exit 2
. "$ROOT/tools/conformance/lock.sh"
LOCK="$REF_DIR/.references.lock"
lock_take "$LOCK" || exit 2
trap 'lock_drop "$LOCK"' EXIT
trap 'exit 2' INT TERM

if ! command -v "$POVRAY" >/dev/null 2>&1; then
	echo "references: '$POVRAY' not found: cannot render references" >&2
	for s in "$SCENES_DIR"/*.scene; do
		[ -f "$s" ] || continue
		n=$(basename "$s" .scene)
		echo "povray ($POVRAY) is not installed" > "$REF_DIR/$n.fail"
		rm -f "$REF_DIR/$n.png" "$REF_DIR/$n.stamp"
	done
	exit 1
fi

# Everything a reference depends on besides the scene itself.
povver=$("$POVRAY" --version 2>&1 | grep -m 1 '^POV-Ray')
common=$( { cat "$SELF" "$INI" "$OPTS_AWK"; echo "$povver $POV_INCLUDE"; } | cksum)

nfail=0
nrendered=0
ncached=0
for s in "$SCENES_DIR"/*.scene; do
	[ -f "$s" ] || continue
	n=$(basename "$s" .scene)
	png="$REF_DIR/$n.png"
	stamp="$REF_DIR/$n.stamp"
	fail="$REF_DIR/$n.fail"
	want=$( { cat "$s"; echo "$common"; } | cksum)
	switches=$(awk -v want=switches -f "$OPTS_AWK" "$s")
	size=$(printf '%s\n' "$switches" | awk '{ for (i = 1; i <= NF; i++) {
		if ($i ~ /^[+-][Ww][0-9]+$/) w = substr($i, 3); if ($i ~ /^[+-][Hh][0-9]+$/) h = substr($i, 3) }
		print w "x" h }')
	if [ -f "$png" ] && [ -f "$stamp" ] && [ ! -f "$fail" ] && [ "$(cat "$stamp")" = "$want" ] &&
		[ "$(identify -format '%wx%h' "$png" 2>/dev/null)" = "$size" ]; then
		ncached=$((ncached + 1))
		continue
	fi
	rm -f "$png" "$stamp" "$fail"
	sdir=$(dirname "$s")
	tmp="$REF_DIR/.$n.tmp.png"
	rm -f "$tmp"
	# shellcheck disable=SC2086 # the switches are words
	(cd "$sdir" && POVINI="$INI" "$POVRAY" "+I$s" "+O$tmp" -D -GA +FN8 -UA \
		"+WT$POV_THREADS" "+L$POV_INCLUDE" "+L$sdir" $switches) >/dev/null 2>&1
	rc=$?
	# A one-colour picture (all black, all white, only background) shows no
	# feature, and comparing with it would prove nothing: that is a failure.
	if [ "$rc" -eq 0 ] && [ -s "$tmp" ] &&
		awk -v s="$(identify -format '%[fx:standard_deviation]' "$tmp" 2>/dev/null)" \
			'BEGIN { exit !(s != "" && s + 0 < 0.004) }'; then
		{
			echo "povray +I$s ... $switches: the picture is a single colour (standard deviation"
			echo "$(identify -format '%[fx:standard_deviation]' "$tmp"), mean $(identify -format '%[fx:mean]' "$tmp")): the scene shows nothing"
		} > "$fail"
		rm -f "$tmp"
		echo "references: $n: POV-Ray's picture is a single colour (see $fail)" >&2
		nfail=$((nfail + 1))
		continue
	fi
	if [ "$rc" -eq 0 ] && [ -s "$tmp" ]; then
		mv "$tmp" "$png" && echo "$want" > "$stamp"
		nrendered=$((nrendered + 1))
	else
		# Run again with POV-Ray's messages on, to record why.
		rm -f "$tmp"
		# shellcheck disable=SC2086
		(cd "$sdir" && POVINI="$INI" "$POVRAY" "+I$s" "+O$tmp" -D +FN8 -UA \
			"+WT$POV_THREADS" "+L$POV_INCLUDE" "+L$sdir" $switches) > "$fail.log" 2>&1
		{
			echo "povray +I$s ... $switches: exit $rc, no picture"
			# the messages after POV-Ray's banner, or the end if it never got there
			if grep -q '^==== \[Parsing' "$fail.log"; then
				sed -n '/^==== \[Parsing/,$p' "$fail.log"
			else
				tail -n 20 "$fail.log"
			fi | grep -v -e '^Rendered [0-9]' | tail -n 40
		} > "$fail"
		rm -f "$fail.log"
		rm -f "$tmp"
		echo "references: POV-Ray failed on $n (see $fail)" >&2
		nfail=$((nfail + 1))
	fi
done
echo "references: $nrendered rendered, $ncached cached, $nfail failed ($REF_DIR)"
[ "$nfail" -eq 0 ]
