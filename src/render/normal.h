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

/* POV-Ray's number_of_waves default: the wave sources of ripples and waves;
 * global_settings number_of_waves may ask for up to NORMAL_MAX_WAVES. */
#define NORMAL_NWAVES 10
#define NORMAL_MAX_WAVES 1000

/* Build the wave sources (POV-Ray's Initialize_Waves).  Idempotent, not
 * thread-safe: lowering calls it before rendering starts. */
void normal_init(void);

/* The wave source i (unit vector) and its frequency, 0 <= i < NORMAL_MAX_WAVES. */
vec3 normal_wave_source(int i);
double normal_wave_frequency(int i);

/* The perturbed normal of layer normal n at the centred-world point P, for
 * the unit surface normal N facing the ray.  The result is unit length. */
vec3 normal_perturb(const struct rnormal *n, vec3 N, vec3 P);

#endif
