#!/bin/sh
# sweep.sh - the algebraic and spline shapes, fog and coincident faces at the scales
# and offsets of issue #17: each picture within 50 dB (scale) or 46 dB
# (offset) of the scene's unit picture.  make check runs the short list;
# NUMERICS_FULL=1 (make numerics) runs every decade of the issue.
set -u
: "${STRAHL:?}" "${ROOT:?}" "${B:=build}"
D=$ROOT/$B/numerics
mkdir -p "$D"
R="$STRAHL render --quiet -W 160 -H 120"
if [ "${NUMERICS_FULL:-0}" = 1 ]; then
	SCALES="1e-100 1e-30 1e-12 1e-6 1e-3 1.0000000000001 3 1e3 1e6 1e12 1e30 1e100"
	OFFSETS="1e3 1e6 1e9 1e12"
else
	SCALES="1e-100 1e-12 1.0000000000001 3 1e12 1e100"
	OFFSETS="1e12"
fi
fails=0
check() { # scene name psnr -D...
	s=$1; n=$2; p=$3; shift 3
	if ! $R "$@" -o "$D/$s-$n.png" "$ROOT/tests/numerics/$s.scene" 2>"$D/$s-$n.err"; then
		echo "FAIL $s $n: render failed: $(head -n 1 "$D/$s-$n.err")"; fails=$((fails + 1)); return
	fi
	out=$("$STRAHL" compare --min-psnr "$p" "$D/$s-unit.png" "$D/$s-$n.png" 2>&1) || {
		echo "FAIL $s $n: $(echo "$out" | grep -i psnr | head -n 1)"; fails=$((fails + 1)); return; }
	echo "ok $s $n: $(echo "$out" | grep -i psnr | head -n 1)"
}
for s in ${SWEEP_SCENES:-algebraic fog stacked spline hfield}; do
	$R -o "$D/$s-unit.png" "$ROOT/tests/numerics/$s.scene" || { echo "FAIL $s: unit render failed"; fails=$((fails + 1)); continue; }
	for k in $SCALES; do check "$s" "S=$k" 50 -D "S=$k"; done
	for k in $OFFSETS; do check "$s" "T=$k" 46 -D "T=$k"; done
done
[ $fails -eq 0 ]
