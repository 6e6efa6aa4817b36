/* fnuv.c - the bounds of a function of (u, v) over a rectangle that
 * POV-Ray 3.7's parametric uses (fnvm.h fn_uv_bounds): along each edge
 * the two corner values widened by what the slope bound g allows between
 * them, then the same across, from the edges' bounds. */
#include "math/fnvm.h"

#include <math.h>

/* the values a and b dx apart, and what lies between under slope g */
static void span(double dx, double a, double b, double g, double *lo, double *hi)
{
	double dy = fabs(a - b), ofs = g * (dx - dy / g) / 2;
	if (ofs < 0)
		ofs = 0;
	*hi = (a < b ? b : a) + ofs;
	*lo = (b < a ? b : a) - ofs;
}

void fn_uv_bounds4(const double f[4], double thr, double du, double dv, double g, double *lo, double *hi)
{
	double lo0, hi0, lo1, hi1, junk;
	span(dv, f[0] - thr, f[1] - thr, g, &lo0, &hi0);
	span(dv, f[2] - thr, f[3] - thr, g, &lo1, &hi1);
	span(du, hi0, hi1, g, &junk, hi);
	span(du, lo0, lo1, g, lo, &junk);
}

void fn_uv_bounds(double (*at)(const void *user, double u, double v), const void *user, double thr, double u0,
		  double v0, double u1, double v1, double g, double *lo, double *hi)
{
	double f[4];
	f[0] = at(user, u0, v0);
	f[1] = at(user, u0, v1);
	f[2] = at(user, u1, v0);
	f[3] = at(user, u1, v1);
	fn_uv_bounds4(f, thr, u1 - u0, v1 - v0, g, lo, hi);
}
