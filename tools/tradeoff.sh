#!/bin/sh
# tradeoff.sh - the speed/accuracy curve of strahl and POV-Ray.
#   sh tools/tradeoff.sh BUILD
# For each scene in tools/tradeoff/: a ground truth per renderer (strahl
# --spp 256; POV-Ray at 4x4 the size with AA off, box-filtered down in linear
# light), then each renderer over its quality knobs: median wall time of
# RUNS runs and the error (RMSE, PSNR) against its own ground truth; also
# the median CPU time (user + system, all threads; POV-Ray's start-up is
# mostly waiting, strahl's work all CPU, so the two say different things
# and the CSV keeps both).
# A scene with a NAME.knobs file beside it is measured over the knobs that
# file lists instead (radiosity, media, photons: the scene's own settings,
# declared on both command lines), one line each:
#   size W H              the picture size for this scene
#   truth VAR=VALUE...    each renderer's ground truth: these declarations,
#                         strahl at --spp S, POV-Ray with +A0.05 +AM2 +R3
#   spp S                 strahl's samples for its truth (default 16; with 1,
#                         both truths are unantialiased, as the settings are)
#   both NAME VAR=VALUE...  one setting, the same declarations for both
#   strahl NAME ARG...    a setting of strahl's alone (its own switches)
# Writes BUILD/tradeoff/tradeoff.csv and BUILD/tradeoff/tradeoff.png.
# TRADEOFF_ONLY="a b" measures only those scenes (the table is then theirs).
set -u
B=${1:-build}
RUNS=${RUNS:-3}
W=${W:-320}; H=${H:-240}
STRAHL=$B/strahl
D=$B/tradeoff
mkdir -p "$D"
CSV=$D/tradeoff.csv
echo "scene,renderer,setting,seconds,rmse,psnr,cpu" > "$CSV"

median() { sort -n | awk '{a[NR]=$1} END {if (NR%2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2}'; }
secs() { # command... -> "wall cpu" seconds
	/usr/bin/time -f '%e %U %S' -o "$D/t" "$@" >/dev/null 2>"$D/err" ||
		{ echo "failed: $*" >&2; tail -n 3 "$D/err" >&2; echo nan nan; return; }
	awk '{ printf "%s %.2f\n", $1, $2 + $3 }' "$D/t"
}
metric() { # truth test -> "rmse psnr" (RMSE over R, G, B in 0-255 units)
	"$STRAHL" compare --json "$1" "$2" 2>/dev/null | awk '{
		p = $0; sub(/.*"psnr": */, "", p); sub(/[,}].*/, "", p); gsub(/"/, "", p);
		if (p == "inf") print 0, "inf"; else printf "%.6g %s\n", 255 * exp(-p / 20 * log(10)), p }'
}
timed() { # renderer-command... -> "wall,cpu": the medians (output kept from the last run)
	i=0; : > "$D/times"
	while [ $i -lt "$RUNS" ]; do secs "$@" >> "$D/times"; i=$((i + 1)); done
	echo "$(awk '{ print $1 }' "$D/times" | median),$(awk '{ print $2 }' "$D/times" | median)"
}
row() { # scene renderer setting "wall,cpu" "rmse psnr" -> a CSV line
	echo "$1,$2,$3,${4%,*},$(echo $5 | tr ' ' ,),${4#*,}" | tee -a "$CSV"
}

# declarations VAR=VALUE... as strahl's and POV-Ray's switches
sdecl() { for a in "$@"; do printf ' -D %s' "$a"; done; }
pdecl() { for a in "$@"; do printf ' Declare=%s' "$a"; done; }

# the scene $sc measured over the knobs of its .knobs file
knob_scene() {
	n=$1 kf=$2 kw=$W kh=$H spp=16
	while read -r kind rest; do
		case $kind in
		size) set -- $rest; kw=$1 kh=$2 ;;
		spp) spp=$rest ;;
		esac
	done < "$kf"
	truth=$(awk '$1 == "truth" { $1 = ""; print }' "$kf")
	# shellcheck disable=SC2086
	sa="--spp $spp"
	[ "$spp" = 1 ] && sa= # one sample at the pixel's centre, as the settings take it
	# shellcheck disable=SC2086
	"$STRAHL" render --quiet -W $kw -H $kh $sa $(sdecl $truth) -o "$D/$n-truth-strahl.png" "$sc"
	# shellcheck disable=SC2086
	aa="+A0.05 +AM2 +R3"
	[ "$spp" = 1 ] && aa=-A
	# shellcheck disable=SC2086
	povray +I"$sc" +O"$D/$n-truth-pov.png" +W$kw +H$kh -D -GA +FN8 $aa $(pdecl $truth) >/dev/null 2>&1
	while read -r kind name rest; do
		case $kind in
		both)
			# shellcheck disable=SC2086
			t=$(timed "$STRAHL" render --quiet -W $kw -H $kh $(sdecl $rest) -o "$D/$n-s.png" "$sc")
			row "$n" strahl "$name" "$t" "$(metric "$D/$n-truth-strahl.png" "$D/$n-s.png")"
			# shellcheck disable=SC2086
			t=$(timed povray +I"$sc" +O"$D/$n-p.png" +W$kw +H$kh -D -GA +FN8 -A $(pdecl $rest))
			row "$n" povray "$name" "$t" "$(metric "$D/$n-truth-pov.png" "$D/$n-p.png")" ;;
		strahl)
			# shellcheck disable=SC2086
			t=$(timed "$STRAHL" render --quiet -W $kw -H $kh $rest -o "$D/$n-s.png" "$sc")
			row "$n" strahl "$name" "$t" "$(metric "$D/$n-truth-strahl.png" "$D/$n-s.png")" ;;
		esac
	done < "$kf"
}

for sc in tools/tradeoff/*.scene; do
	n=$(basename "$sc" .scene)
	if [ -n "${TRADEOFF_ONLY:-}" ]; then
		case " $TRADEOFF_ONLY " in *" $n "*) ;; *) continue ;; esac
	fi
	echo "== $n"
	if [ -f "tools/tradeoff/$n.knobs" ]; then
		knob_scene "$n" "tools/tradeoff/$n.knobs"
		continue
	fi
	# ground truths
	"$STRAHL" render --quiet -W $W -H $H --spp 256 -o "$D/$n-truth-strahl.png" "$sc"
	povray +I"$sc" +O"$D/$n-big.png" +W$((W * 4)) +H$((H * 4)) -D -GA +FN16 File_Gamma=1.0 -A >/dev/null 2>&1
	convert "$D/$n-big.png" -set colorspace RGB -filter box -resize ${W}x${H}! -colorspace sRGB -depth 8 "$D/$n-truth-pov.png"
	run_s() { # setting args...
		set_name=$1; shift
		t=$(timed "$STRAHL" render --quiet -W $W -H $H -o "$D/$n-s.png" "$@" "$sc")
		row "$n" strahl "$set_name" "$t" "$(metric "$D/$n-truth-strahl.png" "$D/$n-s.png")"
	}
	run_p() {
		set_name=$1; shift
		t=$(timed povray +I"$sc" +O"$D/$n-p.png" +W$W +H$H -D -GA +FN8 "$@")
		row "$n" povray "$set_name" "$t" "$(metric "$D/$n-truth-pov.png" "$D/$n-p.png")"
	}
	run_s "aa-off"
	for th in 0.3 0.1 0.03; do for r in 2 3 4; do run_s "m1-a$th-r$r" -A $th --aa-depth $r; done; done
	run_s "m2-a0.1-r3" -A 0.1 --aa-method 2 --aa-depth 3
	for spp in 4 16 64; do run_s "spp$spp" --spp $spp; done
	for mtl in 2 5 10; do run_s "spp16-mtl$mtl" --spp 16 -D MTL=$mtl; done
	run_s "spp16-adc0.02" --spp 16 -D ADC=0.02
	run_p "aa-off" -A
	for th in 0.3 0.1 0.03; do for r in 2 3 4; do run_p "m1-a$th-r$r" +A$th +R$r; done; done
	run_p "m2-a0.1-r3" +A0.1 +AM2 +R3
done

sh tools/tradeoff_plot.sh "$D"
echo "wrote $CSV"
