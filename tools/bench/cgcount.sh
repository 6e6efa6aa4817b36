#!/bin/sh
# cgcount.sh - callgrind instruction counts (repeatable on a busy machine) of
# the two scenes that a refactoring must not slow: the N=100 sphere grid
# rendered at 320x240 on one thread, and the #while loop that creates
# 1,000,000 spheres, compiled (strahl check) and rendered at 32x24.
#   sh tools/bench/cgcount.sh STRAHL [WORKDIR]
set -u
strahl=$1; D=${2:-build/bench}
mkdir -p "$D"
here=$(cd "$(dirname "$0")/.." && pwd)
sed -n '/^grid() {/,/^}/p' "$here/bench.sh" > "$D/grid_fn.sh"
. "$D/grid_fn.sh"
grid 100 > "$D/cg_grid100.scene"
cat > "$D/cg_loop.scene" <<'SC'
#declare I = 0;
#while (I < 1000000)
  sphere { <mod(I, 1000), 0, div(I, 1000)>, 0.4 }
  #declare I = I + 1;
#end
SC
count() { # NAME COMMAND...
	name=$1; shift
	valgrind --tool=callgrind --dump-instr=no --callgrind-out-file="$D/cg.$name" "$@" >/dev/null 2>"$D/cg.$name.log"
	ir=$(sed -n 's/^summary: *//p' "$D/cg.$name" | head -n 1)
	printf '%-28s %15s instructions\n' "$name" "$ir"
}
count grid100-render "$strahl" render --quiet --threads 1 -W 320 -H 240 -o "$D/cg_grid.png" "$D/cg_grid100.scene"
count loop1m-check "$strahl" check "$D/cg_loop.scene"
count loop1m-render "$strahl" render --quiet --threads 1 -W 32 -H 24 -o "$D/cg_loop.png" "$D/cg_loop.scene"
