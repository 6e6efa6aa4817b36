/* text.c - POV-Ray's text object (text.h): ray intersection with the
 * extruded glyphs and the inside test (the outlines are read by the front
 * end, front/font.c, and bounded by lowering).
 *
 * Intersection: the caps are the planes z = 0 and z = thickness, hit where
 * the glyph's outline contains the point; the side walls are the outline
 * segments swept along z.  Along a segment the ray's projection onto the
 * xy plane is a line a x + b y + c = 0; a line segment meets it at one
 * parameter, a quadratic Bezier at the roots of one quadratic (taken in its
 * cancellation-free form).  Segment parameters are accepted with a margin
 * of a few ulps (they are relative to the segment), so that a ray through
 * a shared end point does not slip between two segments.
 */
#include "render/text.h"
#include "math/interval.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* margin on a segment parameter in [0, 1] */
#define SEG_SLACK (64 * DBL_EPSILON)

static void zrange(const struct rtext *t, double *z0, double *z1)
{
	*z0 = fmin(0, t->thickness);
	*z1 = fmax(0, t->thickness);
}

/* ---- inside ------------------------------------------------------------ */

static double bez(double p0, double p1, double p2, double s)
{
	double r = 1 - s;
	return r * r * p0 + 2 * s * r * p1 + s * s * p2;
}

/* The parameter in [sa, sb] where the quadratic A s^2 + B s + C is zero,
 * given that it changes sign (or reaches zero) on that monotonic piece. */
static double piece_root(double A, double B, double C, double sa, double sb)
{
	double r1, r2;
	if (A == 0) {
		r1 = r2 = B != 0 ? -C / B : sa;
	} else {
		double disc = fmax(0, B * B - 4 * A * C);
		double q = -0.5 * (B + copysign(sqrt(disc), B));
		if (q == 0) {
			r1 = r2 = 0;
		} else {
			r1 = q / A;
			r2 = C / q;
		}
	}
	/* the one nearer the piece, clamped into it */
	double d1 = r1 < sa ? sa - r1 : (r1 > sb ? r1 - sb : 0);
	double d2 = r2 < sa ? sa - r2 : (r2 > sb ? r2 - sb : 0);
	double r = d1 <= d2 ? r1 : r2;
	if (!(r >= sa))
		r = sa;
	if (r > sb)
		r = sb;
	return r;
}

/* Crossings of the ray from (px, py) towards +x with segment q: a point
 * counts as above when y >= py (the half-open rule, so shared end points
 * count once). */
static int seg_crossings(const struct text_seg *q, double px, double py)
{
	if (q->line) {
		if ((q->y0 >= py) == (q->y2 >= py))
			return 0;
		double xc = q->x0 + (py - q->y0) * (q->x2 - q->x0) / (q->y2 - q->y0);
		return xc > px;
	}
	double y0 = q->y0, y1 = q->y1, y2 = q->y2;
	if ((y0 < py && y1 < py && y2 < py) || (y0 >= py && y1 >= py && y2 >= py))
		return 0;
	double A = y0 - 2 * y1 + y2, B = 2 * (y1 - y0), C = y0 - py;
	/* split at the y extremum into monotonic pieces */
	double sp[3], yp[3];
	int np = 0;
	sp[np] = 0;
	yp[np++] = y0;
	if (A != 0) {
		double se = (y0 - y1) / A;
		if (se > 0 && se < 1) {
			sp[np] = se;
			yp[np++] = bez(y0, y1, y2, se);
		}
	}
	sp[np] = 1;
	yp[np++] = y2;
	int n = 0;
	for (int i = 0; i + 1 < np; i++) {
		if ((yp[i] >= py) == (yp[i + 1] >= py))
			continue;
		double s = piece_root(A, B, C, sp[i], sp[i + 1]);
		if (bez(q->x0, q->x1, q->x2, s) > px)
			n++;
	}
	return n;
}

bool text_glyph_inside(const struct text_glyph *g, double x, double y)
{
	if (!g->nseg || x < g->lo[0] || x > g->hi[0] || y < g->lo[1] || y > g->hi[1])
		return false;
	int n = 0;
	for (size_t i = 0; i < g->nseg; i++)
		n += seg_crossings(&g->seg[i], x, y);
	return (n & 1) != 0;
}

bool text_inside(const struct rtext *t, vec3 p)
{
	double z0, z1;
	zrange(t, &z0, &z1);
	if (!(p.z >= z0 && p.z <= z1))
		return false;
	for (size_t i = 0; i < t->nglyphs; i++) {
		const struct text_glyph *g = &t->g[i];
		if (text_glyph_inside(g, p.x - g->dx, p.y - g->dy))
			return true;
	}
	return false;
}

/* ---- intersection ------------------------------------------------------ */

/* Add a hit; with the buffer full, the farthest one gives way to a nearer
 * one, so the nearest hits survive however many glyphs a ray crosses. */
static int push(struct text_hit *buf, int n, int cap, double t, double tmin, double tmax, vec3 nn)
{
	if (!(t > tmin && t < tmax) || cap <= 0)
		return n;
	if (n >= cap) {
		int far = 0;
		for (int i = 1; i < n; i++)
			if (buf[i].t > buf[far].t)
				far = i;
		if (!(t < buf[far].t))
			return n;
		buf[far].t = t;
		buf[far].n = nn;
		return n;
	}
	buf[n].t = t;
	buf[n].n = nn;
	return n + 1;
}

/* Slab test of the ray against a glyph's box, widened by a relative
 * margin. */
static bool box_maybe(const struct text_glyph *g, double z0, double z1, vec3 o, vec3 d,
		      double tmin, double tmax)
{
	double lo[3] = { g->lo[0], g->lo[1], z0 }, hi[3] = { g->hi[0], g->hi[1], z1 };
	double ov[3] = { o.x, o.y, o.z }, dv[3] = { d.x, d.y, d.z };
	double tn = tmin, tf = tmax;
	for (int i = 0; i < 3; i++) {
		double m = 1e-9 * (fabs(lo[i]) + fabs(hi[i]) + (hi[i] - lo[i]));
		double a = lo[i] - m, b = hi[i] + m;
		if (dv[i] == 0) {
			if (ov[i] < a || ov[i] > b)
				return false;
			continue;
		}
		double t0 = (a - ov[i]) / dv[i], t1 = (b - ov[i]) / dv[i];
		interval_sort(&t0, &t1);
		interval_narrow(t0, t1, &tn, &tf);
	}
	return tn <= tf;
}

static int glyph_hits(const struct text_glyph *g, double z0, double z1, vec3 P, vec3 D,
		      double tmin, double tmax, struct text_hit *buf, int n, int cap)
{
	/* caps */
	if (D.z != 0) {
		double t0 = (z0 - P.z) / D.z, t1 = (z1 - P.z) / D.z;
		if (t0 > tmin && t0 < tmax &&
		    text_glyph_inside(g, P.x + t0 * D.x, P.y + t0 * D.y))
			n = push(buf, n, cap, t0, tmin, tmax, v3(0, 0, -1));
		if (t1 > tmin && t1 < tmax &&
		    text_glyph_inside(g, P.x + t1 * D.x, P.y + t1 * D.y))
			n = push(buf, n, cap, t1, tmin, tmax, v3(0, 0, 1));
	}
	if (D.x == 0 && D.y == 0)
		return n;
	bool usex = fabs(D.x) >= fabs(D.y);
	double a = D.y, b = -D.x, c = P.y * D.x - P.x * D.y;
	for (size_t i = 0; i < g->nseg; i++) {
		const struct text_seg *q = &g->seg[i];
		double ss[2];
		int ns = 0;
		if (q->line) {
			double ex = q->x2 - q->x0, ey = q->y2 - q->y0;
			double den = ex * D.y - ey * D.x;
			if (den == 0)
				continue;
			double wx = P.x - q->x0, wy = P.y - q->y0;
			double s = (wx * D.y - wy * D.x) / den;
			if (!(s >= -SEG_SLACK && s <= 1 + SEG_SLACK))
				continue;
			double t = (wx * ey - wy * ex) / den;
			double z = P.z + t * D.z;
			if (z >= z0 && z <= z1)
				n = push(buf, n, cap, t, tmin, tmax, v3_norm(v3(-ey, ex, 0)));
			continue;
		}
		double xt2 = q->x0 - 2 * q->x1 + q->x2, xt1 = 2 * (q->x1 - q->x0);
		double yt2 = q->y0 - 2 * q->y1 + q->y2, yt1 = 2 * (q->y1 - q->y0);
		double C2 = a * xt2 + b * yt2, C1 = a * xt1 + b * yt1, C0 = a * q->x0 + b * q->y0 + c;
		if (C2 == 0) {
			if (C1 != 0)
				ss[ns++] = -C0 / C1;
		} else {
			double disc = C1 * C1 - 4 * C2 * C0;
			if (disc < 0)
				continue;
			double qq = -0.5 * (C1 + copysign(sqrt(disc), C1));
			if (qq != 0) {
				ss[ns++] = qq / C2;
				ss[ns++] = C0 / qq;
			} else if (-C0 / C2 >= 0) {
				ss[ns++] = sqrt(-C0 / C2);
				ss[ns++] = -ss[0];
			}
		}
		for (int k = 0; k < ns; k++) {
			double s = ss[k];
			if (!(s >= -SEG_SLACK && s <= 1 + SEG_SLACK))
				continue;
			double X = bez(q->x0, q->x1, q->x2, s), Y = bez(q->y0, q->y1, q->y2, s);
			double t = usex ? (X - P.x) / D.x : (Y - P.y) / D.y;
			double z = P.z + t * D.z;
			if (!(z >= z0 && z <= z1))
				continue;
			vec3 nn = v3(-(2 * yt2 * s + yt1), 2 * xt2 * s + xt1, 0);
			if (!(v3_dot(nn, nn) > 0))
				continue;
			n = push(buf, n, cap, t, tmin, tmax, v3_norm(nn));
		}
	}
	return n;
}

int text_hits(const struct rtext *t, vec3 ro, vec3 rd, double tmin, double tmax,
	      struct text_hit *buf, int cap)
{
	double z0, z1;
	zrange(t, &z0, &z1);
	/* solved along rd scaled by the power of two nearest 1/|rd|: a scaled
	 * object (rd ~ 1/S) would otherwise square rd into the quadratics'
	 * coefficients and leave the range of doubles beyond S ~ 1e+-154;
	 * every step is homogeneous in rd, so the exact scaling changes no
	 * bit of the hits */
	int e;
	double dl = v3_len(rd);
	if (!(dl > 0) || !isfinite(dl))
		return 0;
	frexp(dl, &e);
	vec3 D = v3_scale(rd, ldexp(1, -e));
	double lo = ldexp(tmin, e), hi = ldexp(tmax, e);
	int n = 0;
	for (size_t i = 0; i < t->nglyphs; i++) {
		const struct text_glyph *g = &t->g[i];
		if (!g->nseg)
			continue;
		vec3 P = v3(ro.x - g->dx, ro.y - g->dy, ro.z);
		if (!box_maybe(g, z0, z1, P, D, lo, hi))
			continue;
		n = glyph_hits(g, z0, z1, P, D, lo, hi, buf, n, cap);
	}
	for (int i = 0; i < n; i++)
		buf[i].t = ldexp(buf[i].t, -e);
	return n;
}
