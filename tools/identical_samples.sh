#!/bin/sh
# identical_samples.sh - render POV-Ray's sample scenes (povray-examples) with
# one strahl binary as samples.sh does (160x120, no AA, one thread), as float
# OpenEXR plus the exit status and first diagnostic, so that two builds can be
# compared byte for byte without POV-Ray: pictures that are identical to a
# build's keep that build's matches in tests/samples/README.md.
#   sh tools/identical_samples.sh STRAHL OUTDIR
#   sh tools/identical.sh --compare DIR_A DIR_B     (the .exr files; diff the .status files)
set -u
strahl=$1 out=$2
root=${SAMPLES_DIR:-/usr/share/doc/povray/examples}
inc=/usr/share/povray-3.7/include
mkdir -p "$out"; out=$(cd "$out" && pwd)
case $strahl in /*) ;; *) strahl=$(pwd)/$strahl ;; esac
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
(cd "$root" && find . -name '*.pov' -type f) | sed 's|^\./||' | LC_ALL=C sort |
while IFS= read -r rel; do
	name=$(printf '%s' "${rel%.pov}" | sed 's|/|__|g')
	dir=$root/$(dirname "$rel")
	(cd "$work" && NO_COLOR=1 timeout -k 2 30 "$strahl" render --quiet --threads=1 -W 160 -H 120 \
		-I "$dir" -I "$inc" --exr-float -o "$out/$name.exr" "$root/$rel" >"$work/log" 2>&1 </dev/null)
	echo "$? $(grep -m1 'error' "$work/log" | sed 's|^.*/||')" > "$out/$name.status"
done
