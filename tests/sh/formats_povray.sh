#!/bin/sh
# formats_povray.sh - the picture formats against POV-Ray 3.7 itself: the
# scene tests/formats/g.pov rendered by povray as +FN +FT +FC +FP +FP16 +FH
# +FB +FJ (and +UA for TGA and BMP) and by strahl as .png .tga .ppm .hdr
# .bmp .jpg, and with POV-Ray's own switches +FN5 ... +FN15, +FNg (+UA),
# Grayscale_Output, +FP12/16 grey; each pair read by strahl's readers must hold the same pixels
# (`strahl compare`, across formats too), and the bytes must agree where
# they are deterministic: the whole BMP file, the TGA header and pixels,
# the PPM and HDR data after their header, the JPEG data from its first
# quantisation table on.  Then every reader and writer under allocation
# fault injection: out of memory is always the message and exit 3.
ROOT=${ROOT:-$(pwd)}
if ! command -v povray >/dev/null 2>&1; then
	echo "formats_povray: skipped (no povray)"
	exit 0
fi
. "$(dirname "$0")/lib/prelude.sh"
cd "$T" || exit 1
cp "$ROOT/tests/formats/g.pov" "$ROOT/tests/formats/leg.pov" . || exit 1
ok() { echo "ok   $*"; }
export LC_ALL=C

pov() { # out switches...
	out=$1; shift
	povray -D -GA +W24 +H12 "$@" "+O$out" g.pov >/dev/null 2>&1 && [ -s "$out" ] ||
		fail "povray $* did not write $out"
}
pov p.png +FN; pov p.tga +FT; pov pc.tga +FC; pov pa.tga +FT +UA; pov p.ppm +FP
pov p16.ppm +FP16; pov p.hdr +FH; pov p.bmp +FB; pov pa.bmp +FB +UA; pov p.jpg +FJ
st() { # out options...
	out=$1; shift
	"$STRAHL" render --quiet -W 24 -H 12 "$@" -o "$out" g.pov || fail "strahl render -o $out $*"
}
st s.png; st s.tga; st sa.tga --alpha; st s.ppm; st s16.ppm --bits=16; st s.hdr; st s.bmp
st sa.bmp --alpha; st s.jpg

# ---- the same pixels ----------------------------------------------------------
same() { # what a b compare-options...
	what=$1; a=$2; b=$3; shift 3
	if out=$("$STRAHL" compare --quiet "$@" "$a" "$b" 2>&1); then ok "$what: $a = $b"
	else fail "$what: $a against $b: $out $("$STRAHL" compare "$a" "$b" 2>&1 | sed -n 3p)"; fi
}
exact="--tolerance 0 --max-bad 0"
for f in tga ppm bmp jpg; do same "pixels" "p.$f" "s.$f" $exact; done
same "pixels" pa.tga sa.tga $exact; same "pixels" pa.bmp sa.bmp $exact
same "pixels (+FC = +FT)" pc.tga p.tga $exact
# 16 bits: POV-Ray's float picture and strahl's double one may round one code apart
same "pixels" p16.ppm s16.ppm --tolerance 2/65535 --max-bad 0
same "pixels (RGBE)" p.hdr s.hdr --min-psnr 90
for f in tga ppm bmp; do same "POV-Ray's PNG and its $f" p.png "p.$f" $exact; done
# gamma mode None (leg.pov has no #version): both linear formats sRGB-decode
for f in E H; do
	povray -D -GA +W8 +H8 +F$f +Oleg_$f leg.pov >/dev/null 2>&1 || fail "povray +F$f leg.pov"
done
"$STRAHL" render --quiet -W 8 -H 8 -o leg.exr leg.pov && "$STRAHL" render --quiet -W 8 -H 8 -o leg.hdr leg.pov ||
	fail "strahl render leg.pov"
same "gamma mode None, OpenEXR" leg_E.exr leg.exr --tolerance 0.001 --max-bad 0
same "gamma mode None, HDR" leg_H.hdr leg.hdr $exact
same "across formats" s.tga s.ppm $exact
same "across formats" p.bmp s.tga $exact

# ---- the same bytes -------------------------------------------------------------
size() { wc -c < "$1" | tr -d ' '; }
bytes() { # what a b offset-a offset-b length
	if cmp -s -i "$4:$5" -n "$6" "$2" "$3"; then ok "bytes: $1"; else fail "bytes: $1 ($2 $3)"; fi
}
bytes "BMP file" p.bmp s.bmp 0 0 "$(size p.bmp)"
[ "$(size p.bmp)" = "$(size s.bmp)" ] || fail "BMP sizes differ"
bytes "BMP 32-bit file" pa.bmp sa.bmp 0 0 "$(size pa.bmp)"
bytes "TGA header" p.tga s.tga 0 0 18
bytes "TGA pixels" p.tga s.tga 18 18 $(($(size p.tga) - 18 - 521))
bytes "TGA 32-bit pixels" pa.tga sa.tga 0 0 $(($(size pa.tga) - 521))
[ "$(size p.tga)" = "$(size s.tga)" ] || fail "TGA sizes differ"
after() { # file pattern: the offset just past the line matching pattern
	grep -abo -- "$2" "$1" | head -n 1 | cut -d: -f1
}
for f in p.ppm s.ppm p16.ppm s16.ppm; do eval "o_${f%.ppm}=$(after "$f" '^24 12$')"; done
bytes "PPM data" p.ppm s.ppm $((o_p + 10)) $((o_s + 10)) $((24 * 12 * 3))
bytes "PPM header line" p.ppm s.ppm "$o_p" "$o_s" 10
[ "$(size p16.ppm)" -gt 1700 ] || fail "POV-Ray's +FP16 file is not 16-bit"
bytes "PPM 16-bit header line" p16.ppm s16.ppm "$o_p16" "$o_s16" 12
oh_p=$(after p.hdr '^-Y 12 +X 24$'); oh_s=$(after s.hdr '^-Y 12 +X 24$')
bytes "HDR data" p.hdr s.hdr "$oh_p" "$oh_s" $(($(size p.hdr) - oh_p))
[ $(($(size p.hdr) - oh_p)) = $(($(size s.hdr) - oh_s)) ] || fail "HDR data sizes differ"
oj_p=$(grep -obUaP '\xff\xdb' p.jpg | head -n 1 | cut -d: -f1)
oj_s=$(grep -obUaP '\xff\xdb' s.jpg | head -n 1 | cut -d: -f1)
bytes "JPEG data" p.jpg s.jpg "$oj_p" "$oj_s" $(($(size p.jpg) - oj_p))
[ $(($(size p.jpg) - oj_p)) = $(($(size s.jpg) - oj_s)) ] || fail "JPEG data sizes differ"
# ---- PNG depths 5 to 16 and grey pictures (+FNg, +FPg, Grayscale_Output) ----------
# the same switches to both: the same IHDR and sBIT, the same sample codes
# (the low bits a copy of the high ones); the PGM data byte for byte
pst() { # out switches...: povray and strahl with the same POV-Ray switches
	out=$1; shift
	povray -D -GA +W24 +H12 "$@" "+Op$out" g.pov >/dev/null 2>&1 && [ -s "p$out" ] || fail "povray $* did not write p$out"
	"$STRAHL" -GA +W24 +H12 "$@" "+Os$out" g.pov || fail "strahl $* +Os$out"
}
chunk() { # file type: the bytes of the first chunk of that type, in hex
	od -An -v -tx1 "$1" | tr -d ' \n' | sed -n "s/.*\($(printf '%s' "$2" | od -An -tx1 | tr -d ' \n')\)/\1/p" | cut -c 9-40
}
for dep in 5 7 12 15; do
	pst "d$dep.png" +FN$dep
	same "PNG +FN$dep" "pd$dep.png" "sd$dep.png" $exact
	for c in IHDR sBIT; do
		cp=$(chunk "pd$dep.png" $c)
		[ -n "$cp" ] && [ "$cp" = "$(chunk "sd$dep.png" $c)" ] && ok "PNG +FN$dep $c" || fail "PNG +FN$dep $c differs"
	done
done
pst g.png +FNg; pst ga.png +FNg +UA; pst gi.png +FN Grayscale_Output=on
for f in g ga gi; do
	same "grey PNG ($f)" "p$f.png" "s$f.png" $exact
	for c in IHDR sBIT; do
		cp=$(chunk "p$f.png" $c)
		[ -n "$cp" ] && [ "$cp" = "$(chunk "s$f.png" $c)" ] && ok "grey PNG ($f) $c" || fail "grey PNG ($f) $c differs"
	done
done
for dep in 16 12; do
	pst "g$dep.ppm" +FP$dep Grayscale_Output=on
	[ "$(head -c 2 "sg$dep.ppm")" = P5 ] || fail "+FP$dep Grayscale_Output: not a PGM"
	bytes "PGM $dep-bit data" "pg$dep.ppm" "sg$dep.ppm" $(($(size "pg$dep.ppm") - 576)) $(($(size "sg$dep.ppm") - 576)) 576
	[ "$(tail -c 583 "pg$dep.ppm" | head -c 7)" = "$(tail -c 583 "sg$dep.ppm" | head -c 7)" ] && ok "PGM $dep-bit maxval" ||
		fail "PGM $dep-bit maxval differs"
done
out=$("$STRAHL" -GA +W4 +H3 +FTg g.pov 2>&1) && fail "+FTg accepted" || ok "+FTg refused: $out"
out=$("$STRAHL" -GA +W4 +H3 +FT Grayscale_Output=on g.pov 2>&1) && fail "Grayscale_Output with +FT accepted" ||
	ok "Grayscale_Output with +FT refused"

if command -v identify >/dev/null 2>&1; then
	for f in s.tga sa.tga s.ppm s16.ppm s.bmp s.jpg s.hdr; do
		identify "$f" >/dev/null 2>&1 && ok "ImageMagick reads $f" || fail "ImageMagick cannot read $f"
	done
fi
out=$("$STRAHL" render --quiet -W 4 -H 3 -o x.gif g.pov 2>&1); rc=$?
[ "$rc" = 2 ] && printf '%s' "$out" | grep -qF "output 'x.gif': unknown picture extension" &&
	ok "unknown extension refused" || fail "-o x.gif: exit $rc: $out"

# ---- out of memory ------------------------------------------------------------------
if grep -q __asan_init "$STRAHL" 2>/dev/null; then
	echo "formats_povray: fault injection skipped for a sanitizer build"
else
	ENOMEM_TEXT=$(perl -e '$! = 12; print "$!"' 2>/dev/null)
	[ -n "$ENOMEM_TEXT" ] || ENOMEM_TEXT="Cannot allocate memory"
	if ! ${CC:-cc} -shared -fPIC -O1 -o failalloc.so "$ROOT/tests/sh/failalloc.c" 2>cc.err; then
		fail "cannot build the allocation fault injector: $(cat cc.err)"
	else
		inject() { # first last strahl-arguments...: fail allocation first, ..., last
			n=$1; count=$2; shift 2
			bad=0
			while [ $n -le "$count" ]; do
				out=$(STRAHL_FAIL_AFTER=$n LD_PRELOAD="$T/failalloc.so" timeout 30 "$STRAHL" "$@" 2>&1); rc=$?
				case $rc in
				0) ;;
				3) printf '%s' "$out" | grep -q -e 'out of memory' -e "$ENOMEM_TEXT" ||
					{ fail "allocation $n of strahl $*: $(printf '%s' "$out" | tail -n 1)"; bad=1; } ;;
				*) if [ "$rc" = 1 ] && printf '%s' "$out" | grep -q '^libgomp: Out of memory'; then :
				   else fail "allocation $n of strahl $*: exit $rc: $(printf '%s' "$out" | tail -n 2)"; bad=1; fi ;;
				esac
				ls -a | grep -q '^\.o\.' && { fail "allocation $n of strahl $*: left a temporary file"; bad=1; rm -f .o.*; }
				n=$((n + 1))
			done
			[ $bad = 0 ] && ok "out of memory: strahl $*"
		}
		# a JPEG compare makes 29 allocations, a render 59 (74 for JPEG); the
		# render's first 40 (compiling the scene) are hostile_oom.sh's
		for f in tga ppm hdr bmp jpg; do inject 1 36 compare --quiet "p.$f" "s.$f"; done
		for f in tga ppm hdr bmp jpg; do
			inject 40 84 render --quiet --threads=1 -W 24 -H 12 -o "o.$f" g.pov
			rm -f "o.$f"
		done
	fi
fi
[ $fails -eq 0 ] && echo "formats against POV-Ray: ok"
[ $fails -eq 0 ]
