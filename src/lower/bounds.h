/* bounds.h - lowering's bounds of the shapes that need a walk over their
 * data (blobs, text), and the text outlines into the render form. */
#ifndef STRAHL_LOWER_BOUNDS_H
#define STRAHL_LOWER_BOUNDS_H

#include <stdbool.h>

#include "lower/rform.h"
#include "strahl/scene.h"

/* bounds (blob frame) of the support of the positive components; false
 * when there is none */
bool blob_bounds(const struct blob_data *b, vec3 *lo, vec3 *hi);

/* the render form's view of the scene's text outlines */
void lower_text(const struct scene_text *st, struct rtext *out);

/* bounds of the whole text in its own space; false when it has no outline */
bool text_bounds(const struct rtext *t, vec3 *lo, vec3 *hi);

#endif
