#!/bin/sh
# On a terminal (a pseudo-terminal from script(1)) strahl shows a progress
# line for all threads that ends at 100%, and the closing summary; the
# progress line's rays/s is within 10% of the summary's.
set -u
command -v script >/dev/null 2>&1 || { echo "progress_tty: script(1) is missing"; exit 1; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cat > "$T/s.pov" <<'SC'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -4> look_at 0 }
light_source { <2, 4, -3> color rgb 1 }
light_source { <-3, 4, -2> color rgb 0.5 }
plane { y, -1 pigment { checker rgb 1 rgb <0.2, 0.3, 0.5> } finish { reflection 0.2 } }
#for (I, -3, 3) #for (J, 0, 4)
sphere { <I * 0.6, 0, J * 0.6>, 0.28 pigment { rgbf <1, 0.6, 0.3, 0.4> } finish { reflection 0.3 } interior { ior 1.3 } }
#end #end
SC
script -qc "'$STRAHL' render --threads 2 --block-size 8 -W 320 -H 240 -o '$T/s.png' '$T/s.pov'" /dev/null > "$T/tty.out" 2>&1 < /dev/null
tr '\r' '\n' < "$T/tty.out" > "$T/lines"
last=$(grep 'Mrays/s  ' "$T/lines" | grep '%' | tail -n 1)
[ -n "$last" ] || { echo "progress_tty: no progress line"; cat "$T/tty.out"; exit 1; }
pct=$(echo "$last" | sed -n 's/^strahl: *\([0-9.]*\)%.*/\1/p')
[ "$pct" = "100.0" ] || { echo "progress_tty: the last progress line says '$last'"; exit 1; }
n=$(grep -c '%  ' "$T/lines")
[ "$n" -ge 2 ] || { echo "progress_tty: only $n progress line(s)"; exit 1; }
prate=$(echo "$last" | sed -n 's/.*% *\([0-9.]*\) Mrays\/s.*/\1/p')
srate=$(sed -n 's/^ *total rays .* \([0-9.]*\) Mrays\/s.*/\1/p' "$T/lines")
[ -n "$srate" ] || { echo "progress_tty: no closing summary on the terminal"; cat "$T/lines"; exit 1; }
for k in parse lower render 'camera rays' 'shadow rays' 'reflected rays' 'refracted rays' 'CPU time'; do
	grep -q "^  $k " "$T/lines" || { echo "progress_tty: the summary lacks '$k'"; exit 1; }
done
grep -q 'on 2 threads' "$T/lines" || { echo "progress_tty: the summary does not name the 2 threads"; exit 1; }
awk -v p="$prate" -v s="$srate" 'BEGIN { d = p - s; if (d < 0) d = -d; exit !(s > 0 && d <= 0.1 * s) }' ||
	{ echo "progress_tty: progress $prate Mrays/s, summary $srate Mrays/s"; exit 1; }
# off a terminal: no progress line and no summary, unless --stats
"$STRAHL" render --threads 2 -W 32 -H 24 -o "$T/t.png" "$T/s.pov" 2> "$T/err"
grep -q 'Mrays' "$T/err" && { echo "progress_tty: progress or summary off a terminal"; exit 1; }
"$STRAHL" render --stats --threads 2 -W 32 -H 24 -o "$T/t.png" "$T/s.pov" 2> "$T/err"
grep -q 'total rays' "$T/err" || { echo "progress_tty: --stats printed no summary"; exit 1; }
echo "progress_tty: ok (100%, $prate vs $srate Mrays/s)"
