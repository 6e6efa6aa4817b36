#!/bin/sh
# The fuzz dictionary follows the language: tests/fuzz/sdl.dict is what
# tests/fuzz/gen_dict.sh makes of today's sources, and it holds every
# reserved word, every directive and every punctuation character the lexer
# knows; the replay program runs a file through both harnesses.
set -u
cd "${ROOT:-.}" || exit 1
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
sh tests/fuzz/gen_dict.sh "$T/sdl.dict"
cmp -s "$T/sdl.dict" tests/fuzz/sdl.dict ||
	{ echo "FAIL: tests/fuzz/sdl.dict is stale: run sh tests/fuzz/gen_dict.sh"; fails=$((fails + 1)); }
for w in sphere declare scallop_wave vstr max_trace_level; do
	grep -q "^kw_$w=\"$w\"\$" "$T/sdl.dict" || { echo "FAIL: keyword $w missing"; fails=$((fails + 1)); }
done
n=$(sed -n '/names\[KW_COUNT\]/,/^};/p' src/front/keywords.c | grep -o '"[a-z_0-9]*"' | wc -l)
k=$(grep -c '^kw_' "$T/sdl.dict")
[ "$n" -gt 400 ] && [ "$n" = "$k" ] || { echo "FAIL: $k keywords in the dictionary, $n in keywords.c"; fails=$((fails + 1)); }
for d in declare local undef if ifdef ifndef while for switch macro include version default debug \
	warning error render statistics end break else elseif case range fopen fclose read write; do
	grep -q "^dir_$d=\"#$d\"\$" "$T/sdl.dict" || { echo "FAIL: directive #$d missing"; fails=$((fails + 1)); }
done
for c in '{' '}' '[' ']' '<' '>' '@' '$' '^' '%' '~' '`' '|' '&' '!' '?' ':' ';'; do
	grep -qF "=\"$c\"" "$T/sdl.dict" || { echo "FAIL: punctuation $c missing"; fails=$((fails + 1)); }
done
grep -qF 'op_c92="\\"' "$T/sdl.dict" || { echo "FAIL: backslash not escaped"; fails=$((fails + 1)); }
# the replay: both harnesses, or one
B=${B:-build}
printf 'sphere { 0, 1 pigment { rgb 1 } }\n' > "$T/s.scene"
for h in "" --lower --render; do
	"$B/tests/fuzz_replay" $h "$T/s.scene" || { echo "FAIL: fuzz_replay $h"; fails=$((fails + 1)); }
done
"$B/tests/fuzz_replay" "$T/none" 2>/dev/null && { echo "FAIL: replay of a missing file exits 0"; fails=$((fails + 1)); }
exit $fails
