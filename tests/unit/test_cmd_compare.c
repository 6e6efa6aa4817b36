/* test_cmd_compare.c - strahl compare's command (src/app/cmd_compare.c):
 * its exit statuses and the pictures it writes. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "strahl/cli.h"
#include "strahl/image.h"
#include "tmpdir.h"

static void write_png(const char *name, float v, int dx)
{
	struct image *im = img_new(16, 8);
	assert_non_null(im);
	for (int i = 0; i < 16 * 8; i++) {
		im->px[4 * i] = im->px[4 * i + 1] = im->px[4 * i + 2] = v;
		im->px[4 * i + 3] = 1;
	}
	if (dx)
		im->px[0] = v + 0.25f * (float)dx;
	struct img_write_opts o = {.bits = 8, .enc = {true, 1.0}};
	char err[256];
	assert_true(img_write(path_in(name), im, &o, err, sizeof err));
	img_free(im);
}

static int run(int n, ...)
{
	char *argv[16];
	va_list ap;
	va_start(ap, n);
	argv[0] = (char *)"compare";
	for (int i = 0; i < n; i++)
		argv[i + 1] = va_arg(ap, char *);
	va_end(ap);
	argv[n + 1] = NULL;
	fflush(stdout);
	return cmd_compare(n + 1, argv);
}

static void cmd_compare__exit_statuses__follow_the_contract(void **state)
{
	(void)state;
	write_png("a.png", 0.5f, 0);
	write_png("b.png", 0.5f, 1);
	char a[256], b[256], missing[256];
	snprintf(a, sizeof a, "%s", path_in("a.png"));
	snprintf(b, sizeof b, "%s", path_in("b.png"));
	snprintf(missing, sizeof missing, "%s", path_in("missing.png"));
	assert_int_equal(run(3, "--quiet", a, a), 0);
	assert_int_equal(run(3, "--quiet", a, b), 0); /* no criteria: compared */
	assert_int_equal(run(5, "--quiet", "--min-psnr", "99", a, b), 1);
	assert_int_equal(run(5, "--quiet", "--min-psnr", "20", a, b), 0);
	assert_int_equal(run(5, "--quiet", "--max-bad", "0", a, b), 1);
	assert_int_equal(run(5, "--quiet", "--max-bad", "1", a, b), 0); /* 1 of 128 = 0.78% */
	assert_int_equal(run(4, "--quiet", "--max-bad=0", "--tolerance=64/255", a), 2);
	assert_int_equal(run(5, "--quiet", "--max-bad=0", "--tolerance=64/255", a, b), 0);
	assert_int_equal(run(6, "--quiet", "--max-bad=0", "--tolerance", "0.2", a, b), 1);
	assert_int_equal(run(3, "--quiet", a, missing), 3);
	assert_int_equal(run(1, a), 2);
	assert_int_equal(run(4, a, b, a), 2);
	assert_int_equal(run(3, "--bogus", a, b), 2);
	assert_int_equal(run(4, "--tolerance", "lots", a, b), 2);
	assert_int_equal(run(2, "--min-psnr", a), 2);
	assert_int_equal(run(1, "--help"), 0);
}

static void cmd_compare__different_sizes__exit_3(void **state)
{
	(void)state;
	write_png("c.png", 0.5f, 0);
	struct image *im = img_new(5, 5);
	struct img_write_opts o = {.bits = 8, .enc = {true, 1.0}};
	char err[256];
	assert_true(img_write(path_in("small.png"), im, &o, err, sizeof err));
	img_free(im);
	char c[256], s[256];
	snprintf(c, sizeof c, "%s", path_in("c.png"));
	snprintf(s, sizeof s, "%s", path_in("small.png"));
	assert_int_equal(run(3, "--quiet", c, s), 3);
}

static void cmd_compare__pictures__are_written_as_png(void **state)
{
	(void)state;
	write_png("d.png", 0.3f, 0);
	write_png("e.png", 0.3f, 2);
	char d[256], e[256], h[256], s[256];
	snprintf(d, sizeof d, "%s", path_in("d.png"));
	snprintf(e, sizeof e, "%s", path_in("e.png"));
	snprintf(h, sizeof h, "%s", path_in("heat.png"));
	snprintf(s, sizeof s, "%s", path_in("sbs.png"));
	assert_int_equal(run(7, "--quiet", "--diff", h, "--side-by-side", s, d, e), 0);
	struct img_file f;
	char err[256];
	assert_true(img_read(h, &f, err, sizeof err));
	assert_true(f.width >= 16 && f.height > 8);
	img_file_release(&f);
	assert_true(img_read(s, &f, err, sizeof err));
	assert_true(f.width > 3 * 16);
	img_file_release(&f);
	char bad[400];
	snprintf(bad, sizeof bad, "%s/no/such/dir/x.png", tmpdir);
	assert_int_equal(run(5, "--quiet", "--diff", bad, d, e), 3);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(cmd_compare__exit_statuses__follow_the_contract),
		cmocka_unit_test(cmd_compare__different_sizes__exit_3),
		cmocka_unit_test(cmd_compare__pictures__are_written_as_png),
	};
	return cmocka_run_group_tests(tests, make_dir, remove_dir);
}
