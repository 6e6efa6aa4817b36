#!/bin/sh
# Grazing light (issue #6 part 5): a plane lit at 89.9 degrees from its
# normal by a parallel light shows no acne.  Every plane pixel gets the same
# light, so the lower rows must be one uniform value; a shadow ray that hits
# the plane it left would leave a darker speckle.  At several scales and
# offsets.
set -u
: "${STRAHL:?}" "${ROOT:?}" "${B:=build}"
D=$ROOT/$B/numerics
mkdir -p "$D"
S="$ROOT/tests/numerics/grazing.scene"
fails=0
check() { # name -D...
	n=$1; shift
	if ! "$STRAHL" render --quiet -W 80 -H 60 "$@" -o "$D/grazing_$n.png" "$S" 2>"$D/grazing_$n.err"; then
		echo "FAIL grazing $n: render failed: $(head -n 1 "$D/grazing_$n.err")"; fails=$((fails + 1)); return
	fi
	# rows 35..59 are all plane (the horizon is near row 30)
	mm=$(convert "$D/grazing_$n.png" -depth 8 -crop 80x25+0+35 +repage -format "%[fx:round(255*minima)] %[fx:round(255*maxima)]" info:)
	lo=${mm% *}; hi=${mm#* }
	if [ "$lo" -lt 150 ] || [ $((hi - lo)) -gt 1 ]; then
		echo "FAIL grazing $n: plane pixels range $lo..$hi (expected one value near 191)"; fails=$((fails + 1)); return
	fi
	echo "ok grazing $n: plane pixels $lo..$hi"
}
check unit
for s in 1e-9 1e-3 1e3 1e9; do check "scale_$s" -D "S=$s"; done
for t in 1e3 1e6 1e9 1e12; do check "offset_$t" -D "T=$t"; done
[ $fails -eq 0 ]
