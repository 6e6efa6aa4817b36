/* roots.c - real roots of polynomials of degree 1 to 10 (roots.h). */
#include "math/roots.h"

#include <float.h>
#include <math.h>

static double peval(const double *c, int deg, double x)
{
	double s = c[deg];
	for (int i = deg - 1; i >= 0; i--)
		s = s * x + c[i];
	return s;
}

/* Bound on the rounding error of peval at x: gamma(2 deg + 1) sum |c_i| |x|^i
 * (Horner; the coefficients are taken as exact). */
static double peval_err(const double *c, int deg, double x)
{
	double ax = fabs(x), s = fabs(c[deg]);
	for (int i = deg - 1; i >= 0; i--)
		s = s * ax + fabs(c[i]);
	return fp_gamma(2 * deg + 1) * s;
}

/* Root of a monotonic polynomial in [a, b] with f(a), f(b) of opposite
 * signs: Newton steps guarded by bisection. */
static double bracket_root(const double *c, const double *dc, int deg, double a, double b,
			   double fa)
{
	double x = 0.5 * (a + b);
	for (int it = 0; it < 200; it++) {
		double fx = peval(c, deg, x);
		if (fx == 0)
			return x;
		if ((fx < 0) == (fa < 0)) {
			a = x;
			fa = fx;
		} else {
			b = x;
		}
		double dfx = peval(dc, deg - 1, x);
		double nx = dfx != 0 ? x - fx / dfx : 0.5 * (a + b);
		if (!(nx > a && nx < b))
			nx = 0.5 * (a + b);
		if (nx == x || b - a <= 4 * DBL_EPSILON * fmax(fabs(a), fabs(b)))
			return nx;
		x = nx;
	}
	return x;
}

int poly_roots_in(const double *c, int deg, double lo, double hi, double *out)
{
	while (deg > 0 && c[deg] == 0)
		deg--;
	if (deg <= 0 || deg > ROOTS_MAX_DEG || !(lo <= hi))
		return 0;
	if (deg == 1) {
		double x = -c[0] / c[1];
		if (x >= lo && x <= hi) {
			out[0] = x;
			return 1;
		}
		return 0;
	}
	double dc[ROOTS_MAX_DEG];
	for (int i = 1; i <= deg; i++)
		dc[i - 1] = c[i] * i;
	double crit[ROOTS_MAX_DEG];
	int ncrit = poly_roots_in(dc, deg - 1, lo, hi, crit);
	double pts[ROOTS_MAX_DEG + 2];
	int np = 0;
	pts[np++] = lo;
	for (int i = 0; i < ncrit; i++)
		if (crit[i] > pts[np - 1] && crit[i] < hi)
			pts[np++] = crit[i];
	pts[np++] = hi;
	int n = 0;
	for (int i = 0; i + 1 < np; i++) {
		double a = pts[i], b = pts[i + 1];
		double fa = peval(c, deg, a), fb = peval(c, deg, b);
		/* At an extremum a value within its rounding error of zero is a
		 * (double) root: a tangent ray touches the surface there, and the
		 * sign of fa is noise, so no bracket would ever find it. */
		if (i > 0 && fabs(fa) <= peval_err(c, deg, a))
			fa = 0;
		if (i + 2 < np && fabs(fb) <= peval_err(c, deg, b))
			fb = 0;
		if (fa == 0) {
			if (n == 0 || out[n - 1] != a)
				out[n++] = a;
			continue;
		}
		if (fb == 0) {
			if (i + 2 == np)
				out[n++] = b;
			continue;
		}
		if ((fa < 0) != (fb < 0))
			out[n++] = bracket_root(c, dc, deg, a, b, fa);
	}
	return n;
}
