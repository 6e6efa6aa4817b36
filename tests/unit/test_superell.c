/* test_superell.c - superellipsoids (src/render/superell.c): the unit
 * sphere case <1, 1> against the closed form, box-like ones near the cube,
 * gradients against finite differences. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <cmocka.h>

#include "render/superell.h"

static void assert_near(double a, double b, double tol)
{
	if (!(fabs(a - b) <= tol)) {
		fprintf(stderr, "%.17g != %.17g (tol %g)\n", a, b, tol);
		fail();
	}
}

static void exponents_one__is_the_unit_sphere(void **state)
{
	double t[8];
	int n;
	(void)state;
	n = superell_hits(1, 1, v3(0.3, 0.2, -5), v3(0, 0, 1), 0, INFINITY, t, 8);
	assert_int_equal(n, 2);
	assert_near(t[0], 5 - sqrt(1 - 0.13), 1e-12);
	assert_near(t[1], 5 + sqrt(1 - 0.13), 1e-12);
}

static void small_exponents__approach_the_cube(void **state)
{
	double t[8];
	int n;
	(void)state;
	n = superell_hits(0.05, 0.05, v3(0.2, 0.1, -5), v3(0, 0, 1), 0, INFINITY, t, 8);
	assert_int_equal(n, 2);
	assert_true(t[0] >= 4 && t[0] < 4.01);
	assert_true(t[1] > 5.99 && t[1] <= 6);
	assert_true(superell_value(0.05, 0.05, v3(0.9, 0.9, 0.9)) < 0);
	assert_true(superell_value(2.5, 2.5, v3(0.6, 0.6, 0)) > 0); /* a star's hollow side */
}

static void gradient__matches_central_differences(void **state)
{
	vec3 p = v3(0.35, -0.4, 0.5), g = superell_gradient(0.7, 1.3, p);
	double h = 1e-6;
	(void)state;
	assert_near(g.x, (superell_value(0.7, 1.3, v3(p.x + h, p.y, p.z)) - superell_value(0.7, 1.3, v3(p.x - h, p.y, p.z))) / (2 * h), 1e-5);
	assert_near(g.y, (superell_value(0.7, 1.3, v3(p.x, p.y + h, p.z)) - superell_value(0.7, 1.3, v3(p.x, p.y - h, p.z))) / (2 * h), 1e-5);
	assert_near(g.z, (superell_value(0.7, 1.3, v3(p.x, p.y, p.z + h)) - superell_value(0.7, 1.3, v3(p.x, p.y, p.z - h))) / (2 * h), 1e-5);
}

static void ray_leaving_the_surface__does_not_hit_it_again(void **state)
{
	double t[8];
	(void)state;
	/* from the sphere's surface point <0,0,-1>, outward and inward */
	assert_int_equal(superell_hits(1, 1, v3(0, 0, -1), v3(0.1, 0, -1), 0, INFINITY, t, 8), 0);
	assert_int_equal(superell_hits(1, 1, v3(0, 0, -1), v3(0, 0, 1), 0, INFINITY, t, 8), 1);
	assert_near(t[0], 2, 1e-12);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(exponents_one__is_the_unit_sphere),
		cmocka_unit_test(small_exponents__approach_the_cube),
		cmocka_unit_test(gradient__matches_central_differences),
		cmocka_unit_test(ray_leaving_the_surface__does_not_hit_it_again),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
