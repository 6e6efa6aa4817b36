/* render_internal.h - render.c helpers exposed for the unit tests. */
#ifndef STRAHL_RENDER_RENDER_INTERNAL_H
#define STRAHL_RENDER_RENDER_INTERNAL_H

#include <stdbool.h>

#include "lower/rform.h"

/* render_tables_init(): render/tables.h */
/* Entry i (mod 4096) of the noise hash table. */
unsigned render_hash(int i);
/* Deterministic jitter in [-0.5, 0.5) for a sample at (x, y) pixel units. */
void render_jitter2d(double x, double y, double *jx, double *jy);
/* The camera ray (centred world) through continuous pixel coordinates
 * (px, py); the centre of pixel (col, row) is (col + 0.5, row + 0.5).
 * False where the projection has no ray (outside a fisheye's circle): the
 * sample is then transparent black, as in POV-Ray. */
bool render_camera_ray(const struct rform *rf, int W, int H, double px, double py, vec3 *ro,
		       vec3 *rd);

#endif
