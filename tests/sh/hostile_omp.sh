#!/bin/sh
# The render threads cannot start: libgomp prints its own line and calls
# exit(1) from inside the parallel construct; strahl must still exit 3 (out
# of memory) with its own message and write no picture.
#   1. OMP_STACKSIZE=1G with 4 threads under `ulimit -v` 3 GB: no thread stack
#      can be mapped, while the process itself starts;
#   2. --threads 64 under the lowest of a few `ulimit -v` limits at which the
#      process still starts (64 default stacks no longer fit);
#   3. the normal path: the same renders without a limit exit 0 with a
#      picture, with 64 threads and with 1.
# When neither limit produces the failure on this machine (a libgomp that
# reserves stacks lazily, say), it says SKIP for that part and still checks
# the normal path.
. "$(dirname "$0")/lib/prelude.sh"
# a sanitizer build reserves terabytes of shadow memory at start (no ulimit -v)
if grep -q __asan_init "$STRAHL" 2>/dev/null; then
	echo "hostile_omp: SKIP the limits for a sanitizer build ($STRAHL)"
	NOLIMIT=1
else
	NOLIMIT=0
fi
MSG="strahl: error: cannot start the render threads (out of memory); try --threads 1"

printf 'camera { location -3*z look_at 0 }\nlight_source { <2, 4, -3> color rgb 1 }\nsphere { 0, 1 pigment { rgb <1, 0.5, 0.2> } }\n' > "$T/one.scene"
# 256 x 256 in 32-pixel blocks: 64 blocks, so 64 threads are asked for
render() { # threads -> runs strahl in $T, sets rc and out
	out=$(cd "$T" && timeout 60 "$STRAHL" render --quiet --threads "$1" -W 256 -H 256 -o o.png one.scene 2>&1)
	rc=$?
}

# ---- 3 first: the normal path ----------------------------------------------------
for th in 64 1; do
	rm -f "$T/o.png"
	render "$th"
	[ "$rc" = 0 ] || fail "--threads $th without a limit: exit $rc: $out"
	[ -s "$T/o.png" ] || fail "--threads $th without a limit: no picture"
	printf '%s' "$out" | grep -q 'libgomp\|error' && fail "--threads $th without a limit: said '$out'"
done

# check_failed WHAT: the last render must be the thread-start failure
check_failed() {
	[ "$rc" = 3 ] || fail "$1: exit $rc (want 3): $out"
	printf '%s\n' "$out" | grep -qxF -- "$MSG" || fail "$1: no '$MSG' in: $out"
	[ ! -e "$T/o.png" ] || fail "$1: left a picture"
}

produced=0
if [ "$NOLIMIT" = 0 ]; then
	# ---- 1. stacks of 1 GB ---------------------------------------------------------
	rm -f "$T/o.png"
	out=$( (ulimit -v 3000000 && cd "$T" && OMP_STACKSIZE=1G timeout 60 "$STRAHL" render --quiet \
		--threads 4 -W 256 -H 256 -o o.png one.scene) 2>&1); rc=$?
	if [ "$rc" = 0 ]; then
		echo "hostile_omp: SKIP OMP_STACKSIZE=1G under ulimit -v 3000000: the threads started"
		rm -f "$T/o.png"
	else
		check_failed "OMP_STACKSIZE=1G --threads 4 under ulimit -v 3000000"
		produced=$((produced + 1))
	fi
	# ---- 2. 64 default stacks --------------------------------------------------------
	hit=0
	for kb in 250000 300000 350000 400000 450000; do
		rm -f "$T/o.png"
		out=$( (ulimit -v "$kb" && cd "$T" && timeout 60 "$STRAHL" render --quiet --threads 64 \
			-W 256 -H 256 -o o.png one.scene) 2>&1); rc=$?
		# too little to start at all: the ordinary out-of-memory path
		if [ "$rc" = 3 ] && ! printf '%s' "$out" | grep -qF -- "$MSG"; then
			printf '%s' "$out" | grep -q "out of memory" ||
				fail "ulimit -v $kb --threads 64: exit 3 without 'out of memory': $out"
			continue
		fi
		if [ "$rc" = 0 ]; then
			rm -f "$T/o.png"
			break
		fi
		check_failed "--threads 64 under ulimit -v $kb"
		hit=1
		produced=$((produced + 1))
		break
	done
	[ "$hit" = 1 ] || echo "hostile_omp: SKIP --threads 64 under ulimit -v: no limit tried stopped the threads only"
fi
[ "$produced" = 0 ] && echo "hostile_omp: SKIP the thread-start failure could not be produced here; normal path checked"
[ "$fails" = 0 ] || exit 1
echo "hostile_omp: ok ($produced failure modes produced)"
