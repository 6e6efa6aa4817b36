#!/bin/sh
# The block memo (src/front/blkmemo.c): a constant finish { } of a loop or
# macro body is read once and taken on the later passes.  What a loop makes
# must be what the same statements written out pass by pass make (the
# export of both is the same), whatever changes between the passes: the
# #default finish under the block, a directive or identifier inside it, a
# macro's base; and every pass still gives its warnings and errors.
. "$(dirname "$0")/lib/prelude.sh"

head='#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -8> look_at 0 }
light_source { <5, 5, -5> rgb 1 }
#declare P = 0.25;'
# one pass of the body, $1 the pass (0 ..), as the loop's body is and as
# it is written out
body() {
	cat <<SC
sphere { <$1, 0, 0>, 0.4 pigment { rgb <$1/4, 0.5, 0.2> } finish { phong 0.8 reflection 0.15 } }
sphere { <$1, 1, 0>, 0.4 finish { specular 0.5 } pigment { rgb 1 } finish { diffuse 0.3 } }
sphere { <$1, 2, 0>, 0.4 texture { pigment { rgb 0.5 } finish { reflection { 0.1, 0.5 fresnel on } metallic } } }
sphere { <$1, 3, 0>, 0.4 finish { phong 0.5 #if ($1 = 1) specular 1 #end } }
sphere { <$1, 4, 0>, 0.4 finish { phong P } }
M($1)
#if ($1 = 1) #default { finish { phong 0.3 ambient 0.2 } } #end
#if ($1 = 2) #declare P = 0.75; #end
SC
}
macro='#macro M(K) sphere { <K, 5, 0>, 0.3 finish { brilliance 2 } } #end'
{
	printf '%s\n' "$head" "$macro" '#declare I = 0;' '#while (I < 4)'
	body I
	printf '%s\n' '#declare I = I + 1;' '#end'
	# the same block from two macros' bases: a finish identifier first
	printf '%s\n' '#declare FA = finish { phong 1 }' '#declare FB = finish { specular 1 }'
	printf '%s\n' '#macro N(F) sphere { 0, 1 finish { F } finish { diffuse 0.2 } } #end'
	printf '%s\n' '#for (K, 0, 3) #if (mod(K, 2) = 0) N(FA) #else N(FB) #end #end'
} > "$T/loop.scene"
{
	printf '%s\n' "$head" "$macro"
	for i in 0 1 2 3; do body $i; done
	printf '%s\n' '#declare FA = finish { phong 1 }' '#declare FB = finish { specular 1 }'
	printf '%s\n' '#macro N(F) sphere { 0, 1 finish { F } finish { diffuse 0.2 } } #end'
	printf '%s\n' 'N(FA) N(FB) N(FA) N(FB)'
} > "$T/flat.scene"
a=$(cd "$T" && "$STRAHL" export loop.scene 2>&1) || fail "the loop: $a"
b=$(cd "$T" && "$STRAHL" export flat.scene 2>&1) || fail "written out: $b"
[ -n "$a" ] && [ "$a" = "$b" ] || fail "the loop's export differs from the same passes written out"
# the #default finish reached the spheres after it (its ambient), and P did
n=$(printf '%s\n' "$a" | grep -c 'ambient rgb <0.20000000000000001')
[ "$n" -gt 0 ] || fail "no sphere has the #default finish's ambient"
printf '%s\n' "$a" | grep -qF 'phong 0.75' || fail "finish { phong P } after P changed"

# every pass warns; an error ends the loop (at its first pass)
printf '%s\n' '#for (I, 1, 5)' '  sphere { I*x, 0.5 finish { roughness 0 } }' '#end' > "$T/warn.scene"
out=$(cd "$T" && "$STRAHL" check warn.scene 2>&1) || fail "warn.scene: $out"
n=$(printf '%s\n' "$out" | grep -c 'warn.scene:2:30: warning: zero roughness ignored')
[ "$n" = 5 ] || fail "5 passes gave $n warnings: $out"
printf '%s\n' '#for (I, 1, 3)' '  sphere { I*x, 0.5 finish { reflection_exponent 0 } }' '#end' > "$T/err.scene"
out=$(cd "$T" && "$STRAHL" check err.scene 2>&1); rc=$?
[ "$rc" = 1 ] || fail "err.scene: exit $rc"
n=$(printf '%s\n' "$out" | grep -c 'err.scene:2:30: error: reflection_exponent must not be 0')
[ "$n" = 1 ] || fail "the loop stops at its first error; $n errors: $out"
# a feature strahl does not model, in a macro called in a loop: refused
printf '%s\n' '#macro S() sphere { 0, 1 finish { phong 1 } pigment { tiling 1 } } #end' \
	'#for (I, 1, 3)' '  sphere { I*x, 0.5 finish { phong 1 } }' '  #if (I = 3) S() #end' '#end' > "$T/uns.scene"
out=$(cd "$T" && "$STRAHL" check uns.scene 2>&1); rc=$?
[ "$rc" = 1 ] && printf '%s\n' "$out" | grep -qF "'tiling'" ||
	fail "tiling in a macro: exit $rc: $out"
[ $fails -eq 0 ] && echo "block_memo: ok"
[ $fails -eq 0 ]
