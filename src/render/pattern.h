/* pattern.h - the later patterns (brick, cells, the fractals, waves,
 * ripples, bumps, dents, quilted, pigment_pattern) and the warps. */
#ifndef STRAHL_RENDER_PATTERN_H
#define STRAHL_RENDER_PATTERN_H

#include "lower/rform.h"

/* The raw value of p's pattern (a kind from PAT_BRICK on) at the
 * pattern-space point q, before frequency, phase and wave. */
double pattern_value(const struct rpig *p, vec3 q);

/* (int)v as x86 converts it, INT_MIN out of range (POV-Ray's casts). */
int pattern_int(double v);

/* The pattern-space point q through the n warps w (written order; the
 * newest applies first), each in the space of its transforms. */
vec3 warp_point_list(size_t n, const struct pat_warp *w, vec3 q);

/* POV-Ray's limit of +-1e17 on a warped point's coordinates. */
vec3 warp_clamp(vec3 q);

#endif
