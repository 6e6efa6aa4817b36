/* xform.h - affine transforms in POV-Ray's row-vector convention.
 *
 * A point p is transformed as [px py pz 1] * m, so the translation sits in
 * row 3 and xform_compose(a, b) applies a first, then b.  Every transform
 * carries its inverse; normals go through the inverse transpose.
 */
#ifndef STRAHL_MATH_XFORM_H
#define STRAHL_MATH_XFORM_H

#include <stdbool.h>
#include "math/vec.h"

struct xform {
	double m[4][3];   /* rows 0-2: linear part, row 3: translation */
	double inv[4][3]; /* the inverse, same layout */
};

void xform_identity(struct xform *t);
void xform_translate(struct xform *t, vec3 v);
/* A zero component must be replaced by the caller (POV-Ray warns, uses 1). */
void xform_scale(struct xform *t, vec3 v);
/* Degrees; X first, then Y, then Z (POV-Ray's Compute_Rotation_Transform). */
void xform_rotate(struct xform *t, vec3 deg);
/* the same with sin and cos of every angle as POV-Ray computes them: a
 * quarter turn leaves its rounding (1.8e-16), as vrotate() shows in text */
void xform_rotate_pov(struct xform *t, vec3 deg);
/* Rotation by deg degrees about the unit-free axis (POV-Ray's axis_rotate). */
void xform_axis_rotate(struct xform *t, vec3 axis, double deg);
/* m00 m01 m02 m10 ... m32, row by row.  Returns false if singular (the
 * inverse is then left as identity). */
bool xform_matrix(struct xform *t, const double v[12]);
/* out = a then b.  out may alias a or b. */
void xform_compose(struct xform *out, const struct xform *a, const struct xform *b);
/* Swap matrix and inverse. */
void xform_invert(struct xform *t);
bool xform_is_identity(const struct xform *t);
/* True when the linear part is a pure rotation (orthonormal, det +1 or -1). */
bool xform_is_rigid(const struct xform *t);
/* True when the linear part is the identity (only a translation). */
bool xform_is_translation(const struct xform *t);

/* General inverse of the affine matrix a (a 3x3 inverse plus -T*M^-1).
 * Returns false when |det| is not above the rounding bound of its terms. */
bool affine_inverse(double out[4][3], double a[4][3]);

static inline vec3 xf_point(const double m[4][3], vec3 p)
{
	return v3(p.x * m[0][0] + p.y * m[1][0] + p.z * m[2][0] + m[3][0],
		  p.x * m[0][1] + p.y * m[1][1] + p.z * m[2][1] + m[3][1],
		  p.x * m[0][2] + p.y * m[1][2] + p.z * m[2][2] + m[3][2]);
}
static inline vec3 xf_dir(const double m[4][3], vec3 d)
{
	return v3(d.x * m[0][0] + d.y * m[1][0] + d.z * m[2][0],
		  d.x * m[0][1] + d.y * m[1][1] + d.z * m[2][1],
		  d.x * m[0][2] + d.y * m[1][2] + d.z * m[2][2]);
}
/* Normal from object to world: multiply by the transpose of the inverse,
 * i.e. n' = inv * n as a column vector. */
static inline vec3 xf_normal(const double inv[4][3], vec3 n)
{
	return v3(inv[0][0] * n.x + inv[0][1] * n.y + inv[0][2] * n.z,
		  inv[1][0] * n.x + inv[1][1] * n.y + inv[1][2] * n.z,
		  inv[2][0] * n.x + inv[2][1] * n.y + inv[2][2] * n.z);
}

static inline vec3 xform_point(const struct xform *t, vec3 p) { return xf_point(t->m, p); }
static inline vec3 xform_dir(const struct xform *t, vec3 d) { return xf_dir(t->m, d); }
static inline vec3 xform_inv_point(const struct xform *t, vec3 p) { return xf_point(t->inv, p); }
static inline vec3 xform_inv_dir(const struct xform *t, vec3 d) { return xf_dir(t->inv, d); }
static inline vec3 xform_normal(const struct xform *t, vec3 n) { return xf_normal(t->inv, n); }

#endif
