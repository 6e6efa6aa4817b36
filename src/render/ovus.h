/* ovus.h - POV-Ray 3.7's ovus { bottom_radius, top_radius }: an egg made of
 * a sphere of the bottom radius at the origin, a sphere of the top radius
 * centred at <0, bottom_radius, 0>, and the spindle (the lemon of a spindle
 * torus around y) that joins them tangentially.  The parameters of the
 * spindle are lowering's (lower_obj.c, struct rovus in lower/rform.h). */
#ifndef STRAHL_RENDER_OVUS_H
#define STRAHL_RENDER_OVUS_H

#include <stdbool.h>

#include "lower/rform.h"
#include "math/vec.h"

/* The crossings of the ray ro + t rd (object space) with tmin < t < tmax,
 * sorted: t[i] and which part, 0 bottom sphere, 1 top sphere, 2 spindle;
 * at most cap (4 suffice: the egg is convex, the 4 for safety at its
 * seams); returns how many. */
int ovus_hits(const struct rovus *o, vec3 ro, vec3 rd, double tmin, double tmax,
	      double *t, int *part, int cap);

/* the outward normal (unit) of part at the object-space point p */
vec3 ovus_normal(const struct rovus *o, int part, vec3 p);

/* is p inside (strictly inside one of the three pieces)? */
bool ovus_inside(const struct rovus *o, vec3 p);

#endif
