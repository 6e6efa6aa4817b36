#!/bin/sh
# Animation: the scene is compiled anew for each frame with POV-Ray's clock
# identifiers; a failed frame stops the run with its number and leaves the
# frames written before it.
set -u
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
cd "$T" || exit 1
cat > a.pov <<'SC'
#debug concat("F", str(frame_number, 0, 0), " C", str(clock, 0, 4), " D", str(clock_delta, 0, 4), " ON", str(clock_on, 0, 0), " I", str(initial_frame, 0, 0), " L", str(final_frame, 0, 0), " IC", str(initial_clock, 0, 2), " FC", str(final_clock, 0, 2), "\n")
#if (frame_number = Bad) #error "frame refused" #end
camera { location <0, 0, -3> look_at 0 }
light_source { <2, 4, -3> color rgb 1 }
sphere { <clock, 0, 0>, 0.5 pigment { rgb 1 } }
SC
"$STRAHL" a.pov +W8 +H6 +KFI2 +KFF11 +KI1 +KF4 +SF9 Declare=Bad=99 2> err.txt || { echo "FAIL: animation"; cat err.txt; fails=$((fails + 1)); }
[ "$(ls a*.png | tr '\n' ' ')" = "a09.png a10.png a11.png " ] || { echo "FAIL: frames written: $(ls a*.png)"; fails=$((fails + 1)); }
grep -q '^F9 C3.3333 D0.3333 ON1 I2 L11 IC1.00 FC4.00$' err.txt || { echo "FAIL: frame 9's identifiers:"; cat err.txt; fails=$((fails + 1)); }
grep -q '^F11 C4.0000 ' err.txt || { echo "FAIL: the last frame's clock"; fails=$((fails + 1)); }
rm -f a*.png
# cyclic: final_frame + 1, delta over one more frame
"$STRAHL" a.pov +W8 +H6 +KFF4 +KC Declare=Bad=99 2> err.txt
grep -q '^F4 C0.7500 D0.2500 ON1 I1 L5 ' err.txt || { echo "FAIL: +KC:"; cat err.txt; fails=$((fails + 1)); }
rm -f a*.png
# a single picture: clock from +K, clock_on only then
"$STRAHL" a.pov +W8 +H6 +K0.25 Declare=Bad=99 2> err.txt
grep -q '^F0 C0.2500 D0.0000 ON1 I0 L0 ' err.txt || { echo "FAIL: +K:"; cat err.txt; fails=$((fails + 1)); }
"$STRAHL" a.pov +W8 +H6 Declare=Bad=99 2> err.txt
grep -q '^F0 C0.0000 D0.0000 ON0 I0 L0 ' err.txt || { echo "FAIL: no animation:"; cat err.txt; fails=$((fails + 1)); }
[ -f a.png ] || { echo "FAIL: a single picture is not named a.png"; fails=$((fails + 1)); }
rm -f a*.png
# frame 4 fails: frames 1..3 stay, the message names frame 4, exit 1
"$STRAHL" render --frames=6 --quiet -W 8 -H 6 -o out.png Declare=Bad=4 a.pov 2> err.txt; rc=$?
[ "$rc" = 1 ] || { echo "FAIL: a failed frame: exit $rc"; fails=$((fails + 1)); }
grep -q 'frame 4 .*failed; 3 frames before it written' err.txt || { echo "FAIL: the message:"; cat err.txt; fails=$((fails + 1)); }
[ "$(ls out*.png | tr '\n' ' ')" = "out1.png out2.png out3.png " ] || { echo "FAIL: kept frames: $(ls out*.png)"; fails=$((fails + 1)); }
ls -a | grep -q '\.tmp' && { echo "FAIL: a temporary file left behind"; fails=$((fails + 1)); }
# an empty subset is an error naming it
"$STRAHL" a.pov +W8 +H6 +KFF5 +SF7 2> err.txt; rc=$?
[ "$rc" = 2 ] && grep -q 'subset' err.txt || { echo "FAIL: empty subset: exit $rc"; fails=$((fails + 1)); }
[ "$fails" -eq 0 ] && echo "animation: ok"
[ "$fails" -eq 0 ]
