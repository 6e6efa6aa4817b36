#!/bin/sh
# selftest.sh BUILD - test tools/samples.sh itself: run it on the advanced/
# scenes with stub_strahl.sh (which crashes, hangs, writes garbage, ...) in a
# scratch folder that borrows BUILD's POV-Ray cache, and check every verdict.
set -u
build=${1:-build}
here=$(cd "$(dirname "$0")" && pwd) || exit 3
tmp=$(mktemp -d /tmp/samples-selftest.XXXXXX) || exit 3
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/samples/pov"
cp "$build"/samples/pov/advanced__* "$tmp/samples/pov/" 2>/dev/null
STRAHL=$here/stub_strahl.sh SAMPLES_TIMEOUT=3 sh "$here/../samples.sh" "$tmp" advanced/ >"$tmp/out.txt" 2>&1 || {
	cat "$tmp/out.txt"; echo "selftest: samples.sh failed"; exit 1; }
fail=0
check() { # scene status [psnr-or-feature]
	line=$(awk -F '\t' -v s="$1" '$1 == s' "$tmp/samples/results.tsv")
	got=$(printf '%s' "$line" | cut -f3)
	if [ "$got" != "$2" ]; then
		echo "FAIL $1: status '$got', expected '$2'"; fail=1; return
	fi
	if [ $# -gt 2 ] && ! printf '%s' "$line" | cut -f4,5 | grep -q -- "$3"; then
		echo "FAIL $1: expected '$3' in: $line"; fail=1; return
	fi
	echo "ok   $1: $2 ${3:-}"
}
check advanced/chess2.pov match inf
check advanced/abyss.pov crashed
check advanced/bwstripe.pov crashed
check advanced/pawns.pov crashed
check advanced/quilt1.pov crashed
check advanced/mist.pov timeout
check advanced/isocacti.pov rejected isosurface
check advanced/desk/desk.pov rejected
check advanced/cliche/cliche.pov skipped-by-povray
check advanced/cliche/sign.pov differs
check advanced/teapot/teapot.pov differs
md=$tmp/samples/README.md
grep -q '^Made by `sh tools/samples.sh ' "$md" || { echo "FAIL: README.md has no top line"; fail=1; }
grep -q '^[0-9]* of 42 sample scenes match POV-Ray (PSNR >= 30 dB)' "$md" || { echo "FAIL: no summary line in README.md"; fail=1; }
tail -n 1 "$tmp/out.txt" | grep -q '^1 of 42 sample scenes match POV-Ray (PSNR >= 30 dB)$' || { echo "FAIL: no summary line printed"; fail=1; }
tail -n 1 "$md" | grep -q '^| `isosurface` | [0-9]* |' || { echo "FAIL: README.md does not end with the ranking"; fail=1; }
grep -q '^ *[0-9]*  isosurface$' "$tmp/out.txt" || { echo "FAIL: the ranking is not printed"; fail=1; }
grep -q 'advanced/cliche/sign.pov.*PSNR by ImageMagick' "$md" || { echo "FAIL: no ImageMagick PSNR fallback"; fail=1; }
[ -s "$tmp/samples/strahl/advanced__teapot__teapot.heat.png" ] || { echo "FAIL: no ImageMagick heat map fallback"; fail=1; }
grep -q 'src="pov/advanced__chess2.png"' "$tmp/samples/index.html" &&
grep -q 'src="strahl/advanced__chess2.heat.png"' "$tmp/samples/index.html" || { echo "FAIL: index.html lacks pictures"; fail=1; }

# a crash by signal, in a second (filtered) run
cp "$build"/samples/pov/objects__lathe1a.* "$tmp/samples/pov/" 2>/dev/null
STRAHL=$here/stub_strahl.sh sh "$here/../samples.sh" "$tmp" objects/lathe1a >"$tmp/out.txt" 2>&1
check objects/lathe1a.pov crashed
grep -q 'objects/lathe1a.pov | crashed .*SIGSEGV' "$md" || { echo "FAIL: no SIGSEGV in README.md"; fail=1; }
# no binary at all
STRAHL=$tmp/none sh "$here/../samples.sh" "$tmp" objects/lathe1a >"$tmp/out.txt" 2>&1
check objects/lathe1a.pov not-run
[ $fail = 0 ] && echo "selftest: all verdicts right"
exit $fail
