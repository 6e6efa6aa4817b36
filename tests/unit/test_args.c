/* test_args.c - src/app/args.c and povopts.c: strahl's options, POV-Ray's
 * switches and INI keys in any order, later settings winning, and every
 * error naming its argument. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "app_fixtures.h"

/* Read args into j with standard error captured into errbuf. */
static int read_args(struct job *j, const char *cmd, int n, ...)
{
	char *argv[32];
	va_list ap;
	argv[0] = (char *)"render";
	va_start(ap, n);
	for (int i = 0; i < n; i++)
		argv[i + 1] = va_arg(ap, char *);
	va_end(ap);
	argv[n + 1] = NULL;
	job_init(j, cmd);
	stderr_capture();
	bool done;
	int rc = args_read(j, n + 1, argv, &done);
	stderr_release();
	return rc;
}

static void switches__anywhere__mix_with_strahl_options(void **state)
{
	(void)state;
	struct job j;
	assert_int_equal(read_args(&j, "render ", 6, "+W160", "scene.pov", "-H", "90", "+a0.2", "+WT3"), 0);
	assert_string_equal(j.input, "scene.pov");
	assert_int_equal(j.ro.width, 160);
	assert_int_equal(j.ro.height, 90);
	assert_int_equal(j.ro.aa_method, 1);
	assert_true(j.ro.aa_threshold > 0.19 && j.ro.aa_threshold < 0.21);
	assert_int_equal(j.ro.threads, 3);
}

static void ini_keys__on_the_command_line__later_wins(void **state)
{
	(void)state;
	struct job j;
	assert_int_equal(read_args(&j, "render ", 5, "Width=320", "+W100", "s.pov", "width=64", "Antialias=on"), 0);
	assert_int_equal(j.ro.width, 64);
	assert_int_equal(j.ro.aa_method, 1);
	assert_int_equal(read_args(&j, "render ", 3, "+AM2", "-A", "s.pov"), 0);
	assert_int_equal(j.ro.aa_method, 0); /* +AM2 alone does not turn anti-aliasing on */
	assert_int_equal(read_args(&j, "render ", 3, "+AM2", "+A", "s.pov"), 0);
	assert_int_equal(j.ro.aa_method, 2);
}

static void animation_switches__prefixes__pick_the_longest(void **state)
{
	(void)state;
	struct job j;
	assert_int_equal(read_args(&j, "render ", 7, "+KFI3", "+KFF120", "+KI0.5", "+KF2", "+KC", "+SF10", "+K7"), 0);
	assert_int_equal(j.kfi, 3);
	assert_int_equal(j.kff, 120);
	assert_true(j.ki == 0.5 && j.kf == 2.0 && j.cyclic && j.sf == 10 && j.clock_set && j.clock == 7);
}

static void output_switches__set_names_and_formats(void **state)
{
	(void)state;
	struct job j;
	assert_int_equal(read_args(&j, "render ", 3, "+Oout", "+FE", "s.pov"), 0);
	assert_true(j.output_pov && j.format == OUT_EXR && !j.output_off);
	assert_int_equal(read_args(&j, "render ", 2, "-F", "s.pov"), 0);
	assert_true(j.output_off);
	assert_int_equal(read_args(&j, "render ", 2, "+FN16", "s.pov"), 0);
	assert_true(j.format == OUT_PNG && j.bits == 16);
	assert_int_equal(read_args(&j, "render ", 2, "+FJ80", "s.pov"), 0);
	assert_true(j.format == OUT_JPEG && j.jpeg_quality == 80);
	assert_int_equal(read_args(&j, "render ", 2, "+FC", "s.pov"), 0);
	assert_true(j.format == OUT_TGA_RLE);
	assert_int_equal(read_args(&j, "render ", 3, "-o", "x.exr", "s.pov"), 0);
	assert_true(!j.output_pov);
}

static void declarations__every_form(void **state)
{
	(void)state;
	struct job j;
	assert_int_equal(read_args(&j, "render ", 5, "-D", "A=1", "-DB=2", "Declare=C=3", "s.pov"), 0);
	assert_int_equal(j.ndefs, 3);
	assert_string_equal(j.defs[0].name, "A");
	assert_string_equal(j.defs[2].name, "C");
	assert_string_equal(j.defs[2].value, "3");
	/* a bare -D is display off, also before Declare= */
	assert_int_equal(read_args(&j, "render ", 3, "-D", "Declare=R=1", "s.pov"), 0);
	assert_int_equal(j.ndefs, 1);
	assert_string_equal(j.defs[0].name, "R");
}

static void streams__ga_and_files(void **state)
{
	(void)state;
	struct job j;
	assert_int_equal(read_args(&j, "render ", 3, "-GA", "+GDdbg.txt", "s.pov"), 0);
	assert_false(j.streams.console[STREAM_WARNING]);
	assert_true(j.streams.console[STREAM_DEBUG]);
	assert_string_equal(j.streams.file[STREAM_DEBUG], "dbg.txt");
	assert_int_equal(read_args(&j, "render ", 2, "Warning_Console=off", "s.pov"), 0);
	assert_false(j.streams.console[STREAM_WARNING]);
	assert_true(j.streams.console[STREAM_FATAL]);
}

static void errors__name_the_argument(void **state)
{
	(void)state;
	struct job j;
	assert_int_equal(read_args(&j, "render ", 2, "+Wabc", "s.pov"), EXIT_USAGE);
	assert_non_null(strstr(errbuf, "'+Wabc'"));
	assert_int_equal(read_args(&j, "render ", 2, "Height=-3", "s.pov"), EXIT_USAGE);
	assert_non_null(strstr(errbuf, "'Height=-3'"));
	assert_int_equal(read_args(&j, "render ", 2, "+ZQ", "s.pov"), EXIT_USAGE);
	assert_non_null(strstr(errbuf, "'+ZQ'"));
	assert_int_equal(read_args(&j, "render ", 2, "--threads=x", "s.pov"), EXIT_USAGE);
	assert_non_null(strstr(errbuf, "--threads=x"));
	assert_int_equal(read_args(&j, "render ", 2, "a.pov", "b.pov"), EXIT_USAGE);
	assert_non_null(strstr(errbuf, "'b.pov'"));
	assert_int_equal(read_args(&j, "render ", 2, "+MV3.5", "s.pov"), EXIT_USAGE);
	assert_non_null(strstr(errbuf, "'+MV3.5' is not supported by strahl"));
	assert_int_equal(read_args(&j, "check ", 2, "-o", "x"), EXIT_USAGE);
	assert_non_null(strstr(errbuf, "'-o'"));
}

static void ignored_keys__warn_and_go_on(void **state)
{
	(void)state;
	struct job j;
	assert_int_equal(read_args(&j, "render ", 3, "+MB", "Bounding_Threshold=3", "s.pov"), 0);
	assert_non_null(strstr(errbuf, "warning: '+MB' ignored"));
	assert_non_null(strstr(errbuf, "warning: 'Bounding_Threshold=3' ignored"));
	assert_int_equal(read_args(&j, "render ", 2, "Pre_Scene_Command=", "s.pov"), 0);
	assert_string_equal(errbuf, "");
	assert_int_equal(read_args(&j, "render ", 2, "Frob=1", "s.pov"), 0);
	assert_non_null(strstr(errbuf, "unknown INI key 'Frob'"));
}

static void limits__shared_by_check_and_export(void **state)
{
	(void)state;
	struct job j;
	assert_int_equal(read_args(&j, "check ", 3, "--max-iterations=5", "--dump", "s.pov"), 0);
	assert_int_equal(j.co.limits.max_loop_iterations, 5);
	assert_true(j.dump);
	assert_int_equal(read_args(&j, "export ", 3, "-o", "out.pov", "s.pov"), 0);
	assert_string_equal(j.output, "out.pov");
	assert_int_equal(read_args(&j, "export ", 2, "--dump", "s.pov"), EXIT_USAGE);
}

int main(void)
{
	/* no povray.ini of the user's: POVINI names an empty file */
	char ini[] = "/tmp/test_args_XXXXXX";
	int fd = mkstemp(ini);
	if (fd < 0)
		return 1;
	close(fd);
	setenv("POVINI", ini, 1);
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(switches__anywhere__mix_with_strahl_options),
		cmocka_unit_test(ini_keys__on_the_command_line__later_wins),
		cmocka_unit_test(animation_switches__prefixes__pick_the_longest),
		cmocka_unit_test(output_switches__set_names_and_formats),
		cmocka_unit_test(declarations__every_form),
		cmocka_unit_test(streams__ga_and_files),
		cmocka_unit_test(errors__name_the_argument),
		cmocka_unit_test(ignored_keys__warn_and_go_on),
		cmocka_unit_test(limits__shared_by_check_and_export),
	};
	int rc = cmocka_run_group_tests(tests, NULL, NULL);
	unlink(ini);
	return rc;
}
