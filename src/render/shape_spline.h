/* shape_spline.h - prism, lathe and sor (POV-Ray 3.7's) on their render
 * form (lower/rform_spline.h): intersections, normals, inside.  Points and
 * rays are in the object's own space; t is the ray's own parameter. */
#ifndef STRAHL_RENDER_SHAPE_SPLINE_H
#define STRAHL_RENDER_SHAPE_SPLINE_H

#include <stdbool.h>

#include "lower/rform_spline.h"
#include "math/vec.h"
#include "strahl/types.h"

/* part: the segment (>= 0), or SPLINE_BASE / SPLINE_CAP; w: the segment's
 * parameter at the hit */
#define SPLINE_BASE (-1)
#define SPLINE_CAP (-2)

struct spline_hit {
	double t, w;
	int part;
};

/* The hits with tmin < t < tmax (at most cap, in no order); kind is
 * SHAPE_PRISM, SHAPE_LATHE or SHAPE_SOR. */
int spline_hits(enum shape_kind kind, const struct rspline *s, vec3 ro, vec3 rd, double tmin,
		double tmax, struct spline_hit *out, int cap);
/* The unit normal at the point p of a hit (part, w), not oriented. */
vec3 spline_normal(enum shape_kind kind, const struct rspline *s, int part, double w, vec3 p);
/* Is p inside (POV-Ray's rule: an odd number of crossings for prism and
 * lathe, under the curve for sor)? */
bool spline_inside(enum shape_kind kind, const struct rspline *s, vec3 p);

#endif
