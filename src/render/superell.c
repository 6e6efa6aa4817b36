/* superell.c - superellipsoids (see superell.h).
 *
 * The function is smooth wherever no coordinate is zero, so the ray's
 * span inside the cube is cut where it crosses the three coordinate
 * planes; each piece is sampled for sign changes, which are refined by
 * bisection to the last bit.  A root within the function's rounding error
 * of a ray that starts on the surface is that surface. */
#include <float.h>
#include <math.h>

#include "render/superell.h"
#include "math/interval.h"

static double apow(double x, double p)
{
	x = fabs(x);
	return x == 0 ? 0 : pow(x, p);
}

double superell_value(double e, double n, vec3 P)
{
	double a = apow(P.x, 2 / e) + apow(P.y, 2 / e);
	return apow(a, e / n) + apow(P.z, 2 / n) - 1;
}

vec3 superell_gradient(double e, double n, vec3 P)
{
	double a = apow(P.x, 2 / e) + apow(P.y, 2 / e), k = a > 0 ? (2 / n) * apow(a, e / n - 1) : 0;
	vec3 g;
	g.x = k * apow(P.x, 2 / e - 1) * (P.x < 0 ? -1 : 1);
	g.y = k * apow(P.y, 2 / e - 1) * (P.y < 0 ? -1 : 1);
	g.z = (2 / n) * apow(P.z, 2 / n - 1) * (P.z < 0 ? -1 : 1);
	if (!isfinite(g.x) || !isfinite(g.y) || !isfinite(g.z)) {
		/* an edge of a box-like one: the largest coordinate decides */
		double ax = fabs(P.x), ay = fabs(P.y), az = fabs(P.z);
		g = ax >= ay && ax >= az ? v3(P.x, 0, 0) : ay >= az ? v3(0, P.y, 0) : v3(0, 0, P.z);
	}
	return g;
}

static double fval(double e, double n, vec3 ro, vec3 rd, double t)
{
	return superell_value(e, n, v3_madd(ro, rd, t));
}

#define SE_SAMPLES 24

int superell_hits(double e, double n, vec3 ro, vec3 rd, double tmin, double tmax, double *t, int cap)
{
	double t0 = tmin, t1 = tmax, cut[5], near = -1;
	int nc = 0, nt = 0, i, k;
	/* the cube */
	for (i = 0; i < 3; i++) {
		double o = v3_comp(ro, i), d = v3_comp(rd, i), a, b;
		if (d == 0) {
			if (o < -1 || o > 1)
				return 0;
			continue;
		}
		a = (-1 - o) / d;
		b = (1 - o) / d;
		interval_sort(&a, &b);
		interval_narrow(a, b, &t0, &t1);
	}
	if (!(t0 < t1))
		return 0;
	{
		double f0 = superell_value(e, n, ro);
		if (fabs(f0) <= 64 * DBL_EPSILON * 4) {
			vec3 g = superell_gradient(e, n, ro);
			double sl = fabs(v3_dot(g, rd));
			near = sl > 0 ? 4 * 64 * DBL_EPSILON * 4 / sl : 0;
		}
	}
	cut[nc++] = t0;
	for (i = 0; i < 3; i++) {
		double d = v3_comp(rd, i);
		if (d != 0) {
			double c = -v3_comp(ro, i) / d;
			if (c > t0 && c < t1)
				cut[nc++] = c;
		}
	}
	cut[nc++] = t1;
	for (i = 1; i < nc; i++) /* sort the few cuts */
		for (k = i; k > 0 && cut[k] < cut[k - 1]; k--) {
			double s = cut[k];
			cut[k] = cut[k - 1];
			cut[k - 1] = s;
		}
	for (i = 0; i + 1 < nc && nt < cap; i++) {
		double a = cut[i], b = cut[i + 1], pa = a, fa = fval(e, n, ro, rd, a);
		if (!(b > a))
			continue;
		for (k = 1; k <= SE_SAMPLES && nt < cap; k++) {
			double pb = k == SE_SAMPLES ? b : a + (b - a) * k / SE_SAMPLES, fb = fval(e, n, ro, rd, pb);
			if ((fa < 0) != (fb < 0)) {
				double lo = pa, hi = pb, flo = fa;
				int it;
				for (it = 0; it < 200; it++) {
					double mid = 0.5 * (lo + hi), fm;
					if (!(mid > lo && mid < hi))
						break;
					fm = fval(e, n, ro, rd, mid);
					if ((fm < 0) == (flo < 0)) {
						lo = mid;
						flo = fm;
					} else {
						hi = mid;
					}
				}
				{
					double r = 0.5 * (lo + hi);
					if (fabs(r) > near && r > tmin && r < tmax && (nt == 0 || r > t[nt - 1]))
						t[nt++] = r;
				}
			}
			pa = pb;
			fa = fb;
		}
	}
	return nt;
}
