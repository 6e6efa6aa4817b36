#!/bin/sh
# Pigments, normals and textures inside each other (issue 21, parts 1 and 3):
#   1. nested 30,000 deep — written out (pigment_map in pigment_map) and
#      declared in terms of themselves in a loop (pigment, normal and texture
#      maps) — render with --max-nesting raised: lowering and the render
#      threads size their stacks for the depth (they overran 8 MiB before);
#   2. with the default --max-nesting (10,000) the same scenes stop with a
#      located error naming the option;
#   3. a map naming the pigment before it twice, 40 times over (2^40 parts
#      once expanded, as POV-Ray copies them), stops with a located error
#      naming --max-objects instead of lowering or tracing 2^40 parts.
. "$(dirname "$0")/lib/prelude.sh"
export OMP_NUM_THREADS=2
N=30000
hdr='camera { location <0, 0, -5> look_at 0 }
light_source { <0, 0, -10> color rgb 1 }'
render() { # scene [options]: renders into $T/o.ppm, sets rc and out
	f=$1; shift
	rm -f "$T/o.ppm"
	out=$(cd "$T" && timeout 200 "$STRAHL" render --quiet -W 24 -H 18 "$@" -o o.ppm "$f" 2>&1)
	rc=$?
}
{ echo "$hdr"; awk -v n=$N 'BEGIN { p = "rgb 1";
	printf "sphere { 0, 1 pigment { ";
	for (i = 0; i < n; i++) printf "gradient x pigment_map { [0 ";
	printf "rgb 1";
	for (i = 0; i < n; i++) printf "] [1 rgb 0] } ";
	print "} }" }'; } > "$T/written.scene"
cat > "$T/declared.scene" <<SCENE
$hdr
#declare P = pigment { rgb 1 }
#declare N = normal { bumps 0.5 }
#declare X = texture { pigment { rgb 1 } }
#for (i, 1, $N)
#declare P = pigment { gradient x pigment_map { [0 P] [1 rgb 0] } }
#declare N = normal { gradient x normal_map { [0 N] [1 bumps 0.2] } }
#declare X = texture { gradient x texture_map { [0 X] [1 pigment { rgb 0 }] } }
#end
sphere { 0, 1 pigment { P } normal { N } translate -x }
sphere { 0, 1 texture { X } translate x }
SCENE
for s in written declared; do
	render $s.scene --max-nesting 100000
	[ "$rc" = 0 ] || fail "$s, $N deep: exit $rc: $(printf '%s' "$out" | tail -n 2)"
	[ -s "$T/o.ppm" ] || fail "$s, $N deep: no picture"
	render $s.scene
	[ "$rc" = 1 ] || fail "$s at the default limit: exit $rc, not 1"
	case $out in
	*"$s.scene:"*": error: pigments, normals and textures nested more than 10000 deep (raise it with --max-nesting)"*) ;;
	*) fail "$s at the default limit: $(printf '%s' "$out" | head -n 1 | cut -c 1-200)" ;;
	esac
	[ ! -e "$T/o.ppm" ] || fail "$s at the default limit: a picture was written"
done
cat > "$T/doubled.scene" <<SCENE
$hdr
#declare P = pigment { rgb 1 }
#for (i, 1, 40)
#declare P = pigment { gradient x pigment_map { [0 P] [1 P] } }
#end
sphere { 0, 1 pigment { P } }
SCENE
render doubled.scene
[ "$rc" = 1 ] || fail "doubled: exit $rc, not 1"
case $out in
*"doubled.scene:5:14: error: a pigment, normal or texture of more than 100000000 parts"*"--max-objects"*) ;;
*) fail "doubled: $(printf '%s' "$out" | head -n 1 | cut -c 1-200)" ;;
esac
[ $fails -eq 0 ]
