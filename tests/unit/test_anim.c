/* test_anim.c - src/app/anim.c: POV-Ray's clock, frame subsets and output
 * names (as povray 3.7 names them). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"

static void name_is(const struct job *j, const struct frames *fr, long frame, const char *want)
{
	char *got = output_name(j, fr, frame);
	if (strcmp(got, want) != 0)
		fail_msg("output name '%s', want '%s'", got, want);
	free(got);
}

static void clock__linear_from_ki_to_kf(void **state)
{
	(void)state;
	struct job j;
	struct frames fr;
	job_init(&j, "render ");
	j.kfi = 3, j.kff = 120;
	assert_int_equal(anim_resolve(&j, &fr), 0);
	assert_true(fr.animated);
	/* POV-Ray's clock is a 32-bit float */
	assert_true(anim_clock(&fr, 10) == (double)(float)(7.0 / 117.0));
	assert_true(anim_clock(&fr, 10) != 7.0 / 117.0);
	assert_true(fabs(anim_clock(&fr, 120) - 1.0) < 1e-12);
	assert_int_equal(fr.digits, 3);
	j.cyclic = true;
	j.kfi = 1, j.kff = 4, j.ki = 2, j.kf = 3;
	assert_int_equal(anim_resolve(&j, &fr), 0);
	assert_int_equal(fr.final, 5);
	assert_true(fabs(fr.delta - 0.25) < 1e-12);
	assert_true(fabs(anim_clock(&fr, 4) - 2.75) < 1e-12);
	struct compile_opts co;
	memset(&co, 0, sizeof co);
	anim_set_clock(&co, &fr, 2, &j);
	assert_true(co.clock_on && co.frame_number == 2 && co.final_frame == 5 && co.initial_frame == 1);
	assert_true(co.initial_clock == 2 && co.final_clock == 3);
	/* float2.ini of POV-Ray's samples: frames 1..51, frame 6 has clock
	 * 0.1f, so ceil(clock * 10 - 5) is -3 (in doubles it would be -4) */
	j.cyclic = false;
	j.kfi = 1, j.kff = 51, j.ki = 0, j.kf = 1;
	assert_int_equal(anim_resolve(&j, &fr), 0);
	assert_true(ceil(anim_clock(&fr, 6) * 10 - 5) == -3);
	anim_set_clock(&co, &fr, 6, &j);
	assert_true(co.clock_delta == 0.02); /* declared as POV-Ray prints it: "0.02" */
}

static void one_frame__is_no_animation(void **state)
{
	(void)state;
	struct job j;
	struct frames fr;
	job_init(&j, "render ");
	j.kfi = 1, j.kff = 1;
	assert_int_equal(anim_resolve(&j, &fr), 0);
	assert_false(fr.animated);
	struct compile_opts co;
	memset(&co, 0, sizeof co);
	anim_set_clock(&co, &fr, 0, &j);
	assert_false(co.clock_on);
	j.clock_set = true, j.clock = 0.5;
	anim_set_clock(&co, &fr, 0, &j);
	assert_true(co.clock_on && co.clock == 0.5 && co.frame_number == 0);
	j.kfi = -4, j.kff = 2; /* a negative first frame reads as 0 */
	assert_int_equal(anim_resolve(&j, &fr), 0);
	assert_int_equal(fr.first, 0);
}

static void subset__clamped_and_empty_refused(void **state)
{
	(void)state;
	struct job j;
	struct frames fr;
	job_init(&j, "render ");
	j.kfi = 1, j.kff = 20, j.sf = 15, j.sf_set = true, j.ef = 40, j.ef_set = true;
	assert_int_equal(anim_resolve(&j, &fr), 0);
	assert_int_equal(fr.first, 15);
	assert_int_equal(fr.last, 20);
	j.sf = 30;
	assert_int_equal(anim_resolve(&j, &fr), EXIT_USAGE);
}

static void names__as_povray(void **state)
{
	(void)state;
	struct job j;
	struct frames fr;
	job_init(&j, "render ");
	j.input = "dir/anim.pov";
	anim_resolve(&j, &fr);
	name_is(&j, &fr, -1, "dir/anim.png");
	j.kff = 12;
	anim_resolve(&j, &fr);
	name_is(&j, &fr, 7, "dir/anim07.png");
	j.output = "out", j.output_pov = true;
	name_is(&j, &fr, 7, "out07.png");
	j.output = "out.png";
	name_is(&j, &fr, 7, "out07.png");
	j.output = "a.PNG";
	name_is(&j, &fr, 7, "a.PNG07.png");
	j.output = "frames/";
	name_is(&j, &fr, 12, "frames/anim12.png");
	j.format = OUT_EXR;
	j.output = "z.png";
	name_is(&j, &fr, 1, "z.png01.exr");
	j.kff = 1;
	anim_resolve(&j, &fr);
	name_is(&j, &fr, -1, "z.png.exr");
	j.format = OUT_JPEG, j.output = "j";
	name_is(&j, &fr, -1, "j.jpg");
	/* strahl's -o: the name as given, the frame number before the extension */
	j.output_pov = false, j.output = "pic.tga", j.format = OUT_TGA, j.kff = 3;
	anim_resolve(&j, &fr);
	name_is(&j, &fr, 2, "pic2.tga");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(clock__linear_from_ki_to_kf),
		cmocka_unit_test(one_frame__is_no_animation),
		cmocka_unit_test(subset__clamped_and_empty_refused),
		cmocka_unit_test(names__as_povray),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
