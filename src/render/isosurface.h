/* isosurface.h - POV-Ray 3.7's isosurface { }: the surface where the
 * function (src/math/fnvm.h) reaches its threshold inside its container,
 * found by POV-Ray's root search (recursive bisection bounded by
 * max_gradient), so that pictures and their holes match. */
#ifndef STRAHL_RENDER_ISOSURFACE_H
#define STRAHL_RENDER_ISOSURFACE_H

#include <stdbool.h>

#include "math/vec.h"
#include "strahl/types.h"

/* one hit: its depth and the container face it lies on (1..6: -x, +x,
 * -y, +y, -z, +z of the box; 0: the function's surface or the sphere) */
struct iso_hit {
	double s;
	int side;
};

/* The hits of the ray P + s D in object space, where |world direction|
 * is 1 (s counts world units, as POV-Ray's depths do), in the order
 * POV-Ray finds them; at most cap (>= ISO_MAX_TRACE + 1) are written. */
int iso_hits(const struct iso_params *p, vec3 P, vec3 D, struct iso_hit *h, int cap);
/* the object-space normal (unit) at P of a hit on side */
vec3 iso_normal(const struct iso_params *p, vec3 P, int side);
/* inside the container and where the function is below the threshold */
bool iso_inside(const struct iso_params *p, vec3 P);

#endif
