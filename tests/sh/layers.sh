#!/bin/sh
# The stages only look down (README, "How the code is laid out"):
# tools/layers.sh passes on the tree, and fails, naming file and line, on a
# planted include that breaks the rule and on a planted include circle.
set -u
ROOT=${ROOT:-$(pwd)}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
say() { echo "layers: $*"; fail=1; }

out=$(sh "$ROOT/tools/layers.sh" "$ROOT" 2>&1) || { say "the tree breaks the rule:"; printf '%s\n' "$out" | sed 's/^/  | /'; }

# a copy of the tree with one bad include each time
plant() { # NAME FILE LINE-TEXT: insert LINE-TEXT as line 2 of FILE in a fresh copy
	rm -rf "$T/$1"; mkdir -p "$T/$1"
	cp -R "$ROOT/src" "$ROOT/include" "$T/$1/"
	awk -v add="$3" 'NR == 2 { print add } { print }' "$T/$1/$2" > "$T/$1/$2.new" && mv "$T/$1/$2.new" "$T/$1/$2"
}
expect() { # NAME PATTERN: tools/layers.sh fails on the copy and prints PATTERN
	got=$(sh "$ROOT/tools/layers.sh" "$T/$1" 2>&1); rc=$?
	[ "$rc" -eq 1 ] || say "$1: exit $rc, want 1"
	printf '%s\n' "$got" | grep -q -- "$2" || { say "$1: no line matching '$2' in:"; printf '%s\n' "$got" | sed 's/^/  | /'; }
}

# the tracer reading the scene graph
plant render_scene src/render/trace.c '#include "strahl/scene.h"'
expect render_scene '^src/render/trace.c:2: #include "strahl/scene.h": render may not include scene'
# lowering calling the tracer
plant lower_render src/lower/bvh.h '#include "render/trace.h"'
expect lower_render '^src/lower/bvh.h:2: #include "render/trace.h": rform may not include render'
# the evaluator reading the token stream
plant eval_front src/eval/eval.c '#include "front/lex.h"'
expect eval_front '^src/eval/eval.c:2: #include "front/lex.h": eval may not include front'
# util looking up
plant util_up src/util/arena.c '#include "math/vec.h"'
expect util_up '^src/util/arena.c:2: #include "math/vec.h": util may not include math'
# a file of no stage
plant stray src/util/arena.c '#include "nowhere/x.h"'
expect stray '^src/util/arena.c:2: #include "nowhere/x.h" names no file'
# a circle between two modules of one directory
plant circle src/util/arena.h '#include "util/atomic.h"'
[ -f "$T/circle/src/util/atomic.h" ] && grep -q 'util/arena.h' "$T/circle/src/util/atomic.c" &&
	expect circle 'include makes a circle: .*src/util/a.* -> .*src/util/a'

# the README's "How the code is laid out" names every folder of src/
sect=$(sed -n '/^## How the code is laid out/,/^## /p' "$ROOT/README.md")
[ -n "$sect" ] || say "README.md has no section 'How the code is laid out'"
for d in "$ROOT"/src/*/; do
	n=src/$(basename "$d")/
	printf '%s\n' "$sect" | grep -q "^$n" || say "README's layout section does not list $n"
done

[ "$fail" -eq 0 ] && echo "layers: ok"
exit "$fail"
