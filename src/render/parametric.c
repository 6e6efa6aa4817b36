/* parametric.c - parametric { } (parametric.h), following POV-Ray 3.7's
 * method: the container gives the depths [d1, d2] of the ray (d1 moved on
 * by 4 accuracy); a stack of (u, v) rectangles, the whole one first, is
 * worked from the top: a rectangle whose bounds of x, y or z (each function
 * less accuracy, widened by max_gradient, or precompute's) put the ray's
 * slab outside [d1, d2], beyond the best depth found, or apart from the
 * other two slabs, is dropped; one smaller than accuracy (in (u, v) or in
 * the slabs' depth) gives its nearest slab depth as a candidate; the
 * others are halved across their longer side.  The hit is the smallest
 * candidate; parametric surfaces have no inside.  POV-Ray's absolute
 * tolerances (its EPSILON for a ray parallel to an axis and in the
 * container's tests, DEPTH_TOLERANCE, the box's CLOSE_TOLERANCE) are left
 * out, as for the isosurface, so that the picture does not depend on the
 * scale when the functions and accuracy scale with the scene
 * (tests/numerics/parametric.scene). */
#include "render/parametric.h"

#include <math.h>

#include "math/fnvm.h"
#include "render/fnctx.h"
#include "render/pigment.h"

#define PAR_STACK 32           /* POV-Ray's stack of rectangles */
#define PAR_MAX_SECTOR 10000000

static const struct fn_pig_hook hook = { pig_eval, pig_value };

/* a rectangle of the stack: its corners, the functions' values there
 * (u0 v0, u0 v1, u1 v0, u1 v1: a split evaluates only the two new ones)
 * and its sector in precompute's tree */
struct par_rect {
	double lo[2], hi[2];
	double f[3][4];
	int sector;
};

/* the container's depths (POV-Ray's Box::Intersect, or its sphere's two
 * roots in a unit direction) */
static bool box_span(const struct param_params *p, vec3 P, vec3 D, double *d1, double *d2)
{
	double tmin = 0.0, tmax = INFINITY, lo[3] = { p->lo.x, p->lo.y, p->lo.z }, hi[3] = { p->hi.x, p->hi.y, p->hi.z };
	double o[3] = { P.x, P.y, P.z }, d[3] = { D.x, D.y, D.z };
	for (int i = 0; i < 3; i++) {
		double a, b;
		if (d[i] != 0) {
			a = ((d[i] < 0 ? hi[i] : lo[i]) - o[i]) / d[i];
			b = ((d[i] < 0 ? lo[i] : hi[i]) - o[i]) / d[i];
			if (b < tmin)
				return false;
			if (b <= tmax)
				tmax = b;
			if (a >= tmin) {
				if (a > tmax)
					return false;
				tmin = a;
			}
		} else if (o[i] < lo[i] || o[i] > hi[i]) {
			return false;
		}
	}
	if (!(tmax > 0))
		return false;
	*d1 = tmin;
	*d2 = tmax;
	return true;
}

static bool sphere_span(const struct param_params *p, vec3 P, vec3 D, double *d1, double *d2)
{
	double len = v3_len(D), r2 = p->radius * p->radius, oc2, tc, h2;
	vec3 dn = v3_scale(D, 1.0 / len), oc = v3_sub(p->centre, P);
	oc2 = v3_dot(oc, oc);
	tc = v3_dot(oc, dn);
	if (oc2 >= r2 && tc <= 0)
		return false;
	h2 = r2 - oc2 + tc * tc;
	if (!(h2 > 0))
		return false;
	*d1 = (tc - sqrt(h2)) / len;
	*d2 = (tc + sqrt(h2)) / len;
	return true;
}

struct par_ray {
	const struct param_params *p;
	struct fn_ctx cx;
	double P[3], D[3];
	double d1, d2, best;
};

static void corner(const struct par_ray *r, struct par_rect *q, int c, double u, double v)
{
	double a[3] = { u, v, 0 };
	for (int j = 0; j < 3; j++)
		q->f[j][c] = fn_eval(r->p->fn[j], a, &r->cx);
}

/* the slab [*s0, *s1] of axis j over the rectangle (sector k); false: the
 * rectangle is dropped.  flat: the ray is parallel to the axis. */
static bool slab(struct par_ray *r, int j, const struct par_rect *q, double *s0, double *s1, bool *flat,
		 double *pot)
{
	const struct param_params *p = r->p;
	double lo, hi, a, b;
	int k = q->sector;
	bool pre = (p->pre_flags & (1 << j)) && k < (1 << p->pre_depth) && (j < 2 || k > 0);
	if (pre) {
		lo = p->pre_lo[j][k];
		hi = p->pre_hi[j][k];
	} else {
		fn_uv_bounds4(q->f[j], p->accuracy, q->hi[0] - q->lo[0], q->hi[1] - q->lo[1], p->max_gradient, &lo, &hi);
	}
	*flat = r->D[j] == 0;
	if (*flat)
		return !(hi < r->P[j] || lo > r->P[j]);
	a = (hi - r->P[j]) / r->D[j];
	b = (lo - r->P[j]) / r->D[j];
	if (a > b) {
		double t = a;
		a = b;
		b = t;
	}
	if (a > r->d2 || b < r->d1)
		return false;
	if ((*pot = a) > r->best)
		return false;
	*s0 = a;
	*s1 = b;
	return true;
}

/* whether the rectangle can hold the hit: the three slabs, each against
 * the ones before it; *tlen the longest slab, *pot the last slab's start */
static bool keep(struct par_ray *r, const struct par_rect *q, double *tlen, double *pot)
{
	double s0[3] = { 0, 0, 0 }, s1[3] = { 0, 0, 0 };
	bool flat[3];
	*tlen = 0;
	for (int j = 0; j < 3; j++) {
		if (!slab(r, j, q, &s0[j], &s1[j], &flat[j], pot))
			return false;
		if (flat[j])
			continue;
		for (int i = 0; i < j; i++)
			if (!flat[i] && (s0[j] > s1[i] || s1[j] < s0[i]))
				return false;
		if (s1[j] - s0[j] > *tlen)
			*tlen = s1[j] - s0[j];
	}
	return true;
}

/* halve q (the stack's top, below its last free entry) across side
 * split: the lower half goes on top (sector 2k), the upper one stays
 * (2k + 1), the two corners on the cut evaluated once */
static void halve(const struct par_ray *r, struct par_rect *q, int split)
{
	struct par_rect *t = q + 1;
	double mid;
	if ((q->sector *= 2) >= PAR_MAX_SECTOR)
		q->sector = PAR_MAX_SECTOR;
	*t = *q;
	q->sector++;
	mid = (t->hi[split] + t->lo[split]) / 2.0;
	t->hi[split] = mid;
	q->lo[split] = mid;
	/* the cut's corners: (mid, v0) (mid, v1) across u, (u0, mid) (u1, mid) across v */
	if (split == 0) {
		corner(r, t, 2, mid, t->lo[1]);
		corner(r, t, 3, mid, t->hi[1]);
		for (int j = 0; j < 3; j++) {
			q->f[j][0] = t->f[j][2];
			q->f[j][1] = t->f[j][3];
		}
	} else {
		corner(r, t, 1, t->lo[0], mid);
		corner(r, t, 3, t->hi[0], mid);
		for (int j = 0; j < 3; j++) {
			q->f[j][0] = t->f[j][1];
			q->f[j][2] = t->f[j][3];
		}
	}
}

bool param_hit(const struct param_params *p, vec3 P, vec3 D, double *s, double *hu, double *hv)
{
	struct par_ray r;
	struct par_rect st[PAR_STACK];
	double ruv[2] = { 0, 0 };
	int i = 0;
	if (!(p->sphere ? sphere_span(p, P, D, &r.d1, &r.d2) : box_span(p, P, D, &r.d1, &r.d2)))
		return false;
	if (r.d1 == r.d2)
		r.d1 = 0;
	if ((r.d1 += 4 * p->accuracy) > r.d2)
		return false;
	r.p = p;
	r.cx = render_fn_ctx(p->noise_gen, &hook);
	r.P[0] = P.x, r.P[1] = P.y, r.P[2] = P.z;
	r.D[0] = D.x, r.D[1] = D.y, r.D[2] = D.z;
	r.best = HUGE_VAL;
	st[0].lo[0] = p->umin, st[0].lo[1] = p->vmin;
	st[0].hi[0] = p->umax, st[0].hi[1] = p->vmax;
	st[0].sector = 1;
	corner(&r, &st[0], 0, p->umin, p->vmin);
	corner(&r, &st[0], 1, p->umin, p->vmax);
	corner(&r, &st[0], 2, p->umax, p->vmin);
	corner(&r, &st[0], 3, p->umax, p->vmax);
	while (i >= 0) {
		struct par_rect *q = &st[i];
		double len = q->hi[0] - q->lo[0], dv = q->hi[1] - q->lo[1], tlen, pot = 0;
		int split = dv > len ? 1 : 0;
		if (dv > len)
			len = dv;
		if (!keep(&r, q, &tlen, &pot)) {
			i--;
			continue;
		}
		if (len > tlen)
			len = tlen;
		if (len < p->accuracy || i + 1 == PAR_STACK) {
			if (r.best > pot && pot > r.d1) {
				r.best = pot;
				ruv[0] = q->lo[0];
				ruv[1] = q->lo[1];
			}
			i--;
			continue;
		}
		halve(&r, q, split);
		i++;
	}
	if (!(r.best < r.d2))
		return false;
	*s = r.best;
	*hu = ruv[0];
	*hv = ruv[1];
	return true;
}

vec3 param_normal(const struct param_params *p, double u, double v)
{
	struct fn_ctx cx = render_fn_ctx(p->noise_gen, &hook);
	double a[3] = { u, v, 0 }, f0[3], fu[3], fv[3];
	int j;
	for (j = 0; j < 3; j++)
		f0[j] = fn_eval(p->fn[j], a, &cx);
	a[0] = u + p->accuracy;
	for (j = 0; j < 3; j++)
		fu[j] = fn_eval(p->fn[j], a, &cx);
	a[0] = u;
	a[1] = v + p->accuracy;
	for (j = 0; j < 3; j++)
		fv[j] = fn_eval(p->fn[j], a, &cx);
	return v3_cross(v3(fu[0] - f0[0], fu[1] - f0[1], fu[2] - f0[2]), v3(fv[0] - f0[0], fv[1] - f0[1], fv[2] - f0[2]));
}
