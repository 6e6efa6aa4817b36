#!/bin/sh
# pov_spline.sh - spline { } values against POV-Ray 3.7 itself: a scene
# prints S(t) of every kind (and S(t, kind), copies, floats, 5 terms,
# repeated and unsorted t, one entry) for t before, inside and after the
# range with #debug; strahl's lines must be POV-Ray's, character for
# character.  Then the errors POV-Ray gives, located, from strahl.
set -u
STRAHL=${STRAHL:-build/strahl}
case $STRAHL in /*) ;; *) STRAHL=$(pwd)/$STRAHL ;; esac
T=$(mktemp -d /tmp/strahl-spline-XXXXXX) || exit 1
trap 'rm -rf "$T"' EXIT
cd "$T" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
cat > v.pov <<'SC'
#version 3.7;
global_settings { assumed_gamma 1 }
#declare S = spline { linear_spline 0,<0,0> 1,<1,1> 1,<5,5> 0,<9,9> 2, <3,1> 1.5 <2,-1> }
#declare Q = spline { quadratic_spline -1, <0,1,2> 0,<1,0,3> 1,<1,1,1>, 3, <4,0,1> 4 <2,2,2> }
#declare C = spline { cubic_spline -1, <0,1,2> 0,<1,0,3> 1,<1,1,1>, 3, <4,0,1> 4 <2,2,2> }
#declare N = spline { natural_spline -1, <0,1,2> 0,<1,0,3> 1,<1,1,1>, 3, <4,0,1> 4 <2,2,2> }
#declare N2 = spline { N 5, <1,2,3,4>, -2, <1,1,1,1> }
#declare K = spline { N linear_spline cubic_spline }
#declare F = spline { 0, 1 1, 3 }
#declare One = spline { cubic_spline 2, <1,2,3,4,5> }
#declare Two = spline { cubic_spline 0, <1,2,3> 1, <3,2,1> }
#declare Q2 = spline { quadratic_spline 0, <1,2,3> 1, <3,2,1> }
#declare Big = spline { natural_spline #for (I, 0, 99) I, <sin(I), cos(I*0.7), I*I/100> #end }
#macro P(A) #debug concat(vstr(5, A, ",", 0, 6), "\n") #end
#for (T, -1.5, 5, 0.35)
P(S(T)) P(Q(T)) P(C(T)) P(N(T)) P(N2(T)) P(K(T)) P(F(T)) P(One(T)) P(Two(T)) P(Q2(T))
P(Q(T, cubic_spline)) P(C(T, natural_spline)) P(N(T, linear_spline)) P(S(T, quadratic_spline))
#end
#for (T, -1, 100, 0.73) P(Big(T)) P(Big(T, cubic_spline)) #end
#declare V = S(0.5);
P(V)
#declare S3 = S;
#debug concat(str(S3(1.5).y, 0, 6), " ", str(One(0).t, 0, 6), " ", str(F(0.25).u, 0, 6), "\n")
#declare A = array[2] { Q, C }
P(A[1](0.5))
sphere { S(0.5) + 1, 1 }
SC
if command -v povray >/dev/null 2>&1; then
	povray -D -GA +GDpov.txt -F +W8 +H8 +Iv.pov >/dev/null 2>&1 || fail "povray could not read v.pov"
	"$STRAHL" render -F -W 8 -H 8 +GDst.txt v.pov > st.out 2> st.err || fail "strahl v.pov: $(head -3 st.err)"
	if [ "$(wc -l < pov.txt)" -lt 200 ]; then fail "povray printed only $(wc -l < pov.txt) lines"
	elif ! cmp -s pov.txt st.txt; then fail "S(t) differs from POV-Ray's:"; diff pov.txt st.txt | head -10; fi
else
	echo "pov_spline: povray not installed: the comparison is skipped, the errors are checked"
fi
# the errors: each a located one, nothing half done
err() { # want scene-tail
	want=$1; shift
	printf '#version 3.7;\n#declare A = %s\n' "$1" > e.pov
	if "$STRAHL" render --quiet -F -W 8 -H 8 e.pov > e.out 2>&1; then fail "accepted: $1"
	elif ! grep -q "^e.pov:2:[0-9]*: error: .*$want" e.out; then fail "$1: $(head -1 e.out) (wanted '$want')"; fi
}
err 'needs at least one entry' 'spline { }'
err 'needs at least one entry' 'spline { cubic_spline }'
err "expected a numeric expression, found '}'" 'spline { 0 }'
err "expected a spline entry or '}'" 'spline { 0, 1 sphere }'
err 'expected linear_spline, quadratic_spline, cubic_spline or natural_spline' 'spline { 0, 1 } #declare B = A(0, 1);'
err 'expected a float, found a vector' 'spline { 0, 1 } #declare B = A(<1, 2>);'
err "expected '(' after the spline 'A' (its value is S(t)), found ','" 'spline { 0, 1 } sphere { A, 1 }'
err "needs a value with at least 3 components" 'spline { 0, 1 } #declare B = A(0).z;'
[ "$fails" -eq 0 ] && echo "pov_spline: ok"
exit "$fails"
