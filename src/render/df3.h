/* df3.h - the density_file pattern (POV-Ray's density_pattern). */
#ifndef STRAHL_RENDER_DF3_H
#define STRAHL_RENDER_DF3_H

#include "strahl/types.h"

/* The value of pp->df3 at q: the unit cube holds the voxels, 0 outside;
 * interpolation pp->df3_interp (0 none, 1 trilinear, other tricubic). */
double df3_value(const struct pat_params *pp, vec3 q);

#endif
