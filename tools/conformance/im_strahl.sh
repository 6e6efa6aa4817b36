#!/bin/sh
# im_strahl.sh - a stand-in for build/strahl that the conformance harness can
# be pointed at (STRAHL=tools/conformance/im_strahl.sh) to test the harness
# itself, without strahl:
#   im_strahl.sh render [--quiet] [-o OUT] [POV-Ray switches] SCENE
#       renders SCENE with POV-Ray under the references' settings, so the
#       result should equal the reference exactly;
#   im_strahl.sh compare [--min-psnr X] [--max-bad P] [--tolerance T]
#       [--diff DIFF.png] [--json] A B
#       ImageMagick figures printed like `strahl compare --json`:
#       {"psnr": N|"inf", "max_abs": [M], "bad_percent": P, "width": W, ...}
#       (psnr over RGB on a 0..1 scale; bad_percent: pixels whose largest
#       channel difference exceeds T; max_abs in 1/255 steps).  Exit 0 when within
#       both limits, 1 when not, 2 on an error.
set -u
here=$(cd "$(dirname "$0")" && pwd)
cmd=${1:-}; [ $# -gt 0 ] && shift
case $cmd in
render)
	out=""; sw=""; scene=""
	while [ $# -gt 0 ]; do
		case $1 in
		--quiet) ;;
		-o) out=$2; shift ;;
		[+-]*) sw="$sw $1" ;;
		*) scene=$1 ;;
		esac
		shift
	done
	if [ -z "$scene" ] || [ -z "$out" ]; then echo "im_strahl: render needs -o OUT and a scene" >&2; exit 2; fi
	case $scene in /*) ;; *) scene="$(pwd)/$scene" ;; esac
	case $out in /*) ;; *) out="$(pwd)/$out" ;; esac
	sdir=$(dirname "$scene")
	# shellcheck disable=SC2086
	(cd "$sdir" && POVINI="$here/povray.ini" povray "+I$scene" "+O$out" -D -GA +FN8 -UA +WT2 \
		"+L${POV_INCLUDE:-/usr/share/povray-3.7/include}" "+L$sdir" $sw) >/dev/null 2>&1 ||
		{ echo "im_strahl: povray failed on $scene" >&2; exit 1; }
	[ -s "$out" ] || exit 1
	;;
compare)
	minpsnr=40; maxbad=0.5; tol=2/255; diff=""
	while [ $# -gt 2 ]; do
		case $1 in
		--min-psnr) minpsnr=$2; shift ;;
		--max-bad) maxbad=$2; shift ;;
		--tolerance) tol=$2; shift ;;
		--diff) diff=$2; shift ;;
		--json) ;;
		*) echo "im_strahl: unknown compare option $1" >&2; exit 2 ;;
		esac
		shift
	done
	[ $# -eq 2 ] || { echo "im_strahl: compare needs two pictures" >&2; exit 2; }
	a=$1; b=$2
	for f in "$a" "$b"; do [ -r "$f" ] || { echo "im_strahl: cannot read $f" >&2; exit 2; }; done
	sa=$(identify -format '%w %h' "$a" 2>/dev/null) || exit 2
	sb=$(identify -format '%w %h' "$b" 2>/dev/null) || exit 2
	[ "$sa" = "$sb" ] || { echo "im_strahl: sizes differ ($sa vs $sb)" >&2; exit 2; }
	t=$(awk -v t="$tol" 'BEGIN { if (index(t, "/")) { split(t, p, "/"); t = p[1] / p[2] } printf "%.6f", t * 100 }')
	# per pixel: largest channel difference (0..1)
	m=$(convert "$a" "$b" -alpha off -compose difference -composite -separate \
		-evaluate-sequence max -format '%[fx:maxima] ' -write info: \
		-threshold "${t}%" -format '%[fx:mean]' info: 2>/dev/null) || exit 2
	mse=$(convert "$a" "$b" -alpha off -compose difference -composite \
		-evaluate pow 2 -separate -evaluate-sequence mean -format '%[fx:mean]' info: 2>/dev/null) || exit 2
	[ -n "$diff" ] && { compare "$a" "$b" -compose src "$diff" 2>/dev/null || true; }
	# shellcheck disable=SC2086 # three numbers, split on purpose
	set -- $m $mse
	awk -v mx="$1" -v bad="$2" -v mse="$3" -v wh="$sa" -v minp="$minpsnr" -v maxb="$maxbad" 'BEGIN {
		split(wh, d, " ")
		psnr = (mse <= 0) ? "\"inf\"" : sprintf("%.2f", -10 * log(mse) / log(10))
		printf "{\"psnr\": %s, \"max_abs\": [%d], \"bad_percent\": %.6f, \"width\": %d, \"height\": %d}\n", psnr, mx * 255 + 0.5, bad * 100, d[1], d[2]
		ok = (mse <= 0 || -10 * log(mse) / log(10) >= minp) && bad * 100 <= maxb
		exit ok ? 0 : 1
	}'
	;;
*)
	echo "usage: im_strahl.sh render|compare ..." >&2; exit 2 ;;
esac
