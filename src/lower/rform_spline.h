/* rform_spline.h - the render form of prism, lathe and sor (lowering fills
 * it, src/lower/lower_spline.c; the tracer reads it, render/shape_spline.h).
 *
 * Every segment is a cubic in its parameter w on [0, 1] (the linear and
 * quadratic ones have zero leading coefficients):
 *   x(w) = ((a[0] w + b[0]) w + c[0]) w + d[0], y(w) likewise with [1].
 * prism: (x, y) is the curve in the plane y = 0 of the object (x, z there),
 *        swept from h1 to h2 (linear) or scaled by the height (conic).
 * lathe: x is the radius, y the height.
 * sor:   x is the squared radius, y the height, linear in w (y(w) =
 *        c[1] w + d[1], rising): POV-Ray's cubic r^2(h) in a local
 *        parameter. */
#ifndef STRAHL_LOWER_RFORM_SPLINE_H
#define STRAHL_LOWER_RFORM_SPLINE_H

#include <stdbool.h>
#include <stddef.h>

#include "math/vec.h"

struct rspline_seg {
	double a[2], b[2], c[2], d[2];
	double lo[2], hi[2]; /* the curve's extent over w in [0, 1] (sor: x is r^2) */
};

struct rspline {
	int deg;             /* highest degree of a segment in w: 1 to 3 */
	bool conic;          /* prism: conic_sweep */
	bool caps;           /* prism, sor: closed (not open) */
	double h1, h2;       /* prism: the heights; lathe, sor: the curve's height range */
	double r1, r2;       /* lathe: least and greatest x; sor: greatest radius */
	double lo[2], hi[2]; /* prism: the curve's extent */
	double base_r2, cap_r2; /* sor: squared radius of the base and cap discs */
	vec3 blo, bhi;       /* the object's box in its own space */
	double mag;          /* magnitude of the coordinates (error bounds) */
	size_t n;
	const struct rspline_seg *s;
};

#endif
