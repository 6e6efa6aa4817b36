/* test_tga.c - TGA output against POV-Ray 3.7's own files byte for byte
 * (+FT, +FC, with and without +UA), the run-length coder's fix of POV-Ray's
 * 128-pixel slip, round trips, the reader's orientations, and failures. */
#include "image_fixtures.h"

/* The pixel bytes of a TGA file POV-Ray or strahl wrote: from 18 up to the
 * extension area the footer points at. */
static void pixel_section(const unsigned char *p, size_t n, size_t *start, size_t *len)
{
	assert_true(n > 18 + 495 + 26);
	const unsigned char *foot = p + n - 26;
	size_t ext = (size_t)foot[0] | (size_t)foot[1] << 8 | (size_t)foot[2] << 16 |
		     (size_t)foot[3] << 24;
	assert_int_equal(ext, n - 26 - 495);
	*start = 18;
	*len = ext - 18;
}

/* Write POV-Ray's picture (its codes, from its uncompressed file) as kind and
 * compare with POV-Ray's file of that kind: header, pixels, extension area
 * (all but software name, comments, date, gamma) and footer. */
static void same_as_povray(const char *raw, const char *want, enum img_format kind, bool alpha)
{
	struct img_file f;
	read_ok(fixture(raw), &f);
	assert_int_equal(f.channels, alpha ? 4 : 3);
	struct image *im = picture_of(&f);
	struct img_write_opts o = opts_for(kind, 8, alpha, enc_codes);
	const char *out = path_in("mine.tga");
	write_ok(out, im, &o);
	size_t na, nb, sa, la, sb, lb;
	unsigned char *a = load(out, &na), *b = load(fixture(want), &nb);
	assert_memory_equal(a, b, 18);
	pixel_section(a, na, &sa, &la);
	pixel_section(b, nb, &sb, &lb);
	assert_int_equal(la, lb);
	assert_memory_equal(a + sa, b + sb, la);
	const unsigned char *ea = a + na - 521, *eb = b + nb - 521;
	assert_memory_equal(ea, eb, 43);                         /* size, author */
	assert_memory_equal(ea + 467, eb + 467, 478 - 467);      /* version, key colour, ratio */
	assert_memory_equal(ea + 482, eb + 482, 495 - 482);      /* offsets, alpha type */
	assert_memory_equal(ea + 495, eb + 495, 26);             /* footer */
	assert_memory_equal(ea + 426, "strahl", 7);
	free(a);
	free(b);
	img_free(im);
	img_file_release(&f);
}

static void tga_write__uncompressed__matches_povray(void **state)
{
	(void)state;
	same_as_povray("g_T.tga", "g_T.tga", IMG_TGA, false);
	same_as_povray("ga_T.tga", "ga_T.tga", IMG_TGA, true);
}

static void tga_write__rle__matches_povray(void **state)
{
	(void)state;
	same_as_povray("g_T.tga", "g_C.tga", IMG_TGA_RLE, false);
	same_as_povray("ga_T.tga", "ga_C.tga", IMG_TGA_RLE, true);
}

/* The gamma field: 2.2 (14416/6553) over a linear working space, 1 in
 * gamma mode None and over assumed_gamma 2.2, as POV-Ray writes them. */
static void tga_write__gamma_field__is_povrays(void **state)
{
	(void)state;
	struct image *im = varied_picture(4, 3);
	struct {
		struct img_encoding enc;
		unsigned num;
	} cases[] = {{{false, 1.0}, 14416}, {{true, 1.0}, 6553}, {{false, 2.2}, 6553}};
	size_t nb;
	unsigned char *pov = load(fixture("g_T.tga"), &nb);
	assert_int_equal(pov[nb - 521 + 478] | pov[nb - 521 + 479] << 8, 14416);
	free(pov);
	for (int k = 0; k < 3; k++) {
		struct img_write_opts o = opts_for(IMG_TGA, 8, false, cases[k].enc);
		write_ok(path_in("g.tga"), im, &o);
		size_t n;
		unsigned char *p = load(path_in("g.tga"), &n);
		const unsigned char *g = p + n - 521 + 478;
		assert_int_equal(g[0] | g[1] << 8, cases[k].num);
		assert_int_equal(g[2] | g[3] << 8, 6553);
		free(p);
	}
	img_free(im);
}

/* POV-Ray 3.7's +FC drops the one odd pixel after a 128-pixel run (its file
 * reads back wrong); strahl's reads back as the uncompressed picture. */
static void tga_write__rle_after_128_pixels__keeps_every_pixel(void **state)
{
	(void)state;
	struct img_file raw, pov, back;
	read_ok(fixture("stale_T.tga"), &raw);
	read_ok(fixture("stale_C.tga"), &pov);
	assert_int_equal(raw.width, 130);
	assert_true(raw.px[128 * 4] > 0.99f && raw.px[128 * 4 + 1] < 0.01f); /* the red pixel */
	assert_true(pov.px[128 * 4] < 0.9f);                                  /* POV-Ray lost it */
	struct image *im = picture_of(&raw);
	struct img_write_opts o = opts_for(IMG_TGA_RLE, 8, false, enc_codes);
	write_ok(path_in("stale.tga"), im, &o);
	read_ok(path_in("stale.tga"), &back);
	assert_memory_equal(back.px, raw.px, sizeof(float) * 4 * 130 * 2);
	img_file_release(&raw);
	img_file_release(&pov);
	img_file_release(&back);
	img_free(im);
}

static void tga_round_trip__every_kind__gives_the_codes(void **state)
{
	(void)state;
	int sizes[][2] = {{1, 1}, {2, 3}, {127, 2}, {128, 3}, {129, 2}, {300, 9}};
	for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
		struct image *im = varied_picture(sizes[s][0], sizes[s][1]);
		for (int k = 0; k < 4; k++) {
			struct img_write_opts o =
				opts_for(k & 1 ? IMG_TGA_RLE : IMG_TGA, 8, k & 2, enc_srgb);
			struct img_file f;
			write_ok(path_in("rt.tga"), im, &o);
			read_ok(path_in("rt.tga"), &f);
			assert_int_equal(f.channels, k & 2 ? 4 : 3);
			assert_codes(im, &o, &f, 255);
			img_file_release(&f);
		}
		img_free(im);
	}
}

/* By extension with IMG_AUTO; a .tga without footer read by its name. */
static void tga_read__bottom_up_grey_and_right_to_left__are_placed(void **state)
{
	(void)state;
	/* 2x2 24-bit, bottom row first, no footer */
	unsigned char bu[18 + 12] = {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 2, 0, 24, 0x00,
				     10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120};
	save(path_in("bu.tga"), bu, sizeof bu);
	struct img_file f;
	read_ok(path_in("bu.tga"), &f);
	assert_int_equal(f.channels, 3);
	/* the file's first pixel (B10 G20 R30) is the bottom left one */
	assert_true(fabs(f.px[(2 * 1 + 0) * 4 + 0] - 30 / 255.0) < 1e-6);
	assert_true(fabs(f.px[(2 * 1 + 0) * 4 + 2] - 10 / 255.0) < 1e-6);
	assert_true(fabs(f.px[0] - 90 / 255.0) < 1e-6);
	img_file_release(&f);
	/* grey RLE, top first, right to left: a run of 2 then a raw pixel each row */
	unsigned char gr[18 + 6] = {0, 0, 11, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3, 0, 1, 0, 8, 0x30,
				    0x81, 200, 0x00, 100, 0x81, 0};
	gr[12] = 3;
	gr[14] = 1;
	save(path_in("gr.tga"), gr, sizeof gr);
	read_ok(path_in("gr.tga"), &f);
	assert_int_equal(f.width, 3);
	assert_true(fabs(f.px[2 * 4] - 200 / 255.0) < 1e-6); /* right to left */
	assert_true(fabs(f.px[0 * 4 + 1] - 100 / 255.0) < 1e-6);
	img_file_release(&f);
}

static void tga_read__bad_files__fail_with_messages(void **state)
{
	(void)state;
	/* without its extension area and footer a TGA file is whole */
	assert_prefixes_fail(fixture("g_C.tga"), "cut.tga", 1115 - 521);
	assert_prefixes_fail(fixture("ga_T.tga"), "cut.tga", 1691 - 521);
	unsigned char cm[18] = {0, 1, 1, 0, 0, 2, 0, 24, 0, 0, 0, 0, 1, 0, 1, 0, 8, 0};
	save(path_in("cm.tga"), cm, sizeof cm);
	struct img_file f;
	char err[256];
	assert_false(img_read(path_in("cm.tga"), &f, err, sizeof err));
	assert_non_null(strstr(err, "colour-mapped TGA files are not supported"));
	unsigned char big[18] = {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 24, 0};
	save(path_in("zero.tga"), big, sizeof big);
	assert_false(img_read(path_in("zero.tga"), &f, err, sizeof err));
	assert_non_null(strstr(err, "image size 0x0"));
}

static void tga_write__failures__leave_nothing(void **state)
{
	(void)state;
	assert_write_failures(IMG_TGA, "f.tga");
	assert_write_failures(IMG_TGA_RLE, "f.tga");
	struct image *im = img_new(70000, 1);
	assert_non_null(im);
	struct img_write_opts o = opts_for(IMG_TGA, 8, false, enc_srgb);
	char err[256];
	assert_false(img_write(path_in("wide.tga"), im, &o, err, sizeof err));
	assert_non_null(strstr(err, "too large for TGA"));
	assert_int_equal(access(path_in("wide.tga"), F_OK), -1);
	img_free(im);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(tga_write__uncompressed__matches_povray),
		cmocka_unit_test(tga_write__rle__matches_povray),
		cmocka_unit_test(tga_write__gamma_field__is_povrays),
		cmocka_unit_test(tga_write__rle_after_128_pixels__keeps_every_pixel),
		cmocka_unit_test(tga_round_trip__every_kind__gives_the_codes),
		cmocka_unit_test(tga_read__bottom_up_grey_and_right_to_left__are_placed),
		cmocka_unit_test(tga_read__bad_files__fail_with_messages),
		cmocka_unit_test(tga_write__failures__leave_nothing),
	};
	return cmocka_run_group_tests(tests, make_dir, remove_dir);
}
