/* shape.h - ray/shape intersection, normals and inside tests on the render
 * form (src/lower/rform.h).  Rays are in the centred world; t is the ray
 * parameter (the direction need not be unit length). */
#ifndef STRAHL_RENDER_SHAPE_H
#define STRAHL_RENDER_SHAPE_H

#include <float.h>
#include <stdbool.h>

#include "lower/rform.h"
#include "math/roots.h"

struct hit {
	double t;
	const struct robj *obj; /* the leaf that was hit */
	int part;               /* face, cap, triangle index ... */
	double u, v;            /* barycentrics for triangles */
	bool flip;              /* odd number of inverse flags on the CSG path */
};

/* All hits with tmin < t < tmax, in no particular order; at most cap are
 * written.  Returns how many were written. */
int shape_hits(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
	       struct hit *buf, int cap);
/* A mesh (SHAPE_MESH): is there any hit with tmin < t < tmax (shadow rays
 * through opaque scenes: the first one found ends the search)? */
bool shape_mesh_any(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax);
/* The nearest hit with tmin < t < tmax. */
bool shape_nearest(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
		   struct hit *h);
/* Raw (unflipped, inverse not applied) unit normals at the centred-world
 * point P of hit h: the shading normal ns and the geometric normal ng. */
void shape_normals(const struct hit *h, vec3 P, vec3 *ns, vec3 *ng);
/* Is the centred-world point P inside o (OBJ_INVERSE applied)? */
bool shape_inside(const struct robj *o, vec3 P);

/* Unit roundoff bound gamma(n) (math/roots.h; the roots of the quartic
 * shapes are poly_roots_in's). */
static inline double shape_gamma(int n) { return fp_gamma(n); }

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

/* The plane n.P = d: its root in (tmin, tmax), as the leaf test gives it. */
static inline bool shape_plane_hit(vec3 n, double d, vec3 ro, vec3 rd, double tmin, double tmax,
				   double *t)
{
	double den = v3_dot(n, rd);
	if (den == 0)
		return false;
	double tt = (d - v3_dot(n, ro)) / den;
	if (!(tt > tmin && tt < tmax))
		return false;
	*t = tt;
	return true;
}

/* Reciprocal direction for slab tests: a zero component becomes a huge
 * finite value so that 0 * 1/d never makes a NaN. */
static inline vec3 shape_inv_dir(vec3 d)
{
	return v3(1.0 / (d.x != 0 ? d.x : DBL_MIN), 1.0 / (d.y != 0 ? d.y : DBL_MIN),
		  1.0 / (d.z != 0 ? d.z : DBL_MIN));
}

/* Slab test against float bounds; conservative (tfar enlarged). */
static inline bool shape_slab(const float lo[3], const float hi[3], vec3 o, vec3 id,
			      double tmin, double tmax, double *tenter)
{
	double a0 = ((double)lo[0] - o.x) * id.x, b0 = ((double)hi[0] - o.x) * id.x;
	double a1 = ((double)lo[1] - o.y) * id.y, b1 = ((double)hi[1] - o.y) * id.y;
	double a2 = ((double)lo[2] - o.z) * id.z, b2 = ((double)hi[2] - o.z) * id.z;
	/* plain comparisons, not fmin/fmax: those are library calls without
	 * -ffinite-math-only, and no operand here is a NaN (id is finite) */
#define SLAB_MIN(a, b) ((a) < (b) ? (a) : (b))
#define SLAB_MAX(a, b) ((a) > (b) ? (a) : (b))
	double n0 = SLAB_MIN(a0, b0), f0 = SLAB_MAX(a0, b0);
	double n1 = SLAB_MIN(a1, b1), f1 = SLAB_MAX(a1, b1);
	double n2 = SLAB_MIN(a2, b2), f2 = SLAB_MAX(a2, b2);
	double tn = SLAB_MAX(tmin, SLAB_MAX(n0, SLAB_MAX(n1, n2)));
	double tf = SLAB_MIN(tmax, SLAB_MIN(f0, SLAB_MIN(f1, f2)) * (1.0 + 2.0 * shape_gamma(3)));
#undef SLAB_MIN
#undef SLAB_MAX
	*tenter = tn;
	return tn <= tf;
}

#endif
