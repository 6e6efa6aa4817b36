#!/bin/sh
# layers.sh - the include rule of the code's stages (README, "How the code
# is laid out"), checked on every #include "..." under src/ and include/.
#   sh tools/layers.sh [ROOT]      exit 0 when the tree keeps the rule;
#                                  otherwise one "file:line: ..." per breach, exit 1
#
# Stages, lowest first; each may include its own headers and those of the
# stages listed for it, nothing else:
#   util    util
#   math    util math
#   diag    util math diag
#   scene   util math diag scene            (src/scene, strahl/scene.h, strahl/types.h)
#   eval    util math diag scene eval       (never the token stream or front.h)
#   front   ... eval front                  (src/front, grammar's generated headers, strahl/compile.h)
#   rform   util math rform + strahl/types.h
#           (the render form: src/lower/rform*.h and src/lower/bvh.h, what lowering
#           fills and the tracer reads)
#   lower   util math diag scene rform lower (src/lower, strahl/lower.h)
#   render  util math rform render + strahl/types.h
#           (src/render, strahl/render.h: never scene.h, lowering, the front end or eval)
#   image   util math image                 (src/image, strahl/image.h: nothing of the tracer)
#   app     everything                      (src/main.c, src/app, src/mpi, strahl/cli.h)
# Besides, no circle between two modules (a module is a .c file with its .h:
# src/render/shape.c and shape.h are one), within a directory or across.
set -u
root=${1:-.}
cd "$root" || exit 2
files=$(find src include -name '*.[ch]' 2>/dev/null | LC_ALL=C sort)
[ -n "$files" ] || { echo "layers.sh: no sources under $root/src" >&2; exit 2; }

# every include as "FILE LINE TARGET", TARGET as the compiler resolves it
# (the file's own directory first, then -Iinclude -Isrc -Ibuild/gen)
for f in $files; do
	awk -v f="$f" '/^[ \t]*#[ \t]*include[ \t]*"/ {
		t = $0; sub(/^[^"]*"/, "", t); sub(/".*$/, "", t); print f, FNR, t }' "$f"
done | awk -v sources="$files" '
function layer(p) {
	if (p ~ /^src\/util\//) return "util"
	if (p ~ /^src\/math\//) return "math"
	if (p ~ /^src\/diag\//) return "diag"
	if (p ~ /^src\/scene\// || p == "include/strahl/scene.h" || p == "include/strahl/types.h") return "scene"
	if (p ~ /^src\/eval\//) return "eval"
	if (p ~ /^src\/front\// || p ~ /^gen\// || p == "include/strahl/compile.h") return "front"
	if (p ~ /^src\/lower\/rform[^\/]*\.h$/ || p == "src/lower/bvh.h") return "rform"
	if (p ~ /^src\/lower\// || p == "include/strahl/lower.h") return "lower"
	if (p ~ /^src\/render\// || p == "include/strahl/render.h") return "render"
	if (p ~ /^src\/image\// || p == "include/strahl/image.h") return "image"
	if (p == "src/main.c" || p ~ /^src\/(app|mpi)\// || p == "include/strahl/cli.h") return "app"
	return "?"
}
function allowed(from, to, target) {
	if (from == to || from == "app") return 1
	if (index(" " ok[from] " ", " " to " ")) return 1
	if ((from == "rform" || from == "render") && target == "include/strahl/types.h") return 1
	return 0
}
function module(p) { sub(/\.[ch]$/, "", p); return p }
function visit(m, path,    k, n, i, e) {
	state[m] = 1; stack[++depth] = m
	n = split(edges[m], e, " ")
	for (i = 1; i <= n; i++) {
		if (e[i] == "") continue
		if (state[e[i]] == 1) {
			cyc = ""
			for (k = depth; k >= 1 && stack[k] != e[i]; k--) ;
			for (; k <= depth; k++) cyc = cyc stack[k] " -> "
			cyc = cyc e[i]
			print where[m " " e[i]] ": include makes a circle: " cyc; bad++
		} else if (state[e[i]] == 0) visit(e[i])
	}
	depth--; state[m] = 2
}
BEGIN {
	ok["util"] = ""
	ok["math"] = "util"
	ok["diag"] = "util math"
	ok["scene"] = "util math diag"
	ok["eval"] = "util math diag scene"
	ok["front"] = "util math diag scene eval"
	ok["rform"] = "util math"
	ok["lower"] = "util math diag scene rform"
	ok["render"] = "util math rform"
	ok["image"] = "util math"
	n = split(sources, s, /[ \n]+/)
	for (i = 1; i <= n; i++) have[s[i]] = 1
	bad = 0
}
{
	f = $1; line = $2; t = $3
	dir = f; sub(/\/[^\/]*$/, "", dir)
	if ((dir "/" t) in have) target = dir "/" t
	else if (("include/" t) in have) target = "include/" t
	else if (("src/" t) in have) target = "src/" t
	else if (t ~ /\.(tab|lex)\.h$/) target = "gen/" t
	else { print f ":" line ": #include \"" t "\" names no file of the tree"; bad++; next }
	lf = layer(f); lt = layer(target)
	if (lf == "?") { print f ":" line ": " f " belongs to no stage (tools/layers.sh)"; bad++; next }
	if (!allowed(lf, lt, target)) {
		print f ":" line ": #include \"" t "\": " lf " may not include " lt " (" target ")"
		bad++
	}
	mf = module(f); mt = module(target)
	if (mf != mt && target !~ /^gen\// && !((mf " " mt) in where)) {
		edges[mf] = edges[mf] " " mt; where[mf " " mt] = f ":" line
		mods[mf] = 1; mods[mt] = 1
	}
}
END {
	for (m in mods) if (state[m] == 0) visit(m)
	exit bad > 0
}'
