#!/bin/sh
# stub_strahl.sh - a stand-in for strahl's CLI that misbehaves on purpose,
# for testing tools/samples.sh (see selftest.sh):
#   chess2     a perfect picture (POV-Ray's own, from the cache)  -> match
#   lathe1a    SIGSEGV                                             -> crashed
#   mist       hangs                                               -> timeout
#   quilt1     writes random bytes as its picture                  -> crashed
#   pawns      a 10x10 picture                                     -> crashed
#   abyss      an AddressSanitizer report                          -> crashed
#   bwstripe   exit status 7                                       -> crashed
#   isosurface anywhere in the scene: "'isosurface' is not supported by strahl"
#   image_map  anywhere in the scene: an I/O error (exit 3)        -> rejected
#   otherwise  a flat picture and a warning                        -> differs
# compare --json --diff=OUT A B: ImageMagick's PSNR as strahl's JSON; for
# pictures named *sign* it prints garbage (the script falls back to
# ImageMagick); for *teapot* it writes no heat map.
cmd=${1:-}; [ $# -gt 0 ] && shift
case $cmd in
--version) echo "strahl stub"; exit 0 ;;
render)
	out='' scene='' W=800 H=600
	while [ $# -gt 0 ]; do
		case $1 in
		-o) out=$2; shift ;; -W) W=$2; shift ;; -H) H=$2; shift ;; -I) shift ;;
		-*) ;; *) scene=$1 ;;
		esac
		shift
	done
	name=$(basename "$scene" .pov)
	case $name in
	chess2) cp "$(dirname "$out")/../pov/$(basename "$out")" "$out"; exit 0 ;;
	lathe1a) kill -SEGV $$ ;;
	mist) sleep 1000; exit 0 ;;
	quilt1) head -c 1000 /dev/urandom >"$out"; exit 0 ;;
	pawns) convert -size 10x10 xc:gray "$out"; exit 0 ;;
	abyss) echo "==1==ERROR: AddressSanitizer: heap-buffer-overflow on address 0x1" >&2; exit 1 ;;
	bwstripe) exit 7 ;;
	esac
	if grep -q isosurface "$scene"; then
		printf "%s:12:3: error: 'isosurface' is not supported by strahl\n   12 | isosurface {\n" "$scene" >&2
		exit 1
	fi
	if grep -q image_map "$scene"; then
		echo "strahl: error: cannot open 'map.png': No such file or directory" >&2
		exit 3
	fi
	echo "$scene:1:1: warning: 'photons' is ignored" >&2
	convert -size "${W}x$H" xc:'#406080' "$out"
	exit 0 ;;
compare)
	json=0 diff=''
	while [ $# -gt 2 ]; do
		case $1 in --json) json=1 ;; --diff=*) diff=${1#--diff=} ;; esac
		shift
	done
	case $(basename "$2") in
	*sign*) echo "garbage{"; exit 1 ;;
	*teapot*) ;;
	*) [ -n "$diff" ] && compare "$1" "$2" "$diff" 2>/dev/null ;;
	esac
	p=$(compare -metric PSNR "$1" "$2" null: 2>&1)
	[ "$p" = inf ] && p='"inf"'
	[ $json = 1 ] && printf '{"a": {"path": "%s", "width": 160}, "channels": "RGB", "psnr": %s, "psnr_channel": [1, 2, 3], "match": false}\n' "$1" "$p"
	exit 1 ;;
esac
exit 2
