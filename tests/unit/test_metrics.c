/* test_metrics.c - image metrics (src/image/metrics.c) on synthetic
 * pictures with known answers, the heat map and its legend text. */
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
#include "strahl/image.h"

#define assert_near(a, b, tol)                                                               \
	do {                                                                                 \
		double a_ = (a), b_ = (b), t_ = (tol);                                       \
		if (!(fabs(a_ - b_) <= t_))                                                  \
			fail_msg("%s = %.9g, expected %.9g (+-%g)", #a, a_, b_, t_);         \
	} while (0)

static struct img_file make_file(int w, int h, int channels, float v)
{
	struct img_file f;
	memset(&f, 0, sizeof f);
	f.width = w;
	f.height = h;
	f.channels = channels;
	f.bits = 8;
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
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
