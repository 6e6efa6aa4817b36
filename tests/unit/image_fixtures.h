/* image_fixtures.h - what the format suites (test_tga.c, test_ppm.c,
 * test_hdr.c, test_bmp.c, test_jpeg.c) and test_image.c share: a scratch folder
 * (tmpdir.h), POV-Ray's
 * own files in tests/formats/ (made from the scenes there by povray 3.7,
 * see tests/formats/README.md), pictures that reproduce a file's stored
 * codes, and the failure checks every writer and reader must pass. */
#ifndef STRAHL_TESTS_IMAGE_FIXTURES_H
#define STRAHL_TESTS_IMAGE_FIXTURES_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <dirent.h>
#include <math.h>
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

/* tests/formats/NAME, from the source tree (ROOT, or the current folder). */
static inline const char *fixture(const char *name)
{
	static char buf[2][600];
	static int k;
	k = (k + 1) & 1;
	const char *root = getenv("ROOT");
	snprintf(buf[k], sizeof buf[k], "%s/tests/formats/%s", root && *root ? root : ".", name);
	return buf[k];
}

/* A whole file; fails the test when it cannot be read. */
static inline unsigned char *load(const char *path, size_t *n)
{
	FILE *fp = fopen(path, "rb");
	if (!fp)
		fail_msg("cannot open %s", path);
	fseek(fp, 0, SEEK_END);
	long len = ftell(fp);
	fseek(fp, 0, SEEK_SET);
	unsigned char *p = malloc((size_t)len + 1);
	assert_non_null(p);
	assert_int_equal(fread(p, 1, (size_t)len, fp), (size_t)len);
	fclose(fp);
	*n = (size_t)len;
	return p;
}

static inline void save(const char *path, const unsigned char *p, size_t n)
{
	FILE *fp = fopen(path, "wb");
	assert_non_null(fp);
	assert_int_equal(fwrite(p, 1, n, fp), n);
	fclose(fp);
}

#define enc_srgb ((struct img_encoding){false, 1.0})
#define enc_codes ((struct img_encoding){true, 1.0}) /* values are the codes */

static inline struct img_write_opts opts_for(enum img_format f, int bits, bool alpha,
				      struct img_encoding enc)
{
	struct img_write_opts o = {.bits = bits, .alpha = alpha, .enc = enc, .format = f};
	return o;
}

static inline void read_ok(const char *path, struct img_file *f)
{
	char err[512] = "";
	if (!img_read(path, f, err, sizeof err))
		fail_msg("img_read %s: %s", path, err);
}

static inline void write_ok(const char *path, const struct image *im, const struct img_write_opts *o)
{
	char err[512] = "";
	if (!img_write(path, im, o, err, sizeof err))
		fail_msg("img_write %s: %s", path, err);
}

/* A picture whose values, written with enc_codes, give back f's stored
 * codes: straight alpha premultiplied again, as the renderer holds it. */
static inline struct image *picture_of(const struct img_file *f)
{
	struct image *im = img_new(f->width, f->height);
	assert_non_null(im);
	size_t n = (size_t)f->width * (size_t)f->height;
	for (size_t i = 0; i < n; i++) {
		float a = f->px[4 * i + 3];
		for (int c = 0; c < 3; c++)
			im->px[4 * i + (size_t)c] = f->channels == 4 ? f->px[4 * i + (size_t)c] * a
								     : f->px[4 * i + (size_t)c];
		im->px[4 * i + 3] = a;
	}
	return im;
}

/* A varied picture: smooth ramps, flat runs of every length, values above 1
 * and below 0, transparency. */
static inline struct image *varied_picture(int w, int h)
{
	struct image *im = img_new(w, h);
	assert_non_null(im);
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++) {
			float *p = im->px + ((size_t)y * (size_t)w + (size_t)x) * 4;
			int run = x / (1 + y % 7);
			p[0] = (float)((run * 37 % 101) / 80.0); /* up to 1.25 */
			p[1] = (float)(x + y) / (float)(w + h);
			p[2] = (y & 1) ? 0.5f : (float)((x * 7919 % 1000) / 1000.0) - 0.1f;
			p[3] = (float)((x % 5) / 4.0);
			for (int c = 0; c < 3; c++) /* premultiplied, with some brighter than alpha */
				if (x % 3)
					p[c] *= p[3];
		}
	return im;
}

/* The file's values against img_pixel_codes of the picture: exact. */
static inline void assert_codes(const struct image *im, const struct img_write_opts *o,
			 const struct img_file *f, unsigned max)
{
	assert_int_equal(f->width, im->width);
	assert_int_equal(f->height, im->height);
	size_t n = (size_t)im->width * (size_t)im->height;
	for (size_t i = 0; i < n; i++) {
		unsigned q[4];
		img_pixel_codes(o, im->px + 4 * i, max, q);
		for (int c = 0; c < (o->alpha ? 4 : 3); c++) {
			double got = f->px[4 * i + (size_t)c] * max;
			if (fabs(got - q[c]) > 1e-3)
				fail_msg("pixel %zu channel %d: %g, expected %u", i, c, got, q[c]);
		}
	}
}

/* Every prefix of a good file shorter than its picture data, `need` bytes
 * (0: the whole file) - the first 64 lengths, then every 7th - fails to
 * read with a message, and reading never crashes. */
static inline void assert_prefixes_fail(const char *good, const char *name, size_t need)
{
	size_t n;
	unsigned char *p = load(good, &n);
	if (need)
		n = need;
	const char *t = path_in(name);
	for (size_t len = 0; len < n; len += len < 64 || len + 8 > n ? 1 : 7) {
		save(t, p, len);
		struct img_file f;
		char err[512] = "";
		if (img_read(t, &f, err, sizeof err))
			fail_msg("a %zu-byte prefix of %zu read as a picture", len, n);
		assert_non_null(strstr(err, "cannot read '"));
		assert_null(f.px);
	}
	free(p);
}

/* A missing folder, /dev/full and a file-size limit part way through: each
 * a message, no file, the old file kept, no temporary file left. */
static inline void assert_write_failures(enum img_format fmt, const char *name)
{
	struct image *im = varied_picture(300, 200);
	struct img_write_opts o = opts_for(fmt, 8, img_format_has_alpha(fmt), enc_srgb);
	char err[512] = "", p[512];
	snprintf(p, sizeof p, "%s/nope/%s", tmpdir, name);
	assert_false(img_write(p, im, &o, err, sizeof err));
	assert_non_null(strstr(err, "cannot write '"));
	assert_non_null(strstr(err, "No such file or directory"));
	struct stat st;
	if (stat("/dev/full", &st) == 0 && S_ISCHR(st.st_mode)) {
		assert_false(img_write("/dev/full", im, &o, err, sizeof err));
		assert_string_equal(err, "cannot write '/dev/full': No space left on device");
	}
	const char *t = path_in(name);
	save(t, (const unsigned char *)"precious", 8);
	fflush(NULL);
	pid_t pid = fork();
	assert_true(pid >= 0);
	if (pid == 0) {
		struct rlimit rl = {4096, 4096};
		signal(SIGXFSZ, SIG_IGN);
		if (setrlimit(RLIMIT_FSIZE, &rl) != 0)
			_exit(10);
		if (img_write(t, im, &o, err, sizeof err))
			_exit(11);
		_exit(strstr(err, "cannot write '") && strstr(err, "File too large") ? 0 : 12);
	}
	int status = 0;
	assert_int_equal(waitpid(pid, &status, 0), pid);
	assert_true(WIFEXITED(status));
	assert_int_equal(WEXITSTATUS(status), 0);
	size_t n;
	unsigned char *back = load(t, &n);
	assert_int_equal(n, 8);
	assert_memory_equal(back, "precious", 8);
	free(back);
	assert_int_equal(count_hidden(), 0);
	img_free(im);
}

#endif
