/* sweep.c - ray crossings, normals and the inside test of a sphere_sweep
 * (render/sweep.h).  Each segment is worked in the ray's own units: the
 * direction made unit and the origin moved to the ray's point nearest the
 * segment's bounding sphere, so the polynomials' coefficients do not
 * depend on how far the camera is, and every size scales alike. */
#include "render/sweep.h"
#include "math/roots.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PMAX 11   /* coefficients of a polynomial of degree 10 */
#define IMAX 256  /* covered intervals of one ray */

static double peval(const double *c, int deg, double x)
{
	double s = c[deg];
	for (int i = deg - 1; i >= 0; i--)
		s = s * x + c[i];
	return s;
}

/* r = a b (degrees da, db) */
static void pmul(const double *a, int da, const double *b, int db, double *r)
{
	for (int i = 0; i <= da + db; i++)
		r[i] = 0;
	for (int i = 0; i <= da; i++)
		for (int j = 0; j <= db; j++)
			r[i + j] += a[i] * b[j];
}

static void pderiv(const double *a, int da, double *r)
{
	for (int i = 1; i <= da; i++)
		r[i - 1] = i * a[i];
	if (da == 0)
		r[0] = 0;
}

/* the centre (xyz) and radius of segment g at u */
static void seg_at(const struct rsweep *w, const struct rsweep_seg *g, double u, vec3 *c, double *r)
{
	double v[4];
	for (int k = 0; k < 4; k++) {
		double s = 0;
		for (int i = w->deg; i >= 0; i--)
			s = s * u + g->coef[i][k];
		v[k] = s;
	}
	*c = v3(v[0], v[1], v[2]);
	*r = v[3];
}

struct cover {
	double tin, tout, uin, uout;
	int sin, sout;
};

/* The intervals (in tau, from the shifted origin) the segment's spheres
 * cover on the line o + tau d (d unit); returns how many were added.  The
 * origin is the line's point nearest the segment's bounding sphere. */
static int seg_cover(const struct rsweep *w, int si, vec3 o, vec3 d, struct cover *cv, int room)
{
	const struct rsweep_seg *g = &w->seg[si];
	int dg = w->deg;
	/* in units of the bounding radius (a power of two, so exact): the
	 * polynomials' fourth powers of sizes stay in range at any scale */
	int ex;
	frexp(g->bound[3], &ex);
	double k1 = ldexp(1.0, -ex);
	double W[3][4], R[4];
	for (int k = 0; k <= dg; k++) {
		W[0][k] = ((k == 0 ? o.x : 0) - g->coef[k][0]) * k1;
		W[1][k] = ((k == 0 ? o.y : 0) - g->coef[k][1]) * k1;
		W[2][k] = ((k == 0 ? o.z : 0) - g->coef[k][2]) * k1;
		R[k] = g->coef[k][3] * k1;
	}
	/* F(tau, u) = tau^2 + 2 tau a(u) + b(u): a = d.W, b = W.W - r^2 */
	double a[4], b[PMAX], sq[PMAX];
	for (int k = 0; k <= dg; k++)
		a[k] = d.x * W[0][k] + d.y * W[1][k] + d.z * W[2][k];
	pmul(R, dg, R, dg, b);
	for (int k = 0; k <= 2 * dg; k++)
		b[k] = -b[k];
	for (int c = 0; c < 3; c++) {
		pmul(W[c], dg, W[c], dg, sq);
		for (int k = 0; k <= 2 * dg; k++)
			b[k] += sq[k];
	}
	/* disc(u) = a^2 - b: the runs of u whose sphere the line meets */
	double disc[PMAX];
	pmul(a, dg, a, dg, disc);
	for (int k = 0; k <= 2 * dg; k++)
		disc[k] -= b[k];
	double brk[PMAX + 2];
	int nb = 0;
	brk[nb++] = 0;
	double dr[PMAX];
	int nd = poly_roots_in(disc, 2 * dg, 0, 1, dr);
	for (int i = 0; i < nd; i++)
		if (dr[i] > brk[nb - 1] && dr[i] < 1)
			brk[nb++] = dr[i];
	brk[nb++] = 1;
	/* the envelope: F = 0 and dF/du = 2 tau a' + b' = 0, tau eliminated:
	 * E(u) = b'^2 - 4 a a' b' + 4 a'^2 b */
	double da[4], db[PMAX], t1[PMAX], t2[PMAX], E[PMAX], er[PMAX];
	pderiv(a, dg, da);
	pderiv(b, 2 * dg, db);
	int dda = dg - 1 > 0 ? dg - 1 : 0, ddb = 2 * dg - 1;
	int de = 2 * ddb;
	pmul(db, ddb, db, ddb, E);
	pmul(a, dg, da, dda, t1);
	pmul(t1, dg + dda, db, ddb, t2);
	for (int k = 0; k <= dg + dda + ddb; k++)
		E[k] -= 4 * t2[k];
	pmul(da, dda, da, dda, t1);
	pmul(t1, 2 * dda, b, 2 * dg, t2);
	for (int k = 0; k <= 2 * dda + 2 * dg; k++)
		E[k] += 4 * t2[k];
	int ne = poly_roots_in(E, de, 0, 1, er);
	int n = 0;
	for (int i = 0; i + 1 < nb && n < room; i++) {
		double p = brk[i], q = brk[i + 1];
		if (!(peval(disc, 2 * dg, 0.5 * (p + q)) > 0))
			continue;
		struct cover c = { INFINITY, -INFINITY, 0, 0, si, si };
		double cand[PMAX + 2];
		int nc = 0;
		cand[nc++] = p;
		cand[nc++] = q;
		for (int j = 0; j < ne; j++)
			if (er[j] > p && er[j] < q)
				cand[nc++] = er[j];
		for (int j = 0; j < nc; j++) {
			double u = cand[j], A = peval(a, dg, u), D = peval(disc, 2 * dg, u);
			double s = sqrt(D > 0 ? D : 0);
			if (-A - s < c.tin) {
				c.tin = -A - s;
				c.uin = u;
			}
			if (-A + s > c.tout) {
				c.tout = -A + s;
				c.uout = u;
			}
		}
		c.tin = ldexp(c.tin, ex);
		c.tout = ldexp(c.tout, ex);
		cv[n++] = c;
	}
	return n;
}

static int cover_cmp(const void *x, const void *y)
{
	const struct cover *a = x, *b = y;
	return (a->tin > b->tin) - (a->tin < b->tin);
}

static int emit(struct sweep_hit *out, int n, int cap, double t, int seg, double u, double tmin,
		double tmax)
{
	if (!(t > tmin && t < tmax) || n >= cap)
		return n;
	out[n].t = t;
	out[n].seg = seg;
	out[n].u = u;
	return n + 1;
}

int sweep_hits(const struct rsweep *w, vec3 ro, vec3 rd, double tmin, double tmax,
	       struct sweep_hit *out, int cap)
{
	double dl = v3_len(rd);
	if (!(dl > 0))
		return 0;
	vec3 d = v3_scale(rd, 1.0 / dl);
	struct cover cv[IMAX];
	int nc = 0;
	double lo = tmin * dl, hi = tmax * dl;
	for (size_t i = 0; i < w->nseg && nc < IMAX; i++) {
		const double *bs = w->seg[i].bound;
		vec3 bc = v3(bs[0], bs[1], bs[2]);
		double sc = v3_dot(v3_sub(bc, ro), d);
		vec3 o = v3_madd(ro, d, sc);
		vec3 off = v3_sub(o, bc);
		if (v3_dot(off, off) > bs[3] * bs[3] || sc + bs[3] < lo || sc - bs[3] > hi)
			continue;
		int k = seg_cover(w, (int)i, o, d, cv + nc, IMAX - nc);
		for (int j = 0; j < k; j++) {
			cv[nc + j].tin += sc;
			cv[nc + j].tout += sc;
		}
		nc += k;
	}
	if (nc == 0)
		return 0;
	qsort(cv, (size_t)nc, sizeof cv[0], cover_cmp);
	int n = 0;
	struct cover cur = cv[0];
	for (int i = 1; i <= nc; i++) {
		if (i < nc && cv[i].tin <= cur.tout) {
			if (cv[i].tout > cur.tout) {
				cur.tout = cv[i].tout;
				cur.uout = cv[i].uout;
				cur.sout = cv[i].sout;
			}
			continue;
		}
		n = emit(out, n, cap, cur.tin / dl, cur.sin, cur.uin, tmin, tmax);
		n = emit(out, n, cap, cur.tout / dl, cur.sout, cur.uout, tmin, tmax);
		if (i < nc)
			cur = cv[i];
	}
	return n;
}

vec3 sweep_normal(const struct rsweep *w, int seg, double u, vec3 p)
{
	vec3 c;
	double r;
	seg_at(w, &w->seg[seg], u, &c, &r);
	vec3 n = v3_sub(p, c);
	double l = v3_len(n);
	return l > 0 ? v3_scale(n, 1.0 / l) : v3(0, 1, 0);
}

bool sweep_inside(const struct rsweep *w, vec3 p)
{
	for (size_t i = 0; i < w->nseg; i++) {
		const struct rsweep_seg *g = &w->seg[i];
		vec3 bc = v3(g->bound[0], g->bound[1], g->bound[2]), e = v3_sub(p, bc);
		if (v3_dot(e, e) > g->bound[3] * g->bound[3])
			continue;
		int dg = w->deg;
		/* h(u) = |p - C(u)|^2 - r(u)^2: negative somewhere on [0, 1]? */
		double h[PMAX], sq[PMAX], P[4], R[4];
		const double pc[3] = { p.x, p.y, p.z };
		for (int k = 0; k <= dg; k++)
			R[k] = g->coef[k][3];
		pmul(R, dg, R, dg, h);
		for (int k = 0; k <= 2 * dg; k++)
			h[k] = -h[k];
		for (int c = 0; c < 3; c++) {
			for (int k = 0; k <= dg; k++)
				P[k] = (k == 0 ? pc[c] : 0) - g->coef[k][c];
			pmul(P, dg, P, dg, sq);
			for (int k = 0; k <= 2 * dg; k++)
				h[k] += sq[k];
		}
		if (peval(h, 2 * dg, 0) < 0 || peval(h, 2 * dg, 1) < 0)
			return true;
		double dh[PMAX], cr[PMAX];
		pderiv(h, 2 * dg, dh);
		int nr = poly_roots_in(dh, 2 * dg - 1, 0, 1, cr);
		for (int j = 0; j < nr; j++)
			if (peval(h, 2 * dg, cr[j]) < 0)
				return true;
	}
	return false;
}
