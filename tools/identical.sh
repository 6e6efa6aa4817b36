#!/bin/sh
# identical.sh - render every conformance scene and example with one strahl
# binary, with 1 and 2 threads, as 32-bit float OpenEXR, so that two builds
# can be compared byte for byte (a refactoring must not change a picture).
#   sh tools/identical.sh STRAHL OUTDIR            render
#   sh tools/identical.sh --compare DIR_A DIR_B    cmp every picture; exit 1 on a difference
# Sizes are 96x72 (the scenes' own switches otherwise), to keep it quick.
set -u
if [ "${1:-}" = "--compare" ]; then
	a=$2 b=$3 n=0 d=0
	for f in "$a"/*.exr; do
		n=$((n + 1))
		g="$b/$(basename "$f")"
		if ! cmp -s "$f" "$g"; then d=$((d + 1)); echo "differs: $(basename "$f")"; fi
	done
	echo "identical: $((n - d)) of $n"
	[ "$d" -eq 0 ]
	exit
fi
strahl=$1 out=$2
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
out=$(cd "$out" && pwd)
case $strahl in /*) ;; *) strahl=$(pwd)/$strahl ;; esac
for s in tests/scenes/*.scene examples/*.scene; do
	n=$(basename "$s" .scene)
	sw=$(awk -v want=switches -f "$here/conformance/options.awk" "$s" 2>/dev/null | sed 's/+[Ww][0-9]*//; s/+[Hh][0-9]*//')
	for t in 1 2; do
		# shellcheck disable=SC2086
		(cd "$(dirname "$s")" && "$strahl" render --quiet --threads $t $sw +W96 +H72 --exr-float \
			-o "$out/$n.t$t.exr" "$(basename "$s")") >/dev/null 2>&1 || echo "failed: $n (threads $t)"
	done
done
