#!/bin/sh
# strahl-mpi under mpirun: the picture byte for byte as strahl render's at 1,
# 2 and 3 ranks with 1 and 2 threads, anti-aliasing off and on (methods 1
# and 2), a region, an animation (whole frames per rank, and tiles when there
# are fewer frames than ranks); a scene error on every rank, on one rank and
# in one frame (one message, no file); a killed rank and SIGTERM to the launcher (non-zero
# status, the old file intact, no temporary file left).  The bootstrap
# installs Open MPI: without it this test fails.
set -u
cd "$ROOT"
SM="$ROOT/$B/strahl-mpi"
fail() { echo "FAIL: $*"; exit 1; }
[ -x "$SM" ] || fail "$B/strahl-mpi was not built (Open MPI's libopenmpi-dev missing? tools/bootstrap.sh installs it)"
command -v mpirun >/dev/null 2>&1 || fail "mpirun missing (openmpi-bin; tools/bootstrap.sh installs it)"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
T=$(mktemp -d "${TMPDIR:-/tmp}/strahl-mpi.XXXXXX")
trap 'rm -rf "$T"' EXIT
mpi() { np=$1; shift; mpirun --oversubscribe --allow-run-as-root -np "$np" "$@"; }

# ---- byte identity ----------------------------------------------------------
# each anti-aliasing mode at 1, 2 and 3 ranks, 1 and 2 threads (mpirun starts
# in about a second: not every combination)
S=examples/showcase.scene
SIZE="-W 160 -H 120"
AA1="+A0.1 +AM1 +BS16"
AA2="+A0.05 +AM2 +R3"
REG="+SC0.2 +EC0.7 +SR13 +ER101"
k=0
for aa in "" "$AA1" "$AA2" "$AA1 $REG"; do
	"$STRAHL" render --quiet --stats $SIZE $aa -o "$T/ref$k.png" "$S" 2> "$T/ref$k.stats" || fail "strahl render $aa"
	k=$((k + 1))
done
camera_rays() { awk '$1 == "camera" && $2 == "rays" { print $3 }' "$1"; }
for k in 1 2; do
	cmp -s "$T/ref$k.png" "$T/ref0.png" && fail "anti-aliasing $k changes nothing: the test would not see its tiles"
done
# ref ranks threads
for c in "0 1 1" "0 2 2" "0 3 1" "1 1 2" "1 2 1" "1 3 2" "2 2 2" "2 3 1" "3 3 1"; do
	set -- $c
	case $1 in 0) aa= ;; 1) aa=$AA1 ;; 2) aa=$AA2 ;; 3) aa="$AA1 $REG" ;; esac
	rm -f "$T/m.png"
	mpi $2 "$SM" render --quiet --stats $SIZE $aa --threads $3 -o "$T/m.png" "$S" 2> "$T/stats" ||
		fail "strahl-mpi -np $2 --threads $3 '$aa' failed: $(cat "$T/stats")"
	cmp -s "$T/ref$1.png" "$T/m.png" || fail "-np $2 --threads $3 '$aa': not strahl render's picture"
	# the ranks were there: the summary counts every rank's threads
	grep -q "on $(($2 * $3)) thread" "$T/stats" || fail "-np $2 --threads $3: $(cat "$T/stats")"
	# tiles of whole blocks: no block traced twice, every ray counted once
	[ "$(camera_rays "$T/stats")" = "$(camera_rays "$T/ref$1.stats")" ] ||
		fail "-np $2 --threads $3 '$aa': $(camera_rays "$T/stats") camera rays, strahl render $(camera_rays "$T/ref$1.stats")"
done

# ---- animation ----------------------------------------------------------------
cat > "$T/anim.pov" <<'EOF'
#version 3.7;
camera { location <0, 1, -4> look_at 0 }
light_source { <3, 5, -4> color rgb 1 }
sphere { <clock * 2 - 1, 0, 0>, 0.7 pigment { rgb <1, clock, 0.2> } }
plane { y, -1 pigment { checker rgb 1 rgb 0.2 } }
EOF
mkdir "$T/ref" "$T/mf" "$T/mt"
"$STRAHL" render --quiet --stats -W 64 -H 48 +A0.1 +KFI1 +KFF5 -o "$T/ref/a.png" "$T/anim.pov" 2> "$T/ref.stats" ||
	fail "strahl render animation"
mpi 2 "$SM" render --quiet --stats -W 64 -H 48 +A0.1 +KFI1 +KFF5 -o "$T/mf/a.png" "$T/anim.pov" 2> "$T/mf.stats" ||
	fail "strahl-mpi animation, 5 frames on 2 ranks"
# the summary adds up the frames of both ranks
grep -q "(64x48, 5 frames)" "$T/mf.stats" || fail "frames per rank, summary: $(cat "$T/mf.stats")"
[ "$(camera_rays "$T/mf.stats")" = "$(camera_rays "$T/ref.stats")" ] ||
	fail "frames per rank: $(camera_rays "$T/mf.stats") camera rays, strahl render $(camera_rays "$T/ref.stats")"
mpi 3 "$SM" render --quiet -W 64 -H 48 +A0.1 +KFI1 +KFF5 +SF2 +EF3 -o "$T/mt/a.png" "$T/anim.pov" ||
	fail "strahl-mpi animation, 2 frames on 3 ranks"
for f in 1 2 3 4 5; do
	cmp -s "$T/ref/a$f.png" "$T/mf/a$f.png" || fail "frame $f (frames per rank) differs from strahl render's"
done
[ "$(ls "$T/mt")" = "$(printf 'a2.png\na3.png')" ] || fail "+SF2 +EF3 on 3 ranks wrote: $(ls "$T/mt")"
for f in 2 3; do
	cmp -s "$T/ref/a$f.png" "$T/mt/a$f.png" || fail "frame $f (tiles) differs from strahl render's"
done

# ---- a scene error --------------------------------------------------------------
printf 'sphere { 0, 1 pigment { rgb 1 }\nbox { 0 }\n' > "$T/bad.pov"
echo old > "$T/out.png"
err=$(mpi 3 "$SM" render --quiet -W 32 -H 32 -o "$T/out.png" "$T/bad.pov" 2>&1); rc=$?
[ $rc -ne 0 ] || fail "a scene error on every rank: exit 0"
n=$(printf '%s\n' "$err" | grep -c 'bad.pov:2:1: error:')
[ "$n" = 1 ] || fail "a scene error on 3 ranks printed $n times (want once): $err"
[ "$(cat "$T/out.png")" = old ] || fail "a scene error replaced the output file"
# only rank 1 lacks OK (mpirun's MPMD form gives the ranks different arguments)
printf '#ifndef (OK) #error "this rank was not given OK" #end\nsphere { 0, 1 pigment { rgb 1 } }\n' > "$T/one.pov"
err=$(mpirun --oversubscribe --allow-run-as-root -np 1 "$SM" render --quiet -W 32 -H 32 -DOK=1 -o "$T/out.png" \
	"$T/one.pov" : -np 1 "$SM" render --quiet -W 32 -H 32 -o "$T/out.png" "$T/one.pov" 2>&1); rc=$?
[ $rc -ne 0 ] || fail "a scene error on rank 1: exit 0"
printf '%s\n' "$err" | grep -q "one.pov:1:14: error: #error: this rank was not given OK" ||
	fail "the scene error on rank 1 is not shown: $err"
printf '%s\n' "$err" | grep -q "strahl-mpi: error: rank 1 could not compile '.*one.pov', which rank 0 compiled; nothing was written" ||
	fail "no closing message for the error on rank 1: $err"
[ "$(cat "$T/out.png")" = old ] || fail "a scene error on rank 1 replaced the output file"
# an error in frame 3 of 5 (frames per rank): the queue stops, frame 3 is
# not written, the message names the frame
printf '#if (frame_number = 3) #error "frame three" #end\nsphere { 0, 1 pigment { rgb 1 } }\n' > "$T/f3.pov"
mkdir "$T/f3"
err=$(mpi 2 "$SM" render --quiet -W 32 -H 32 +KFI1 +KFF5 -o "$T/f3/f.png" "$T/f3.pov" 2>&1); rc=$?
[ $rc -ne 0 ] || fail "an error in frame 3: exit 0"
printf '%s\n' "$err" | grep -q "strahl-mpi: error: frame 3 failed on rank [01]; [0-4] of 5 frames written" ||
	fail "an error in frame 3: $err"
[ "$(printf '%s\n' "$err" | grep -c 'error: #error: frame three')" = 1 ] || fail "frame 3's error not said once: $err"
[ ! -e "$T/f3/f3.png" ] || fail "the failed frame 3 was written"
# a usage error is said once
err=$(mpi 3 "$SM" render --no-such-option "$T/anim.pov" 2>&1); rc=$?
[ $rc -ne 0 ] || fail "an unknown option: exit 0"
[ "$(printf '%s\n' "$err" | grep -c "unknown option '--no-such-option'")" = 1 ] || fail "usage error not said once: $err"

# ---- a killed rank, SIGTERM to the launcher ----------------------------------------
sh tools/bench/grid.sh 100 > "$T/grid.pov" || fail "tools/bench/grid.sh"
# far longer than the 2 s before the kill on any machine (37 rays a pixel)
SLOW="--quiet --threads 1 -W 1024 -H 768 +A0 +AM1 +R6"
# the pid of rank $2 of the mpirun $1, once it runs (empty after 10 s)
rank_pid() {
	k=0
	while [ $k -lt 100 ]; do
		for p in $(pgrep -P "$1" 2>/dev/null); do
			if tr '\0' '\n' < /proc/$p/environ 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$2"; then
				echo "$p"; return 0
			fi
		done
		sleep 0.1; k=$((k + 1))
	done
}
echo old > "$T/out.png"
mpirun --oversubscribe --allow-run-as-root -np 2 "$SM" render $SLOW -o "$T/out.png" "$T/grid.pov" > "$T/kill.log" 2>&1 &
mp=$!
r1=$(rank_pid $mp 1)
[ -n "$r1" ] || { kill $mp; fail "rank 1 never started"; }
sleep 2
kill -KILL "$r1"
wait $mp; rc=$?
[ $rc -ne 0 ] || fail "a killed rank: exit 0"
grep -q "rank 1 .*exited on signal 9 (Killed)" "$T/kill.log" || fail "no message naming the killed rank: $(cat "$T/kill.log")"
[ "$(cat "$T/out.png")" = old ] || fail "a killed rank: the output file was replaced"
ls -a "$T" | grep -q '\.tmp' && fail "a killed rank left a temporary file: $(ls -a "$T")"

mpirun --oversubscribe --allow-run-as-root -np 2 "$SM" render $SLOW -o "$T/out.png" "$T/grid.pov" > "$T/term.log" 2>&1 &
mp=$!
[ -n "$(rank_pid $mp 1)" ] || { kill $mp; fail "rank 1 never started"; }
sleep 2
kill -TERM $mp
wait $mp; rc=$?
[ $rc -ne 0 ] || fail "SIGTERM: exit 0"
grep -q "strahl-mpi: interrupted; '.*out.png' was not written" "$T/term.log" || fail "SIGTERM: $(cat "$T/term.log")"
[ "$(cat "$T/out.png")" = old ] || fail "SIGTERM: the output file was replaced"
ls -a "$T" | grep -q '\.tmp' && fail "SIGTERM left a temporary file: $(ls -a "$T")"
# a signal to the one rank: 128 + its number, as strahl (it was 130 for every signal)
for sw in "TERM 143" "INT 130"; do
	sig=${sw% *} want=${sw#* }
	mpirun --oversubscribe --allow-run-as-root -np 1 "$SM" render $SLOW -o "$T/out.png" "$T/grid.pov" > "$T/sig.log" 2>&1 &
	mp=$!
	r0=$(rank_pid $mp 0)
	[ -n "$r0" ] || { kill $mp; fail "rank 0 never started"; }
	sleep 2
	kill -$sig "$r0"
	wait $mp; rc=$?
	[ $rc = $want ] || fail "SIG$sig to the rank: exit $rc, not $want ($(cat "$T/sig.log"))"
done
# ---- SIGTERM while the scene is lowered -------------------------------------------
# The rank lowers with the interrupt flag as strahl render does (issue #21): a
# SIGTERM aimed 30% into the lowering ends the rank within 20% of the lowering's
# time (at least 0.3 s); before, it waited for the whole lowering.  The times
# come from a calibration run of strahl render --stats (the same lowering); a
# try whose signal landed in the parse or after the lowering is repeated.
printf '#for (I, 0, 499999) sphere { <mod(I,100), div(I,100)/100, I/1000>, 0.3 } #end\n' > "$T/many.pov"
"$ROOT/$B/strahl" render --stats -W 8 -H 8 -o "$T/cal.png" "$T/many.pov" 2>"$T/cal.txt" || fail "calibration: $(cat "$T/cal.txt")"
parse=$(awk '$1 == "parse" { print $2 }' "$T/cal.txt")
lower=$(awk '$1 == "lower" { print $2 }' "$T/cal.txt")
[ -n "$parse" ] && [ -n "$lower" ] || fail "no parse/lower times in --stats: $(cat "$T/cal.txt")"
at=$(awk -v p="$parse" -v l="$lower" 'BEGIN { printf "%.3f", p + 0.3 * l }')
step=$(awk -v l="$lower" 'BEGIN { printf "%.3f", 0.15 * l }')
limit=$(awk -v l="$lower" 'BEGIN { x = 0.2 * l; printf "%.3f", (x < 0.3 ? 0.3 : x) }')
now() { date +%s.%N; }
ok=0 tries=0 landed=0 last="no try landed in the lowering" t=$at
while [ $ok = 0 ] && [ $tries -lt 8 ] && [ $landed -lt 3 ]; do
	tries=$((tries + 1))
	rm -f "$T/many.png"
	mpirun --oversubscribe --allow-run-as-root -np 1 "$SM" render --threads 1 -W 8 -H 8 -o "$T/many.png" \
		"$T/many.pov" > "$T/low.log" 2>&1 &
	mp=$!
	r0=$(rank_pid $mp 0)
	[ -n "$r0" ] || { kill $mp; fail "rank 0 never started"; }
	sleep "$t"
	s0=$(now)
	kill -TERM "$r0" 2>/dev/null
	while [ -d "/proc/$r0" ] && [ "$(awk '{ print $3 }' "/proc/$r0/stat" 2>/dev/null)" != Z ]; do sleep 0.01; done
	s1=$(now)
	wait $mp; rc=$?
	took=$(awk -v a="$s0" -v b="$s1" 'BEGIN { printf "%.3f", b - a }')
	if [ "$rc" = 0 ]; then t=$(awk -v t="$t" -v d="$step" 'BEGIN { printf "%.3f", t - d }'); continue; fi
	if grep -qF "error: interrupted" "$T/low.log"; then t=$(awk -v t="$t" -v d="$step" 'BEGIN { printf "%.3f", t + d }'); continue; fi
	# killed before its handlers were in place (MPI's start): later
	grep -qF "interrupted; '$T/many.png' was not written" "$T/low.log" ||
		{ t=$(awk -v t="$t" -v d="$step" 'BEGIN { printf "%.3f", t + d }'); continue; }
	landed=$((landed + 1))
	last="try $tries (signal at $t s): exit $rc, the rank ended ${took} s after the signal"
	[ ! -e "$T/many.png" ] || fail "SIGTERM during lowering: a picture was written"
	awk -v t="$took" -v l="$limit" 'BEGIN { exit !(t <= l) }' && ok=1
done
[ $ok = 1 ] || fail "SIGTERM during the rank's lowering (parse $parse s, lower $lower s): $last (limit $limit s)"
echo "ok   SIGTERM during the rank's lowering: $last"
echo "mpi: ok"
