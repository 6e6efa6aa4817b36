/* sphere.h - the one ray/sphere test of the renderer and the quadratic
 * root pair it and the quadric-like shapes use (shape.c's leaves, the
 * traversal's inline records in trace.c, the ovus's spheres). */
#ifndef STRAHL_RENDER_SPHERE_H
#define STRAHL_RENDER_SPHERE_H

#include <math.h>
#include <stdbool.h>

#include "math/vec.h"

/* the traversal's per-sphere tests, inlined whatever the heuristics say */
#if defined(__GNUC__)
#define SHAPE_HOT_INLINE __attribute__((always_inline)) inline
#else
#define SHAPE_HOT_INLINE inline
#endif

/* Roots of a t^2 - 2 b t + c = 0 given the perpendicular-distance
 * discriminant disc = a*(r^2 - l^2) >= 0 (so b^2 - a c = disc up to
 * rounding).  t0 <= t1. */
static SHAPE_HOT_INLINE void shape_qroots(double a, double b, double c, double disc,
					  double *t0, double *t1)
{
	double q = b + copysign(sqrt(disc), b);
	double r0, r1;
	if (q == 0) {
		r0 = -sqrt(fmax(0, -c / a));
		r1 = -r0;
	} else {
		r0 = c / q;
		r1 = q / a;
	}
	/* comparisons rather than fmin/fmax (library calls); no NaN here */
	bool lt = r0 < r1;
	*t0 = lt ? r0 : r1;
	*t1 = lt ? r1 : r0;
}

/* f.f - r^2 when it cancels (|f| close to r: a ray starting near the
 * surface, such as on a huge ground sphere), rounded once (shape.c; out of
 * line, so that the hot inline tests stay small). */
double shape_sq_minus_exact(vec3 f, double r);

/* f.f - r^2, compensated where it cancels (an origin within about 0.3 r
 * of the surface: a camera over a huge ground sphere) and the ray can meet
 * the sphere ahead: from inside (c < 0) or heading for the centre (b =
 * -f.d > 0).  A secondary ray leaving the surface outwards does neither,
 * and rays far from the sphere pay one compare. */
static SHAPE_HOT_INLINE double shape_sq_minus(vec3 f, double r, double b)
{
	double s = v3_dot(f, f), c = s - r * r;
	if (fabs(c) < 0.5 * s && (c < 0 || b > 0))
		c = shape_sq_minus_exact(f, r);
	return c;
}

/* The sphere's roots where f.f - r^2 cancels (shape_sq_minus's case): c
 * compensated, and the discriminant then b^2 - a c, which no longer
 * cancels (a c is the small term), rather than the perpendicular form,
 * whose ~eps |f| error in the distance l is all of r^2 - l^2 near the
 * horizon of a huge sphere.  disc: the perpendicular form, kept when b^2 -
 * a c rounds below 0 (shape.c, out of line). */
void shape_sphere_near(vec3 f, double r, double a, double b, double disc, double *t0,
		       double *t1);

/* Both roots (t0 <= t1) of the ray ro + t rd on the sphere (centre, r):
 * false when the ray misses.  The one sphere test of the renderer: the
 * leaf test in shape.c and the traversal's inline record (trace.c) both
 * call it, so the two give the same bits. */
static SHAPE_HOT_INLINE bool shape_sphere_roots(vec3 centre, double r, vec3 ro, vec3 rd,
						 double *t0, double *t1)
{
	vec3 f = v3_sub(ro, centre);
	double a = v3_dot(rd, rd);
	double b = -v3_dot(f, rd);
	vec3 fp = v3_madd(f, rd, b / a);
	double l2 = v3_dot(fp, fp);
	double disc = (r - sqrt(l2)) * (r + sqrt(l2));
	if (!(disc >= 0))
		return false;
	double s = v3_dot(f, f), c = s - r * r;
	if (fabs(c) < 0.5 * s && (c < 0 || b > 0)) {
		shape_sphere_near(f, r, a, b, a * disc, t0, t1);
		return true;
	}
	shape_qroots(a, b, c, a * disc, t0, t1);
	return true;
}

/* The nearest sphere root in (tmin, tmax), as the leaf test picks it. */
static SHAPE_HOT_INLINE bool shape_sphere_nearest(vec3 centre, double r, vec3 ro, vec3 rd,
						  double tmin, double tmax, double *t)
{
	double t0, t1;
	if (!shape_sphere_roots(centre, r, ro, rd, &t0, &t1))
		return false;
	if (t0 > tmin && t0 < tmax) {
		*t = t0;
		return true;
	}
	if (t1 > tmin && t1 < tmax) {
		*t = t1;
		return true;
	}
	return false;
}

#endif
