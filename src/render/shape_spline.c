/* shape_spline.c - prism, lathe and sor (shape_spline.h), as POV-Ray 3.7
 * defines them: the same polynomials in the segment parameter w (prism:
 * the curve meets the ray's shadow on the curve's plane; lathe: the
 * turned curve, degree 2, 4 or 6 in w; sor: r^2(h) against the ray, a
 * cubic in t), the same caps, normals and inside rules.
 *
 * Scale-free: every root comes from math/roots.c, which brackets each
 * real root between the turning points (so POV-Ray's `sturm`, its choice
 * of the careful solver, is what strahl always does); the ray starts at
 * its entry into the object's box, so that far origins do not cancel; the
 * only thresholds are relative (a direction component against the
 * direction's length, w against [0, 1]). */
#include "render/shape_spline.h"

#include <float.h>
#include <math.h>

#include "math/roots.h"

/* w a hair outside [0, 1] still counts: a root at a joint between two
 * segments must not fall through both (w is dimensionless) */
#define W_SLACK 1e-12
/* POV-Ray's EPSILON on its unit direction: a component this small
 * relative to the direction is none */
#define DIR_TINY 1e-10

static double cub(const double *a, const double *b, const double *c, const double *d, int j, double w)
{
	return ((a[j] * w + b[j]) * w + c[j]) * w + d[j];
}

static double seg_at(const struct rspline_seg *s, int j, double w) { return cub(s->a, s->b, s->c, s->d, j, w); }

static double seg_slope(const struct rspline_seg *s, int j, double w)
{
	return (3 * s->a[j] * w + 2 * s->b[j]) * w + s->c[j];
}

/* roots of c (degree deg) in w in [0, 1], slightly widened, clamped */
static int w_roots(const double *c, int deg, double *w)
{
	int n = poly_roots_in(c, deg, -W_SLACK, 1 + W_SLACK, w);
	for (int i = 0; i < n; i++)
		w[i] = dclamp(w[i], 0, 1);
	return n;
}

/* the ray's parameter range in the box grown by a relative hair; false
 * when it misses */
static bool box_range(const struct rspline *s, vec3 ro, vec3 rd, double *t0, double *t1)
{
	double g = 1e-9 * s->mag, lo = -INFINITY, hi = INFINITY;
	for (int i = 0; i < 3; i++) {
		double o = v3_comp(ro, i), d = v3_comp(rd, i);
		double a = v3_comp(s->blo, i) - g, b = v3_comp(s->bhi, i) + g;
		if (d == 0) {
			if (o < a || o > b)
				return false;
			continue;
		}
		double ta = (a - o) / d, tb = (b - o) / d;
		lo = fmax(lo, fmin(ta, tb));
		hi = fmin(hi, fmax(ta, tb));
	}
	if (!(lo <= hi))
		return false;
	*t0 = lo;
	*t1 = hi;
	return true;
}

struct hitbuf {
	struct spline_hit *h;
	int n, cap;
	double shift, dl, tmin, tmax; /* t along the unit direction from the shifted origin */
};

static void add(struct hitbuf *b, double t, int part, double w)
{
	t = (t + b->shift) / b->dl;
	if (!(t > b->tmin && t < b->tmax) || b->n >= b->cap)
		return;
	b->h[b->n].t = t;
	b->h[b->n].w = w;
	b->h[b->n].part = part;
	b->n++;
}

/* ---- prism ---------------------------------------------------------------- */

/* Is (u, v) inside the curves: an odd number of them cross the ray from
 * (u, v) towards +u (POV-Ray's in_curve). */
static bool in_curve(const struct rspline *s, double u, double v)
{
	if (!(u >= s->lo[0] && u <= s->hi[0] && v >= s->lo[1] && v <= s->hi[1]))
		return false;
	int nc = 0;
	for (size_t i = 0; i < s->n; i++) {
		const struct rspline_seg *g = &s->s[i];
		if (!(v >= g->lo[1] && v <= g->hi[1] && u <= g->hi[0]))
			continue;
		double c[4] = { g->d[1] - v, g->c[1], g->b[1], g->a[1] }, w[3];
		int n = poly_roots_in(c, s->deg, 0, 1, w);
		for (int k = 0; k < n; k++)
			if (seg_at(g, 0, w[k]) >= u)
				nc++;
	}
	return (nc & 1) != 0;
}

/* the caps: the planes y = h1 (base) and y = h2, inside the curves (the
 * conic prism's curves scaled by the height) */
static void prism_caps(const struct rspline *s, vec3 P, vec3 D, double dl, struct hitbuf *b)
{
	if (!s->caps || !(fabs(D.y) > DIR_TINY * dl))
		return;
	for (int k = 0; k < 2; k++) {
		double h = k ? s->h1 : s->h2;
		if (s->conic && h == 0)
			continue;
		double t = (h - P.y) / D.y, u = P.x + t * D.x, v = P.z + t * D.z;
		if (s->conic) {
			u /= h;
			v /= h;
		}
		if (in_curve(s, u, v))
			add(b, t, k ? SPLINE_BASE : SPLINE_CAP, 0);
	}
}

static void prism_sides(const struct rspline *s, vec3 P, vec3 D, struct hitbuf *b)
{
	/* conic: the point Y (x(w), 1, y(w)) on the ray: k1 x + k2 y + k3 = 0 */
	double k1 = P.z * D.y - P.y * D.z, k2 = P.y * D.x - P.x * D.y, k3 = P.x * D.z - P.z * D.x;
	for (size_t i = 0; i < s->n; i++) {
		const struct rspline_seg *g = &s->s[i];
		double c[4], w[3];
		if (s->conic) {
			c[3] = g->a[0] * k1 + g->a[1] * k2;
			c[2] = g->b[0] * k1 + g->b[1] * k2;
			c[1] = g->c[0] * k1 + g->c[1] * k2;
			c[0] = g->d[0] * k1 + g->d[1] * k2 + k3;
		} else {
			/* the curve point minus P parallel to D (in x, z) */
			c[3] = g->a[0] * D.z - g->a[1] * D.x;
			c[2] = g->b[0] * D.z - g->b[1] * D.x;
			c[1] = g->c[0] * D.z - g->c[1] * D.x;
			c[0] = (g->d[0] - P.x) * D.z - (g->d[1] - P.z) * D.x;
		}
		int n = w_roots(c, s->deg, w);
		for (int k = 0; k < n; k++) {
			double x = seg_at(g, 0, w[k]), z = seg_at(g, 1, w[k]), t;
			if (s->conic) {
				double hx = D.x - x * D.y, hz = D.z - z * D.y;
				if (fabs(hx) >= fabs(hz)) {
					if (hx == 0)
						continue;
					t = (x * P.y - P.x) / hx;
				} else {
					t = (z * P.y - P.z) / hz;
				}
			} else {
				t = fabs(D.x) >= fabs(D.z) ? (x - P.x) / D.x : (z - P.z) / D.z;
			}
			double h = P.y + t * D.y;
			if (h >= s->h1 && h <= s->h2)
				add(b, t, (int)i, w[k]);
		}
	}
}

/* ---- lathe ---------------------------------------------------------------- */

/* out = a (degree na) * b (degree nb) */
static void pmul(const double *a, int na, const double *b, int nb, double *out)
{
	for (int i = 0; i <= na + nb; i++)
		out[i] = 0;
	for (int i = 0; i <= na; i++)
		for (int j = 0; j <= nb; j++)
			out[i + j] += a[i] * b[j];
}

static void lathe_hits(const struct rspline *s, vec3 P, vec3 D, double dl, double t0, double t1,
		       struct hitbuf *b)
{
	bool level = !(fabs(D.y) > DIR_TINY * dl);
	double rr = D.x * D.x + D.z * D.z, m = D.x * P.x + D.z * P.z, q = P.x * P.x + P.z * P.z;
	int deg = s->deg;
	for (size_t i = 0; i < s->n; i++) {
		const struct rspline_seg *g = &s->s[i];
		double w[6];
		int n;
		/* the segment's heights along the ray */
		if (level) {
			if (!(P.y >= g->lo[1] && P.y <= g->hi[1]))
				continue;
		} else {
			double ta = (g->lo[1] - P.y) / D.y, tb = (g->hi[1] - P.y) / D.y;
			double slack = 1e-9 * (fabs(ta) + fabs(tb));
			if (fmax(ta, tb) + slack < t0 || fmin(ta, tb) - slack > t1)
				continue;
		}
		double u[4] = { g->d[1] - P.y, g->c[1], g->b[1], g->a[1] };
		if (level) {
			/* a level ray: the heights y(w) = P.y, then the circle of
			 * radius x(w) at that height */
			n = w_roots(u, deg, w);
			for (int k = 0; k < n; k++) {
				double R = seg_at(g, 0, w[k]);
				double cq = q - R * R, disc = m * m - rr * cq;
				if (!(rr > 0) || disc < 0)
					continue;
				double qq = -(m + copysign(sqrt(disc), m));
				if (qq != 0) {
					add(b, cq / qq, (int)i, w[k]);
					add(b, qq / rr, (int)i, w[k]);
				}
			}
			continue;
		}
		/* t = u(w) / D.y; the horizontal distance to the axis times D.y:
		 * (D.x u + D.y P.x)^2 + (D.z u + D.y P.z)^2 = (D.y x(w))^2 */
		double gx[4], gz[4], hx[4], f[7], sq[7];
		for (int j = 0; j < 4; j++) {
			gx[j] = D.x * u[j];
			gz[j] = D.z * u[j];
		}
		gx[0] += D.y * P.x;
		gz[0] += D.y * P.z;
		hx[0] = D.y * g->d[0];
		hx[1] = D.y * g->c[0];
		hx[2] = D.y * g->b[0];
		hx[3] = D.y * g->a[0];
		pmul(gx, deg, gx, deg, f);
		pmul(gz, deg, gz, deg, sq);
		for (int j = 0; j <= 2 * deg; j++)
			f[j] += sq[j];
		pmul(hx, deg, hx, deg, sq);
		for (int j = 0; j <= 2 * deg; j++)
			f[j] -= sq[j];
		n = w_roots(f, 2 * deg, w);
		for (int k = 0; k < n; k++)
			add(b, (seg_at(g, 1, w[k]) - P.y) / D.y, (int)i, w[k]);
	}
}

/* ---- sor ------------------------------------------------------------------ */

static void sor_hits(const struct rspline *s, vec3 P, vec3 D, double dl, double t0, double t1,
		     struct hitbuf *b)
{
	bool level = !(fabs(D.y) > DIR_TINY * dl);
	if (s->caps && !level) {
		for (int k = 0; k < 2; k++) {
			double h = k ? s->h1 : s->h2, r2 = k ? s->base_r2 : s->cap_r2;
			if (!(r2 > 0))
				continue;
			double t = (h - P.y) / D.y, u = P.x + t * D.x, v = P.z + t * D.z;
			if (u * u + v * v <= r2)
				add(b, t, k ? SPLINE_BASE : SPLINE_CAP, 0);
		}
	}
	double rr = D.x * D.x + D.z * D.z, m = D.x * P.x + D.z * P.z, q = P.x * P.x + P.z * P.z;
	for (size_t i = 0; i < s->n; i++) {
		const struct rspline_seg *g = &s->s[i];
		double y0 = g->d[1], dy = g->c[1], lo = t0, hi = t1;
		if (level) {
			if (!(P.y >= y0 && P.y <= y0 + dy))
				continue;
		} else {
			double ta = (y0 - P.y) / D.y, tb = (y0 + dy - P.y) / D.y;
			lo = fmax(lo, fmin(ta, tb));
			hi = fmin(hi, fmax(ta, tb));
			double slack = 1e-12 * (fabs(lo) + fabs(hi));
			lo -= slack;
			hi += slack;
			if (!(lo <= hi))
				continue;
		}
		/* w(t) = s0 + s1 t; r^2(w(t)) - |P + t D|^2 (in x, z) */
		double s0 = (P.y - y0) / dy, s1 = D.y / dy;
		double l[2] = { s0, s1 }, l2[3], l3[4], c[4], t[3];
		pmul(l, 1, l, 1, l2);
		pmul(l2, 2, l, 1, l3);
		for (int j = 0; j < 4; j++)
			c[j] = g->a[0] * l3[j] + (j < 3 ? g->b[0] * l2[j] : 0) + (j < 2 ? g->c[0] * l[j] : 0);
		c[0] += g->d[0] - q;
		c[1] -= 2 * m;
		c[2] -= rr;
		int n = poly_roots_in(c, 3, lo, hi, t);
		for (int k = 0; k < n; k++)
			add(b, t[k], (int)i, dclamp(s0 + s1 * t[k], 0, 1));
	}
}

/* ---- the three ------------------------------------------------------------ */

int spline_hits(enum shape_kind kind, const struct rspline *s, vec3 ro, vec3 rd, double tmin,
		double tmax, struct spline_hit *out, int cap)
{
	/* along the unit direction: the polynomials' coefficients then have
	 * the object's own size, whatever the transform's scale */
	double t0, t1, dl = v3_len(rd);
	if (!(dl > 0 && dl < INFINITY))
		return 0;
	rd = v3_norm(rd);
	if (!box_range(s, ro, rd, &t0, &t1) || t1 <= tmin * dl || t0 >= tmax * dl)
		return 0;
	struct hitbuf b = { out, 0, cap, 0, dl, tmin, tmax };
	dl = 1; /* rd is unit from here */
	/* start at the box: the polynomials then see coordinates of the
	 * object's own size, however far the ray came from */
	if (t0 > 0) {
		b.shift = t0;
		ro = v3_madd(ro, rd, t0);
		t1 -= t0;
		t0 = 0;
	}
	switch (kind) {
	case SHAPE_PRISM:
		prism_caps(s, ro, rd, dl, &b);
		if (fabs(rd.x) > DIR_TINY * dl || fabs(rd.z) > DIR_TINY * dl || s->conic)
			prism_sides(s, ro, rd, &b);
		break;
	case SHAPE_LATHE:
		lathe_hits(s, ro, rd, dl, t0, t1, &b);
		break;
	default:
		sor_hits(s, ro, rd, dl, t0, t1, &b);
		break;
	}
	return b.n;
}

vec3 spline_normal(enum shape_kind kind, const struct rspline *s, int part, double w, vec3 p)
{
	vec3 n = v3(0, part == SPLINE_BASE ? -1 : 1, 0);
	if (part < 0 || (size_t)part >= s->n)
		return n;
	const struct rspline_seg *g = &s->s[part];
	switch (kind) {
	case SHAPE_PRISM: {
		double dx = seg_slope(g, 0, w), dz = seg_slope(g, 1, w);
		n = v3(dz, 0, -dx);
		if (s->conic && p.y != 0)
			n.y = -(p.x * n.x + p.z * n.z) / p.y;
		break;
	}
	case SHAPE_LATHE: {
		double r = sqrt(p.x * p.x + p.z * p.z);
		if (r > 0) {
			double dx = seg_slope(g, 0, w), dy = seg_slope(g, 1, w);
			n = v3(dy * p.x, -dx * r, dy * p.z);
		}
		break;
	}
	default: { /* sor: d(r^2)/dh at the point's own height */
		double wp = (p.y - g->d[1]) / g->c[1];
		n = v3(p.x, -0.5 * seg_slope(g, 0, wp) / g->c[1], p.z);
		break;
	}
	}
	if (!(v3_maxabs(n) > 0))
		return v3(0, 1, 0);
	return v3_norm(n);
}

static bool lathe_inside(const struct rspline *s, vec3 p)
{
	if (!(p.y >= s->h1 && p.y <= s->h2))
		return false;
	double r = sqrt(p.x * p.x + p.z * p.z);
	if (!(r >= s->r1 && r <= s->r2))
		return false;
	int nc = 0;
	for (size_t i = 0; i < s->n; i++) {
		const struct rspline_seg *g = &s->s[i];
		if (!(p.y >= g->lo[1] && p.y <= g->hi[1]))
			continue;
		double c[4] = { g->d[1] - p.y, g->c[1], g->b[1], g->a[1] }, w[3];
		int n = poly_roots_in(c, s->deg, 0, 1, w);
		for (int k = 0; k < n; k++)
			if (seg_at(g, 0, w[k]) >= r)
				nc++;
	}
	return (nc & 1) != 0;
}

static bool sor_inside(const struct rspline *s, vec3 p)
{
	if (!(p.y >= s->h1 && p.y <= s->h2))
		return false;
	double r0 = p.x * p.x + p.z * p.z;
	if (!(r0 <= s->r2 * s->r2))
		return false;
	for (size_t i = 0; i < s->n; i++) {
		const struct rspline_seg *g = &s->s[i];
		if (p.y >= g->d[1] && p.y <= g->d[1] + g->c[1])
			return r0 <= seg_at(g, 0, (p.y - g->d[1]) / g->c[1]);
	}
	return false;
}

bool spline_inside(enum shape_kind kind, const struct rspline *s, vec3 p)
{
	switch (kind) {
	case SHAPE_PRISM:
		if (!(p.y >= s->h1 && p.y < s->h2))
			return false;
		if (s->conic) {
			if (p.y == 0)
				return false;
			return in_curve(s, p.x / p.y, p.z / p.y);
		}
		return in_curve(s, p.x, p.z);
	case SHAPE_LATHE:
		return lathe_inside(s, p);
	default:
		return sor_inside(s, p);
	}
}
