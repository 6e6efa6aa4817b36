/* test_ppm.c - PPM output against POV-Ray 3.7's files byte for byte (8, 12
 * and 16 bits), round trips at every depth, the plain and grey readers, and
 * failures. */
#include "image_fixtures.h"

/* The bytes after the header's comment lines. */
static const unsigned char *after_comments(const unsigned char *p, size_t n, size_t *len)
{
	size_t i = 3; /* "P6\n" */
	while (i < n && p[i] == '#') {
		while (i < n && p[i] != '\n')
			i++;
		i++;
	}
	*len = n - i;
	return p + i;
}

static void same_as_povray(const char *pov, int bits)
{
	struct img_file f;
	read_ok(fixture(pov), &f);
	assert_int_equal(f.bits, bits);
	struct image *im = picture_of(&f);
	struct img_write_opts o = opts_for(IMG_PPM, bits, false, enc_codes);
	write_ok(path_in("p.ppm"), im, &o);
	size_t na, nb, la, lb;
	unsigned char *a = load(path_in("p.ppm"), &na), *b = load(fixture(pov), &nb);
	assert_memory_equal(a, "P6\n# Software: strahl\n", 22);
	const unsigned char *da = after_comments(a, na, &la), *db = after_comments(b, nb, &lb);
	assert_int_equal(la, lb);
	assert_memory_equal(da, db, la);
	free(a);
	free(b);
	img_free(im);
	img_file_release(&f);
}

static void ppm_write__povray_picture__gives_povrays_bytes(void **state)
{
	(void)state;
	same_as_povray("g_P.ppm", 8);
	same_as_povray("g12_P.ppm", 12);
	same_as_povray("g16_P.ppm", 16);
}

static void ppm_round_trip__every_depth__gives_the_codes(void **state)
{
	(void)state;
	struct image *im = varied_picture(33, 7);
	for (int bits = 5; bits <= 16; bits++) {
		struct img_write_opts o = opts_for(IMG_PPM, bits, true, enc_srgb);
		write_ok(path_in("rt.ppm"), im, &o);
		struct img_file f;
		read_ok(path_in("rt.ppm"), &f);
		assert_int_equal(f.bits, bits);
		assert_int_equal(f.channels, 3);
		o.alpha = false; /* PPM has none: the colour as rendered */
		assert_codes(im, &o, &f, (1u << bits) - 1);
		img_file_release(&f);
	}
	img_free(im);
}

static void ppm_read__plain_and_grey__are_read(void **state)
{
	(void)state;
	static const char p3[] = "P3 # plain\n2 1 # size\n# maxval next\n15\n15 0 0   0 5 15\n";
	save(path_in("p3.ppm"), (const unsigned char *)p3, sizeof p3 - 1);
	struct img_file f;
	read_ok(path_in("p3.ppm"), &f);
	assert_int_equal(f.bits, 4);
	assert_true(f.px[0] == 1.0f && f.px[1] == 0.0f);
	assert_true(fabs(f.px[5] - 5 / 15.0) < 1e-6 && f.px[6] == 1.0f);
	img_file_release(&f);
	static const unsigned char p5[] = {'P', '5', '\n', '1', ' ', '1', '\n', '6', '5', '5',
					   '3', '5', '\n', 0x80, 0x00};
	save(path_in("p5.pgm"), p5, sizeof p5);
	read_ok(path_in("p5.pgm"), &f);
	for (int c = 0; c < 3; c++)
		assert_true(fabs(f.px[c] - 32768 / 65535.0) < 1e-7);
	img_file_release(&f);
}

static void ppm_read__bad_files__fail_with_messages(void **state)
{
	(void)state;
	assert_prefixes_fail(fixture("g16_P.ppm"), "cut.ppm", 0);
	struct img_file f;
	char err[256];
	static const char over[] = "P3\n1 1\n10\n11 0 0\n";
	save(path_in("over.ppm"), (const unsigned char *)over, sizeof over - 1);
	assert_false(img_read(path_in("over.ppm"), &f, err, sizeof err));
	assert_non_null(strstr(err, "above maxval"));
	static const char pbm[] = "P4\n8 1\n\xff";
	save(path_in("b.pbm"), (const unsigned char *)pbm, sizeof pbm - 1);
	assert_false(img_read(path_in("b.pbm"), &f, err, sizeof err));
	assert_non_null(strstr(err, "PBM bitmaps are not supported"));
	static const char m0[] = "P6\n1 1\n70000\n";
	save(path_in("m0.ppm"), (const unsigned char *)m0, sizeof m0 - 1);
	assert_false(img_read(path_in("m0.ppm"), &f, err, sizeof err));
	assert_non_null(strstr(err, "maxval out of range"));
}

static void ppm_write__bad_depth_and_failures__leave_nothing(void **state)
{
	(void)state;
	struct image *im = varied_picture(3, 3);
	char err[256];
	for (int bits = 4; bits <= 17; bits += 13) {
		struct img_write_opts o = opts_for(IMG_PPM, bits, false, enc_srgb);
		assert_false(img_write(path_in("d.ppm"), im, &o, err, sizeof err));
		assert_non_null(strstr(err, "PPM bit depth"));
		assert_int_equal(access(path_in("d.ppm"), F_OK), -1);
	}
	img_free(im);
	assert_write_failures(IMG_PPM, "f.ppm");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(ppm_write__povray_picture__gives_povrays_bytes),
		cmocka_unit_test(ppm_round_trip__every_depth__gives_the_codes),
		cmocka_unit_test(ppm_read__plain_and_grey__are_read),
		cmocka_unit_test(ppm_read__bad_files__fail_with_messages),
		cmocka_unit_test(ppm_write__bad_depth_and_failures__leave_nothing),
	};
	return cmocka_run_group_tests(tests, make_dir, remove_dir);
}
