#!/bin/sh
# Nothing lost (issue #8 part 5) through `strahl render`: an error, a full
# disk, an unwritable folder and SIGINT/SIGTERM leave an existing picture
# untouched and no temporary file; SIGINT stops a long render within a second.
. "$(dirname "$0")/lib/prelude.sh"
trap 'chmod -R u+w "$T" 2>/dev/null; rm -rf "$T"' EXIT # it makes read-only folders
cat > "$T/ok.scene" <<'SC'
camera { location <0,0,-3> look_at 0 }
light_source { <1,2,-3> color rgb 1 }
sphere { 0, 1 pigment { rgb <1,0.5,0.2> } }
SC
cat > "$T/slow.scene" <<'SC'
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 60 }
camera { location <0,0,-3> look_at 0 }
light_source { <1,2,-3> color rgb 1 area_light x, y, 17, 17 }
#declare I = 0;
#while (I < 40)
  sphere { <mod(I,7)-3, int(I/7)-3, I*0.1>, 0.6 pigment { rgbf <1,1,1,0.7> } finish { reflection 0.5 } interior { ior 1.3 } }
  #declare I = I + 1;
#end
SC
notemp() { ls -a "$1" | grep -q '\.tmp' && fail "temporary file left in $1"; return 0; }

# a full disk
out=$("$STRAHL" render --quiet -W 8 -H 8 -o /dev/full "$T/ok.scene" 2>&1); rc=$?
[ "$rc" = 3 ] || fail "render to /dev/full: exit $rc ($out)"
printf '%s' "$out" | grep -q 'No space left on device' || fail "render to /dev/full: message '$out'"

# an unwritable folder (as root, drop privileges with setpriv when there)
mkdir "$T/ro"; echo old > "$T/ro/p.png"; chmod 555 "$T/ro"
if [ "$(id -u)" = 0 ] && command -v setpriv >/dev/null 2>&1; then
	chmod 755 "$T"; chmod o+r "$T/ok.scene"
	out=$(setpriv --reuid=65534 --regid=65534 --clear-groups "$STRAHL" render --quiet -W 8 -H 8 -o "$T/ro/p.png" "$T/ok.scene" 2>&1); rc=$?
elif [ "$(id -u)" != 0 ]; then
	out=$("$STRAHL" render --quiet -W 8 -H 8 -o "$T/ro/p.png" "$T/ok.scene" 2>&1); rc=$?
else
	rc=3; out="cannot write (skipped: no setpriv)"
fi
[ "$rc" = 3 ] || fail "unwritable folder: exit $rc ($out)"
[ "$(cat "$T/ro/p.png")" = old ] || fail "unwritable folder: old picture changed"
chmod 755 "$T/ro"; notemp "$T/ro"

# SIGINT and SIGTERM during a long render
for sig in INT TERM; do
	echo keep > "$T/slow.png"
	"$STRAHL" render --quiet --threads 2 -W 640 -H 480 -o "$T/slow.png" "$T/slow.scene" 2>"$T/sig.err" &
	pid=$!
	sleep 1.5
	kill -s $sig $pid
	start=$(date +%s%N)
	wait $pid; rc=$?
	ms=$(( ($(date +%s%N) - start) / 1000000 ))
	[ "$rc" -ne 0 ] || fail "SIG$sig: render finished with status 0 (too fast to interrupt?)"
	[ "$ms" -le 1000 ] || fail "SIG$sig: took $ms ms to stop"
	[ "$(cat "$T/slow.png")" = keep ] || fail "SIG$sig: existing picture changed"
	notemp "$T"
done

# strahl export -o: an error in the scene or a full disk leaves the old file
printf 'sphere { 0, -1 }\n' > "$T/bad.scene"
echo old > "$T/e.pov"
out=$("$STRAHL" export -o "$T/e.pov" "$T/bad.scene" 2>&1); rc=$?
[ "$rc" = 1 ] || fail "export of a bad scene: exit $rc ($out)"
[ "$(cat "$T/e.pov")" = old ] || fail "export of a bad scene: old file changed"
out=$("$STRAHL" export -o /dev/full "$T/ok.scene" 2>&1); rc=$?
[ "$rc" = 3 ] || fail "export to /dev/full: exit $rc ($out)"
printf '%s' "$out" | grep -q 'No space left on device' || fail "export to /dev/full: message '$out'"
notemp "$T"

# -MD/-MF: a dependency file that cannot be written is exit status 3 with
# its name; a failed compile leaves an old dependency file as it was
out=$("$STRAHL" render --quiet -W 8 -H 8 -o "$T/m.png" -MD -MF /dev/full "$T/ok.scene" 2>&1); rc=$?
[ "$rc" = 3 ] || fail "-MF /dev/full: exit $rc ($out)"
printf '%s' "$out" | grep -q "/dev/full" || fail "-MF /dev/full: message '$out'"
echo old > "$T/d.d"
out=$("$STRAHL" render --quiet -W 8 -H 8 -o "$T/m2.png" -MD -MF "$T/d.d" "$T/bad.scene" 2>&1); rc=$?
[ "$rc" = 1 ] || fail "-MD with a bad scene: exit $rc ($out)"
[ "$(cat "$T/d.d")" = old ] || fail "-MD with a bad scene: old dependency file changed"
[ ! -e "$T/m2.png" ] || fail "-MD with a bad scene: wrote a picture"
notemp "$T"

# issue #21 part 5: the scene is never the picture (device and inode, not
# the name), as gcc refuses "input file 'x' is the same as output file"
cp "$T/ok.scene" "$T/photo.png"
out=$(cd "$T" && "$STRAHL" render --quiet -W 8 -H 8 photo.png 2>&1); rc=$?
[ "$rc" = 2 ] || fail "scene named photo.png: exit $rc ($out)"
printf '%s' "$out" | grep -qF "input file 'photo.png' is the same as output file 'photo.png'" || fail "photo.png: message '$out'"
cmp -s "$T/ok.scene" "$T/photo.png" || fail "scene named photo.png: overwritten"
cp "$T/ok.scene" "$T/s.pov"; ln "$T/s.pov" "$T/hard.png"; ln -s s.pov "$T/sym.png"
for o in hard.png sym.png; do
	out=$(cd "$T" && "$STRAHL" render --quiet -W 8 -H 8 -o $o s.pov 2>&1); rc=$?
	[ "$rc" = 2 ] && printf '%s' "$out" | grep -qF "input file 's.pov' is the same as output file '$o'" ||
		fail "-o $o (the scene by another name): exit $rc ($out)"
done
out=$(cd "$T" && "$STRAHL" render --quiet -W 8 -H 8 +FN +Os.pov -MD -MF s.pov s.pov 2>&1); rc=$?
[ "$rc" = 2 ] || fail "-MF s.pov s.pov: exit $rc ($out)"
out=$(cd "$T" && "$STRAHL" export -o s.pov s.pov 2>&1); rc=$?
[ "$rc" = 2 ] && printf '%s' "$out" | grep -qF "input file 's.pov' is the same as output file 's.pov'" ||
	fail "export -o s.pov s.pov: exit $rc ($out)"
cmp -s "$T/ok.scene" "$T/s.pov" || fail "the scene s.pov was overwritten"
rm -f "$T/hard.png" "$T/sym.png"

# every write to standard output checked: a full device, a closed pipe
for c in "check --dump" "export" "check --features"; do
	out=$("$STRAHL" $c "$T/ok.scene" 2>&1 >/dev/full); rc=$?
	[ "$rc" = 3 ] && printf '%s' "$out" | grep -qF "to standard output: No space left on device" ||
		fail "$c > /dev/full: exit $rc ($out)"
	{ sleep 0.3; "$STRAHL" $c "$T/ok.scene" 2>"$T/pipe.err"; echo $? > "$T/pipe.rc"; } | true
	[ "$(cat "$T/pipe.rc")" = 3 ] && grep -qF "to standard output: Broken pipe" "$T/pipe.err" ||
		fail "$c | closed pipe: exit $(cat "$T/pipe.rc") ($(cat "$T/pipe.err"))"
done
out=$("$STRAHL" --help 2>&1 >/dev/full); rc=$?
[ "$rc" = 3 ] || fail "--help > /dev/full: exit $rc ($out)"
out=$("$STRAHL" render --quiet -W 8 -H 8 -o - "$T/ok.scene" 2>&1 >/dev/full); rc=$?
[ "$rc" = 3 ] && [ "$(printf '%s\n' "$out" | grep -c error)" = 1 ] || fail "render -o - > /dev/full: exit $rc, one message ($out)"

# the output folder and the name are checked before the render (the slow
# scene takes seconds); a name too long for ".NAME.tmpXXXXXX" still works
for o in "$T/none/p.png" "$T/$(printf 'n%.0s' $(seq 1 260)).png"; do
	start=$(date +%s%N)
	out=$("$STRAHL" render --quiet --threads 2 -W 640 -H 480 -o "$o" "$T/slow.scene" 2>&1); rc=$?
	ms=$(( ($(date +%s%N) - start) / 1000000 ))
	[ "$rc" = 3 ] || fail "unwritable output: exit $rc ($out)"
	[ "$ms" -le 1000 ] || fail "unwritable output found after $ms ms, not before the render"
done
printf '%s' "$out" | grep -qF "File name too long" || fail "a 264-character name: message '$out'"
long=$T/$(printf 'l%.0s' $(seq 1 250)).png
out=$("$STRAHL" render --quiet -W 8 -H 8 -o "$long" "$T/ok.scene" 2>&1); rc=$?
[ "$rc" = 0 ] && [ -s "$long" ] || fail "a 254-character name: exit $rc ($out)"
out=$(STRAHL_TMPFILE=0 "$STRAHL" render --quiet -W 8 -H 8 -o "$long" "$T/ok.scene" 2>&1); rc=$?
[ "$rc" = 0 ] || fail "a 254-character name, named temporary file: exit $rc ($out)"
rm -f "$long"; notemp "$T"

# -MD writes the dependency file only when the picture was written
rm -f "$T/dd.d"
out=$("$STRAHL" render --quiet -W 8 -H 8 -o /dev/full -MD -MF "$T/dd.d" "$T/ok.scene" 2>&1); rc=$?
[ "$rc" = 3 ] || fail "-MD, picture to /dev/full: exit $rc ($out)"
[ ! -e "$T/dd.d" ] || fail "-MD wrote the dependency file of a picture that failed"
out=$("$STRAHL" render --quiet -W 8 -H 8 -o "$T/md.png" -MD "$T/ok.scene" 2>&1); rc=$?
[ "$rc" = 0 ] && grep -q "^$T/md.png:" "$T/md.png.d" || fail "-MD beside a written picture: exit $rc ($out)"

# export to a full device or a closed pipe: exit 3 with a message
out=$("$STRAHL" export "$T/ok.scene" 2>&1 >/dev/full); rc=$?
[ "$rc" = 3 ] && [ -n "$out" ] || fail "export > /dev/full: exit $rc, message '$out'"

[ $fails -eq 0 ] && echo "hostile output: ok"
[ $fails -eq 0 ]
