/* tables.h - the tracer's fixed tables, built once, here
 * (render_tables_init, which render_frame calls), from POV-Ray's
 * generators: the noise hash permutation (also the jitter hash), the
 * jitter values, Perlin's gradients and permutation (noise generator 3),
 * the pattern random sequence (render/noise.h) and the wave sources of
 * ripples and waves (render/normal.h).  Read-only once built. */
#ifndef STRAHL_RENDER_TABLES_H
#define STRAHL_RENDER_TABLES_H

#include <stdbool.h>

#define RT_JITTER_N 256

/* the jitter values (the hash is noise.h's noise_hash), from POV-Ray's
 * table rt_jitter_pov (jitter_table.c) */
extern double rt_jitter[RT_JITTER_N];
extern const float rt_jitter_pov[RT_JITTER_N];

/* Build the tables a frame needs: the hash and the jitter always, and with
 * noise (a scene with FEAT_NOISE) Perlin's gradients, the pattern sequence
 * and the wave sources too; thread-safe, each built once per process. */
void render_tables_init(bool noise);

#endif
