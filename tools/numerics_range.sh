#!/bin/sh
# numerics_range.sh - measure the clean range of scales and offsets of
# strahl and of POV-Ray on a scene of tests/numerics (invariance.scene by
# default; algebraic, fog and stacked take the same S and T).  Each renderer
# is compared with its own unit-scale picture; "clean" means PSNR >= 50 dB
# (scales) or 46 dB (offsets).  Prints a Markdown table.
#   sh tools/numerics_range.sh BUILD [SCENE]
set -u
B=${1:-build}
STRAHL=$B/strahl
D=$B/numerics-range
mkdir -p "$D"
S=${2:-tests/numerics/invariance.scene}
W=160; H=120
sr() { "$STRAHL" render --quiet -W $W -H $H -o "$D/s_$1.png" ${2:+-D "$2"} "$S" >/dev/null 2>&1; }
pr() { povray +I"$S" +O"$D/p_$1.png" +W$W +H$H -D -GA +FN8 ${2:+"Declare=$2"} >/dev/null 2>&1; }
psnr() { # a b -> dB, or "no picture" when the renderer stopped with an error
	[ -f "$2" ] || { echo "no picture"; return; }
	"$STRAHL" compare --json "$1" "$2" 2>/dev/null | sed -n 's/.*"psnr": *"\{0,1\}\([0-9.inf]*\)"\{0,1\}.*/\1/p'
}
sr unit; pr unit
echo "| transform | strahl PSNR (dB) | POV-Ray PSNR (dB) |"
echo "|---|---|---|"
for k in -155 -152 -150 -100 -50 -20 -12 -8 -6 -5 -4 -3 -2 2 3 6 7 8 12 20 50 100 150 152 155; do
	rm -f "$D/s_x.png" "$D/p_x.png"
	sr x "S=1e$k"; pr x "S=1e$k"
	echo "| scale 1e$k | $(psnr "$D/s_unit.png" "$D/s_x.png") | $(psnr "$D/p_unit.png" "$D/p_x.png") |"
done
for k in 3 5 6 7 8 9 10 11 12 13 14 15; do
	rm -f "$D/s_x.png" "$D/p_x.png"
	sr x "T=1e$k"; pr x "T=1e$k"
	echo "| offset 1e$k | $(psnr "$D/s_unit.png" "$D/s_x.png") | $(psnr "$D/p_unit.png" "$D/p_x.png") |"
done
