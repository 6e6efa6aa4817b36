#!/bin/sh
# output_signals.sh - signals while a picture is being written (issue #21
# part 5): each catchable one (INT TERM HUP QUIT USR1 USR2 ALRM) ends strahl
# with 128 + its number, the old picture intact and no ".NAME.tmp*" left,
# both with the unnamed temporary file (O_TMPFILE) and with the hidden
# named one (STRAHL_TMPFILE=0); SIGKILL leaves nothing with O_TMPFILE; a
# file size limit (ulimit -f, SIGXFSZ) is an I/O error with a message.
# The signal is sent once the temporary file is open, seen in /proc.
. "$(dirname "$0")/lib/prelude.sh"
[ -x "$STRAHL" ] || { echo "no strahl binary at $STRAHL" >&2; exit 1; }
cd "$T" || exit 1
bad() { fail "$@"; }
# nothing but a background: the render is quick, the 16-bit RGBA encoding
# of the picture takes a while
printf 'background { rgb <0.2, 0.4, 0.6> }\n' > big.pov
num() { kill -l "$1" 2>/dev/null || case $1 in INT) echo 2;; TERM) echo 15;; HUP) echo 1;; QUIT) echo 3;;
	USR1) echo 10;; USR2) echo 12;; ALRM) echo 14;; KILL) echo 9;; esac; }
[ -d /proc/self/fd ] || { echo "skip: no /proc"; exit 0; }

# one try: MODE (1 unnamed, 0 named) SIGNAL SIZE; sets rc and sent
try() {
	echo keep > pic.png
	STRAHL_TMPFILE=$1 "$STRAHL" render --quiet --threads 2 --quality 0 --bits 16 --alpha -W "$3" -H "$3" \
		-o pic.png big.pov 2>err &
	pid=$!; sent=0; i=0
	while [ $i -lt 1500 ] && kill -0 $pid 2>/dev/null; do
		if ls -l /proc/$pid/fd 2>/dev/null | grep -q '(deleted)\|/\.pic\.png\.tmp'; then
			kill -s "$2" $pid; sent=1; break
		fi
		i=$((i + 1))
	done
	wait $pid; rc=$?
}
# output_signals_named.sh runs the named temporary file's cases
if [ "${SIGNAL_NAMED:-}" = 1 ]; then cases="0:HUP 0:QUIT 0:USR1 0:ALRM 0:INT"; else cases="1:INT 1:TERM 1:HUP 1:KILL"; fi
for case in $cases; do
	set -- "${case%%:*}" "${case#*:}"
	before=$fails
	try "$1" "$2" 700
	# written before the signal could land: once more, larger
	[ "$sent" = 1 ] && [ "$rc" != 0 ] || try "$1" "$2" 1600
	want=$((128 + $(num "$2")))
	what="SIG$2 while writing (STRAHL_TMPFILE=$1)"
	[ "$sent" = 1 ] || { bad "$what: never saw the temporary file"; continue; }
	[ "$rc" = "$want" ] || bad "$what: exit $rc, want $want ($(cat err))"
	[ "$(cat pic.png)" = keep ] || bad "$what: the old picture was replaced"
	ls -a | grep -q '\.tmp' && { bad "$what: temporary file left: $(ls -a | grep '\.tmp')"; rm -f .pic.png.tmp*; }
	[ "$2" = KILL ] || grep -qF "interrupted" err || bad "$what: no message ($(cat err))"
	[ "$fails" = "$before" ] && echo "ok   $what: exit $rc"
done
[ "${SIGNAL_NAMED:-}" = 1 ] && exit $((fails != 0))

# a file size limit: "File too large", exit 3, the old picture kept
for mode in 1 0; do
	echo keep > p.ppm
	out=$(sh -c "ulimit -f 8; STRAHL_TMPFILE=$mode '$STRAHL' render --quiet -W 128 -H 128 -o p.ppm big.pov" 2>&1); rc=$?
	[ "$rc" = 3 ] && printf '%s' "$out" | grep -qF "cannot write 'p.ppm': File too large" ||
		bad "ulimit -f (STRAHL_TMPFILE=$mode): exit $rc ($out)"
	[ "$(cat p.ppm)" = keep ] || bad "ulimit -f: the old picture was replaced"
	ls -a | grep -q '\.tmp' && bad "ulimit -f: temporary file left"
done
out=$(sh -c "ulimit -f 8; '$STRAHL' export big.pov > /dev/null; ulimit -f 1; '$STRAHL' render --quiet -W 128 -H 128 +FP -o - big.pov > p.out" 2>&1); rc=$?
[ "$rc" = 3 ] && printf '%s' "$out" | grep -qF "File too large" || bad "ulimit -f, standard output: exit $rc ($out)"
[ $fails -eq 0 ]
