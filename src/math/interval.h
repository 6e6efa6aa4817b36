/* interval.h - the ray-parameter interval clip that the intersection tests
 * share: sort a pair of parameters, narrow an interval to a slab's. */
#ifndef STRAHL_MATH_INTERVAL_H
#define STRAHL_MATH_INTERVAL_H

/* *a <= *b afterwards (swapped when *a > *b) */
static inline void interval_sort(double *a, double *b)
{
	if (*a > *b) {
		double t = *a;
		*a = *b;
		*b = t;
	}
}

/* [*t0, *t1] narrowed to [a, b]: *t0 = a where a is above it, *t1 = b
 * where b is below it (empty when *t0 ends up not below *t1) */
static inline void interval_narrow(double a, double b, double *t0, double *t1)
{
	if (a > *t0)
		*t0 = a;
	if (b < *t1)
		*t1 = b;
}

#endif
