#!/bin/sh
# bench.sh - strahl against POV-Ray: wall time and peak memory, medians of
# alternating runs.  Prints a table and writes BUILD/bench/bench.csv.
#   sh tools/bench.sh BUILD [RUNS]
set -eu
B=${1:-build}
RUNS=${2:-3}
STRAHL=$B/strahl
D=$B/bench
mkdir -p "$D"
CSV=$D/bench.csv
echo "benchmark,renderer,param,median_s,peak_rss_kb" > "$CSV"

# the N x N sphere grid of issue #7 (640x480, AA off, 2 lights, phong, reflection 0.15)
grid() {
	cat <<SC
#version 3.7;
global_settings { assumed_gamma 1 }
#declare N = $1;
#declare R = seed(7);
camera { location <0, N*0.9, -N*1.2> look_at <0, 0, N*0.1> right x*4/3 angle 60 }
light_source { <N, N*2, -N> color rgb 1 }
light_source { <-N, N, -N*0.5> color rgb 0.5 }
plane { y, -0.5 pigment { rgb <0.7, 0.7, 0.7> } finish { reflection 0.15 } }
#declare I = 0;
#while (I < N)
  #declare J = 0;
  #while (J < N)
    sphere { <I - N/2, 0, J - N/2>, 0.4
      pigment { rgb <rand(R), rand(R), rand(R)> }
      finish { phong 0.8 reflection 0.15 } }
    #declare J = J + 1;
  #end
  #declare I = I + 1;
#end
SC
}

# run_one CMD... -> prints "seconds rss_kb"
run_one() {
	/usr/bin/time -f '%e %M' -o "$D/time.out" "$@" >/dev/null 2>"$D/err.out" || {
		echo "benchmark command failed: $*" >&2; tail -n 5 "$D/err.out" >&2; return 1; }
	cat "$D/time.out"
}

median() { sort -n | awk '{a[NR]=$1} END {if (NR==0) print "nan"; else if (NR%2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2}'; }

bench_pair() { # name param scene W H
	name=$1; param=$2; scene=$3; w=$4; h=$5
	: > "$D/s.times"; : > "$D/p.times"; srss=0; prss=0
	i=0
	while [ $i -lt "$RUNS" ]; do
		set -- $(run_one "$STRAHL" render --quiet --threads 2 -W "$w" -H "$h" -o "$D/s.png" "$scene")
		echo "$1" >> "$D/s.times"; srss=$2
		if command -v povray >/dev/null 2>&1; then
			set -- $(run_one povray +I"$scene" +O"$D/p.png" +W"$w" +H"$h" -D -GA +WT2 +FN8)
			echo "$1" >> "$D/p.times"; prss=$2
		fi
		i=$((i + 1))
	done
	st=$(median < "$D/s.times"); pt=$(median < "$D/p.times")
	echo "$name,strahl,$param,$st,$srss" >> "$CSV"
	echo "$name,povray,$param,$pt,$prss" >> "$CSV"
	ratio=$(awk -v a="$st" -v b="$pt" 'BEGIN { if (b > 0) printf "%.3f", a / b; else print "n/a" }')
	printf '%-10s %-8s %10s s %10s s %8s %10s KB %10s KB\n' "$name" "$param" "$st" "$pt" "$ratio" "$srss" "$prss"
}

printf '%-10s %-8s %12s %12s %8s %13s %13s\n' bench param strahl povray ratio strahl_rss povray_rss
for n in 10 100 316 1000; do
	grid $n > "$D/grid$n.scene"
	if [ $n -ge 316 ] && [ "${BENCH_FULL:-0}" != 1 ]; then
		RUNS_SAVE=$RUNS; RUNS=1
		bench_pair grid "N=$n" "$D/grid$n.scene" 640 480
		RUNS=$RUNS_SAVE
	else
		bench_pair grid "N=$n" "$D/grid$n.scene" 640 480
	fi
done
cat > "$D/one.scene" <<'SC'
camera { location <0, 0, -3> look_at 0 }
light_source { <2, 4, -3> color rgb 1 }
sphere { 0, 1 pigment { rgb <1, 0.5, 0.2> } }
SC
bench_pair startup 64x48 "$D/one.scene" 64 48
echo "wrote $CSV"
