/* parametric.h - POV-Ray 3.7's parametric { }: the surface <x, y, z>(u, v)
 * found by POV-Ray's subdivision of the (u, v) rectangle, each piece kept
 * while the bounds of its x, y and z (from max_gradient, or precompute's
 * tree) can still meet the ray inside the container, so that pictures and
 * their artefacts match POV-Ray's. */
#ifndef STRAHL_RENDER_PARAMETRIC_H
#define STRAHL_RENDER_PARAMETRIC_H

#include <stdbool.h>

#include "math/vec.h"
#include "strahl/types.h"

/* The nearest hit of the ray P + s D in object space, where |world
 * direction| is 1 (s counts world units, as POV-Ray's depths do): its s
 * and (u, v); false when there is none. */
bool param_hit(const struct param_params *p, vec3 P, vec3 D, double *s, double *u, double *v);
/* the object-space normal (not unit) at (u, v): POV-Ray's differences of
 * x, y and z over accuracy in u and in v, crossed */
vec3 param_normal(const struct param_params *p, double u, double v);

#endif
