/* pattern.h - the later patterns (brick, cells, the fractals, waves,
 * ripples, bumps, dents, quilted; pigment_pattern is pigment.c's). */
#ifndef STRAHL_RENDER_PATTERN_H
#define STRAHL_RENDER_PATTERN_H

#include "lower/rform.h"

/* The raw value of p's pattern (a kind from PAT_BRICK on) at the
 * pattern-space point q, before frequency, phase and wave. */
double pattern_value(const struct rpig *p, vec3 q);

/* What the patterns of a hit (slope) read of it: the centred-world hit
 * point and the surface normal there, unit, inverted for an inverse
 * object and turned to face the ray (POV-Ray's raw normal, before any
 * normal perturbation). */
struct pat_isect {
	vec3 P, N;
};

/* slope's raw value at the pattern-space point q (render/pattern_hit.c) */
double pattern_slope(const struct slope_params *s, vec3 q, const struct pat_isect *x);

#endif
