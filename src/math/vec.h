/* vec.h - three-component double vectors, all static inline.
 *
 * Geometry in strahl is double precision throughout.  Colours use their own
 * type (scene/colour in include/strahl/scene.h).
 */
#ifndef STRAHL_MATH_VEC_H
#define STRAHL_MATH_VEC_H

#include <math.h>

typedef struct vec3 {
	double x, y, z;
} vec3;

static inline vec3 v3(double x, double y, double z)
{
	vec3 r = { x, y, z };
	return r;
}
static inline vec3 v3_add(vec3 a, vec3 b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline vec3 v3_sub(vec3 a, vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline vec3 v3_mul(vec3 a, vec3 b) { return v3(a.x * b.x, a.y * b.y, a.z * b.z); }
static inline vec3 v3_scale(vec3 a, double s) { return v3(a.x * s, a.y * s, a.z * s); }
static inline vec3 v3_neg(vec3 a) { return v3(-a.x, -a.y, -a.z); }
static inline double v3_dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline vec3 v3_cross(vec3 a, vec3 b)
{
	return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
/* fmax/fmin with glibc's exact results (a NaN operand yields the other one;
 * equal operands yield b), inline: without -ffinite-math-only the compiler
 * calls the library for fmax/fmin, which dominated the BVH build and the
 * per-hit error bounds. */
static inline double v3_fmax(double a, double b) { return (a > b || b != b) ? a : b; }
static inline double v3_fmin(double a, double b) { return (a < b || b != b) ? a : b; }
static inline double v3_len2(vec3 a) { return v3_dot(a, a); }
/* Length without overflow or underflow for any finite components. */
static inline double v3_len(vec3 a)
{
	double m = v3_fmax(fabs(a.x), v3_fmax(fabs(a.y), fabs(a.z)));
	if (m == 0.0 || !isfinite(m))
		return m;
	{
		double x = a.x / m, y = a.y / m, z = a.z / m;
		return m * sqrt(x * x + y * y + z * z);
	}
}
/* Unit vector; the zero vector stays zero. */
static inline vec3 v3_norm(vec3 a)
{
	double m = v3_fmax(fabs(a.x), v3_fmax(fabs(a.y), fabs(a.z)));
	if (m == 0.0)
		return a;
	a = v3_scale(a, 1.0 / m);
	return v3_scale(a, 1.0 / sqrt(v3_dot(a, a)));
}
/* a + b*s */
static inline vec3 v3_madd(vec3 a, vec3 b, double s)
{
	return v3(a.x + b.x * s, a.y + b.y * s, a.z + b.z * s);
}
static inline double v3_maxabs(vec3 a)
{
	return v3_fmax(fabs(a.x), v3_fmax(fabs(a.y), fabs(a.z)));
}
static inline double v3_comp(vec3 a, int i) { return i == 0 ? a.x : i == 1 ? a.y : a.z; }
static inline vec3 v3_min(vec3 a, vec3 b) { return v3(v3_fmin(a.x, b.x), v3_fmin(a.y, b.y), v3_fmin(a.z, b.z)); }
static inline vec3 v3_max(vec3 a, vec3 b) { return v3(v3_fmax(a.x, b.x), v3_fmax(a.y, b.y), v3_fmax(a.z, b.z)); }

static inline double dmin(double a, double b) { return a < b ? a : b; }
static inline double dmax(double a, double b) { return a > b ? a : b; }
static inline double dclamp(double v, double lo, double hi) { return v < lo ? lo : v > hi ? hi : v; }

#endif
