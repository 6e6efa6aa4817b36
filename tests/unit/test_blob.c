/* test_blob.c - blob fields and their hits (src/render/blob.c) against
 * closed forms: one sphere component is a sphere of radius
 * r sqrt(1 - sqrt(T/s)); a cylinder component is a capsule of that radius. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <cmocka.h>

#include "render/blob.h"

static void assert_near(double a, double b, double tol)
{
	if (!(fabs(a - b) <= tol)) {
		fprintf(stderr, "%.17g != %.17g (tol %g)\n", a, b, tol);
		fail();
	}
}

static void one_sphere__hits__are_at_the_closed_form_radius(void **state)
{
	struct blob_comp c = { false, { 1, 2, 3 }, { 0, 0, 0 }, 2.0, 1.5, NULL };
	struct blob_data b = { 0.6, 1, &c };
	double rr = 2.0 * sqrt(1 - sqrt(0.6 / 1.5)), t[8];
	int n;
	(void)state;
	n = blob_hits(&b, v3(1, 2, -10), v3(0, 0, 1), 0, INFINITY, t, 8);
	assert_int_equal(n, 2);
	assert_near(t[0], 13 - rr, 1e-12);
	assert_near(t[1], 13 + rr, 1e-12);
	assert_near(blob_field(&b, v3(1, 2, 3 + rr)), 0.6, 1e-13);
	assert_true(blob_field(&b, v3(1, 2, 3)) > 0.6);
}

static void cylinder__is_a_capsule(void **state)
{
	struct blob_comp c = { true, { -2, 0, 0 }, { 2, 0, 0 }, 1.0, 1.0, NULL };
	struct blob_data b = { 0.25, 1, &c };
	double rr = sqrt(1 - sqrt(0.25)), t[8];
	int n;
	(void)state;
	/* across the tube */
	n = blob_hits(&b, v3(0.5, -5, 0), v3(0, 1, 0), 0, INFINITY, t, 8);
	assert_int_equal(n, 2);
	assert_near(t[0], 5 - rr, 1e-12);
	assert_near(t[1], 5 + rr, 1e-12);
	/* along the axis: the hemispherical ends */
	n = blob_hits(&b, v3(-9, 0, 0), v3(1, 0, 0), 0, INFINITY, t, 8);
	assert_int_equal(n, 2);
	assert_near(t[0], 7 - rr, 1e-12);
	assert_near(t[1], 11 + rr, 1e-12);
}

static void gradient__matches_central_differences(void **state)
{
	struct blob_comp c[3] = {
		{ false, { 0, 0, 0 }, { 0, 0, 0 }, 1.5, 1.0, NULL },
		{ false, { 1, 0.3, 0 }, { 0, 0, 0 }, 1.2, 0.8, NULL },
		{ true, { -1, -1, 0 }, { 1, 1, 0.5 }, 0.9, -0.4, NULL },
	};
	struct blob_data b = { 0.5, 3, c };
	vec3 p = v3(0.4, 0.2, 0.3), g = blob_gradient(&b, p);
	double h = 1e-6;
	(void)state;
	assert_near(g.x, (blob_field(&b, v3(p.x + h, p.y, p.z)) - blob_field(&b, v3(p.x - h, p.y, p.z))) / (2 * h), 1e-6);
	assert_near(g.y, (blob_field(&b, v3(p.x, p.y + h, p.z)) - blob_field(&b, v3(p.x, p.y - h, p.z))) / (2 * h), 1e-6);
	assert_near(g.z, (blob_field(&b, v3(p.x, p.y, p.z + h)) - blob_field(&b, v3(p.x, p.y, p.z - h))) / (2 * h), 1e-6);
}

static void hits__agree_with_the_field_along_the_ray(void **state)
{
	/* two overlapping spheres and a negative one: every hit is on the
	 * surface, and between hits the inside alternates */
	struct blob_comp c[3] = {
		{ false, { -0.6, 0, 0 }, { 0, 0, 0 }, 1.0, 1.0, NULL },
		{ false, { 0.6, 0, 0 }, { 0, 0, 0 }, 1.0, 1.0, NULL },
		{ false, { 0, 0.5, 0 }, { 0, 0, 0 }, 0.6, -2.0, NULL },
	};
	struct blob_data b = { 0.3, 3, c };
	vec3 ro = v3(-3, 0.1, -0.05), rd = v3(1, 0.02, 0.01);
	double t[16];
	int n = blob_hits(&b, ro, rd, 0, INFINITY, t, 16), i;
	(void)state;
	assert_true(n >= 2 && n % 2 == 0);
	for (i = 0; i < n; i++) {
		assert_near(blob_field(&b, v3_madd(ro, rd, t[i])), 0.3, 1e-12);
		if (i > 0)
			assert_true(t[i] > t[i - 1]);
	}
	for (i = 0; i + 1 < n; i++) {
		double mid = 0.5 * (t[i] + t[i + 1]);
		assert_int_equal(blob_field(&b, v3_madd(ro, rd, mid)) > 0.3, i % 2 == 0);
	}
}

static void ray_leaving_the_surface__does_not_hit_it_again(void **state)
{
	struct blob_comp c = { false, { 0, 0, 0 }, { 0, 0, 0 }, 1.0, 1.0, NULL };
	struct blob_data b = { 0.5, 1, &c };
	double rr = sqrt(1 - sqrt(0.5)), t[8];
	vec3 P = v3(rr, 0, 0);
	(void)state;
	/* outward: nothing; inward: only the far side */
	assert_int_equal(blob_hits(&b, P, v3(1, 0.3, 0), 0, INFINITY, t, 8), 0);
	assert_int_equal(blob_hits(&b, P, v3(-1, 0, 0), 0, INFINITY, t, 8), 1);
	assert_near(t[0], 2 * rr, 1e-12);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(one_sphere__hits__are_at_the_closed_form_radius),
		cmocka_unit_test(cylinder__is_a_capsule),
		cmocka_unit_test(gradient__matches_central_differences),
		cmocka_unit_test(hits__agree_with_the_field_along_the_ray),
		cmocka_unit_test(ray_leaving_the_surface__does_not_hit_it_again),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
