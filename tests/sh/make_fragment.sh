#!/bin/sh
# A user's three-line Makefile that includes share/strahl.mk re-renders a
# scene when a file it #includes changes, and not otherwise; the fragment
# never takes the default goal (after the first build, its .d files define
# targets), renders .pov scenes and other extensions, and an animation's
# frames as separate targets.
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

# the default goal stays the user's: all: a.png b.png, touch b.scene, make
U=$T/user
mkdir -p "$U"
cat > "$U/Makefile" <<MK
include $ROOT/share/strahl.mk
all: a.png b.png c.exr
.PHONY: all
MK
for n in a b; do sed 's/#include "part.inc"/#declare R = 0.5;/' "$T/scene.scene" > "$U/$n.scene"; done
sed 's/#include "part.inc"/#declare R = 0.7;/' "$T/scene.scene" > "$U/c.pov"
touch -d '-30 seconds' "$U"/*.scene "$U"/c.pov "$U/Makefile"
mu() { make -s -C "$U" STRAHL="$STRAHL" STRAHL_FLAGS="-W 16 -H 12 --quiet" "$@"; }
mu
for f in a.png b.png c.exr a.png.d; do [ -f "$U/$f" ] || { echo "first make did not make $f"; exit 1; }; done
touch -d '-20 seconds' "$U"/a.png "$U"/b.png "$U"/c.exr "$U"/*.d
touch "$U/b.scene"
out=$(make -C "$U" STRAHL="$STRAHL" STRAHL_FLAGS="-W 16 -H 12 --quiet" 2>&1)
printf '%s\n' "$out" | grep -q -- '-o b.png b.scene' || { echo "make after touch b.scene did not rebuild b.png:"; printf '%s\n' "$out"; exit 1; }
printf '%s\n' "$out" | grep -q -- '-o a.png' && { echo "make rebuilt a.png too"; exit 1; }
mu -q || { echo "not up to date after the rebuild"; exit 1; }

# an animation's frames, one target each, side by side with -j
A=$T/anim
mkdir -p "$A"
cat > "$A/Makefile" <<MK
include $ROOT/share/strahl.mk
\$(eval \$(call strahl_animation,spin,12,spin.pov))
all: \$(spin_FRAMES)
.PHONY: all
MK
cat > "$A/spin.pov" <<'SC'
camera { location <0, 0, -3> look_at 0 }
light_source { <2, 4, -3> color rgb 1 }
sphere { <clock, 0, 0>, 0.5 pigment { rgb <1, 0.5, 0.2> } }
SC
make -s -j3 -C "$A" STRAHL="$STRAHL" STRAHL_FLAGS="-W 8 -H 6 --quiet" || { echo "animation make failed"; exit 1; }
n=$(ls "$A" | grep -c '^spin[0-9][0-9]\.png$')
[ "$n" = 12 ] || { echo "animation: $n frames, want 12"; ls "$A"; exit 1; }
cmp -s "$A/spin01.png" "$A/spin12.png" && { echo "frames 1 and 12 are the same picture (clock not set)"; exit 1; }
echo "make fragment: ok"
