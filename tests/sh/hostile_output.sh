#!/bin/sh
# Nothing lost (issue #8 part 5) through `strahl render`: an error, a full
# disk, an unwritable folder and SIGINT/SIGTERM leave an existing picture
# untouched and no temporary file; SIGINT stops a long render within a second.
set -u
T=$(mktemp -d)
trap 'chmod -R u+w "$T" 2>/dev/null; rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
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

[ $fails -eq 0 ] && echo "hostile output: ok"
[ $fails -eq 0 ]
