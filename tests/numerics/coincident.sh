#!/bin/sh
# Coincident surfaces render deterministically (issue #6 part 5): the same
# picture, byte for byte, with 1, 2 and 4 threads and across runs, with and
# without anti-aliasing.
set -u
: "${STRAHL:?}" "${ROOT:?}" "${B:=build}"
D=$ROOT/$B/numerics
mkdir -p "$D"
S="$ROOT/tests/numerics/coincident.scene"
fails=0
for aa in none 0.1; do
	set -- ; [ "$aa" = none ] || set -- -A "$aa"
	ref=
	for run in 1 2; do
		for th in 1 2 4; do
			o="$D/coincident_${aa}_${th}_$run.png"
			if ! "$STRAHL" render --quiet -W 120 -H 90 --threads=$th "$@" -o "$o" "$S"; then
				echo "FAIL coincident: render failed (threads $th, aa $aa)"; fails=$((fails + 1)); continue
			fi
			if [ -z "$ref" ]; then ref=$o; continue; fi
			if ! "$STRAHL" compare --max-bad 0 --tolerance 0 "$ref" "$o" >/dev/null 2>&1; then
				echo "FAIL coincident: threads $th run $run (aa $aa) differs from the first picture"
				fails=$((fails + 1))
			else
				echo "ok coincident: threads $th run $run (aa $aa) identical"
			fi
		done
	done
done
[ $fails -eq 0 ]
