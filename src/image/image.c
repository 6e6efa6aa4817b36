/* image.c - pixel buffers, the output transfer (POVRAY_FACTS 8.4, 7.3), and
 * the format dispatch of img_write and img_read. */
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

bool img_path_is_exr(const char *path)
{
	size_t n = strlen(path);
	return n >= 4 && strcasecmp(path + n - 4, ".exr") == 0;
}

bool img_write(const char *path, const struct image *im, const struct img_write_opts *o,
	       char *err, size_t errlen)
{
	if (!im || !im->px || im->width <= 0 || im->height <= 0) {
		snprintf(err, errlen, "cannot write '%s': empty image", path);
		return false;
	}
	bool exr = img_path_is_exr(path);
	if (!exr && o->bits != 8 && o->bits != 16) {
		snprintf(err, errlen, "cannot write '%s': PNG bit depth %d (8 or 16)", path, o->bits);
		return false;
	}
	struct atomic_file af;
	if (!atomic_open(&af, path, err, errlen))
		return false;
	bool ok = exr ? img_exr_write(af.fp, path, im, o, err, errlen)
		      : img_png_write(af.fp, path, im, o, err, errlen);
	if (!ok) {
		atomic_abort(&af);
		return false;
	}
	return atomic_commit(&af, err, errlen);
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
		snprintf(err, errlen, "cannot read '%s': not a PNG or OpenEXR file", path);
		ok = false;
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
}
