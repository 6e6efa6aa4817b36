#!/bin/sh
# Subsurface light transport (render/subsurface.h): the same float picture
# with 1, 2 and 3 threads and in 3 pieces (--region); it changes the
# picture; quality 8 (+Q8) turns it off, as in POV-Ray (the finish keeps its
# diffuse term); a finish with subsurface but no global_settings subsurface
# is a plain finish; the refusals by name, at their place, with no picture
# written.
set -u
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
cat > "$T/s.pov" <<'SC'
#version 3.7;
global_settings { assumed_gamma 1 mm_per_unit 4 subsurface { samples 12, 3 } }
camera { location <0, 1.2, -4> look_at <0, 0.6, 0> angle 40 }
light_source { <-4, 6, -5>, rgb 1 }
plane { y, 0 pigment { rgb 0.6 } }
sphere { <0, 0.7, 0>, 0.7 pigment { rgb <0.9, 0.6, 0.35> }
  finish { diffuse 0.7 specular 0.4 subsurface { translucency <1.5, 0.8, 0.3> } } interior { ior 1.4 } }
SC
cd "$T" || exit 1
r() { "$STRAHL" render --quiet -W 48 -H 36 "$@" 2>/dev/null; }
r --threads 1 --exr-float -o t1.exr s.pov || fail "1 thread"
for t in 2 3; do
	r --threads $t --exr-float -o t$t.exr s.pov || fail "$t threads"
	cmp -s t1.exr t$t.exr || fail "$t threads differ from 1"
done
i=1 pieces=""
while [ "$i" -le 3 ]; do
	r --threads 2 --exr-float --region="$i/3" -o p$i.exr s.pov || fail "piece $i"
	pieces="$pieces p$i.exr"; i=$((i + 1))
done
# shellcheck disable=SC2086
"$STRAHL" merge -o merged.exr $pieces && cmp -s merged.exr t1.exr || fail "3 pieces do not merge into the whole"
# the picture without any subsurface
sed 's/subsurface { translucency <1.5, 0.8, 0.3> }//; s/subsurface { samples 12, 3 }//' s.pov > n.pov
r --exr-float -o none.exr n.pov || fail "no subsurface"
r -o lit.png s.pov && r -o none.png n.pov || fail "png"
"$STRAHL" compare --quiet --min-psnr 30 lit.png none.png && fail "subsurface changed nothing"
# +Q8: off, the finish's own diffuse term
r --exr-float -o q8.exr +Q8 s.pov && r --exr-float -o q8n.exr +Q8 n.pov || fail "+Q8"
cmp -s q8.exr q8n.exr || fail "+Q8 still shows subsurface light"
# a finish with it but no global_settings subsurface: a plain finish
sed 's/subsurface { samples 12, 3 }//' s.pov > f.pov
r --exr-float -o f.exr f.pov || fail "finish only"
cmp -s f.exr none.exr || fail "subsurface without global_settings subsurface changed the picture"
# no samples: only the light passing through (no 0 / 0)
sed 's/samples 12, 3/samples 0, 0/' s.pov > z.pov
r --exr-float -o z.exr z.pov || fail "samples 0, 0"
"$STRAHL" compare --quiet --min-psnr 30 z.exr t1.exr && fail "samples 0, 0 changed nothing"
# refusals, by name and place
bad() { # WHAT SED PATTERN
	sed "$2" s.pov > e.pov
	if "$STRAHL" render --quiet -W 8 -H 8 -o e.png e.pov 2> e.err; then
		fail "$1 accepted"
	fi
	[ ! -e e.png ] || fail "$1 wrote a picture"
	rm -f e.png
	grep -q "$3" e.err || { fail "$1: no '$3' in"; cat e.err; }
}
bad "radiosity on" 's/samples 12, 3/samples 12, 3 radiosity on/' \
	"e.pov:2:.*error: 'radiosity on' in subsurface is not supported by strahl"
bad "zero translucency" 's/translucency <1.5, 0.8, 0.3>/translucency <1.5, 0, 0.3>/' \
	"e.pov:7:50: error: subsurface translucency must be more than 0 in every channel"
bad "mm_per_unit 0" 's/mm_per_unit 4/mm_per_unit 0/' "e.pov:2:.*error: mm_per_unit must be more than 0"
[ "$fails" -eq 0 ] || exit 1
echo "subsurface: ok"
