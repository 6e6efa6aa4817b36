/* lower_sweep.h - sphere_sweep into the render form (struct rsweep,
 * lower/rform.h). */
#ifndef STRAHL_LOWER_LOWER_SWEEP_H
#define STRAHL_LOWER_LOWER_SWEEP_H

#include "lower/lower_internal.h"

/* The segments of the sweep so and its box in its own space; NULL when
 * there is nothing to draw. */
const struct rsweep *lower_sweep(struct lctx *L, const struct scene_object *so, vec3 *lo, vec3 *hi);

#endif
