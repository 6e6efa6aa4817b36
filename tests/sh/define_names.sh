#!/bin/sh
# -D NAME=VALUE (and Declare=NAME=VALUE) with a NAME that cannot be declared:
# a keyword (pi, sphere) or no identifier is an error naming it, never
# silently ignored (POV-Ray ignores Declare=pi=3 without a word).
set -u
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
echo 'sphere { 0, 1 }' > "$T/a.pov"
expect_err() { # expect_err MESSAGE -- args...
	msg=$1; shift
	"$STRAHL" check "$@" "$T/a.pov" >/dev/null 2>"$T/err"; rc=$?
	if [ "$rc" != 1 ] || ! grep -qxF -- "$msg" "$T/err"; then
		echo "FAIL: $*: exit $rc, want 1 and '$msg'"; sed 's/^/  | /' "$T/err" | head -n 5; fails=$((fails + 1))
	fi
}
expect_err "strahl: error: -D pi=3: 'pi' is a keyword of the scene language and cannot be declared" -D pi=3
expect_err "strahl: error: -D sphere=1: 'sphere' is a keyword of the scene language and cannot be declared" -D sphere=1
expect_err "strahl: error: -D pi=3: 'pi' is a keyword of the scene language and cannot be declared" Declare=pi=3
expect_err "strahl: error: -D 3x=1: '3x' is not an identifier (a letter or '_', then letters, digits, '_')" -D 3x=1
# an ordinary name still declares
"$STRAHL" check -D Rad_2=1 "$T/a.pov" >/dev/null 2>&1 || { echo "FAIL: -D Rad_2=1"; fails=$((fails + 1)); }
exit $((fails != 0))
