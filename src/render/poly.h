/* poly.h - polynomial surfaces p(x, y, z) = 0 of order 2 to 4 (POV-Ray's
 * quadric, cubic, quartic and poly), inside where p < 0.
 *
 * Coefficients are in POV-Ray's order: the terms x^i y^j z^k with
 * i + j + k <= n, i from n down to 0, then j from n - i down to 0, then k
 * from n - i - j down to 0 (x^4, x^3 y, x^3 z, x^3, x^2 y^2, ... z, 1 for a
 * quartic: 35 terms).
 */
#ifndef STRAHL_RENDER_POLY_H
#define STRAHL_RENDER_POLY_H

#include "math/vec.h"

#define POLY_MAX_ORDER 4

/* number of terms of a polynomial of order n: (n+1)(n+2)(n+3)/6 */
int poly_nterms(int order);
/* p(P) */
double poly_value(const double *coef, int order, vec3 P);
/* sum of |each term| at P: p(P) is computed to within a few ulps of it */
double poly_abs_terms(const double *coef, int order, vec3 P);
/* grad p(P) (not normalised) */
vec3 poly_gradient(const double *coef, int order, vec3 P);
/* c[0..order]: p(ro + t rd) = sum c[i] t^i; returns the degree in t after
 * dropping leading coefficients negligible against the others */
int poly_along_ray(const double *coef, int order, vec3 ro, vec3 rd, double *c);

#endif
