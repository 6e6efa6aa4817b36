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
struct hit;

struct pat_isect {
	vec3 P, N;
	vec3 D;              /* the ray's direction (aoi) */
	const struct hit *h; /* the hit, for uv_mapping (NULL: none) */
	vec3 origin;         /* the world position of the centred origin */
};

/* The hit's uv coordinates <u, v, 0> (render/shape_uv.c): a mesh's
 * uv_vectors, else the world hit point's x and y (POV-Ray's default). */
vec3 shape_uv(const struct pat_isect *x);

/* the object pattern's raw value: 1 inside its object, else 0 */
double pattern_object(const struct rpig *p, vec3 q);

/* aoi's raw value: the angle between the ray and the normal, over pi */
double pattern_aoi(const struct pat_isect *x);

/* slope's raw value at the pattern-space point q (render/pattern_hit.c) */
double pattern_slope(const struct slope_params *s, vec3 q, const struct pat_isect *x);

#endif
