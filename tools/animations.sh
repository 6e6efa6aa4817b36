#!/bin/sh
# animations.sh - every animation among POV-Ray's sample scenes (package
# povray-examples), rendered with its own INI file by povray and by strahl,
# each frame compared (strahl compare).  Both render without jitter (-J):
# POV-Ray's jitter is random, so jittered pictures never agree.  Figures, not pass/fail: one line a
# scene with its frames, how many match (PSNR >= 40 dB) and the lowest PSNR.
#   sh tools/animations.sh BUILD_DIR [WIDTH HEIGHT]
set -u
B=${1:-build}
W=${2:-80} H=${3:-60}
ROOT=$(pwd)
STRAHL=$ROOT/$B/strahl
SRC=/usr/share/doc/povray/examples/animations
OUT=$ROOT/$B/animations
[ -d "$SRC" ] || { echo "animations: $SRC is missing (apt-get install povray-examples)"; exit 1; }
rm -rf "$OUT"
mkdir -p "$OUT"
printf '%-14s %6s %6s %8s %8s %8s  %s\n' scene frames match minPSNR strahl povray note
tot=0 totm=0 scenes=0 ok=0
for dir in "$SRC"/*/; do
	name=$(basename "$dir")
	ini=$(ls "$dir"*.ini 2>/dev/null | head -n 1)
	[ -n "$ini" ] || continue
	scenes=$((scenes + 1))
	mkdir -p "$OUT/$name/pov" "$OUT/$name/strahl"
	cp "$dir"* "$OUT/$name/pov/"
	cp "$dir"* "$OUT/$name/strahl/"
	i=$(basename "$ini")
	t0=$(date +%s.%N)
	(cd "$OUT/$name/pov" && nice povray "$i" +W$W +H$H -J -D -P -GA > pov.log 2>&1); prc=$?
	t1=$(date +%s.%N)
	(cd "$OUT/$name/strahl" && nice "$STRAHL" "$i" +W$W +H$H -J -GD --quiet > strahl.log 2>&1); src=$?
	t2=$(date +%s.%N)
	n=0 m=0 min=
	for f in "$OUT/$name/pov/"*.png; do
		[ -f "$f" ] || continue
		n=$((n + 1))
		g="$OUT/$name/strahl/$(basename "$f")"
		[ -f "$g" ] || continue
		p=$("$STRAHL" compare --json "$f" "$g" 2>/dev/null | sed -n 's/.*"psnr": *\([^,]*\),.*/\1/p')
		[ -n "$p" ] || continue
		if [ "$p" = inf ] || [ "$p" = '"inf"' ] || awk -v p="$p" 'BEGIN { exit !(p >= 40) }'; then m=$((m + 1)); fi
		case $p in
		*inf*) [ -z "$min" ] && min=inf ;;
		*) min=$(awk -v a="$min" -v p="$p" 'BEGIN { if (a == "" || a == "inf" || p < a) printf "%.1f", p; else print a }') ;;
		esac
	done
	sn=$(ls "$OUT/$name/strahl/"*.png 2>/dev/null | wc -l)
	st=$(awk -v a="$t1" -v b="$t2" 'BEGIN { printf "%.1fs", b - a }')
	pt=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1fs", b - a }')
	note=""
	[ "$src" -ne 0 ] && note="strahl exit $src: $(grep -m 1 'error' "$OUT/$name/strahl/strahl.log" | cut -c 1-70)"
	[ "$prc" -ne 0 ] && note="$note povray exit $prc"
	[ "$sn" != "$n" ] && note="$note (strahl wrote $sn files)"
	printf '%-14s %6d %6d %8s %8s %8s  %s\n' "$name" "$n" "$m" "${min:--}" "$st" "$pt" "$note"
	tot=$((tot + n)); totm=$((totm + m))
	[ "$n" -gt 0 ] && [ "$m" = "$n" ] && ok=$((ok + 1))
done
echo "animations: $scenes scenes, $ok with every frame matching; $totm of $tot frames match (PSNR >= 40 dB) at ${W}x${H}"
