/* hfield.h - height_field (strahl/types.h struct hfield_data), in its
 * object space <0,0,0>..<1,1,1>. */
#ifndef STRAHL_RENDER_HFIELD_H
#define STRAHL_RENDER_HFIELD_H

#include <stdbool.h>

#include "math/vec.h"
#include "strahl/types.h"

struct hfield_hit {
	double t;
	int part; /* 2 * cell + triangle (0 the lower, 1 the upper) */
};

/* The hits with tmin <= t <= tmax of the ray ro + t rd (object space), at
 * most cap of them, in no particular order. */
int hfield_hits(const struct hfield_data *f, vec3 ro, vec3 rd, double tmin, double tmax,
		struct hfield_hit *out, int cap);
/* The normal at object-space point p of the hit's part: 1 (n[0], object
 * space, the triangle's) or, smooth, 4 corner normals (object space, each
 * to be taken to the world and normalised there) with their weights. */
int hfield_normal_parts(const struct hfield_data *f, vec3 p, int part, vec3 n[4], double wt[4]);
/* POV-Ray's inside test: below the surface (or the water level), within
 * the grid. */
bool hfield_inside(const struct hfield_data *f, vec3 p);

#endif
