#!/bin/sh
# bootstrap.sh - install the Debian packages strahl's build and tests need.
# As root: installs whatever is missing (apt-get).  Otherwise: prints the
# exact command and fails.  Nothing to do: silent.  Extra package names may
# be given as arguments (make fuzz adds clang, its libFuzzer runtime and afl++).
set -u
PKGS="gcc make pkg-config flex bison libpng-dev libjpeg62-turbo-dev libopenexr-dev libcmocka-dev libfreetype-dev libgif-dev povray povray-includes imagemagick time valgrind libopenmpi-dev openmpi-bin parallel"
PKGS="$PKGS $*"
missing=""
for p in $PKGS; do
	st=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)
	case "$st" in *"install ok installed"*) ;; *) missing="$missing $p" ;; esac
done
[ -z "$missing" ] && exit 0
if ! command -v apt-get >/dev/null 2>&1; then
	echo "strahl: missing packages:$missing (install them with your package manager)" >&2
	exit 1
fi
if [ "$(id -u)" != 0 ]; then
	echo "strahl: missing packages; install them as root with:" >&2
	echo "  apt-get install -y$missing" >&2
	exit 1
fi
echo "strahl: installing$missing" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq >&2 || exit 1
apt-get install -y -qq --no-install-recommends$missing >&2 || exit 1
