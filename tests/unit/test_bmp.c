/* test_bmp.c - BMP output against POV-Ray 3.7's files byte for byte (24 and
 * 32 bits), round trips, the reader's top-down and bit-field files, and
 * failures. */
#include "image_fixtures.h"

static void same_as_povray(const char *pov, bool alpha)
{
	struct img_file f;
	read_ok(fixture(pov), &f);
	assert_int_equal(f.channels, alpha ? 4 : 3);
	struct image *im = picture_of(&f);
	struct img_write_opts o = opts_for(IMG_BMP, 8, alpha, enc_codes);
	write_ok(path_in("b.bmp"), im, &o);
	size_t na, nb;
	unsigned char *a = load(path_in("b.bmp"), &na), *b = load(fixture(pov), &nb);
	assert_int_equal(na, nb);
	assert_memory_equal(a, b, na); /* BMP carries no name or date */
	free(a);
	free(b);
	img_free(im);
	img_file_release(&f);
}

static void bmp_write__povray_picture__gives_povrays_file(void **state)
{
	(void)state;
	same_as_povray("g_B.bmp", false);
	same_as_povray("ga_B.bmp", true);
}

static void bmp_round_trip__odd_widths__give_the_codes(void **state)
{
	(void)state;
	for (int w = 1; w <= 6; w++) {
		struct image *im = varied_picture(w, 3);
		for (int k = 0; k < 2; k++) {
			struct img_write_opts o = opts_for(IMG_BMP, 8, k, enc_srgb);
			write_ok(path_in("rt.bmp"), im, &o);
			struct img_file f;
			read_ok(path_in("rt.bmp"), &f);
			assert_int_equal(f.channels, k ? 4 : 3);
			assert_codes(im, &o, &f, 255);
			img_file_release(&f);
		}
		img_free(im);
	}
}

static void put32(unsigned char *p, uint32_t v)
{
	for (int i = 0; i < 4; i++)
		p[i] = (unsigned char)(v >> (8 * i));
}

/* A 1x2 top-down 32-bit BI_BITFIELDS file with a V4 header, masks RGBA in
 * byte order R G B A. */
static void bmp_read__top_down_bitfields__are_placed(void **state)
{
	(void)state;
	unsigned char b[14 + 108 + 8] = {'B', 'M'};
	put32(b + 2, sizeof b);
	put32(b + 10, 14 + 108);
	put32(b + 14, 108);
	put32(b + 18, 1);
	put32(b + 22, (uint32_t)-2);
	b[26] = 1;
	b[28] = 32;
	put32(b + 30, 3);
	put32(b + 54, 0x000000ff); /* red in byte 0 */
	put32(b + 58, 0x0000ff00);
	put32(b + 62, 0x00ff0000);
	put32(b + 66, 0xff000000);
	const unsigned char px[8] = {10, 20, 30, 40, 50, 60, 70, 80};
	memcpy(b + 122, px, 8);
	save(path_in("v4.bmp"), b, sizeof b);
	struct img_file f;
	read_ok(path_in("v4.bmp"), &f);
	assert_int_equal(f.channels, 4);
	assert_int_equal(f.height, 2);
	assert_true(fabs(f.px[0] - 10 / 255.0) < 1e-6 && fabs(f.px[3] - 40 / 255.0) < 1e-6);
	assert_true(fabs(f.px[4 + 2] - 70 / 255.0) < 1e-6);
	img_file_release(&f);
}

static void bmp_read__bad_files__fail_with_messages(void **state)
{
	(void)state;
	assert_prefixes_fail(fixture("g_B.bmp"), "cut.bmp", 0);
	unsigned char b[54] = {'B', 'M'};
	put32(b + 10, 54);
	put32(b + 14, 40);
	put32(b + 18, 1);
	put32(b + 22, 1);
	b[28] = 8;
	save(path_in("pal.bmp"), b, sizeof b);
	struct img_file f;
	char err[256];
	assert_false(img_read(path_in("pal.bmp"), &f, err, sizeof err));
	assert_non_null(strstr(err, "BMP kind not supported"));
}

static void bmp_write__failures__leave_nothing(void **state)
{
	(void)state;
	assert_write_failures(IMG_BMP, "f.bmp");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(bmp_write__povray_picture__gives_povrays_file),
		cmocka_unit_test(bmp_round_trip__odd_widths__give_the_codes),
		cmocka_unit_test(bmp_read__top_down_bitfields__are_placed),
		cmocka_unit_test(bmp_read__bad_files__fail_with_messages),
		cmocka_unit_test(bmp_write__failures__leave_nothing),
	};
	return cmocka_run_group_tests(tests, make_dir, remove_dir);
}
