#!/bin/sh
# Memory linear in what the scene declares, limits that hold (issue 21):
# objects copied into a declared union count against --max-objects (the
# doubling form too); concat() of many literals meets --max-string-length
# at once; --max-memory stops a scene whose memory passes it, located and
# naming the option (a copied union in a loop, a mesh2 of 1e9 vertices).
. "$(dirname "$0")/lib/prelude.sh"
run() { # want-status message-substring scene [options]
	want=$1; msg=$2; f=$3; shift 3
	out=$(cd "$T" && timeout 30 "$STRAHL" check "$@" "$f" 2>&1); rc=$?
	[ "$rc" = "$want" ] || fail "$f $*: exit $rc, want $want: $(printf '%s' "$out" | head -n 2)"
	[ -z "$msg" ] || printf '%s' "$out" | grep -qF -- "$msg" || fail "$f $*: message lacks '$msg': $(printf '%s' "$out" | head -n 2)"
}
cat > "$T/double.scene" <<'EOF2'
#declare O = sphere { 0, 1 }
#declare I = 0;
#while (I < 60)
  #declare O = union { object { O } object { O translate x } }
  #declare I = I + 1;
#end
object { O }
EOF2
run 1 "double.scene:4:" double.scene --max-objects=100000
run 1 "more than 100000 objects (raise it with --max-objects)" double.scene --max-objects=100000
cat > "$T/chain.scene" <<'EOF2'
#declare O = sphere { 0, 1 }
#declare I = 0;
#while (I < 3000)
  #declare O = union { object { O } sphere { I * x, 1 } }
  #declare I = I + 1;
#end
object { O }
EOF2
run 1 "more than 200000 objects (raise it with --max-objects)" chain.scene --max-objects=200000
run 1 "chain.scene:4:" chain.scene --max-memory=32
run 1 "of memory" chain.scene --max-memory=32
run 1 "raise it with --max-memory" chain.scene --max-memory=32
printf 'mesh2 { vertex_vectors { 1000000000, <0,0,0> } }\n' > "$T/mesh2.scene"
run 1 "mesh2.scene:1:" mesh2.scene --max-memory=1000
run 1 "the scene needs more than 1000 MiB of memory" mesh2.scene --max-memory=1000
# under the limits such a scene compiles
sed 's/3000/300/' "$T/chain.scene" > "$T/chain300.scene"
run 0 "" chain300.scene --max-objects=150000 --max-memory=64
awk 'BEGIN { s = "\"" sprintf("%250s", "") "\""; gsub(/ /, "a", s); printf "#declare S = concat(%s", s
	for (i = 1; i < 20000; i++) printf ", %s", s; print ");" }' > "$T/concat.scene"
# 5 MB of text: one pass over it, not 4,000 copies of a growing string
# (a sanitizer build reserves terabytes of shadow memory: ASan's own caps on
# each allocation and on the resident size stand in for ulimit -v there)
if grep -q __asan_init "$STRAHL" 2>/dev/null; then
	(cd "$T" && ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}max_allocation_size_mb=390:hard_rss_limit_mb=390:allocator_may_return_null=1" \
		timeout 30 "$STRAHL" check concat.scene) > "$T/out" 2>&1; rc=$?
else
	(cd "$T" && ulimit -v 400000 && timeout 30 "$STRAHL" check concat.scene) > "$T/out" 2>&1; rc=$?
fi
[ "$rc" = 1 ] || fail "concat of 20000 literals: exit $rc: $(head -c 300 "$T/out")"
grep -qF "string longer than 1048576 bytes (raise it with --max-string-length)" "$T/out" ||
	fail "concat of 20000 literals: $(head -c 300 "$T/out")"
[ $fails -eq 0 ] && echo "hostile_memory: ok"
[ $fails -eq 0 ]
