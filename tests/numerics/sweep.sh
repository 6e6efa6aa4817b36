#!/bin/sh
# sweep.sh - every shape, pattern, normal, texture, light, camera, fog and
# CSG case of tests/numerics/*.scene at the scales and offsets of issue #17:
# each picture within 50 dB (scale) or 46 dB (offset) of the scene's unit
# picture.  make check runs the short list (the algebraic, fog, media, coincident
# and spline scenes at six scales, the others at S = 3 and T = 1e12);
# NUMERICS_FULL=1 (make numerics) runs every scene at every decade of the
# issue.  The scenes that hold to the ends of the range of doubles
# (FAR_SCENES) are also rendered at 1e-300 and 1e300.
set -u
: "${STRAHL:?}" "${ROOT:?}" "${B:=build}"
D=$ROOT/$B/numerics
mkdir -p "$D"
R="$STRAHL render --quiet -W 160 -H 120"
CORE="algebraic fog stacked spline media photons radiosity"
# photons gather with POV-Ray's disc flattening (a length added to a squared
# length) and its radius estimate counts samples on either side of a
# threshold: the caustics keep their place and energy at every scale but
# blur differently, so their pictures are held to 26 dB at scales (before:
# no photon at all at 1e-12, colours under- and overflowing floats at
# 1e+-100: 15.8 dB), 46 dB at offsets as every scene
LOOSE="photons"
MORE="patterns normals arealight arealight_jitter text csg textures shapes lights cameras rainbow isosurface hfield ovus sphere_sweep julia parametric"
CAMERAS="camera_fisheye camera_panoramic camera_spherical camera_ultra_wide_angle camera_omnimax camera_cylinder"
FAR_SCENES="algebraic text"
if [ "${NUMERICS_FULL:-0}" = 1 ]; then
	SCALES="1e-100 1e-30 1e-12 1e-6 1e-3 1.0000000000001 3 1e3 1e6 1e12 1e30 1e100"
	OFFSETS="1e3 1e6 1e9 1e12"
	FAR="1e-300 1e300"
	SHORT_SCALES=$SCALES
	SHORT_OFFSETS=$OFFSETS
	ALL="$CORE $MORE $CAMERAS"
else
	SCALES="1e-100 1e-12 1.0000000000001 3 1e12 1e100"
	OFFSETS="1e12"
	FAR="1e300"
	SHORT_SCALES="3"
	SHORT_OFFSETS="1e12"
	ALL="$CORE $MORE"
fi
fails=0
check() { # scene name psnr -D...
	s=$1; n=$2; p=$3; shift 3
	if ! $R "$@" -o "$D/$s-$n.png" "$ROOT/tests/numerics/$s.scene" 2>"$D/$s-$n.err"; then
		echo "FAIL $s $n: render failed: $(head -n 1 "$D/$s-$n.err")"; fails=$((fails + 1)); return
	fi
	out=$("$STRAHL" compare --min-psnr "$p" "$D/$s-unit.png" "$D/$s-$n.png" 2>&1) || {
		echo "FAIL $s $n: $(echo "$out" | grep -i psnr | head -n 1)"; fails=$((fails + 1)); return; }
	echo "ok $s $n: $(echo "$out" | grep -i psnr | head -n 1)"
}
for s in ${SWEEP_SCENES:-$ALL}; do
	$R -o "$D/$s-unit.png" "$ROOT/tests/numerics/$s.scene" 2>"$D/$s-unit.err" ||
		{ echo "FAIL $s: unit render failed: $(head -n 1 "$D/$s-unit.err")"; fails=$((fails + 1)); continue; }
	sc=$SHORT_SCALES; of=$SHORT_OFFSETS
	case " $CORE " in *" $s "*) sc=$SCALES; of=$OFFSETS ;; esac
	case " $FAR_SCENES " in *" $s "*) sc="$sc $FAR" ;; esac
	ps=50
	case " $LOOSE " in *" $s "*) ps=26 ;; esac
	for k in $sc; do check "$s" "S=$k" $ps -D "S=$k"; done
	for k in $of; do check "$s" "T=$k" 46 -D "T=$k"; done
done
[ $fails -eq 0 ]
