/* noise.h - POV-Ray 3.7's lattice noise and turbulence (POVRAY_FACTS 6.7).
 *
 * The same algorithm as POV-Ray's OriNoise/OriDNoise (generators 1 and 2)
 * so that bozo, granite, wood and the other noise patterns give POV-Ray's
 * pictures.  Its tables are built by render_tables_init() (render/tables.h,
 * which render_frame runs). */
#ifndef STRAHL_RENDER_NOISE_H
#define STRAHL_RENDER_NOISE_H

#include <stddef.h>

#include "math/vec.h"

#define NOISE_RTABLE_N 267

/* POV-Ray's RTable (even slots only), see noise_tables.c. */
extern const double noise_rtable[NOISE_RTABLE_N];

#define NOISE_HASH_N 4096   /* the hash permutation, stored twice in a row */
#define NOISE_SOLID_N 2048  /* generator 3's gradients */
#define NOISE_PRAND_N 32768 /* POV-Ray's pattern random sequence */

extern unsigned short noise_hash[2 * NOISE_HASH_N];
extern int noise_solid_perm[2 * (NOISE_SOLID_N + 1)];
extern vec3 noise_solid_grad[2 * (NOISE_SOLID_N + 1)];
extern double noise_prand[NOISE_PRAND_N];

/* The wave sources of ripples and waves (unit vectors) and their
 * frequencies, built by render_tables_init (render/tables.h); as many as
 * rform.h's NORMAL_MAX_WAVES. */
#define NOISE_MAX_WAVES 1000
extern vec3 normal_waves_src[NOISE_MAX_WAVES];
extern double normal_waves_freq[NOISE_MAX_WAVES];

/* Turbulence parameters: octaves 1..10, omega, lambda. */
struct noise_turb {
	int octaves;
	double omega, lambda;
};

/* Scalar noise in [0,1] at p.  gen 1: original range mapping (sum + 0.5);
 * gen 2: range-corrected (POV-Ray's default); gen 3: Perlin's gradient
 * noise (POV-Ray's SolidNoise, its tables generated at start-up). */
double noise_value(vec3 p, int gen);

/* POV-Ray's hash of an integer lattice cell (Hash3d): 0..4095. */
int noise_hash3(int x, int y, int z);

/* POV-Ray's fixed table of 32768 uniform numbers in [0,1) (its pattern
 * random sequence: the Mersenne Twister mt19937 with its default seed),
 * indexed modulo the table size. */
double noise_pattern_rand(size_t i);

/* Vector noise (POV-Ray's DNoise), each component roughly in [-1,1]. */
vec3 noise_dvec(vec3 p);

/* Scalar turbulence (POV-Ray's Turbulence()). */
double noise_turbulence(vec3 p, const struct noise_turb *t, int gen);

/* Vector turbulence (POV-Ray's DTurbulence()). */
vec3 noise_dturbulence(vec3 p, const struct noise_turb *t);

#endif
