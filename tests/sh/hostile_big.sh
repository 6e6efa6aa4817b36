#!/bin/sh
# Huge and hostile inputs end in a located error within seconds, never a
# crash: 200,000 nested braces, a 10 MB random file, nested includes past the
# limit, an enormous picture size.
set -u
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
run() { # want-status message-substring file [options]
	want=$1; msg=$2; f=$3; shift 3
	out=$(cd "$T" && timeout 30 "$STRAHL" check "$@" "$f" 2>&1); rc=$?
	[ "$rc" = "$want" ] || fail "$f: exit $rc, want $want: $(printf '%s' "$out" | head -n 2)"
	printf '%s' "$out" | grep -qF -- "$msg" || fail "$f: message lacks '$msg': $(printf '%s' "$out" | head -n 2)"
}
awk 'BEGIN { for (i = 0; i < 200000; i++) printf "union { "; print "" }' > "$T/braces.scene"
run 1 "braces.scene:1:" braces.scene
awk 'BEGIN { for (i = 0; i < 200000; i++) printf "("; print "" }' > "$T/parens.scene"
run 1 "parens.scene:1:" parens.scene
head -c 10000000 /dev/urandom > "$T/random.scene"
run 1 "random.scene:" random.scene
i=0
while [ $i -lt 80 ]; do echo "#include \"inc$((i + 1)).inc\"" > "$T/inc$i.inc"; i=$((i + 1)); done
echo 'sphere { 0, 1 }' > "$T/inc80.inc"
cp "$T/inc0.inc" "$T/deep.scene"
run 1 "--max-include-depth" deep.scene
printf 'camera { location -3*z look_at 0 }\nsphere { 0, 1 }\n' > "$T/ok.scene"
out=$("$STRAHL" render --quiet -W 100000 -H 100000 -o "$T/huge.png" "$T/ok.scene" 2>&1); rc=$?
[ "$rc" = 2 ] || fail "huge picture: exit $rc"
printf '%s' "$out" | grep -qF -- '--max-pixels' || fail "huge picture: message '$out'"
[ $fails -eq 0 ] && echo "hostile big inputs: ok"
[ $fails -eq 0 ]
