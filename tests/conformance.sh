#!/bin/sh
# conformance.sh - render every feature scene with strahl and compare it with
# POV-Ray 3.7's picture of the same scene.
#   sh tests/conformance.sh BUILD_DIR
#
# 1. tests/references.sh renders (or reuses) the POV-Ray references.
# 2. For each SCENES_DIR/NAME.scene:
#      strahl render --quiet +WT2 +L<POV-Ray include dir> <switches of line 1>
#             -o OUT_DIR/NAME.png NAME.scene   (the same include dir as POV-Ray)
#      strahl compare --min-psnr X --max-bad Y --tolerance 2/255
#             --diff OUT_DIR/NAME.diff.png --json REF OUT
#    and one line:  "PASS name  psnr=52.31 bad=0.02%"  or  "FAIL name  reason".
#    A missing reference, a POV-Ray failure, a strahl error, crash or time-out,
#    a missing output or unreadable figures are failures, never skipped.
# 3. OUT_DIR/index.html (worst first: both pictures, heat map, figures) and
#    OUT_DIR/README.md (the coverage table), then the closing line
#    "N passed, N failed".  Exit status 1 when anything failed.
#
# Limits: min-psnr=X and max-bad=Y on a scene's first line, else MIN_PSNR
# (40 dB) and MAX_BAD (0.5 % of pixels off by more than TOLERANCE, 2/255).
#
# Knobs (environment), for tests of the harness itself:
#   SCENES_DIR   scenes to run (tests/scenes)
#   OUT_DIR      strahl's pictures, diffs, logs, index.html (BUILD/conformance)
#   REF_DIR      the references (BUILD/references)
#   STRAHL       the renderer (BUILD/strahl); STRAHL_COMPARE: the program
#                whose "compare" makes the figures (defaults to STRAHL)
#   README_OUT   where the coverage table goes ("none": nowhere); by default
#                OUT_DIR/README.md (`make tables` refreshes tests/scenes/README.md)
#   STRAHL_CONFORMANCE_PERTURB       scene names (comma/space) or "all":
#                spoil strahl's picture before comparing (honesty tests)
#   STRAHL_CONFORMANCE_PERTURB_MODE  box (default: a red square over 2 % of
#                the picture), brighten (everything 4 % brighter), roll
#                (shifted one pixel right)
#   STRAHL_TIMEOUT seconds per strahl render (120); STRAHL_THREADS (2)
#   SKIP_REFERENCES=1  do not run references.sh (use REF_DIR as it is)
set -u
B=${1:-build}
ROOT=$(pwd)
abs() { case $1 in /*) echo "$1" ;; *) echo "$ROOT/$1" ;; esac; }
SCENES_DIR=$(abs "${SCENES_DIR:-tests/scenes}")
OUT_DIR=$(abs "${OUT_DIR:-$B/conformance}")
REF_DIR=$(abs "${REF_DIR:-$B/references}")
STRAHL=$(abs "${STRAHL:-$B/strahl}")
STRAHL_COMPARE=$(abs "${STRAHL_COMPARE:-$STRAHL}")
# The coverage table is written into OUT_DIR, never into the work tree:
# `make tables` copies the build's own unspoilt table to tests/scenes/README.md.
README_OUT=${README_OUT:-$OUT_DIR/README.md}
MIN_PSNR=${MIN_PSNR:-40}
MAX_BAD=${MAX_BAD:-0.5}
TOLERANCE=${TOLERANCE:-2/255}
STRAHL_TIMEOUT=${STRAHL_TIMEOUT:-120}
STRAHL_THREADS=${STRAHL_THREADS:-2}
POV_INCLUDE=${POV_INCLUDE:-/usr/share/povray-3.7/include}
PERTURB=$(printf '%s' "${STRAHL_CONFORMANCE_PERTURB:-}" | tr ',' ' ')
PERTURB_MODE=${STRAHL_CONFORMANCE_PERTURB_MODE:-box}
OPTS_AWK="$ROOT/tools/conformance/options.awk"
REPORT_AWK="$ROOT/tools/conformance/report.awk"
export SCENES_DIR REF_DIR

mkdir -p "$OUT_DIR" || exit 2
. "$ROOT/tools/conformance/lock.sh"
LOCK="$OUT_DIR/.conformance.lock"
lock_take "$LOCK" || { echo "0 passed, 1 failed"; exit 2; }
trap 'lock_drop "$LOCK"' EXIT
trap 'exit 2' INT TERM
results="$OUT_DIR/results.txt"
: > "$results"

if [ "${SKIP_REFERENCES:-0}" != 1 ]; then
	sh "$ROOT/tests/references.sh" "$B" 2>&1 | sed 's/^/  /'
fi

# first line of a file, cleaned for a one-line report
first_line() { sed -n '/[^[:space:]]/{s/[|]/\//g;p;q;}' "$1" 2>/dev/null | cut -c1-160; }

# read "key":value out of compare's JSON: a number, "inf", or the largest
# number of an array ([r, g, b]); prints nothing when the key is absent
json_get() { # FILE KEY...
	f=$1; shift
	for k in "$@"; do
		v=$(tr -d '\n' < "$f" | awk -v k="$k" '{
			i = index($0, "\"" k "\""); if (i == 0) exit
			s = substr($0, i + length(k) + 2); sub(/^[ \t]*:[ \t]*/, "", s)
			if (substr(s, 1, 1) == "[") {
				s = substr(s, 2, index(s, "]") - 2); n = split(s, a, /[ \t]*,[ \t]*/); m = ""
				for (j = 1; j <= n; j++) { gsub(/[" \t]/, "", a[j]); if (a[j] != "" && (m == "" || a[j] + 0 > m + 0)) m = a[j] }
				print m; exit
			}
			if (substr(s, 1, 1) == "\"") { s = substr(s, 2); print substr(s, 1, index(s, "\"") - 1); exit }
			match(s, /^[^,} \t]*/); print substr(s, 1, RLENGTH) }')
		[ -n "$v" ] && { echo "$v"; return 0; }
	done
	return 1
}

perturb() { # FILE
	case $PERTURB_MODE in
	box) w=$(identify -format '%w' "$1") && h=$(identify -format '%h' "$1") &&
		convert "$1" -fill '#ff0000' -draw "rectangle 0,0,$((w * 15 / 100)),$((h * 15 / 100))" "$1.p.png" ;;
	brighten) convert "$1" -evaluate multiply 1.04 "$1.p.png" ;;
	roll) convert "$1" -roll +1+0 "$1.p.png" ;;
	*) echo "unknown STRAHL_CONFORMANCE_PERTURB_MODE '$PERTURB_MODE'" >&2; return 1 ;;
	esac || return 1
	mv "$1.p.png" "$1"
}

wants_perturb() {
	for p in $PERTURB; do [ "$p" = all ] || [ "$p" = "$1" ] && return 0; done
	return 1
}

# status|name|psnr|bad|max_abs|min_psnr|max_bad|reason|features
record() {
	r8=$(printf "%s" "$8" | tr "|\n\t" "/  ")
	printf "%s|%s|%s|%s|%s|%s|%s|%s|%s\n" "$1" "$2" "$3" "$4" "$5" "$6" "$7" "$r8" "$9" >> "$results"
}

pass=0
fail=0
nscenes=0
for s in "$SCENES_DIR"/*.scene; do
	[ -f "$s" ] || continue
	nscenes=$((nscenes + 1))
	n=$(basename "$s" .scene)
	ref="$REF_DIR/$n.png"
	out="$OUT_DIR/$n.png"
	diff="$OUT_DIR/$n.diff.png"
	log="$OUT_DIR/$n.log"
	json="$OUT_DIR/$n.json"
	rm -f "$out" "$diff" "$json" "$log"
	features=$(awk -v want=features -f "$OPTS_AWK" "$s" | tr '|' '/')
	switches=$(awk -v want=switches -f "$OPTS_AWK" "$s")
	minp=$(awk -v want=min-psnr -f "$OPTS_AWK" "$s"); minp=${minp:-$MIN_PSNR}
	maxb=$(awk -v want=max-bad -f "$OPTS_AWK" "$s"); maxb=${maxb:-$MAX_BAD}
	reason=""
	psnr=""; bad=""; maxabs=""
	if ! head -n 1 "$s" | grep -q '^//[[:space:]]*strahl:'; then
		reason="first line is not '// strahl: <switches>'"
	elif [ -f "$REF_DIR/$n.fail" ]; then
		reason="POV-Ray failed: $(grep -m 1 -i -e 'error' "$REF_DIR/$n.fail" | tr '|' '/' | cut -c1-120)"
		[ "$reason" = "POV-Ray failed: " ] && reason="POV-Ray failed: $(first_line "$REF_DIR/$n.fail")"
	elif [ ! -s "$ref" ]; then
		reason="no reference picture ($ref)"
	elif [ ! -x "$STRAHL" ]; then
		reason="no strahl program at $STRAHL"
	else
		# shellcheck disable=SC2086 # the switches are words
		OMP_NUM_THREADS=$STRAHL_THREADS timeout "$STRAHL_TIMEOUT" "$STRAHL" render --quiet \
			"+WT$STRAHL_THREADS" "+L$POV_INCLUDE" $switches \
			-o "$out" "$s" > "$log" 2>&1
		rc=$?
		if [ "$rc" -eq 124 ]; then
			reason="strahl timed out after ${STRAHL_TIMEOUT}s"
		elif [ "$rc" -gt 128 ]; then
			reason="strahl crashed (signal $((rc - 128))): $(first_line "$log")"
		elif [ "$rc" -ne 0 ]; then
			reason="strahl exit $rc: $(first_line "$log")"
		elif [ ! -s "$out" ]; then
			reason="strahl wrote no picture"
		elif wants_perturb "$n" && ! perturb "$out"; then
			reason="could not perturb the picture"
		else
			"$STRAHL_COMPARE" compare --min-psnr "$minp" --max-bad "$maxb" --tolerance "$TOLERANCE" \
				--diff "$diff" --json "$ref" "$out" > "$json" 2>> "$log"
			crc=$?
			psnr=$(json_get "$json" psnr)
			bad=$(json_get "$json" bad_pct bad_percent bad)
			maxabs=$(json_get "$json" max_abs || true)
			# max_abs: the largest channel difference in file steps (1/255 for 8 bits)
			[ -n "$maxabs" ] && maxabs=$(awk -v v="$maxabs" 'BEGIN { if (v ~ /^[-+]?[0-9.]+([eE][-+]?[0-9]+)?$/) printf "%.0f\n", v; else print v }')
			if [ -z "$psnr" ] || [ -z "$bad" ]; then
				reason="compare gave no figures (exit $crc): $(first_line "$json") $(tail -n 1 "$log" | cut -c1-100)"
				psnr=""; bad=""
			else
				verdict=$(awk -v p="$psnr" -v b="$bad" -v minp="$minp" -v maxb="$maxb" 'BEGIN {
					lp = tolower(p); inf = (lp ~ /^[+]?inf/)
					if (!inf && p !~ /^[-+]?[0-9.]+([eE][-+]?[0-9]+)?$/) { print "bad psnr value " p; exit }
					if (b !~ /^[-+]?[0-9.]+([eE][-+]?[0-9]+)?$/) { print "bad bad_pct value " b; exit }
					r = ""
					if (!inf && p + 0 < minp + 0) r = sprintf("psnr %.2f < %s", p, minp)
					if (b + 0 > maxb + 0) r = r (r == "" ? "" : ", ") sprintf("%.3f%% pixels off > %s%%", b, maxb)
					print r }')
				if [ -n "$verdict" ]; then
					reason=$verdict
				elif [ "$crc" -ne 0 ]; then
					reason="compare exit $crc although the figures are within limits"
				fi
				# for the reports: psnr to 0.01 dB, pixels off to 0.001 %
				psnr=$(awk -v v="$psnr" 'BEGIN { if (tolower(v) ~ /inf/) print "inf"; else if (v ~ /^[-+]?[0-9.]+([eE][-+]?[0-9]+)?$/) printf "%.2f\n", v; else print v }')
				bad=$(awk -v v="$bad" 'BEGIN { if (v ~ /^[-+]?[0-9.]+([eE][-+]?[0-9]+)?$/) printf "%.3f\n", v; else print v }')
			fi
		fi
	fi
	reason=$(printf "%s" "$reason" | tr "\n\t" "  ")
	if [ -z "$reason" ]; then
		pass=$((pass + 1))
		record PASS "$n" "$psnr" "$bad" "$maxabs" "$minp" "$maxb" "" "$features"
		printf 'PASS %-24s psnr=%s bad=%s%%\n' "$n" "$psnr" "$bad"
	else
		fail=$((fail + 1))
		record FAIL "$n" "$psnr" "$bad" "$maxabs" "$minp" "$maxb" "$reason" "$features"
		if [ -n "$psnr" ]; then
			printf 'FAIL %-24s psnr=%s bad=%s%%  %s\n' "$n" "$psnr" "$bad" "$reason"
		else
			printf 'FAIL %-24s %s\n' "$n" "$reason"
		fi
	fi
done

if [ "$nscenes" -eq 0 ]; then
	fail=$((fail + 1))
	echo "FAIL (no scenes)           no *.scene files in $SCENES_DIR"
	record FAIL "(none)" "" "" "" "" "" "no scenes in $SCENES_DIR" ""
fi

# the report page and the coverage table
refrel=$(awk -v a="$REF_DIR" -v b="$OUT_DIR" 'BEGIN {
	# relative path from b to a (both absolute)
	na = split(a, pa, "/"); nb = split(b, pb, "/"); i = 1
	while (i <= na && i <= nb && pa[i] == pb[i]) i++
	r = ""; for (j = i; j <= nb; j++) if (pb[j] != "") r = r "../"
	for (j = i; j <= na; j++) r = r pa[j] (j < na ? "/" : "")
	print (r == "" ? "." : r) }')
stamp=$(date -u '+%Y-%m-%d %H:%M UTC')
# worst first: failures without figures, failures, passes; low PSNR first
awk -F'|' '{ k = ($1 == "PASS") ? 2 : ($3 == "" ? 0 : 1)
	p = (tolower($3) ~ /inf/) ? 1e9 : ($3 == "" ? -1 : $3 + 0)
	printf "%d|%.6f|%.6f|%s\n", k, p, -($4 + 0), $0 }' "$results" |
	sort -t'|' -k1,1n -k2,2g -k3,3g -k5,5 | cut -d'|' -f4- |
	awk -F'|' -v mode=html -v refrel="$refrel" -v stamp="$stamp" -f "$REPORT_AWK" > "$OUT_DIR/index.html.tmp" &&
	mv "$OUT_DIR/index.html.tmp" "$OUT_DIR/index.html"
if [ "$README_OUT" != none ]; then
	sort -t'|' -k2,2 "$results" |
		awk -F'|' -v mode=md -v stamp="$stamp" -v tol="$TOLERANCE" -f "$REPORT_AWK" > "$README_OUT.tmp" &&
		mv "$README_OUT.tmp" "$README_OUT"
fi
echo "report: $OUT_DIR/index.html"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
