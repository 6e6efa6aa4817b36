#!/bin/sh
# check.sh - run every test suite and print one closing "N passed, N failed".
#   sh tests/check.sh BUILD_DIR
# Suites: cmocka unit programs, golden diagnostics (tests/diag), hostile
# input (tests/hostile), shell tests (tests/sh), conformance against POV-Ray.
set -u
B=${1:-build}
ROOT=$(pwd)
STRAHL="$ROOT/$B/strahl"
export STRAHL ROOT B
pass=0
fail=0
failed_names=""
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); failed_names="$failed_names $1"; echo "FAIL: $1"; }

echo "== unit tests"
for t in "$B"/tests/test_*; do
	[ -x "$t" ] || continue
	out=$("$t" 2>&1); rc=$?
	np=$(printf '%s\n' "$out" | sed -n 's/^\[  PASSED  \] \([0-9]*\) test.*/\1/p' | tail -n 1)
	nf=$(printf '%s\n' "$out" | sed -n 's/^\[  FAILED  \] \([0-9]*\) test.*/\1/p' | tail -n 1)
	np=${np:-0}; nf=${nf:-0}
	if [ "$rc" -ne 0 ] && [ "$nf" -eq 0 ]; then nf=1; fi
	pass=$((pass + np)); fail=$((fail + nf))
	if [ "$nf" -ne 0 ]; then
		printf '%s\n' "$out" | grep -E 'FAILED|ERROR|error|Failure' | head -n 20
		failed_names="$failed_names $(basename "$t")"
		echo "FAIL: $(basename "$t") ($np passed, $nf failed)"
	else
		echo "ok: $(basename "$t") ($np tests)"
	fi
done

echo "== diagnostics (tests/diag)"
for s in tests/diag/*.scene; do
	[ -f "$s" ] || continue
	n=$(basename "$s" .scene)
	want_rc=1
	[ -f "tests/diag/$n.status" ] && want_rc=$(cat "tests/diag/$n.status")
	got=$(cd tests/diag && "$STRAHL" check "$n.scene" 2>&1 >/dev/null); rc=$?
	if [ "$rc" = "$want_rc" ] && [ "$got" = "$(cat "tests/diag/$n.err" 2>/dev/null)" ]; then
		ok
	else
		bad "diag/$n"
		echo "  exit $rc (want $want_rc); got:"; printf '%s\n' "$got" | sed 's/^/  | /' | head -n 12
	fi
done

echo "== hostile input (tests/hostile)"
for s in tests/hostile/*.scene; do
	[ -f "$s" ] || continue
	n=$(basename "$s" .scene)
	# first line: // expect: STATUS MESSAGE-SUBSTRING
	exp=$(sed -n '1s|^// expect: ||p' "$s")
	want_rc=${exp%% *}; want_msg=${exp#* }
	got=$(cd tests/hostile && timeout 20 "$STRAHL" render --quiet -W 16 -H 12 -o "$ROOT/$B/hostile-$n.png" "$n.scene" 2>&1 >/dev/null); rc=$?
	if [ "$rc" = "$want_rc" ] && { [ -z "$want_msg" ] || printf '%s' "$got" | grep -qF -- "$want_msg"; }; then
		ok
	else
		bad "hostile/$n"; echo "  exit $rc (want $want_rc, message '$want_msg'); got:"
		printf '%s\n' "$got" | head -n 6 | sed 's/^/  | /'
	fi
done

echo "== fuzz regressions (tests/fuzz/regressions)"
for f in tests/fuzz/regressions/*; do
	[ -f "$f" ] || continue
	if timeout 30 "$B/tests/fuzz_replay" "$f" >/dev/null 2>&1; then ok; else
		bad "fuzz/$(basename "$f") (exit $?)"; fi
done

echo "== shell tests (tests/sh)"
for t in tests/sh/*.sh; do
	[ -f "$t" ] || continue
	if out=$(sh "$t" 2>&1); then ok; echo "ok: $(basename "$t")"; else
		bad "sh/$(basename "$t")"; printf '%s\n' "$out" | tail -n 15 | sed 's/^/  | /'; fi
done

echo "== numerics (tests/numerics)"
for t in tests/numerics/*.sh; do
	[ -f "$t" ] || continue
	if out=$(sh "$t" 2>&1); then ok; echo "ok: numerics/$(basename "$t")"; else
		bad "numerics/$(basename "$t")"; printf '%s\n' "$out" | grep -v '^ok' | tail -n 15 | sed 's/^/  | /'; fi
done

if [ -f tests/conformance.sh ]; then
	echo "== conformance against POV-Ray"
	out=$(sh tests/conformance.sh "$B" 2>&1); rc=$?
	printf '%s\n' "$out"
	line=$(printf '%s\n' "$out" | grep -E '^[0-9]+ passed, [0-9]+ failed' | tail -n 1)
	cp=$(echo "$line" | sed -n 's/^\([0-9]*\) passed.*/\1/p'); cf=$(echo "$line" | sed -n 's/.* \([0-9]*\) failed.*/\1/p')
	pass=$((pass + ${cp:-0})); fail=$((fail + ${cf:-0}))
	if [ -z "$line" ] || { [ "$rc" -ne 0 ] && [ "${cf:-0}" -eq 0 ]; }; then bad "conformance (exit $rc)"; fi
fi

echo
[ -n "$failed_names" ] && echo "failed:$failed_names"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
