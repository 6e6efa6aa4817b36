/* superell.h - POV-Ray's superellipsoid { <e, n> }: the surface
 * (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1 inside the cube [-1,1]^3,
 * inside where the left side is below 1. */
#ifndef STRAHL_RENDER_SUPERELL_H
#define STRAHL_RENDER_SUPERELL_H

#include "math/vec.h"

/* the left side minus 1 at P */
double superell_value(double e, double n, vec3 P);
/* its gradient at P (outward, not normalised) */
vec3 superell_gradient(double e, double n, vec3 P);
/* hits with tmin < t < tmax, sorted; at most cap written */
int superell_hits(double e, double n, vec3 ro, vec3 rd, double tmin, double tmax, double *t, int cap);

#endif
