#!/bin/sh
# bench_mesh.sh - make bench's intersection-only harness (build/bench/
# strahl_mesh, tools/bench/strahl_mesh.c) traces the rays strahl render
# traces: on meshes of tools/bench/mesh2.sh (black background) the pixels
# its hit mask marks are exactly the pixels a render colours, and where
# Embree is installed (make bench installs it) Embree's harness hits as
# many on the same rays, so the bench's ratio compares like with like.
. "$(dirname "$0")/lib/prelude.sh"
X=$ROOT/$B/bench/strahl_mesh
[ -x "$X" ] || { echo "no harness at $X (make $B/bench/strahl_mesh)" >&2; exit 1; }
cd "$T" || exit 1
W=64 H=48
flags() { # FILE BYTES-PER-PIXEL: one line per pixel, 1 where any byte is not 0
	tail -c $((W * H * $2)) "$1" | od -An -v -tu1 | awk -v k="$2" '{ for (i = 1; i <= NF; i++) {
		s += $i; if (++n % k == 0) { print (s > 0); s = 0 } } }'
}
for n in 200 20000; do
	sh "$ROOT/tools/bench/mesh2.sh" $n > m.pov
	set -- $("$X" m.pov $W $H 0.01 mask.pgm) || { fail "strahl_mesh on $n triangles: exit $?"; continue; }
	hits=${7:-none}
	"$STRAHL" render --quiet -W $W -H $H +FP -o m.ppm m.pov 2>err || { fail "render of $n triangles: $(cat err)"; continue; }
	flags mask.pgm 1 > a.txt; flags m.ppm 3 > b.txt
	[ "$(wc -l < a.txt)" = $((W * H)) ] || fail "$n triangles: the mask has $(wc -l < a.txt) pixels"
	cmp -s a.txt b.txt || fail "$n triangles: the harness's hits ($(grep -c 1 a.txt)) are not the render's coloured pixels ($(grep -c 1 b.txt))"
	[ "$(grep -c 1 a.txt)" = "$hits" ] && [ "$hits" -gt 0 ] || fail "$n triangles: $hits hits, the mask says $(grep -c 1 a.txt)"
	if [ -f /usr/include/embree3/rtcore.h ]; then
		[ -x embree_mesh ] || ${CC:-cc} -std=c99 -O2 -o embree_mesh "$ROOT/tools/bench/embree_mesh.c" -lembree3 -lm ||
			{ fail "embree_mesh did not build"; continue; }
		set -- $(./embree_mesh m.pov $W $H 0.01)
		[ "${7:-}" = "$hits" ] || fail "$n triangles: Embree hits ${7:-none}, strahl's harness $hits"
	else
		echo "note: Embree is not installed here: its hits were not compared"
	fi
	echo "ok   $n triangles: $hits hits, the render's pixels"
done
[ $fails -eq 0 ] && echo "bench_mesh: ok"
[ $fails -eq 0 ]
