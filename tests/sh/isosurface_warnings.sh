#!/bin/sh
# Isosurfaces: POV-Ray's closing max_gradient warnings (the numbers are
# POV-Ray 3.7's for this scene at this size: a bound too low, one much too
# high, one about right), at the isosurface's place; as in POV-Ray, none
# for isosurfaces placed as copies (object { Name }).
set -u
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
cd "$T" || exit 1
cat > a.pov <<'SC'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -6> look_at 0 }
light_source { <-5, 8, -5> rgb 1 }
#declare Low = isosurface { function { x*x + y*y + z*z - 0.5 + 0.2 * sin(x * 12) } max_gradient 2.5 pigment { rgb 1 } }
object { Low translate -2 * x }
object { Low translate 2 * x }
isosurface { function { x*x + y*y + z*z - 0.5 } max_gradient 30 pigment { rgb 1 } }
isosurface { function { y } max_gradient 1.1 pigment { rgb 1 } translate -y }
isosurface { function { x*x + y*y + z*z - 0.3 + 0.2 * sin(y * 12) } max_gradient 1.5 pigment { rgb 1 } translate y }
SC
"$STRAHL" render --quiet a.pov +W80 +H60 -o a.png 2> err.txt || { echo "FAIL: render"; cat err.txt; fails=$((fails + 1)); }
if grep -q 'set to 2.500' err.txt; then echo "FAIL: a copy warned:"; cat err.txt; fails=$((fails + 1)); fi
grep -q '^a.pov:10:1: warning: the maximum gradient found was [0-9.]*, but max_gradient of the isosurface was set to 1.500: the isosurface may contain holes' err.txt ||
	{ echo "FAIL: no holes warning:"; cat err.txt; fails=$((fails + 1)); }
grep -q '^a.pov:8:1: warning: the maximum gradient found was [0-9.]*, but max_gradient of the isosurface was set to 30.000 (adjust max_gradient for a faster rendering)' err.txt ||
	{ echo "FAIL: no faster-rendering warning:"; cat err.txt; fails=$((fails + 1)); }
if grep -q 'set to 1.100' err.txt; then echo "FAIL: a warning for a good bound:"; cat err.txt; fails=$((fails + 1)); fi
exit $fails
