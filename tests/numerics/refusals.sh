#!/bin/sh
# Clear refusals (issue #17 part 5): a -D value meant as a number that is
# not a finite double is a usage error naming the option; a camera whose
# look_at is merely close to its location (relative to their magnitude)
# renders, one that equals it is refused with the spacing that would work.
set -u
: "${STRAHL:?}" "${ROOT:?}" "${B:=build}"
D=$ROOT/$B/numerics
mkdir -p "$D"
S="$ROOT/tests/numerics/fog.scene"
fails=0
for v in 1e999 -1e999 nan NaN inf -inf infinity 3x 1e; do
	"$STRAHL" check -D "S=$v" "$S" >/dev/null 2>"$D/refuse.err"; rc=$?
	if [ $rc -ne 2 ] || ! grep -q "'-D'" "$D/refuse.err"; then
		echo "FAIL -D S=$v: exit $rc, $(head -n 1 "$D/refuse.err")"; fails=$((fails + 1))
	else
		echo "ok -D S=$v refused: $(head -n 1 "$D/refuse.err")"
	fi
done
for v in 1e-300 1e300 -2.5 .5 text; do
	if [ "$v" = text ]; then
		printf '#declare S = 1;\n#if (strlen(U) != 4) #error "U" #end\n' > "$D/refuse_str.scene"
		"$STRAHL" check -D U=text "$D/refuse_str.scene" >/dev/null 2>"$D/refuse.err" && echo "ok -D U=text: a string" ||
			{ echo "FAIL -D U=text: $(head -n 1 "$D/refuse.err")"; fails=$((fails + 1)); }
		continue
	fi
	"$STRAHL" check -D "S=$v" "$S" >/dev/null 2>"$D/refuse.err" && echo "ok -D S=$v accepted" ||
		{ echo "FAIL -D S=$v: $(head -n 1 "$D/refuse.err")"; fails=$((fails + 1)); }
done
# look_at 2^-20 from a location at 1e12 (1/16 of an ulp there would round away)
printf 'camera { location <1e12, 0, 0> look_at <1e12, 0, 0.00000095367431640625> }\nlight_source { <1e12, 5, -5> rgb 1 }\nsphere { <1e12, 0, 5>, 1 pigment { rgb 1 } }\n' > "$D/refuse_cam.scene"
"$STRAHL" render --quiet -W 16 -H 12 -o "$D/refuse_cam.png" "$D/refuse_cam.scene" 2>"$D/refuse.err" &&
	echo "ok close camera renders" || { echo "FAIL close camera: $(head -n 1 "$D/refuse.err")"; fails=$((fails + 1)); }
printf 'camera { location <1, 2, 3> look_at <1, 2, 3> }\nsphere { 0, 1 }\n' > "$D/refuse_cam2.scene"
if "$STRAHL" check "$D/refuse_cam2.scene" >/dev/null 2>"$D/refuse.err" || ! grep -q "look_at equals its location: they must differ" "$D/refuse.err"; then
	echo "FAIL equal camera: $(head -n 1 "$D/refuse.err")"; fails=$((fails + 1))
else
	echo "ok equal camera refused"
fi
[ $fails -eq 0 ]
