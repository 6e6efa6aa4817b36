/* xform.c - affine transforms (see xform.h for the convention). */
#include "math/xform.h"

#include <float.h>
#include <string.h>

static void set_identity(double m[4][3])
{
	memset(m, 0, sizeof(double[4][3]));
	m[0][0] = m[1][1] = m[2][2] = 1.0;
}

void xform_identity(struct xform *t)
{
	set_identity(t->m);
	set_identity(t->inv);
}

void xform_translate(struct xform *t, vec3 v)
{
	xform_identity(t);
	t->m[3][0] = v.x;
	t->m[3][1] = v.y;
	t->m[3][2] = v.z;
	t->inv[3][0] = -v.x;
	t->inv[3][1] = -v.y;
	t->inv[3][2] = -v.z;
}

void xform_scale(struct xform *t, vec3 v)
{
	xform_identity(t);
	t->m[0][0] = v.x;
	t->m[1][1] = v.y;
	t->m[2][2] = v.z;
	t->inv[0][0] = 1.0 / v.x;
	t->inv[1][1] = 1.0 / v.y;
	t->inv[2][2] = 1.0 / v.z;
}

/* Multiply 3x4 affine matrices: out = a * b (row vectors: a first). */
static void mul(double out[4][3], const double a[4][3], const double b[4][3])
{
	double r[4][3];
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 3; j++) {
			double s = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
			if (i == 3)
				s += b[3][j];
			r[i][j] = s;
		}
	memcpy(out, r, sizeof r);
}

/* Exact values for multiples of 90 degrees, so rotate y*90 is exact. */
static void sincos_deg(double deg, double *s, double *c)
{
	double q = deg / 90.0;
	if (q == floor(q) && fabs(q) < 1e15) {
		long k = (long)fmod(q, 4.0);
		if (k < 0)
			k += 4;
		static const double sv[4] = { 0, 1, 0, -1 }, cv[4] = { 1, 0, -1, 0 };
		*s = sv[k];
		*c = cv[k];
		return;
	}
	double r = deg * (M_PI / 180.0);
	*s = sin(r);
	*c = cos(r);
}

/* sin and cos of deg as POV-Ray computes them (no exact quarter turns) */
static void sincos_pov(double deg, double *s, double *c)
{
	double r = deg * (M_PI / 180.0);
	*s = sin(r);
	*c = cos(r);
}

static void rotate_with(struct xform *t, vec3 deg, void (*sincos_of)(double, double *, double *))
{
	struct xform r;
	double s, c;
	xform_identity(t);
	/* X */
	sincos_of(deg.x, &s, &c);
	xform_identity(&r);
	r.m[1][1] = c; r.m[1][2] = s; r.m[2][1] = -s; r.m[2][2] = c;
	r.inv[1][1] = c; r.inv[1][2] = -s; r.inv[2][1] = s; r.inv[2][2] = c;
	xform_compose(t, t, &r);
	/* Y */
	sincos_of(deg.y, &s, &c);
	xform_identity(&r);
	r.m[0][0] = c; r.m[0][2] = -s; r.m[2][0] = s; r.m[2][2] = c;
	r.inv[0][0] = c; r.inv[0][2] = s; r.inv[2][0] = -s; r.inv[2][2] = c;
	xform_compose(t, t, &r);
	/* Z */
	sincos_of(deg.z, &s, &c);
	xform_identity(&r);
	r.m[0][0] = c; r.m[0][1] = s; r.m[1][0] = -s; r.m[1][1] = c;
	r.inv[0][0] = c; r.inv[0][1] = -s; r.inv[1][0] = s; r.inv[1][1] = c;
	xform_compose(t, t, &r);
}

void xform_rotate(struct xform *t, vec3 deg)
{
	rotate_with(t, deg, sincos_deg);
}

void xform_rotate_pov(struct xform *t, vec3 deg)
{
	rotate_with(t, deg, sincos_pov);
}

void xform_axis_rotate(struct xform *t, vec3 axis, double deg)
{
	vec3 a = v3_norm(axis);
	double s, c;
	sincos_deg(deg, &s, &c);
	double k = 1.0 - c;
	xform_identity(t);
	/* Row-vector form of the Rodrigues matrix, same sense as xform_rotate
	 * for the coordinate axes. */
	t->m[0][0] = a.x * a.x * k + c;
	t->m[0][1] = a.x * a.y * k + a.z * s;
	t->m[0][2] = a.x * a.z * k - a.y * s;
	t->m[1][0] = a.x * a.y * k - a.z * s;
	t->m[1][1] = a.y * a.y * k + c;
	t->m[1][2] = a.y * a.z * k + a.x * s;
	t->m[2][0] = a.x * a.z * k + a.y * s;
	t->m[2][1] = a.y * a.z * k - a.x * s;
	t->m[2][2] = a.z * a.z * k + c;
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			t->inv[i][j] = t->m[j][i];
}

bool affine_inverse(double out[4][3], double a[4][3])
{
	double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
	double c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
	double c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
	double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
	/* Bound on the rounding error of det, relative to its terms. */
	double mag = fabs(a[0][0] * c00) + fabs(a[0][1] * c01) + fabs(a[0][2] * c02);
	if (!(fabs(det) > 8.0 * DBL_EPSILON * mag) || !isfinite(det)) {
		set_identity(out);
		return false;
	}
	double id = 1.0 / det;
	double r[4][3];
	r[0][0] = c00 * id;
	r[1][0] = c01 * id;
	r[2][0] = c02 * id;
	r[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * id;
	r[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * id;
	r[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * id;
	r[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * id;
	r[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * id;
	r[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * id;
	for (int j = 0; j < 3; j++)
		r[3][j] = -(a[3][0] * r[0][j] + a[3][1] * r[1][j] + a[3][2] * r[2][j]);
	memcpy(out, r, sizeof r);
	return true;
}

bool xform_matrix(struct xform *t, const double v[12])
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 3; j++)
			t->m[i][j] = v[i * 3 + j];
	return affine_inverse(t->inv, t->m);
}

void xform_compose(struct xform *out, const struct xform *a, const struct xform *b)
{
	double m[4][3], inv[4][3];
	mul(m, a->m, b->m);
	mul(inv, b->inv, a->inv);
	memcpy(out->m, m, sizeof m);
	memcpy(out->inv, inv, sizeof inv);
}

void xform_invert(struct xform *t)
{
	double tmp[4][3];
	memcpy(tmp, t->m, sizeof tmp);
	memcpy(t->m, t->inv, sizeof tmp);
	memcpy(t->inv, tmp, sizeof tmp);
}

bool xform_is_translation(const struct xform *t)
{
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			if (t->m[i][j] != (i == j ? 1.0 : 0.0))
				return false;
	return true;
}

bool xform_is_identity(const struct xform *t)
{
	return xform_is_translation(t) && t->m[3][0] == 0.0 && t->m[3][1] == 0.0 &&
	       t->m[3][2] == 0.0;
}

bool xform_is_rigid(const struct xform *t)
{
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			double d = t->m[i][0] * t->m[j][0] + t->m[i][1] * t->m[j][1] +
				   t->m[i][2] * t->m[j][2];
			if (fabs(d - (i == j ? 1.0 : 0.0)) > 16.0 * DBL_EPSILON)
				return false;
		}
	return true;
}
