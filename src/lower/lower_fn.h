/* lower_fn.h - user functions in the render form (lower_fn.c): the
 * pigments of pigment functions lowered, the code that reaches them copied
 * to point at the lowered ones. */
#ifndef STRAHL_LOWER_LOWER_FN_H
#define STRAHL_LOWER_LOWER_FN_H

#include "lower/lower_internal.h"
#include "math/fnvm.h"

/* f as the tracer runs it: f itself when no pigment function is reached */
const struct fn_code *lower_fn(struct lctx *L, const struct fn_code *f);

#endif
