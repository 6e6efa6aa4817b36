/* bvh.c - bounding volume hierarchy: binned surface-area heuristic,
 * flattened 32-byte nodes with float bounds rounded outward. */
#include "lower/bvh.h"

#include <math.h>
#include <string.h>

#include "util/arena.h"

struct bb {
	vec3 lo, hi;
};

static double bb_area(struct bb b)
{
	vec3 e = v3_sub(b.hi, b.lo);
	if (!(e.x >= 0))
		return 0;
	return e.x * (e.y + e.z) + e.y * e.z;
}

static struct bb bb_empty(void)
{
	struct bb b = { v3(INFINITY, INFINITY, INFINITY), v3(-INFINITY, -INFINITY, -INFINITY) };
	return b;
}

static struct bb bb_grow(struct bb a, vec3 lo, vec3 hi)
{
	a.lo = v3_min(a.lo, lo);
	a.hi = v3_max(a.hi, hi);
	return a;
}

struct bbuild {
	const vec3 *lo, *hi;
	uint32_t *idx;
	struct bvh_node *nodes;
	size_t nnodes;
};

/* Float bounds strictly outside the double ones: a ray parallel to a face
 * of an object, on that face, is then strictly inside the node's slab and
 * never meets the 0 * (huge reciprocal) = 0 far bound of shape_slab. */
static float f_down(double x)
{
	float f = (float)x;
	if (!((double)f < x))
		f = nextafterf(f, -INFINITY);
	return f;
}

static float f_up(double x)
{
	float f = (float)x;
	if (!((double)f > x))
		f = nextafterf(f, INFINITY);
	return f;
}

#define NBINS 16

/* depth bounds the traversal stacks (64 and 128 entries): past MAX_DEPTH
 * the list is halved by count, which keeps the tree balanced */
#define MAX_DEPTH 40

static uint32_t build_rec(struct bbuild *B, size_t first, size_t count, int depth)
{
	uint32_t me = (uint32_t)B->nnodes++;
	struct bb box = bb_empty(), cb = bb_empty();
	for (size_t i = first; i < first + count; i++) {
		uint32_t k = B->idx[i];
		box = bb_grow(box, B->lo[k], B->hi[k]);
		vec3 c = v3_scale(v3_add(B->lo[k], B->hi[k]), 0.5);
		cb = bb_grow(cb, c, c);
	}
	struct bvh_node *nd = &B->nodes[me];
	nd->lo[0] = f_down(box.lo.x);
	nd->lo[1] = f_down(box.lo.y);
	nd->lo[2] = f_down(box.lo.z);
	nd->hi[0] = f_up(box.hi.x);
	nd->hi[1] = f_up(box.hi.y);
	nd->hi[2] = f_up(box.hi.z);
	if (count <= 2) {
		nd->off = (int32_t)first;
		nd->count = (int32_t)count;
		return me;
	}
	int best_axis = -1;
	int best_bin = 0;
	double best_cost = (double)count * bb_area(box);
	for (int ax = 0; ax < 3 && depth < MAX_DEPTH; ax++) {
		double cmin = v3_comp(cb.lo, ax), cmax = v3_comp(cb.hi, ax);
		if (!(cmax > cmin))
			continue;
		struct bb bins[NBINS];
		size_t cnt[NBINS] = { 0 };
		for (int b = 0; b < NBINS; b++)
			bins[b] = bb_empty();
		double sc = NBINS / (cmax - cmin);
		for (size_t i = first; i < first + count; i++) {
			uint32_t k = B->idx[i];
			double c = 0.5 * (v3_comp(B->lo[k], ax) + v3_comp(B->hi[k], ax));
			int b = (int)((c - cmin) * sc);
			if (b >= NBINS)
				b = NBINS - 1;
			if (b < 0)
				b = 0;
			cnt[b]++;
			bins[b] = bb_grow(bins[b], B->lo[k], B->hi[k]);
		}
		double rarea[NBINS];
		size_t rcnt[NBINS];
		struct bb acc = bb_empty();
		size_t n = 0;
		for (int b = NBINS - 1; b > 0; b--) {
			acc = bb_grow(acc, bins[b].lo, bins[b].hi);
			n += cnt[b];
			rarea[b] = bb_area(acc);
			rcnt[b] = n;
		}
		acc = bb_empty();
		n = 0;
		for (int b = 0; b < NBINS - 1; b++) {
			acc = bb_grow(acc, bins[b].lo, bins[b].hi);
			n += cnt[b];
			if (n == 0 || rcnt[b + 1] == 0)
				continue;
			double cost = 0.125 * bb_area(box) + (double)n * bb_area(acc) +
				      (double)rcnt[b + 1] * rarea[b + 1];
			if (cost < best_cost) {
				best_cost = cost;
				best_axis = ax;
				best_bin = b;
			}
		}
	}
	if (best_axis < 0) {
		if (count <= 8 && depth < MAX_DEPTH + 8) {
			nd->off = (int32_t)first;
			nd->count = (int32_t)count;
			return me;
		}
	}
	size_t mid;
	if (best_axis < 0) {
		/* no useful split (or too deep): halve the list */
		best_axis = 0;
		mid = count / 2;
	} else if (v3_comp(cb.hi, best_axis) > v3_comp(cb.lo, best_axis)) {
		double cmin = v3_comp(cb.lo, best_axis), cmax = v3_comp(cb.hi, best_axis);
		double sc = NBINS / (cmax - cmin);
		size_t i = first, j = first + count;
		while (i < j) {
			uint32_t k = B->idx[i];
			double c = 0.5 * (v3_comp(B->lo[k], best_axis) + v3_comp(B->hi[k], best_axis));
			int b = (int)((c - cmin) * sc);
			if (b >= NBINS)
				b = NBINS - 1;
			if (b <= best_bin) {
				i++;
			} else {
				j--;
				B->idx[i] = B->idx[j];
				B->idx[j] = k;
			}
		}
		mid = i - first;
		if (mid == 0 || mid == count)
			mid = count / 2;
	} else {
		mid = count / 2;
	}
	build_rec(B, first, mid, depth + 1);
	uint32_t right = build_rec(B, first + mid, count - mid, depth + 1);
	nd = &B->nodes[me];
	nd->off = (int32_t)right;
	nd->count = -best_axis;
	return me;
}

void bvh_build(struct bvh *b, void *arena, size_t n, const vec3 *lo, const vec3 *hi)
{
	memset(b, 0, sizeof *b);
	if (n == 0)
		return;
	struct bbuild B;
	B.lo = lo;
	B.hi = hi;
	B.idx = arena_alloc(arena, n * sizeof *B.idx);
	for (size_t i = 0; i < n; i++)
		B.idx[i] = (uint32_t)i;
	B.nodes = arena_alloc(arena, 2 * n * sizeof *B.nodes);
	B.nnodes = 0;
	build_rec(&B, 0, n, 0);
	b->nodes = B.nodes;
	b->nnodes = B.nnodes;
	b->items = B.idx;
	b->nitems = n;
}

