#!/bin/sh
# The same picture at every scale and offset (issue #6 part 5): the scene
# rendered at scale 10^k, k = -100..100 step 10 and at the ends of the
# documented range, 1e-150 and 1e150 (PSNR >= 50 dB against the unit
# picture), and moved by 10^k, k = 3..12 (PSNR >= 46 dB).
set -u
: "${STRAHL:?}" "${ROOT:?}" "${B:=build}"
D=$ROOT/$B/numerics
mkdir -p "$D"
S="$ROOT/tests/numerics/invariance.scene"
R="$STRAHL render --quiet -W 160 -H 120"
$R -o "$D/unit.png" "$S" || { echo "unit render failed"; exit 1; }
fails=0
check() { # name psnr -D...
	n=$1; p=$2; shift 2
	if ! $R "$@" -o "$D/$n.png" "$S" 2>"$D/$n.err"; then
		echo "FAIL $n: render failed: $(head -n 1 "$D/$n.err")"; fails=$((fails + 1)); return
	fi
	out=$("$STRAHL" compare --min-psnr "$p" "$D/unit.png" "$D/$n.png" 2>&1) || {
		echo "FAIL $n: $(echo "$out" | grep -i psnr | head -n 1)"; fails=$((fails + 1)); return; }
	echo "ok $n: $(echo "$out" | grep -i psnr | head -n 1)"
}
k=-100
while [ $k -le 100 ]; do
	[ $k -ne 0 ] && check "scale_1e$k" 50 -D "S=1e$k"
	k=$((k + 10))
done
check scale_1e-150 50 -D "S=1e-150"
check scale_1e150 50 -D "S=1e150"
k=3
while [ $k -le 12 ]; do
	check "offset_1e$k" 46 -D "T=1e$k"
	k=$((k + 1))
done
[ $fails -eq 0 ]
