#!/bin/sh
# compare_usage.sh - strahl compare's exit statuses and messages: 0 compared,
# 1 no match under --min-psnr/--max-bad, 2 usage, 3 unreadable or sizes differ.
set -u
STRAHL=${STRAHL:-build/strahl}
[ -x "$STRAHL" ] || { echo "no strahl binary at $STRAHL" >&2; exit 1; }
T=$(mktemp -d /tmp/strahl-cmpuse-XXXXXX) || exit 1
trap 'rm -rf "$T"' EXIT
cd "$T" || exit 1
convert -size 32x24 xc:gray50 a.png && convert a.png -fill white -draw 'point 3,4' b.png &&
	convert -size 32x25 xc:gray50 c.png && echo "not an image" > junk.png || exit 1
fail=0
expect() { # expect STATUS MESSAGE-SUBSTRING ARGS... ("" = no output)
	want=$1; msg=$2; shift 2
	out=$("$STRAHL" compare "$@" 2>&1); rc=$?
	if [ -z "$msg" ]; then ok_msg=$([ -z "$out" ] && echo y); # --quiet: nothing at all
	else ok_msg=$(printf '%s' "$out" | grep -qF -- "$msg" && echo y); fi
	if [ "$rc" != "$want" ] || [ "$ok_msg" != y ]; then
		echo "FAIL compare $*: exit $rc (want $want), output:"; printf '%s\n' "$out" | head -n 5
		fail=1
	else
		echo "ok   compare $*: exit $rc"
	fi
}
expect 0 "PSNR" a.png b.png
expect 0 "PSNR            inf" a.png a.png
expect 0 "differing region x 3..3, y 4..4 (1x1)" a.png b.png
expect 0 '"bad_pixels": 1' --json a.png b.png
expect 0 '"psnr": "inf"' --json a.png a.png
expect 1 "MISMATCH" --min-psnr 60 a.png b.png
expect 0 "match" --min-psnr 20 a.png b.png
expect 1 "" --quiet --max-bad 0 a.png b.png
expect 0 "" --quiet --max-bad 0 --tolerance 128/255 a.png b.png
expect 2 "usage: strahl compare" a.png
expect 2 "unknown option '--frobnicate'" --frobnicate a.png b.png
expect 2 "invalid value '3x' for --tolerance (N/255 or a fraction 0 to 1)" --tolerance 3x a.png b.png
expect 2 "needs a value" a.png b.png --min-psnr
expect 3 "strahl: error: cannot read 'missing.png'" a.png missing.png
expect 3 "strahl: error: cannot read 'junk.png': not a PNG, OpenEXR, TGA, PPM, Radiance HDR, BMP, JPEG or GIF file" junk.png a.png
expect 3 "images differ in size: 32x24 and 32x25" a.png c.png
expect 0 "usage: strahl compare" --help
# the pictures are real PNGs of the documented shape
"$STRAHL" compare --quiet --diff d.png --side-by-side s.png a.png b.png || { echo "FAIL pictures"; fail=1; }
w=$(identify -format '%w' d.png 2>/dev/null); h=$(identify -format '%h' d.png 2>/dev/null)
[ "${w:-0}" -ge 32 ] && [ "${h:-0}" -gt 24 ] || { echo "FAIL heat map size ${w}x${h}"; fail=1; }
w=$(identify -format '%w' s.png 2>/dev/null)
[ "${w:-0}" -gt 96 ] || { echo "FAIL side-by-side width $w"; fail=1; }
exit $fail
