/* test_jpeg.c - JPEG output against POV-Ray 3.7's file (same libjpeg, same
 * settings: the coded data byte for byte), quality, round trips, and
 * failures. */
#include "image_fixtures.h"

/* From the first quantisation table on: all but JFIF and comment markers. */
static const unsigned char *from_dqt(const unsigned char *p, size_t n, size_t *len)
{
	for (size_t i = 2; i + 1 < n; i++)
		if (p[i] == 0xff && p[i + 1] == 0xdb) {
			*len = n - i;
			return p + i;
		}
	fail_msg("no DQT marker");
	return NULL;
}

/* g_J.jpg is the picture of g_T.tga (one render of g.pov). */
static void jpeg_write__povray_picture__gives_povrays_data(void **state)
{
	(void)state;
	struct img_file f;
	read_ok(fixture("g_T.tga"), &f);
	struct image *im = picture_of(&f);
	struct img_write_opts o = opts_for(IMG_JPEG, 8, false, enc_codes);
	write_ok(path_in("j.jpg"), im, &o);
	size_t na, nb, la, lb;
	unsigned char *a = load(path_in("j.jpg"), &na), *b = load(fixture("g_J.jpg"), &nb);
	const unsigned char *da = from_dqt(a, na, &la), *db = from_dqt(b, nb, &lb);
	assert_int_equal(la, lb);
	assert_memory_equal(da, db, la);
	static const unsigned char com[] = "\xff\xfe\x00\x13Software: strahl\n";
	bool found = false;
	for (size_t i = 0; i + sizeof com - 1 < na && !found; i++)
		found = memcmp(a + i, com, sizeof com - 1) == 0;
	assert_true(found);
	free(a);
	free(b);
	img_free(im);
	img_file_release(&f);
}

static double max_error(const struct image *im, const struct img_write_opts *o,
			const struct img_file *f)
{
	double worst = 0;
	for (size_t i = 0; i < (size_t)im->width * (size_t)im->height; i++) {
		unsigned q[4];
		img_pixel_codes(o, im->px + 4 * i, 255, q);
		for (int c = 0; c < 3; c++) {
			double d = fabs(f->px[4 * i + (size_t)c] * 255 - q[c]);
			if (d > worst)
				worst = d;
		}
	}
	return worst;
}

static void jpeg_round_trip__quality__bounds_the_error(void **state)
{
	(void)state;
	struct image *im = img_new(40, 30);
	assert_non_null(im);
	for (int y = 0; y < 30; y++)
		for (int x = 0; x < 40; x++) {
			float *p = im->px + (y * 40 + x) * 4;
			p[0] = (float)x / 40;
			p[1] = (float)y / 30;
			p[2] = 0.5f;
			p[3] = 1;
		}
	size_t sizes[2];
	int q[2] = {30, 100};
	for (int k = 0; k < 2; k++) {
		struct img_write_opts o = opts_for(IMG_JPEG, 8, true, enc_srgb);
		o.jpeg_quality = q[k];
		write_ok(path_in("q.jpg"), im, &o);
		struct img_file f;
		read_ok(path_in("q.jpg"), &f);
		assert_int_equal(f.channels, 3); /* no alpha in JPEG */
		o.alpha = false;
		double e = max_error(im, &o, &f);
		assert_true(k == 0 ? e > 2 : e <= 3);
		size_t n;
		free(load(path_in("q.jpg"), &n));
		sizes[k] = n;
		img_file_release(&f);
	}
	assert_true(sizes[0] < sizes[1]);
	struct img_write_opts o = opts_for(IMG_JPEG, 8, false, enc_srgb);
	o.jpeg_quality = 101;
	char err[256];
	assert_false(img_write(path_in("bad.jpg"), im, &o, err, sizeof err));
	assert_non_null(strstr(err, "JPEG quality 101"));
	img_free(im);
}

static void jpeg_read__bad_files__fail_with_messages(void **state)
{
	(void)state;
	/* all but the end marker: libjpeg needs no EOI after the last scan */
	assert_prefixes_fail(fixture("g_J.jpg"), "cut.jpg", 943 - 2);
}

static void jpeg_write__failures__leave_nothing(void **state)
{
	(void)state;
	assert_write_failures(IMG_JPEG, "f.jpg");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(jpeg_write__povray_picture__gives_povrays_data),
		cmocka_unit_test(jpeg_round_trip__quality__bounds_the_error),
		cmocka_unit_test(jpeg_read__bad_files__fail_with_messages),
		cmocka_unit_test(jpeg_write__failures__leave_nothing),
	};
	return cmocka_run_group_tests(tests, make_dir, remove_dir);
}
