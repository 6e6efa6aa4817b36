#!/bin/sh
# Radiosity is deterministic (radiosity.h): the same float picture with 1, 2,
# 3 and 5 threads and with the block sizes the render uses; a picture
# rendered in 3 pieces (--region) merges into the byte-identical whole (the
# pretrace covers the whole picture); radiosity changes the picture (an
# emission-lit box is not black); quality 8 (+Q8) turns it off, as in
# POV-Ray; ambient counts again under radiosity in a #version 3.6 scene.
set -u
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
cat > "$T/r.pov" <<'SC'
#version 3.7;
global_settings { assumed_gamma 1 radiosity { count 40 error_bound 0.8 recursion_limit 2 } }
camera { location <0, 1.4, -3> look_at <0, 1, 0> }
box { <-1.5, 0, -3.5>, <1.5, 3, 1.5> inverse pigment { rgb 0.8 } finish { ambient 1 } }
box { <-0.5, 2.5, -0.5>, <0.5, 2.6, 0.5> pigment { rgb 1 } finish { emission 4 } }
sphere { <0.3, 0.5, 0>, 0.5 pigment { rgb <1, 0.3, 0.2> } }
SC
cd "$T" || exit 1
r() { "$STRAHL" render --quiet -W 48 -H 36 "$@" r.pov 2>/dev/null; }
r --threads 1 --exr-float -o t1.exr || fail "1 thread"
for t in 2 3 5; do
	r --threads $t --exr-float -o t$t.exr || fail "$t threads"
	cmp -s t1.exr t$t.exr || fail "$t threads differ from 1"
done
i=1 pieces=""
while [ "$i" -le 3 ]; do
	r --threads 2 --exr-float --region="$i/3" -o p$i.exr || fail "piece $i"
	pieces="$pieces p$i.exr"; i=$((i + 1))
done
# shellcheck disable=SC2086
"$STRAHL" merge -o merged.exr $pieces && cmp -s merged.exr t1.exr || fail "3 pieces do not merge into the whole"
r -o lit.png || fail "png"
# without radiosity the walls show their ambient 1 and the panel lights
# nothing: another picture
sed 's/radiosity {[^}]*}//' r.pov > n.pov
"$STRAHL" render --quiet -W 48 -H 36 -o dark.png n.pov 2>/dev/null || fail "no radiosity"
"$STRAHL" compare --quiet --min-psnr 25 lit.png dark.png && fail "radiosity changed nothing"
r +Q8 -o q8.png || fail "+Q8"
"$STRAHL" compare --quiet --min-psnr 99 q8.png dark.png || fail "+Q8 did not turn radiosity off"
# 3.6: ambient 1 on the walls adds under radiosity, so the picture is brighter
sed 's/#version 3.7;/#version 3.6;/' r.pov > v36.pov
"$STRAHL" render --quiet -W 48 -H 36 -o v36.png v36.pov 2>/dev/null || fail "3.6"
"$STRAHL" compare --quiet --min-psnr 25 v36.png lit.png && fail "ambient in a 3.6 scene changed nothing"
[ "$fails" -eq 0 ] && echo "radiosity: ok"
[ "$fails" -eq 0 ]
