/* test_spline.c - spline values (src/eval/spline.c) and focal blur's
 * chi-square quantile (src/render/focal.c): the rules POV-Ray 3.7 has. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>

#include "eval/spline.h"
#include "render/focal.h"
#include "util/arena.h"

static struct vspline *make(struct arena *a, enum vspline_kind k, const double (*e)[3], int n)
{
	struct vspline *s = vspline_new(a, k);
	for (int i = 0; i < n; i++)
		vspline_insert(a, s, e[i][0], &e[i][1], 2);
	vspline_seal(s);
	return s;
}

static const double pts[][3] = { { 0, 0, 0 }, { 1, 1, 2 }, { 2, 0, 1 }, { 3, 2, 0 }, { 4, 1, 1 } };

static void spline__linear__interpolates_and_holds_its_ends(void **state)
{
	(void)state;
	struct arena *a = arena_new();
	struct vspline *s = make(a, VSPLINE_LINEAR, pts, 5);
	double v[5];
	assert_int_equal(vspline_eval(s, 0.5, -1, v), 2);
	assert_true(fabs(v[0] - 0.5) < 1e-12 && fabs(v[1] - 1.0) < 1e-12);
	vspline_eval(s, -7, -1, v);
	assert_true(v[0] == 0 && v[1] == 0);
	vspline_eval(s, 9, -1, v);
	assert_true(v[0] == 1 && v[1] == 1);
	arena_free(a);
}

static void spline__cubic__holds_the_second_and_last_but_one_outside(void **state)
{
	(void)state;
	struct arena *a = arena_new();
	struct vspline *s = make(a, VSPLINE_CUBIC, pts, 5);
	double v[5];
	vspline_eval(s, 0.5, -1, v);
	assert_true(v[0] == 1 && v[1] == 2);
	vspline_eval(s, 3.5, -1, v);
	assert_true(v[0] == 2 && v[1] == 0);
	vspline_eval(s, 2, -1, v); /* passes through its entries */
	assert_true(fabs(v[0]) < 1e-12 && fabs(v[1] - 1) < 1e-12);
	arena_free(a);
}

static void spline__natural__is_a_line_through_two_points(void **state)
{
	(void)state;
	struct arena *a = arena_new();
	static const double two[][3] = { { 0, 0, 0 }, { 2, 4, 2 } };
	struct vspline *s = make(a, VSPLINE_NATURAL, two, 2);
	double v[5];
	vspline_eval(s, 0.5, -1, v);
	assert_true(fabs(v[0] - 1) < 1e-12 && fabs(v[1] - 0.5) < 1e-12);
	/* and with more points it is C2: the second difference is continuous */
	struct vspline *n = make(a, VSPLINE_NATURAL, pts, 5);
	double l[5], m[5], r[5], h = 1e-4;
	vspline_eval(n, 1 - h, -1, l);
	vspline_eval(n, 1, -1, m);
	vspline_eval(n, 1 + h, -1, r);
	assert_true(fabs((l[0] - m[0]) - (m[0] - r[0])) < 1e-6);
	arena_free(a);
}

static void spline__repeated_t__replaces_but_not_the_largest(void **state)
{
	(void)state;
	struct arena *a = arena_new();
	struct vspline *s = vspline_new(a, VSPLINE_LINEAR);
	double one[2] = { 1, 1 }, five[2] = { 5, 5 }, nine[2] = { 9, 9 }, three[2] = { 3, 3 }, v[5];
	vspline_insert(a, s, 0, one, 2);
	vspline_insert(a, s, 1, three, 2);
	vspline_insert(a, s, 1, five, 2); /* the largest t again: dropped */
	vspline_insert(a, s, 0, nine, 2); /* replaced */
	vspline_seal(s);
	assert_int_equal((int)s->n, 2);
	vspline_eval(s, 1, -1, v);
	assert_true(v[0] == 3);
	vspline_eval(s, 0, -1, v);
	assert_true(v[0] == 9);
	arena_free(a);
}

static void spline__terms__are_the_most_given_and_floats_fill_two(void **state)
{
	(void)state;
	struct arena *a = arena_new();
	struct vspline *s = vspline_new(a, VSPLINE_LINEAR);
	double f = 2, c[5] = { 1, 2, 3, 4, 5 }, v[5];
	vspline_insert(a, s, 0, &f, 1);
	vspline_seal(s);
	assert_int_equal(vspline_eval(s, 0, -1, v), 2);
	assert_true(v[0] == 2 && v[1] == 2 && v[2] == 0);
	s = vspline_copy(a, s); /* spline { S 1, <1,2,3,4,5> } */
	vspline_insert(a, s, 1, c, 5);
	vspline_seal(s);
	assert_int_equal(vspline_eval(s, 1, VSPLINE_QUADRATIC, v), 5);
	assert_true(v[4] == 5);
	arena_free(a);
}

static void focal__chdtri__gives_the_chi_square_quantiles(void **state)
{
	(void)state;
	/* P(X > x) = y: table values of the chi-square distribution */
	assert_true(fabs(focal_chdtri(1, 0.1) - 2.705543) < 1e-5);
	assert_true(fabs(focal_chdtri(10, 0.9) - 4.865182) < 1e-5);
	assert_true(fabs(focal_chdtri(36, 0.975) - 21.335878) < 1e-4);
	assert_true(fabs(focal_chdtri(2, 0.5) - 2 * log(2.0)) < 1e-9);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(spline__linear__interpolates_and_holds_its_ends),
		cmocka_unit_test(spline__cubic__holds_the_second_and_last_but_one_outside),
		cmocka_unit_test(spline__natural__is_a_line_through_two_points),
		cmocka_unit_test(spline__repeated_t__replaces_but_not_the_largest),
		cmocka_unit_test(spline__terms__are_the_most_given_and_floats_fill_two),
		cmocka_unit_test(focal__chdtri__gives_the_chi_square_quantiles),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
