/* blob.c - POV-Ray's blob (see blob.h). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "render/blob.h"
#include "math/interval.h"
#include "math/roots.h"

/* squared distance from p to the component's centre or segment, and the
 * nearest point of it */
static double comp_d2(const struct blob_comp *c, vec3 p, vec3 *near)
{
	vec3 w;
	if (!c->cylinder) {
		*near = c->a;
	} else {
		vec3 ab = v3_sub(c->b, c->a);
		double L2 = v3_dot(ab, ab), h = L2 > 0 ? v3_dot(v3_sub(p, c->a), ab) / L2 : 0;
		h = h < 0 ? 0 : h > 1 ? 1 : h;
		*near = v3_madd(c->a, ab, h);
	}
	w = v3_sub(p, *near);
	return v3_dot(w, w);
}

double blob_field(const struct blob_data *b, vec3 P)
{
	double f = 0;
	size_t i;
	for (i = 0; i < b->n; i++) {
		const struct blob_comp *c = &b->c[i];
		vec3 p = c->xf ? xform_inv_point(c->xf, P) : P, nr;
		double q = comp_d2(c, p, &nr) / (c->radius * c->radius);
		if (q < 1)
			f += c->strength * (1 - q) * (1 - q);
	}
	return f;
}

vec3 blob_gradient(const struct blob_data *b, vec3 P)
{
	vec3 g = v3(0, 0, 0);
	size_t i;
	for (i = 0; i < b->n; i++) {
		const struct blob_comp *c = &b->c[i];
		vec3 p = c->xf ? xform_inv_point(c->xf, P) : P, nr, gl;
		double r2 = c->radius * c->radius, q = comp_d2(c, p, &nr) / r2;
		if (!(q < 1))
			continue;
		gl = v3_scale(v3_sub(p, nr), -4 * c->strength * (1 - q) / r2);
		g = v3_add(g, c->xf ? xform_normal(c->xf, gl) : gl);
	}
	return g;
}

/* one piece of support along the ray: the field s (1 - Q(t)/r^2)^2 on
 * [t0, t1], Q(t) = qa t^2 + qb t + qc the squared distance */
struct piece {
	double t0, t1;
	double c[5];
};

/* [lo, hi] of t where Q(t) < r^2, intersected with [a, b] */
static int add_piece(struct piece *pc, int n, int cap, double qa, double qb, double qc, double r, double s,
		     double a, double b)
{
	double r2 = r * r, disc, t0, t1, x, y, z;
	if (n >= cap || !(qa > 0))
		return n;
	disc = qb * qb - 4 * qa * (qc - r2);
	if (!(disc > 0))
		return n;
	{
		double sq = sqrt(disc), qq = -0.5 * (qb + copysign(sq, qb));
		t0 = qq / qa;
		t1 = qq != 0 ? (qc - r2) / qq : -t0;
		interval_sort(&t0, &t1);
	}
	interval_narrow(a, b, &t0, &t1);
	if (!(t0 < t1))
		return n;
	x = qa / r2;
	y = qb / r2;
	z = qc / r2;
	pc[n].t0 = t0;
	pc[n].t1 = t1;
	/* s (1 - q)^2 = s (q^2 - 2 q + 1) */
	pc[n].c[4] = s * x * x;
	pc[n].c[3] = s * 2 * x * y;
	pc[n].c[2] = s * (y * y + 2 * x * z - 2 * x);
	pc[n].c[1] = s * (2 * y * z - 2 * y);
	pc[n].c[0] = s * (z * z - 2 * z + 1);
	return n + 1;
}

/* t where lo <= h0 + t h1 <= hi */
static void lin_range(double h0, double h1, double lo, double hi, double *a, double *b)
{
	if (h1 == 0) {
		bool in = h0 >= lo && h0 <= hi;
		*a = in ? -INFINITY : INFINITY;
		*b = in ? INFINITY : -INFINITY;
		return;
	}
	*a = (lo - h0) / h1;
	*b = (hi - h0) / h1;
	interval_sort(a, b);
}

static int comp_pieces(const struct blob_comp *c, vec3 ro, vec3 rd, struct piece *pc, int n, int cap)
{
	vec3 p = c->xf ? xform_inv_point(c->xf, ro) : ro, d = c->xf ? xform_inv_dir(c->xf, rd) : rd;
	double dd = v3_dot(d, d);
	if (!c->cylinder) {
		vec3 w = v3_sub(p, c->a);
		return add_piece(pc, n, cap, dd, 2 * v3_dot(w, d), v3_dot(w, w), c->radius, c->strength, -INFINITY, INFINITY);
	} else {
		vec3 ab = v3_sub(c->b, c->a), w = v3_sub(p, c->a), wb = v3_sub(p, c->b), u;
		double L = v3_len(ab), hw, hd, a, b;
		if (!(L > 0))
			return add_piece(pc, n, cap, dd, 2 * v3_dot(w, d), v3_dot(w, w), c->radius, c->strength, -INFINITY, INFINITY);
		u = v3_scale(ab, 1 / L);
		hw = v3_dot(w, u);
		hd = v3_dot(d, u);
		/* the tube, where the projection is on the segment */
		lin_range(hw, hd, 0, L, &a, &b);
		n = add_piece(pc, n, cap, dd - hd * hd, 2 * (v3_dot(w, d) - hw * hd), v3_dot(w, w) - hw * hw, c->radius,
			      c->strength, a, b);
		/* the hemispheres beyond either end */
		lin_range(hw, hd, -INFINITY, 0, &a, &b);
		n = add_piece(pc, n, cap, dd, 2 * v3_dot(w, d), v3_dot(w, w), c->radius, c->strength, a, b);
		lin_range(hw, hd, L, INFINITY, &a, &b);
		n = add_piece(pc, n, cap, dd, 2 * v3_dot(wb, d), v3_dot(wb, wb), c->radius, c->strength, a, b);
		return n;
	}
}

static int cmp_d(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

#define BLOB_LOCAL 192

static int blob_hits_unit(const struct blob_data *b, vec3 ro, vec3 rd, double tmin, double tmax, double *t,
			  int cap);

/* Solved along the unit direction of blob space, in the distance s = t |rd|:
 * the quartics' coefficients then do not depend on how the blob is scaled
 * (rd ~ 1/S would make them ~ S^-i, and the degree test drop real terms). */
int blob_hits(const struct blob_data *b, vec3 ro, vec3 rd, double tmin, double tmax, double *t, int cap)
{
	double dl = v3_len(rd);
	int n, i, k = 0;
	if (!(dl > 0) || !isfinite(dl))
		return 0;
	n = blob_hits_unit(b, ro, v3_scale(rd, 1 / dl), tmin * dl, tmax * dl, t, cap);
	for (i = 0; i < n; i++) {
		double ti = t[i] / dl;
		if (ti > tmin && ti < tmax)
			t[k++] = ti;
	}
	return k;
}

static int blob_hits_unit(const struct blob_data *b, vec3 ro, vec3 rd, double tmin, double tmax, double *t,
			  int cap)
{
	struct piece local[BLOB_LOCAL], *pc = local;
	double elocal[2 * BLOB_LOCAL], *e = elocal, near = -1, sums = fabs(b->threshold);
	int np = 0, ne = 0, nt = 0, capp = BLOB_LOCAL, i, k;
	size_t j;
	if (3 * b->n > BLOB_LOCAL) {
		capp = (int)(3 * b->n);
		pc = malloc((size_t)capp * sizeof *pc);
		e = malloc((size_t)capp * 2 * sizeof *e);
		if (!pc || !e) {
			free(pc);
			free(e);
			return 0;
		}
	}
	for (j = 0; j < b->n; j++) {
		np = comp_pieces(&b->c[j], ro, rd, pc, np, capp);
		sums += fabs(b->c[j].strength);
	}
	for (i = 0; i < np; i++) {
		if (pc[i].t1 <= tmin || pc[i].t0 >= tmax)
			continue;
		e[ne++] = pc[i].t0 > tmin ? pc[i].t0 : tmin;
		e[ne++] = pc[i].t1 < tmax ? pc[i].t1 : tmax;
	}
	qsort(e, (size_t)ne, sizeof *e, cmp_d);
	{
		/* a ray leaving the surface: its root at t ~ 0 is rounding */
		double f0 = blob_field(b, ro) - b->threshold, err0 = 64 * DBL_EPSILON * sums;
		if (fabs(f0) <= err0) {
			double sl = fabs(v3_dot(blob_gradient(b, ro), rd));
			near = sl > 0 ? 4 * err0 / sl : 0;
		}
	}
	for (k = 0; k + 1 < ne && nt < cap; k++) {
		double a = e[k], z = e[k + 1], c[5] = { 0, 0, 0, 0, 0 }, roots[4], big = 0;
		int deg = 4, nr, m;
		if (!(z > a))
			continue;
		for (i = 0; i < np; i++)
			if (pc[i].t0 <= a && pc[i].t1 >= z)
				for (m = 0; m < 5; m++)
					c[m] += pc[i].c[m];
		c[0] -= b->threshold;
		for (m = 0; m < 5; m++)
			big = fmax(big, fabs(c[m]));
		while (deg > 0 && !(fabs(c[deg]) > big * 1e-14))
			deg--;
		if (deg <= 0)
			continue;
		nr = poly_roots_in(c, deg, a, z, roots);
		for (m = 0; m < nr && nt < cap; m++) {
			double r = roots[m];
			int it;
			/* polish on the field itself (no cancellation against a
			 * far origin); keep the bracketed root if that wanders */
			for (it = 0; it < 2; it++) {
				vec3 q = v3_madd(ro, rd, r);
				double f = blob_field(b, q) - b->threshold, df = v3_dot(blob_gradient(b, q), rd), dt;
				if (df == 0)
					break;
				dt = -f / df;
				if (!(fabs(r + dt - roots[m]) <= 1e-3 * (z - a)))
					break;
				r += dt;
			}
			if (fabs(r) <= near || !(r > tmin && r < tmax))
				continue;
			if (nt > 0 && r <= t[nt - 1])
				continue; /* a root on a shared end, found twice */
			t[nt++] = r;
		}
	}
	if (pc != local) {
		free(pc);
		free(e);
	}
	return nt;
}
