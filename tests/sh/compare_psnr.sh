#!/bin/sh
# compare_psnr.sh - strahl compare's PSNR agrees with ImageMagick's
# `compare -metric PSNR A B null:` to 0.01 dB on a range of image pairs:
# noise, shifted gradients, 8 and 16 bit, grey, alpha, identical.
set -u
STRAHL=${STRAHL:-build/strahl}
command -v compare >/dev/null 2>&1 || { echo "ImageMagick compare not found" >&2; exit 1; }
[ -x "$STRAHL" ] || { echo "no strahl binary at $STRAHL" >&2; exit 1; }
T=$(mktemp -d /tmp/strahl-psnr-XXXXXX) || exit 1
trap 'rm -rf "$T"' EXIT
cd "$T" || exit 1

mk() { convert "$@" 2>/dev/null || { echo "convert failed: $*" >&2; exit 1; }; }
mk -size 64x48 gradient:red-blue -type TrueColor -depth 8 g8.png
mk g8.png -roll +2+1 g8s.png
mk g8.png -depth 16 g16.png
mk -size 64x48 gradient:red-blue -type TrueColor -depth 16 g16f.png
mk -size 64x48 xc:gray40 -type TrueColor -seed 1 +noise Gaussian -depth 8 n8.png
mk -size 64x48 xc:gray40 -type TrueColor -seed 2 +noise Gaussian -depth 16 n16.png
mk -seed 3 -size 64x48 plasma:fractal -depth 8 p1.png
mk -seed 4 -size 64x48 plasma:fractal -depth 8 p2.png
mk p1.png -blur 0x1 p1b.png
mk p1.png -alpha set -channel A -fx 'i/w' +channel pa.png
mk p2.png -alpha set -channel A -fx 'j/h' +channel -depth 16 pb16.png
mk -size 64x48 gradient:white-black -depth 8 grey8.png
mk -size 64x48 gradient:white-black -depth 16 -roll +1+0 grey16.png
mk p1.png -fill white -draw 'point 10,10' p1dot.png

fail=0
check() {
	want=$(compare -metric PSNR "$1" "$2" null: 2>&1)
	got=$("$STRAHL" compare --json "$1" "$2" | sed -n 's/.*"psnr": \("inf"\|[-0-9.e+]*\),.*/\1/p' | tr -d '"')
	if awk -v a="$want" -v b="$got" 'BEGIN {
		if (a == "inf" || b == "inf") exit !(a == b);
		d = a - b; if (d < 0) d = -d; exit !(d <= 0.01) }'; then
		echo "ok   $1 $2: ImageMagick $want, strahl $got"
	else
		echo "FAIL $1 $2: ImageMagick $want, strahl $got"
		fail=1
	fi
}
check g8.png g8s.png
check g8.png g16.png
check g16f.png g8s.png
check n8.png n16.png
check n8.png g8.png
check p1.png p2.png
check p1.png p1b.png
check p1.png p1dot.png
check p1.png p1.png
check pa.png p2.png
check p2.png pa.png
check pa.png pb16.png
check grey8.png grey16.png
check grey8.png g8.png
# POV-Ray's own output: 8-bit sRGB, 16-bit linear (gAMA 1), with alpha
if command -v povray >/dev/null 2>&1; then
	cat > s.pov <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0,1,-4> look_at 0 }
light_source { <3,4,-5>, 1 }
sphere { 0, 1 pigment { checker rgb <1,0.3,0.2> rgb 0.9 scale 0.5 } }
plane { y, -1 pigment { rgb 0.6 } }
POV
	sed 's/<3,4,-5>/<3.2,4,-5>/' s.pov > t.pov
	pov() { i=$1; o=$2; shift 2; povray "+I$i" "+O$o" +W48 +H36 -D -GA "$@" >/dev/null 2>&1; }
	pov s.pov s8.png && pov t.pov t8.png && pov s.pov s16.png +FN16 File_Gamma=1.0 &&
		pov t.pov t16.png +FN16 File_Gamma=1.0 && pov s.pov sa.png +UA || { echo "povray failed" >&2; exit 1; }
	check s8.png t8.png
	check s16.png t16.png
	check s8.png s16.png
	check sa.png t8.png
fi
exit $fail
