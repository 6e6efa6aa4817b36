#!/bin/sh
# strahl_one.sh BUILD ROOT REL - render one sample scene with strahl and
# compare it with POV-Ray's cached picture BUILD/samples/pov/NAME.png.
#
# Writes BUILD/samples/strahl/NAME.png (strahl's picture), NAME.heat.png
# (heat map), NAME.log (strahl's messages) and NAME.result, five lines:
#   status    match | differs | rejected | crashed | timeout | not-run
#   psnr      dB, "inf", or "-"
#   feature   the first feature that stopped strahl (rejected), or "-"
#   note      where strahl stopped (rejected; with the message when it names
#             no unsupported feature), its first warning, or why it crashed
#   seconds   strahl's render time
# Survives a missing binary, crashes, hangs and garbage output.
# Environment: SAMPLES_W, SAMPLES_H, SAMPLES_TIMEOUT, SAMPLES_MATCH_DB (30),
# STRAHL (BUILD/strahl), POV_INCLUDE (/usr/share/povray-3.7/include).
set -u
build=$1 root=$2 rel=$3
W=${SAMPLES_W:-160} H=${SAMPLES_H:-120} T=${SAMPLES_TIMEOUT:-60}
thr=${SAMPLES_MATCH_DB:-30}
inc=${POV_INCLUDE:-/usr/share/povray-3.7/include}
strahl=${STRAHL:-$build/strahl}
case $strahl in /*) ;; *) strahl=$(pwd)/$strahl ;; esac

scene=$root/$rel
dir=$(dirname "$scene")
name=$(printf '%s' "${rel%.pov}" | sed 's|/|__|g')
ref=$build/samples/pov/$name.png
out=$build/samples/strahl
mkdir -p "$out" || exit 1
png=$out/$name.png heat=$out/$name.heat.png log=$out/$name.log
res=$out/$name.result
rm -f "$png" "$heat" "$log" "$res" "$out/$name.json"

result() { # status psnr feature note seconds
	printf '%s\n%s\n%s\n%s\n%s\n' "$1" "$2" "$3" \
		"$(printf '%s' "$4" | tr '\t\r\n' '   ' | cut -c1-300)" "$5" >"$res.tmp" &&
	mv -f "$res.tmp" "$res"
	exit 0
}

if [ ! -x "$strahl" ] || [ -d "$strahl" ]; then
	result not-run - - "no strahl binary at $strahl" 0
fi

# strahl reads the scene relative to its folder like POV-Ray does: run it
# in a scratch folder (files the scene writes land there).
work=$build/samples/work/strahl/$name.$$
rm -rf "$work" && mkdir -p "$work" || exit 1
start=$(date +%s)
# (the braces keep the shell's own "Segmentation fault" line off the terminal)
{ (cd "$work" && NO_COLOR=1 exec nice -n 19 timeout -k 5 "$T" "$strahl" render --quiet \
	--threads=1 -W "$W" -H "$H" -I "$dir" -I "$inc" -o "$png" "$scene" >"$log" 2>&1 </dev/null)
  rc=$?; } 2>/dev/null
secs=$(( $(date +%s) - start ))
rm -rf "$work"

# The first diagnostic: "FILE:L:C: error: MSG" (or "strahl: error: MSG").
firsterr=$(awk '/(^|[^A-Za-z])(fatal )?error:/ { m = substr($0, index($0, "error:") + 6)
	sub(/^[ \t]+/, "", m); print m; exit }' "$log")
# where it is: the file's base name, line and column
firstloc=$(awk '/(^|[^A-Za-z])(fatal )?error:/ { sub(/:[ \t]*(fatal )?error:.*$/, ""); n = split($0, p, "/")
	if (p[n] ~ /:[0-9]+:[0-9]+$/) print p[n]; exit }' "$log")
firstwarn=$(awk '/(^|[^A-Za-z])warning:/ { m = substr($0, index($0, "warning:") + 8)
	sub(/^[ \t]+/, "", m); print m; exit }' "$log")
firstline=$(awk 'NF { print; exit }' "$log")

if [ $rc -eq 124 ] || [ $rc -eq 137 ]; then
	result timeout - - "strahl did not finish within $T s" "$secs"
fi
if grep -q 'AddressSanitizer\|LeakSanitizer\|UndefinedBehaviorSanitizer\|runtime error:' "$log"; then
	result crashed - - "$(grep -m1 'Sanitizer\|runtime error:' "$log")" "$secs"
fi
if [ $rc -gt 128 ]; then
	sig=$(kill -l $((rc - 128)) 2>/dev/null || echo $((rc - 128)))
	result crashed - - "killed by signal SIG$sig${firsterr:+; $firsterr}" "$secs"
fi
if [ $rc -ne 0 ]; then
	case $rc in
	1|2|3)	# scene errors, usage errors, I/O errors: strahl refused the scene
		msg=${firsterr:-${firstline:-strahl exited with status $rc}}
		# The feature: what the message says is not supported, the quotes
		# dropped around a single word: "'isosurface' is not supported by
		# strahl" -> isosurface, "'cylinder' camera is not ..." -> 'cylinder'
		# camera, "array elements are not ..." -> array elements.
		feat=$(printf '%s\n' "$msg" | sed -n 's/^\(.*\) \(is\|are\) not supported by strahl.*/\1/p' |
			sed "s/^'\([^']*\)'\$/\1/")
		[ -n "$feat" ] || feat=-
		if [ "$feat" = - ]; then note="$msg${firstloc:+ (at $firstloc)}"
		else note=${firstloc:+at $firstloc}; fi
		result rejected - "$feat" "${note:--}" "$secs" ;;
	*)	result crashed - - "exit status $rc${firsterr:+; $firsterr}" "$secs" ;;
	esac
fi

# Exit 0: the picture must exist, be a picture, and have the right size.
if [ ! -s "$png" ]; then
	result crashed - - "exit 0 but no picture written" "$secs"
fi
size=$(identify -format '%wx%h' "$png" 2>/dev/null) || size=
case $size in
	"${W}x$H") ;;
	'') result crashed - - "exit 0 but the picture is unreadable" "$secs" ;;
	*) result crashed - - "exit 0 but the picture is $size, not ${W}x$H" "$secs" ;;
esac

# PSNR and heat map from strahl compare --json --diff; ImageMagick's compare
# (the same PSNR definition) when strahl's compare fails or says nothing usable.
note=${firstwarn:+warning: $firstwarn}
json=$(nice -n 19 timeout -k 2 30 "$strahl" compare --json --diff="$heat" "$ref" "$png" 2>/dev/null)
psnr=$(printf '%s' "$json" | tr '\n' ' ' |
	sed -n 's/.*"psnr"[[:space:]]*:[[:space:]]*"\{0,1\}\([-+0-9.eEinfINFtyTY]*\)"\{0,1\}.*/\1/p')
case $psnr in
	[iI]nf*|+[iI]nf*) psnr=inf ;;
	[0-9]*|-[0-9]*|.[0-9]*) ;;
	*) psnr= ;;
esac
if [ -n "$psnr" ]; then
	printf '%s\n' "$json" >"$out/$name.json"
else
	psnr=$(compare -metric PSNR "$ref" "$png" null: 2>&1 >/dev/null | awk '{ print $1; exit }')
	case $psnr in
		inf*|1.#INF*) psnr=inf ;;
		[0-9]*) ;;
		*) result crashed - - "neither strahl compare nor ImageMagick could compare the pictures" "$secs" ;;
	esac
	note="PSNR by ImageMagick (strahl compare failed)${note:+; $note}"
fi

# Heat map: strahl compare's, else ImageMagick's difference picture.
if [ ! -s "$heat" ] || ! identify "$heat" >/dev/null 2>&1; then
	rm -f "$heat"
	# (compare's exit status is 1 for pictures that differ)
	nice -n 19 compare "$ref" "$png" -compose src -highlight-color red "$heat" >/dev/null 2>&1
	identify "$heat" >/dev/null 2>&1 || rm -f "$heat"
fi

# the verdict on the full value, the table shows two decimals
# shellcheck disable=SC2046
set -- $(awk -v p="$psnr" -v t="$thr" 'BEGIN {
	if (p == "inf") print "match inf"
	else printf "%s %.2f\n", (p + 0 >= t + 0) ? "match" : "differs", p + 0 }')
# a match on a picture of one colour proves little: say so
if [ "$1" = match ] &&
   [ "$(convert "$ref" -format '%[fx:standard_deviation == 0]' info: 2>/dev/null)" = 1 ]; then
	note="POV-Ray's picture is one flat colour${note:+; $note}"
fi
result "$1" "$2" - "${note:--}" "$secs"
