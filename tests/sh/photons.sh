#!/bin/sh
# Photons (render/photons.h): the same float picture with 1, 2 and 3 threads
# and in 3 pieces (--region); the caustic lights the target's shadow (which
# is black without photons); quality 8 (+Q8) turns them off, as in POV-Ray;
# a photons block with no target changes nothing; collect off leaves the
# floor without the caustic; the refusals and warnings by name, at their
# place: load_file, save_file, gather min > max, a gather maximum past
# 1,000,000, media's steps and factor out of range (photons in media:
# tests/sh/photons_media.sh); a spacing that asks
# for more photons than strahl shoots.
set -u
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
cat > "$T/p.pov" <<'SC'
#version 3.7;
global_settings { assumed_gamma 1 photons { spacing 0.02 } }
camera { location <0, 3, -4> look_at <0, 0.3, 0> angle 45 }
light_source { <1, 4, -0.5> rgb 1.2 }
plane { y, 0 pigment { rgb 0.8 } }
sphere { <0, 0.8, 0>, 0.7 pigment { rgbf <1, 1, 1, 0.95> } finish { ambient 0 diffuse 0 }
  interior { ior 1.5 } photons { target refraction on reflection on } }
SC
cd "$T" || exit 1
r() { "$STRAHL" render --quiet -W 64 -H 48 "$@" 2>/dev/null; }
r --threads 1 --exr-float -o t1.exr p.pov || fail "1 thread"
for t in 2 3; do
	r --threads $t --exr-float -o t$t.exr p.pov || fail "$t threads"
	cmp -s t1.exr t$t.exr || fail "$t threads differ from 1"
done
i=1 pieces=""
while [ "$i" -le 3 ]; do
	r --threads 2 --exr-float --region="$i/3" -o p$i.exr p.pov || fail "piece $i"
	pieces="$pieces p$i.exr"; i=$((i + 1))
done
# shellcheck disable=SC2086
"$STRAHL" merge -o merged.exr $pieces && cmp -s merged.exr t1.exr || fail "3 pieces do not merge into the whole"
r -o lit.png p.pov || fail "png"
# +Q8: no photons, the shadow of the glass as without the photons block
r -o q8.png +Q8 p.pov || fail "+Q8"
sed 's/photons { spacing 0.02 }//' p.pov > n.pov
r -o none.png +Q8 n.pov || fail "no photons"
"$STRAHL" compare --quiet --min-psnr 99 q8.png none.png || fail "+Q8 still shows photons"
"$STRAHL" compare --quiet --min-psnr 30 lit.png q8.png && fail "photons changed nothing"
# no target: the picture without photons
sed 's/photons { target refraction on reflection on }//' p.pov > nt.pov
sed 's/photons { target refraction on reflection on }//' n.pov > ntn.pov
r --exr-float -o nt.exr nt.pov && r --exr-float -o ntn.exr ntn.pov || fail "no target"
cmp -s nt.exr ntn.exr || fail "a photons block without a target changed the picture"
# collect off on the floor: no caustic there, its shadow black as POV-Ray's
sed 's/plane { y, 0 pigment { rgb 0.8 } }/plane { y, 0 pigment { rgb 0.8 } photons { collect off } }/' p.pov > c.pov
r -o c.png c.pov || fail "collect off"
"$STRAHL" compare --quiet --min-psnr 30 lit.png c.png && fail "collect off changed nothing"
# refusals and warnings, by name and place
bad() { # WHAT SETTINGS PATTERN
	sed "s/photons { spacing 0.02 }/photons { spacing 0.02 $2 }/" p.pov > e.pov
	if "$STRAHL" render --quiet -W 8 -H 8 -o e.png e.pov 2> e.err; then
		fail "$1 accepted"
	fi
	grep -q "$3" e.err || { fail "$1: no '$3' in"; cat e.err; }
}
bad "media steps < 0" "media -1" "e.pov:2:.*media: the number of steps must not be negative"
bad "media factor 0" "media 10, 0" "e.pov:2:.*media: the spacing factor must be greater than zero"
bad "load_file" 'load_file "x.ph"' "e.pov:2:.*'load_file' is not supported"
bad "gather min > max" "gather 50, 20" "e.pov:2:.*minimum must be less than the maximum"
bad "gather max past the limit" "gather 20, 3e9" "e.pov:2:.*maximum 3e+09 is above strahl's limit of 1,000,000"
sed 's/photons { spacing 0.02 }/photons { spacing 0.02 save_file "x.ph" }/' p.pov > w.pov
"$STRAHL" render --quiet -W 8 -H 8 -o w.png w.pov 2> w.err || fail "save_file refused"
grep -q "w.pov:2:.*'save_file' is not modelled" w.err || fail "save_file: no warning"
[ -e x.ph ] && fail "save_file wrote a file"
# a spacing that asks for too many photons: an error naming it, no picture
sed 's/photons { spacing 0.02 }/photons { spacing 0.00001 }/' p.pov > big.pov
"$STRAHL" render --quiet -W 8 -H 8 -o big.png big.pov 2> big.err && fail "a billion photons accepted"
grep -q "photons: spacing 1e-05 asks for" big.err || fail "too many photons: no message"
[ -e big.png ] && fail "too many photons: a picture was written"
[ "$fails" -eq 0 ] && echo "photons: ok"
[ "$fails" -eq 0 ]
