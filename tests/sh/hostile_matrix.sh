#!/bin/sh
# matrix: a zero column is zero relative to the matrix's own scale (not
# POV-Ray's absolute 1e-10), so a matrix that is simply small works; a
# singular one stays a located error, a zero column a located warning.
. "$(dirname "$0")/lib/prelude.sh"
scene() { # scene NAME MATRIX-ITEMS
	printf 'camera { location -3*z look_at 0 }\nlight_source { <1,2,-3> color rgb 1 }\n' > "$T/$1.scene"
	printf 'sphere { 0, 1 pigment { rgb <1,0.5,0.2> } %s }\n' "$2" >> "$T/$1.scene"
}
run() { # run NAME STATUS: check, then the stderr is in $T/err
	(cd "$T" && "$STRAHL" check "$1.scene") >/dev/null 2>"$T/err"; rc=$?
	[ "$rc" = "$2" ] || fail "$1: exit $rc, want $2: $(head -n 1 "$T/err")"
}
has() { grep -qF -- "$2" "$T/err" || fail "$1: no '$2' in: $(head -n 1 "$T/err")"; }

scene plain ''
# scale 1e-12 as a matrix, undone by a scale: the picture of the plain sphere
scene tiny 'matrix <1e-12,0,0, 0,1e-12,0, 0,0,1e-12, 0,0,0> scale 1e12'
run tiny 0
[ -s "$T/err" ] && fail "tiny: a 1e-12 matrix is not degenerate, yet: $(head -n 1 "$T/err")"
# sheared and rotated at 1e-13, with a translation of ordinary size
scene tiny_shear 'matrix <1e-13,1e-13,0, 0,1e-13,0, 0,0,1e-13, 0.1,0,0> scale 1e13'
run tiny_shear 0
[ -s "$T/err" ] && fail "tiny_shear: $(head -n 1 "$T/err")"
for n in plain tiny; do
	(cd "$T" && "$STRAHL" render --quiet -W 32 -H 24 -o "$n.png" "$n.scene") || fail "render $n"
done
"$STRAHL" compare --quiet --tolerance 1/255 --max-bad 0 "$T/plain.png" "$T/tiny.png" ||
	fail "the 1e-12 matrix undone by scale 1e12 is not the plain sphere"

# a column that is exactly zero: a located warning, the unit scale, exit 0
scene zero_col 'matrix <1,0,0, 0,0,0, 0,0,1, 0,0,0>'
run zero_col 0
has zero_col "zero_col.scene:3:"
has zero_col "warning: matrix column 1 is zero"
# the same at scale 1e-12: still a zero column, not three
scene zero_col_tiny 'matrix <1e-12,0,0, 0,0,0, 0,0,1e-12, 0,0,0>'
run zero_col_tiny 0
has zero_col_tiny "warning: matrix column 1 is zero"
[ "$(grep -c 'warning: matrix column' "$T/err")" = 1 ] || fail "zero_col_tiny: more than one column warned about"
# a column below the rounding of the others is zero too
scene rounding_col 'matrix <1,0,0, 0,1e-30,0, 0,0,1, 0,0,0>'
run rounding_col 0
has rounding_col "warning: matrix column 1 is 1e-30 times the matrix's largest entry"

# singular without a zero column: an error, at any scale
scene singular 'matrix <1,1,0, 1,1,0, 0,0,1, 0,0,0>'
run singular 1
has singular "singular.scene:3:"
has singular "error: singular matrix"
scene singular_tiny 'matrix <1e-12,1e-12,0, 1e-12,1e-12,0, 0,0,1e-12, 0,0,0>'
run singular_tiny 1
has singular_tiny "error: singular matrix"
[ $fails -eq 0 ] && echo "hostile matrix: ok"
[ $fails -eq 0 ]
