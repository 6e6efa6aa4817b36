#!/bin/sh
# The bootstrap: with nothing missing it is silent and succeeds; as a
# non-root user with a package missing it prints the exact apt-get line and
# fails without installing anything.
set -u
cd "$ROOT"
out=$(sh tools/bootstrap.sh 2>&1) || { echo "bootstrap fails with nothing missing: $out"; exit 1; }
[ -z "$out" ] || { echo "bootstrap is not silent with nothing missing: $out"; exit 1; }
if [ "$(id -u)" = 0 ]; then
	command -v setpriv >/dev/null 2>&1 || { echo "setpriv missing (util-linux)"; exit 1; }
	run() { setpriv --reuid=65534 --regid=65534 --clear-groups sh tools/bootstrap.sh "$@"; }
else
	run() { sh tools/bootstrap.sh "$@"; }
fi
out=$(run strahl-no-such-package 2>&1); rc=$?
[ "$rc" -ne 0 ] || { echo "non-root bootstrap with a missing package succeeded"; exit 1; }
printf '%s\n' "$out" | grep -qx '  apt-get install -y strahl-no-such-package' ||
	{ echo "non-root bootstrap did not print the apt-get line: $out"; exit 1; }
echo "bootstrap: ok"
