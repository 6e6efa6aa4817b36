/* isosurface.c - isosurface { } (isosurface.h), following POV-Ray 3.7's
 * method: the container gives the interval; a sign change of f - threshold
 * is searched by halving the interval while the two ends could still
 * enclose a root under the slope bound max_gradient (evaluate adapts the
 * bound); accuracy ends the halving.  POV-Ray's cache of the last failed
 * interval is left out (with a true max_gradient it changes nothing), and
 * evaluate adapts the bound along one ray only.  POV-Ray's absolute
 * tolerances of the container (its EPSILON, DEPTH_TOLERANCE and BOUND_HUGE)
 * are left out too, so that the picture does not depend on the scale when
 * the function and accuracy scale with the scene (tests/numerics). */
#include "render/isosurface.h"

#include <math.h>

#include "math/fnvm.h"
#include "render/fnctx.h"
#include "render/pigment.h"

static const struct fn_pig_hook hook = { pig_eval, pig_value };


struct iso_ray {
	const struct iso_params *p;
	struct fn_ctx cx;
	vec3 P, D;
	double vlen;
	double inv;              /* 1 or -1: which side is sought */
	double maxg;
	double tl;               /* the root found */
	double grad;             /* the steepest slope met (for the warnings) */
};

static double value(const struct iso_params *p, const struct fn_ctx *cx, vec3 q)
{
	double a[3] = { q.x, q.y, q.z };
	return fn_eval(p->fn, a, cx);
}

static double at(const struct iso_ray *r, double s)
{
	return value(r->p, &r->cx, v3_madd(r->P, r->D, s)) - r->p->threshold;
}

static double signed_at(const struct iso_ray *r, double s)
{
	return r->inv * at(r, s);
}

/* the halving between (t1, f1) and (t2, f2) */
static bool root_r(struct iso_ray *r, double t1, double f1, double t2, double f2, double dt, double t21,
		   double len)
{
	const struct iso_params *p = r->p;
	double g = fabs((f2 - f1) * len);
	if (g > r->grad)
		r->grad = g;
	if (p->eval && r->maxg < g * p->ev[1]) {
		r->maxg = g * p->ev[1] * p->ev[1];
		dt = r->maxg * r->vlen * t21;
	}
	if (t21 < p->accuracy) {
		if (f2 < 0) {
			r->tl = t2;
			return true;
		}
		return false;
	}
	if (f1 + f2 - dt < 0) {
		double ta, fa;
		t21 *= 0.5;
		dt *= 0.5;
		ta = t1 + t21;
		fa = signed_at(r, ta);
		if (root_r(r, t1, f1, ta, fa, dt, t21, len * 2.0))
			return true;
		return root_r(r, ta, fa, t2, f2, dt, t21, len * 2.0);
	}
	return false;
}

static bool find_root(struct iso_ray *r, double *d1, double d2)
{
	const struct iso_params *p = r->p;
	double f1, f2, t21, dt, oldmg;
	f1 = signed_at(r, *d1);
	if (!p->closed && f1 < 0.0) {
		r->inv = -r->inv;
		f1 = -f1;
	}
	f2 = signed_at(r, d2);
	oldmg = r->maxg;
	t21 = d2 - *d1;
	if (p->eval && oldmg > p->ev[0])
		r->maxg = oldmg * p->ev[2];
	dt = r->maxg * r->vlen * t21;
	if (!root_r(r, *d1, f1, d2, f2, dt, t21, 1.0 / (r->vlen * t21)))
		return false;
	*d1 = r->tl;
	return true;
}

/* the container's depths and sides; false: missed */
static bool box_span(const struct iso_params *p, vec3 P, vec3 D, double *d1, double *d2, int *s1, int *s2)
{
	double lo = 0.0, hi = INFINITY;
	const double pp[3] = { P.x, P.y, P.z }, dd[3] = { D.x, D.y, D.z };
	const double c1[3] = { p->lo.x, p->lo.y, p->lo.z }, c2[3] = { p->hi.x, p->hi.y, p->hi.z };
	*s1 = *s2 = 0;
	for (int i = 0; i < 3; i++) {
		if (dd[i] == 0.0) {
			if (pp[i] < c1[i] || pp[i] > c2[i])
				return false;
			continue;
		}
		double near = ((dd[i] < 0 ? c2[i] : c1[i]) - pp[i]) / dd[i];
		double far = ((dd[i] < 0 ? c1[i] : c2[i]) - pp[i]) / dd[i];
		int sn = 2 * i + (dd[i] < 0 ? 2 : 1), sf = 2 * i + (dd[i] < 0 ? 1 : 2);
		if (far < lo)
			return false;
		if (far <= hi) {
			hi = far;
			*s2 = sf;
		}
		if (near >= lo) {
			if (near > hi)
				return false;
			lo = near;
			*s1 = sn;
		}
	}
	if (!(hi > 0.0) || !isfinite(hi))
		return false;
	*d1 = lo;
	*d2 = hi;
	return true;
}

static bool sphere_span(const struct iso_params *p, vec3 P, vec3 D, double *d1, double *d2)
{
	double len = v3_len(D);
	vec3 u = v3_scale(D, 1.0 / len), oc = v3_sub(p->centre, P);
	double occ = v3_dot(oc, oc), tca = v3_dot(oc, u), r2 = p->radius * p->radius, h;
	if (occ >= r2 && tca <= 0.0)
		return false;
	h = r2 - occ + tca * tca;
	if (!(h > 0.0))
		return false;
	h = sqrt(h);
	*d1 = (tca - h) / len;
	*d2 = (tca + h) / len;
	return true;
}

/* the slope for POV-Ray's max_gradient warnings, shared by all threads */
static void note_gradient(const struct iso_params *p, double g)
{
	double cur;
	if (!p->found)
		return;
#pragma omp atomic read
	cur = *p->found;
	if (g > cur) {
#pragma omp critical(strahl_iso_gradient)
		{
			if (g > *p->found) {
#pragma omp atomic write
				*p->found = g;
			}
		}
	}
}

static int add(struct iso_hit *h, int n, int cap, double s, int side)
{
	if (n < cap) {
		h[n].s = s;
		h[n].side = side;
		n++;
	}
	return n;
}

/* the container's entry when the ray starts outside it, or its exit
 * when it starts inside: POV-Ray's treatment of a closed isosurface */
static int closed_ends(struct iso_ray *r, double *d1, double d2, int s1, int s2, struct iso_hit *h, int cap,
		       int *itrace)
{
	const struct iso_params *p = r->p;
	double acc = p->accuracy, tmp = at(r, *d1);
	int n = 0;
	if (*d1 > acc) {
		if (tmp < 0.0) {
			n = add(h, n, cap, *d1, s1);
			(*itrace)++;
			r->inv = -r->inv;
		}
		return n;
	}
	if (tmp < r->maxg * acc * 4.0) {
		*d1 = acc * 5.0;
		if (at(r, *d1) < 0)
			r->inv = -1;
	}
	if (at(r, d2) < 0.0)
		n = add(h, n, cap, d2, s2);
	return n;
}

/* from the start of the interval: POV-Ray's max_trace roots, the sought
 * side of the function changing after each */
static int search(struct iso_ray *r, double tmin, double tmax, int itrace, struct iso_hit *h, int n, int cap)
{
	const struct iso_params *p = r->p;
	double d1 = tmin;
	if (d1 < p->accuracy && r->inv == 1 && fabs(at(r, tmin)) < r->maxg * p->accuracy * 4.0) {
		/* the ray starts on the surface: step into it */
		tmin = p->accuracy * 5.0;
		if (at(r, tmin) < 0)
			r->inv = -1;
	}
	for (; itrace < p->max_trace; itrace++) {
		if (!find_root(r, &tmin, tmax))
			break;
		n = add(h, n, cap, tmin, 0);
		tmin += p->accuracy * 5.0;
		if (tmax - tmin < p->accuracy)
			break;
		r->inv = -r->inv;
	}
	return n;
}

int iso_hits(const struct iso_params *p, vec3 P, vec3 D, struct iso_hit *h, int cap)
{
	struct iso_ray r;
	double d1 = 0, d2 = 0, tmin, tmax;
	int s1 = 0, s2 = 0, n = 0, itrace = 0;
	bool in = p->sphere ? sphere_span(p, P, D, &d1, &d2) : box_span(p, P, D, &d1, &d2, &s1, &s2);
	if (d1 < 0.0)
		d1 = 0.0;
	if (!in)
		return 0;
	r.p = p;
	r.cx = render_fn_ctx(p->noise_gen, &hook);
	r.P = P;
	r.D = D;
	r.vlen = v3_len(D);
	r.inv = 1;
	r.maxg = p->max_gradient;
	r.grad = 0.0;
	if (p->closed)
		n = closed_ends(&r, &d1, d2, s1, s2, h, cap, &itrace);
	tmax = d2;
	tmin = d1 = fmin(d2, d1);
	if (tmax - tmin < p->accuracy)
		return n ? n - 1 : 0;
	n = search(&r, tmin, tmax, itrace, h, n, cap);
	note_gradient(p, r.grad);
	return n;
}
vec3 iso_normal(const struct iso_params *p, vec3 P, int side)
{
	static const vec3 faces[6] = { { -1, 0, 0 }, { 1, 0, 0 }, { 0, -1, 0 }, { 0, 1, 0 }, { 0, 0, -1 }, { 0, 0, 1 } };
	struct fn_ctx cx = render_fn_ctx(p->noise_gen, &hook);
	double f, a = p->accuracy;
	vec3 g;
	if (side >= 1 && side <= 6)
		return faces[side - 1];
	if (p->sphere) {
		vec3 rv = v3_sub(P, p->centre);
		if (fabs(v3_len(rv) - p->radius) < 1e-10 * p->radius)
			return v3_scale(rv, 1.0 / p->radius);
	}
	f = value(p, &cx, P);
	g.x = value(p, &cx, v3(P.x + a, P.y, P.z)) - f;
	g.y = value(p, &cx, v3(P.x, P.y + a, P.z)) - f;
	g.z = value(p, &cx, v3(P.x, P.y, P.z + a)) - f;
	if (g.x == 0 && g.y == 0 && g.z == 0)
		g.x = 1.0;
	return v3_norm(g);
}

bool iso_inside(const struct iso_params *p, vec3 P)
{
	struct fn_ctx cx = render_fn_ctx(p->noise_gen, &hook);
	if (p->sphere) {
		vec3 d = v3_sub(p->centre, P);
		if (v3_dot(d, d) > p->radius * p->radius)
			return false;
	} else if (P.x < p->lo.x || P.x > p->hi.x || P.y < p->lo.y || P.y > p->hi.y || P.z < p->lo.z ||
		   P.z > p->hi.z) {
		return false;
	}
	return !(value(p, &cx, P) - p->threshold > 0);
}
