#!/bin/sh
# The command line: exit statuses, help, version, POV-Ray switches, output
# naming, -D declarations, no half-written files.
set -u
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
expect() { # expect STATUS DESCRIPTION -- command...
	want=$1; shift; what=$1; shift
	"$@" >"$T/out" 2>"$T/err"; rc=$?
	if [ "$rc" != "$want" ]; then
		echo "FAIL: $what: exit $rc, want $want"; sed 's/^/  | /' "$T/err" | head -n 5; fails=$((fails + 1))
	fi
}
expect 0 "--version" "$STRAHL" --version
grep -q '^strahl [0-9]' "$T/out" || { echo "FAIL: --version output"; fails=$((fails + 1)); }
expect 0 "--help" "$STRAHL" --help
expect 0 "render --help" "$STRAHL" render --help
grep -q -- '--threads' "$T/out" || { echo "FAIL: render --help lacks --threads"; fails=$((fails + 1)); }
expect 2 "no command" "$STRAHL"
expect 2 "unknown command" "$STRAHL" frobnicate
expect 2 "unknown option" "$STRAHL" render --frobnicate x.scene
expect 2 "bad width" "$STRAHL" render -W abc x.scene
expect 3 "missing scene file" "$STRAHL" render --quiet "$T/none.scene"
cat > "$T/a.scene" <<'SC'
camera { location <0,0,-3> look_at 0 }
light_source { <1,2,-3> color rgb 1 }
sphere { 0, Rad pigment { rgb 1 } }
SC
# -D declares; the default output is beside the scene
expect 0 "-D NAME=VALUE" "$STRAHL" render --quiet -W 20 -H 10 -D Rad=0.5 "$T/a.scene"
[ -f "$T/a.png" ] || { echo "FAIL: default output a.png missing"; fails=$((fails + 1)); }
# POV-Ray's switches
expect 0 "POV-Ray switches" "$STRAHL" render +W24 +H12 -D Declare=Rad=0.7 +O"$T/b.png" -GA "$T/a.scene"
[ -f "$T/b.png" ] || { echo "FAIL: +O output missing"; fails=$((fails + 1)); }
expect 0 "-DNAME=VALUE" "$STRAHL" render --quiet +W8 +H8 -DRad=0.2 -o "$T/c.png" "$T/a.scene"
# an error in the scene leaves an existing output untouched
echo keep > "$T/keep.png"
expect 1 "scene error" "$STRAHL" render --quiet -W 8 -H 8 -o "$T/keep.png" "$T/a.scene"
[ "$(cat "$T/keep.png")" = keep ] || { echo "FAIL: existing output changed by a failed render"; fails=$((fails + 1)); }
ls -a "$T" | grep -q '\.tmp' && { echo "FAIL: temporary file left behind"; fails=$((fails + 1)); }
# check: no picture
expect 0 "check" "$STRAHL" check -D Rad=1 "$T/a.scene"
expect 1 "check with an error" "$STRAHL" check "$T/a.scene"
# check and export take render's --max-* limits
cat > "$T/loops.scene" <<'SC'
#declare S = "";
#for (I, 1, 5)
	#for (J, 1, 5) #declare S = concat(S, "ab"); #end
#end
sphere { 0, 1 }
sphere { x, 1 }
SC
grep_err() { # grep_err DESCRIPTION TEXT: the last command's stderr has TEXT
	grep -qF -- "$2" "$T/err" || { echo "FAIL: $1: no '$2' in:"; sed 's/^/  | /' "$T/err" | head -n 5; fails=$((fails + 1)); }
}
for cmd in check export; do
	expect 0 "$cmd under the default limits" "$STRAHL" $cmd "$T/loops.scene"
	expect 1 "$cmd --max-iterations" "$STRAHL" $cmd --max-iterations=3 "$T/loops.scene"
	grep_err "$cmd --max-iterations" "loop exceeded 3 iterations (raise it with --max-iterations)"
	expect 1 "$cmd --max-total-iterations" "$STRAHL" $cmd --max-total-iterations=20 "$T/loops.scene"
	grep_err "$cmd --max-total-iterations" "exceeded 20 iterations in total (raise it with --max-total-iterations)"
	expect 0 "$cmd --max-total-iterations above the loops" "$STRAHL" $cmd --max-total-iterations=30 "$T/loops.scene"
	expect 1 "$cmd --max-string-length" "$STRAHL" $cmd --max-string-length=10 "$T/loops.scene"
	grep_err "$cmd --max-string-length" "--max-string-length"
	expect 1 "$cmd --max-nesting" "$STRAHL" $cmd --max-nesting=1 "$T/loops.scene"
	grep_err "$cmd --max-nesting" "--max-nesting"
	expect 0 "$cmd --max-include-depth --max-macro-depth --max-objects --max-errors --max-pixels" \
		"$STRAHL" $cmd --max-include-depth=3 --max-macro-depth=3 --max-objects=2 --max-errors=2 \
		--max-pixels=10 "$T/loops.scene"
	expect 1 "$cmd --max-objects" "$STRAHL" $cmd --max-objects=1 "$T/loops.scene"
	grep_err "$cmd --max-objects" "--max-objects"
	expect 2 "$cmd --max-iterations=abc" "$STRAHL" $cmd --max-iterations=abc "$T/loops.scene"
	expect 2 "$cmd --max-iterations without a value" "$STRAHL" $cmd "$T/loops.scene" --max-iterations
done
# the per-loop limit alone also bounds render; --max-total-iterations too
expect 1 "render --max-total-iterations" "$STRAHL" render --quiet -W 8 -H 8 -o "$T/l.png" \
	--max-total-iterations=20 "$T/loops.scene"
grep_err "render --max-total-iterations" "exceeded 20 iterations in total"
[ ! -e "$T/l.png" ] || { echo "FAIL: render over the loop budget wrote a picture"; fails=$((fails + 1)); }
# check --features: the features used, one a line, exit 0 when the only
# errors are features strahl does not model
cat > "$T/feat.scene" <<'SC'
camera { location -3*z look_at 0 }
#if (0) lathe { } #end
sphere { 0, 1 pigment { checker } finish { subsurface { translucency 0.5 } } }
  sphere { 0, 1 pigment { pavement } }
SC
expect 0 "check --features" "$STRAHL" check --features "$T/feat.scene"
f=$T/feat.scene
printf 'camera\tcamera\tmodelled\t%s:1:1\nsphere\tshape\tmodelled\t%s:3:1\npigment\ttexture\tmodelled\t%s:3:15\nchecker\tpattern\tmodelled\t%s:3:25\nfinish\ttexture\tmodelled\t%s:3:35\nsubsurface\tfinish\tmodelled\t%s:3:44\npavement\tpattern\tnot modelled\t%s:4:27\n' \
	"$f" "$f" "$f" "$f" "$f" "$f" "$f" > "$T/feat.want"
cmp -s "$T/out" "$T/feat.want" || { echo "FAIL: check --features output:"; diff "$T/feat.want" "$T/out" | sed 's/^/  | /'; fails=$((fails + 1)); }
grep_err "check --features keeps the diagnostics" "error: 'pavement' is not supported by strahl"
expect 1 "check without --features, same scene" "$STRAHL" check "$T/feat.scene"
# an error of another kind still fails, and the list is still written
printf 'sphere { 0, 1 }\nbox { -1, 1 pigment { rgb Undefined } }\n' > "$T/feat_bad.scene"
expect 1 "check --features with a real error" "$STRAHL" check --features "$T/feat_bad.scene"
grep -q '^sphere	shape	modelled	' "$T/out" || { echo "FAIL: check --features with an error: no list"; fails=$((fails + 1)); }
expect 3 "check --features, missing file" "$STRAHL" check --features "$T/none.scene"
# more unmodelled features than --max-errors allows by default: all listed
{ for i in $(seq 1 30); do echo "sphere { 0, 1 pigment { pavement } } sphere { 0, 1 pigment { pavement } }"; done; echo "sphere { 0, 1 }"; } > "$T/feat_many.scene"
expect 0 "check --features, many unmodelled uses" "$STRAHL" check --features "$T/feat_many.scene"
grep -q '^sphere	' "$T/out" || { echo "FAIL: check --features stopped before the end"; fails=$((fails + 1)); }
# POV-Ray command lines: a bare scene file, switches first, +Iscene, -V
cat > "$T/p.pov" <<'SC'
camera { location <0,0,-3> look_at 0 }
light_source { <1,2,-3> color rgb 1 }
sphere { 0, 1 pigment { rgb 1 } }
#debug "DBG\n"
SC
cd "$T" && expect 0 "bare scene file" "$STRAHL" p.pov +W16 +H12
[ -f "$T/p.png" ] || { echo "FAIL: 'strahl p.pov +W16 +H12' wrote no p.png"; fails=$((fails + 1)); }
cd "$T" && expect 0 "-V first" "$STRAHL" -V +Ip +W8 +H6 +Oq
[ -f "$T/q.png" ] || { echo "FAIL: '-V +Ip' wrote no q.png"; fails=$((fails + 1)); }
cd "$T" && expect 0 "-GA silences #debug" "$STRAHL" -GA p.pov +W8 +H6 -F
grep -q DBG "$T/err" && { echo "FAIL: -GA did not silence #debug"; fails=$((fails + 1)); }
cd "$T" && expect 0 "+GF writes a file" "$STRAHL" +GDdbg.txt p.pov +W8 +H6 -F
grep -q DBG "$T/dbg.txt" || { echo "FAIL: +GDdbg.txt has no #debug text"; fails=$((fails + 1)); }
cd "$T" && expect 2 "-GD: no 'render' in the message" "$STRAHL" -MB -GD nofile.pov +Zx
grep -q "'+Zx'" "$T/err" || { echo "FAIL: the error does not name '+Zx'"; fails=$((fails + 1)); }
# includes: POV-Ray's order (the current folder first, never the including
# file's), then the including file's folder where POV-Ray would fail;
# --include-order=pov: POV-Ray's only; =strahl: the including file's first
mkdir -p "$T/inc/sub"
echo '#declare Rad = 0.5;' > "$T/inc/sub/r.inc"
echo '#declare Rad = 0.25;' > "$T/inc/r.inc"
echo '#declare Own = 7;' > "$T/inc/sub/own.inc"
printf '#include "r.inc"\n#debug concat("RAD ", str(Rad, 0, 2), "\\n")\n' > "$T/inc/sub/s.pov"
printf '#include "own.inc"\n#debug concat("OWN ", str(Own, 0, 0), "\\n")\n' > "$T/inc/sub/o.pov"
printf '#include "sub/r.inc"\n' > "$T/inc/sub/a.inc"
printf '#include "sub/a.inc"\n#debug concat("SUB ", str(Rad, 0, 2), "\\n")\n' > "$T/inc/d.pov"
cd "$T/inc" && expect 0 "include: POV-Ray's order by default" "$STRAHL" check sub/s.pov
grep -q 'RAD 0.25' "$T/err" || { echo "FAIL: the default include order is not POV-Ray's"; fails=$((fails + 1)); }
cd "$T/inc" && expect 0 "include: dir/b.inc from dir/a.inc" "$STRAHL" check d.pov
grep -q 'SUB 0.50' "$T/err" || { echo "FAIL: \"sub/r.inc\" named in sub/a.inc"; fails=$((fails + 1)); }
cd "$T/inc" && expect 0 "include: the including file's folder last" "$STRAHL" check sub/o.pov
grep -q 'OWN 7' "$T/err" || { echo "FAIL: the including file's folder as the last resort"; fails=$((fails + 1)); }
cd "$T/inc" && expect 1 "include: POV-Ray's order only" "$STRAHL" check --include-order=pov sub/o.pov
cd "$T/inc" && expect 0 "include: the including file's folder first" "$STRAHL" check --include-order=strahl sub/s.pov
grep -q 'RAD 0.50' "$T/err" || { echo "FAIL: --include-order=strahl"; fails=$((fails + 1)); }
cd "$ROOT" || exit 1
# strahl merge needs an output and pieces
expect 2 "merge without -o" "$STRAHL" merge "$T/p.png"
# the built-in demo
expect 0 "demo scene" "$STRAHL" render --quiet -W 40 -H 30 -o "$T/demo.png"
[ -s "$T/demo.png" ] || { echo "FAIL: demo picture missing"; fails=$((fails + 1)); }
# a refused value names the option, the value and what is allowed
# (issue #21 part 7); -A before a value that is meant as a number is -A's
cd "$T" || exit 1
msg() { # msg STATUS TEXT ARGS...: exit STATUS and TEXT on standard error
	want=$1; text=$2; shift 2
	expect "$want" "$*" "$STRAHL" "$@"
	grep_err "$*" "$text"
}
msg 2 "invalid value 'nan' for '-A': -A takes a number, 0 or more" render -W 8 -H 8 -A nan p.pov
msg 2 "invalid value 'inf' for '-A': -A takes a number, 0 or more" render -W 8 -H 8 -A inf p.pov
msg 2 "invalid value '0' in '--threads=0': --threads takes a whole number from 1 to 4096" render --threads=0 p.pov
msg 2 "invalid value '0' for '--threads': --threads takes a whole number from 1 to 4096" render --threads 0 p.pov
msg 2 "invalid value '0' in '-W0': -W takes a whole number from 1 to 2147483647" render -W0 p.pov
msg 2 "invalid value '12' in '--bits=12': --bits takes 8 or 16" render --bits=12 p.pov
msg 2 "invalid value 'x' in '--quality=x': --quality takes a whole number from 0 to 11, or draft" render --quality=x p.pov
msg 2 "invalid value 'inf' in '--clock=inf': --clock takes a finite number" check --clock=inf p.pov
msg 2 "invalid value '0' in '--max-errors=0': --max-errors takes a whole number from 1 to 1000000" check --max-errors=0 p.pov
msg 2 "invalid value 'x' in '--include-order=x': --include-order takes pov or strahl" check --include-order=x p.pov
msg 2 "invalid value '3-1' in '--frames=3-1': --frames takes N (frames 1 to N) or A-B" render --frames=3-1 p.pov
msg 2 "invalid value '0' in '+W0': Width (+W, picture width in pixels) takes a whole number from 1 to 2147483647" +W0 p.pov
msg 2 "invalid value 'maybe' in 'Antialias=maybe': Antialias (+A," Antialias=maybe p.pov
msg 2 "invalid value 'nan' in '+Knan': Clock (+K, clock of a single picture) takes a finite number" +Knan p.pov
msg 2 "invalid value 'J200' in '+FJ200': Output_File_Type (+F," +FJ200 p.pov
printf 'Width=8\nQuality=12\n' > q.ini
msg 2 "q.ini:2: error: invalid value '12' in 'Quality=12': Quality (+Q, quality 0..11 (10, 11 = 9)) takes a whole number from 0 to 11" q.ini p.pov
msg 2 "invalid value 'x' for --max-pixels (a whole number, 1 to" compare --max-pixels x p.png p.png
msg 2 "invalid value '0' for --max-pixels (a whole number, 1 to" merge -o m.png --max-pixels=0 p.png
cd "$ROOT" || exit 1
[ $fails -eq 0 ] && echo "cli: ok"
[ $fails -eq 0 ]
