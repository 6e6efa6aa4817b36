/* mesh.c - the 4-wide BVH of a triangle mesh (lower/rform_mesh.h).
 *
 * A binary tree first, by the binned surface-area heuristic over the
 * triangles' float boxes (each rounded outward from the triangle's double
 * bounds) and their centres, its upper levels built as OpenMP tasks; then
 * collapsed into nodes of four children, each node taking the two children
 * of its binary node and splitting the largest of them until it has four.
 * The tree depends only on the triangles: the same for any number of
 * threads (the tasks only change where a binary node is stored, and the
 * collapse walks the tree by its shape). */
#include "lower/mesh.h"

#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "util/arena.h"
#include "util/team.h"

#ifdef __SSE2__
#include <emmintrin.h>
#endif

/* one triangle while building: its box and its index in the mesh */
struct prim {
	float lo[3];
	uint32_t id;
	float hi[3];
	float pad; /* 0: lo and hi load as 4 floats each */
};

/* a binary node: left < 0: the leaf of prims [first, first + count) */
struct bnode {
	float lo[3], hi[3];
	uint32_t first, count;
	int32_t left, right;
};

struct build {
	struct prim *p;
	struct bnode *nodes;
	size_t nnodes; /* taken two at a time (atomically under tasks) */
	int par_depth; /* nodes above this depth build their halves as tasks */
};

#define NBINS 16
#define PAR_MIN 4096    /* the fewest triangles whose halves are worth two tasks */
#define SAH_DEPTH 48    /* below it, lists are halved by count: the depth stays bounded */
#define COST_NODE 1.0   /* a node visit against one triangle test, for the SAH */

/* the float next to f towards -inf / +inf (f not NaN) */
static float next_dn(float f)
{
	uint32_t u;
	if (f == -INFINITY)
		return f;
	memcpy(&u, &f, sizeof u);
	if (f == 0)
		u = 0x80000001u; /* the negative float nearest 0 */
	else
		u = f > 0 ? u - 1 : u + 1;
	memcpy(&f, &u, sizeof u);
	return f;
}

static float next_up(float f) { return -next_dn(-f); }

/* floats strictly outside x (as lower/bvh.c rounds: a ray on a face of a
 * triangle's box is strictly inside it) */
static float f_dn(double x)
{
	float f = (float)x;
	return (double)f < x ? f : next_dn(f);
}

static float f_up(double x)
{
	float f = (float)x;
	return (double)f > x ? f : next_up(f);
}


static double half_area(const float lo[3], const float hi[3])
{
	double x = (double)hi[0] - lo[0], y = (double)hi[1] - lo[1], z = (double)hi[2] - lo[2];
	if (!(x >= 0 && y >= 0 && z >= 0))
		return 0;
	return x * (y + z) + y * z;
}

/* 4 floats: an SSE register, or their scalar stand-in with the same
 * results (minps and maxps are a < b ? a : b and a > b ? a : b lane by
 * lane, the second operand for a NaN) */
#ifdef __SSE2__
typedef __m128 f4;
static inline f4 f4_load(const float *p) { return _mm_loadu_ps(p); }
static inline f4 f4_set1(float x) { return _mm_set1_ps(x); }
static inline f4 f4_min(f4 a, f4 b) { return _mm_min_ps(a, b); }
static inline f4 f4_max(f4 a, f4 b) { return _mm_max_ps(a, b); }
static inline void f4_store(float *p, f4 a) { _mm_storeu_ps(p, a); }
/* lo + hi in lanes 0-2, 0 in lane 3 (which holds the id's bits) */
static inline f4 f4_centre(f4 lo, f4 hi)
{
	return _mm_add_ps(_mm_and_ps(lo, _mm_castsi128_ps(_mm_setr_epi32(-1, -1, -1, 0))), hi);
}
/* the bins of centres c: (c - cmin) * sc clamped to [0, top], truncated */
static inline void f4_bins(f4 c, f4 cmin, f4 sc, f4 top, int32_t out[4])
{
	f4 x = _mm_mul_ps(_mm_sub_ps(c, cmin), sc);
	x = _mm_min_ps(_mm_max_ps(x, _mm_setzero_ps()), top); /* a NaN: max gives 0 */
	_mm_storeu_si128((__m128i *)(void *)out, _mm_cvttps_epi32(x));
}
#else
typedef struct { float v[4]; } f4;
static inline f4 f4_load(const float *p) { f4 r; memcpy(r.v, p, sizeof r.v); return r; }
static inline f4 f4_set1(float x) { f4 r = { { x, x, x, x } }; return r; }
static inline f4 f4_min(f4 a, f4 b)
{
	for (int i = 0; i < 4; i++)
		a.v[i] = a.v[i] < b.v[i] ? a.v[i] : b.v[i];
	return a;
}
static inline f4 f4_max(f4 a, f4 b)
{
	for (int i = 0; i < 4; i++)
		a.v[i] = a.v[i] > b.v[i] ? a.v[i] : b.v[i];
	return a;
}
static inline void f4_store(float *p, f4 a) { memcpy(p, a.v, sizeof a.v); }
static inline f4 f4_centre(f4 lo, f4 hi)
{
	for (int i = 0; i < 3; i++)
		lo.v[i] += hi.v[i];
	lo.v[3] = 0;
	return lo;
}
static inline void f4_bins(f4 c, f4 cmin, f4 sc, f4 top, int32_t out[4])
{
	for (int i = 0; i < 4; i++) {
		float x = (c.v[i] - cmin.v[i]) * sc.v[i];
		x = x > 0 ? x : 0;
		x = x < top.v[i] ? x : top.v[i];
		out[i] = (int32_t)x;
	}
}
#endif

#ifdef __SSE2__
/* ex ey + ey ez + ez ex of the box (0 when empty), in float: the SAH's
 * estimate needs no more */
static inline float half_area4(f4 lo, f4 hi)
{
	__m128 e = _mm_max_ps(_mm_sub_ps(hi, lo), _mm_setzero_ps());
	__m128 r = _mm_shuffle_ps(e, e, _MM_SHUFFLE(3, 0, 2, 1));
	__m128 m = _mm_mul_ps(e, r); /* ex ey, ey ez, ez ex, - */
	__m128 m1 = _mm_shuffle_ps(m, m, _MM_SHUFFLE(3, 3, 3, 1)), m2 = _mm_shuffle_ps(m, m, _MM_SHUFFLE(3, 3, 3, 2));
	return _mm_cvtss_f32(_mm_add_ss(_mm_add_ss(m, m1), m2));
}
#else
static inline float half_area4(f4 lo, f4 hi)
{
	float e[3];
	for (int i = 0; i < 3; i++) {
		e[i] = hi.v[i] - lo.v[i];
		e[i] = e[i] > 0 ? e[i] : 0;
	}
	return (e[0] * e[1] + e[1] * e[2]) + e[2] * e[0];
}
#endif

/* the bins of a node of n prims: fewer for small nodes, whose binning
 * would cost more than their prims */
static int nbins_of(uint32_t n) { return n >= 128 ? NBINS : n >= 16 ? 8 : 4; }

/* the bin of centre c on an axis (as f4_bins computes it, for one lane) */
static inline int bin_of(float c, float cmin, float sc, int nb)
{
	float x = (c - cmin) * sc;
	x = x > 0 ? x : 0;
	x = x < (float)(nb - 1) ? x : (float)(nb - 1);
	return (int)x;
}

/* The best SAH split of node nd (box nd->lo..hi, centres clo..chi): its
 * axis (-1: none beats a leaf, or no axis can be split), *bin the last bin
 * on the left. */
static int best_split(const struct build *B, const struct bnode *nd, const float clo[3],
		      const float chi[3], int *bin)
{
	int nb = nbins_of(nd->count);
	f4 blo[3][NBINS], bhi[3][NBINS];
	uint32_t cnt[3][NBINS];
	float sc[4] = { 0, 0, 0, 0 }, cm[4] = { clo[0], clo[1], clo[2], 0 };
	bool act[3];
	/* the axis along which the centres spread most (the first of equal
	 * ones): the others seldom split better and would triple the work */
	int wide = 0;
	for (int a = 1; a < 3; a++)
		if (chi[a] - clo[a] > chi[wide] - clo[wide])
			wide = a;
	for (int a = 0; a < 3; a++) {
		act[a] = a == wide && chi[a] > clo[a];
		sc[a] = act[a] ? (float)nb / (chi[a] - clo[a]) : 0;
		for (int b = 0; b < nb; b++) {
			blo[a][b] = f4_set1(INFINITY);
			bhi[a][b] = f4_set1(-INFINITY);
			cnt[a][b] = 0;
		}
	}
	const f4 cmin = f4_load(cm), s4 = f4_load(sc), top = f4_set1((float)(nb - 1));
	const struct prim *p = &B->p[nd->first], *pe = p + nd->count;
	for (; p < pe; p++) {
		f4 lo = f4_load(p->lo), hi = f4_load(p->hi);
		int32_t bi[4];
		f4_bins(f4_centre(lo, hi), cmin, s4, top, bi);
		blo[wide][bi[wide]] = f4_min(blo[wide][bi[wide]], lo);
		bhi[wide][bi[wide]] = f4_max(bhi[wide][bi[wide]], hi);
		cnt[wide][bi[wide]]++;
	}
	double best = (double)nd->count * half_area(nd->lo, nd->hi);
	double base = COST_NODE * half_area(nd->lo, nd->hi);
	int best_axis = -1;
	*bin = 0;
	for (int a = 0; a < 3; a++) {
		if (!act[a])
			continue;
		double rcost[NBINS];
		f4 al = f4_set1(INFINITY), ah = f4_set1(-INFINITY);
		uint32_t n = 0;
		for (int b = nb - 1; b > 0; b--) {
			al = f4_min(al, blo[a][b]);
			ah = f4_max(ah, bhi[a][b]);
			n += cnt[a][b];
			rcost[b] = n ? (double)n * half_area4(al, ah) : -1;
		}
		al = f4_set1(INFINITY);
		ah = f4_set1(-INFINITY);
		n = 0;
		for (int b = 0; b < nb - 1; b++) {
			al = f4_min(al, blo[a][b]);
			ah = f4_max(ah, bhi[a][b]);
			n += cnt[a][b];
			if (n == 0 || rcost[b + 1] < 0)
				continue;
			double c = base + (double)n * half_area4(al, ah) + rcost[b + 1];
			if (c < best) {
				best = c;
				best_axis = a;
				*bin = b;
			}
		}
	}
	return best_axis;
}

/* the box of prims [first, first + count) and of their centres */
static void range_bounds(const struct build *B, struct bnode *nd, float clo[3], float chi[3])
{
	const struct prim *p = &B->p[nd->first], *pe = p + nd->count;
	f4 bl = f4_set1(INFINITY), bh = f4_set1(-INFINITY), cl = bl, ch = bh;
	for (; p < pe; p++) {
		f4 lo = f4_load(p->lo), hi = f4_load(p->hi), c = f4_centre(lo, hi);
		bl = f4_min(bl, lo);
		bh = f4_max(bh, hi);
		cl = f4_min(cl, c);
		ch = f4_max(ch, c);
	}
	float f[4][4];
	f4_store(f[0], bl);
	f4_store(f[1], bh);
	f4_store(f[2], cl);
	f4_store(f[3], ch);
	for (int a = 0; a < 3; a++) {
		nd->lo[a] = f[0][a];
		nd->hi[a] = f[1][a];
		clo[a] = f[2][a];
		chi[a] = f[3][a];
	}
}

/* the centres' bounds of a node (twice the centres: lo + hi) */
struct cbox {
	float lo[3], hi[3];
};

static void f4_out(f4 a, float out[3])
{
	float f[4];
	f4_store(f, a);
	for (int k = 0; k < 3; k++)
		out[k] = f[k];
}

/* prims of the node at or left of the split first, L and R given their
 * boxes and cl, cr their centres' bounds on the way (what range_bounds
 * gives: min and max are exact in any order); the left count (the middle
 * when the split does not divide them, and then no bounds) */
static uint32_t partition(struct build *B, const struct bnode *nd, const struct cbox *cb, int axis,
			  int bin, struct bnode *L, struct bnode *R, struct cbox *cl, struct cbox *cr)
{
	uint32_t n = nd->count;
	if (axis < 0)
		return 0;
	int nb = nbins_of(n);
	float sc = (float)nb / (cb->hi[axis] - cb->lo[axis]), cmin = cb->lo[axis];
	struct prim *p = B->p;
	size_t i = nd->first, j = (size_t)nd->first + n;
	f4 inf = f4_set1(INFINITY), ninf = f4_set1(-INFINITY);
	f4 lbl = inf, lbh = ninf, lcl = inf, lch = ninf, rbl = inf, rbh = ninf, rcl = inf, rch = ninf;
	while (i < j) {
		f4 lo = f4_load(p[i].lo), hi = f4_load(p[i].hi), c = f4_centre(lo, hi);
		if (bin_of(p[i].lo[axis] + p[i].hi[axis], cmin, sc, nb) <= bin) {
			lbl = f4_min(lbl, lo);
			lbh = f4_max(lbh, hi);
			lcl = f4_min(lcl, c);
			lch = f4_max(lch, c);
			i++;
		} else {
			rbl = f4_min(rbl, lo);
			rbh = f4_max(rbh, hi);
			rcl = f4_min(rcl, c);
			rch = f4_max(rch, c);
			struct prim t = p[--j];
			p[j] = p[i];
			p[i] = t;
		}
	}
	uint32_t mid = (uint32_t)(i - nd->first);
	if (mid == 0 || mid == n)
		return 0;
	f4_out(lbl, L->lo);
	f4_out(lbh, L->hi);
	f4_out(lcl, cl->lo);
	f4_out(lch, cl->hi);
	f4_out(rbl, R->lo);
	f4_out(rbh, R->hi);
	f4_out(rcl, cr->lo);
	f4_out(rch, cr->hi);
	return mid;
}

/* node me, whose box is set and whose centres' bounds are cb */
static void build_rec(struct build *B, size_t me, int depth, struct cbox cb)
{
	struct bnode *nd = &B->nodes[me];
	nd->left = nd->right = -1;
	if (nd->count <= 1)
		return;
	int bin = 0, axis = -1;
	if (depth < SAH_DEPTH) {
		axis = best_split(B, nd, cb.lo, cb.hi, &bin);
		if (axis < 0 && nd->count <= MESH4_LEAF_MAX)
			return;
	} else if (nd->count <= 2) {
		return;
	}
	size_t l;
#pragma omp atomic capture
	{
		l = B->nnodes;
		B->nnodes += 2;
	}
	struct bnode *L = &B->nodes[l], *R = &B->nodes[l + 1];
	struct cbox cl, cr;
	uint32_t mid = partition(B, nd, &cb, axis, bin, L, R, &cl, &cr);
	L->first = nd->first;
	R->first = nd->first + mid;
	if (mid == 0) { /* halved by count: the halves' bounds afresh */
		mid = nd->count / 2;
		R->first = nd->first + mid;
		L->count = mid;
		R->count = nd->count - mid;
		range_bounds(B, L, cl.lo, cl.hi);
		range_bounds(B, R, cr.lo, cr.hi);
	}
	L->count = mid;
	R->count = nd->count - mid;
	nd->left = (int32_t)l;
	nd->right = (int32_t)(l + 1);
	if (depth < B->par_depth && nd->count >= PAR_MIN) {
#pragma omp task firstprivate(B, l, depth, cl)
		build_rec(B, l, depth + 1, cl);
#pragma omp task firstprivate(B, l, depth, cr)
		build_rec(B, l + 1, depth + 1, cr);
#pragma omp taskwait
	} else {
		build_rec(B, l, depth + 1, cl);
		build_rec(B, l + 1, depth + 1, cr);
	}
}

struct collapse {
	const struct build *B;
	struct mesh4_node *out;
	size_t n;
	int depth;
};

static void set_child(struct mesh4_node *o, int k, const float lo[3], const float hi[3])
{
	for (int a = 0; a < 3; a++) {
		o->b[2 * a][k] = lo[a];
		o->b[2 * a + 1][k] = hi[a];
	}
}

/* the 4-wide node of binary node bi (an inner one, or the root leaf) */
static uint32_t collapse(struct collapse *C, int32_t bi, int depth)
{
	const struct bnode *bn = C->B->nodes;
	uint32_t me = (uint32_t)C->n++;
	int32_t ch[4];
	int nc = 0;
	if (depth > C->depth)
		C->depth = depth;
	if (bn[bi].left < 0) {
		ch[nc++] = bi;
	} else {
		ch[nc++] = bn[bi].left;
		ch[nc++] = bn[bi].right;
	}
	while (nc < 4) {
		int pick = -1;
		double area = -1;
		for (int k = 0; k < nc; k++) {
			double a = half_area(bn[ch[k]].lo, bn[ch[k]].hi);
			if (bn[ch[k]].left >= 0 && a > area) {
				area = a;
				pick = k;
			}
		}
		if (pick < 0)
			break;
		int32_t c = ch[pick];
		memmove(&ch[pick + 2], &ch[pick + 1], (size_t)(nc - pick - 1) * sizeof ch[0]);
		ch[pick] = bn[c].left;
		ch[pick + 1] = bn[c].right;
		nc++;
	}
	uint32_t ref[4], cnt[4];
	for (int k = 0; k < nc; k++) {
		const struct bnode *c = &bn[ch[k]];
		if (c->left < 0) {
			ref[k] = c->first;
			cnt[k] = c->count;
		} else {
			ref[k] = collapse(C, ch[k], depth + 1);
			cnt[k] = 0;
		}
	}
	struct mesh4_node *o = &C->out[me];
	static const float elo[3] = { INFINITY, INFINITY, INFINITY };
	static const float ehi[3] = { -INFINITY, -INFINITY, -INFINITY };
	for (int k = 0; k < 4; k++) {
		if (k < nc) {
			set_child(o, k, bn[ch[k]].lo, bn[ch[k]].hi);
			o->ref[k] = ref[k];
			o->cnt[k] = cnt[k];
		} else {
			set_child(o, k, elo, ehi);
			o->ref[k] = MESH4_NONE;
			o->cnt[k] = 0;
		}
	}
	return me;
}

/* each triangle's float box, and the double bounds of all of them */
static struct prim *prims_of(const struct mesh_data *m, vec3 *lo, vec3 *hi)
{
	size_t n = m->ntriangles;
	struct prim *p = xmalloc(n * sizeof *p);
	vec3 mlo = v3(INFINITY, INFINITY, INFINITY), mhi = v3(-INFINITY, -INFINITY, -INFINITY);
	for (size_t i = 0; i < n; i++) {
		const struct mesh_tri *t = &m->tris[i];
		vec3 a = m->vertices[t->v[0]], b = m->vertices[t->v[1]], c = m->vertices[t->v[2]];
		/* as lower_obj.c's pts_bounds: v3_min from the empty box */
		vec3 tl = v3_min(v3_min(v3_min(v3(INFINITY, INFINITY, INFINITY), a), b), c);
		vec3 th = v3_max(v3_max(v3_max(v3(-INFINITY, -INFINITY, -INFINITY), a), b), c);
		mlo = v3_min(mlo, tl);
		mhi = v3_max(mhi, th);
		p[i].id = (uint32_t)i;
		p[i].pad = 0.0f;
		for (int k = 0; k < 3; k++) {
			double l = v3_comp(tl, k), h = v3_comp(th, k);
			p[i].lo[k] = f_dn(l);
			p[i].hi[k] = f_up(h);
		}
		if (!(p[i].lo[0] <= p[i].hi[0] && p[i].lo[1] <= p[i].hi[1] && p[i].lo[2] <= p[i].hi[2]))
			for (int k = 0; k < 3; k++) { /* a NaN: never hit, an empty box */
				p[i].lo[k] = INFINITY;
				p[i].hi[k] = -INFINITY;
			}
	}
	*lo = mlo;
	*hi = mhi;
	return p;
}

const struct mesh4 *mesh4_build(void *arena, const struct mesh_data *m, int threads, vec3 *lo,
				vec3 *hi)
{
	size_t n = m->ntriangles;
	*lo = v3(INFINITY, INFINITY, INFINITY);
	*hi = v3(-INFINITY, -INFINITY, -INFINITY);
	if (n == 0 || n >= UINT32_MAX / 2)
		return NULL;
	struct build B;
	B.p = prims_of(m, lo, hi);
	B.nodes = xmalloc(2 * n * sizeof *B.nodes);
	B.nnodes = 1;
	B.nodes[0].first = 0;
	B.nodes[0].count = (uint32_t)n;
	B.par_depth = 0;
	struct cbox cb;
	range_bounds(&B, &B.nodes[0], cb.lo, cb.hi);
	if (threads > 1 && n >= 2 * PAR_MIN) {
		B.par_depth = 1;
		while ((1 << B.par_depth) < 4 * threads && B.par_depth < 8)
			B.par_depth++;
		team_starting(true);
#pragma omp parallel num_threads(threads)
		{
			team_starting(false);
#pragma omp single
			build_rec(&B, 0, 0, cb);
		}
	} else {
		build_rec(&B, 0, 0, cb);
	}
	struct mesh4 *M = arena_alloc(arena, sizeof *M);
	/* at most one 4-wide node per inner binary node (and the root) */
	size_t cap = B.nnodes / 2 + 1;
	struct collapse C = { &B, xmalloc(cap * sizeof(struct mesh4_node)), 0, 0 };
	collapse(&C, 0, 1);
	char *raw = arena_alloc(arena, C.n * sizeof(struct mesh4_node) + 64);
	M->nodes = (struct mesh4_node *)(void *)(raw + (64 - (uintptr_t)raw % 64) % 64);
	memcpy(M->nodes, C.out, C.n * sizeof *C.out);
	free(C.out);
	M->nnodes = C.n;
	M->depth = C.depth;
	M->ntris = n;
	M->tv = arena_alloc(arena, n * sizeof *M->tv);
	M->tid = arena_alloc(arena, n * sizeof *M->tid);
	for (size_t i = 0; i < n; i++) {
		const struct mesh_tri *t = &m->tris[B.p[i].id];
		M->tid[i] = B.p[i].id;
		for (int k = 0; k < 3; k++)
			M->tv[i][k] = (uint32_t)t->v[k];
	}
	free(B.p);
	free(B.nodes);
	return M;
}

static void sub_bounds(const struct mesh4 *M, const struct mesh_data *m, uint32_t ref, uint32_t cnt,
		       vec3 *lo, vec3 *hi)
{
	if (ref == MESH4_NONE)
		return;
	if (cnt > 0) {
		for (uint32_t i = ref; i < ref + cnt; i++)
			for (int k = 0; k < 3; k++) {
				*lo = v3_min(*lo, m->vertices[M->tv[i][k]]);
				*hi = v3_max(*hi, m->vertices[M->tv[i][k]]);
			}
		return;
	}
	for (int k = 0; k < 4; k++)
		sub_bounds(M, m, M->nodes[ref].ref[k], M->nodes[ref].cnt[k], lo, hi);
}

void mesh4_child_bounds(const struct mesh4 *M, const struct mesh_data *m, uint32_t node, int k,
			vec3 *lo, vec3 *hi)
{
	*lo = v3(INFINITY, INFINITY, INFINITY);
	*hi = v3(-INFINITY, -INFINITY, -INFINITY);
	sub_bounds(M, m, M->nodes[node].ref[k], M->nodes[node].cnt[k], lo, hi);
}
