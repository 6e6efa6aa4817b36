/* spline.c - spline values (see spline.h): building, sealing, evaluation.
 *
 * The four kinds, between the entries t[i-1] < t <= t[i]:
 *   linear     the straight line between the two entries;
 *   quadratic  the parabola through three entries: t[i-2], t[i-1], t[i]
 *              (t[0], t[1], t[2] in the first interval);
 *   natural    the natural cubic spline (second derivative 0 at both
 *              ends) through all entries;
 *   cubic      Catmull-Rom: a cubic Hermite segment whose tangents are
 *              the mean slopes of the neighbouring intervals; it needs an
 *              entry on each side, so it covers t[1] .. t[n-2] only.
 * Outside the entries' range a spline holds its end value (cubic: the
 * second and the last but one entry), as POV-Ray 3.7 does. */
#include <stdlib.h>
#include <string.h>

#include "eval/spline.h"
#include "util/arena.h"

struct vspline *vspline_new(struct arena *a, enum vspline_kind k)
{
	struct vspline *s = arena_alloc(a, sizeof *s);
	s->kind = k;
	s->terms = 2;
	return s;
}

struct vspline *vspline_copy(struct arena *a, const struct vspline *s)
{
	struct vspline *c = arena_alloc(a, sizeof *c);
	*c = *s;
	c->cap = s->n;
	c->e = NULL;
	if (s->n) {
		c->e = arena_alloc(a, s->n * sizeof *c->e);
		memcpy(c->e, s->e, s->n * sizeof *c->e);
	}
	return c;
}

/* 0 when t <= the first t, n when t >= the last, else the first entry
 * whose t is >= t */
static size_t find(const struct vspline *s, double t)
{
	size_t lo, hi;
	if (s->n == 0 || t <= s->e[0].t)
		return 0;
	if (t >= s->e[s->n - 1].t)
		return s->n;
	lo = 0;          /* e[lo].t < t */
	hi = s->n - 1;   /* e[hi].t >= t */
	while (hi - lo > 1) {
		size_t mid = lo + (hi - lo) / 2;
		if (t > s->e[mid].t)
			lo = mid;
		else
			hi = mid;
	}
	return hi;
}

void vspline_insert(struct arena *a, struct vspline *s, double t, const double *v, int terms)
{
	double val[5];
	size_t i;
	int k;
	for (k = 0; k < 5; k++)
		val[k] = terms == 1 ? (k < 2 ? v[0] : 0.0) : k < terms ? v[k] : 0.0;
	if (terms > s->terms)
		s->terms = terms;
	i = find(s, t);
	if (s->n && i == s->n && s->e[s->n - 1].t == t)
		return; /* the largest t again: POV-Ray keeps the first value */
	if (s->n && i < s->n && s->e[i].t == t) {
		memcpy(s->e[i].v, val, sizeof val);
		return;
	}
	if (s->n == s->cap) {
		size_t cap = s->cap ? 2 * s->cap : 16;
		struct vspline_pt *e = arena_alloc(a, cap * sizeof *e);
		if (s->n)
			memcpy(e, s->e, s->n * sizeof *e);
		s->e = e;
		s->cap = cap;
	}
	memmove(&s->e[i + 1], &s->e[i], (s->n - i) * sizeof *s->e);
	memset(&s->e[i], 0, sizeof s->e[i]);
	s->e[i].t = t;
	memcpy(s->e[i].v, val, sizeof val);
	s->n++;
}

/* natural_spline: the second derivatives m[] at the entries, from the
 * tridiagonal system with m = 0 at both ends (forward elimination, then
 * back substitution) */
static void natural_derivs(struct vspline *s, int k, double *diag, double *rhs)
{
	struct vspline_pt *e = s->e;
	size_t n = s->n, i;
	for (i = 0; i < n; i++)
		e[i].m[k] = 0;
	if (n < 3)
		return; /* two entries: a straight line */
	for (i = 1; i + 1 < n; i++) {
		double h0 = e[i].t - e[i - 1].t, h1 = e[i + 1].t - e[i].t;
		double d = 6 * ((e[i + 1].v[k] - e[i].v[k]) / h1 - (e[i].v[k] - e[i - 1].v[k]) / h0);
		diag[i] = 2 * (h0 + h1);
		rhs[i] = d;
		if (i > 1) {
			diag[i] -= h0 * h0 / diag[i - 1];
			rhs[i] -= h0 * rhs[i - 1] / diag[i - 1];
		}
	}
	for (i = n - 2; i > 0; i--) {
		double h1 = e[i + 1].t - e[i].t;
		e[i].m[k] = (rhs[i] - h1 * e[i + 1].m[k]) / diag[i];
	}
}

void vspline_seal(struct vspline *s)
{
	/* the work arrays on the stack for small splines, else one block */
	double small[2][64], *diag = small[0], *rhs = small[1];
	double *big = NULL;
	int k;
	if (s->n > 64) {
		big = xmalloc(2 * s->n * sizeof *big);
		diag = big;
		rhs = big + s->n;
	}
	for (k = 0; k < 5; k++)
		natural_derivs(s, k, diag, rhs);
	free(big);
}

static double lerp(const struct vspline_pt *e, size_t i, int k, double t)
{
	double t1 = e[i].t, t2 = e[i + 1].t, v1 = e[i].v[k], v2 = e[i + 1].v[k];
	return (t - t1) * (v2 - v1) / (t2 - t1) + v1;
}

/* the parabola through entries i-1, i, i+1, as a*t^2 + b*t + c */
static double parabola(const struct vspline_pt *e, size_t i, int k, double t)
{
	double t1 = e[i - 1].t, t2 = e[i].t, t3 = e[i + 1].t;
	double v1 = e[i - 1].v[k], v2 = e[i].v[k], v3 = e[i + 1].v[k];
	double n = (t2 - t1) * (t3 - t1) * (t3 - t2);
	double a = (-t2 * v1 + t3 * v1 + t1 * v2 - t3 * v2 - t1 * v3 + t2 * v3) / n;
	double b = (t2 * t2 * v1 - t3 * t3 * v1 - t1 * t1 * v2 + t3 * t3 * v2 + t1 * t1 * v3 - t2 * t2 * v3) / n;
	double c = (-t2 * t2 * t3 * v1 + t2 * t3 * t3 * v1 + t1 * t1 * t3 * v2 - t1 * t3 * t3 * v2
		- t1 * t1 * t2 * v3 + t1 * t2 * t2 * v3) / n;
	return (a * t + b) * t + c;
}

/* the natural cubic on [t_i, t_i+1], from the values and the second
 * derivatives at its ends */
static double natural(const struct vspline_pt *e, size_t i, int k, double t)
{
	double h = e[i + 1].t - e[i].t, d = t - e[i].t;
	double c2 = e[i].m[k] / 2.0 + d * (e[i + 1].m[k] - e[i].m[k]) / (6.0 * h);
	double c1 = -(h / 6.0) * (e[i + 1].m[k] + 2.0 * e[i].m[k]) + (e[i + 1].v[k] - e[i].v[k]) / h + d * c2;
	return e[i].v[k] + d * c1;
}

/* Catmull-Rom on [t_i, t_i+1] (entries i-1 .. i+2) */
static double catmull(const struct vspline_pt *e, size_t i, int k, double t)
{
	double dt = e[i + 1].t - e[i].t, u = (t - e[i].t) / dt;
	double s01 = (e[i].v[k] - e[i - 1].v[k]) / (e[i].t - e[i - 1].t);
	double s12 = (e[i + 1].v[k] - e[i].v[k]) / dt;
	double s23 = (e[i + 2].v[k] - e[i + 1].v[k]) / (e[i + 2].t - e[i + 1].t);
	double d0 = (s01 + s12) / 2.0 * dt, d1 = (s23 + s12) / 2.0 * dt;
	/* the Hermite basis, each product from the left (as POV-Ray rounds) */
	return e[i].v[k] * (2 * u * u * u - 3 * u * u + 1) + e[i + 1].v[k] * (3 * u * u - 2 * u * u * u)
		+ d0 * (u * u * u - 2 * u * u + u) + d1 * (u * u * u - u * u);
}

static double eval_one(const struct vspline *s, int kind, size_t i, int k, double t)
{
	const struct vspline_pt *e = s->e;
	size_t last = s->n - 1;
	if (kind == VSPLINE_CUBIC) {
		if (last == 1)
			return (e[0].v[k] + e[1].v[k]) / 2.0;
		if (i < 2)
			return e[1].v[k];
		if (i >= last)
			return e[last - 1].v[k];
		return catmull(e, i - 1, k, t);
	}
	if (i == 0)
		return e[0].v[k];
	if (i > last)
		return e[last].v[k];
	switch (kind) {
	case VSPLINE_QUADRATIC:
		if (last == 1)
			return lerp(e, 0, k, t);
		return parabola(e, i > 1 ? i - 1 : 1, k, t);
	case VSPLINE_NATURAL:
		return natural(e, i - 1, k, t);
	default:
		return lerp(e, i - 1, k, t);
	}
}

int vspline_eval(const struct vspline *s, double t, int k, double out[5])
{
	int c, kind = k < 0 ? (int)s->kind : k;
	size_t i;
	if (s->n == 1) {
		memcpy(out, s->e[0].v, 5 * sizeof *out);
		return s->terms;
	}
	i = find(s, t);
	for (c = 0; c < 5; c++)
		out[c] = eval_one(s, kind, i, c, t);
	return s->terms;
}
