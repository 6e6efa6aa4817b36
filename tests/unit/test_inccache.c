/* test_inccache.c - the process's cache of include files (src/front/inccache.c):
 * a second compilation takes an include file from it, a changed file is read
 * again, and what a compilation sees (values, #version, #declare/#local,
 * diagnostics with their locations, the dependency list, the limits) is the
 * same on a hit as on a miss. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <time.h>

#include "front/inccache.h"
#include "front_fixtures.h"
#include "tmpdir.h"

static void write_file(const char *path, const char *text)
{
	FILE *f = fopen(path, "w");
	assert_non_null(f);
	fputs(text, f);
	assert_int_equal(fclose(f), 0);
}

static void compile_in_tmp(struct fx_run *x, const char *text)
{
	struct compile_opts o;
	const char *dirs[1];
	compile_opts_default(&o);
	dirs[0] = tmpdir;
	o.include_dirs = dirs;
	o.ninclude_dirs = 1;
	fx_compile_opts(x, &o, text);
}

static struct inc_cache_stats stats(void)
{
	struct inc_cache_stats s;
	inc_cache_stats(&s);
	return s;
}

/* the second compilation hits, and sees the same values, #version and
 * dependencies as the first */
static void test_hit(void **state)
{
	struct fx_run a, b;
	const char *scene = "#version 3.7;\n#include \"c1.inc\"\n"
			    "#debug concat(str(V, 0, 0), \" \", str(X.x, 0, 1), \" \", str(version, 0, 1), \"\\n\")\n"
			    "#ifdef (L) #debug \"local leaked\\n\" #end\nsphere { 0, 1 }\n";
	(void)state;
	inc_cache_clear();
	write_file(path_in("c1.inc"), "#declare V = 42;\n#version 3.6;\n#local L = 1;\n#declare X = <1.5, 2, 3>;\n");
	compile_in_tmp(&a, scene);
	assert_true(a.ok);
	assert_int_equal(stats().entries, 1);
	assert_int_equal(stats().hits, 0);
	compile_in_tmp(&b, scene);
	assert_true(b.ok);
	assert_int_equal(stats().hits, 1);
	assert_string_equal(a.out, "42 1.5 3.6\n");
	assert_string_equal(a.out, b.out);
	assert_int_equal(a.r.ndeps, 2);
	assert_int_equal(b.r.ndeps, 2);
	assert_string_equal(b.r.deps[1], a.r.deps[1]);
	assert_non_null(strstr(b.r.deps[1], "c1.inc"));
	fx_release(&a);
	fx_release(&b);
}

/* a file that changes is read again: same size, other content */
static void test_invalidation(void **state)
{
	struct fx_run a, b;
	const char *scene = "#include \"c2.inc\"\n#debug str(V, 0, 0)\nsphere { 0, 1 }\n";
	struct timespec ts[2];
	(void)state;
	inc_cache_clear();
	write_file(path_in("c2.inc"), "#declare V = 1;\n");
	compile_in_tmp(&a, scene);
	assert_true(a.ok);
	assert_string_equal(a.out, "1");
	write_file(path_in("c2.inc"), "#declare V = 2;\n");
	/* an old modification time, so that no clock's granularity hides it */
	ts[0].tv_sec = ts[1].tv_sec = 1000000000;
	ts[0].tv_nsec = ts[1].tv_nsec = 0;
	assert_int_equal(utimensat(AT_FDCWD, path_in("c2.inc"), ts, 0), 0);
	compile_in_tmp(&b, scene);
	assert_true(b.ok);
	assert_string_equal(b.out, "2");
	assert_int_equal(stats().hits, 0);
	assert_int_equal(stats().entries, 1);
	fx_release(&a);
	fx_release(&b);
	compile_in_tmp(&a, scene);
	assert_string_equal(a.out, "2");
	assert_int_equal(stats().hits, 1);
	fx_release(&a);
}

/* an error in a cached file: the same message at the same place, with its
 * source line */
static void test_same_diagnostics(void **state)
{
	struct fx_run a, b;
	const char *scene = "#include \"c3.inc\"\n";
	(void)state;
	inc_cache_clear();
	write_file(path_in("c3.inc"), "#declare A = 1;\n\n  #declare B = A + ;\n");
	compile_in_tmp(&a, scene);
	assert_false(a.ok);
	assert_int_equal(stats().entries, 1);
	compile_in_tmp(&b, scene);
	assert_false(b.ok);
	assert_int_equal(stats().hits, 1);
	assert_non_null(strstr(a.out, "c3.inc:3:"));
	assert_non_null(strstr(a.out, "#declare B = A + ;"));
	assert_string_equal(a.out, b.out);
	fx_release(&a);
	fx_release(&b);
}

/* a file with a lexical error is never kept; its errors come each time */
static void test_lex_error_not_kept(void **state)
{
	struct fx_run a, b;
	const char *scene = "#include \"c4.inc\"\n";
	(void)state;
	inc_cache_clear();
	write_file(path_in("c4.inc"), "#declare A = 1;\n#declare S = \"open;\n");
	compile_in_tmp(&a, scene);
	assert_false(a.ok);
	assert_int_equal(stats().entries, 0);
	compile_in_tmp(&b, scene);
	assert_false(b.ok);
	assert_int_equal(stats().hits, 0);
	assert_non_null(strstr(a.out, "c4.inc:2:"));
	assert_string_equal(a.out, b.out);
	fx_release(&a);
	fx_release(&b);
}

/* the limits hold on a hit: include depth, self-inclusion */
static void test_limits_on_hit(void **state)
{
	struct fx_run a, b;
	const char *scene = "#include \"c5.inc\"\n";
	struct compile_opts o;
	const char *dirs[1];
	(void)state;
	inc_cache_clear();
	write_file(path_in("c5.inc"), "#include \"c6.inc\"\n");
	write_file(path_in("c6.inc"), "#declare Q = 1;\n");
	compile_opts_default(&o);
	dirs[0] = tmpdir;
	o.include_dirs = dirs;
	o.ninclude_dirs = 1;
	o.limits.max_include_depth = 1;
	fx_compile_opts(&a, &o, scene);
	fx_compile_opts(&b, &o, scene);
	assert_false(a.ok);
	assert_false(b.ok);
	assert_non_null(strstr(a.out, "--max-include-depth"));
	assert_string_equal(a.out, b.out);
	fx_release(&a);
	fx_release(&b);
	write_file(path_in("c7.inc"), "#declare Q = 1;\n#include \"c7.inc\"\n");
	compile_in_tmp(&a, "#include \"c7.inc\"\n");
	compile_in_tmp(&b, "#include \"c7.inc\"\n");
	assert_false(a.ok);
	assert_non_null(strstr(a.out, "includes itself"));
	assert_string_equal(a.out, b.out);
	fx_release(&a);
	fx_release(&b);
}

/* a file written just now is not kept (its times cannot tell a second
 * write within one tick of the clock apart) */
static void test_fresh_not_kept(void **state)
{
	struct fx_run a;
	(void)state;
	inc_cache_clear();
	inc_cache_min_age(2);
	write_file(path_in("c8.inc"), "#declare V = 1;\n");
	compile_in_tmp(&a, "#include \"c8.inc\"\nsphere { 0, 1 }\n");
	assert_true(a.ok);
	assert_int_equal(stats().entries, 0);
	fx_release(&a);
	inc_cache_min_age(-1);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_hit),
		cmocka_unit_test(test_invalidation),
		cmocka_unit_test(test_same_diagnostics),
		cmocka_unit_test(test_lex_error_not_kept),
		cmocka_unit_test(test_limits_on_hit),
		cmocka_unit_test(test_fresh_not_kept),
	};
	inc_cache_min_age(-1); /* the files here are all just written */
	return cmocka_run_group_tests(tests, make_dir, remove_dir);
}
