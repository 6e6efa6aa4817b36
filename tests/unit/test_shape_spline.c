/* test_shape_spline.c - prism, lathe and sor (src/render/shape_spline.c) on hand
 * made render forms: a square prism, a cylinder turned from a line and
 * from a sor, against their closed forms; the even-odd inside of a prism
 * with a hole; the lathe's degree-6 roots; the same hits, scaled, at
 * 1e-100 and 1e100. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "math/roots.h"
#include "render/shape_spline.h"

static void assert_near(double a, double b, double tol)
{
	if (!(fabs(a - b) <= tol)) {
		fprintf(stderr, "%.17g != %.17g (tol %g)\n", a, b, tol);
		fail();
	}
}

/* a linear segment from p to q, scaled by k */
static void line(struct rspline_seg *g, double px, double py, double qx, double qy, double k)
{
	memset(g, 0, sizeof *g);
	g->c[0] = (qx - px) * k;
	g->c[1] = (qy - py) * k;
	g->d[0] = px * k;
	g->d[1] = py * k;
	g->lo[0] = fmin(px, qx) * k;
	g->hi[0] = fmax(px, qx) * k;
	g->lo[1] = fmin(py, qy) * k;
	g->hi[1] = fmax(py, qy) * k;
}

/* the square |x|, |z| <= 1 (and, with hole, minus |x|, |z| <= 0.5) swept
 * from y = 0 to 1, all scaled by k */
static void square_prism(struct rspline *s, struct rspline_seg *g, bool hole, double k)
{
	static const double sq[5][2] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 }, { -1, -1 } };
	memset(s, 0, sizeof *s);
	size_t n = 0;
	for (int i = 0; i < 4; i++)
		line(&g[n++], sq[i][0], sq[i][1], sq[i + 1][0], sq[i + 1][1], k);
	if (hole)
		for (int i = 0; i < 4; i++)
			line(&g[n++], 0.5 * sq[i][0], 0.5 * sq[i][1], 0.5 * sq[i + 1][0], 0.5 * sq[i + 1][1], k);
	s->deg = 1;
	s->caps = true;
	s->h1 = 0;
	s->h2 = k;
	s->lo[0] = s->lo[1] = -k;
	s->hi[0] = s->hi[1] = k;
	s->blo = v3(-k, 0, -k);
	s->bhi = v3(k, k, k);
	s->mag = k;
	s->n = n;
	s->s = g;
}

static int sorted_hits(enum shape_kind kind, const struct rspline *s, vec3 ro, vec3 rd, double *t)
{
	struct spline_hit h[16];
	int n = spline_hits(kind, s, ro, rd, 0, INFINITY, h, 16);
	for (int i = 0; i < n; i++)
		t[i] = h[i].t;
	for (int i = 1; i < n; i++)
		for (int j = i; j > 0 && t[j] < t[j - 1]; j--) {
			double x = t[j];
			t[j] = t[j - 1];
			t[j - 1] = x;
		}
	return n;
}

static void prism__walls_and_caps_at_the_square(void **state)
{
	struct rspline s;
	struct rspline_seg g[8];
	double t[16];
	(void)state;
	square_prism(&s, g, false, 1);
	/* through the side walls x = -1 and x = 1 at height 0.5 */
	assert_int_equal(sorted_hits(SHAPE_PRISM, &s, v3(-5, 0.5, 0.25), v3(1, 0, 0), t), 2);
	assert_near(t[0], 4, 1e-14);
	assert_near(t[1], 6, 1e-14);
	/* down through the cap y = 1 and the base y = 0 */
	assert_int_equal(sorted_hits(SHAPE_PRISM, &s, v3(0.2, 3, 0.3), v3(0, -1, 0), t), 2);
	assert_near(t[0], 2, 1e-14);
	assert_near(t[1], 3, 1e-14);
	/* open: no caps */
	s.caps = false;
	assert_int_equal(sorted_hits(SHAPE_PRISM, &s, v3(0.2, 3, 0.3), v3(0, -1, 0), t), 0);
	/* above the prism: nothing */
	assert_int_equal(sorted_hits(SHAPE_PRISM, &s, v3(-5, 1.5, 0), v3(1, 0, 0), t), 0);
}

static void prism__a_hole_by_the_even_odd_rule(void **state)
{
	struct rspline s;
	struct rspline_seg g[8];
	double t[16];
	(void)state;
	square_prism(&s, g, true, 1);
	assert_true(spline_inside(SHAPE_PRISM, &s, v3(0.75, 0.5, 0.1)));
	assert_false(spline_inside(SHAPE_PRISM, &s, v3(0.25, 0.5, 0.1)));
	assert_false(spline_inside(SHAPE_PRISM, &s, v3(1.25, 0.5, 0.1)));
	assert_false(spline_inside(SHAPE_PRISM, &s, v3(0.75, 1.5, 0.1)));
	/* four walls along x, and no cap over the hole */
	assert_int_equal(sorted_hits(SHAPE_PRISM, &s, v3(-5, 0.5, 0.1), v3(1, 0, 0), t), 4);
	assert_near(t[1], 4.5, 1e-14);
	assert_int_equal(sorted_hits(SHAPE_PRISM, &s, v3(0.1, 3, 0.1), v3(0, -1, 0), t), 0);
	/* the wall's normal is across it */
	vec3 n = spline_normal(SHAPE_PRISM, &s, 1, 0.5, v3(1, 0.5, 0));
	assert_near(fabs(n.x), 1, 1e-15);
	assert_near(n.y, 0, 1e-15);
}

static void prism__the_same_hits_at_every_scale(void **state)
{
	static const double k[] = { 1e-100, 1e-30, 3, 1e30, 1e100 };
	struct rspline s;
	struct rspline_seg g[8];
	double t0[16], t[16];
	(void)state;
	square_prism(&s, g, true, 1);
	vec3 ro = v3(-3.1, 2.3, -2.7), rd = v3(0.9, -0.5, 0.8);
	int n0 = sorted_hits(SHAPE_PRISM, &s, ro, rd, t0);
	assert_true(n0 >= 2);
	for (size_t i = 0; i < sizeof k / sizeof k[0]; i++) {
		square_prism(&s, g, true, k[i]);
		assert_int_equal(sorted_hits(SHAPE_PRISM, &s, v3_scale(ro, k[i]), rd, t), n0);
		for (int j = 0; j < n0; j++)
			assert_near(t[j] / k[i], t0[j], 1e-13 * t0[j]);
	}
}

/* the cylinder of radius 1 from y = 0 to 2, turned from the line x = 1 */
static void lathe__a_line_turns_to_a_cylinder(void **state)
{
	struct rspline s;
	struct rspline_seg g[1];
	double t[16];
	(void)state;
	memset(&s, 0, sizeof s);
	line(&g[0], 1, 0, 1, 2, 1);
	s.deg = 1;
	s.h1 = 0;
	s.h2 = 2;
	s.r1 = s.r2 = 1;
	s.blo = v3(-1, 0, -1);
	s.bhi = v3(1, 2, 1);
	s.mag = 2;
	s.n = 1;
	s.s = g;
	/* a level ray: the circle */
	assert_int_equal(sorted_hits(SHAPE_LATHE, &s, v3(-5, 1, 0.6), v3(1, 0, 0), t), 2);
	assert_near(t[0], 5 - 0.8, 1e-14);
	assert_near(t[1], 5 + 0.8, 1e-14);
	/* a slanted one through the same points */
	vec3 a = v3(-0.8, 0.5, 0.6), b = v3(0.8, 1.5, 0.6), d = v3_sub(b, a);
	assert_int_equal(sorted_hits(SHAPE_LATHE, &s, v3_madd(a, d, -2), d, t), 2);
	assert_near(t[0], 2, 1e-13);
	assert_near(t[1], 3, 1e-13);
	/* POV-Ray's rule: an odd number of crossings outwards, and only
	 * between the least and the greatest radius (here both 1) */
	assert_false(spline_inside(SHAPE_LATHE, &s, v3(0.5, 1, 0.5)));
	s.r1 = 0;
	assert_true(spline_inside(SHAPE_LATHE, &s, v3(0.5, 1, 0.5)));
	assert_false(spline_inside(SHAPE_LATHE, &s, v3(0.9, 1, 0.9)));
	assert_false(spline_inside(SHAPE_LATHE, &s, v3(0.5, 2.5, 0.5)));
	vec3 n = spline_normal(SHAPE_LATHE, &s, 0, 0.5, v3(0.6, 1, 0.8));
	assert_near(fabs(n.x), 0.6, 1e-15);
	assert_near(fabs(n.z), 0.8, 1e-15);
}

/* a cubic profile turned: degree 6 in w; the roots must lie on the curve */
static void lathe__cubic_roots_lie_on_the_surface(void **state)
{
	struct rspline s;
	struct rspline_seg g;
	struct spline_hit h[16];
	(void)state;
	memset(&s, 0, sizeof s);
	memset(&g, 0, sizeof g);
	/* x(w) = 0.5 + w - w^2 ... with a cubic term, y(w) = 2 w */
	g.a[0] = 0.7;
	g.b[0] = -1.2;
	g.c[0] = 0.6;
	g.d[0] = 0.4;
	g.c[1] = 2;
	g.lo[0] = 0;
	g.hi[0] = 1;
	g.lo[1] = 0;
	g.hi[1] = 2;
	s.deg = 3;
	s.h2 = 2;
	s.r2 = 1;
	s.blo = v3(-1, 0, -1);
	s.bhi = v3(1, 2, 1);
	s.mag = 2;
	s.n = 1;
	s.s = &g;
	vec3 ro = v3(-3, 1.9, -0.2), rd = v3(1, -0.3, 0.05);
	int n = spline_hits(SHAPE_LATHE, &s, ro, rd, 0, INFINITY, h, 16);
	assert_true(n >= 2);
	for (int i = 0; i < n; i++) {
		vec3 p = v3_madd(ro, rd, h[i].t);
		double w = h[i].w, x = ((g.a[0] * w + g.b[0]) * w + g.c[0]) * w + g.d[0];
		assert_near(p.y, 2 * w, 1e-12);
		assert_near(sqrt(p.x * p.x + p.z * p.z), fabs(x), 1e-12);
	}
}

/* r^2 = 1 from y = 0 to 1: a cylinder with base and cap */
static void sor__a_cylinder_with_its_discs(void **state)
{
	struct rspline s;
	struct rspline_seg g;
	double t[16];
	(void)state;
	memset(&s, 0, sizeof s);
	memset(&g, 0, sizeof g);
	g.d[0] = 1;
	g.lo[0] = g.hi[0] = 1;
	g.c[1] = 1;
	g.hi[1] = 1;
	s.deg = 3;
	s.caps = true;
	s.h2 = 1;
	s.r2 = 1;
	s.base_r2 = s.cap_r2 = 1;
	s.blo = v3(-1, 0, -1);
	s.bhi = v3(1, 1, 1);
	s.mag = 1;
	s.n = 1;
	s.s = &g;
	assert_int_equal(sorted_hits(SHAPE_SOR, &s, v3(-5, 0.5, 0.6), v3(1, 0, 0), t), 2);
	assert_near(t[0], 5 - 0.8, 1e-14);
	assert_near(t[1], 5 + 0.8, 1e-14);
	assert_int_equal(sorted_hits(SHAPE_SOR, &s, v3(0.3, 4, 0.2), v3(0, -1, 0), t), 2);
	assert_near(t[0], 3, 1e-14);
	assert_near(t[1], 4, 1e-14);
	s.caps = false;
	assert_int_equal(sorted_hits(SHAPE_SOR, &s, v3(0.3, 4, 0.2), v3(0, -1, 0), t), 0);
	assert_true(spline_inside(SHAPE_SOR, &s, v3(0.5, 0.5, 0.5)));
	assert_false(spline_inside(SHAPE_SOR, &s, v3(0.8, 0.5, 0.8)));
	assert_false(spline_inside(SHAPE_SOR, &s, v3(0, 1.5, 0)));
}

/* math/roots.c at degree 6: (w - 0.1)(w - 0.3)(w - 0.5)(w - 0.7)(w - 0.8)(w - 0.9) */
static void roots__degree_six(void **state)
{
	double r[6] = { 0.1, 0.3, 0.5, 0.7, 0.8, 0.9 }, c[7] = { 1 }, out[6];
	(void)state;
	for (int i = 0; i < 6; i++) {
		for (int j = i + 1; j > 0; j--)
			c[j] = c[j - 1] - r[i] * c[j];
		c[0] *= -r[i];
	}
	assert_int_equal(poly_roots_in(c, 6, 0, 1, out), 6);
	for (int i = 0; i < 6; i++)
		assert_near(out[i], r[i], 1e-12);
	assert_int_equal(poly_roots_in(c, 6, 0.2, 0.6, out), 2);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(prism__walls_and_caps_at_the_square),
		cmocka_unit_test(prism__a_hole_by_the_even_odd_rule),
		cmocka_unit_test(prism__the_same_hits_at_every_scale),
		cmocka_unit_test(lathe__a_line_turns_to_a_cylinder),
		cmocka_unit_test(lathe__cubic_roots_lie_on_the_surface),
		cmocka_unit_test(sor__a_cylinder_with_its_discs),
		cmocka_unit_test(roots__degree_six),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
