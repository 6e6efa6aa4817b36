#!/bin/sh
# The main file's token window (lex.h): scenes far bigger than the window
# (4 MiB steps, about 175,000 tokens) whose loops, macros and cached
# expressions reach back across it compile as if the file were lexed whole,
# and its lexical errors still come before everything else.
set -u
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
# N lines of filler: about 12 tokens each
filler() { awk -v n="$1" 'BEGIN { for (i = 0; i < n; i++) printf "sphere { <%d, 0, 0>, 1 }\n", i }'; }
expect_ok() {
	out=$("$STRAHL" check "$T/$1.scene" 2>&1); rc=$?
	if [ "$rc" -ne 0 ]; then echo "$1: exit $rc: $(printf '%s\n' "$out" | head -n 4)"; fail=1; fi
}

# a #while whose body is several window steps long replays all of it
{ echo '#declare I = 0; #declare N = 0;'
  echo '#while (I < 3)'
  filler 60000
  echo '  #declare N = N + 1;'
  echo '  #declare I = I + 1;'
  echo '#end'
  echo '#if (N != 3 | I != 3) #error "while replay" #end'; } > "$T/while.scene"
expect_ok while

# a macro defined first and called after the window moved on many times;
# its body holds a loop and expressions the expression cache keeps
{ echo '#declare S = 0;'
  echo '#macro Add(A) #local J = 0; #while (J < 3) #declare S = S + A * 2 + J; #local J = J + 1; #end #end'
  filler 100000
  echo 'Add(1)'
  filler 100000
  echo 'Add(2)'
  echo '#if (S != 24) #error concat("macro replay: ", str(S, 0, 0)) #end'; } > "$T/macro.scene"
expect_ok macro

# the same expression text in two loops far apart (the cache keys on the
# tokens' addresses, which are never reused), and in one loop with a body
# longer than a window step
{ echo '#declare K = 0;'
  echo '#for (J, 1, 4) #declare K = K + J * 2 + 1; #end'
  filler 100000
  echo '#for (J, 1, 4) #declare K = K + J * 2 + 1; #end'
  echo '#for (J, 1, 2)'
  echo '  #declare K = K + J * 2 + 1;'
  filler 40000
  echo '#end'
  echo '#if (K != 56) #error concat("cached expressions: ", str(K, 0, 0)) #end'; } > "$T/cache.scene"
expect_ok cache

# a lexical error far down still comes before an early parse error, as
# when the file was lexed whole before the parse began
{ echo 'sphere { 0, 1 2 }'
  filler 100000
  echo 'sphere { 0, 1.2.3 }'; } > "$T/order.scene"
out=$("$STRAHL" check "$T/order.scene" 2>&1)
first=$(printf '%s\n' "$out" | sed -n '1p')
case "$first" in
*":100002:13: error: unexpected additional '.' in number") ;;
*) echo "order: the lexical error is not first: $first"; fail=1 ;;
esac
[ "$(printf '%s\n' "$out" | grep -c 'error:')" = 2 ] || { echo "order: not two errors: $out"; fail=1; }

# lexical errors enough to stop far down: nothing of the parse is printed
# (no #debug, no warning), as when the parse never began
{ echo '#debug "parse ran\n"'
  echo '#warning "parse ran"'
  filler 100000
  i=0; while [ $i -lt 25 ]; do echo '1.2.3'; i=$((i + 1)); done; } > "$T/stop.scene"
out=$("$STRAHL" check "$T/stop.scene" 2>&1); rc=$?
[ "$rc" = 1 ] || { echo "stop: exit $rc"; fail=1; }
if printf '%s\n' "$out" | grep -q 'parse ran'; then echo "stop: the parse printed: $out" | head -n 5; fail=1; fi
printf '%s\n' "$out" | grep -q 'too many errors' || { echo "stop: no 'too many errors'"; fail=1; }

# a macro defined again and again in a loop keeps one copy of its body
{ echo '#declare I = 0; #while (I < 100000)'
  echo '#macro M(A) #local B = A + 1 + 2 + 3 + 4 + 5 + 6 + 7 + 8 + 9 + 10 + 11 + 12 + 13 + 14 + 15; #end'
  echo 'M(I)'
  echo '#declare I = I + 1; #end'
  echo 'sphere { 0, 1 }'; } > "$T/redefine.scene"
expect_ok redefine
if [ -x /usr/bin/time ]; then
	/usr/bin/time -f '%M' -o "$T/rss" "$STRAHL" check "$T/redefine.scene" >/dev/null 2>&1
	rss=$(tail -n 1 "$T/rss")
	[ "$rss" -lt 200000 ] || { echo "redefine: peak RSS $rss KB (a body copy per definition?)"; fail=1; }
fi

[ $fail = 0 ] && echo "token_window: ok"
exit $fail
