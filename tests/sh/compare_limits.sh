#!/bin/sh
# compare_limits.sh - the pixel limit of every image reader (issue #21 part
# 4): a small file whose header claims a huge picture is refused from the
# header, before decoding or allocating, with a message naming the file, its
# size and the limit (--max-pixels of compare and merge); a stream longer
# than any picture within the limit (/dev/zero) is not read to the end; what
# compare prints is checked (a full device, a closed pipe: exit 3).
. "$(dirname "$0")/lib/prelude.sh"
[ -x "$STRAHL" ] || { echo "no strahl binary at $STRAHL" >&2; exit 1; }
cd "$T" || exit 1
bad() { fail "$@"; }
convert -size 32x24 xc:gray50 a.png || exit 1
# a sanitizer build reserves terabytes of shadow memory at start, so no
# ulimit -v there: ASan's own limits cap each allocation and the resident
# size at the same figure instead
if grep -q __asan_init "$STRAHL" 2>/dev/null; then SAN=1; else SAN=0; fi
# run KiB ARGS...: strahl with its memory capped at KiB
capped() {
	mem=$1; shift
	if [ "$SAN" = 1 ]; then
		ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}max_allocation_size_mb=$((mem / 1024)):hard_rss_limit_mb=$((mem / 1024)):allocator_may_return_null=1" \
			timeout 10 "$STRAHL" "$@"
	else
		(ulimit -v "$mem"; timeout 10 "$STRAHL" "$@")
	fi
}
# expect STATUS TEXT [memory cap in KiB] ARGS...
expect() {
	want=$1; text=$2; mem=$3; shift 3
	out=$(capped "$mem" "$@" 2>&1); rc=$?
	if [ "$rc" != "$want" ] || ! printf '%s' "$out" | grep -qF -- "$text"; then
		bad "$*: exit $rc (want $want), output: $(printf '%s' "$out" | head -n 3)"
	else
		echo "ok   $*"
	fi
}
# a Radiance HDR header of 8000x8000 over 40 KB of run-length data
{ printf '#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8000 +X 8000\n'; head -c 40000 /dev/zero; } > big.hdr
expect 3 "cannot read 'big.hdr': 8000x8000 pixels (64000000) exceed the limit of 1000000 pixels; raise it with --max-pixels" \
	400000 compare --max-pixels 1000000 big.hdr a.png
expect 3 "cannot read 'big.hdr': 8000x8000 pixels (64000000) exceed the limit of 1000000 pixels" \
	400000 merge -o m.png --max-pixels=1000000 big.hdr
[ ! -e m.png ] || bad "merge over the limit wrote m.png"
# a valid 8000x8000 PNG of a few KB (as in the issue; made where python3 is)
if command -v python3 >/dev/null 2>&1; then
	python3 - <<'PY'
import struct, zlib
def chunk(t, d):
    return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
w = h = 8000
raw = zlib.compress(b"\0" * ((w + 1) * h), 9)
open("big.png", "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
                            + chunk(b"IDAT", raw) + chunk(b"IEND", b""))
PY
	[ "$(wc -c < big.png)" -lt 200000 ] || bad "big.png is not small"
	# two of them took 3.7 GB; under a 400 MB address space the header decides
	expect 3 "cannot read 'big.png': 8000x8000 pixels (64000000) exceed the limit of 50000000 pixels" \
		400000 compare --max-pixels=50000000 big.png big.png
	expect 3 "raise it with --max-pixels" 400000 compare --json --max-pixels 1000000 a.png big.png
else
	echo "skip the valid 8000x8000 PNG: no python3"
fi
# /dev/zero as a picture: refused once longer than any picture within the limit
expect 3 "cannot read '/dev/zero': longer than any picture of at most 1000 pixels" \
	400000 compare --max-pixels=1000 /dev/zero a.png
# within the limit all is as before
expect 0 "PSNR" 400000 compare --max-pixels=768 a.png a.png
expect 3 "32x24 pixels (768) exceed the limit of 767 pixels" 400000 compare --max-pixels=767 a.png a.png
expect 2 "invalid value '0' for --max-pixels" 400000 compare --max-pixels=0 a.png a.png
# an output that is an input is refused before anything is written
cp a.png keep.png
expect 2 "input file 'keep.png' is the same as output file 'keep.png'" 400000 compare --diff keep.png keep.png a.png
cmp -s a.png keep.png || bad "--diff over an input changed it"
expect 3 "cannot write '$T/none/d.png': No such file or directory" 400000 compare --diff "$T/none/d.png" a.png a.png
expect 2 "input file 'keep.png' is the same as output file 'keep.png'" 400000 merge -o keep.png a.png keep.png
cmp -s a.png keep.png || bad "merge -o over a piece changed it"
# what compare prints: a full device and a closed pipe are errors (exit 3)
out=$("$STRAHL" compare --json a.png a.png 2>&1 >/dev/full); rc=$?
[ "$rc" = 3 ] && printf '%s' "$out" | grep -qF "cannot write the comparison to standard output: No space left on device" ||
	bad "compare --json > /dev/full: exit $rc: $out"
{ sleep 0.3; "$STRAHL" compare a.png a.png 2>err; echo $? > rc; } | true
[ "$(cat rc)" = 3 ] && grep -qF "standard output: Broken pipe" err || bad "compare | closed pipe: exit $(cat rc): $(cat err)"
[ $fails -eq 0 ]
