/* roots.h - real roots of low-degree polynomials on an interval, and the
 * rounding-error bound they and the intersection tests use. */
#ifndef STRAHL_MATH_ROOTS_H
#define STRAHL_MATH_ROOTS_H

#include <float.h>

/* Unit roundoff bound gamma(n) = n*eps/(1 - n*eps) (eps = DBL_EPSILON/2). */
static inline double fp_gamma(int n)
{
	double e = DBL_EPSILON * 0.5;
	return (n * e) / (1.0 - n * e);
}

#define ROOTS_MAX_DEG 10

/* Real roots of sum c[i] x^i (deg 1..10) in [lo, hi], sorted; returns the
 * count (at most deg; leading zero coefficients are dropped).  Isolates
 * monotonic intervals through the roots of the derivative, so no simple
 * root is missed. */
int poly_roots_in(const double *c, int deg, double lo, double hi, double *out);

#endif
