#!/bin/sh
# tradeoff_plot.sh DIR - plot DIR/tradeoff.csv (error against time, one panel
# per scene, both renderers) into DIR/tradeoff.png and print, for every
# POV-Ray setting, the fastest strahl setting with no more error (by wall
# time; with the CSV's cpu column, also both settings' CPU seconds and their
# ratio).
set -u
D=${1:-build/tradeoff}
CSV=$D/tradeoff.csv
scenes=$(awk -F, 'NR > 1 { print $1 }' "$CSV" | sort -u)
echo "For each POV-Ray setting: the fastest strahl setting with no more error (RMSE, 0-255)"
printf '%-8s %-14s %8s %8s   %-16s %8s %8s %7s %7s %7s %7s\n' scene povray s rmse strahl s rmse ratio \
	pov-cpu cpu cpu-rat
awk -F, 'NR > 1 { n[$2 "," $1]++; k = $2 "," $1 "," n[$2 "," $1]; set[k] = $3; t[k] = $4; e[k] = $5; u[k] = $7 }
END {
	for (key in n) {
		split(key, a, ","); if (a[1] != "povray") continue
		sc = a[2]
		for (i = 1; i <= n[key]; i++) {
			pk = "povray," sc "," i; best = ""
			for (j = 1; j <= n["strahl," sc]; j++) {
				sk = "strahl," sc "," j
				if (e[sk] + 0 <= e[pk] + 0 && (best == "" || t[sk] + 0 < t[best] + 0)) best = sk
			}
			if (best == "") printf "%-8s %-14s %8s %8.3f   %-16s\n", sc, set[pk], t[pk], e[pk], "(none)"
			else if (u[pk] == "" || u[best] == "")
				printf "%-8s %-14s %8s %8.3f   %-16s %8s %8.3f %7.3f\n", sc, set[pk], t[pk], e[pk], set[best], t[best], e[best], t[best] / t[pk]
			else
				printf "%-8s %-14s %8s %8.3f   %-16s %8s %8.3f %7.3f %7s %7s %7.3f\n", sc, set[pk], t[pk], e[pk], set[best], t[best], e[best], t[best] / t[pk], u[pk], u[best], (u[pk] + 0 > 0 ? u[best] / u[pk] : 0)
		}
	}
}' "$CSV" | sort
command -v gnuplot >/dev/null 2>&1 || { echo "gnuplot missing: no plot"; exit 0; }
n=0
for sc in $scenes; do
	for r in strahl povray; do
		awk -F, -v r=$r -v s="$sc" 'NR > 1 && $1 == s && $2 == r && $5 + 0 > 0 { print $4, $5, $3 }' "$CSV" > "$D/$sc.$r.dat"
	done
	n=$((n + 1))
done
{
	echo "set terminal pngcairo size $((n * 480)),480 font ',9'"
	echo "set output '$D/tradeoff.png'"
	echo "set multiplot layout 1,$n title 'strahl and POV-Ray 3.7: error (RMSE against each renderer''s own ground truth) against wall time'"
	echo "set logscale xy; set grid; set xlabel 'seconds (median)'; set ylabel 'RMSE (0-255)'; set key top right"
	for sc in $scenes; do
		echo "set title '$sc'"
		echo "plot '$D/$sc.strahl.dat' using 1:2 with points pt 7 ps 1.2 title 'strahl', '$D/$sc.povray.dat' using 1:2 with points pt 5 ps 1.2 title 'POV-Ray'"
	done
	echo "unset multiplot"
} | gnuplot && echo "wrote $D/tradeoff.png"
