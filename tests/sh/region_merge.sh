#!/bin/sh
# A picture rendered in 4 and in 7 pieces (--region=I/N, and POV-Ray's +SR
# +ER +SC +EC) merges with strahl merge into the byte-identical whole: PNG,
# 16-bit PNG with alpha, OpenEXR; anti-aliasing methods 1 and 2.  Outside its
# region a piece is black, as POV-Ray writes a partial render.
set -u
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
cat > "$T/s.pov" <<'SC'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -4> look_at 0 }
light_source { <2, 4, -3> color rgb 1 }
plane { y, -1 pigment { checker rgb 1 rgb <0.2, 0.3, 0.5> } }
sphere { 0, 1 pigment { rgbf <1, 0.6, 0.3, 0.5> } finish { reflection 0.3 } interior { ior 1.3 } }
SC
cd "$T" || exit 1
split() { # split NAME N EXT OPTIONS...
	name=$1 n=$2 ext=$3; shift 3
	"$STRAHL" render --quiet -W 75 -H 53 "$@" -o "$name-whole.$ext" s.pov || { echo "FAIL: $name: whole render"; fails=$((fails + 1)); return; }
	i=1 pieces=""
	while [ "$i" -le "$n" ]; do
		"$STRAHL" render --quiet -W 75 -H 53 "$@" --region="$i/$n" -o "$name-$i.$ext" s.pov || { echo "FAIL: $name: piece $i"; fails=$((fails + 1)); return; }
		pieces="$pieces $name-$i.$ext"; i=$((i + 1))
	done
	# shellcheck disable=SC2086
	"$STRAHL" merge -o "$name-merged.$ext" $pieces || { echo "FAIL: $name: merge"; fails=$((fails + 1)); return; }
	cmp -s "$name-whole.$ext" "$name-merged.$ext" || { echo "FAIL: $name: $n pieces do not merge to the whole"; fails=$((fails + 1)); }
}
split png4 4 png +A0.1 +R3
split png7 7 png +A0.1 +AM2 +R2
split alpha7 7 png --bits=16 +UA +A0.3
split exr4 4 exr +A0.3
split exr7 7 exr --exr-float
# a piece is the whole size, black outside its rows
"$STRAHL" compare --quiet --min-psnr 99 png4-whole.png png4-2.png && { echo "FAIL: a piece equals the whole"; fails=$((fails + 1)); }
# POV-Ray's bounds: columns in 4 rectangles, fractions and pixels mixed
"$STRAHL" render --quiet -W 75 -H 53 +SC1 +EC0.5 +SR1 +ER26 -o q1.png s.pov &&
"$STRAHL" render --quiet -W 75 -H 53 +SC0.5 +EC75 +SR1 +ER26 -o q2.png s.pov &&
"$STRAHL" render --quiet -W 75 -H 53 +SC1 +EC37 +SR27 +ER1.0 -o q3.png s.pov &&
"$STRAHL" render --quiet -W 75 -H 53 +SC38 +SR0.5 -o q4.png s.pov &&
"$STRAHL" render --quiet -W 75 -H 53 -o qw.png s.pov &&
"$STRAHL" merge -o qm.png q1.png q2.png q3.png q4.png || { echo "FAIL: POV-Ray bounds"; fails=$((fails + 1)); }
cmp -s qw.png qm.png || { echo "FAIL: +SC +EC +SR +ER pieces do not merge to the whole"; fails=$((fails + 1)); }
# bad bounds are errors naming the region
"$STRAHL" render --quiet -W 75 -H 53 +SC50 +EC20 -o bad.png s.pov 2>err.txt; rc=$?
[ "$rc" = 2 ] && grep -q 'region' err.txt || { echo "FAIL: an empty region: exit $rc"; fails=$((fails + 1)); }
"$STRAHL" render --quiet -W 75 -H 53 --region=8/7 -o bad.png s.pov 2>err.txt; rc=$?
[ "$rc" = 2 ] && grep -q -- '--region=8/7' err.txt || { echo "FAIL: --region=8/7: exit $rc"; cat err.txt; fails=$((fails + 1)); }
[ -f bad.png ] && { echo "FAIL: a refused region wrote a file"; fails=$((fails + 1)); }
# overlapping pieces that disagree are refused
"$STRAHL" merge -o x.png png4-2.png png7-3.png 2>err.txt; rc=$?
[ "$rc" = 1 ] || { echo "FAIL: merging disagreeing pieces: exit $rc"; fails=$((fails + 1)); }
[ "$fails" -eq 0 ] && echo "region merge: ok"
[ "$fails" -eq 0 ]
