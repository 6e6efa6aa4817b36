/* test_compare.c - image metrics on synthetic pictures with known answers,
 * and strahl compare's exit statuses. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "image/img_io.h"
#include "image/metrics.h"
#include "strahl/cli.h"
#include "strahl/image.h"

#define assert_near(a, b, tol)                                                               \
	do {                                                                                 \
		double a_ = (a), b_ = (b), t_ = (tol);                                       \
		if (!(fabs(a_ - b_) <= t_))                                                  \
			fail_msg("%s = %.9g, expected %.9g (+-%g)", #a, a_, b_, t_);         \
	} while (0)

static struct img_file make_file(int w, int h, int channels, float v)
{
	struct img_file f = {w, h, channels, 8, false, NULL};
	f.px = malloc(sizeof(float) * 4 * (size_t)w * (size_t)h);
	assert_non_null(f.px);
	for (int i = 0; i < w * h; i++) {
		f.px[4 * i] = f.px[4 * i + 1] = f.px[4 * i + 2] = v;
		f.px[4 * i + 3] = 1.0f;
	}
	return f;
}

static float *pix(struct img_file *f, int x, int y)
{
	return f->px + ((size_t)y * (size_t)f->width + (size_t)x) * 4;
}

static void metrics__identical__psnr_is_infinite_and_nothing_bad(void **state)
{
	(void)state;
	struct img_file a = make_file(8, 4, 3, 0.5f), b = make_file(8, 4, 3, 0.5f);
	struct img_metrics m;
	char err[128];
	assert_true(img_metrics_compute(&a, &b, 2 / 255.0, &m, err, sizeof err));
	assert_true(isinf(m.psnr) && m.psnr > 0);
	assert_int_equal(m.bad, 0);
	assert_int_equal(m.bbox[0], -1);
	assert_near(m.max_abs[0], 0, 0);
	assert_int_equal(m.nch, 3);
	img_file_release(&a);
	img_file_release(&b);
}

/* Every value off by 0.1: MSE 0.01, PSNR exactly 20 dB, RMSE 25.5/255. */
static void metrics__uniform_offset__gives_known_psnr_and_rmse(void **state)
{
	(void)state;
	struct img_file a = make_file(10, 10, 3, 0.5f), b = make_file(10, 10, 3, 0.6f);
	struct img_metrics m;
	char err[128];
	assert_true(img_metrics_compute(&a, &b, 2 / 255.0, &m, err, sizeof err));
	assert_near(m.psnr, 20.0, 1e-5);
	for (int c = 0; c < 3; c++) {
		assert_near(m.rmse[c], 25.5, 1e-4);
		assert_near(m.mean_abs[c], 25.5, 1e-4);
		assert_near(m.max_abs[c], 25.5, 1e-4);
		double want = img_srgb_decode(0.6) - img_srgb_decode(0.5);
		assert_near(m.lin_max_abs[c], want, 1e-6);
		assert_near(m.lin_rmse[c], want, 1e-6);
	}
	assert_int_equal(m.bad, 100);
	assert_near(m.bad_pct, 100.0, 1e-9);
	assert_int_equal(m.bbox[0], 0);
	assert_int_equal(m.bbox[1], 0);
	assert_int_equal(m.bbox[2], 9);
	assert_int_equal(m.bbox[3], 9);
	img_file_release(&a);
	img_file_release(&b);
}

/* Two pixels differ, one by 3/255 (bad), one by exactly 2/255 (not more
 * than the tolerance, so not bad). */
static void metrics__few_pixels__bbox_and_tolerance_are_exact(void **state)
{
	(void)state;
	struct img_file a = make_file(20, 10, 3, 100 / 255.0f), b = make_file(20, 10, 3, 100 / 255.0f);
	pix(&b, 3, 7)[1] = 103 / 255.0f;
	pix(&b, 15, 2)[2] = 102 / 255.0f;
	pix(&b, 12, 5)[0] = 97 / 255.0f;
	struct img_metrics m;
	char err[128];
	assert_true(img_metrics_compute(&a, &b, 2 / 255.0, &m, err, sizeof err));
	assert_int_equal(m.bad, 2);
	assert_near(m.bad_pct, 1.0, 1e-9);
	assert_int_equal(m.bbox[0], 3);
	assert_int_equal(m.bbox[1], 5);
	assert_int_equal(m.bbox[2], 12);
	assert_int_equal(m.bbox[3], 7);
	assert_near(m.max_abs[1], 3, 1e-4);
	assert_near(m.max_abs[2], 2, 1e-4);
	assert_near(m.mean_abs[0], 3.0 / 200, 1e-6);
	/* MSE = (9 + 4 + 9) / 255^2 / 200 / 3 */
	double mse = 22.0 / (255.0 * 255.0) / 200.0 / 3.0;
	assert_near(m.psnr, -10 * log10(mse), 1e-4);
	/* a zero tolerance counts all three */
	assert_true(img_metrics_compute(&a, &b, 0, &m, err, sizeof err));
	assert_int_equal(m.bad, 3);
	img_file_release(&a);
	img_file_release(&b);
}

static void metrics__different_sizes__fails_with_message(void **state)
{
	(void)state;
	struct img_file a = make_file(4, 4, 3, 0), b = make_file(4, 5, 3, 0);
	struct img_metrics m;
	char err[128] = "";
	assert_false(img_metrics_compute(&a, &b, 0, &m, err, sizeof err));
	assert_non_null(strstr(err, "4x4 and 4x5"));
	img_file_release(&a);
	img_file_release(&b);
}

/* Alpha: the colour difference is weighted by alpha as ImageMagick does,
 * and the alpha channel gets its own figures. */
static void metrics__alpha__weights_colour_and_reports_alpha(void **state)
{
	(void)state;
	struct img_file a = make_file(2, 1, 4, 0.8f), b = make_file(2, 1, 3, 0.8f);
	pix(&a, 0, 0)[3] = 0.5f;
	struct img_metrics m;
	char err[128];
	assert_true(img_metrics_compute(&a, &b, 2 / 255.0, &m, err, sizeof err));
	assert_int_equal(m.nch, 4);
	assert_near(m.max_abs[3], 127.5, 1e-4);
	assert_near(m.max_abs[0], 0, 0);
	/* weighted: (0.5*0.8 - 0.8)^2 = 0.16 in one of two pixels */
	assert_near(m.psnr, -10 * log10(0.16 / 2), 1e-5);
	assert_int_equal(m.bad, 1);
	img_file_release(&a);
	img_file_release(&b);
}

static void metrics__linear_against_srgb__compares_encoded(void **state)
{
	(void)state;
	struct img_file a = make_file(3, 3, 3, 0.5f), b = make_file(3, 3, 3, (float)img_srgb_encode(0.5));
	a.linear = true;
	a.bits = 16;
	struct img_metrics m;
	char err[128];
	assert_true(img_metrics_compute(&a, &b, 1 / 255.0, &m, err, sizeof err));
	assert_near(m.max_abs[0], 0, 1e-4);
	assert_near(m.lin_max_abs[0], 0, 1e-6);
	img_file_release(&a);
	img_file_release(&b);
}

static void heatmap__small_images__are_wide_enough_for_the_legend(void **state)
{
	(void)state;
	struct img_file a = make_file(40, 30, 3, 0.2f), b = make_file(40, 30, 3, 0.2f);
	pix(&b, 10, 10)[0] = 0.7f; /* 127.5 of a 128 scale: red */
	struct img_metrics m;
	char err[128];
	assert_true(img_metrics_compute(&a, &b, 2 / 255.0, &m, err, sizeof err));
	struct image *h = img_heatmap(&a, &b, &m);
	assert_non_null(h);
	assert_true(h->width >= img_text_width("|A-B| 0-255  MAX 102  TOL 2  BAD 0.08%", 1));
	assert_true(h->height > 30);
	/* the differing pixel is the scale's top colour, the others dim */
	const float *p = h->px + ((size_t)10 * (size_t)h->width + 10) * 4;
	const float *q = h->px + ((size_t)20 * (size_t)h->width + 20) * 4;
	assert_true(p[0] > 0.9f && p[1] < 0.3f);
	assert_true(q[0] < 0.2f && q[1] < 0.2f && q[2] < 0.2f);
	img_free(h);
	struct image *s = img_side_by_side(&a, &b, &m);
	assert_non_null(s);
	assert_true(s->width > 2 * 40);
	img_free(s);
	img_file_release(&a);
	img_file_release(&b);
}

static void text__drawn__changes_pixels_inside_its_width(void **state)
{
	(void)state;
	struct image *im = img_new(40, 10);
	assert_non_null(im);
	static const float white[3] = {1, 1, 1};
	img_draw_text(im, 1, 1, 1, "0.5", white);
	int inked = 0, outside = 0, w = img_text_width("0.5", 1);
	assert_int_equal(w, 17);
	for (int y = 0; y < 10; y++)
		for (int x = 0; x < 40; x++)
			if (im->px[((size_t)y * 40 + (size_t)x) * 4] > 0.5f) {
				inked++;
				if (x < 1 || x > w || y < 1 || y > 7)
					outside++;
			}
	assert_true(inked > 20);
	assert_int_equal(outside, 0);
	img_free(im);
}

/* ---- the command -------------------------------------------------------- */

static char dir[128];

static int setup(void **state)
{
	(void)state;
	snprintf(dir, sizeof dir, "/tmp/strahl-test-compare-XXXXXX");
	return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state)
{
	(void)state;
	char cmd[600];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
	return system(cmd) == 0 ? 0 : -1;
}

static const char *file_at(const char *name)
{
	static char buf[4][256];
	static int k;
	k = (k + 1) & 3;
	snprintf(buf[k], sizeof buf[k], "%s/%s", dir, name);
	return buf[k];
}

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
	assert_true(img_write(file_at(name), im, &o, err, sizeof err));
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
	snprintf(a, sizeof a, "%s", file_at("a.png"));
	snprintf(b, sizeof b, "%s", file_at("b.png"));
	snprintf(missing, sizeof missing, "%s", file_at("missing.png"));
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
	assert_true(img_write(file_at("small.png"), im, &o, err, sizeof err));
	img_free(im);
	char c[256], s[256];
	snprintf(c, sizeof c, "%s", file_at("c.png"));
	snprintf(s, sizeof s, "%s", file_at("small.png"));
	assert_int_equal(run(3, "--quiet", c, s), 3);
}

static void cmd_compare__pictures__are_written_as_png(void **state)
{
	(void)state;
	write_png("d.png", 0.3f, 0);
	write_png("e.png", 0.3f, 2);
	char d[256], e[256], h[256], s[256];
	snprintf(d, sizeof d, "%s", file_at("d.png"));
	snprintf(e, sizeof e, "%s", file_at("e.png"));
	snprintf(h, sizeof h, "%s", file_at("heat.png"));
	snprintf(s, sizeof s, "%s", file_at("sbs.png"));
	assert_int_equal(run(7, "--quiet", "--diff", h, "--side-by-side", s, d, e), 0);
	struct img_file f;
	char err[256];
	assert_true(img_read(h, &f, err, sizeof err));
	assert_true(f.width >= 16 && f.height > 8);
	img_file_release(&f);
	assert_true(img_read(s, &f, err, sizeof err));
	assert_true(f.width > 3 * 16);
	img_file_release(&f);
	char bad[256];
	snprintf(bad, sizeof bad, "%s/no/such/dir/x.png", dir);
	assert_int_equal(run(5, "--quiet", "--diff", bad, d, e), 3);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(metrics__identical__psnr_is_infinite_and_nothing_bad),
		cmocka_unit_test(metrics__uniform_offset__gives_known_psnr_and_rmse),
		cmocka_unit_test(metrics__few_pixels__bbox_and_tolerance_are_exact),
		cmocka_unit_test(metrics__different_sizes__fails_with_message),
		cmocka_unit_test(metrics__alpha__weights_colour_and_reports_alpha),
		cmocka_unit_test(metrics__linear_against_srgb__compares_encoded),
		cmocka_unit_test(heatmap__small_images__are_wide_enough_for_the_legend),
		cmocka_unit_test(text__drawn__changes_pixels_inside_its_width),
		cmocka_unit_test(cmd_compare__exit_statuses__follow_the_contract),
		cmocka_unit_test(cmd_compare__different_sizes__exit_3),
		cmocka_unit_test(cmd_compare__pictures__are_written_as_png),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
