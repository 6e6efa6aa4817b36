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
	memset(k->hm_max, 0, sizeof k->hm_max);
}

void rad_cache_free(struct rad_cache *k)
{
	free(k->s);
	free(k->key);
	free(k->sub);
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

/* which quarter of cell c (of the size) v lies in, 0..3; monotonic in v */
static int part_of(double v, int64_t c, double size)
{
	double f = (v - (double)c * size) * (4 / size);
	return !(f >= 1) ? 0 : f >= 3 ? 3 : (int)f;
}

void rad_cache_add(struct rad_cache *k, const struct rad_sample *s, double radius)
{
	if (k->n == k->cap) {
		k->cap = k->cap ? k->cap * 2 : 256;
		k->s = xrealloc(k->s, k->cap * sizeof *k->s);
		k->key = xrealloc(k->key, k->cap * sizeof *k->key);
	}
	if (2 * (k->ncell + 1) > k->cellcap) {
		cells_grow(k);
		k->sub = xrealloc(k->sub, k->cellcap / 2 * 64 * sizeof *k->sub);
	}
	int level = level_of(k, radius);
	double size = ldexp(1.0, level);
	int64_t x = cell_coord(s->P.x, size), y = cell_coord(s->P.y, size), z = cell_coord(s->P.z, size);
	size_t i = cell_slot(k, x, y, z, s->depth, level);
	struct rad_cell *c = &k->cell[i];
	int idx = (int)k->n;
	k->s[k->n] = *s;
	struct rad_key *ky = &k->key[idx];
	ky->x = s->P.x;
	ky->y = s->P.y;
	ky->z = s->P.z;
	ky->hm = s->hm;
	if (c->head < 0) {
		c->ix = x;
		c->iy = y;
		c->iz = z;
		c->depth = (int16_t)s->depth;
		c->level = (int16_t)level;
		c->head = (int)k->ncell * 64;
		c->occ = 0;
		for (int b = 0; b < 64; b++)
			k->sub[c->head + b] = -1;
		k->ncell++;
	}
	int part = part_of(s->P.x, x, size) + 4 * part_of(s->P.y, y, size) + 16 * part_of(s->P.z, z, size);
	ky->next = k->sub[c->head + part];
	k->sub[c->head + part] = idx;
	c->occ |= 1ull << part;
	k->n++;
	k->levels[s->depth] |= 1ull << (level - k->base);
	double *hx = &k->hm_max[s->depth][level - k->base];
	if (s->hm > *hx)
		*hx = s->hm;
}

/* one sample's weight at P, N (0: not reusable), once it passed the
 * quick test of rad_cache_find: its point within hm eb of P */
static double sample_weight(const struct rad_sample *b, vec3 N, double eb, bool smooth, vec3 delta, double d2)
{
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

/* the bits of a cell's occ whose parts lie in lo..hi (0..3) on the axis
 * of stride 1 (x), 4 (y) or 16 (z): bits [stride lo, stride (hi + 1)) of
 * each run of 4 stride bits */
static uint64_t axis_mask(int lo, int hi, int stride)
{
	uint64_t run = (hi == 3 && stride == 16 ? 0 : 1ull << (stride * (hi + 1))) - (1ull << (stride * lo));
	return stride == 1 ? run * 0x1111111111111111ull : stride == 4 ? run * 0x0001000100010001ull : run;
}

/* a sample that passed, by its index (the cell's order: the newest first) */
struct rad_acc {
	int j;
	double w;
};

#define ACC_MAX 128

/* what a look-up adds up, and where it looks */
struct rad_look {
	vec3 P, N;
	double eb, h, size;
	bool smooth;
	double *sum, wsum;
	struct rad_acc buf[ACC_MAX], *acc;
	size_t nacc, cap;
};

static void acc_push(struct rad_look *L, int j, double w)
{
	if (L->nacc == L->cap) {
		struct rad_acc *a = xmalloc(2 * L->cap * sizeof *a);
		memcpy(a, L->acc, L->nacc * sizeof *a);
		if (L->acc != L->buf)
			free(L->acc);
		L->acc = a;
		L->cap *= 2;
	}
	L->acc[L->nacc++] = (struct rad_acc){ j, w };
}

static int acc_cmp(const void *a, const void *b)
{
	int x = ((const struct rad_acc *)a)->j, y = ((const struct rad_acc *)b)->j;
	return x < y ? 1 : x > y ? -1 : 0;
}

/* the samples of cell c near L->P, added in the cell's order (the newest
 * first) one by one, as a single walk of the cell would */
static void cell_sum(const struct rad_cache *k, const struct rad_cell *c, struct rad_look *L)
{
	const vec3 P = L->P;
	double h = L->h, size = L->size;
	uint64_t m = c->occ & axis_mask(part_of(P.x - h, c->ix, size), part_of(P.x + h, c->ix, size), 1) &
		     axis_mask(part_of(P.y - h, c->iy, size), part_of(P.y + h, c->iy, size), 4) &
		     axis_mask(part_of(P.z - h, c->iz, size), part_of(P.z + h, c->iz, size), 16);
	L->nacc = 0;
	while (m) {
		int part = __builtin_ctzll(m);
		m &= m - 1;
		for (int j = k->sub[c->head + part]; j >= 0; j = k->key[j].next) {
			const struct rad_key *ky = &k->key[j];
			vec3 delta = v3(P.x - ky->x, P.y - ky->y, P.z - ky->z);
			double d2 = v3_dot(delta, delta), quick = ky->hm * L->eb;
			if (!(d2 < quick * quick))
				continue;
			const struct rad_sample *b = &k->s[j];
			double w = sample_weight(b, L->N, L->eb, L->smooth && b->depth == 0, delta, d2);
			if (w != 0)
				acc_push(L, j, w);
		}
	}
	if (L->nacc > 1) {
		if (L->nacc > 48) {
			qsort(L->acc, L->nacc, sizeof *L->acc, acc_cmp);
		} else {
			for (size_t i = 1; i < L->nacc; i++)
				for (size_t t = i; t > 0 && L->acc[t - 1].j < L->acc[t].j; t--) {
					struct rad_acc x = L->acc[t];
					L->acc[t] = L->acc[t - 1];
					L->acc[t - 1] = x;
				}
		}
	}
	for (size_t i = 0; i < L->nacc; i++) {
		const struct rad_sample *b = &k->s[L->acc[i].j];
		double w = L->acc[i].w;
		/* POV-Ray's gradient is compiled out: the prediction is the
		 * sample's value */
		L->sum[0] += w * b->illum[0];
		L->sum[1] += w * b->illum[1];
		L->sum[2] += w * b->illum[2];
		L->wsum += w;
	}
}

double rad_cache_find(const struct rad_cache *k, vec3 P, vec3 N, int depth, double eb, bool smooth,
		      double sum[3])
{
	uint64_t lv = k->n ? k->levels[depth] : 0;
	if (!lv)
		return 0;
	struct rad_look L;
	L.P = P;
	L.N = N;
	L.eb = eb;
	L.smooth = smooth;
	L.sum = sum;
	L.wsum = 0;
	L.acc = L.buf;
	L.cap = ACC_MAX;
	while (lv) {
		int bit = __builtin_ctzll(lv);
		lv &= lv - 1;
		int level = bit + k->base;
		double size = ldexp(1.0, level), h = size / 2;
		/* a sample is seen within hm eb of its point: no farther cells */
		double reach = k->hm_max[depth][bit] * fabs(eb) * (1 + 1e-6);
		if (reach < h)
			h = reach;
		L.h = h;
		L.size = size;
		int64_t x0 = cell_coord(P.x - h, size), x1 = cell_coord(P.x + h, size);
		int64_t y0 = cell_coord(P.y - h, size), y1 = cell_coord(P.y + h, size);
		int64_t z0 = cell_coord(P.z - h, size), z1 = cell_coord(P.z + h, size);
		for (int64_t x = x0; x <= x1; x++)
			for (int64_t y = y0; y <= y1; y++)
				for (int64_t z = z0; z <= z1; z++) {
					const struct rad_cell *c = &k->cell[cell_slot(k, x, y, z, depth, level)];
					if (c->head >= 0)
						cell_sum(k, c, &L);
				}
	}
	if (L.acc != L.buf)
		free(L.acc);
	return L.wsum;
}
