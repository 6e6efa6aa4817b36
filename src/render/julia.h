/* julia.h - POV-Ray 3.7's julia_fractal { }: the points of a 3-D slice of
 * 4-D space whose orbit under z -> f(z) + c stays bounded for max_iteration
 * steps, in the quaternions (sqr, cube) or the hypercomplex numbers (sqr,
 * cube, reciprocal and the complex functions applied to the two duplex
 * parts).  The ray march, its step rules, the root polish, the normals and
 * the inside test follow POV-Ray's, so that pictures match (strahl-scene(5)
 * lists the quirks kept). */
#ifndef STRAHL_RENDER_JULIA_H
#define STRAHL_RENDER_JULIA_H

#include <stdbool.h>

#include "math/vec.h"
#include "strahl/types.h"

/* one hit: its depth along the unit object-space direction and the
 * object-space normal there (not unit) */
struct julia_hit {
	double s;
	vec3 n;
};

/* The hits of P + s D (D unit, object space) with s <= smax, in the order
 * of the march; with all false only the first (POV-Ray's object outside
 * CSG), else up to cap. */
int julia_hits(const struct julia_params *p, vec3 P, vec3 D, double smax, bool all, struct julia_hit *h,
	       int cap);
/* inside the set at P (POV-Ray's test, OBJ_INVERSE not applied) */
bool julia_inside(const struct julia_params *p, vec3 P);

/* the normal carried in a hit's two numbers (octahedral map), and back
 * (unit; a zero normal comes back as +z) */
void julia_pack_normal(vec3 n, double *u, double *v);
vec3 julia_unpack_normal(double u, double v);

/* the parts of the math, for the unit tests: z = (x, y, z, w) */
/* one step of the orbit without c: the quaternion square or cube, the
 * hypercomplex square, reciprocal or function */
void julia_map(const struct julia_params *p, const double z[4], double out[4]);
/* the hypercomplex product (commutative) */
void julia_hmul(const double a[4], const double b[4], double out[4]);
/* the complex function f of p at z = (x, y) */
void julia_cfun(const struct julia_params *p, const double z[2], double out[2]);

#endif
