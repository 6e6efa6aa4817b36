#!/bin/sh
# parse_queries.sh - trace(), inside(), min_extent()/max_extent() and
# vturbulence() at parse time (issue #19): the #debug text of a scene that
# asks them about many shapes, against POV-Ray 3.7's (recorded here from
# povray, and compared with povray itself when it is installed).  A
# negative zero prints as POV-Ray's "-0.00000" only where its sign is the
# same, so both sides drop that sign before the comparison.
. "$(dirname "$0")/lib/prelude.sh"
case $STRAHL in /*) ;; *) STRAHL=$(pwd)/$STRAHL ;; esac
cd "$T" || exit 1
cat > q.pov <<'SCENE'
#macro E(Name, O) #debug concat(Name, " ", vstr(3, min_extent(O), ",", 0, 5), " / ", vstr(3, max_extent(O), ",", 0, 5), "\n") #end
#macro E0(Name, O) #debug concat(Name, " ", vstr(3, min_extent(O)/1e10, ",", 0, 1), " / ", vstr(3, max_extent(O)/1e10, ",", 0, 1), "\n") #end
E("sphere", sphere { <1,2,3>, 0.5 })
E("sphere_xf", sphere { <1,2,3>, 0.5 scale <1,2,3> rotate 30*y translate x })
E("sphere_rot", sphere { <0.5,0,0>, 0.6 rotate 60*y })
E("box_rot", box { <-1,-1,-1>, <1,2,3> rotate <0,45,0> })
E("cyl", cylinder { <0,0,0>, <1,1.5,0.3>, 0.3 })
E("cone", cone { <0,0,0>, 0.6, <0.8,1.2,-0.4>, 0.2 })
E("torus", torus { 2, 0.5 rotate 45*x })
E("disc", disc { 0, <1,1,0>, 0.6 })
E("union", union { sphere{0,1} box{<2,2,2>,<3,3,3>} })
E("inter", intersection { sphere{0,1} box{<0,0,0>,<3,3,3>} })
E("diff", difference { sphere{0,1} box{<0,0,0>,<3,3,3>} })
E("inter_plane", intersection { plane { y, 1 } sphere {0, 2} })
E0("union_plane", union { sphere{0,1} plane{y,0} })
E("tri", triangle { <0,0,0>, <1,0,0>, <0,1,2> })
E("superell", superellipsoid { <0.5,0.5> })
E("blob", blob { threshold 0.5 sphere { 0, 1, 1 } sphere { x, 1, 1 } })
E("quadric", quadric { <1,4,9>, <0,0,0>, <2,0,-18>, -2 rotate 30*z })
E0("light", light_source { <1,2,3> 1 })
#declare N = <9,9,9>;
#macro T(Name, O, A, B) #local P = trace(O, A, B, N); #debug concat(Name, " ", vstr(3, P, ",", 0, 5), " n ", vstr(3, N, ",", 0, 5), " in ", str(inside(O, A), 0, 0), "\n") #end
T("t_sphere", sphere { 0, 1 }, <0,0,-5>, z)
T("t_miss", sphere { 0, 1 }, <0,3,-5>, z)
T("t_from_inside", sphere { 0, 1 }, <0,0,0>, <0,0,3>)
T("t_box", box { -1, 1 rotate 45*y }, <0,0,-5>, z)
T("t_diff", difference { box { -1, 1 } sphere { <0,0,-1>, 0.5 } }, <0.3,0.2,-5>, z)
T("t_inverse", sphere { 0, 1 inverse }, <0,0,-5>, z)
T("t_union", union { sphere { 0, 1 } sphere { <0,0,-2>, 0.5 } scale 2 translate x }, <1,0,-9>, <0,0,2>)
T("t_plane", plane { y, 0 }, <0,3,0>, <1,-1,0.5>)
T("t_ellipsoid", sphere { 0, 1 scale <1,2,3> }, <0.5,0,-9>, z)
T("t_mesh", mesh { triangle { <-1,-1,0>, <1,-1,0>, <0,1,0> } inside_vector z }, <0,0,-3>, z)
#debug concat("vt ", vstr(3, vturbulence(2, 0.5, 6, <0.3,0.7,1.1>), ",", 0, 6), "\n")
#debug concat("vt2 ", vstr(3, vturbulence(2.5, 0.6, 3, <10.3,-2.7,4.1>), ",", 0, 6), "\n")
#debug concat("vt3 ", vstr(3, vturbulence(2, 0.5, 0, <1,2,3>), ",", 0, 6), "\n")
#debug concat("vt4 ", vstr(3, vturbulence(2, 0.5, 15, <1,2,3>), ",", 0, 6), "\n")
#declare S = sphere { 0, 1 }
#if (inside(S, <0,0,0>)) #debug "if_inside ok\n" #end
#while (inside(S, <0,0,0>) & !defined(Once)) #debug "while_inside ok\n" #declare Once = 1; #end
SCENE
cat > want.txt <<'WANT'
sphere 0.50000,1.50000,2.50000 / 1.50000,2.50000,3.50000
sphere_xf 5.18301,3.00000,5.74519 / 7.54904,5.00000,8.84327
sphere_rot -0.35000,-0.60000,-1.03301 / 0.85000,0.60000,0.16699
box_rot -1.41421,-1.00000,-1.41421 / 2.82843,2.00000,2.82843
cyl -0.35373,-0.21940,-0.41038 / 1.35373,1.71940,0.71038
cone -0.66764,-0.49854,-1.20178 / 1.46764,1.69854,0.80178
torus -2.50000,-2.12132,-2.12132 / 2.50000,2.12132,2.12132
disc -0.60071,-0.60071,-0.84853 / 0.60071,0.60071,0.84853
union -1.00000,-1.00000,-1.00000 / 3.00000,3.00000,3.00000
inter 0.00000,0.00000,0.00000 / 1.00000,1.00000,1.00000
diff -1.00000,-1.00000,-1.00000 / 1.00000,1.00000,1.00000
inter_plane -2.00000,-2.00000,-2.00000 / 2.00000,1.00000,2.00000
union_plane -1.0,-1.0,-1.0 / 1.0,1.0,1.0
tri 0.00000,0.00000,0.00000 / 1.00000,1.00000,2.00000
superell -1.00010,-1.00010,-1.00010 / 1.00010,1.00010,1.00010
blob -1.00000,-1.00000,-1.00000 / 2.00000,1.00000,1.00000
quadric -4.73205,-3.73205,-0.15470 / 3.00000,2.73205,2.15470
light -1.0,-1.0,-1.0 / 1.0,1.0,1.0
t_sphere 0.00000,0.00000,-1.00000 n 0.00000,0.00000,-1.00000 in 0
t_miss 0.00000,0.00000,0.00000 n 0.00000,0.00000,0.00000 in 0
t_from_inside 0.00000,0.00000,1.00000 n 0.00000,0.00000,1.00000 in 1
t_box 0.00000,0.00000,-1.41421 n -0.70711,0.00000,-0.70711 in 0
t_diff 0.30000,0.20000,-0.65359 n -0.60000,-0.40000,-0.69282 in 0
t_inverse 0.00000,0.00000,-1.00000 n 0.00000,0.00000,1.00000 in 1
t_union 1.00000,0.00000,-5.00000 n 0.00000,0.00000,-1.00000 in 0
t_plane 3.00000,0.00000,1.50000 n 0.00000,1.00000,0.00000 in 0
t_ellipsoid 0.50000,0.00000,-2.59808 n 0.86603,0.00000,-0.50000 in 0
t_mesh 0.00000,0.00000,0.00000 n 0.00000,0.00000,-1.00000 in 1
vt 0.344564,-0.261187,-0.078804
vt2 -0.493302,-0.144580,-0.288343
vt3 -0.193003,-0.457183,0.474075
vt4 -0.389961,-0.532918,0.416473
if_inside ok
while_inside ok
WANT
nozero() { grep -E '^[a-z_0-9]+ ' | sed 's/-0\.0000\([0-9]*\)\([^0-9]\|$\)/0.0000\1\2/g'; }
"$STRAHL" check q.pov >out.txt 2>&1 || fail "q.pov: $(grep -m 3 error out.txt)"
nozero < out.txt > got.txt
cmp -s want.txt got.txt || fail "the answers differ from POV-Ray's: $(diff want.txt got.txt | head -n 12)"
if command -v povray >/dev/null 2>&1; then
	povray -D +GA +W8 +H8 -F q.pov 2>&1 | nozero > pov.txt
	cmp -s want.txt pov.txt || fail "POV-Ray itself answers otherwise than recorded: $(diff want.txt pov.txt | head -n 6)"
fi
# refusals: located, by name
printf '#declare V = trace(5, <0,0,-5>, z);\n' > e1.pov
"$STRAHL" check e1.pov 2>&1 | grep -q "e1.pov:1:20: error: expected an object identifier as the first argument of 'trace'" ||
	fail "trace(5, ...): $("$STRAHL" check e1.pov 2>&1 | head -n 1)"
printf '#declare S = sphere { 0, 1 }\n#declare F = 1;\n#declare V = trace(S, <0,0,-5>, z, F);\n' > e2.pov
"$STRAHL" check e2.pov 2>&1 | grep -q "e2.pov:3:36: error: the fourth argument of 'trace' must be a vector identifier" ||
	fail "trace(..., float): $("$STRAHL" check e2.pov 2>&1 | head -n 1)"
printf '#declare M = triangle { 0, x, y }\n#declare V = inside(M, 0);\n' > e3.pov
"$STRAHL" check e3.pov 2>&1 | grep -q "e3.pov:2:14: error: 'inside' needs a solid object" ||
	fail "inside(triangle): $("$STRAHL" check e3.pov 2>&1 | head -n 1)"
[ $fails -eq 0 ]
