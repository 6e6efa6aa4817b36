/* tables.c - the tracer's tables (tables.h), all drawn here, once.
 *
 * POV-Ray fills them at start-up from its 32-bit LCG (util/lcg.h): the
 * 4096-entry hash permutation (swap index bits 16..30 of the state modulo
 * the table size, from the last slot down); the jitter values are
 * POV-Ray's table (jitter_table.c); generator 3's gradients and permutation
 * from a stream seeded 1; the wave frequencies from one seeded -560851967.
 * The pattern random sequence is 32768 draws of the Mersenne Twister
 * mt19937 with its default seed. */
#include "render/tables.h"

#include <stdint.h>

#include "render/noise.h"
#include "render/normal.h"
#include "util/lcg.h"

double rt_jitter[RT_JITTER_N];

static int tables_ready;

static void hash_build(uint32_t *s)
{
	for (int i = 0; i < NOISE_HASH_N; i++)
		noise_hash[i] = (unsigned short)i;
	for (int i = NOISE_HASH_N - 1; i >= 0; i--) {
		int j = lcg_rand15(s) % NOISE_HASH_N;
		unsigned short t = noise_hash[i];
		noise_hash[i] = noise_hash[j];
		noise_hash[j] = t;
	}
	for (int i = 0; i < NOISE_HASH_N; i++)
		noise_hash[NOISE_HASH_N + i] = noise_hash[i];
}

/* the jitter values: POV-Ray's table (jitter_table.c), in double */
static void jitter_build(void)
{
	for (int i = 0; i < RT_JITTER_N; i++)
		rt_jitter[i] = rt_jitter_pov[i];
}

/* generator 3 (Perlin's gradient noise): gradients on the unit sphere and
 * a permutation */
static void solid_build(void)
{
	uint32_t seed = 1;
	const int N = NOISE_SOLID_N;
	for (int i = 0; i < N; i++) {
		double v[3], s;
		do {
			for (int j = 0; j < 3; j++)
				v[j] = (double)(lcg_rand15(&seed) % (N << 1) - N) / (double)N;
			s = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
		} while (s > 1.0 || s < 1.0e-5);
		s = 1.0 / sqrt(s);
		noise_solid_grad[i] = v3(v[0] * s, v[1] * s, v[2] * s);
	}
	for (int i = 0; i < N; i++)
		noise_solid_perm[i] = i;
	/* POV-Ray's shuffle starts at the (still zero) slot N and steps by
	 * two */
	noise_solid_perm[N] = 0;
	for (int i = N; i > 0; i -= 2) {
		int k = noise_solid_perm[i];
		int j = lcg_rand15(&seed) % N;
		noise_solid_perm[i] = noise_solid_perm[j];
		noise_solid_perm[j] = k;
	}
	for (int i = 0; i < N + 2; i++) {
		noise_solid_perm[N + i] = noise_solid_perm[i];
		noise_solid_grad[N + i] = noise_solid_grad[i];
	}
}

static void prand_build(void)
{
	/* the Mersenne Twister MT19937 (Matsumoto and Nishimura 1998) */
	static uint32_t mt[624];
	int idx = 624;
	mt[0] = 5489u;
	for (int i = 1; i < 624; i++)
		mt[i] = 1812433253u * (mt[i - 1] ^ (mt[i - 1] >> 30)) + (uint32_t)i;
	for (int k = 0; k < NOISE_PRAND_N; k++) {
		if (idx >= 624) {
			for (int i = 0; i < 624; i++) {
				uint32_t y = (mt[i] & 0x80000000u) | (mt[(i + 1) % 624] & 0x7fffffffu);
				mt[i] = mt[(i + 397) % 624] ^ (y >> 1) ^ ((y & 1u) ? 0x9908b0dfu : 0u);
			}
			idx = 0;
		}
		uint32_t y = mt[idx++];
		y ^= y >> 11;
		y ^= (y << 7) & 0x9d2c5680u;
		y ^= (y << 15) & 0xefc60000u;
		y ^= y >> 18;
		noise_prand[k] = (double)y / 4294967296.0;
	}
}

/* POV-Ray's Initialize_Waves: the sources are DNoise at (i, 0, 0),
 * normalized (so after the hash) */
static void waves_build(void)
{
	uint32_t r = (uint32_t)-560851967;
	for (int i = 0; i < NORMAL_MAX_WAVES; i++) {
		vec3 d = noise_dvec(v3((double)i, 0, 0));
		double l = v3_len(d);
		normal_waves_src[i] = l > 0 ? v3_scale(d, 1.0 / l) : d;
		normal_waves_freq[i] = (double)lcg_rand15(&r) * 0.000030518509476 + 0.01;
	}
}

/* 0: nothing built; 1: the hash and the jitter; 2: the noise tables too */
void render_tables_init(bool noise)
{
	int want = noise ? 2 : 1, ready;
#pragma omp atomic read
	ready = tables_ready;
	if (ready >= want)
		return;
#pragma omp critical(strahl_render_tables)
	{
		if (tables_ready < 1) {
			uint32_t s = 0;
			hash_build(&s);
			jitter_build();
		}
		if (want == 2 && tables_ready < 2) {
			solid_build();
			prand_build();
			waves_build();
		}
		if (tables_ready < want) {
#pragma omp atomic write
			tables_ready = want;
		}
	}
}
