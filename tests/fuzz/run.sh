#!/bin/sh
# run.sh HARNESS SECONDS [LIBFUZZER-FLAG...] - one libFuzzer run of
# build/fuzz/fuzz_HARNESS (lower or render) for SECONDS seconds, as make fuzz
# and make fuzz-long run it; run.sh --seeds-only only makes the seeds.
#
# Seeds (build/fuzz/seeds, remade each run): every scene, .pov and .inc file
# under tests/ and examples/, the regressions, and POV-Ray's sample scenes
# with their .inc files (SAMPLES_DIR, default /usr/share/povray-3.7/scenes).
# Those .inc files are copied into build/fuzz/inc, which is STRAHL_PATH, so
# "#include" in a seed finds what it names.  The corpus (build/fuzz/corpus/HARNESS) is kept between runs;
# crashes, timeouts and leaks go to build/fuzz/artifacts/.  The run's
# directory is build/fuzz/run (what #fopen writes lands there); the log is
# build/fuzz/logs/HARNESS.log (with -jobs=N also build/fuzz/run/fuzz-*.log).
#
# At the end: the executions of this run and the running total (the
# "total:" line of tests/fuzz/TOTAL.md plus this run).  Environment: FUZZ_B
# (the build folder, build), FUZZ_LOG (the log), FUZZ_MAX_LEN (libFuzzer's -max_len, 16384:
# longer seeds are cut there), SAMPLES_DIR.
set -u
B=${FUZZ_B:-build}
top=$(pwd)
case $B in /*) ;; *) B=$top/$B ;; esac
samples=${SAMPLES_DIR:-/usr/share/povray-3.7/scenes}

seeds=$B/fuzz/seeds
rm -rf "$seeds" && mkdir -p "$seeds" || exit 3
# seed-<path with / as __>
# (one sed for all the names: a process or two a file took minutes at nice 19)
copy_as() { # PREFIX FOLDER: copies each file named on stdin (below FOLDER)
	sed 'p; s|/|__|g' | while IFS= read -r f && IFS= read -r n; do
		cp "$2/$f" "$seeds/$1$n"
	done
}
{ find tests examples -type f \( -name '*.scene' -o -name '*.pov' -o -name '*.inc' \)
  find tests/fuzz/regressions -type f; } | LC_ALL=C sort | copy_as seed- .
# the files the seeds include from their own folders, copied into one folder
# for STRAHL_PATH (each #include tries every folder on it: 45 of them were a
# twentieth of the harness's time in stat)
inc=$B/fuzz/inc
rm -rf "$inc" && mkdir -p "$inc" || exit 3
find tests examples -type f -name '*.inc' -exec cp {} "$inc/" \;
if [ -d "$samples" ]; then
	(cd "$samples" && find -L . -type f \( -name '*.pov' -o -name '*.inc' \)) | sed 's|^\./||' |
		LC_ALL=C sort | copy_as pov- "$samples"
	find -L "$samples" -type f -name '*.inc' -exec cp {} "$inc/" \;
fi
incpath=$inc
[ "${1:-}" = --seeds-only ] && exit 0

if [ $# -lt 2 ]; then
	echo "usage: sh tests/fuzz/run.sh lower|render SECONDS [LIBFUZZER-FLAG...]" >&2
	exit 2
fi
h=$1 secs=$2
shift 2
bin=$B/fuzz/fuzz_$h
[ -x "$bin" ] || { echo "fuzz: $bin is not built (make $B/fuzz/fuzz_$h)" >&2; exit 3; }
mkdir -p "$B/fuzz/corpus/$h" "$B/fuzz/artifacts" "$B/fuzz/logs" "$B/fuzz/run" || exit 3
log=${FUZZ_LOG:-$B/fuzz/logs/$h.log}
case $log in /*) ;; *) log=$top/$log ;; esac
rm -f "$B/fuzz/run"/fuzz-*.log
echo "fuzz: $h for $secs s (corpus $B/fuzz/corpus/$h, log $log)"
(cd "$B/fuzz/run" && STRAHL_PATH=$incpath "$bin" -max_total_time="$secs" -timeout=10 \
	-rss_limit_mb=2048 -max_len="${FUZZ_MAX_LEN:-16384}" -dict="$top/tests/fuzz/sdl.dict" \
	-artifact_prefix="$B/fuzz/artifacts/" -print_final_stats=1 -entropic_scale_per_exec_time=1 "$@" \
	"$B/fuzz/corpus/$h" "$seeds") >"$log" 2>&1
rc=$?
tail -n 25 "$log"
for l in "$B/fuzz/run"/fuzz-*.log; do [ -f "$l" ] && cat "$l" >>"$log"; done
runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | awk '{ s += $1 } END { print s + 0 }')
# -fork=N prints no final statistics: its last "#EXECS: cov: ..." line counts them
[ "$runs" = 0 ] && runs=$(sed -n 's/^#\([0-9]*\): cov:.*/\1/p' "$log" | tail -n 1) && runs=${runs:-0}
before=$(sed -n 's/^total: *\([0-9]*\).*/\1/p' "$top/tests/fuzz/TOTAL.md" 2>/dev/null | tail -n 1)
echo "fuzz: $h: $runs executions in this run; running total $(( ${before:-0} + runs ))" \
	"(tests/fuzz/TOTAL.md: ${before:-0})"
[ -n "$(ls "$B/fuzz/artifacts" 2>/dev/null)" ] && echo "fuzz: findings in $B/fuzz/artifacts:" &&
	ls "$B/fuzz/artifacts" | sed 's/^/  /'
exit $rc
