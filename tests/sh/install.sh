#!/bin/sh
# make install / uninstall with DESTDIR and PREFIX; man pages format cleanly.
set -eu
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cd "$ROOT"
make -s B="$B" install PREFIX=/usr DESTDIR="$T" >/dev/null
for f in bin/strahl share/man/man1/strahl.1 share/man/man5/strahl-scene.5 share/strahl/strahl.mk; do
	[ -f "$T/usr/$f" ] || { echo "not installed: $f"; exit 1; }
done
"$T/usr/bin/strahl" --version | grep -q '^strahl ' || { echo "installed binary does not run"; exit 1; }
if [ -x "$B/strahl-mpi" ]; then
	[ -f "$T/usr/bin/strahl-mpi" ] && [ -f "$T/usr/share/man/man1/strahl-mpi.1" ] ||
		{ echo "strahl-mpi or its man page not installed"; exit 1; }
fi
for m in man/*.1 man/*.5; do
	w=$(LC_ALL=C.UTF-8 MANROFFSEQ='' MANWIDTH=80 man --warnings -l "$m" 2>&1 >/dev/null)
	[ -z "$w" ] || { echo "man warnings for $m:"; echo "$w"; exit 1; }
done
make -s B="$B" uninstall PREFIX=/usr DESTDIR="$T" >/dev/null
left=$(find "$T" -type f | head -n 5)
[ -z "$left" ] || { echo "left after uninstall: $left"; exit 1; }
echo "install: ok"
