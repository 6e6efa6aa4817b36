#!/bin/sh
# export_deep.sh - strahl export of deep scenes (issue #21 part 3): objects
# are written from a stack of jobs, not by recursion, so 100,000 nested
# unions (a limit raised with --max-nesting) export without overrunning the
# C stack (before: a segfault, exit 139), the output is linear in the
# nesting (10,000 vs 100,000 levels), and the file reads back to the same
# export. A
# height_field, whose heights have no source form, is written as a stub
# with an #error, not a crash (before: a segfault); so are image maps and
# bump maps. strahl check --dump of the same nesting is linear and needs no
# deep C stack either.
. "$(dirname "$0")/lib/prelude.sh"
[ -x "$STRAHL" ] || { echo "no strahl binary at $STRAHL" >&2; exit 1; }
cd "$T" || exit 1
nest() { # N file: N unions inside each other, a sphere in each
	awk -v n="$1" 'BEGIN { for (i = 0; i < n; i++) printf "union { sphere { 0, 1 } "
		for (i = 0; i < n; i++) printf "}"; print "" }' > "$2"
}
nest 10000 n10k.pov
nest 100000 n100k.pov
for n in 10k 100k; do
	"$STRAHL" export --max-nesting 300000 -o "e$n.pov" "n$n.pov" 2>err; rc=$?
	[ "$rc" = 0 ] || fail "export of $n nested unions: exit $rc ($(grep -v warning err | head -n 3))"
done
a=$(wc -c < e10k.pov); b=$(wc -c < e100k.pov)
[ "$b" -gt $((9 * a)) ] && [ "$b" -lt $((11 * a)) ] || fail "export not linear: 10k levels $a bytes, 100k: $b bytes"
# the file reads back to the same scene graph: its export is the export
"$STRAHL" export --max-nesting 300000 -o e2.pov e10k.pov 2>/dev/null || fail "export of the exported file"
cmp -s e10k.pov e2.pov || fail "export of the exported 10k unions differs from the first export"
# strahl check --dump of the same: from a stack of its own (the recursion
# overran the stack under ASan), and linear: levels past 32 say their level
# instead of indenting further (before: 10 GB of spaces for 100k levels)
for n in 10k 100k; do
	"$STRAHL" check --max-nesting 300000 --dump "n$n.pov" 2>err > "d$n.txt"; rc=$?
	[ "$rc" = 0 ] || fail "check --dump of $n nested unions: exit $rc ($(grep -v warning err | head -n 3))"
done
a=$(wc -c < d10k.txt); b=$(wc -c < d100k.txt)
[ "$b" -gt $((9 * a)) ] && [ "$b" -lt $((12 * a)) ] || fail "check --dump not linear: 10k levels $a bytes, 100k: $b bytes"
grep -q '^                                                                \[level 99999\] sphere' d100k.txt ||
	fail "check --dump: no '[level 99999] sphere' line at 32 levels of indentation"
# a height field: no crash, the #error says why
printf 'P2 2 2 255 0 64 128 255\n' > hf.pgm
printf 'height_field { pgm "hf.pgm" smooth scale 2 }\n' > hf.pov
"$STRAHL" export -o ehf.pov hf.pov 2>err || fail "export of a height_field: exit $? ($(cat err))"
grep -qF '#error "strahl export: a height_field cannot be exported"' ehf.pov || fail "height_field: no #error in $(cat ehf.pov)"
# a bump_map and an image_map: an #error each (before: a name read past
# its table, and nothing)
printf 'sphere { 0, 1 pigment { image_map { pgm "hf.pgm" } } normal { bump_map { pgm "hf.pgm" bump_size 2 } } }\n' > im.pov
"$STRAHL" export -o eim.pov im.pov 2>err || fail "export of a bump_map: exit $? ($(cat err))"
grep -qF '#error "strahl export: a bump_map cannot be exported"' eim.pov || fail "bump_map: no #error in $(cat eim.pov)"
grep -qF '#error "strahl export: an image_map or image_pattern cannot be exported"' eim.pov ||
	fail "image_map: no #error in $(cat eim.pov)"
[ $fails -eq 0 ] && echo "export_deep: ok"
[ $fails -eq 0 ]
