/* bvh4.h - rays through a mesh's 4-wide BVH (lower/rform_mesh.h): the
 * children's float boxes tested in double, two at a time, the nearer
 * children first; the watertight double-precision triangle test at the
 * leaves.  Rays in the mesh's own space (shape.c transforms them). */
#ifndef STRAHL_RENDER_BVH4_H
#define STRAHL_RENDER_BVH4_H

#include <stdbool.h>

#include "lower/rform_mesh.h"
#include "math/vec.h"
#include "strahl/types.h"

/* the triangle test (Woop, Benthin, Wald 2013): t or NaN, and the
 * barycentrics of p1 and p2 */
double bvh4_tri(vec3 p0, vec3 p1, vec3 p2, vec3 ro, vec3 rd, double *b1, double *b2);

/* The nearest hit with tmin < t < tmax: true and *t, *tri (the triangle's
 * index in the mesh), *b1, *b2; of hits at the same t the one found
 * first. */
bool bvh4_nearest(const struct mesh4 *M, const struct mesh_data *m, vec3 ro, vec3 rd, double tmin,
		  double tmax, double *t, int *tri, double *b1, double *b2);

/* Is there any hit with tmin < t < tmax (shadow rays: the first found
 * ends the search)? */
bool bvh4_any(const struct mesh4 *M, const struct mesh_data *m, vec3 ro, vec3 rd, double tmin,
	      double tmax);

/* Every hit with tmin < t < tmax, at most cap: fn(user, t, tri, b1, b2)
 * for each; returns how many. */
typedef void (*bvh4_hit_fn)(void *user, double t, int tri, double b1, double b2);
int bvh4_all(const struct mesh4 *M, const struct mesh_data *m, vec3 ro, vec3 rd, double tmin,
	     double tmax, int cap, bvh4_hit_fn fn, void *user);

#endif
