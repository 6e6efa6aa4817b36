#!/bin/sh
# Image files a scene reads (image_map, bump_map, image_pattern,
# height_field): a missing, unreadable or unknown file is a located error
# with no picture written; -MD lists the images as it lists includes;
# refused forms are refused by name.
set -u
: "${STRAHL:?}" "${ROOT:?}"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
cp "$ROOT/tests/scenes/images/rgb4.png" "$ROOT/tests/scenes/images/hill8.png" "$T/"
cd "$T" || exit 1
scene() { printf '%s\n' "camera { location <0,0,-3> look_at 0 } light_source { <1,2,-3>, 1 }" "$1" > "$2"; }
# errors: exit 1, file:line:col, no picture
err() { # SCENE-TEXT WANTED-MESSAGE
	scene "$1" e.pov
	rm -f e.png
	"$STRAHL" render --quiet -W 8 -H 6 -o e.png e.pov 2>err.txt; rc=$?
	[ "$rc" = 1 ] || fail "'$1': exit $rc, want 1"
	grep -q "^e.pov:2:[0-9]*: error: .*$2" err.txt || { fail "'$1': no located '$2'"; sed 's/^/  | /' err.txt | head -3; }
	[ ! -e e.png ] || fail "'$1': a picture was written"
}
err 'sphere { 0, 1 pigment { image_map { png "none.png" } } }' "cannot find image file 'none.png'"
err 'height_field { "none" }' "cannot find image file 'none'"
printf 'not an image' > junk.png
err 'sphere { 0, 1 pigment { image_map { png "junk.png" } } }' "cannot read 'junk.png'"
err 'sphere { 0, 1 pigment { image_map { "rgb4.xyz" } } }' "cannot tell the image type"
err 'sphere { 0, 1 pigment { image_map { png "rgb4.png" interpolate 1 } } }' "invalid interpolate value"
err 'sphere { 0, 1 pigment { image_map { png "rgb4.png" map_type 3 } } }' "invalid map_type value"
err 'sphere { 0, 1 pigment { image_map { png "rgb4.png" filter 0, 0.5 } } }' "non color-mapped image"
err 'sphere { 0, 1 pigment { image_map { iff "x.iff" } } }' "'iff' is not supported by strahl"
err 'height_field { function 1, 8 { x } }' "the width of a function image must be 2 to 65535 pixels, not 1"
err 'height_field { function 8, 8 x }' "expected '{' after the size of the function image"
err 'height_field { function 8, 8 { transform { scale 2 } } }' "a function image takes a float or pigment function, not a transform function"
err 'sphere { 0, 1 pigment { image_map { tiff "x.tiff" } } }' "'tiff' is not supported by strahl"
# -MD: the images are dependencies
scene 'sphere { 0, 1 pigment { image_map { png "rgb4.png" } } normal { bump_map { png "hill8" } } }
height_field { png "hill8.png" smooth water_level 0.1 }' d.pov
"$STRAHL" render --quiet -W 8 -H 6 -MD -o d.png d.pov 2>err.txt || { fail "-MD render failed"; sed 's/^/  | /' err.txt | head -3; }
grep -q 'rgb4.png' d.png.d 2>/dev/null || grep -rq 'rgb4.png' ./*.d 2>/dev/null || fail "-MD does not list rgb4.png"
grep -rq 'hill8.png' ./*.d 2>/dev/null || fail "-MD does not list hill8.png"
[ "$fails" = 0 ] && echo "image_files: ok"
exit "$fails"
