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
# the built-in demo
expect 0 "demo scene" "$STRAHL" render --quiet -W 40 -H 30 -o "$T/demo.png"
[ -s "$T/demo.png" ] || { echo "FAIL: demo picture missing"; fails=$((fails + 1)); }
[ $fails -eq 0 ] && echo "cli: ok"
[ $fails -eq 0 ]
