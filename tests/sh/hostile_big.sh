#!/bin/sh
# Huge and hostile inputs end in a located error within seconds, never a
# crash: 200,000 nested braces, a 10 MB random file, nested includes past the
# limit, an enormous picture size.
. "$(dirname "$0")/lib/prelude.sh"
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
# the object count and the loop limit, lowered, name the options that raise them
cat > "$T/many.scene" <<'EOF2'
#declare I = 0;
#while (I < 5000) sphere { <I, 0, 0>, 0.5 } #declare I = I + 1; #end
EOF2
out=$(cd "$T" && timeout 30 "$STRAHL" render --quiet --max-objects=1000 -W 8 -H 8 -o "$T/m.png" many.scene 2>&1); rc=$?
[ "$rc" = 1 ] || fail "--max-objects=1000: exit $rc"
printf '%s' "$out" | grep -qF -- "many.scene:2:" || fail "--max-objects=1000: not located: $out"
printf '%s' "$out" | grep -qF -- "more than 1000 objects (raise it with --max-objects)" || fail "--max-objects: message '$out'"
out=$(cd "$T" && timeout 30 "$STRAHL" render --quiet --max-iterations=100 -W 8 -H 8 -o "$T/m.png" many.scene 2>&1); rc=$?
[ "$rc" = 1 ] || fail "--max-iterations=100: exit $rc"
printf '%s' "$out" | grep -qF -- "exceeded 100 iterations (raise it with --max-iterations)" || fail "--max-iterations: message '$out'"
out=$(cd "$T" && timeout 30 "$STRAHL" render --quiet --max-objects=6000 -W 8 -H 8 -o "$T/m.png" many.scene 2>&1); rc=$?
[ "$rc" = 0 ] || fail "--max-objects=6000: exit $rc: $out"
[ $fails -eq 0 ] && echo "hostile big inputs: ok"
[ $fails -eq 0 ]
