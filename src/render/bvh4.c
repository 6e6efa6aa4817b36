/* bvh4.c - rays through a mesh's 4-wide BVH (render/bvh4.h).
 *
 * A node's four child boxes are tested at once, two per SSE2 register:
 * each float bound converted to double (exactly), the slab distances in
 * double as shape_slab computes them (the far one enlarged by 2 gamma(3)
 * for the rounding), so a box is missed only where shape_slab misses it.
 * The children met are taken nearest entry first, the others stacked with
 * their entry distance and dropped when popped behind the nearest hit.
 * Nothing is allocated: the stack lives in the call. */
#include "render/bvh4.h"

#include <float.h>
#include <math.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "math/roots.h"

/* the ray's part of the triangle test: its axes, kz the dominant one
 * (kx, ky swapped when it runs down kz), and the shear */
struct wray {
	int kx, ky, kz;
	double sx, sy, sz;
};

static inline void wray_init(struct wray *w, vec3 rd)
{
	double d[3] = { rd.x, rd.y, rd.z };
	int kz = 0;
	if (fabs(d[1]) > fabs(d[kz]))
		kz = 1;
	if (fabs(d[2]) > fabs(d[kz]))
		kz = 2;
	int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
	if (d[kz] < 0) {
		int tmp = kx;
		kx = ky;
		ky = tmp;
	}
	w->kx = kx;
	w->ky = ky;
	w->kz = kz;
	w->sx = d[kx] / d[kz];
	w->sy = d[ky] / d[kz];
	w->sz = 1.0 / d[kz];
}

static inline double tri_test(const struct wray *w, vec3 p0, vec3 p1, vec3 p2, vec3 ro, double *b1,
			      double *b2)
{
	int kx = w->kx, ky = w->ky, kz = w->kz;
	double sx = w->sx, sy = w->sy, sz = w->sz;
	vec3 A = v3_sub(p0, ro), B = v3_sub(p1, ro), C = v3_sub(p2, ro);
	double Akz = v3_comp(A, kz), Bkz = v3_comp(B, kz), Ckz = v3_comp(C, kz);
	double Ax = v3_comp(A, kx) - sx * Akz, Ay = v3_comp(A, ky) - sy * Akz;
	double Bx = v3_comp(B, kx) - sx * Bkz, By = v3_comp(B, ky) - sy * Bkz;
	double Cx = v3_comp(C, kx) - sx * Ckz, Cy = v3_comp(C, ky) - sy * Ckz;
	double U = Cx * By - Cy * Bx, V = Ax * Cy - Ay * Cx, W = Bx * Ay - By * Ax;
	if (U == 0 || V == 0 || W == 0) {
		long double lU = (long double)Cx * By - (long double)Cy * Bx;
		long double lV = (long double)Ax * Cy - (long double)Ay * Cx;
		long double lW = (long double)Bx * Ay - (long double)By * Ax;
		U = (double)lU;
		V = (double)lV;
		W = (double)lW;
	}
	if ((U < 0 || V < 0 || W < 0) && (U > 0 || V > 0 || W > 0))
		return NAN;
	double det = U + V + W;
	if (det == 0)
		return NAN;
	/* barycentrics first: U Akz would be length^3 and overflow (or
	 * underflow) for scenes scaled beyond 1e+-100 */
	double b0 = U / det;
	*b1 = V / det;
	*b2 = W / det;
	return (b0 * Akz + *b1 * Bkz + *b2 * Ckz) * sz;
}

double bvh4_tri(vec3 p0, vec3 p1, vec3 p2, vec3 ro, vec3 rd, double *b1, double *b2)
{
	struct wray w;
	wray_init(&w, rd);
	return tri_test(&w, p0, p1, p2, ro, b1, b2);
}

/* the ray as the node test reads it: near[a] the side of axis a whose
 * plane the ray meets first (b[] row 2a or 2a + 1) */
struct r4 {
#ifdef __SSE2__
	__m128d o[3], id[3];
#endif
	vec3 ro, rd, inv;
	int near[3];
	struct wray w;
};

static void r4_init(struct r4 *r, vec3 ro, vec3 rd)
{
	r->ro = ro;
	r->rd = rd;
	/* shape.h's shape_inv_dir */
	wray_init(&r->w, rd);
	r->inv = v3(1.0 / (rd.x != 0 ? rd.x : DBL_MIN), 1.0 / (rd.y != 0 ? rd.y : DBL_MIN),
		    1.0 / (rd.z != 0 ? rd.z : DBL_MIN));
	for (int a = 0; a < 3; a++) {
		r->near[a] = 2 * a + (v3_comp(rd, a) < 0);
#ifdef __SSE2__
		r->o[a] = _mm_set1_pd(v3_comp(ro, a));
		r->id[a] = _mm_set1_pd(v3_comp(r->inv, a));
#endif
	}
}

#define SLAB_K (1.0 + 2.0 * fp_gamma(3))

#ifdef __SSE2__
static inline __m128d load2(const float *f)
{
	return _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64((const __m128i *)(const void *)f)));
}

/* children h, h + 1: their entry distances into tn, the bits of those met */
static inline int half_test(const struct mesh4_node *nd, const struct r4 *r, int h, __m128d tmin,
			    __m128d tmax, double *tn)
{
	__m128d n = tmin, f = tmax, k = _mm_set1_pd(SLAB_K), fm;
	__m128d a0 = _mm_mul_pd(_mm_sub_pd(load2(&nd->b[r->near[0]][h]), r->o[0]), r->id[0]);
	__m128d b0 = _mm_mul_pd(_mm_sub_pd(load2(&nd->b[r->near[0] ^ 1][h]), r->o[0]), r->id[0]);
	__m128d a1 = _mm_mul_pd(_mm_sub_pd(load2(&nd->b[r->near[1]][h]), r->o[1]), r->id[1]);
	__m128d b1 = _mm_mul_pd(_mm_sub_pd(load2(&nd->b[r->near[1] ^ 1][h]), r->o[1]), r->id[1]);
	__m128d a2 = _mm_mul_pd(_mm_sub_pd(load2(&nd->b[r->near[2]][h]), r->o[2]), r->id[2]);
	__m128d b2 = _mm_mul_pd(_mm_sub_pd(load2(&nd->b[r->near[2] ^ 1][h]), r->o[2]), r->id[2]);
	n = _mm_max_pd(n, _mm_max_pd(a0, _mm_max_pd(a1, a2)));
	fm = _mm_mul_pd(_mm_min_pd(b0, _mm_min_pd(b1, b2)), k);
	f = _mm_min_pd(f, fm);
	_mm_storeu_pd(tn, n);
	return _mm_movemask_pd(_mm_cmple_pd(n, f));
}
#endif

/* the children of nd that the ray meets within [tmin, tmax]: a bit each,
 * their entry distances in tn */
static inline int node_test(const struct mesh4_node *nd, const struct r4 *r, double tmin,
			    double tmax, double tn[4])
{
#ifdef __SSE2__
	__m128d lo = _mm_set1_pd(tmin), hi = _mm_set1_pd(tmax);
	return half_test(nd, r, 0, lo, hi, tn) | half_test(nd, r, 2, lo, hi, tn + 2) << 2;
#else
	int mask = 0;
	for (int k = 0; k < 4; k++) {
		double n = tmin, f = INFINITY;
		for (int a = 0; a < 3; a++) {
			double o = v3_comp(r->ro, a), id = v3_comp(r->inv, a);
			double x = ((double)nd->b[r->near[a]][k] - o) * id;
			double y = ((double)nd->b[r->near[a] ^ 1][k] - o) * id;
			n = x > n ? x : n;
			f = y < f ? y : f;
		}
		f *= SLAB_K;
		f = tmax < f ? tmax : f;
		tn[k] = n;
		if (n <= f)
			mask |= 1 << k;
	}
	return mask;
#endif
}

struct ent {
	uint32_t ref, cnt;
	double tn;
};

#define STACK 256 /* 3 per level of a tree at most 80 deep (lower/mesh.c) */

/* The children met, nearest first: out[0] is next, the rest are pushed
 * farthest first (so the next nearest pops first).  Returns false when
 * none was met. */
static inline bool visit(const struct mesh4_node *nd, int mask, const double tn[4], struct ent *st,
			 int *sp, struct ent *next)
{
	static const signed char low[16] = { -1, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0 };
	if (mask == 0)
		return false;
	int k0 = low[mask], rest = mask & (mask - 1);
	if (rest == 0) { /* one child: the common case deep in the tree */
		next->ref = nd->ref[k0];
		next->cnt = nd->cnt[k0];
		next->tn = tn[k0];
		return true;
	}
	if ((rest & (rest - 1)) == 0 && *sp < STACK) { /* two: the far one waits */
		int k1 = low[rest];
		if (tn[k1] < tn[k0]) {
			int k = k0;
			k0 = k1;
			k1 = k;
		}
		st[*sp].ref = nd->ref[k1];
		st[*sp].cnt = nd->cnt[k1];
		st[*sp].tn = tn[k1];
		(*sp)++;
		next->ref = nd->ref[k0];
		next->cnt = nd->cnt[k0];
		next->tn = tn[k0];
		return true;
	}
	struct ent e[4];
	int n = 0;
	for (int k = 0; k < 4; k++)
		if (mask >> k & 1) {
			struct ent x = { nd->ref[k], nd->cnt[k], tn[k] };
			int j = n++;
			/* insertion by entry distance; equal ones keep the child order */
			while (j > 0 && e[j - 1].tn > x.tn) {
				e[j] = e[j - 1];
				j--;
			}
			e[j] = x;
		}
	for (int j = n - 1; j > 0 && *sp < STACK; j--)
		st[(*sp)++] = e[j];
	*next = e[0];
	return true;
}

/* The traversal, one body for the three queries.  MODE 0: nearest, 1: any,
 * 2: all. */
struct q {
	double best; /* the limit of the node tests: tmax, or the nearest hit */
	bool found;
	double t, b1, b2;
	int tri;
	int n, cap;
	bvh4_hit_fn fn;
	void *user;
};

static inline bool leaf(const struct mesh4 *M, const vec3 *V, const struct r4 *r, uint32_t first,
			uint32_t cnt, double tmin, int mode, struct q *q)
{
	for (uint32_t i = first; i < first + cnt; i++) {
		const uint32_t *tv = M->tv[i];
		double b1, b2;
		double t = tri_test(&r->w, V[tv[0]], V[tv[1]], V[tv[2]], r->ro, &b1, &b2);
		if (!(t > tmin && t < q->best))
			continue;
		if (mode == 1) {
			q->found = true;
			return true;
		}
		if (mode == 2) {
			if (q->n < q->cap) {
				q->fn(q->user, t, (int)M->tid[i], b1, b2);
				q->n++;
			}
			if (q->n >= q->cap)
				return true;
			continue;
		}
		q->found = true;
		q->best = q->t = t;
		q->b1 = b1;
		q->b2 = b2;
		q->tri = (int)M->tid[i];
	}
	return false;
}

static inline void traverse(const struct mesh4 *M, const struct mesh_data *m, vec3 ro, vec3 rd,
			    double tmin, int mode, struct q *q)
{
	struct r4 r;
	r4_init(&r, ro, rd);
	const vec3 *V = m->vertices;
	struct ent st[STACK];
	int sp = 0;
	struct ent cur = { 0, 0, tmin };
	for (;;) {
		if (cur.cnt == 0) {
			const struct mesh4_node *nd = &M->nodes[cur.ref];
			double tn[4];
			int mask = node_test(nd, &r, tmin, q->best, tn);
			if (visit(nd, mask, tn, st, &sp, &cur))
				continue;
		} else if (leaf(M, V, &r, cur.ref, cur.cnt, tmin, mode, q)) {
			return;
		}
		/* the next stacked child still in front of the nearest hit */
		for (;;) {
			if (sp == 0)
				return;
			cur = st[--sp];
			if (cur.tn <= q->best)
				break;
		}
	}
}

bool bvh4_nearest(const struct mesh4 *M, const struct mesh_data *m, vec3 ro, vec3 rd, double tmin,
		  double tmax, double *t, int *tri, double *b1, double *b2)
{
	struct q q = { tmax, false, 0, 0, 0, 0, 0, 0, NULL, NULL };
	if (!M)
		return false;
	traverse(M, m, ro, rd, tmin, 0, &q);
	if (!q.found)
		return false;
	*t = q.t;
	*tri = q.tri;
	*b1 = q.b1;
	*b2 = q.b2;
	return true;
}

bool bvh4_any(const struct mesh4 *M, const struct mesh_data *m, vec3 ro, vec3 rd, double tmin,
	      double tmax)
{
	struct q q = { tmax, false, 0, 0, 0, 0, 0, 0, NULL, NULL };
	if (!M)
		return false;
	traverse(M, m, ro, rd, tmin, 1, &q);
	return q.found;
}

int bvh4_all(const struct mesh4 *M, const struct mesh_data *m, vec3 ro, vec3 rd, double tmin,
	     double tmax, int cap, bvh4_hit_fn fn, void *user)
{
	struct q q = { tmax, false, 0, 0, 0, 0, 0, cap, fn, user };
	if (!M || cap <= 0)
		return 0;
	traverse(M, m, ro, rd, tmin, 2, &q);
	return q.n;
}
