/* lower_spline.h - prism, lathe and sor into the render form
 * (lower/rform_spline.h). */
#ifndef STRAHL_LOWER_LOWER_SPLINE_H
#define STRAHL_LOWER_LOWER_SPLINE_H

#include "lower/lower_internal.h"
#include "lower/rform_spline.h"

/* The segments of so (a prism, lathe or sor) and its box in its own
 * space; NULL when there is nothing to draw. */
const struct rspline *lower_spline(struct lctx *L, const struct scene_object *so, vec3 *lo,
				   vec3 *hi);

#endif
