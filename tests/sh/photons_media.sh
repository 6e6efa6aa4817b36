#!/bin/sh
# Photons in media (photons { media N, F }): a spotlight's beam through a
# glass lens inside a hollow box of scattering media.  The same float
# picture with 1 and 3 threads and in 3 pieces (--region) merged; the media
# photons light the beam past the lens (darker without them, where the lens
# blocks the spot's own light); +Q8 (no media) and media 0 leave them out;
# a media box that is not hollow takes none (POV-Ray's media need a hollow
# ray).  (PHOTONS_MAX_MEDIA, the error past 20 million photons in media,
# takes over a gigabyte to reach: not tried here.)
set -u
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
cat > "$T/m.pov" <<'SC'
#version 3.7;
global_settings { assumed_gamma 1 photons { count 4000 media 30 } }
camera { location <0, 6, -7> look_at <0, 0.6, 0> angle 40 }
light_source { <-30, 0.8, 0> rgb 1.2 spotlight radius 1.2 falloff 1.5 point_at <0, 0.8, 0>
  photons { refraction on reflection on } }
box { <-3, 0.01, -1.5>, <3, 1.8, 1.5> hollow pigment { rgbf 1 }
  interior { media { scattering { 1, 0.6 } method 3 intervals 1 samples 3 } }
  photons { target } }
sphere { 0, 1 scale <0.4, 0.8, 0.8> translate <-0.5, 0.8, 0> pigment { rgbf <1, 1, 1, 0.98> }
  finish { ambient 0 diffuse 0 } interior { ior 1.5 } photons { target reflection off collect off } }
SC
cd "$T" || exit 1
r() { "$STRAHL" render --quiet -W 48 -H 36 "$@" 2>/dev/null; }
r --threads 1 --exr-float -o t1.exr m.pov || fail "1 thread"
r --threads 3 --exr-float -o t3.exr m.pov || fail "3 threads"
cmp -s t1.exr t3.exr || fail "3 threads differ from 1"
i=1 pieces=""
while [ "$i" -le 3 ]; do
	r --threads 2 --exr-float --region="$i/3" -o p$i.exr m.pov || fail "piece $i"
	pieces="$pieces p$i.exr"; i=$((i + 1))
done
# shellcheck disable=SC2086
"$STRAHL" merge -o merged.exr $pieces && cmp -s merged.exr t1.exr || fail "3 pieces do not merge into the whole"
r -o lit.png m.pov || fail "png"
sed 's/ media 30//' m.pov > none.pov
r -o none.png none.pov || fail "no media photons"
"$STRAHL" compare --quiet --min-psnr 30 lit.png none.png && fail "media photons changed nothing"
# the focused beam past the lens: brighter with the media photons
b_lit=$(convert lit.png -crop 6x4+27+15 -colorspace gray -format '%[fx:mean]' info: 2>/dev/null)
b_none=$(convert none.png -crop 6x4+27+15 -colorspace gray -format '%[fx:mean]' info: 2>/dev/null)
if [ -n "$b_lit" ] && [ -n "$b_none" ]; then
	awk -v a="$b_lit" -v b="$b_none" 'BEGIN { exit !(a > b + 0.05) }' ||
		fail "the beam past the lens is not brighter with media photons ($b_lit, $b_none)"
fi
sed 's/ media 30/ media 0/' m.pov > zero.pov
r -o zero.png zero.pov || fail "media 0"
"$STRAHL" compare --quiet --min-psnr 99 zero.png none.png || fail "media 0 differs from no media photons"
r -o q8.png +Q8 m.pov || fail "+Q8"
r -o q8n.png +Q8 none.pov || fail "+Q8 without"
"$STRAHL" compare --quiet --min-psnr 99 q8.png q8n.png || fail "+Q8 still shows media photons"
sed 's/<3, 1.8, 1.5> hollow/<3, 1.8, 1.5>/' m.pov > solid.pov
sed 's/<3, 1.8, 1.5> hollow/<3, 1.8, 1.5>/' none.pov > solidn.pov
r -o solid.png solid.pov || fail "not hollow"
r -o solidn.png solidn.pov || fail "not hollow, without"
"$STRAHL" compare --quiet --min-psnr 99 solid.png solidn.png || fail "a box that is not hollow took media photons"
[ "$fails" -eq 0 ] && echo "photons_media: ok"
exit "$fails"
