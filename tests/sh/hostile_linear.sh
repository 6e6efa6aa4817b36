#!/bin/sh
# Time linear in the input (issue 21): include files by the thousand and
# error reports by the thousand cost each the same, however many came
# before (k times the input: less than 2k times the CPU time; quadratic is
# k x k).  Files that are no regular file are refused saying what they are.
# (The scanner's long tokens and NUL runs: tests/unit/test_lex.c.)
. "$(dirname "$0")/lib/prelude.sh"

# the least user+system CPU seconds of 3 runs of: strahl ARGS (in folder $1)
cpu() {
	d=$1; shift
	best=""
	for r in 1 2 3; do
		(cd "$d" && /usr/bin/time -o "$T/time" -f '%U %S' "$STRAHL" "$@" >/dev/null 2>&1)
		s=$(tail -n 1 "$T/time" | awk '{ print $1 + $2 }')
		best=$(awk -v a="$best" -v b="$s" 'BEGIN { print (a == "" || b < a) ? b : a }')
	done
	echo "$best"
}
# small big k what: k times the input, big < 2k x small (quadratic: k x k;
# + 0.05 s: the clock's granularity)
linear() {
	awk -v a="$1" -v b="$2" -v k="$3" 'BEGIN { exit !(b < 2 * k * a + 0.05) }' ||
		fail "$4: $1 s, $3 times the input: $2 s (not linear)"
}

if [ -x /usr/bin/time ]; then
	# N distinct include files, each declaring one value; long names (a
	# comparison with each file read before costs its length)
	incs() { # folder N
		mkdir -p "$1"
		awk -v d="$1" -v n="$2" 'BEGIN { m = d "/main.scene"; print "sphere { 0, 1 }" > m
			p = "f"; while (length(p) < 200) p = p "x"
			for (i = 0; i < n; i++) { f = p i ".inc"; print "#declare V = " i ";" > (d "/" f); close(d "/" f)
				print "#include \"" f "\"" > m } }'
	}
	incs "$T/i1" 600
	incs "$T/i8" 4800
	a=$(cpu "$T/i1" check main.scene); b=$(cpu "$T/i8" check main.scene)
	linear "$a" "$b" 8 "600 include files"
	# N errors, each after 100 lines (a report that reads the text from its
	# start costs the lines before it)
	errs() { awk -v n="$2" 'BEGIN { print "sphere { 0, 1 }"
		for (i = 0; i < n; i++) { print "#declare A" i " = 1 + ;"; for (j = 0; j < 100; j++) print "//" } }' > "$1"; }
	errs "$T/e1.scene" 1500
	errs "$T/e4.scene" 6000
	a=$(cpu "$T" check --max-errors 100000 e1.scene); b=$(cpu "$T" check --max-errors 100000 e4.scene)
	linear "$a" "$b" 4 "1500 errors"
fi
awk 'BEGIN { print "sphere { 0, 1 }"; for (i = 0; i < 3000; i++) print "#declare A" i " = 1 + ;" }' > "$T/e.scene"
n=$(cd "$T" && "$STRAHL" check --max-errors 100000 e.scene 2>&1 | grep -c 'error: expected a numeric expression')
[ "$n" = 3000 ] || fail "3000 errors: $n reported"
out=$(cd "$T" && "$STRAHL" check --max-errors 100000 e.scene 2>&1 | tail -n 2 | head -n 1)
[ "$out" = " 3001 | #declare A2999 = 1 + ;" ] || fail "the last error's source line: '$out'"

# ---- files that are no regular file -------------------------------------------
refused() { # message-substring scene
	out=$(cd "$T" && timeout 20 "$STRAHL" check "$2" 2>&1); rc=$?
	[ "$rc" != 0 ] && [ "$rc" != 124 ] || fail "$2: exit $rc"
	printf '%s' "$out" | grep -qF -- "$1" || fail "$2: message lacks '$1': $(printf '%s' "$out" | head -n 1)"
}
mkdir "$T/adir" "$T/dir.inc" "$T/fontdir.ttf"
refused "cannot open '/dev/zero': it is a character device, not a regular file" /dev/zero
refused "cannot open 'adir': it is a directory, not a regular file" adir
echo '#include "dir.inc"' > "$T/incdir.scene"
refused "incdir.scene:1:1: error: cannot read include file 'dir.inc': it is a directory, not a regular file" incdir.scene
echo '#include "/dev/zero"' > "$T/inczero.scene"
refused "cannot read include file '/dev/zero': it is a character device, not a regular file" inczero.scene
echo 'text { ttf "fontdir" "a" 1, 0 }' > "$T/font.scene"
refused "font.scene:1:12: error: cannot read font file 'fontdir': it is a directory, not a regular file" font.scene
if mkfifo "$T/fifo.inc" 2>/dev/null; then
	echo '#include "fifo.inc"' > "$T/incfifo.scene"
	refused "cannot read include file 'fifo.inc': it is a FIFO, not a regular file" incfifo.scene
	refused "cannot open 'fifo.inc': it is a FIFO, not a regular file" fifo.inc
fi
# standard input that never ends: stops at its limit, with a message naming it
out=$(timeout 60 "$STRAHL" check --max-memory 8 - < /dev/zero 2>&1); rc=$?
[ "$rc" = 3 ] || fail "check - < /dev/zero: exit $rc"
printf '%s' "$out" | grep -qF "standard input holds more than 8 MiB" || fail "check - < /dev/zero: '$out'"
printf '%s' "$out" | grep -qF -- "--max-memory" || fail "check - < /dev/zero names no option: '$out'"
out=$(echo 'sphere { 0, 1 }' | "$STRAHL" check --max-memory 8 - 2>&1) || fail "a scene on standard input: $out"

# export: output linear in the nesting (indentation is bounded), and the
# deep file reads back
nest() { # N file
	awk -v n="$1" 'BEGIN { for (i = 0; i < n; i++) printf "union { sphere { 0, 1 } "
		for (i = 0; i < n; i++) printf "}"; print "" }' > "$2"
}
nest 1000 "$T/n1.scene"
nest 8000 "$T/n8.scene"
"$STRAHL" export --max-nesting 100000 -o "$T/n1.pov" "$T/n1.scene" 2>"$T/err" || fail "export of 1000 unions: $(cat "$T/err")"
"$STRAHL" export --max-nesting 100000 -o "$T/n8.pov" "$T/n8.scene" 2>"$T/err" || fail "export of 8000 unions: $(cat "$T/err")"
a=$(wc -c < "$T/n1.pov"); b=$(wc -c < "$T/n8.pov")
[ "$b" -lt $((9 * a)) ] || fail "export: 1000 nested unions $a bytes, 8000: $b bytes (not linear)"
"$STRAHL" check --max-nesting 100000 "$T/n8.pov" 2>"$T/err" || fail "the exported 8000 unions do not read back: $(head -n 3 "$T/err")"

[ $fails -eq 0 ] && echo "hostile_linear: ok"
[ $fails -eq 0 ]
