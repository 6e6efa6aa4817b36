/* pattern.h - the later patterns (brick, cells, the fractals, waves,
 * ripples, bumps, dents, quilted; pigment_pattern is pigment.c's). */
#ifndef STRAHL_RENDER_PATTERN_H
#define STRAHL_RENDER_PATTERN_H

#include "lower/rform.h"

/* The raw value of p's pattern (a kind from PAT_BRICK on) at the
 * pattern-space point q, before frequency, phase and wave. */
double pattern_value(const struct rpig *p, vec3 q);

#endif
