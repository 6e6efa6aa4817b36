#!/bin/sh
# lower_signals.sh - SIGTERM and SIGINT while a scene is being lowered
# (issue #21): lowering looks at the interrupt flag as the render does (every
# 1024 objects and inside the BVH build), so strahl stops within a fraction
# of the lowering's time with 128 + the signal's number and writes nothing.
# Before, the signal waited for the whole lowering (seconds for 500k
# spheres). A calibration run (--stats) gives the parse and lowering times;
# the signal is aimed 30% into the lowering and must end strahl within 20%
# of the lowering's time (at least 0.3 s). A try whose signal landed in the
# parse (the front end's own "error: interrupted") is repeated later, one
# that came after the end (exit 0) earlier; of up to 3 tries that landed,
# one must stop in time.
. "$(dirname "$0")/lib/prelude.sh"
[ -x "$STRAHL" ] || { echo "no strahl binary at $STRAHL" >&2; exit 1; }
cd "$T" || exit 1
printf '#for (I, 0, 499999) sphere { <mod(I,100), div(I,100)/100, I/1000>, 0.3 } #end\n' > many.pov
now() { date +%s.%N; }
t0=$(now)
"$STRAHL" render --stats -W 8 -H 8 -o cal.png many.pov 2>cal.txt || { fail "calibration run: $(cat cal.txt)"; exit 1; }
t1=$(now)
parse=$(awk '$1 == "parse" { print $2 }' cal.txt)
lower=$(awk '$1 == "lower" { print $2 }' cal.txt)
[ -n "$parse" ] && [ -n "$lower" ] || { fail "no parse/lower times in --stats: $(cat cal.txt)"; exit 1; }
# the process's start-up and exit beyond parse + lower + render
startup=$(awk -v a="$t0" -v b="$t1" -v p="$parse" -v l="$lower" 'BEGIN { s = (b - a) - p - l; print (s > 0 ? s / 2 : 0) }')
at=$(awk -v s="$startup" -v p="$parse" -v l="$lower" 'BEGIN { printf "%.3f", s + p + 0.3 * l }')
step=$(awk -v l="$lower" 'BEGIN { printf "%.3f", 0.15 * l }')
limit=$(awk -v l="$lower" 'BEGIN { x = 0.2 * l; printf "%.3f", (x < 0.3 ? 0.3 : x) }')
echo "parse ${parse} s, lower ${lower} s: signal at ${at} s, must stop within ${limit} s"
for sig in TERM INT; do
	want=143; [ $sig = INT ] && want=130
	ok=0; tries=0; landed=0; last="no try landed in the lowering"; t=$at
	while [ $ok = 0 ] && [ $tries -lt 8 ] && [ $landed -lt 3 ]; do
		tries=$((tries + 1))
		rm -f out.png
		"$STRAHL" render -W 8 -H 8 -o out.png many.pov 2>err &
		pid=$!
		sleep "$t"
		s0=$(now)
		kill -s $sig $pid 2>/dev/null
		wait $pid; rc=$?
		s1=$(now)
		took=$(awk -v a="$s0" -v b="$s1" 'BEGIN { printf "%.3f", b - a }')
		if [ "$rc" = 0 ]; then # after the end: earlier
			t=$(awk -v t="$t" -v d="$step" 'BEGIN { printf "%.3f", t - d }'); continue
		fi
		if grep -qF "error: interrupted" err; then # in the parse: later
			t=$(awk -v t="$t" -v d="$step" 'BEGIN { printf "%.3f", t + d }'); continue
		fi
		landed=$((landed + 1))
		last="try $tries (signal at $t s): exit $rc after ${took} s ($(cat err))"
		[ "$rc" = $want ] || { fail "SIG$sig during lowering: $last, want exit $want"; break; }
		[ ! -e out.png ] || { fail "SIG$sig during lowering: a picture was written"; break; }
		grep -qF "interrupted; 'out.png' was not written" err || { fail "SIG$sig during lowering: no message"; break; }
		awk -v t="$took" -v l="$limit" 'BEGIN { exit !(t <= l) }' && ok=1
	done
	if [ $ok = 1 ]; then echo "ok   SIG$sig during lowering: $last"; else fail "SIG$sig during lowering: $last (limit ${limit} s)"; fi
done
[ $fails -eq 0 ]
