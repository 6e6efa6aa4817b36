/* test_image.c - output encoding, PNG and OpenEXR round trips, PNG chunks,
 * the no-loss behaviour of img_write, and the formats' names and dispatch
 * (the formats themselves: test_tga.c, test_ppm.c, test_hdr.c, test_bmp.c,
 * test_jpeg.c). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <png.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "image/img_io.h"
#include "strahl/image.h"
#include "tmpdir.h"

#define assert_near(a, b, tol)                                                               \
	do {                                                                                 \
		double a_ = (a), b_ = (b), t_ = (tol);                                       \
		if (!(fabs(a_ - b_) <= t_))                                                  \
			fail_msg("%s = %.9g, expected %.9g (+-%g)", #a, a_, b_, t_);         \
	} while (0)

static struct img_encoding srgb = {false, 1.0};
static struct img_encoding lin = {true, 1.0};

static unsigned q8(const struct img_encoding *e, double x)
{
	return (unsigned)floor(img_encode_value(e, x) * 255 + 0.5);
}

static void encode__worked_example__matches_povray(void **state)
{
	(void)state;
	assert_int_equal(q8(&srgb, 0.5), 188);
	assert_int_equal(q8(&srgb, 0.2), 124);
	assert_int_equal(q8(&srgb, 0.01), 25);
	assert_int_equal(q8(&lin, 0.5), 128);
	assert_int_equal(q8(&lin, 0.2), 51);
	assert_int_equal(q8(&lin, 0.01), 3);
	/* assumed_gamma 2.2: decode x^2.2 first (POVRAY_FACTS 14) */
	struct img_encoding g22 = {false, 2.2};
	assert_int_equal(q8(&g22, 0.5), 128);
	assert_int_equal(q8(&g22, 0.2), 48);
	assert_int_equal(q8(&g22, 0.01), 0);
}

static void encode__srgb_curve__is_piecewise_not_power(void **state)
{
	(void)state;
	assert_near(img_encode_value(&srgb, 0.002), 12.92 * 0.002, 1e-12);
	assert_near(img_encode_value(&srgb, 0.18), 1.055 * pow(0.18, 1 / 2.4) - 0.055, 1e-12);
	assert_near(img_encode_value(&srgb, 1.0), 1.0, 1e-12);
}

static void encode__out_of_range__clips_after_transfer(void **state)
{
	(void)state;
	assert_near(img_encode_value(&srgb, 4.0), 1.0, 0);
	assert_near(img_encode_value(&srgb, -0.5), 0.0, 0);
	assert_near(img_encode_value(&lin, 1.5), 1.0, 0);
	assert_near(img_encode_value(&lin, -1e-9), 0.0, 0);
	assert_near(img_encode_value(&lin, NAN), 0.0, 0);
}

/* Write one pixel as a PNG and read the stored value back. */
static void write_one(const char *name, const float px[4], int bits, bool alpha,
		      const struct img_encoding *e, struct img_file *f)
{
	struct image *im = img_new(1, 1);
	assert_non_null(im);
	memcpy(im->px, px, 4 * sizeof(float));
	struct img_write_opts o = {.bits = bits, .alpha = alpha, .enc = *e};
	char err[256] = "";
	bool ok = img_write(path_in(name), im, &o, err, sizeof err);
	if (!ok)
		fail_msg("img_write: %s", err);
	img_free(im);
	ok = img_read(path_in(name), f, err, sizeof err);
	if (!ok)
		fail_msg("img_read: %s", err);
}

static void png_write__half_step__rounds_up(void **state)
{
	(void)state;
	/* 0.5*255 = 127.5 exactly: nearest with .5 up gives 128, 0.5*65535 gives 32768 */
	assert_int_equal(img_quantise(0.5, 255), 128);
	assert_int_equal(img_quantise(0.5, 65535), 32768);
	assert_int_equal(img_quantise(0.25, 2), 1);
	assert_int_equal(img_quantise(0.2499, 2), 0);
	float px[4] = {0.5f, 0.25f, 1.0f / 1024.0f, 1}; /* 63.75 -> 64, 0.249 -> 0 */
	struct img_file f;
	write_one("round.png", px, 8, false, &lin, &f);
	assert_near(f.px[0] * 255.0, 128, 1e-4);
	assert_near(f.px[1] * 255.0, 64, 1e-4);
	assert_near(f.px[2] * 255.0, 0, 1e-4);
	img_file_release(&f);
}

/* the code of f by img_pixel_codes, for one channel of an opaque pixel */
static unsigned direct_code(const struct img_write_opts *o, float f)
{
	float px[4] = {f, 0, 0, 1};
	unsigned q[4];
	img_pixel_codes(o, px, 255, q);
	return q[0];
}

static void codes_table__every_boundary__gives_the_direct_codes(void **state)
{
	(void)state;
	struct img_encoding encs[4] = {{false, 1.0}, {true, 1.0}, {false, 2.2}, {false, 0.45}};
	for (int e = 0; e < 4; e++) {
		struct img_write_opts o;
		memset(&o, 0, sizeof o);
		o.enc = encs[e];
		o.bits = 8;
		struct img_codes c;
		img_codes_init(&c, &o, 255, 640 * 480);
		assert_true(c.table);
		/* each code's least input, the float below it and the float above */
		for (unsigned k = 1; k <= 255; k++) {
			float t = c.least[k];
			float near[3] = {nextafterf(t, -INFINITY), t, nextafterf(t, INFINITY)};
			for (int i = 0; i < 3; i++) {
				float px[4] = {near[i], near[i], near[i], 1};
				unsigned q[4];
				img_codes_pixel(&c, px, q);
				if (q[0] != direct_code(&o, near[i]))
					fail_msg("encoding %d: %.9g gives %u by table, %u directly", e,
						 (double)near[i], q[0], direct_code(&o, near[i]));
				assert_int_equal(q[3], 255);
			}
			assert_true(direct_code(&o, t) >= k);
			assert_true(direct_code(&o, nextafterf(t, -INFINITY)) < k);
		}
		/* a sweep, the ends, NaN and the infinities */
		for (int i = -100; i <= 20000; i++) {
			float f = (float)i / 16384.0f;
			float px[4] = {f, f * 0.5f, f * 2.0f, 1};
			unsigned q[4];
			img_codes_pixel(&c, px, q);
			assert_int_equal(q[0], direct_code(&o, px[0]));
			assert_int_equal(q[1], direct_code(&o, px[1]));
			assert_int_equal(q[2], direct_code(&o, px[2]));
		}
		float odd[4] = {NAN, INFINITY, -INFINITY, 1};
		unsigned q[4];
		img_codes_pixel(&c, odd, q);
		assert_int_equal(q[0], 0);
		assert_int_equal(q[1], 255);
		assert_int_equal(q[2], 0);
	}
	/* small pictures, alpha and 16 bits compute directly */
	struct img_write_opts o;
	memset(&o, 0, sizeof o);
	o.enc = srgb;
	struct img_codes c;
	img_codes_init(&c, &o, 255, 64 * 48);
	assert_false(c.table);
	img_codes_init(&c, &o, 65535, 640 * 480);
	assert_false(c.table);
	o.alpha = true;
	img_codes_init(&c, &o, 255, 640 * 480);
	assert_false(c.table);
}

static void png_write__sixteen_bit__keeps_full_precision(void **state)
{
	(void)state;
	float px[4] = {0.5f, 0.2f, 0.01f, 1};
	struct img_file f;
	write_one("p16.png", px, 16, false, &srgb, &f);
	assert_int_equal(f.bits, 16);
	assert_int_equal(f.channels, 3);
	for (int c = 0; c < 3; c++) {
		double want = floor(img_encode_value(&srgb, px[c]) * 65535 + 0.5);
		assert_near(f.px[c] * 65535.0, want, 1e-2);
	}
	assert_near(f.px[3], 1.0, 0);
	img_file_release(&f);
}

static void png_round_trip__eight_bit_rgb__gives_stored_values(void **state)
{
	(void)state;
	int w = 7, h = 5;
	struct image *im = img_new(w, h);
	assert_non_null(im);
	for (int i = 0; i < w * h; i++) {
		im->px[4 * i + 0] = (float)i / (float)(w * h);
		im->px[4 * i + 1] = 1.0f - (float)i / (float)(w * h);
		im->px[4 * i + 2] = (float)(i % 3) * 0.6f; /* 1.2 clips */
		im->px[4 * i + 3] = 1;
	}
	struct img_write_opts o = {.bits = 8, .enc = srgb};
	char err[256];
	assert_true(img_write(path_in("rt8.png"), im, &o, err, sizeof err));
	struct img_file f;
	assert_true(img_read(path_in("rt8.png"), &f, err, sizeof err));
	assert_int_equal(f.width, w);
	assert_int_equal(f.height, h);
	assert_int_equal(f.bits, 8);
	assert_int_equal(f.channels, 3);
	assert_false(f.linear);
	for (int i = 0; i < w * h * 4; i++) {
		double want = (i & 3) == 3 ? 255 : floor(img_encode_value(&srgb, im->px[i]) * 255 + 0.5);
		assert_near(f.px[i] * 255.0, want, 1e-3);
	}
	img_file_release(&f);
	img_free(im);
}

static void png_round_trip__alpha__stores_straight_colour(void **state)
{
	(void)state;
	/* premultiplied rgb 0.25 with alpha 0.5 is straight 0.5 */
	float px[4] = {0.25f, 0.1f, 0.005f, 0.5f};
	struct img_file f;
	write_one("a8.png", px, 8, true, &srgb, &f);
	assert_int_equal(f.channels, 4);
	assert_near(f.px[0] * 255, 188, 1e-3);
	assert_near(f.px[1] * 255, 124, 1e-3);
	assert_near(f.px[2] * 255, 25, 1e-3);
	assert_near(f.px[3] * 255, 128, 1e-3);
	img_file_release(&f);
	write_one("a16.png", px, 16, true, &lin, &f);
	assert_int_equal(f.bits, 16);
	assert_near(f.px[0], 0.5, 1.0 / 65535);
	assert_near(f.px[3] * 65535, 32768, 1e-2);
	img_file_release(&f);
}

static void png_alpha__colour_brighter_than_alpha__raises_alpha(void **state)
{
	(void)state;
	/* emissive pixel over a transparent background: grey 0.6 > alpha 0.2 */
	float px[4] = {0.6f, 0.6f, 0.6f, 0.2f};
	struct img_file f;
	write_one("bright.png", px, 8, true, &lin, &f);
	assert_near(f.px[3] * 255, floor(0.6 * 255 + 0.5), 1e-3);
	assert_near(f.px[0] * 255, 255, 1e-3);
	img_file_release(&f);
	/* fully transparent, black */
	float zero[4] = {0, 0, 0, 0};
	write_one("clear.png", zero, 8, true, &srgb, &f);
	assert_near(f.px[3], 0, 0);
	assert_near(f.px[0], 0, 0);
	img_file_release(&f);
}

/* The chunks POV-Ray writes (POVRAY_FACTS 8.5), read back with libpng. */
static void png_write__chunks__match_povray(void **state)
{
	(void)state;
	float px[4] = {0.5f, 0.5f, 0.5f, 1};
	struct img_file f;
	write_one("chunks.png", px, 16, true, &srgb, &f);
	img_file_release(&f);
	FILE *fp = fopen(path_in("chunks.png"), "rb");
	assert_non_null(fp);
	png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
	png_infop info = png_create_info_struct(png);
	assert_int_equal(setjmp(png_jmpbuf(png)), 0);
	png_init_io(png, fp);
	png_read_info(png, info);
	assert_int_equal(png_get_bit_depth(png, info), 16);
	assert_int_equal(png_get_color_type(png, info), PNG_COLOR_TYPE_RGB_ALPHA);
	png_fixed_point g = 0;
	assert_true(png_get_gAMA_fixed(png, info, &g));
	assert_int_equal(g, 45455);
	int intent = -1;
	assert_true(png_get_sRGB(png, info, &intent));
	assert_int_equal(intent, PNG_sRGB_INTENT_PERCEPTUAL);
	png_color_8p sbit = NULL;
	assert_true(png_get_sBIT(png, info, &sbit));
	assert_int_equal(sbit->red, 16);
	assert_int_equal(sbit->alpha, 16);
	png_textp text = NULL;
	int ntext = 0;
	png_get_text(png, info, &text, &ntext);
	bool found = false;
	for (int i = 0; i < ntext; i++)
		if (!strcmp(text[i].key, "Software") && !strcmp(text[i].text, "strahl"))
			found = true;
	assert_true(found);
	png_destroy_read_struct(&png, &info, NULL);
	fclose(fp);
}

static void exr_round_trip(bool as_float, bool alpha)
{
	int w = 5, h = 37; /* more rows than one ZIP chunk */
	struct image *im = img_new(w, h);
	assert_non_null(im);
	for (int i = 0; i < w * h; i++) {
		im->px[4 * i + 0] = 0.001f * (float)i;
		im->px[4 * i + 1] = 3.5f; /* no clipping */
		im->px[4 * i + 2] = -0.25f;
		im->px[4 * i + 3] = (float)(i % 4) / 4.0f;
	}
	struct img_write_opts o = {.bits = 8, .alpha = alpha, .exr_float = as_float, .enc = srgb};
	char err[256] = "";
	const char *p = path_in(as_float ? "f.exr" : "h.exr");
	if (!img_write(p, im, &o, err, sizeof err))
		fail_msg("%s", err);
	struct img_file f;
	if (!img_read(p, &f, err, sizeof err))
		fail_msg("%s", err);
	assert_int_equal(f.width, w);
	assert_int_equal(f.height, h);
	assert_true(f.linear);
	assert_int_equal(f.bits, as_float ? 32 : 16);
	assert_int_equal(f.channels, alpha ? 4 : 3);
	double tol = as_float ? 0 : 1.0 / 1024; /* half: 10-bit mantissa */
	for (int i = 0; i < w * h; i++) {
		for (int c = 0; c < 3; c++)
			assert_near(f.px[4 * i + c], im->px[4 * i + c], tol * fmax(1, fabs(im->px[4 * i + c])));
		assert_near(f.px[4 * i + 3], alpha ? im->px[4 * i + 3] : 1.0, tol);
	}
	img_file_release(&f);
	img_free(im);
}

static void exr_round_trip__half__keeps_values_unclipped(void **state)
{
	(void)state;
	exr_round_trip(false, false);
	exr_round_trip(false, true);
}

static void exr_round_trip__float__is_exact(void **state)
{
	(void)state;
	exr_round_trip(true, true);
	exr_round_trip(true, false);
}

/* Gamma mode None (no assumed_gamma): POV-Ray 3.7 writes EXR (and HDR) with
 * the working values sRGB-decoded, its working and display gamma being the
 * same sRGB then; assumed_gamma 2.2 gives the power law. */
static void exr_write__gamma_modes__decode_as_povray(void **state)
{
	(void)state;
	struct image *im = img_new(1, 1);
	assert_non_null(im);
	im->px[0] = 0.5f;
	im->px[1] = 0.2f;
	im->px[2] = 2.0f;
	im->px[3] = 1.0f;
	struct img_encoding modes[3] = {lin, srgb, {false, 2.2}};
	for (int k = 0; k < 3; k++) {
		struct img_write_opts o = {.bits = 8, .exr_float = true, .enc = modes[k]};
		char err[256] = "";
		if (!img_write(path_in("g.exr"), im, &o, err, sizeof err))
			fail_msg("%s", err);
		struct img_file f;
		if (!img_read(path_in("g.exr"), &f, err, sizeof err))
			fail_msg("%s", err);
		for (int c = 0; c < 3; c++) {
			double x = im->px[c];
			double want = k == 0 ? img_srgb_decode(x) : k == 1 ? x : pow(x, 2.2);
			assert_near(f.px[c], want, 1e-6 * want);
		}
		img_file_release(&f);
	}
	img_free(im);
}

/* ---- nothing lost --------------------------------------------------- */

static void write_marker(const char *p, const char *text)
{
	FILE *fp = fopen(p, "w");
	assert_non_null(fp);
	fputs(text, fp);
	fclose(fp);
}

static bool has_marker(const char *p, const char *text)
{
	char buf[64] = "";
	FILE *fp = fopen(p, "r");
	if (!fp)
		return false;
	size_t n = fread(buf, 1, sizeof buf - 1, fp);
	buf[n] = 0;
	fclose(fp);
	return strcmp(buf, text) == 0;
}

static struct image *test_picture(int w, int h)
{
	struct image *im = img_new(w, h);
	assert_non_null(im);
	for (size_t i = 0; i < (size_t)w * (size_t)h * 4; i++)
		im->px[i] = (float)((i * 7919u) % 1000u) / 1000.0f; /* poorly compressible */
	return im;
}

static void img_write__missing_folder__fails_with_message(void **state)
{
	(void)state;
	struct image *im = test_picture(4, 4);
	struct img_write_opts o = {.bits = 8, .enc = srgb};
	char err[256] = "";
	assert_false(img_write(path_in("nope/out.png"), im, &o, err, sizeof err));
	assert_non_null(strstr(err, "cannot write '"));
	assert_non_null(strstr(err, "No such file or directory"));
	img_free(im);
}

static void img_write__success__replaces_target_and_leaves_no_temp(void **state)
{
	(void)state;
	const char *p = path_in("replace.png");
	write_marker(p, "old");
	chmod(p, 0640);
	struct image *im = test_picture(4, 4);
	struct img_write_opts o = {.bits = 8, .enc = srgb};
	char err[256] = "";
	assert_true(img_write(p, im, &o, err, sizeof err));
	assert_false(has_marker(p, "old"));
	struct stat st;
	assert_int_equal(stat(p, &st), 0);
	assert_int_equal(st.st_mode & 0777, 0640); /* the old file's mode is kept */
	assert_int_equal(count_hidden(), 0);
	img_free(im);
}

static void img_write__target_is_folder__fails_and_keeps_it(void **state)
{
	(void)state;
	const char *p = path_in("adir.png");
	assert_int_equal(mkdir(p, 0755), 0);
	struct image *im = test_picture(4, 4);
	struct img_write_opts o = {.bits = 8, .enc = srgb};
	char err[256] = "";
	assert_false(img_write(p, im, &o, err, sizeof err));
	assert_non_null(strstr(err, "Is a directory"));
	struct stat st;
	assert_int_equal(stat(p, &st), 0);
	assert_true(S_ISDIR(st.st_mode));
	assert_int_equal(count_hidden(), 0);
	rmdir(p);
	img_free(im);
}

static void img_write__dev_full__reports_no_space(void **state)
{
	(void)state;
	struct stat st;
	if (stat("/dev/full", &st) != 0 || !S_ISCHR(st.st_mode))
		skip();
	struct image *im = test_picture(64, 64);
	struct img_write_opts o = {.bits = 8, .enc = srgb};
	char err[256] = "";
	assert_false(img_write("/dev/full", im, &o, err, sizeof err));
	assert_string_equal(err, "cannot write '/dev/full': No space left on device");
	assert_int_equal(stat("/dev/full", &st), 0);
	assert_true(S_ISCHR(st.st_mode)); /* not replaced by a regular file */
	/* through a symbolic link: the link stays a link */
	const char *l = path_in("full.png");
	assert_int_equal(symlink("/dev/full", l), 0);
	assert_false(img_write(l, im, &o, err, sizeof err));
	assert_non_null(strstr(err, "No space left on device"));
	assert_int_equal(lstat(l, &st), 0);
	assert_true(S_ISLNK(st.st_mode));
	assert_int_equal(count_hidden(), 0);
	unlink(l);
	img_free(im);
}

/* A file-size limit makes the disk "full" part way through the write: the
 * write fails, the old file survives, and no temporary file is left. */
static void img_write_in_child(const char *p, bool exr)
{
	struct rlimit rl = {4096, 4096};
	signal(SIGXFSZ, SIG_IGN);
	if (setrlimit(RLIMIT_FSIZE, &rl) != 0)
		_exit(10);
	struct image *im = test_picture(200, 200);
	struct img_write_opts o = {.bits = 16, .alpha = true, .exr_float = true, .enc = srgb};
	char err[256] = "";
	(void)exr;
	bool ok = img_write(p, im, &o, err, sizeof err);
	if (ok)
		_exit(11);
	if (!strstr(err, "cannot write '") || !strstr(err, "File too large"))
		_exit(12);
	_exit(0);
}

static void img_write__disk_full_midway__keeps_old_file_and_no_temp(void **state)
{
	(void)state;
	const char *names[2] = {"full.png", "full.exr"};
	for (int k = 0; k < 2; k++) {
		const char *p = path_in(names[k]);
		write_marker(p, "precious");
		fflush(NULL);
		pid_t pid = fork();
		assert_true(pid >= 0);
		if (pid == 0)
			img_write_in_child(p, k == 1);
		int st = 0;
		assert_int_equal(waitpid(pid, &st, 0), pid);
		assert_true(WIFEXITED(st));
		assert_int_equal(WEXITSTATUS(st), 0);
		assert_true(has_marker(p, "precious"));
		assert_int_equal(count_hidden(), 0);
	}
}

/* As root, a read-only folder only stops a process without privileges, so
 * the write runs in a child that gives them up first. */
static void img_write__read_only_folder__fails_and_keeps_old_file(void **state)
{
	(void)state;
	const char *d = path_in("ro");
	char p[512];
	snprintf(p, sizeof p, "%s/x.png", d);
	assert_int_equal(mkdir(d, 0755), 0);
	write_marker(p, "old");
	assert_int_equal(chmod(d, 0555), 0);
	assert_int_equal(chmod(tmpdir, 0755), 0);
	fflush(NULL);
	pid_t pid = fork();
	assert_true(pid >= 0);
	if (pid == 0) {
		if (geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0))
			_exit(10);
		struct image *im = test_picture(4, 4);
		struct img_write_opts o = {.bits = 8, .enc = srgb};
		char err[256] = "";
		if (img_write(p, im, &o, err, sizeof err))
			_exit(11);
		_exit(strstr(err, "Permission denied") ? 0 : 12);
	}
	int st = 0;
	assert_int_equal(waitpid(pid, &st, 0), pid);
	assert_true(WIFEXITED(st));
	assert_int_equal(WEXITSTATUS(st), 0);
	assert_true(has_marker(p, "old"));
	chmod(d, 0755);
	DIR *dd = opendir(d);
	struct dirent *e;
	int others = 0;
	while (dd && (e = readdir(dd)))
		if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..") && strcmp(e->d_name, "x.png"))
			others++;
	if (dd)
		closedir(dd);
	assert_int_equal(others, 0);
}

static void img_read__not_an_image__fails_with_message(void **state)
{
	(void)state;
	const char *p = path_in("text.png");
	write_marker(p, "hello, world");
	struct img_file f;
	char err[256] = "";
	assert_false(img_read(p, &f, err, sizeof err));
	assert_non_null(
	    strstr(err, "not a PNG, OpenEXR, TGA, PPM, Radiance HDR, BMP, JPEG or GIF file"));
	assert_false(img_read(path_in("absent.png"), &f, err, sizeof err));
	assert_non_null(strstr(err, "No such file"));
	/* a truncated PNG */
	struct image *im = test_picture(32, 32);
	struct img_write_opts o = {.bits = 8, .enc = srgb};
	assert_true(img_write(p, im, &o, err, sizeof err));
	assert_int_equal(truncate(p, 100), 0);
	assert_false(img_read(p, &f, err, sizeof err));
	assert_non_null(strstr(err, "cannot read"));
	img_free(im);
}

/* Write a PNG of any colour type with libpng itself. */
static void raw_png(const char *p, int w, int h, int depth, int ctype, const unsigned char *data,
		    const png_color *palette, int npal, const unsigned char *trns, int ntrns)
{
	FILE *fp = fopen(p, "wb");
	assert_non_null(fp);
	png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
	png_infop info = png_create_info_struct(png);
	assert_int_equal(setjmp(png_jmpbuf(png)), 0);
	png_init_io(png, fp);
	png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, depth, ctype, PNG_INTERLACE_NONE,
		     PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
	if (palette)
		png_set_PLTE(png, info, palette, npal);
	if (trns)
		png_set_tRNS(png, info, trns, ntrns, NULL);
	png_write_info(png, info);
	size_t stride = png_get_rowbytes(png, info);
	for (int y = 0; y < h; y++)
		png_write_row(png, data + (size_t)y * stride);
	png_write_end(png, NULL);
	png_destroy_write_struct(&png, &info);
	fclose(fp);
}

static void png_read__grey_palette_and_low_depth__become_rgba(void **state)
{
	(void)state;
	struct img_file f;
	char err[256];
	/* 16-bit grey with alpha: 0x8000 grey, 0xffff alpha */
	const unsigned char ga16[4] = {0x80, 0x00, 0xff, 0xff};
	raw_png(path_in("ga16.png"), 1, 1, 16, PNG_COLOR_TYPE_GRAY_ALPHA, ga16, NULL, 0, NULL, 0);
	assert_true(img_read(path_in("ga16.png"), &f, err, sizeof err));
	assert_int_equal(f.bits, 16);
	assert_int_equal(f.channels, 4);
	for (int c = 0; c < 3; c++)
		assert_near(f.px[c], 32768 / 65535.0, 1e-7);
	assert_near(f.px[3], 1.0, 0);
	img_file_release(&f);
	/* palette with a transparent entry */
	const png_color pal[2] = {{255, 0, 0}, {0, 0, 255}};
	const unsigned char trns[1] = {0};
	const unsigned char idx[2] = {0, 1};
	raw_png(path_in("pal.png"), 2, 1, 8, PNG_COLOR_TYPE_PALETTE, idx, pal, 2, trns, 1);
	assert_true(img_read(path_in("pal.png"), &f, err, sizeof err));
	assert_int_equal(f.channels, 4);
	assert_int_equal(f.bits, 8);
	assert_near(f.px[0], 1.0, 0);
	assert_near(f.px[3], 0.0, 0);
	assert_near(f.px[4 + 2], 1.0, 0);
	assert_near(f.px[4 + 3], 1.0, 0);
	img_file_release(&f);
	/* 1-bit grey: 8 pixels in one byte */
	const unsigned char bits[1] = {0xa0}; /* 1 0 1 0 0 0 0 0 */
	raw_png(path_in("bw.png"), 8, 1, 1, PNG_COLOR_TYPE_GRAY, bits, NULL, 0, NULL, 0);
	assert_true(img_read(path_in("bw.png"), &f, err, sizeof err));
	assert_int_equal(f.channels, 3);
	assert_int_equal(f.width, 8);
	assert_near(f.px[0], 1.0, 0);
	assert_near(f.px[4], 0.0, 0);
	assert_near(f.px[8 + 1], 1.0, 0);
	assert_near(f.px[12 + 3], 1.0, 0);
	img_file_release(&f);
}

/* ---- formats ------------------------------------------------------------ */

static void img_format__names__as_povray_names_files(void **state)
{
	(void)state;
	static const struct {
		const char *ext;
		enum img_format f;
	} names[] = {{"png", IMG_PNG}, {".PNG", IMG_PNG}, {"exr", IMG_EXR}, {".tga", IMG_TGA},
		     {"Tga", IMG_TGA}, {"ppm", IMG_PPM}, {".hdr", IMG_HDR}, {"bmp", IMG_BMP},
		     {".jpg", IMG_JPEG}, {"JPEG", IMG_JPEG}};
	for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
		enum img_format f = IMG_AUTO;
		assert_true(img_format_from_ext(names[i].ext, &f));
		assert_int_equal(f, names[i].f);
	}
	enum img_format f = IMG_PNG;
	assert_false(img_format_from_ext("gif", &f));
	assert_false(img_format_from_ext("", &f));
	assert_false(img_format_from_ext(".tgax", &f));
	assert_false(img_format_from_ext(NULL, &f));
	assert_int_equal(f, IMG_PNG);
	assert_string_equal(img_format_ext(IMG_PNG), ".png");
	assert_string_equal(img_format_ext(IMG_EXR), ".exr");
	assert_string_equal(img_format_ext(IMG_TGA), ".tga");
	assert_string_equal(img_format_ext(IMG_TGA_RLE), ".tga");
	assert_string_equal(img_format_ext(IMG_PPM), ".ppm");
	assert_string_equal(img_format_ext(IMG_HDR), ".hdr");
	assert_string_equal(img_format_ext(IMG_BMP), ".bmp");
	assert_string_equal(img_format_ext(IMG_JPEG), ".jpg");
	assert_null(img_format_ext(IMG_AUTO));
	assert_int_equal(img_format_of_path("a/b.c/x.JPEG"), IMG_JPEG);
	assert_int_equal(img_format_of_path("a.tga/x"), IMG_PNG);
	assert_int_equal(img_format_of_path("/dev/full"), IMG_PNG);
	assert_true(img_format_has_alpha(IMG_TGA) && img_format_has_alpha(IMG_BMP));
	assert_false(img_format_has_alpha(IMG_JPEG) || img_format_has_alpha(IMG_PPM) ||
		     img_format_has_alpha(IMG_HDR));
}

/* IMG_AUTO follows the extension; a format given wins over it; every
 * format written is read back as that format. */
static void img_write__format__by_extension_or_as_given(void **state)
{
	(void)state;
	struct image *im = test_picture(5, 4);
	char err[256];
	static const struct {
		const char *name;
		enum img_format f;
		unsigned char magic[3];
	} cases[] = {{"a.tga", IMG_AUTO, {0, 0, 2}},       {"a.ppm", IMG_AUTO, {'P', '6', '\n'}},
		     {"a.hdr", IMG_AUTO, {'#', '?', 'R'}}, {"a.bmp", IMG_AUTO, {'B', 'M', 54 + 4 * 16}},
		     {"a.jpeg", IMG_AUTO, {0xff, 0xd8, 0xff}}, {"a.png", IMG_TGA_RLE, {0, 0, 10}},
		     {"a.png", IMG_PPM, {'P', '6', '\n'}}, {"b.jpg", IMG_PNG, {0x89, 'P', 'N'}}};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		struct img_write_opts o = {.bits = 8, .enc = srgb, .format = cases[i].f};
		const char *p = path_in(cases[i].name);
		assert_true(img_write(p, im, &o, err, sizeof err));
		unsigned char head[3] = {0};
		FILE *fp = fopen(p, "rb");
		assert_non_null(fp);
		assert_int_equal(fread(head, 1, 3, fp), 3);
		fclose(fp);
		assert_memory_equal(head, cases[i].magic, 3);
		struct img_file f;
		assert_true(img_read(p, &f, err, sizeof err));
		assert_int_equal(f.width, 5);
		img_file_release(&f);
	}
	struct img_write_opts o = {.bits = 8, .enc = srgb, .format = (enum img_format)42};
	assert_false(img_write(path_in("x.png"), im, &o, err, sizeof err));
	assert_non_null(strstr(err, "unknown image format 42"));
	img_free(im);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(encode__worked_example__matches_povray),
		cmocka_unit_test(encode__srgb_curve__is_piecewise_not_power),
		cmocka_unit_test(encode__out_of_range__clips_after_transfer),
		cmocka_unit_test(png_write__half_step__rounds_up),
		cmocka_unit_test(codes_table__every_boundary__gives_the_direct_codes),
		cmocka_unit_test(png_write__sixteen_bit__keeps_full_precision),
		cmocka_unit_test(png_round_trip__eight_bit_rgb__gives_stored_values),
		cmocka_unit_test(png_round_trip__alpha__stores_straight_colour),
		cmocka_unit_test(png_alpha__colour_brighter_than_alpha__raises_alpha),
		cmocka_unit_test(png_write__chunks__match_povray),
		cmocka_unit_test(exr_round_trip__half__keeps_values_unclipped),
		cmocka_unit_test(exr_round_trip__float__is_exact),
		cmocka_unit_test(exr_write__gamma_modes__decode_as_povray),
		cmocka_unit_test(img_write__missing_folder__fails_with_message),
		cmocka_unit_test(img_write__success__replaces_target_and_leaves_no_temp),
		cmocka_unit_test(img_write__target_is_folder__fails_and_keeps_it),
		cmocka_unit_test(img_write__dev_full__reports_no_space),
		cmocka_unit_test(img_write__disk_full_midway__keeps_old_file_and_no_temp),
		cmocka_unit_test(img_write__read_only_folder__fails_and_keeps_old_file),
		cmocka_unit_test(img_read__not_an_image__fails_with_message),
		cmocka_unit_test(png_read__grey_palette_and_low_depth__become_rgba),
		cmocka_unit_test(img_format__names__as_povray_names_files),
		cmocka_unit_test(img_write__format__by_extension_or_as_given),
	};
	return cmocka_run_group_tests(tests, make_dir, remove_dir);
}
