/* test_region.c - src/app/region.c: POV-Ray's region bounds (from 1, ends
 * included, fractions below 1) and strahl's --region forms. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <stdio.h>
#include <string.h>

#include "app/app.h"

static int resolve(struct job *j, double sc, double ec, double sr, double er)
{
	job_init(j, "render ");
	j->ro.width = 40, j->ro.height = 30;
	j->region.sc = sc, j->region.ec = ec, j->region.sr = sr, j->region.er = er;
	FILE *saved = stderr;
	stderr = fopen("/dev/null", "w");
	int rc = region_resolve(j);
	fclose(stderr);
	stderr = saved;
	return rc;
}

static void bounds(const struct job *j, int x0, int y0, int x1, int y1)
{
	const struct render_opts *r = &j->ro;
	if (r->region_x0 != x0 || r->region_y0 != y0 || r->region_x1 != x1 || r->region_y1 != y1)
		fail_msg("region [%d,%d)x[%d,%d), want [%d,%d)x[%d,%d)", r->region_x0, r->region_x1,
			 r->region_y0, r->region_y1, x0, x1, y0, y1);
}

static void povray_bounds__as_povray_reads_them(void **state)
{
	(void)state;
	struct job j;
	/* povray +W40 +H30 +SR10 +ER20: rows 10..20 counted from 1 */
	assert_int_equal(resolve(&j, -1, -1, 10, 20), 0);
	bounds(&j, 0, 9, 40, 20);
	/* +SC0.25 +EC0.5: columns 11..20 */
	assert_int_equal(resolve(&j, 0.25, 0.5, -1, -1), 0);
	bounds(&j, 10, 0, 20, 30);
	/* +SC0.1 +EC0.1 is empty (povray: "columns 5 to 4") */
	assert_int_equal(resolve(&j, 0.1, 0.1, -1, -1), EXIT_USAGE);
	/* +SC1 +EC1: column 1 and the fraction 1: the whole picture */
	assert_int_equal(resolve(&j, 1, 1, -1, -1), 0);
	bounds(&j, 0, 0, 0, 0);
	/* +SC0.999: the last column */
	assert_int_equal(resolve(&j, 0.999, -1, -1, -1), 0);
	bounds(&j, 39, 0, 40, 30);
	/* +EC50 is outside */
	assert_int_equal(resolve(&j, -1, 50, -1, -1), EXIT_USAGE);
}

static void strahl_forms__pixels_and_bands(void **state)
{
	(void)state;
	struct job j;
	job_init(&j, "render ");
	j.ro.width = 40, j.ro.height = 30;
	assert_int_equal(region_parse_option(&j.region, "3/7"), 0);
	assert_int_equal(region_resolve(&j), 0);
	bounds(&j, 0, 8, 40, 12);
	job_init(&j, "render ");
	j.ro.width = 40, j.ro.height = 30;
	assert_int_equal(region_parse_option(&j.region, "5,6,10,12"), 0);
	assert_int_equal(region_resolve(&j), 0);
	bounds(&j, 5, 6, 10, 12);
	assert_int_equal(region_parse_option(&j.region, "8/7"), 1);
	assert_int_equal(region_parse_option(&j.region, "5,6,5,12"), 1);
	assert_int_equal(region_parse_option(&j.region, "1,2,3"), 1);
	/* bands cover every row once */
	int covered[30] = { 0 };
	for (int i = 1; i <= 7; i++) {
		job_init(&j, "render ");
		j.ro.width = 40, j.ro.height = 30;
		region_parse_option(&j.region, i == 1 ? "1/7" : i == 2 ? "2/7" : i == 3 ? "3/7" : i == 4 ? "4/7" :
						 i == 5 ? "5/7" : i == 6 ? "6/7" : "7/7");
		region_resolve(&j);
		for (int y = j.ro.region_y0; y < j.ro.region_y1; y++)
			covered[y]++;
	}
	for (int y = 0; y < 30; y++)
		assert_int_equal(covered[y], 1);
}

static void clear_outside__zeroes_only_outside(void **state)
{
	(void)state;
	struct image *im = img_new(4, 3);
	assert_non_null(im);
	for (int i = 0; i < 12 * 4; i++)
		im->px[i] = 1;
	struct render_opts ro;
	memset(&ro, 0, sizeof ro);
	ro.region_x0 = 1, ro.region_x1 = 3, ro.region_y0 = 1, ro.region_y1 = 2;
	region_clear_outside(&ro, im);
	for (int y = 0; y < 3; y++)
		for (int x = 0; x < 4; x++) {
			bool in = x >= 1 && x < 3 && y == 1;
			assert_true(im->px[(y * 4 + x) * 4 + 3] == (in ? 1.0f : 0.0f));
		}
	img_free(im);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(povray_bounds__as_povray_reads_them),
		cmocka_unit_test(strahl_forms__pixels_and_bands),
		cmocka_unit_test(clear_outside__zeroes_only_outside),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
