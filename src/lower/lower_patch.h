/* lower_patch.h - bicubic_patch into a triangle mesh of the render form. */
#ifndef STRAHL_LOWER_LOWER_PATCH_H
#define STRAHL_LOWER_LOWER_PATCH_H

#include "lower/lower_internal.h"

/* The patch carried by m (object -> centred world) and subdivided as
 * POV-Ray does, as a smooth mesh in the centred world; NULL when nothing
 * is left to draw. */
const struct mesh_data *lower_patch(struct lctx *L, const struct scene_patch *sp, double m[4][3]);

#endif
