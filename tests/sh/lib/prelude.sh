# prelude.sh - sourced first by the shell tests that share it: unset
# variables are errors, $STRAHL is the binary under test, $T a temporary
# folder removed on exit, and fail() reports one failure and counts it in
# $fails (the test ends with `[ $fails -eq 0 ]`).
set -u
STRAHL=${STRAHL:-build/strahl}
case $STRAHL in /*) ;; *) STRAHL=$(pwd)/$STRAHL ;; esac # tests may cd "$T"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
