/* shape.h - ray/shape intersection, normals and inside tests on the render
 * form (src/lower/rform.h).  Rays are in the centred world; t is the ray
 * parameter (the direction need not be unit length). */
#ifndef STRAHL_RENDER_SHAPE_H
#define STRAHL_RENDER_SHAPE_H

#include <float.h>
#include <stdbool.h>

#include "lower/rform.h"
#include "math/roots.h"
#include "render/sphere.h"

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
