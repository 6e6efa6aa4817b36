#!/bin/sh
# strahl-scene(5): NaN and infinite values are errors.  Each parameter of
# geometry, materials, lights, the camera and global settings below gets a
# non-finite value X in several forms; each must be a located error at the
# expression that made it, never a scene that compiles.
set -u
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
n=0
cat > "$T/params" <<'P'
sphere { <X, 0, 0>, 1 }
sphere { 0, X }
box { <X, 0, 0>, 1 }
box { 0, <1, X, 1> }
cylinder { <0, X, 0>, y, 1 }
cylinder { 0, y, X }
cone { 0, X, y, 0.5 }
cone { 0, 1, <0, X, 1>, 0.5 }
plane { <0, X, 0>, 0 }
plane { y, X }
torus { X, 0.2 }
torus { 1, X }
disc { <X, 0, 0>, y, 1 }
disc { 0, y, X }
triangle { <X, 0, 0>, x, y }
smooth_triangle { 0, y, x, y, y, <0, 0, X> }
polygon { 4, 0, x, <1, X, 0>, 0 }
superellipsoid { <X, 1> }
blob { threshold X sphere { 0, 1, 1 } }
blob { threshold 0.5 sphere { 0, 1, X } }
mesh { triangle { <X, 0, 0>, x, y } }
mesh2 { vertex_vectors { 3, <X, 0, 0>, x, y } face_indices { 1, <0, 1, 2> } }
quadric { <X, 1, 1>, 0, 0, -1 }
poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, 0, X> }
sphere { 0, 1 translate <X, 0, 0> }
sphere { 0, 1 scale X }
sphere { 0, 1 rotate <0, X, 0> }
sphere { 0, 1 matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, X, 0, 0> }
sphere { 0, 1 pigment { rgb <X, 0, 0> } }
sphere { 0, 1 pigment { rgbf <1, 1, 1, X> } }
sphere { 0, 1 pigment { color red X } }
sphere { 0, 1 pigment { bozo color_map { [X rgb 0] [1 rgb 1] } } }
sphere { 0, 1 pigment { bozo turbulence X } }
sphere { 0, 1 pigment { bozo frequency X } }
sphere { 0, 1 pigment { bozo phase X } }
sphere { 0, 1 finish { ambient X } }
sphere { 0, 1 finish { diffuse X } }
sphere { 0, 1 finish { phong X } }
sphere { 0, 1 finish { specular 1 roughness X } }
sphere { 0, 1 finish { reflection X } }
sphere { 0, 1 finish { brilliance X } }
sphere { 0, 1 normal { bumps X } }
sphere { 0, 1 interior { ior X } }
sphere { 0, 1 interior { fade_distance X } }
sphere { 0, 1 interior { fade_power X } }
light_source { <X, 1, 1> rgb 1 }
light_source { 1 rgb <1, X, 1> }
light_source { 1 rgb 1 spotlight radius X }
light_source { 1 rgb 1 spotlight point_at <0, X, 0> }
light_source { 1 rgb 1 spotlight falloff X }
light_source { 1 rgb 1 spotlight tightness X }
light_source { 1 rgb 1 area_light <X, 0, 0>, z, 2, 2 }
light_source { 1 rgb 1 fade_distance X }
light_source { 1 rgb 1 fade_power X }
camera { location <0, X, -5> look_at 0 }
camera { location -5*z look_at <X, 0, 0> }
camera { angle X }
camera { right <X, 0, 0> }
camera { up <0, X, 0> }
camera { direction <0, 0, X> }
camera { sky <0, X, 0> }
global_settings { assumed_gamma X }
global_settings { adc_bailout X }
global_settings { ambient_light X }
background { rgb X }
fog { distance X rgb 1 }
#declare A = array[2] { X, 1 }
#declare V = <1, X, 2>;
P
# one scene per form, a parameter a line (line 3 on): each line must get
# its own located error there, and no other error
for form in 'val("nan")|val("nan"): the text reads as NaN, not a finite number' \
	'-val("inf")|val("inf"): the text reads as an infinity, not a finite number' \
	'(1e308 * 10)|the result is not a finite number' \
	'atanh(1)|atanh(1): the result is not a finite number'; do
	x=${form%%|*}; msg=${form#*|}
	{ printf 'camera { location -5*z look_at 0 }\nlight_source { -9*z rgb 1 }\n'
	  sed "s/X/$x/" "$T/params"; printf 'sphere { 0, 1 }\n'; } > "$T/p.pov"
	"$STRAHL" check --max-errors=1000 "$T/p.pov" >/dev/null 2>"$T/err"; rc=$?
	[ "$rc" = 1 ] || { echo "FAIL: $x: exit $rc, want 1"; fails=$((fails + 1)); }
	grep ': error: ' "$T/err" > "$T/errors"
	k=3
	while IFS= read -r line; do
		n=$((n + 1))
		if ! grep -F "$T/p.pov:$k:" "$T/errors" | grep -qF -- ": error: $msg"; then
			echo "FAIL: $(printf '%s' "$line" | sed "s/X/$x/"): no located '$msg' on line $k"
			grep "^$T/p.pov:$k:" "$T/err" | sed 's/^/  | /' | head -n 3
			fails=$((fails + 1))
		fi
		k=$((k + 1))
	done < "$T/params"
	total=$(wc -l < "$T/errors")
	lines=$(wc -l < "$T/params")
	[ "$total" -eq "$lines" ] || { echo "FAIL: $x: $total errors for $lines parameters"; sed 's/^/  | /' "$T/errors" | head -n 5; fails=$((fails + 1)); }
done
[ "$n" -ge 250 ] || { echo "FAIL: only $n cases ran"; fails=$((fails + 1)); }
exit $((fails != 0))
