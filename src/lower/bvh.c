/* bvh.c - bounding volume hierarchy: binned surface-area heuristic,
 * flattened 32-byte nodes with float bounds rounded outward. */
#include "lower/bvh.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "util/arena.h"
#include "util/team.h"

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

/* One item in list order (bvh.h): the partitions move whole records, so
 * the passes over a node's items read memory in sequence. */
#define bitem bvh_box

/* the centroid, as the binning has always computed it */
static inline vec3 cen_of(const struct bitem *t) { return v3_scale(v3_add(t->lo, t->hi), 0.5); }

struct bbuild {
	struct bitem *it;
	struct bvh_node *nodes;
	size_t nnodes;
	int par_depth; /* nodes above this depth build their halves as tasks */
	volatile sig_atomic_t *cancel; /* set: large nodes become leaves (the tree is thrown away) */
};

/* the fewest items whose halves are worth two tasks */
#define BVH_PAR_MIN 8192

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

/* The cost of visiting a node relative to testing one item, for the SAH:
 * a node's slab test costs about what a sphere test costs (both about 40
 * instructions), so splits must pay for the node they add. */
#ifndef BVH_TRAVERSE_COST
#define BVH_TRAVERSE_COST 1.0
#endif

/* depth bounds the traversal stacks (64 and 128 entries): past MAX_DEPTH
 * the list is halved by count, which keeps the tree balanced */
#define MAX_DEPTH 40

/* In-place growth of the accumulated box [lo, hi] by [a, b] (3 doubles
 * each).  The accumulator is never NaN, so x < acc ? x : acc (one minsd)
 * gives what v3_fmin(acc, x) gives: acc for a NaN x, and for equal values
 * the same number up to the sign of a zero, which no bound below sees. */
static inline void grow3(vec3 *lo, vec3 *hi, const vec3 *a, const vec3 *b)
{
	lo->x = a->x < lo->x ? a->x : lo->x;
	lo->y = a->y < lo->y ? a->y : lo->y;
	lo->z = a->z < lo->z ? a->z : lo->z;
	hi->x = b->x > hi->x ? b->x : hi->x;
	hi->y = b->y > hi->y ? b->y : hi->y;
	hi->z = b->z > hi->z ? b->z : hi->z;
}

/* The bin of centre c: 0 for a NaN or a value below the first (the bin
 * the conversion of a NaN, INT_MIN, has always ended in), clamped before
 * the conversion, which is undefined for a NaN. */
static inline int bin_of(double c, double cmin, double sc)
{
	double x = (c - cmin) * sc;
	if (!(x >= 0))
		return 0;
	if (x >= NBINS)
		return NBINS - 1;
	return (int)x;
}

/* as v3_min/v3_max, for boxes that are never NaN (see grow3) */
static inline struct bb bb_grow(struct bb a, vec3 lo, vec3 hi)
{
	grow3(&a.lo, &a.hi, &lo, &hi);
	return a;
}

/* The binned SAH split of items [first, first + count) (bounds box, their
 * centres' bounds cb): its axis, or -1 when no split beats a leaf; *bin:
 * the last bin on the left. */
static int best_split(const struct bbuild *B, size_t first, size_t count, int depth, struct bb box,
		      struct bb cb, int *bin)
{
	/* bin all candidate axes in one pass over the items */
	bool active[3];
	double cmin3[3], sc3[3];
	struct bb bin3[3][NBINS];
	size_t cnt3[3][NBINS];
	for (int ax = 0; ax < 3; ax++) {
		double cmin = v3_comp(cb.lo, ax), cmax = v3_comp(cb.hi, ax);
		active[ax] = depth < MAX_DEPTH && cmax > cmin;
		cmin3[ax] = cmin;
		sc3[ax] = active[ax] ? NBINS / (cmax - cmin) : 0;
		for (int b = 0; b < NBINS; b++) {
			cnt3[ax][b] = 0;
			bin3[ax][b] = bb_empty();
		}
	}
	/* one pass per active axis: each a tight loop with the axis fixed
	 * (the same bins, in the same order, as one pass over all three) */
	for (int ax = 0; ax < 3; ax++) {
		if (!active[ax])
			continue;
		struct bb *bins = bin3[ax];
		size_t *cnt = cnt3[ax];
		double cmin = cmin3[ax], sc = sc3[ax];
		const struct bitem *t = &B->it[first], *end = t + count;
		switch (ax) {
#define BIN_PASS(X)                                                                     \
	for (; t < end; t++) {                                                          \
		int b = bin_of((t->lo.X + t->hi.X) * 0.5, cmin, sc);                   \
		cnt[b]++;                                                               \
		grow3(&bins[b].lo, &bins[b].hi, &t->lo, &t->hi);                        \
	}                                                                               \
	break;
		case 0: BIN_PASS(x)
		case 1: BIN_PASS(y)
		default: BIN_PASS(z)
#undef BIN_PASS
		}
	}
	int best_axis = -1;
	int best_bin = 0;
	double best_cost = (double)count * bb_area(box);
	for (int ax = 0; ax < 3; ax++) {
		if (!active[ax])
			continue;
		const struct bb *bins = bin3[ax];
		size_t *cnt = cnt3[ax];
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
			double cost = BVH_TRAVERSE_COST * bb_area(box) + (double)n * bb_area(acc) +
				      (double)rcnt[b + 1] * rarea[b + 1];
			if (cost < best_cost) {
				best_cost = cost;
				best_axis = ax;
				best_bin = b;
			}
		}
	}
	*bin = best_bin;
	return best_axis;
}

/* The bounds of items [first, first + count): box and centres (cb). */
static void span_of(const struct bbuild *B, size_t first, size_t count, struct bb *box, struct bb *cb)
{
	*box = bb_empty();
	*cb = bb_empty();
	for (size_t i = first; i < first + count; i++) {
		const struct bitem *t = &B->it[i];
		grow3(&box->lo, &box->hi, &t->lo, &t->hi);
		vec3 c = cen_of(t);
		grow3(&cb->lo, &cb->hi, &c, &c);
	}
}

/* Partition the items by the split (axis, bin); returns the left count
 * (the middle when the split does not divide them).  kid: the two sides'
 * boxes and centre bounds (left box, left centres, right box, right
 * centres), gathered as each item is placed; *known false when the list
 * was halved instead (then they are not set). */
static size_t partition(struct bbuild *B, size_t first, size_t count, struct bb cb, int axis,
			int bin, struct bb kid[4], bool *known)
{
	size_t mid;
	*known = false;
	if (axis < 0) {
		/* no useful split (or too deep): halve the list */
		mid = count / 2;
	} else if (v3_comp(cb.hi, axis) > v3_comp(cb.lo, axis)) {
		double cmin = v3_comp(cb.lo, axis), cmax = v3_comp(cb.hi, axis);
		double sc = NBINS / (cmax - cmin);
		size_t i = first, j = first + count;
		for (int k = 0; k < 4; k++)
			kid[k] = bb_empty();
		while (i < j) {
			const struct bitem *t = &B->it[i];
			vec3 cv = cen_of(t);
			double c = v3_comp(cv, axis);
			int b = bin_of(c, cmin, sc);
			struct bb *side = kid;
			if (b <= bin) {
				i++;
			} else {
				j--;
				struct bitem tt = B->it[i];
				B->it[i] = B->it[j];
				B->it[j] = tt;
				t = &B->it[j];
				side = kid + 2;
			}
			grow3(&side[0].lo, &side[0].hi, &t->lo, &t->hi);
			grow3(&side[1].lo, &side[1].hi, &cv, &cv);
		}
		mid = i - first;
		if (mid == 0 || mid == count)
			mid = count / 2;
		else
			*known = true;
	} else {
		mid = count / 2;
	}
	return mid;
}

static uint32_t build_rec(struct bbuild *B, size_t first, size_t count, int depth, const struct bb *bounds);

/* Both halves as tasks, each into its own nodes, then appended in the
 * serial order: the same tree, node for node.  Returns the right child.
 * kid: the halves' bounds (build_rec's), NULL: not known. */
static uint32_t build_halves_par(struct bbuild *B, size_t first, size_t count, size_t mid, int depth,
				 const struct bb *kid)
{
	uint32_t right;
	struct bbuild S[2];
	size_t f2[2] = { first, first + mid }, c2[2] = { mid, count - mid };
	for (int k = 0; k < 2; k++) {
		S[k].it = B->it;
		S[k].nodes = xmalloc(2 * c2[k] * sizeof *S[k].nodes);
		S[k].nnodes = 0;
		S[k].par_depth = B->par_depth;
		S[k].cancel = B->cancel;
	}
	for (int k = 0; k < 2; k++) {
		struct bbuild *Sk = &S[k];
		size_t fk = f2[k], ck = c2[k];
		const struct bb *bk = kid ? kid + 2 * k : NULL;
#pragma omp task firstprivate(Sk, fk, ck, depth, bk)
		build_rec(Sk, fk, ck, depth + 1, bk);
	}
#pragma omp taskwait
	right = 0;
	for (int k = 0; k < 2; k++) {
		uint32_t base = (uint32_t)B->nnodes;
		if (k == 1)
			right = base;
		for (size_t i = 0; i < S[k].nnodes; i++) {
			struct bvh_node n2 = S[k].nodes[i];
			if (n2.count <= 0)
				n2.off += (int32_t)base; /* an inner node's right child */
			B->nodes[B->nnodes++] = n2;
		}
		free(S[k].nodes);
	}
	return right;
}

/* bounds: the items' box and centre bounds (span_of's), NULL: not known */
static uint32_t build_rec(struct bbuild *B, size_t first, size_t count, int depth, const struct bb *bounds)
{
	uint32_t me = (uint32_t)B->nnodes++;
	struct bb box, cb;
	if (bounds) {
		box = bounds[0];
		cb = bounds[1];
	} else {
		span_of(B, first, count, &box, &cb);
	}
	struct bvh_node *nd = &B->nodes[me];
	nd->lo[0] = f_down(box.lo.x);
	nd->lo[1] = f_down(box.lo.y);
	nd->lo[2] = f_down(box.lo.z);
	nd->hi[0] = f_up(box.hi.x);
	nd->hi[1] = f_up(box.hi.y);
	nd->hi[2] = f_up(box.hi.z);
	if (count <= 2 || (count >= 4096 && B->cancel && *B->cancel)) {
		nd->off = (int32_t)first;
		nd->count = (int32_t)count;
		return me;
	}
	int best_bin;
	int best_axis = best_split(B, first, count, depth, box, cb, &best_bin);
	if (best_axis < 0 && count <= 8 && depth < MAX_DEPTH + 8) {
		nd->off = (int32_t)first;
		nd->count = (int32_t)count;
		return me;
	}
	struct bb kid[4];
	bool known;
	size_t mid = partition(B, first, count, cb, best_axis, best_bin, kid, &known);
	if (best_axis < 0)
		best_axis = 0;
	uint32_t right;
	if (B->par_depth > depth && count >= BVH_PAR_MIN) {
		right = build_halves_par(B, first, count, mid, depth, known ? kid : NULL);
	} else {
		build_rec(B, first, mid, depth + 1, known ? kid : NULL);
		right = build_rec(B, first + mid, count - mid, depth + 1, known ? kid + 2 : NULL);
	}
	nd = &B->nodes[me];
	nd->off = (int32_t)right;
	nd->count = -best_axis;
	return me;
}

void bvh_build(struct bvh *b, void *arena, size_t n, const vec3 *lo, const vec3 *hi)
{
	bvh_build_mt(b, arena, n, lo, hi, 1);
}

void bvh_build_mt(struct bvh *b, void *arena, size_t n, const vec3 *lo, const vec3 *hi,
		  int threads)
{
	struct bvh_box *it = xmalloc((n ? n : 1) * sizeof *it);
	for (size_t i = 0; i < n; i++) {
		it[i].lo = lo[i];
		it[i].hi = hi[i];
		it[i].id = (uint32_t)i;
	}
	bvh_build_boxes(b, arena, n, it, threads);
}

void bvh_build_boxes(struct bvh *b, void *arena, size_t n, struct bvh_box *boxes, int threads)
{
	bvh_build_boxes_cancel(b, arena, n, boxes, threads, NULL);
}

void bvh_build_boxes_cancel(struct bvh *b, void *arena, size_t n, struct bvh_box *boxes, int threads,
			    volatile sig_atomic_t *cancel)
{
	memset(b, 0, sizeof *b);
	if (n == 0) {
		free(boxes);
		return;
	}
	struct bbuild B;
	B.it = boxes;
	/* at most 2n - 1 nodes while building; the arena keeps only those used */
	B.nodes = xmalloc(2 * n * sizeof *B.nodes);
	B.nnodes = 0;
	B.par_depth = 0;
	B.cancel = cancel;
	if (threads > 1 && n >= 2 * BVH_PAR_MIN) {
		/* a few levels of tasks: enough halves to keep the threads busy */
		B.par_depth = 1;
		while ((1 << B.par_depth) < 4 * threads && B.par_depth < 8)
			B.par_depth++;
		team_starting(true);
#pragma omp parallel num_threads(threads)
		{
			team_starting(false);
#pragma omp single
			build_rec(&B, 0, n, 0, NULL);
		}
	} else {
		build_rec(&B, 0, n, 0, NULL);
	}
	uint32_t *idx = arena ? arena_alloc(arena, n * sizeof *idx) : xmalloc(n * sizeof *idx);
	for (size_t i = 0; i < n; i++)
		idx[i] = B.it[i].id;
	free(B.it);
	if (arena) {
		b->nodes = arena_alloc(arena, B.nnodes * sizeof *b->nodes);
		memcpy(b->nodes, B.nodes, B.nnodes * sizeof *b->nodes);
		free(B.nodes);
	} else {
		/* no second copy of the nodes: the build's, cut to size */
		b->nodes = xrealloc(B.nodes, B.nnodes * sizeof *b->nodes);
	}
	b->nnodes = B.nnodes;
	b->items = idx;
	b->nitems = n;
}

