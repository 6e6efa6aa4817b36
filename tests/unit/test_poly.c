/* test_poly.c - polynomial surfaces (src/render/poly.c): POV-Ray's term
 * order, the polynomial along a ray against direct evaluation, gradients
 * against finite differences. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <cmocka.h>

#include "render/poly.h"

static void assert_near(double a, double b, double tol)
{
	if (!(fabs(a - b) <= tol)) {
		fprintf(stderr, "%.17g != %.17g (tol %g)\n", a, b, tol);
		fail();
	}
}

/* the torus (x^2+y^2+z^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2) as a quartic */
static void torus_coef(double R, double r, double *c)
{
	double k = R * R - r * r;
	int i;
	for (i = 0; i < 35; i++)
		c[i] = 0;
	c[0] = 1;                 /* x^4 */
	c[4] = 2;                 /* x^2 y^2 */
	c[7] = 2;                 /* x^2 z^2 */
	c[9] = 2 * k - 4 * R * R; /* x^2 */
	c[20] = 1;                /* y^4 */
	c[23] = 2;                /* y^2 z^2 */
	c[25] = 2 * k;            /* y^2 */
	c[30] = 1;                /* z^4 */
	c[32] = 2 * k - 4 * R * R; /* z^2 */
	c[34] = k * k;            /* 1 */
}

static void terms__count_is_povrays(void **state)
{
	(void)state;
	assert_int_equal(poly_nterms(2), 10);
	assert_int_equal(poly_nterms(3), 20);
	assert_int_equal(poly_nterms(4), 35);
}

static void value__term_order__is_x_then_y_then_z_descending(void **state)
{
	double c[10] = { 0 };
	(void)state;
	/* order 2: x2 xy xz x y2 yz y z2 z 1 */
	c[1] = 1; /* xy */
	assert_near(poly_value(c, 2, v3(2, 3, 5)), 6, 0);
	c[1] = 0;
	c[8] = 1; /* z */
	assert_near(poly_value(c, 2, v3(2, 3, 5)), 5, 0);
	c[8] = 0;
	c[5] = 1; /* yz */
	assert_near(poly_value(c, 2, v3(2, 3, 5)), 15, 0);
}

static void torus__points_on_it__are_roots(void **state)
{
	double c[35];
	(void)state;
	torus_coef(2, 0.5, c);
	assert_near(poly_value(c, 4, v3(2.5, 0, 0)), 0, 1e-12);
	assert_near(poly_value(c, 4, v3(0, 0.5, -2)), 0, 1e-12);
	assert_true(poly_value(c, 4, v3(2, 0, 0)) < 0);  /* inside the tube */
	assert_true(poly_value(c, 4, v3(0, 0, 0)) > 0);  /* the hole */
}

static void along_ray__matches_direct_evaluation(void **state)
{
	double c[35], t[5];
	vec3 ro = v3(-7.25, 1.5, 3.125), rd = v3(0.8, -0.15, -0.4);
	int deg, i;
	(void)state;
	torus_coef(2, 0.5, c);
	c[12] = 0.75; /* x^2 y z: something off the axes */
	c[27] = -1.5; /* y z^2 */
	deg = poly_along_ray(c, 4, ro, rd, t);
	assert_int_equal(deg, 4);
	for (i = -3; i <= 12; i++) {
		double s = i * 0.7, want = poly_value(c, 4, v3_madd(ro, rd, s));
		double got = t[0] + s * (t[1] + s * (t[2] + s * (t[3] + s * t[4])));
		assert_near(got, want, 1e-9 * (1 + fabs(want)));
	}
}

static void gradient__matches_central_differences(void **state)
{
	double c[35];
	vec3 p = v3(1.3, 0.4, -1.1), g;
	double h = 1e-5;
	(void)state;
	torus_coef(2, 0.5, c);
	c[13] = 0.5; /* x y z^2 */
	g = poly_gradient(c, 4, p);
	assert_near(g.x, (poly_value(c, 4, v3(p.x + h, p.y, p.z)) - poly_value(c, 4, v3(p.x - h, p.y, p.z))) / (2 * h), 1e-6);
	assert_near(g.y, (poly_value(c, 4, v3(p.x, p.y + h, p.z)) - poly_value(c, 4, v3(p.x, p.y - h, p.z))) / (2 * h), 1e-6);
	assert_near(g.z, (poly_value(c, 4, v3(p.x, p.y, p.z + h)) - poly_value(c, 4, v3(p.x, p.y, p.z - h))) / (2 * h), 1e-6);
}

static void along_ray__asymptotic_direction__lowers_the_degree(void **state)
{
	/* x^2 - y^2 - 1 along x = y: the t^2 terms cancel exactly */
	double c[10] = { 0 }, t[3];
	(void)state;
	c[0] = 1;
	c[4] = -1;
	c[9] = -1;
	assert_int_equal(poly_along_ray(c, 2, v3(0, 0, 0), v3(1, 1, 0), t), 0);
	assert_int_equal(poly_along_ray(c, 2, v3(1, 0, 0), v3(1, 1, 0), t), 1);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(terms__count_is_povrays),
		cmocka_unit_test(value__term_order__is_x_then_y_then_z_descending),
		cmocka_unit_test(torus__points_on_it__are_roots),
		cmocka_unit_test(along_ray__matches_direct_evaluation),
		cmocka_unit_test(gradient__matches_central_differences),
		cmocka_unit_test(along_ray__asymptotic_direction__lowers_the_degree),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
