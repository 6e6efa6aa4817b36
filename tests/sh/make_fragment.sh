#!/bin/sh
# A user's three-line Makefile that includes share/strahl.mk re-renders a
# scene when a file it #includes changes, and not otherwise.
set -eu
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cat > "$T/Makefile" <<MK
include $ROOT/share/strahl.mk
all: scene.png
.PHONY: all
MK
cat > "$T/part.inc" <<'SC'
#declare R = 0.5;
SC
cat > "$T/scene.scene" <<'SC'
#include "part.inc"
camera { location <0, 0, -3> look_at 0 }
light_source { <2, 4, -3> color rgb 1 }
sphere { 0, R pigment { rgb <1, 0.5, 0.2> } }
SC
echo unrelated > "$T/other.inc"
# all sources a little in the past, so later changes are clearly newer
touch -d '-30 seconds' "$T/part.inc" "$T/scene.scene" "$T/other.inc" "$T/Makefile"
m() { make -s -C "$T" STRAHL="$STRAHL" STRAHL_FLAGS="-W 32 -H 24 --quiet" "$@"; }
m
[ -f "$T/scene.png" ] || { echo "scene.png was not made"; exit 1; }
[ -f "$T/scene.png.d" ] || { echo "scene.png.d was not written"; exit 1; }
grep -q 'part.inc' "$T/scene.png.d" || { echo "dependency file lacks part.inc"; cat "$T/scene.png.d"; exit 1; }
# up to date now (the picture dated after its sources, before "now")
touch -d '-20 seconds' "$T/scene.png" "$T/scene.png.d"
m -q || { echo "make wants to re-render with nothing changed"; exit 1; }
# an unrelated file changes: still up to date
touch "$T/other.inc"
m -q || { echo "an unrelated file triggered a re-render"; exit 1; }
# the included file changes: out of date, and make re-renders it
touch "$T/part.inc"
if m -q; then echo "changing part.inc did not make scene.png out of date"; exit 1; fi
m
m -q || { echo "still out of date after re-rendering"; exit 1; }
echo "make fragment: ok"
