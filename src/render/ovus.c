/* ovus.c - intersections, normals and the inside test of an ovus
 * (render/ovus.h).  The spindle is solved as the quartic of a spindle
 * torus in a frame scaled by its radius c and starting at its bounding
 * sphere's entry point (as the torus in shape.c), so no tolerance depends
 * on the ovus's size; a root belongs to the lemon (not the apple of the
 * same quartic) when it lies nearer the lemon's circle. */
#include "render/ovus.h"
#include "math/roots.h"
#include "render/sphere.h"

#include <math.h>

/* the spindle's residuals at p: lemon (circle centre across the axis) and
 * apple (the quartic's other branch) */
static void spindle_res(const struct rovus *o, vec3 p, double *lemon, double *apple)
{
	double h = sqrt(p.x * p.x + p.z * p.z), dy = p.y - o->v;
	double a = h + o->h, b = h - o->h;
	*lemon = fabs(a * a + dy * dy - o->c * o->c);
	*apple = fabs(b * b + dy * dy - o->c * o->c);
}

/* the spindle's quartic roots in (tmin, tmax); returns how many */
static int spindle_roots(const struct rovus *o, vec3 ro, vec3 rd, double tmin, double tmax,
			 double *out)
{
	double k = 1.0 / o->c, a = o->h * k;
	vec3 p = v3_scale(v3(ro.x, ro.y - o->v, ro.z), k), d = v3_scale(rd, k);
	double dl = v3_len(d);
	if (!(dl > 0))
		return 0;
	vec3 u = v3_scale(d, 1.0 / dl);
	double br = 1 + a, b = -v3_dot(p, u);
	vec3 fp = v3_madd(p, u, b);
	double l = v3_len(fp), disc = (br - l) * (br + l);
	if (!(disc >= 0))
		return 0;
	double s0, s1;
	shape_qroots(1.0, b, v3_dot(p, p) - br * br, disc, &s0, &s1);
	double lo = fmax(s0, tmin * dl), hi = fmin(s1, tmax * dl);
	if (!(lo <= hi))
		return 0;
	vec3 q = v3_madd(p, u, s0);
	double e = v3_dot(q, q) + a * a - 1, f = v3_dot(q, u), a2x = 4 * a * a;
	double w2 = u.x * u.x + u.z * u.z, w1 = q.x * u.x + q.z * u.z, w0 = q.x * q.x + q.z * q.z;
	double c[5] = { e * e - a2x * w0, 4 * e * f - 2 * a2x * w1, 4 * f * f + 2 * e - a2x * w2, 4 * f, 1 };
	double r[4];
	int nr = poly_roots_in(c, 4, lo - s0, hi - s0, r);
	for (int i = 0; i < nr; i++)
		out[i] = (r[i] + s0) / dl;
	return nr;
}

static int add(double *t, int *part, int n, int cap, double tt, int pt, double tmin, double tmax)
{
	if (!(tt > tmin && tt < tmax) || n >= cap)
		return n;
	int i = n;
	while (i > 0 && t[i - 1] > tt) {
		t[i] = t[i - 1];
		part[i] = part[i - 1];
		i--;
	}
	t[i] = tt;
	part[i] = pt;
	return n + 1;
}

int ovus_hits(const struct rovus *o, vec3 ro, vec3 rd, double tmin, double tmax,
	      double *t, int *part, int cap)
{
	int n = 0;
	double t0, t1;
	if (shape_sphere_roots(v3(0, 0, 0), o->B, ro, rd, &t0, &t1)) {
		if (ro.y + t0 * rd.y < o->bv)
			n = add(t, part, n, cap, t0, 0, tmin, tmax);
		if (ro.y + t1 * rd.y < o->bv)
			n = add(t, part, n, cap, t1, 0, tmin, tmax);
	}
	if (o->T > 0 && shape_sphere_roots(v3(0, o->B, 0), o->T, ro, rd, &t0, &t1)) {
		if (ro.y + t0 * rd.y > o->tv)
			n = add(t, part, n, cap, t0, 1, tmin, tmax);
		if (ro.y + t1 * rd.y > o->tv)
			n = add(t, part, n, cap, t1, 1, tmin, tmax);
	}
	if (o->bv < o->tv) {
		double r[4];
		int nr = spindle_roots(o, ro, rd, tmin, tmax, r);
		for (int i = 0; i < nr; i++) {
			vec3 p = v3_madd(ro, rd, r[i]);
			double lemon, apple;
			spindle_res(o, p, &lemon, &apple);
			if (p.y > o->bv && p.y < o->tv && lemon <= apple)
				n = add(t, part, n, cap, r[i], 2, tmin, tmax);
		}
	}
	return n;
}

vec3 ovus_normal(const struct rovus *o, int part, vec3 p)
{
	if (part == 0)
		return v3_norm(p);
	if (part == 1)
		return v3_norm(v3(p.x, p.y - o->B, p.z));
	double h = sqrt(p.x * p.x + p.z * p.z);
	if (!(h > 0))
		return v3(0, p.y > o->v ? 1 : -1, 0);
	double k = 1 + o->h / h;
	return v3_norm(v3(p.x * k, p.y - o->v, p.z * k));
}

bool ovus_inside(const struct rovus *o, vec3 p)
{
	if (v3_dot(p, p) < o->B * o->B)
		return true;
	vec3 q = v3(p.x, p.y - o->B, p.z);
	if (v3_dot(q, q) < o->T * o->T)
		return true;
	if (p.y > o->bv && p.y < o->tv) {
		double a = sqrt(p.x * p.x + p.z * p.z) + o->h, dy = p.y - o->v;
		return a * a + dy * dy < o->c * o->c;
	}
	return false;
}
