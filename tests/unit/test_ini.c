/* test_ini.c - src/app/ini.c: POV-Ray's INI files: comments, quoted values,
 * switches on a line, sections, nested INI files, POVINI. */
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
#include "tmpdir.h"

static void put(const char *name, const char *text)
{
	FILE *f = fopen(path_in(name), "w");
	assert_non_null(f);
	fputs(text, f);
	fclose(f);
}

static int read_ini(struct job *j, const char *arg)
{
	job_init(j, "render ");
	stderr_capture();
	int rc = ini_read(j, arg, NULL);
	stderr_release();
	return rc;
}

static void keys__comments_quotes_and_blanks(void **state)
{
	(void)state;
	struct job j;
	put("a.ini", "; a comment\n"
		     "Width = 320   ; pixels\n"
		     "Height=240\r\n"
		     "Input_File_Name=\"my scene.pov\"\n"
		     "// another comment\n"
		     "Antialias=On\n"
		     "+Q5 -J declare=Fp=0 +KFF3\n");
	assert_int_equal(read_ini(&j, path_in("a.ini")), 0);
	assert_int_equal(j.ro.width, 320);
	assert_int_equal(j.ro.height, 240);
	assert_string_equal(j.input, "my scene.pov");
	assert_int_equal(j.ro.aa_method, 1);
	assert_int_equal(j.ro.quality, 5);
	assert_false(j.ro.jitter);
	assert_int_equal(j.ndefs, 1);
	assert_string_equal(j.defs[0].name, "Fp");
	assert_int_equal(j.kff, 3);
	assert_string_equal(errbuf, "");
}

static void sections__head_always_section_when_chosen(void **state)
{
	(void)state;
	struct job j;
	put("s.ini", "Width=8\nHeight=6\n[Low]\nWidth=2\n[High]\nWidth=16\nHeight=12\n");
	assert_int_equal(read_ini(&j, path_in("s.ini")), 0);
	assert_int_equal(j.ro.width, 8);
	char arg[300];
	snprintf(arg, sizeof arg, "%s[high]", path_in("s.ini"));
	assert_int_equal(read_ini(&j, arg), 0);
	assert_int_equal(j.ro.width, 16);
	assert_int_equal(j.ro.height, 12);
	snprintf(arg, sizeof arg, "%s[Low]", path_in("s.ini"));
	assert_int_equal(read_ini(&j, arg), 0);
	assert_int_equal(j.ro.width, 2);
	assert_int_equal(j.ro.height, 6);
	snprintf(arg, sizeof arg, "%s[None]", path_in("s.ini"));
	assert_int_equal(read_ini(&j, arg), EXIT_USAGE);
	assert_non_null(strstr(errbuf, "no section [None]"));
}

static void unknown_keys__warn_with_file_and_line(void **state)
{
	(void)state;
	struct job j;
	put("u.ini", "Width=8\n\nFrobnicate=1\n");
	assert_int_equal(read_ini(&j, path_in("u.ini")), 0);
	char want[300];
	snprintf(want, sizeof want, "%s:3: warning: unknown INI key 'Frobnicate'", path_in("u.ini"));
	assert_non_null(strstr(errbuf, want));
	put("b.ini", "Width=8\nHeight=zero\n");
	assert_int_equal(read_ini(&j, path_in("b.ini")), EXIT_USAGE);
	snprintf(want, sizeof want, "%s:2: error: invalid value 'zero' in 'Height=zero': Height (+H, picture height in pixels) takes a whole number from 1 to 2147483647", path_in("b.ini"));
	assert_non_null(strstr(errbuf, want));
}

static void nested__ini_names_another(void **state)
{
	(void)state;
	struct job j;
	put("inner.ini", "Width=99\n");
	char text[300];
	snprintf(text, sizeof text, "Width=1\n%s\nHeight=7\n", path_in("inner.ini"));
	put("outer.ini", text);
	assert_int_equal(read_ini(&j, path_in("outer.ini")), 0);
	assert_int_equal(j.ro.width, 99);
	assert_int_equal(j.ro.height, 7);
	snprintf(text, sizeof text, "%s\n", path_in("self.ini"));
	put("self.ini", text);
	assert_int_equal(read_ini(&j, path_in("self.ini")), EXIT_USAGE);
	assert_non_null(strstr(errbuf, "nested"));
	assert_int_equal(read_ini(&j, path_in("missing.ini")), EXIT_IO);
}

static void povini__is_read_first(void **state)
{
	(void)state;
	struct job j;
	put("env.ini", "Width=33\n");
	setenv("POVINI", path_in("env.ini"), 1);
	job_init(&j, "render ");
	assert_int_equal(ini_read_default(&j), 0);
	assert_int_equal(j.ro.width, 33);
	unsetenv("POVINI");
	assert_true(ini_is_arg("x.ini"));
	assert_true(ini_is_arg("x.INI[Low]"));
	assert_false(ini_is_arg("x.pov"));
	assert_false(ini_is_arg("x.ini[Low"));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(keys__comments_quotes_and_blanks),
		cmocka_unit_test(sections__head_always_section_when_chosen),
		cmocka_unit_test(unknown_keys__warn_with_file_and_line),
		cmocka_unit_test(nested__ini_names_another),
		cmocka_unit_test(povini__is_read_first),
	};
	return cmocka_run_group_tests(tests, make_dir, remove_dir);
}
