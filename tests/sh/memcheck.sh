#!/bin/sh
# valgrind memcheck over the whole program: every example rendered at a tiny
# size on two threads, and `strahl check` of scenes that compile, that fail
# with errors, and that stop at a limit.  Any invalid access, use of an
# uninitialised value or leak fails the test.
#
# libgomp keeps its worker threads alive until exit, so their thread stacks
# show up as "possibly lost"; only definite and indirect leaks count.
set -u
STRAHL=${STRAHL:-build/strahl}
ROOT=${ROOT:-$(pwd)}
if ! command -v valgrind >/dev/null 2>&1; then
	echo "FAIL: valgrind is not installed (tools/bootstrap.sh installs it)"
	exit 1
fi
# a sanitizer build cannot run under valgrind; the sanitizers check it instead
if grep -q __asan_init "$STRAHL" 2>/dev/null; then
	echo "memcheck: skipped for a sanitizer build ($STRAHL)"
	exit 0
fi
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
VG="valgrind -q --error-exitcode=9 --leak-check=full --show-leak-kinds=definite,indirect \
--errors-for-leak-kinds=definite,indirect --track-origins=no"
vg() { # want-status what... (runs in the directory of the last argument)
	want=$1; shift
	$VG "$@" >"$T/out" 2>&1; rc=$?
	if [ "$rc" != "$want" ]; then
		echo "FAIL: exit $rc (want $want): $*"
		sed -n '1,25p' "$T/out" | sed 's/^/  | /'
		fails=$((fails + 1))
	fi
}
for e in "$ROOT"/examples/*.scene; do
	[ -f "$e" ] || continue
	vg 0 "$STRAHL" render --quiet --threads=2 -W 16 -H 12 -o "$T/x.png" "$e"
done
for s in "$ROOT"/examples/grid.scene "$ROOT"/tests/scenes/sdl_macro_while.scene; do
	[ -f "$s" ] && vg 0 "$STRAHL" check --dump "$s"
done
# error paths: recovery after errors, a limit, an include that is missing
cd "$ROOT/tests/hostile" || exit 1
for s in many_errors.scene macro_recursion.scene include_missing.scene \
	lexer_error_in_loop.scene camera_up_zero.scene string_too_long.scene; do
	[ -f "$s" ] && vg 1 "$STRAHL" check "$s"
done
# a failed render: the image buffer and the scene are released on the error path
vg 1 "$STRAHL" render --quiet -W 16 -H 12 -o "$T/y.png" negative_radius.scene
[ $fails -eq 0 ] && echo "memcheck: ok"
[ $fails -eq 0 ]
