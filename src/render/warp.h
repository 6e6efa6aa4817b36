/* warp.h - POV-Ray 3.7's warps of a pattern (warp { }, render/warp.c). */
#ifndef STRAHL_RENDER_WARP_H
#define STRAHL_RENDER_WARP_H

#include <limits.h>

#include "lower/rform.h"

/* (int)v as x86 converts it: INT_MIN where v is out of range (POV-Ray's
 * casts, without C's undefined behaviour). */
static inline int pattern_int(double v)
{
	return v >= -2147483648.0 && v < 2147483648.0 ? (int)v : INT_MIN;
}

/* The pattern-space point q through the n warps w (written order; the
 * newest applies first), each in the space of its transforms. */
vec3 warp_point_list(size_t n, const struct pat_warp *w, vec3 q);

/* POV-Ray's limit of +-1e17 on a warped point's coordinates. */
vec3 warp_clamp(vec3 q);

#endif
