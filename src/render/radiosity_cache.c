/* radiosity_cache.c - radiosity's sample cache: samples filed in a grid of
 * cells whose size follows each sample's reach, and the weighted average of
 * the samples a point may reuse (after POV-Ray's radiosity.cpp,
 * AverageNearBlock: Ward's error measure, the nearest-surface shrink, the
 * in-front test and the smooth weighting of the final pass). */
#include "render/radiosity.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/arena.h"

#define IN_FRONT_LIMIT (-0.05)
#define AVG_NEAR_EPSILON 0.000001 /* of the sample's mean distance (POV-Ray: absolute) */
#define WEIGHT_EPSILON 0.001
#define LEVEL_SPAN 64 /* levels in a mask: base .. base + 63 */

void rad_cache_clear(struct rad_cache *k)
{
	k->n = 0;
	k->ncell = 0;
	for (size_t i = 0; i < k->cellcap; i++)
		k->cell[i].head = -1;
	memset(k->levels, 0, sizeof k->levels);
	k->based = false;
}

void rad_cache_free(struct rad_cache *k)
{
	free(k->s);
	free(k->next);
	free(k->cell);
	memset(k, 0, sizeof *k);
}

static uint64_t cell_hash(int64_t x, int64_t y, int64_t z, int depth, int level)
{
	uint64_t h = (uint64_t)x * 0x9E3779B97F4A7C15ull;
	h ^= (uint64_t)y * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
	h ^= (uint64_t)z * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
	h ^= (uint64_t)(depth * 131 + level) * 0x27D4EB2F165667C5ull;
	h ^= h >> 29;
	return h;
}

/* the slot of the cell, or the empty slot where it belongs */
static size_t cell_slot(const struct rad_cache *k, int64_t x, int64_t y, int64_t z, int depth, int level)
{
	size_t m = k->cellcap - 1, i = (size_t)cell_hash(x, y, z, depth, level) & m;
	for (;;) {
		const struct rad_cell *c = &k->cell[i];
		if (c->head < 0 || (c->ix == x && c->iy == y && c->iz == z && c->depth == depth && c->level == level))
			return i;
		i = (i + 1) & m;
	}
}

static void cells_grow(struct rad_cache *k)
{
	struct rad_cell *old = k->cell;
	size_t oldcap = k->cellcap;
	k->cellcap = oldcap ? oldcap * 2 : 256;
	k->cell = xmalloc(k->cellcap * sizeof *k->cell);
	for (size_t i = 0; i < k->cellcap; i++)
		k->cell[i].head = -1;
	for (size_t i = 0; i < oldcap; i++) {
		const struct rad_cell *c = &old[i];
		if (c->head >= 0)
			k->cell[cell_slot(k, c->ix, c->iy, c->iz, c->depth, c->level)] = *c;
	}
	free(old);
}

/* the level of a sample of radius r: 2r < 2^level, within the masks'
 * levels (a radius below them gets a larger cell: still found) */
static int level_of(struct rad_cache *k, double r)
{
	int e = 0;
	bool finite = r > 0 && isfinite(r);
	if (finite)
		(void)frexp(2 * r, &e);
	if (!k->based) {
		/* the first sample sets the masks' range around its own level */
		k->base = finite ? e - LEVEL_SPAN / 2 : -LEVEL_SPAN / 2;
		k->based = true;
	}
	if (!(r > 0))
		return k->base;
	if (!finite)
		return k->base + LEVEL_SPAN - 1;
	return e < k->base ? k->base : e > k->base + LEVEL_SPAN - 1 ? k->base + LEVEL_SPAN - 1 : e;
}

static int64_t cell_coord(double v, double size)
{
	double c = floor(v / size);
	if (c > 4e18)
		return (int64_t)4e18;
	if (c < -4e18)
		return -(int64_t)4e18;
	return (int64_t)c;
}

void rad_cache_add(struct rad_cache *k, const struct rad_sample *s, double radius)
{
	if (k->n == k->cap) {
		k->cap = k->cap ? k->cap * 2 : 256;
		k->s = xrealloc(k->s, k->cap * sizeof *k->s);
		k->next = xrealloc(k->next, k->cap * sizeof *k->next);
	}
	if (2 * (k->ncell + 1) > k->cellcap)
		cells_grow(k);
	int level = level_of(k, radius);
	double size = ldexp(1.0, level);
	int64_t x = cell_coord(s->P.x, size), y = cell_coord(s->P.y, size), z = cell_coord(s->P.z, size);
	size_t i = cell_slot(k, x, y, z, s->depth, level);
	struct rad_cell *c = &k->cell[i];
	int idx = (int)k->n;
	k->s[k->n] = *s;
	if (c->head < 0) {
		c->ix = x;
		c->iy = y;
		c->iz = z;
		c->depth = (int16_t)s->depth;
		c->level = (int16_t)level;
		k->next[idx] = -1;
		k->ncell++;
	} else {
		k->next[idx] = c->head;
	}
	c->head = idx;
	k->n++;
	k->levels[s->depth] |= 1ull << (level - k->base);
}

/* one sample's weight at P, N (0: not reusable) */
static double sample_weight(const struct rad_sample *b, vec3 P, vec3 N, double eb, bool smooth)
{
	vec3 delta = v3_sub(P, b->P);
	double d2 = v3_dot(delta, delta), quick = b->hm * eb;
	if (!(d2 < quick * quick))
		return 0;
	double dist = sqrt(d2), ri = b->hm;
	bool apart = dist > AVG_NEAR_EPSILON * b->hm;
	vec3 du = v3(0, 0, 0);
	if (apart) {
		du = v3_scale(delta, 1.0 / dist);
		double cn = v3_dot(b->near_dir, du);
		if (cn > 0)
			ri = cn * b->nearest + (1 - cn) * ri;
	}
	if (!(dist < ri * eb))
		return 0;
	double err = dist / ri + 2.0 * sqrt(fabs(1.0 - v3_dot(N, b->N)));
	if (!(err < eb))
		return 0;
	double in_front = 1;
	if (apart) {
		vec3 half = v3_add(N, b->N);
		double hl = v3_len(half);
		in_front = hl > 0 ? v3_dot(du, half) / hl : 0;
	}
	if (!(in_front > IN_FRONT_LIMIT))
		return 0;
	double t = err / eb, w;
	if (!smooth)
		w = 1 - t;
	else if (t < 0.5)
		w = 1 - (2 * t) * (2 * t) / 2;
	else
		w = (2 * (1 - t)) * (2 * (1 - t)) / 2;
	if (in_front <= 0)
		w *= 1 - in_front / IN_FRONT_LIMIT;
	if (!(w > WEIGHT_EPSILON))
		return 0;
	return w * b->quality;
}

double rad_cache_find(const struct rad_cache *k, vec3 P, vec3 N, int depth, double eb, bool smooth,
		      double sum[3])
{
	double wsum = 0;
	uint64_t lv = k->n ? k->levels[depth] : 0;
	while (lv) {
		int bit = __builtin_ctzll(lv);
		lv &= lv - 1;
		int level = bit + k->base;
		double size = ldexp(1.0, level), h = size / 2;
		int64_t x0 = cell_coord(P.x - h, size), x1 = cell_coord(P.x + h, size);
		int64_t y0 = cell_coord(P.y - h, size), y1 = cell_coord(P.y + h, size);
		int64_t z0 = cell_coord(P.z - h, size), z1 = cell_coord(P.z + h, size);
		for (int64_t x = x0; x <= x1; x++)
			for (int64_t y = y0; y <= y1; y++)
				for (int64_t z = z0; z <= z1; z++) {
					size_t i = cell_slot(k, x, y, z, depth, level);
					for (int j = k->cell[i].head; j >= 0; j = k->next[j]) {
						const struct rad_sample *b = &k->s[j];
						double w = sample_weight(b, P, N, eb, smooth && b->depth == 0);
						if (w == 0)
							continue;
						/* POV-Ray's gradient is compiled out: the
						 * prediction is the sample's value */
						sum[0] += w * b->illum[0];
						sum[1] += w * b->illum[1];
						sum[2] += w * b->illum[2];
						wsum += w;
					}
				}
	}
	return wsum;
}
