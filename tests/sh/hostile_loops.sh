#!/bin/sh
# Nested loops each under the per-loop limit (--max-iterations) would
# multiply: the budget of all loops together (--max-total-iterations, by
# default 10 times the per-loop limit) stops them, located at the loop that
# spent the last pass.  (This was tests/hostile/loops_nested_total.scene at
# the default limits: 100 million passes, past its 20 s under a sanitizer
# build; the rule is the same at a per-loop limit of 1,000.)  The default
# per-loop limit itself: tests/hostile/loop_forever.scene.
. "$(dirname "$0")/lib/prelude.sh"

printf '%s\n' '// nested loops' '#for (I, 1, 900)' '	#for (J, 1, 900)' '	#end' '#end' 'sphere { 0, 1 }' > "$T/n.scene"
out=$(cd "$T" && timeout 60 "$STRAHL" check --max-iterations 1000 n.scene 2>&1); rc=$?
[ "$rc" = 1 ] || fail "nested loops: exit $rc"
printf '%s\n' "$out" | grep -qF "n.scene:3:2: error: #for loop: the loops of this scene exceeded 10000 iterations in total (raise it with --max-total-iterations)" ||
	fail "nested loops, the default total (10 x --max-iterations): $out"
# each loop alone is under the per-loop limit: 900 x 10 passes are fine
printf '%s\n' '#for (I, 1, 900)' '	#for (J, 1, 10)' '	#end' '#end' 'sphere { 0, 1 }' > "$T/ok.scene"
out=$(cd "$T" && "$STRAHL" check --max-iterations 1000 ok.scene 2>&1) || fail "9,000 passes under a total of 10,000: $out"
# an explicit total replaces the default
out=$(cd "$T" && "$STRAHL" check --max-iterations 1000 --max-total-iterations 20000 ok.scene 2>&1) ||
	fail "an explicit total: $out"
out=$(cd "$T" && "$STRAHL" check --max-iterations 1000 --max-total-iterations 5000 ok.scene 2>&1)
printf '%s\n' "$out" | grep -qF "exceeded 5000 iterations in total" || fail "a total of 5000: $out"
[ $fails -eq 0 ] && echo "hostile_loops: ok"
[ $fails -eq 0 ]
