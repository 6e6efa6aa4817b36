/* normal.h - POV-Ray 3.7's normal perturbation (normal { bumps ... }).
 *
 * normal_perturb() bends a layer's shading normal the way POV-Ray's
 * Perturb_Normal does: the normal goes into the normal's own space (through
 * its transform), is displaced there by bumps, dents, wrinkles, ripples,
 * waves or by the numerical gradient of any other pattern, and comes back
 * to the world, normalized. */
#ifndef STRAHL_RENDER_NORMAL_H
#define STRAHL_RENDER_NORMAL_H

#include "lower/rform.h"

/* The wave sources of ripples and waves are render/noise.h's
 * normal_waves_src and normal_waves_freq. */

/* The wave source i (unit vector) and its frequency, 0 <= i < NORMAL_MAX_WAVES. */
vec3 normal_wave_source(int i);
double normal_wave_frequency(int i);

/* The perturbed normal of layer normal n at the centred-world point P, for
 * the unit surface normal N facing the ray.  The result is unit length. */
vec3 normal_perturb(const struct rnormal *n, vec3 N, vec3 P);

#endif
