/* test_hdr.c - Radiance HDR output against POV-Ray 3.7's files byte for
 * byte (RGBE, run-length coding, gamma mode None), round trips of values
 * above 1, flat rows, the reader's old-style lines, and failures. */
#include "image_fixtures.h"

/* The bytes from the resolution line on. */
static const unsigned char *after_header(const unsigned char *p, size_t n, size_t *len)
{
	for (size_t i = 0; i + 3 < n; i++)
		if (p[i] == '\n' && p[i + 1] == '\n') {
			*len = n - (i + 2);
			return p + i + 2;
		}
	fail_msg("no blank line in the header");
	return NULL;
}

static void same_data(const char *mine, const char *pov)
{
	size_t na, nb, la, lb;
	unsigned char *a = load(mine, &na), *b = load(pov, &nb);
	const unsigned char *da = after_header(a, na, &la), *db = after_header(b, nb, &lb);
	assert_int_equal(la, lb);
	assert_memory_equal(da, db, la);
	free(a);
	free(b);
}

/* POV-Ray's own values (read from its file) written again give its bytes. */
static void hdr_write__povray_picture__gives_povrays_bytes(void **state)
{
	(void)state;
	struct img_file f;
	read_ok(fixture("g_H.hdr"), &f);
	assert_true(f.linear);
	assert_int_equal(f.width, 24);
	struct image *im = picture_of(&f);
	struct img_write_opts o = opts_for(IMG_HDR, 8, false, enc_srgb);
	write_ok(path_in("g.hdr"), im, &o);
	same_data(path_in("g.hdr"), fixture("g_H.hdr"));
	size_t n;
	unsigned char *p = load(path_in("g.hdr"), &n);
	static const char head[] = "#?RADIANCE\nSOFTWARE=strahl\nFORMAT=32-bit_rle_rgbe\n\n-Y 12 +X 24\n";
	assert_memory_equal(p, head, sizeof head - 1);
	free(p);
	img_free(im);
	img_file_release(&f);
}

/* leg.pov (no #version: gamma mode None) is rgb <0.5, 0.2, 2.0>: POV-Ray
 * writes the sRGB-decoded values, so does strahl; assumed_gamma 2.2 gives
 * the power law. */
static void hdr_write__gamma_modes__as_povray(void **state)
{
	(void)state;
	struct image *im = img_new(8, 8);
	assert_non_null(im);
	for (int i = 0; i < 64; i++) {
		im->px[4 * i] = 0.5f;
		im->px[4 * i + 1] = 0.2f;
		im->px[4 * i + 2] = 2.0f;
		im->px[4 * i + 3] = 1.0f;
	}
	struct img_write_opts o = opts_for(IMG_HDR, 8, false, enc_codes);
	write_ok(path_in("leg.hdr"), im, &o);
	same_data(path_in("leg.hdr"), fixture("leg_H.hdr"));
	o.enc = (struct img_encoding){false, 2.2};
	write_ok(path_in("g22.hdr"), im, &o);
	struct img_file f;
	read_ok(path_in("g22.hdr"), &f);
	double want[3] = {pow(0.5, 2.2), pow(0.2, 2.2), pow(2.0, 2.2)};
	for (int c = 0; c < 3; c++)
		assert_true(fabs(f.px[c] - want[c]) <= 4.6 / 128.0 * 1.01); /* one mantissa step of 4.59 */
	assert_true(fabs(f.px[2] - want[2]) / want[2] < 1.0 / 128);
	img_file_release(&f);
	img_free(im);
}

/* Any width (flat below 8), values far above 1 kept, each within half a
 * mantissa step of the pixel's largest component; negative and tiny give 0. */
static void hdr_round_trip__values__within_rgbe_precision(void **state)
{
	(void)state;
	int widths[] = {1, 7, 8, 9, 200, 600};
	for (size_t k = 0; k < sizeof widths / sizeof widths[0]; k++) {
		struct image *im = varied_picture(widths[k], 5);
		for (size_t i = 0; i < (size_t)widths[k] * 5; i++)
			im->px[4 * i] *= (float)(1 + i % 4) * 1000.0f;
		struct img_write_opts o = opts_for(IMG_HDR, 8, false, enc_srgb);
		write_ok(path_in("rt.hdr"), im, &o);
		struct img_file f;
		read_ok(path_in("rt.hdr"), &f);
		assert_int_equal(f.channels, 3);
		for (size_t i = 0; i < (size_t)widths[k] * 5; i++) {
			const float *p = im->px + 4 * i;
			double m = 0;
			for (int c = 0; c < 3; c++)
				if (p[c] > m)
					m = p[c];
			for (int c = 0; c < 3; c++) {
				double want = p[c] > 0 ? p[c] : 0;
				double got = f.px[4 * i + (size_t)c];
				if (m < 1e-30)
					assert_true(got == 0.0);
				else if (fabs(got - want) > m / 128.0)
					fail_msg("width %d pixel %zu ch %d: %g, expected %g", widths[k], i, c,
						 got, want);
			}
		}
		img_file_release(&f);
		img_free(im);
	}
}

/* Old-style lines: flat RGBE, and 1 1 1 n repeating the pixel before. */
static void hdr_read__old_style_lines__are_expanded(void **state)
{
	(void)state;
	static const char head[] = "#?RGBE\nEXPOSURE=1.0\n\n-Y 1 +X 5\n";
	unsigned char f5[sizeof head - 1 + 12];
	memcpy(f5, head, sizeof head - 1);
	unsigned char px[12] = {128, 64, 0, 129, 1, 1, 1, 3, 0, 0, 0, 0};
	memcpy(f5 + sizeof head - 1, px, 12);
	save(path_in("old.hdr"), f5, sizeof f5);
	struct img_file f;
	read_ok(path_in("old.hdr"), &f);
	for (int x = 0; x < 4; x++) {
		assert_true(fabs(f.px[4 * x] - 128.5 / 128) < 1e-6);
		assert_true(fabs(f.px[4 * x + 1] - 64.5 / 128) < 1e-6);
	}
	assert_true(f.px[16] == 0.0f);
	img_file_release(&f);
}

static void hdr_read__bad_files__fail_with_messages(void **state)
{
	(void)state;
	assert_prefixes_fail(fixture("g_H.hdr"), "cut.hdr", 0);
	struct img_file f;
	char err[256];
	static const char xyz[] = "#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 1 +X 1\n\1\1\1\1";
	save(path_in("xyz.hdr"), (const unsigned char *)xyz, sizeof xyz - 1);
	assert_false(img_read(path_in("xyz.hdr"), &f, err, sizeof err));
	assert_non_null(strstr(err, "32-bit_rle_rgbe only"));
	static const char rot[] = "#?RADIANCE\n\n+X 1 -Y 1\n\1\1\1\1";
	save(path_in("rot.hdr"), (const unsigned char *)rot, sizeof rot - 1);
	assert_false(img_read(path_in("rot.hdr"), &f, err, sizeof err));
	assert_non_null(strstr(err, "orientation not supported"));
	static const char huge[] = "#?RADIANCE\n\n-Y 100000 +X 100000\n";
	save(path_in("huge.hdr"), (const unsigned char *)huge, sizeof huge - 1);
	assert_false(img_read(path_in("huge.hdr"), &f, err, sizeof err));
	assert_non_null(strstr(err, "image size"));
}

static void hdr_write__failures__leave_nothing(void **state)
{
	(void)state;
	assert_write_failures(IMG_HDR, "f.hdr");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(hdr_write__povray_picture__gives_povrays_bytes),
		cmocka_unit_test(hdr_write__gamma_modes__as_povray),
		cmocka_unit_test(hdr_round_trip__values__within_rgbe_precision),
		cmocka_unit_test(hdr_read__old_style_lines__are_expanded),
		cmocka_unit_test(hdr_read__bad_files__fail_with_messages),
		cmocka_unit_test(hdr_write__failures__leave_nothing),
	};
	return cmocka_run_group_tests(tests, make_dir, remove_dir);
}
