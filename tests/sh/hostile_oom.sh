#!/bin/sh
# Out of memory anywhere is the message "strahl: error: ..." and exit status
# 3, never a crash or another status:
#   1. under `ulimit -v`, scenes that build a huge array, mesh and string
#      set, and an image buffer too big for the address space;
#   2. fault injection: a preloaded malloc/calloc/realloc that fails every
#      allocation after the first N, for every N through a whole render
#      (compile, lowering, BVH, render, PNG 8 and 16 bit), a whole `strahl
#      check` and a `strahl compare` (PNG reading).  The only failure is
#      memory, so every message must say so: "out of memory" (or the
#      system's words for ENOMEM), never libpng's "too many text chunks".
. "$(dirname "$0")/lib/prelude.sh"
ROOT=${ROOT:-$(pwd)}
# a sanitizer build reserves terabytes of shadow memory at start (no ulimit -v)
# and replaces malloc (no fault injection): the sanitizers check it instead
if grep -q __asan_init "$STRAHL" 2>/dev/null; then
	echo "hostile_oom: skipped for a sanitizer build ($STRAHL)"
	exit 0
fi
known=0

# ---- 1. address-space limits --------------------------------------------------
cat > "$T/array.scene" <<'EOF'
#declare N = 4000000;
#declare A = array[N];
#declare I = 0;
#while (I < N) #declare A[I] = <I, I, I>; #declare I = I + 1; #end
sphere { 0, 1 }
EOF
cat > "$T/mesh.scene" <<'EOF'
#declare N = 3000000;
mesh { #declare I = 0; #while (I < N) triangle { <I,0,0>, <I,1,0>, <I,0,1> } #declare I = I + 1; #end }
EOF
cat > "$T/strings.scene" <<'EOF'
#declare S = "0123456789012345678901234567890123456789";
#declare A = array[2000000];
#declare I = 0;
#while (I < 2000000) #declare A[I] = concat(S, str(I, 0, 0)); #declare I = I + 1; #end
EOF
printf 'camera { location -3*z look_at 0 }\nsphere { 0, 1 }\n' > "$T/ok.scene"
limited() { # kb message-substring strahl-arguments...
	kb=$1; msg=$2; shift 2
	out=$( (ulimit -v "$kb" && cd "$T" && timeout 60 "$STRAHL" "$@") 2>&1); rc=$?
	[ "$rc" = 3 ] || fail "ulimit -v $kb strahl $*: exit $rc: $(printf '%s' "$out" | tail -n 2)"
	printf '%s' "$out" | grep -qF -- "$msg" || fail "ulimit -v $kb strahl $*: message '$out'"
	[ ! -e "$T/o.png" ] || fail "ulimit -v $kb strahl $*: left a partial o.png"
	rm -f "$T/o.png"
}
for s in array mesh strings; do
	limited 400000 "strahl: error: out of memory" render --quiet -W 16 -H 12 -o o.png $s.scene
done
limited 300000 "out of memory for a 8000x8000 image" render --quiet --max-pixels=1000000000 \
	-W 8000 -H 8000 -o o.png ok.scene

# ---- 2. fault injection ----------------------------------------------------------
CC=${CC:-cc}
if ! $CC -shared -fPIC -O1 -o "$T/failalloc.so" "$ROOT/tests/sh/failalloc.c" 2>"$T/cc.err"; then
	fail "cannot build the allocation fault injector: $(cat "$T/cc.err")"
else
	cp "$ROOT/examples/grid.scene" "$ROOT/tests/scenes/sdl_macro_while.scene" "$T/"
	# strerror(ENOMEM), as messages built from errno word it
	ENOMEM_TEXT=$(perl -e '$! = 12; print "$!"' 2>/dev/null)
	[ -n "$ENOMEM_TEXT" ] || ENOMEM_TEXT="Cannot allocate memory"
	inject() { # count what strahl-arguments...
		count=$1; shift
		n=1
		while [ $n -le "$count" ]; do
			out=$(cd "$T" && STRAHL_FAIL_AFTER=$n LD_PRELOAD="$T/failalloc.so" timeout 30 "$STRAHL" "$@" 2>&1); rc=$?
			case $rc in
			0) ;;
			3) printf '%s' "$out" | grep -q '^strahl: error: ' ||
				fail "allocation $n of strahl $*: exit 3 without a message: $(printf '%s' "$out" | tail -n 1)"
			   printf '%s' "$out" | grep -q -e 'out of memory' -e "$ENOMEM_TEXT" ||
				fail "allocation $n of strahl $*: not an out-of-memory message: $(printf '%s' "$out" | tail -n 1)" ;;
			*)
				# OpenMP's runtime exits with status 1 when its own
				# allocations fail (a finding for the renderer)
				if [ "$rc" = 1 ] && printf '%s' "$out" | grep -q '^libgomp: Out of memory'; then
					known=$((known + 1))
				else
					fail "allocation $n of strahl $*: exit $rc: $(printf '%s' "$out" | tail -n 2)"
				fi ;;
			esac
			rm -f "$T/o.png"
			n=$((n + 1))
		done
	}
	inject 160 render --quiet --threads=1 -W 16 -H 12 -o o.png grid.scene
	inject 120 render --quiet --threads=1 --bits=16 --alpha -W 16 -H 12 -o o.png grid.scene
	(cd "$T" && "$STRAHL" render --quiet --threads=1 -W 16 -H 12 -o a.png grid.scene &&
		"$STRAHL" render --quiet --threads=1 --bits=16 -W 16 -H 12 -o b.png grid.scene) ||
		fail "cannot render the pictures to compare"
	inject 40 compare --quiet a.png b.png
	inject 140 check sdl_macro_while.scene
	inject 60 check --dump grid.scene
fi
[ $known -eq 0 ] || echo "hostile_oom: $known run(s) stopped by libgomp's own out-of-memory exit (status 1)"
[ $fails -eq 0 ] && echo "hostile out of memory: ok"
[ $fails -eq 0 ]
