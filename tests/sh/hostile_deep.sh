#!/bin/sh
# Depths the input controls never overrun a fixed stack (issue 21, part 1):
#   1. 60,000 nested unions, written out and made by a recursive macro, and
#      3,000 nested merges (CSG tests at render time), render;
#   2. a ray through 300 concentric see-through shells at max_trace_level
#      256 (each surface passed straight on keeps the ray's level: 600
#      levels of recursion) and a cascade of 200 refracting shells with
#      adc_bailout 0 (256 levels) reach the red core at the centre, on two
#      threads; in a normal build with the main stack limited to 512 KB (the
#      render threads size their own stacks), in a sanitizer build at the
#      default stack (ASan frames are about twice as large).
. "$(dirname "$0")/lib/prelude.sh"
if grep -q __asan_init "$STRAHL" 2>/dev/null; then SAN=1; else SAN=0; fi
export OMP_NUM_THREADS=2

hdr='camera { location <0, 0, -4> look_at 0 }
light_source { <2, 4, -3> color rgb 1 }
#declare S = sphere { 0, 1 pigment { rgb 1 } }'
N=60000
M=3000
render() { # scene [options]: renders into $T/o.ppm, sets rc and out
	f=$1; shift
	rm -f "$T/o.ppm"
	out=$(cd "$T" && timeout 120 "$STRAHL" render --quiet "$@" -o o.ppm "$f" 2>&1)
	rc=$?
}
deep() { # what scene [options]
	w=$1; f=$2; shift 2
	if [ "$w" != "$M nested merges" ] || [ "$SAN" = 1 ]; then
		render "$f" --max-nesting 100000 --max-macro-depth 100000 "$@"
	else
		out=$( (ulimit -s 1024 && cd "$T" && timeout 120 "$STRAHL" render --quiet "$@" -o o.ppm "$f") 2>&1)
		rc=$?
	fi
	[ "$rc" = 0 ] || fail "$w: exit $rc: $(printf '%s' "$out" | tail -n 2)"
	[ -s "$T/o.ppm" ] || fail "$w: no picture"
}
{ echo "$hdr"; awk -v n=$N 'BEGIN { for (i = 0; i < n; i++) print "union { object { S }";
	print "object { S }"; for (i = 0; i < n; i++) print "}" }'; } > "$T/unions.scene"
deep "$N nested unions" unions.scene -W 32 -H 24
{ echo "$hdr"; echo "#macro U(N) #if (N > 0) union { object { S } U(N - 1) } #else object { S } #end #end"
  echo "U($N)"; } > "$T/macro.scene"
deep "$N nested unions by a recursive macro" macro.scene -W 32 -H 24
# a ray tests each level's hits against the merge below it (quadratic in
# the depth, as in POV-Ray): fewer levels, a small picture, and in a normal
# build a main stack of 1 MB (the lowering and the CSG tests at 8 KB and
# 0.4 KB a level overran it)
M=3000
{ echo "$hdr"; awk -v n=$M 'BEGIN { for (i = 0; i < n; i++) printf "merge { sphere { <%d, 0, 0>, 0.5 pigment { rgb 1 } }\n", i % 2;
	print "object { S }"; for (i = 0; i < n; i++) print "}" }'; } > "$T/merges.scene"
deep "$M nested merges" merges.scene -W 4 -H 3

# the centre pixel of $T/o.ppm (W x H): "R G B"
centre() {
	tail -c $(($1 * $2 * 3)) "$T/o.ppm" | od -An -tu1 -j $(((($2 / 2) * $1 + $1 / 2) * 3)) -N3 | tr -s ' ' | sed 's/^ //'
}
# 128 x 128: two threads render (a smaller picture renders on one); the
# shells cover the centre only, so few rays go deep
cam='camera { location <0, 0, -4000> look_at 0 angle 20 }
background { rgb <0, 0, 1> }'
core='sphere { 0, 150 pigment { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } }'
{ echo "global_settings { max_trace_level 256 }"; echo "$cam"
  awk 'BEGIN { for (i = 0; i < 300; i++)
	printf "sphere { 0, %g hollow pigment { rgbt 1 } finish { ambient 0 diffuse 0 } }\n", 300 - i * 0.5 }'
  echo "$core"; } > "$T/shells.scene"
{ echo "global_settings { max_trace_level 256 adc_bailout 0 }"; echo "$cam"
  awk 'BEGIN { for (i = 0; i < 200; i++)
	printf "sphere { 0, %g pigment { rgbf 1 } finish { ambient 0 diffuse 0 } interior { ior %s } }\n", 300 - i * 0.7, i % 2 ? "1/1.01" : "1.01" }'
  echo "$core"; } > "$T/glass.scene"
for s in shells glass; do
	if [ "$SAN" = 1 ]; then
		render $s.scene -W 128 -H 128
	else
		out=$( (ulimit -s 512 && cd "$T" && timeout 120 "$STRAHL" render --quiet -W 128 -H 128 -o o.ppm $s.scene) 2>&1)
		rc=$?
	fi
	[ "$rc" = 0 ] || { fail "$s: exit $rc: $(printf '%s' "$out" | tail -n 2)"; continue; }
	c=$(centre 128 128)
	[ "$c" = "255 0 0" ] || fail "$s: the centre is '$c', not the red core (255 0 0)"
done

[ "$fails" = 0 ] || exit 1
echo "hostile_deep: ok"
