/* sweep.h - POV-Ray's sphere_sweep: the union of the spheres whose centre
 * and radius run along each segment's polynomial (struct rsweep,
 * lower/rform.h).  Along a ray, the spheres of one segment that the ray
 * meets cover one interval of t for each run of u where it meets them; the
 * ends of that interval are at the run's ends or where the ray touches the
 * envelope of the moving sphere (a root of a polynomial of degree 2 or 10
 * in u).  The surface's crossings are the ends of the union of all those
 * intervals, so no inside test with a tolerance decides which to keep. */
#ifndef STRAHL_RENDER_SWEEP_H
#define STRAHL_RENDER_SWEEP_H

#include <stdbool.h>

#include "lower/rform.h"
#include "math/vec.h"

struct sweep_hit {
	double t;
	int seg;                 /* the segment and the u of the sphere whose */
	double u;                /* surface the crossing lies on (its normal) */
};

/* The crossings with tmin < t < tmax of the ray ro + t rd (object space),
 * sorted; at most cap written; returns how many. */
int sweep_hits(const struct rsweep *w, vec3 ro, vec3 rd, double tmin, double tmax,
	       struct sweep_hit *out, int cap);

/* the outward unit normal at p of the sphere (seg, u) */
vec3 sweep_normal(const struct rsweep *w, int seg, double u, vec3 p);

/* is p inside one of the sweep's spheres? */
bool sweep_inside(const struct rsweep *w, vec3 p);

#endif
