/* image.c - pixel buffers, the output transfer (POVRAY_FACTS 8.4, 7.3), the
 * formats' names, and the format dispatch of img_write and img_read. */
#include "strahl/image.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "image/img_io.h"
#include "util/atomic.h"

struct image *img_new(int width, int height)
{
	if (width <= 0 || height <= 0 || (size_t)width > SIZE_MAX / 16 / (size_t)height)
		return NULL;
	struct image *im = malloc(sizeof *im);
	if (!im)
		return NULL;
	im->width = width;
	im->height = height;
	im->px = calloc((size_t)width * (size_t)height * 4, sizeof(float));
	if (!im->px) {
		free(im);
		return NULL;
	}
	return im;
}

void img_free(struct image *im)
{
	if (!im)
		return;
	free(im->px);
	free(im);
}

static double clip01(double v)
{
	if (!(v > 0.0)) /* also NaN */
		return 0.0;
	return v < 1.0 ? v : 1.0;
}

double img_srgb_encode(double x)
{
	if (x <= 0.0031308)
		return 12.92 * x;
	return 1.055 * pow(x, 1.0 / 2.4) - 0.055;
}

double img_srgb_decode(double v)
{
	if (v <= 0.04045)
		return v / 12.92;
	return pow((v + 0.055) / 1.055, 2.4);
}

/* Working value -> unclipped file value. */
static double transfer(const struct img_encoding *enc, double x)
{
	if (enc->linear)
		return x;
	double g = enc->working_gamma;
	if (g > 0.0 && g != 1.0 && x > 0.0)
		x = pow(x, g);
	return img_srgb_encode(x);
}

double img_encode_value(const struct img_encoding *enc, double x)
{
	return clip01(transfer(enc, x));
}

unsigned img_quantise(double v, unsigned max)
{
	return (unsigned)floor(clip01(v) * max + 0.5);
}

void img_png_pixel(const struct img_write_opts *o, const float *px, double out[4])
{
	double r = px[0], g = px[1], b = px[2];
	if (!o->alpha) {
		out[0] = img_encode_value(&o->enc, r);
		out[1] = img_encode_value(&o->enc, g);
		out[2] = img_encode_value(&o->enc, b);
		out[3] = 1.0;
		return;
	}
	/* premultiplied -> straight; a pixel brighter than its alpha raises it */
	double a = px[3];
	double grey = 0.297 * r + 0.589 * g + 0.114 * b;
	if (grey > a)
		a = grey < 1.0 ? grey : 1.0;
	if (a > 0.0) {
		r /= a;
		g /= a;
		b /= a;
	} else {
		r = g = b = 0.0;
		a = 0.0;
	}
	out[0] = img_encode_value(&o->enc, r);
	out[1] = img_encode_value(&o->enc, g);
	out[2] = img_encode_value(&o->enc, b);
	out[3] = clip01(a);
}

void img_gray_pixel(const struct img_write_opts *o, const float *px, double out[2])
{
	double grey = px[0] * 0.297f + px[1] * 0.589f + px[2] * 0.114f; /* in float, as POV-Ray */
	double a = 1.0;
	if (o->alpha) {
		/* premultiplied -> straight, as img_png_pixel */
		a = px[3];
		if (grey > a)
			a = grey < 1.0 ? grey : 1.0;
		grey = a > 0.0 ? grey / a : 0.0;
		if (!(a > 0.0))
			a = 0.0;
	}
	out[0] = img_encode_value(&o->enc, grey);
	out[1] = a;
}

void img_pixel_codes(const struct img_write_opts *o, const float *px, unsigned max, unsigned q[4])
{
	double v[4];
	img_png_pixel(o, px, v);
	for (int c = 0; c < 4; c++)
		q[c] = img_quantise(v[c], max);
}

/* the code of one channel value f (an opaque pixel's), as img_pixel_codes */
static unsigned code_of(const struct img_encoding *enc, float f, unsigned max)
{
	return img_quantise(img_encode_value(enc, f), max);
}

/* the least float of code k or more, searched over the bit patterns of the
 * non-negative floats (ordered as the floats); every non-positive input
 * and NaN has code 0, +inf code max */
static float least_of(const struct img_encoding *enc, unsigned k, unsigned max)
{
	uint32_t lo = 0, hi = 0x7f800000u; /* code(lo) < k <= code(hi) */
	while (hi - lo > 1) {
		uint32_t mid = lo + (hi - lo) / 2;
		float f;
		memcpy(&f, &mid, sizeof f);
		if (code_of(enc, f, max) >= k)
			hi = mid;
		else
			lo = mid;
	}
	float f;
	memcpy(&f, &hi, sizeof f);
	return f;
}

void img_codes_init(struct img_codes *c, const struct img_write_opts *o, unsigned max, size_t npixels)
{
	c->o = o;
	c->max = max;
	/* 255 bisections of 31 steps: worth it past a few thousand pixels */
	c->table = max == 255 && !o->alpha && npixels >= 8192 && code_of(&o->enc, 0.0f, max) == 0;
	if (!c->table)
		return;
	c->least[0] = 0.0f;
	for (unsigned k = 1; k <= max; k++)
		c->least[k] = least_of(&o->enc, k, max);
}

/* the number of k in 1..255 with least[k] <= f: the code (0 for a NaN) */
static unsigned code_by_table(const float *least, float f)
{
	unsigned k = 0;
	for (unsigned step = 128; step; step >>= 1)
		if (f >= least[k + step])
			k += step;
	return k;
}

void img_codes_pixel(const struct img_codes *c, const float *px, unsigned q[4])
{
	if (!c->table) {
		img_pixel_codes(c->o, px, c->max, q);
		return;
	}
	q[0] = code_by_table(c->least, px[0]);
	q[1] = code_by_table(c->least, px[1]);
	q[2] = code_by_table(c->least, px[2]);
	q[3] = c->max;
}

double img_linear_value(const struct img_encoding *enc, double x)
{
	if (enc->linear) /* mode None: working gamma = display gamma = sRGB */
		return img_srgb_decode(x);
	double g = enc->working_gamma;
	if (g > 0.0 && g != 1.0)
		return x > 0.0 ? pow(x, g) : x < 0.0 ? -pow(-x, g) : 0.0;
	return x;
}

bool img_put(FILE *fp, const void *p, size_t n, const char *path, char *err, size_t errlen)
{
	errno = 0;
	if (n == 0 || fwrite(p, 1, n, fp) == n)
		return true;
	snprintf(err, errlen, "cannot write '%s': %s", path, strerror(errno ? errno : EIO));
	return false;
}

/* ---- formats ----------------------------------------------------------- */

static const struct {
	const char *ext; /* as POV-Ray names the files */
	bool alpha;
} formats[] = {
	[IMG_AUTO] = {NULL, false},     [IMG_PNG] = {".png", true},  [IMG_EXR] = {".exr", true},
	[IMG_TGA] = {".tga", true},     [IMG_TGA_RLE] = {".tga", true}, [IMG_PPM] = {".ppm", false},
	[IMG_HDR] = {".hdr", false},    [IMG_BMP] = {".bmp", true},  [IMG_JPEG] = {".jpg", false},
};

static bool known(enum img_format f)
{
	return (unsigned)f < sizeof formats / sizeof formats[0];
}

bool img_format_from_ext(const char *ext, enum img_format *f)
{
	static const struct {
		const char *name;
		enum img_format f;
	} names[] = {{"png", IMG_PNG}, {"exr", IMG_EXR}, {"tga", IMG_TGA}, {"ppm", IMG_PPM},
		     {"hdr", IMG_HDR}, {"bmp", IMG_BMP}, {"jpg", IMG_JPEG}, {"jpeg", IMG_JPEG}};
	if (!ext)
		return false;
	if (*ext == '.')
		ext++;
	for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
		if (strcasecmp(ext, names[i].name) == 0) {
			*f = names[i].f;
			return true;
		}
	return false;
}

const char *img_format_ext(enum img_format f)
{
	return known(f) ? formats[f].ext : NULL;
}

bool img_format_has_alpha(enum img_format f)
{
	return known(f) && formats[f].alpha;
}

enum img_format img_format_of_path(const char *path)
{
	const char *slash = strrchr(path, '/');
	const char *dot = strrchr(slash ? slash + 1 : path, '.');
	enum img_format f;
	if (dot && img_format_from_ext(dot, &f))
		return f;
	return IMG_PNG;
}

bool img_path_is_exr(const char *path)
{
	return img_format_of_path(path) == IMG_EXR;
}

/* ---- writing ------------------------------------------------------------ */

static const char *format_name(enum img_format f)
{
	switch (f) {
	case IMG_PNG: return "PNG";
	case IMG_EXR: return "OpenEXR";
	case IMG_TGA: case IMG_TGA_RLE: return "TGA";
	case IMG_PPM: return "PPM";
	case IMG_HDR: return "Radiance HDR";
	case IMG_BMP: return "BMP";
	case IMG_JPEG: return "JPEG";
	case IMG_AUTO: break;
	}
	return "unknown";
}

/* The options a format's encoder gets: its depth checked, 0 made 8, alpha
 * only where the format stores it. */
static bool check_opts(const char *path, enum img_format f, const struct img_write_opts *o,
		       struct img_write_opts *use, char *err, size_t errlen)
{
	*use = *o;
	use->format = f;
	if (use->bits == 0)
		use->bits = 8;
	if (use->gray && f != IMG_PNG && f != IMG_PPM) {
		snprintf(err, errlen, "cannot write '%s': grey output is for PNG and PPM only", path);
		return false;
	}
	if (use->gray && f == IMG_PNG)
		use->bits = 16; /* POV-Ray's grey PNG is 16-bit; its PGM keeps the depth */
	if (f == IMG_PNG && (use->bits < 5 || use->bits > 16)) {
		snprintf(err, errlen, "cannot write '%s': PNG bit depth %d (5 to 16)", path, o->bits);
		return false;
	}
	if (f == IMG_PPM && (use->bits < 5 || use->bits > 16)) {
		snprintf(err, errlen, "cannot write '%s': PPM bit depth %d (5 to 16)", path, o->bits);
		return false;
	}
	if (f == IMG_JPEG && (use->jpeg_quality < 0 || use->jpeg_quality > 100)) {
		snprintf(err, errlen, "cannot write '%s': JPEG quality %d (0 to 100)", path,
			 o->jpeg_quality);
		return false;
	}
	if (!img_format_has_alpha(f))
		use->alpha = false;
	return true;
}

bool img_write(const char *path, const struct image *im, const struct img_write_opts *o,
	       char *err, size_t errlen)
{
	if (!im || !im->px || im->width <= 0 || im->height <= 0) {
		snprintf(err, errlen, "cannot write '%s': empty image", path);
		return false;
	}
	enum img_format f = o->format == IMG_AUTO ? img_format_of_path(path) : o->format;
	if (!known(f)) {
		snprintf(err, errlen, "cannot write '%s': unknown image format %d", path, (int)f);
		return false;
	}
	struct img_write_opts use;
	if (!check_opts(path, f, o, &use, err, errlen))
		return false;
	if ((f == IMG_TGA || f == IMG_TGA_RLE) && (im->width > 65535 || im->height > 65535)) {
		snprintf(err, errlen, "cannot write '%s': %dx%d is too large for %s (65535 at most)",
			 path, im->width, im->height, format_name(f));
		return false;
	}
	struct atomic_file af;
	if (!atomic_open(&af, path, err, errlen))
		return false;
	bool ok = false;
	switch (f) {
	case IMG_EXR: ok = img_exr_write(af.fp, path, im, &use, err, errlen); break;
	case IMG_TGA: ok = img_tga_write(af.fp, path, im, &use, false, err, errlen); break;
	case IMG_TGA_RLE: ok = img_tga_write(af.fp, path, im, &use, true, err, errlen); break;
	case IMG_PPM: ok = img_ppm_write(af.fp, path, im, &use, err, errlen); break;
	case IMG_HDR: ok = img_hdr_write(af.fp, path, im, &use, err, errlen); break;
	case IMG_BMP: ok = img_bmp_write(af.fp, path, im, &use, err, errlen); break;
	case IMG_JPEG: ok = img_jpeg_write(af.fp, path, im, &use, err, errlen); break;
	case IMG_PNG: case IMG_AUTO: ok = img_png_write(af.fp, path, im, &use, err, errlen); break;
	}
	if (!ok) {
		atomic_abort(&af);
		return false;
	}
	return atomic_commit(&af, err, errlen);
}

/* ---- reading ------------------------------------------------------------ */

static long max_read_pixels = IMG_MAX_PIXELS_DEFAULT;

void img_set_max_pixels(long n)
{
	max_read_pixels = n > 0 ? n : IMG_MAX_PIXELS_DEFAULT;
}

long img_max_pixels(void)
{
	return max_read_pixels;
}

bool img_check_size(long w, long h, const char *path, char *err, size_t errlen)
{
	if (w <= 0 || h <= 0 || w > 65536 || h > 65536) {
		snprintf(err, errlen, "cannot read '%s': image size %ldx%ld (1 to 65536 a side)", path,
			 w, h);
		return false;
	}
	if ((double)w * (double)h > (double)max_read_pixels) {
		snprintf(err, errlen, "cannot read '%s': %ldx%ld pixels (%.0f) exceed the limit of %ld "
			 "pixels; raise it with --max-pixels", path, w, h, (double)w * (double)h,
			 max_read_pixels);
		return false;
	}
	return true;
}

bool img_file_alloc(struct img_file *out, long w, long h, const char *path, char *err,
		    size_t errlen)
{
	if (!img_check_size(w, h, path, err, errlen))
		return false;
	/* calloc: a hostile header's huge size costs nothing until data fills it */
	float *px = calloc((size_t)w * (size_t)h * 4, sizeof(float));
	if (!px) {
		snprintf(err, errlen, "cannot read '%s': out of memory", path);
		return false;
	}
	out->px = px;
	out->width = (int)w;
	out->height = (int)h;
	return true;
}

bool img_read_fail(struct img_file *out, const char *path, char *err, size_t errlen,
		   const char *why)
{
	img_file_release(out);
	snprintf(err, errlen, "cannot read '%s': %s", path, why);
	return false;
}

/* A whole stream in memory: *buf holds its first *len bytes, read already;
 * on success *buf is a new buffer (the caller frees it) of *len bytes. */
static bool slurp(FILE *fp, unsigned char **buf, size_t *len, const char *path, char *err,
		  size_t errlen)
{
	size_t cap = 1 << 16, n = *len;
	unsigned char *p = malloc(cap);
	if (!p) {
		snprintf(err, errlen, "cannot read '%s': out of memory", path);
		return false;
	}
	memcpy(p, *buf, n);
	/* no picture within the pixel limit is longer (plain 16-bit PPM text
	 * takes at most 18 bytes a pixel): /dev/zero is not read until memory
	 * runs out */
	double most = (double)max_read_pixels * 24.0 + 1048576.0;
	for (;;) {
		if ((double)n > most) {
			free(p);
			snprintf(err, errlen, "cannot read '%s': longer than any picture of at most %ld pixels; "
				 "raise the limit with --max-pixels", path, max_read_pixels);
			return false;
		}
		if (n == cap) {
			unsigned char *q = cap < SIZE_MAX / 2 ? realloc(p, cap * 2) : NULL;
			if (!q) {
				free(p);
				snprintf(err, errlen, "cannot read '%s': out of memory", path);
				return false;
			}
			p = q;
			cap *= 2;
		}
		size_t got = fread(p + n, 1, cap - n, fp);
		n += got;
		if (got == 0)
			break;
	}
	if (ferror(fp)) {
		int e = errno ? errno : EIO;
		free(p);
		snprintf(err, errlen, "cannot read '%s': %s", path, strerror(e));
		return false;
	}
	*buf = p;
	*len = n;
	return true;
}

static bool read_buffer(const unsigned char *p, size_t n, const char *path, struct img_file *out,
			char *err, size_t errlen)
{
	if (n >= 2 && p[0] == 'P' && p[1] >= '1' && p[1] <= '6')
		return img_ppm_read(p, n, path, out, err, errlen);
	if (n >= 2 && p[0] == '#' && p[1] == '?')
		return img_hdr_read(p, n, path, out, err, errlen);
	if (n >= 2 && p[0] == 'B' && p[1] == 'M')
		return img_bmp_read(p, n, path, out, err, errlen);
	if (n >= 3 && p[0] == 0xff && p[1] == 0xd8 && p[2] == 0xff)
		return img_jpeg_read(p, n, path, out, err, errlen);
	if (n >= 6 && (memcmp(p, "GIF87a", 6) == 0 || memcmp(p, "GIF89a", 6) == 0))
		return img_gif_read(p, n, path, out, err, errlen);
	if (img_tga_has_footer(p, n) || img_format_of_path(path) == IMG_TGA)
		return img_tga_read(p, n, path, out, err, errlen);
	snprintf(err, errlen,
		 "cannot read '%s': not a PNG, OpenEXR, TGA, PPM, Radiance HDR, BMP, JPEG or GIF file",
		 path);
	return false;
}

bool img_read(const char *path, struct img_file *out, char *err, size_t errlen)
{
	memset(out, 0, sizeof *out);
	if (img_path_is_exr(path))
		return img_exr_read(path, out, err, errlen);
	FILE *fp = strcmp(path, "-") == 0 ? stdin : fopen(path, "rb");
	if (!fp) {
		snprintf(err, errlen, "cannot read '%s': %s", path, strerror(errno));
		return false;
	}
	unsigned char sig[8] = {0};
	size_t got = fread(sig, 1, 8, fp);
	static const unsigned char png_sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
	static const unsigned char exr_sig[4] = {0x76, 0x2f, 0x31, 0x01};
	bool ok;
	if (got == 8 && memcmp(sig, png_sig, 8) == 0) {
		ok = img_png_read(fp, path, out, err, errlen);
	} else if (got >= 4 && memcmp(sig, exr_sig, 4) == 0 && fp != stdin) {
		fclose(fp);
		return img_exr_read(path, out, err, errlen);
	} else {
		unsigned char *buf = sig;
		size_t n = got;
		ok = slurp(fp, &buf, &n, path, err, errlen);
		if (ok) {
			ok = read_buffer(buf, n, path, out, err, errlen);
			free(buf);
		}
	}
	if (fp != stdin)
		fclose(fp);
	return ok;
}

void img_file_release(struct img_file *f)
{
	if (!f)
		return;
	free(f->px);
	f->px = NULL;
	free(f->index);
	f->index = NULL;
	free(f->pal);
	f->pal = NULL;
}

/* One row's pixel codes, BGR or BGRA (img_io.h). */
void img_bgr_row(const struct image *im, const struct img_write_opts *o, int y, int ch,
		 unsigned char *row)
{
	for (int x = 0; x < im->width; x++) {
		unsigned q[4];
		img_pixel_codes(o, im->px + ((size_t)y * (size_t)im->width + (size_t)x) * 4, 255, q);
		unsigned char *p = row + (size_t)x * (size_t)ch;
		p[0] = (unsigned char)q[2];
		p[1] = (unsigned char)q[1];
		p[2] = (unsigned char)q[0];
		if (ch == 4)
			p[3] = (unsigned char)q[3];
	}
}
