#!/bin/sh
# bench.sh - strahl's benchmarks (issue #7): figures, not pass/fail.
#   sh tools/bench.sh BUILD [RUNS]
# Prints tables and writes BUILD/bench/bench.csv
# (benchmark,renderer,param,metric,value).  RUNS (default 3; BENCH_FULL=1:
# 5, and every grid size repeated) alternating runs per measurement, medians.
# Sections: the N x N sphere grid against POV-Ray, a 1M-triangle mesh2
# (with Embree's rate on it where libembree-dev is installed),
# front-end throughput, start-up, OpenMP scaling, and a callgrind cost
# ladder (instructions per pixel as features are added; skipped without
# valgrind), and strahl-mpi's strong scaling across MPI ranks (mpi).
# BENCH_ONLY="grid mesh frontend startup scaling ladder mpi" runs
# only the sections named.
set -eu
B=${1:-build}
RUNS=${2:-3}
[ "${BENCH_FULL:-0}" = 1 ] && [ $# -lt 2 ] && RUNS=5
STRAHL=$B/strahl
D=$B/bench
mkdir -p "$D"
CSV=$D/bench.csv
NCPU=$(getconf _NPROCESSORS_ONLN 2>/dev/null || echo 2)
HAVE_POV=0
command -v povray >/dev/null 2>&1 && HAVE_POV=1
echo "benchmark,renderer,param,metric,value" > "$CSV"
csv() { echo "$1,$2,$3,$4,$5" >> "$CSV"; }
want() { [ -z "${BENCH_ONLY:-}" ] && return 0; case " $BENCH_ONLY " in *" $1 "*) return 0 ;; esac; return 1; }

median() { sort -n | awk '{a[NR]=$1} END {if (NR==0) print "nan"; else if (NR%2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2}'; }

# run_one CMD... -> prints "seconds rss_kb" (whole process)
run_one() {
	/usr/bin/time -f '%e %M' -o "$D/time.out" "$@" >"$D/out.out" 2>"$D/err.out" || {
		echo "benchmark command failed: $*" >&2; tail -n 5 "$D/err.out" >&2; return 1; }
	cat "$D/time.out"
}

# the phase times strahl --stats printed last (into err.out)
stat_of() { awk -v k="$1" '$1 == k { print $2; exit }' "$D/err.out"; }

# ---- 1. the N x N sphere grid (640x480, AA off, 2 lights, phong, reflection 0.15)
grid() { sh tools/bench/grid.sh "$1"; }

# bench_pair NAME PARAM SCENE W H RUNS: strahl (with --stats) and POV-Ray
# alternately; medians of wall time, strahl's phases and POV-Ray's Trace Time
bench_pair() {
	name=$1; param=$2; scene=$3; w=$4; h=$5; runs=$6
	for f in s p sp sl sr pt; do : > "$D/$f.times"; done
	srss=0; prss=0; i=0
	while [ $i -lt "$runs" ]; do
		set -- $(run_one "$STRAHL" render --quiet --stats --threads 2 -W "$w" -H "$h" -o "$D/s.png" "$scene")
		echo "$1" >> "$D/s.times"; srss=$2
		stat_of parse >> "$D/sp.times"; stat_of lower >> "$D/sl.times"; stat_of render >> "$D/sr.times"
		sform=$(awk '$1 == "lower" { print $6 }' "$D/err.out")
		if [ $HAVE_POV = 1 ]; then
			# no -GA: it would also silence the statistics with the Trace Time
			set -- $(run_one povray +I"$scene" +O"$D/p.png" +W"$w" +H"$h" -D +WT2 +FN8)
			echo "$1" >> "$D/p.times"; prss=$2
			# "Trace Time:       0 hours  0 minutes  0 seconds (0.281 seconds)"
			sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$D/err.out" | tail -n 1 >> "$D/pt.times"
		fi
		i=$((i + 1))
	done
	st=$(median < "$D/s.times"); pt=$(median < "$D/p.times")
	sp=$(median < "$D/sp.times"); sl=$(median < "$D/sl.times"); sr=$(median < "$D/sr.times")
	ptr=$(median < "$D/pt.times")
	csv "$name" strahl "$param" wall_s "$st"; csv "$name" strahl "$param" peak_rss_kb "$srss"
	csv "$name" strahl "$param" parse_s "$sp"; csv "$name" strahl "$param" lower_s "$sl"
	csv "$name" strahl "$param" render_s "$sr"; csv "$name" strahl "$param" render_form_bytes "$sform"
	csv "$name" povray "$param" wall_s "$pt"; csv "$name" povray "$param" peak_rss_kb "$prss"
	csv "$name" povray "$param" trace_s "$ptr"
	ratio=$(awk -v a="$st" -v b="$pt" 'BEGIN { if (b > 0) printf "%.3f", a / b; else print "n/a" }')
	rratio=$(awk -v a="$sr" -v b="$ptr" 'BEGIN { if (b > 0) printf "%.3f", a / b; else print "n/a" }')
	printf '%-8s %-7s %7s %7s %6s | %6s %6s %6s %7s %6s | %9s %9s\n' "$name" "$param" \
		"$st" "$pt" "$ratio" "$sp" "$sl" "$sr" "$ptr" "$rratio" "$srss" "$prss"
}

if want grid; then
echo "== sphere grid, 640x480, 2 threads, medians of $RUNS (POV-Ray 3.7 alongside)"
printf '%-8s %-7s %7s %7s %6s | %6s %6s %6s %7s %6s | %9s %9s\n' bench param \
	strahl povray ratio parse lower render povtrace ratio s_rss_KB p_rss_KB
for n in 10 100 316 1000; do
	grid $n > "$D/grid$n.scene"
	r=$RUNS
	[ $n -ge 316 ] && [ "${BENCH_FULL:-0}" != 1 ] && r=1
	bench_pair grid "N=$n" "$D/grid$n.scene" 640 480 $r
	bps=$(awk -v f="$sform" -v n="$n" 'BEGIN { printf "%.0f", f / (n * n) }')
	csv grid strahl "N=$n" render_form_bytes_per_sphere "$bps"
	[ $n = 1000 ] && g1m_wall=$st && g1m_rss=$srss && g1m_bps=$bps
done
# the million spheres against issue #16's targets (1.5 s, 150 MB, 100
# bytes per sphere), and the whole run's 1/2-thread efficiency
set -- $(run_one "$STRAHL" render --quiet --threads 1 -W 640 -H 480 -o "$D/s.png" "$D/grid1000.scene")
g1m_t1=$1
awk -v w="$g1m_wall" -v rss="$g1m_rss" -v b="$g1m_bps" -v t1="$g1m_t1" 'BEGIN {
	printf "  1M spheres (N=1000), 2 threads: whole process %.2f s (target 1.5), peak RSS %.0f MB (target 150), render form %d bytes/sphere (target 100); 1 thread %.2f s: 2-thread efficiency %.2f (target 0.75)\n",
		w, rss / 1024, b, t1, t1 / (2 * w) }'
csv grid strahl N=1000 wall_1thread_s "$g1m_t1"
csv grid strahl N=1000 efficiency_2threads "$(awk -v a="$g1m_t1" -v b="$g1m_wall" 'BEGIN { printf "%.2f", a / (2 * b) }')"

fi

# ---- 2. a 1,000,000-triangle mesh2
if want mesh; then
echo "== mesh2, 1M triangles (tools/bench/mesh2.sh), 640x480"
sh tools/bench/mesh2.sh 1000000 > "$D/mesh1m.scene"
sh tools/bench/mesh2.sh 2 > "$D/mesh2tri.scene"
set -- $(run_one "$STRAHL" render --quiet --stats --threads 1 -W 640 -H 480 -o "$D/s.png" "$D/mesh2tri.scene")
base_rss=$2
set -- $(run_one "$STRAHL" render --quiet --stats --threads 1 -W 640 -H 480 -o "$D/s.png" "$D/mesh1m.scene")
mwall=$1; mrss=$2
mparse=$(stat_of parse); mlower=$(stat_of lower); mrender=$(stat_of render)
mcam=$(awk '$1 == "camera" && $2 == "rays" { print $3 }' "$D/err.out")
mform=$(awk '$1 == "lower" { print $6 }' "$D/err.out")
mbytes=$(stat -c %s "$D/mesh1m.scene")
awk -v w="$mwall" -v p="$mparse" -v l="$mlower" -v r="$mrender" -v cam="$mcam" -v rss="$mrss" \
    -v b0="$base_rss" -v form="$mform" -v fb="$mbytes" 'BEGIN {
	printf "  whole process %.2f s, parse %.2f s (%.1f MB/s), lower+BVH build %.2f s, render %.3f s (1 thread)\n", w, p, fb / 1e6 / p, l, r
	printf "  primary rays/s/thread (shaded) %.2f M; peak RSS %d KB; %.0f bytes/triangle (RSS over a 2-triangle mesh), render form %.0f bytes/triangle\n", cam / r / 1e6, rss, (rss - b0) * 1024 / 1e6, form / 1e6
}'
csv mesh2 strahl 1M wall_s "$mwall"; csv mesh2 strahl 1M parse_s "$mparse"
csv mesh2 strahl 1M build_s "$mlower"; csv mesh2 strahl 1M render_s "$mrender"
csv mesh2 strahl 1M peak_rss_kb "$mrss"
csv mesh2 strahl 1M primary_rays_per_s_thread "$(awk -v c="$mcam" -v r="$mrender" 'BEGIN { printf "%.0f", c / r }')"
csv mesh2 strahl 1M bytes_per_triangle "$(awk -v a="$mrss" -v b="$base_rss" 'BEGIN { printf "%.0f", (a - b) * 1024 / 1e6 }')"
if [ $HAVE_POV = 1 ]; then
	set -- $(run_one povray +I"$D/mesh1m.scene" +O"$D/p.png" +W640 +H480 -D -GA +WT1 +FN8)
	echo "  POV-Ray: whole process $1 s, peak RSS $2 KB"
	csv mesh2 povray 1M wall_s "$1"; csv mesh2 povray 1M peak_rss_kb "$2"
fi
# the ceiling: Embree's single-ray rate on the same mesh and camera (one
# thread, float, rtcIntersect1 per primary ray; tools/bench/embree_mesh.c),
# against strahl's intersection alone (tools/bench/strahl_mesh.c) and
# strahl's shaded rate from the same run above (its render phase: primary
# rays, shading and the shadow rays of the hits)
if [ -f /usr/include/embree3/rtcore.h ] &&
   ${CC:-cc} -std=c99 -O2 -o "$D/embree_mesh" tools/bench/embree_mesh.c -lembree3 -lm 2>"$D/err.out"; then
	# the intersection alone on both sides, alternating, medians of RUNS:
	# Embree's rtcIntersect1 against strahl's closest-hit traversal of the
	# same camera rays (tools/bench/strahl_mesh.c: no shading, no shadows)
	: > "$D/er.times"; : > "$D/eb.times"; : > "$D/xr.times"; : > "$D/xb.times"
	i=0
	while [ $i -lt "$RUNS" ]; do
		set -- $("$D/embree_mesh" "$D/mesh1m.scene" 640 480 1 || echo failed)
		echo "${5:-0}" >> "$D/er.times"; echo "${3:-0}" >> "$D/eb.times" # "embree build_s S rays_per_s R ..."
		if [ -x "$B/bench/strahl_mesh" ]; then
			set -- $("$B/bench/strahl_mesh" "$D/mesh1m.scene" 640 480 1 || echo failed)
			echo "${5:-0}" >> "$D/xr.times"; echo "${3:-0}" >> "$D/xb.times"
		fi
		i=$((i + 1))
	done
	erate=$(median < "$D/er.times"); ebuild=$(median < "$D/eb.times")
	xrate=$(median < "$D/xr.times"); xbuild=$(median < "$D/xb.times")
	srate=$(awk -v c="$mcam" -v r="$mrender" 'BEGIN { printf "%.0f", c / r }')
	[ "$erate" != 0 ] && awk -v e="$erate" -v s="$srate" -v eb="$ebuild" -v sb="$mlower" -v x="$xrate" -v xb="$xbuild" -v n="$RUNS" 'BEGIN {
		printf "  Embree 3 (single rays, float, 1 thread): %.2f M primary rays/s, build %.2f s (medians of %d)\n", e / 1e6, eb, n
		if (x != "nan" && x > 0) printf "  strahl intersection only (tools/bench/strahl_mesh.c, 1 thread): %.2f M primary rays/s, build %.2f s: ratio strahl/Embree %.3f\n", x / 1e6, xb, x / e
		printf "  strahl shaded render (primary rays, shading, shadow rays): %.2f M/s, build %.2f s: ratio strahl/Embree %.3f\n", s / 1e6, sb, s / e }'
	[ "$erate" = 0 ] && echo "  Embree: the harness failed (tools/bench/embree_mesh.c)"
	csv mesh2 embree 1M primary_rays_per_s "$erate"; csv mesh2 embree 1M build_s "$ebuild"
	csv mesh2 strahl 1M intersect_rays_per_s "$xrate"; csv mesh2 strahl 1M intersect_build_s "$xbuild"
	csv mesh2 strahl 1M intersect_ratio_to_embree "$(awk -v e="$erate" -v s="$xrate" 'BEGIN { if (e > 0 && s != "nan") printf "%.3f", s / e; else print "n/a" }')"
	csv mesh2 strahl 1M ratio_to_embree "$(awk -v e="$erate" -v s="$srate" 'BEGIN { if (e > 0) printf "%.3f", s / e; else print "n/a" }')"
else
	echo "  Embree: not installed (make bench installs libembree-dev as root; tools/bootstrap.sh)"
fi

fi

# ---- 3. front-end throughput (strahl check: compile only)
if want frontend; then
echo "== front end (strahl check)"
# issue 3 part 6: a #while loop that creates 1,000,000 spheres
cat > "$D/loop.scene" <<'SC'
#declare I = 0;
#while (I < 1000000)
  sphere { <mod(I, 1000), 0, div(I, 1000)>, 0.4 }
  #declare I = I + 1;
#end
SC
awk 'BEGIN { for (i = 0; i < 1000000; i++)
	printf "sphere { <%d, %d, %d>, 0.4 pigment { rgb <%.3f, 0.5, 0.5> } }\n", i % 1000, 0, int(i / 1000), (i % 97) / 97 }' \
	> "$D/literal1m.scene"
: > "$D/l.times"; : > "$D/f.times"
i=0
while [ $i -lt "$RUNS" ]; do
	set -- $(run_one "$STRAHL" check "$D/loop.scene"); echo "$1" >> "$D/l.times"; lrss=$2
	set -- $(run_one "$STRAHL" check "$D/literal1m.scene"); echo "$1" >> "$D/f.times"; frss=$2
	i=$((i + 1))
done
lt=$(median < "$D/l.times"); ft=$(median < "$D/f.times")
fbytes=$(stat -c %s "$D/literal1m.scene")
awk -v lt="$lt" -v ft="$ft" -v fb="$fbytes" -v lrss="$lrss" -v frss="$frss" 'BEGIN {
	printf "  #while loop creating 1M spheres: %.2f s (%.2f M spheres/s), peak RSS %d KB\n", lt, 1 / lt, lrss
	printf "  1M literal spheres (%.1f MB): %.2f s = %.1f MB/s, %.0f bytes/object peak RSS\n", fb / 1e6, ft, fb / 1e6 / ft, frss * 1024 / 1e6
}'
csv frontend strahl while1M wall_s "$lt"; csv frontend strahl while1M peak_rss_kb "$lrss"
csv frontend strahl literal1M wall_s "$ft"; csv frontend strahl literal1M peak_rss_kb "$frss"
csv frontend strahl literal1M mb_per_s "$(awk -v t="$ft" -v b="$fbytes" 'BEGIN { printf "%.2f", b / 1e6 / t }')"

fi

# ---- 4. start-up: one sphere at 64x48, whole process (target < 10 ms)
if want startup; then
echo "== start-up, one sphere 64x48 (ms per run, medians of 21 runs; perf stat where present)"
cat > "$D/one.scene" <<'SC'
camera { location <0, 0, -3> look_at 0 }
light_source { <2, 4, -3> color rgb 1 }
sphere { 0, 1 pigment { rgb <1, 0.5, 0.2> } }
SC
# ms CMD...: wall milliseconds of one run, the median of 21.  perf stat
# times the fork, exec and exit of each run itself, not its own start nor the
# two `date` processes a reading by hand needs (each about as dear as a whole
# strahl run); without perf, one clock reading brackets all 21 runs (mean).
HAVE_PERF=0
perf stat -r 1 /bin/true >/dev/null 2>&1 && HAVE_PERF=1
ms() {
	if [ $HAVE_PERF = 1 ]; then
		: > "$D/ms.times"; k=0
		while [ $k -lt 21 ]; do
			perf stat -r 1 "$@" 2>&1 >/dev/null |
				awk '/seconds time elapsed/ { print $1 * 1000 }' >> "$D/ms.times"
			k=$((k + 1))
		done
		median < "$D/ms.times" | awk '{ printf "%.2f", $1 }'
		return
	fi
	k=0; t0=$(date +%s%N)
	while [ $k -lt 21 ]; do "$@" >/dev/null 2>&1 || true; k=$((k + 1)); done
	t1=$(date +%s%N)
	awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", (b - a) / 21 / 1e6 }'
}
t_true=$(ms /bin/true)
t_help=$(ms "$STRAHL" --help)
t_check=$(ms "$STRAHL" check "$D/one.scene")
t_r1=$(ms "$STRAHL" render --quiet --threads 1 -W 64 -H 48 -o "$D/one.png" "$D/one.scene")
t_r2=$(ms "$STRAHL" render --quiet --threads 2 -W 64 -H 48 -o "$D/one.png" "$D/one.scene")
t_exr=$(ms "$STRAHL" render --quiet --threads 1 -W 64 -H 48 -o "$D/one.exr" "$D/one.scene")
t_pov=n/a
[ $HAVE_POV = 1 ] && t_pov=$(ms povray +I"$D/one.scene" +O"$D/p.png" +W64 +H48 -D -GA +WT1)
printf '  fork+exec /bin/true %s | strahl --help %s | check %s | render 1 thread %s | 2 threads %s | to EXR %s | POV-Ray %s\n' \
	"$t_true" "$t_help" "$t_check" "$t_r1" "$t_r2" "$t_exr" "$t_pov"
for kv in true:$t_true help:$t_help check:$t_check render_t1:$t_r1 render_t2:$t_r2 render_exr:$t_exr povray:$t_pov; do
	csv startup "$( [ "${kv%%:*}" = povray ] && echo povray || echo strahl)" "${kv%%:*}" wall_ms "${kv#*:}"
done
if command -v valgrind >/dev/null 2>&1; then
	valgrind --tool=callgrind --dump-instr=no --callgrind-out-file="$D/cg.startup" \
		"$STRAHL" render --quiet --threads 1 -W 64 -H 48 -o "$D/one.png" "$D/one.scene" >/dev/null 2>&1 || true
	echo "  instructions, whole process (callgrind), top inclusive:"
	callgrind_annotate --inclusive=yes "$D/cg.startup" 2>/dev/null |
		grep -E 'PROGRAM TOTALS|_dl_start|_dl_relocate|png_|render_frame|compile|lower_scene|omp|main ' |
		head -n 12 | sed 's/^/    /'
fi

fi

# ---- 5. OpenMP scaling: the N=100 grid, render phase
if want scaling; then
[ -f "$D/grid100.scene" ] || grid 100 > "$D/grid100.scene"
echo "== OpenMP scaling (grid N=100, render phase, medians of $RUNS)"
scal_threads="1 2"
[ "$NCPU" -gt 2 ] && scal_threads="1 2 $NCPU"
t1=""
for th in $scal_threads; do
	: > "$D/sc.times"; i=0
	while [ $i -lt "$RUNS" ]; do
		run_one "$STRAHL" render --quiet --stats --threads "$th" -W 640 -H 480 -o "$D/s.png" "$D/grid100.scene" >/dev/null
		stat_of render >> "$D/sc.times"; i=$((i + 1))
	done
	t=$(median < "$D/sc.times")
	[ -z "$t1" ] && t1=$t
	eff=$(awk -v a="$t1" -v b="$t" -v n="$th" 'BEGIN { printf "%.2f", a / (n * b) }')
	echo "  $th threads: render $t s, efficiency $eff (of $NCPU cores; the cores may be shared)"
	csv scaling strahl "threads=$th" render_s "$t"; csv scaling strahl "threads=$th" efficiency "$eff"
done

fi

# ---- 6. cost ladder: callgrind instructions per pixel, 80x60, 1 thread
if want ladder && command -v valgrind >/dev/null 2>&1; then
	echo "== cost ladder: instructions per pixel in render_frame (callgrind, 80x60, 1 thread)"
	ladder() { # STEP: the scene with every feature up to STEP
		ls_=$1
		echo "camera { location <0, 1, -4> look_at <0, 0.3, 0> }"
		echo "light_source { <3, 5, -4> color rgb 1 $( [ $ls_ -lt 4 ] && echo shadowless)"
		[ $ls_ -ge 9 ] && echo "  area_light x, z, 4, 4 adaptive 1"
		echo "}"
		[ $ls_ -ge 3 ] && echo "light_source { <-4, 3, -2> color rgb 0.5 $( [ $ls_ -lt 4 ] && echo shadowless) }"
		echo "plane { y, -1 pigment { rgb <0.6, 0.7, 0.8> } $( [ $ls_ -ge 6 ] && echo 'finish { reflection 0.3 }') }"
		obj="sphere { 0, 1"
		[ $ls_ -ge 8 ] && obj="difference { sphere { 0, 1 } box { <-2, 0.4, -2>, <2, 2, 2> }"
		echo "$obj"
		[ $ls_ -ge 2 ] && echo "  scale <1, 0.8, 1> rotate 20*y"
		if [ $ls_ -ge 7 ]; then echo "  pigment { rgbf <1, 0.5, 0.2, 0.8> } interior { ior 1.5 }"
		else echo "  pigment { rgb <1, 0.5, 0.2> }"; fi
		f=""
		[ $ls_ -ge 5 ] && f="phong 0.8"
		[ $ls_ -ge 6 ] && f="$f reflection 0.2"
		[ -n "$f" ] && echo "  finish { $f }"
		echo "}"
	}
	names="1:one-sphere 2:+transform 3:+second-light 4:+shadows 5:+phong 6:+reflection 7:+refraction 8:+CSG 9:+area-light 10:+AA-0.3"
	prev=0
	printf '  %-15s %12s %10s\n' step instr/pixel delta
	for nv in $names; do
		s=${nv%%:*}; nm=${nv#*:}
		st=$s; [ $s -ge 10 ] && st=9
		ladder $st > "$D/ladder$s.scene"
		aa=""; [ $s -ge 10 ] && aa="-A 0.3"
		valgrind --tool=callgrind --dump-instr=no --toggle-collect='render_frame' \
			--callgrind-out-file="$D/cg.ladder$s" "$STRAHL" render --quiet --threads 1 $aa \
			-W 80 -H 60 -o "$D/ladder$s.png" "$D/ladder$s.scene" > /dev/null 2> "$D/cg.err" || true
		ir=$(sed -n 's/^summary: *\([0-9]*\).*/\1/p' "$D/cg.ladder$s" | head -n 1)
		ip=$(awk -v i="${ir:-0}" 'BEGIN { printf "%.0f", i / 4800 }')
		printf '  %-15s %12s %10s\n' "$nm" "$ip" "$((ip - prev))"
		csv ladder strahl "$nm" instr_per_pixel "$ip"
		prev=$ip
	done
fi
# ---- 7. strahl-mpi: strong scaling of the grid across MPI ranks
if want mpi; then
if [ ! -x "$B/strahl-mpi" ] || ! command -v mpirun >/dev/null 2>&1; then
	echo "== strahl-mpi: not built (Open MPI missing: tools/bootstrap.sh installs it)"
else
echo "== strahl-mpi: strong scaling, sphere grid N=100 (10,000 spheres), 640x480, medians of $RUNS"
echo "   whole job (mpirun's start included) and the render phase (rank 0's wall clock, lowering included)"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
grid 100 > "$D/mpigrid.scene"
# rank 0's "render X s (Y s wall)": Y
render_wall() { awk '$1 == "render" { gsub(/[()]/, "", $4); print $4; exit }' "$D/err.out"; }
for f in w r; do : > "$D/mb.$f"; done
i=0
while [ $i -lt "$RUNS" ]; do
	set -- $(run_one "$STRAHL" render --quiet --stats --threads 1 -W 640 -H 480 -o "$D/mpi.png" "$D/mpigrid.scene")
	echo "$1" >> "$D/mb.w"; render_wall >> "$D/mb.r"
	i=$((i + 1))
done
bw=$(median < "$D/mb.w"); br=$(median < "$D/mb.r")
csv mpi strahl 1x1 wall_s "$bw"; csv mpi strahl 1x1 render_wall_s "$br"
printf '  %-22s %8s %8s %8s %6s\n' "ranks x threads" wall_s render_s speedup eff
printf '  %-22s %8s %8s %8s %6s\n' "strahl render, 1 thread" "$bw" "$br" - -
confs="1x1 2x1 4x1"
[ "$NCPU" -ge 16 ] && confs="$confs 8x1 16x1 4x4"
r1=""
for c in $confs; do
	np=${c%x*}; th=${c#*x}
	for f in w r; do : > "$D/mb.$f"; done
	i=0
	while [ $i -lt "$RUNS" ]; do
		set -- $(run_one mpirun --oversubscribe --bind-to none -np "$np" "$B/strahl-mpi" render --quiet --stats \
			--threads "$th" -W 640 -H 480 -o "$D/mpi.png" "$D/mpigrid.scene")
		echo "$1" >> "$D/mb.w"; render_wall >> "$D/mb.r"
		i=$((i + 1))
	done
	w=$(median < "$D/mb.w"); r=$(median < "$D/mb.r")
	[ -z "$r1" ] && r1=$r
	over=""
	[ $((np * th)) -gt "$NCPU" ] && over=" (oversubscribed: $((np * th)) on $NCPU cores)"
	awk -v c="$c" -v w="$w" -v r="$r" -v r1="$r1" -v n="$((np * th))" -v o="$over" 'BEGIN {
		printf "  %-22s %8s %8s %8.2f %5.0f%%%s\n", "strahl-mpi " c, w, r, r1 / r, 100 * r1 / r / n, o }'
	csv mpi strahl-mpi "$c" wall_s "$w"; csv mpi strahl-mpi "$c" render_wall_s "$r"
	if [ "$c" = 1x1 ]; then
		awk -v w="$w" -v r="$r" -v bw="$bw" -v br="$br" 'BEGIN {
			printf "  overhead of the MPI path at 1 rank: whole job %+.3f s (mpirun and MPI start-up), render %+.3f s (%+.1f%%)\n",
				w - bw, r - br, (br > 0 ? 100 * (r - br) / br : 0) }'
		csv mpi strahl-mpi 1x1 overhead_wall_s "$(awk -v a="$w" -v b="$bw" 'BEGIN { printf "%.3f", a - b }')"
		csv mpi strahl-mpi 1x1 overhead_render_s "$(awk -v a="$r" -v b="$br" 'BEGIN { printf "%.3f", a - b }')"
	fi
done
[ "$NCPU" -lt 4 ] && echo "   this machine has $NCPU cores: 4 ranks run oversubscribed (mpirun --oversubscribe), so the speed-up is bounded by $NCPU; beyond it the figures show the MPI path's cost"
fi
fi
echo "wrote $CSV"
