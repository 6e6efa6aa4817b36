/* poly.c - polynomial surfaces of order 2 to 4 (see poly.h). */
#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "render/poly.h"

int poly_nterms(int order)
{
	return (order + 1) * (order + 2) * (order + 3) / 6;
}

static double ipow(double x, int n)
{
	double r = 1;
	while (n-- > 0)
		r *= x;
	return r;
}

/* the sum of the terms at P, or of their magnitudes */
static double sum_terms(const double *coef, int order, vec3 P, bool magnitudes)
{
	double s = 0;
	int i, j, k, m = 0;
	for (i = order; i >= 0; i--)
		for (j = order - i; j >= 0; j--)
			for (k = order - i - j; k >= 0; k--) {
				double t = coef[m++] * ipow(P.x, i) * ipow(P.y, j) * ipow(P.z, k);
				s += magnitudes ? fabs(t) : t;
			}
	return s;
}

double poly_value(const double *coef, int order, vec3 P)
{
	return sum_terms(coef, order, P, false);
}

double poly_abs_terms(const double *coef, int order, vec3 P)
{
	return sum_terms(coef, order, P, true);
}

vec3 poly_gradient(const double *coef, int order, vec3 P)
{
	vec3 g = v3(0, 0, 0);
	int i, j, k, m = 0;
	for (i = order; i >= 0; i--)
		for (j = order - i; j >= 0; j--)
			for (k = order - i - j; k >= 0; k--) {
				double c = coef[m++];
				if (c == 0)
					continue;
				if (i)
					g.x += c * i * ipow(P.x, i - 1) * ipow(P.y, j) * ipow(P.z, k);
				if (j)
					g.y += c * j * ipow(P.x, i) * ipow(P.y, j - 1) * ipow(P.z, k);
				if (k)
					g.z += c * k * ipow(P.x, i) * ipow(P.y, j) * ipow(P.z, k - 1);
			}
	return g;
}

/* pw[a][*]: the coefficients in t of (o + d t)^a, a = 0..order */
static void powers(double o, double d, int order, double pw[POLY_MAX_ORDER + 1][POLY_MAX_ORDER + 1])
{
	int a, b;
	memset(pw, 0, sizeof(double) * (POLY_MAX_ORDER + 1) * (POLY_MAX_ORDER + 1));
	pw[0][0] = 1;
	for (a = 1; a <= order; a++)
		for (b = 0; b <= a; b++)
			pw[a][b] = o * pw[a - 1][b] + (b ? d * pw[a - 1][b - 1] : 0);
}

int poly_along_ray(const double *coef, int order, vec3 ro, vec3 rd, double *c)
{
	double px[POLY_MAX_ORDER + 1][POLY_MAX_ORDER + 1];
	double py[POLY_MAX_ORDER + 1][POLY_MAX_ORDER + 1];
	double pz[POLY_MAX_ORDER + 1][POLY_MAX_ORDER + 1];
	double big = 0;
	int i, j, k, m = 0, deg;
	powers(ro.x, rd.x, order, px);
	powers(ro.y, rd.y, order, py);
	powers(ro.z, rd.z, order, pz);
	for (i = 0; i <= order; i++)
		c[i] = 0;
	for (i = order; i >= 0; i--)
		for (j = order - i; j >= 0; j--)
			for (k = order - i - j; k >= 0; k--) {
				double cf = coef[m++], xy[2 * POLY_MAX_ORDER + 1];
				int a, b;
				if (cf == 0)
					continue;
				/* (x part) * (y part), then * (z part); degrees add to i+j+k */
				for (a = 0; a <= i + j; a++)
					xy[a] = 0;
				for (a = 0; a <= i; a++)
					for (b = 0; b <= j; b++)
						xy[a + b] += px[i][a] * py[j][b];
				for (a = 0; a <= i + j; a++)
					for (b = 0; b <= k; b++)
						c[a + b] += cf * xy[a] * pz[k][b];
			}
	for (i = 0; i <= order; i++)
		if (fabs(c[i]) > big)
			big = fabs(c[i]);
	/* a leading coefficient that is rounding noise against the others
	 * (the ray runs along an asymptotic direction) lowers the degree */
	deg = order;
	while (deg > 0 && !(fabs(c[deg]) > big * 1e-13))
		deg--;
	return deg;
}
