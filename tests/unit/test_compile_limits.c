/* test_compile_limits.c - degenerate values and limits end in located
 * diagnostics (issue #8 parts 3 and 4). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "front_fixtures.h"
#include "strahl/scene.h"

/* Compiles text; returns the error count and the diagnostics in msg. */
static int compile_text(const char *text, char *msg, size_t cap, int *nwarn)
{
	struct compile_opts co;
	struct fx_run x;
	int ne;
	compile_opts_default(&co);
	co.quiet = true;
	co.limits.max_loop_iterations = 1000;
	fx_compile_opts(&x, &co, text);
	ne = x.r.nerrors;
	if (nwarn)
		*nwarn = x.r.nwarnings;
	snprintf(msg, cap, "%s", x.out ? x.out : "");
	fx_release(&x);
	return ne;
}

static void expect_error(const char *text, const char *what)
{
	char msg[4096];
	assert_int_equal(compile_text(text, msg, sizeof msg, NULL) > 0, 1);
	if (!strstr(msg, what))
		fail_msg("wanted '%s' in: %s", what, msg);
	/* located: file:line:col */
	if (!strstr(msg, "t.scene:"))
		fail_msg("not located: %s", msg);
}

static void spotlight__point_at_equals_location__is_a_located_error(void **st)
{
	(void)st;
	expect_error("light_source { <1,2,3> rgb 1 spotlight point_at <1,2,3> }\nsphere { 0, 1 }\n",
		     "point_at equals its location");
}

static void spotlight__point_at_far_from_large_location__compiles(void **st)
{
	(void)st;
	char msg[4096];
	/* a 1e-3 offset at 1e6 is a direction, not a rounding error */
	assert_int_equal(compile_text("light_source { <1e6,0,0> rgb 1 spotlight point_at <1e6,1e-3,0> }\n"
				      "sphere { 0, 1 }\n", msg, sizeof msg, NULL), 0);
}

static void area_light__zero_axis__warns_and_compiles(void **st)
{
	(void)st;
	char msg[4096];
	int nw = 0;
	assert_int_equal(compile_text("light_source { 0 rgb 1 area_light <0,0,0>, z, 2, 2 }\nsphere { 0, 1 }\n",
				      msg, sizeof msg, &nw), 0);
	assert_int_equal(nw, 1);
	assert_non_null(strstr(msg, "area_light axis 1 has zero length"));
}

static void camera__zero_up__is_an_error(void **st)
{
	(void)st;
	expect_error("camera { location -3*z look_at 0 up 0 }\nsphere { 0, 1 }\n", "camera up has zero length");
}

static void camera__angle_zero__is_an_error(void **st)
{
	(void)st;
	expect_error("camera { angle 0 }\nsphere { 0, 1 }\n", "camera angle must be greater than 0");
}

static void camera_finish__direction_in_picture_plane__fails(void **st)
{
	(void)st;
	struct scene *s = scene_new();
	struct camera c = s->camera;
	const char *why = NULL;
	c.direction = c.up;
	assert_false(scene_camera_finish(&c, &why));
	assert_non_null(why);
	assert_non_null(strstr(why, "plane of up and right"));
	scene_free(s);
}

static void camera_finish__parallel_up_and_right__fails(void **st)
{
	(void)st;
	struct scene *s = scene_new();
	struct camera c = s->camera;
	const char *why = NULL;
	c.up = v3_scale(c.right, 0.5);
	assert_false(scene_camera_finish(&c, &why));
	assert_non_null(strstr(why, "parallel"));
	scene_free(s);
}

static void camera_finish__tiny_but_regular_camera__succeeds(void **st)
{
	(void)st;
	struct scene *s = scene_new();
	struct camera c = s->camera;
	const char *why = NULL;
	/* scale alone is no degeneracy: everything 1e-12 times smaller */
	c.direction = v3_scale(c.direction, 1e-12);
	c.up = v3_scale(c.up, 1e-12);
	c.right = v3_scale(c.right, 1e-12);
	assert_true(scene_camera_finish(&c, &why));
	assert_null(why);
	scene_free(s);
}

static void lexer_error_in_loop__is_reported_once_and_ends_the_loop(void **st)
{
	char msg[4096];
	(void)st;
	/* one error; the loop ends at its #end after that pass (I is 1) */
	assert_int_equal(compile_text("#declare I = 0;\n#while (I < 100000)\n sphere { 0, 1 \001 }\n #declare I = I + 1;\n"
				      "#end\n#if (I != 1) #error \"the loop went on\" #end\n",
				      msg, sizeof msg, NULL), 1);
	if (!strstr(msg, "t.scene:3:16: error: illegal character in input (byte 0x01)"))
		fail_msg("wanted the lexer error in: %s", msg);
}

static void nested_conditionals__name_the_option(void **st)
{
	(void)st;
	size_t n = 1300, i;
	char *t = malloc(n * 8 + 1), msg[4096];
	assert_non_null(t);
	for (i = 0; i < n; i++)
		memcpy(t + i * 8, "#if (1) ", 8);
	t[n * 8] = 0;
	assert_true(compile_text(t, msg, sizeof msg, NULL) > 0);
	assert_non_null(strstr(msg, "--max-macro-depth"));
	free(t);
}

static void built_string__over_limit__names_the_option(void **st)
{
	(void)st;
	expect_error("#declare S = \"a\";\n#while (1) #declare S = concat(S, S); #end\n",
		     "string longer than 1048576 bytes (raise it with --max-string-length)");
}

static void empty_text__compiles_with_a_warning(void **st)
{
	(void)st;
	char msg[4096];
	int nw = 0;
	assert_int_equal(compile_text("", msg, sizeof msg, &nw), 0);
	assert_int_equal(nw, 1);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(spotlight__point_at_equals_location__is_a_located_error),
		cmocka_unit_test(spotlight__point_at_far_from_large_location__compiles),
		cmocka_unit_test(area_light__zero_axis__warns_and_compiles),
		cmocka_unit_test(camera__zero_up__is_an_error),
		cmocka_unit_test(camera__angle_zero__is_an_error),
		cmocka_unit_test(camera_finish__direction_in_picture_plane__fails),
		cmocka_unit_test(camera_finish__parallel_up_and_right__fails),
		cmocka_unit_test(camera_finish__tiny_but_regular_camera__succeeds),
		cmocka_unit_test(lexer_error_in_loop__is_reported_once_and_ends_the_loop),
		cmocka_unit_test(nested_conditionals__name_the_option),
		cmocka_unit_test(built_string__over_limit__names_the_option),
		cmocka_unit_test(empty_text__compiles_with_a_warning),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
