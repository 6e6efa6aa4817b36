#!/bin/sh
# fileio.sh - #fopen, #write, #read, #fclose and file_exists() (issue #19):
# the text and bytes written and the #debug output of the reads, checked
# against what POV-Ray 3.7 writes and prints (recorded here, and compared
# with povray itself when it is installed); the write rule (the current
# folder and below, --write-path, never the installed folders), located
# errors, and -MD (a file read is a dependency, a file written is not).
. "$(dirname "$0")/lib/prelude.sh"
case $STRAHL in /*) ;; *) STRAHL=$(pwd)/$STRAHL ;; esac
cd "$T" || exit 1
mkdir run sub

# ---- writing: POV-Ray's formatting -------------------------------------
cat > sub/w.pov <<'EOF'
#fopen F "out.txt" write
#write (F, "a", 1.5, ",", <1,2,3>, ",", <1,2>, <1,0.5,0.25,0,1>, "\n", 1e20, " ", 0.1234567, " ", -0, "\n")
#write (F, <1,2,3,4>, <1,2,3,4,5>, 3, "end\n")
#write (F, 5 "x" 6, concat("c", str(2, 0, 1)), "\n")
#fclose F
#fopen G "out.txt" append
#write (G, "app\n", sint8 -3, uint8 300, sint16be 258, sint16le 258, uint16le <1, 65536>, sint32be -2, sint32le 7.6)
#fclose G
EOF
printf 'a1.5,<1,2,3> ,<1,2> <1,0.5,0.25,0,1> \n1e+20 0.123457 -0\n<1,2,3,4> <1,2,3,4,5> 3end\n5x6c2.0\napp\n' > want_w.txt
printf '\375\377\001\002\002\001\001\000\377\377\377\377\377\376\010\000\000\000' >> want_w.txt
(cd run && "$STRAHL" check ../sub/w.pov) 2>err.txt || fail "w.pov: $(head -n 3 err.txt)"
cmp -s want_w.txt run/out.txt || fail "#write: the file differs from POV-Ray's ($(od -c run/out.txt | head -n 3))"
[ ! -e sub/out.txt ] || fail "#write wrote beside the scene, not into the current folder"
if command -v povray >/dev/null 2>&1; then
	mkdir pov
	(cd pov && povray -D -GA +W8 +H8 -F ../sub/w.pov >/dev/null 2>&1)
	cmp -s want_w.txt pov/out.txt || fail "POV-Ray itself writes another file than recorded here"
fi

# ---- reading: items, the comma rule, the end of the file ----------------
printf '1 2 3,4 , 5\n6' > run/d3.txt
printf -- '-1.5, <1, -2 3>, "hi\\tthere", <4,5,6>, + 7,\n' > run/d4.txt
cat > sub/r.pov <<'EOF'
#fopen R "d3.txt" read
#while (defined(R))
  #read (R, V)
  #debug concat("got ", str(V,0,3), "\n")
#end
#fopen R "d4.txt" read
#read (R, A, B, C, D)
#debug concat(str(A,0,3), " ", vstr(3,B,",",0,3), " ", C, " ", vstr(3,D,",",0,1), "\n")
#read (R, A) #read (R, A)
#debug concat(str(A,0,3), " ", #ifdef (R) "open" #else "closed" #end, "\n")
#debug concat("fe ", str(file_exists("d3.txt"),0,0), str(file_exists("nope.txt"),0,0), str(file_exists("colors.inc"),0,0), "\n")
#fclose Undeclared
EOF
cat > want_r.txt <<'EOF'
got 1.000
got 3.000
got 4.000
got 5.000
got 5.000
-1.500 1.000,-2.000,3.000 hi	there 4.0,5.0,6.0
7.000 closed
fe 101
EOF
(cd run && "$STRAHL" check ../sub/r.pov) >err_r.txt 2>&1 || fail "r.pov: $(head -n 3 err_r.txt)"
sed -n '/^got\|^-1\|^7\|^fe/p' err_r.txt > out_r.txt
cmp -s want_r.txt out_r.txt || fail "#read: the #debug text differs from POV-Ray's: $(diff want_r.txt out_r.txt | head -n 5)"
grep -q 'd3.txt:1:3: warning: .*skips this item' err_r.txt ||
	fail "an item lost for want of a comma is not warned about: $(head -n 2 err_r.txt)"
if command -v povray >/dev/null 2>&1; then
	(cd run && povray -D +GD -GR -GS -GW -GF +W8 +H8 -F ../sub/r.pov 2>&1 | grep -v '^$' |
		sed -n '/^got\|^-1\|^7\|^fe/p') > pov_r.txt
	cmp -s want_r.txt pov_r.txt || fail "POV-Ray itself prints another #read text than recorded: $(diff want_r.txt pov_r.txt | head -n 5)"
fi

# ---- the write rule and located errors ----------------------------------
mkdir other
expect_err() { # DIR MESSAGE-PART SCENE-TEXT [OPTIONS]
	d=$1 msg=$2 text=$3; shift 3
	printf '%s\n' "$text" > e.pov
	(cd "$d" && "$STRAHL" check "$@" "$T/e.pov") >/dev/null 2>e.err; rc=$?
	if [ "$rc" != 1 ] || ! grep -q -- "$msg" e.err; then
		fail "'$text' in $d: exit $rc, want 1 and '$msg'"; sed 's/^/  | /' e.err | head -n 4
	fi
}
expect_err run "e.pov:1:1: error: #fopen: writing '../x.txt' (.*/x.txt) is refused: a scene writes only in the current folder and below and in the folders given with --write-path" \
	'#fopen F "../x.txt" write'
expect_err run "e.pov:1:1: error: #fopen: writing '$T/other/x.txt'" "#fopen F \"$T/other/x.txt\" write"
expect_err run "e.pov:1:18: error: expected 'read', 'write' or 'append'" '#fopen F "x.txt" wrte'
expect_err run "e.pov:1:1: error: cannot find the file 'nope.txt' to read" '#fopen F "nope.txt" read'
expect_err run "e.pov:1:8: error: expected a file identifier (opened with #fopen)" '#read (Q, V)'
expect_err run "e.pov:2:8: error: cannot read from 'w.txt': it is open for writing" "$(printf '#fopen F "w.txt" write\n#read (F, V)')"
expect_err run "e.pov:2:31: error: cannot #read into 'V': it is a colour" "$(printf '#fopen F "d3.txt" read\n#declare V = rgb 1; #read (F, V)')"
expect_err run "e.pov:1:35: error: expected a string or a numeric expression in '#write', found keyword 'rgb'" "$(printf '#fopen F "w.txt" write #write (F, rgb 1)')"
for d in /usr/share/povray-3.7 /usr/share; do
	[ -d "$d" ] || continue
	expect_err "$d" "strahl does not write 'x.txt' into the installed folders under /usr/share" '#fopen F "x.txt" write'
	[ ! -e "$d/x.txt" ] || fail "a file was written into $d"
	break
done
[ ! -e x.txt ] && [ ! -e other/x.txt ] || fail "a refused #fopen wrote a file"
printf '#fopen F "%s/other/y.txt" write #write (F, "y") #fclose F\n' "$T" > ok.pov
(cd run && "$STRAHL" check --write-path="$T/other" ../ok.pov) 2>e.err || fail "--write-path: $(head -n 2 e.err)"
[ "$(cat other/y.txt 2>/dev/null)" = y ] || fail "--write-path: nothing written into the folder it allows"

# ---- -MD: the file read is a dependency, the file written is not --------
printf '#fopen R "d3.txt" read #read (R, V) #fopen W "made.txt" write #write (W, V) #fclose W\nsphere { 0, 1 }\n' > sub/md.pov
(cd run && "$STRAHL" render --quiet -W 4 -H 4 -MD -o md.png ../sub/md.pov) 2>e.err || fail "-MD: $(head -n 2 e.err)"
grep -q 'd3.txt' run/md.png.d 2>/dev/null || grep -q 'd3.txt' run/md.d 2>/dev/null ||
	fail "-MD: the file read is not a dependency ($(cat run/md*.d 2>/dev/null | head -c 200))"
! cat run/md*.d 2>/dev/null | grep -q 'made.txt' || fail "-MD: the file written is listed as a dependency"
[ "$(cat run/made.txt 2>/dev/null)" = 1 ] || fail "-MD run: made.txt holds '$(cat run/made.txt 2>/dev/null)', want 1"

[ $fails -eq 0 ]
