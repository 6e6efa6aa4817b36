/* imgload.c - the image loader the app hands the front end
 * (compile_opts.load_image): reads an image file (src/image) and decodes
 * its values as POV-Ray 3.7 does for image_map, bump_map, image_pattern
 * and height_field:
 *   - no gamma correction in a legacy scene, nor for height_field,
 *     bump_map and image_pattern (unless the image's own `gamma` says);
 *   - otherwise the file's values are decoded and re-encoded for the
 *     working gamma (assumed_gamma): PNG by its sRGB or gAMA chunk, else
 *     as sRGB; GIF, TGA, BMP and JPEG as sRGB; PPM/PGM not at all;
 *     OpenEXR and HDR are linear; under #version < 3.7 the default
 *     decoding is the working gamma itself (no change);
 *   - `gamma G` (or `gamma srgb`) on the image decodes with G instead. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/imgload.h"
#include "image/img_io.h"

enum curve { C_NONE, C_SRGB, C_POWER };

struct decode {
	bool raw;            /* the file's values as they are */
	enum curve from;     /* the file's encoding */
	double from_gamma;   /* C_POWER: value = linear^(1/g), decoded as v^g */
	double working;      /* then encoded for the working gamma */
};

static double decode_value(const struct decode *d, double v)
{
	double lin;
	if (d->raw)
		return v;
	switch (d->from) {
	case C_SRGB: lin = img_srgb_decode(v); break;
	case C_POWER: lin = v <= 0 ? 0 : pow(v, d->from_gamma); break;
	default: lin = v; break;
	}
	if (d->working != 1.0)
		lin = lin <= 0 ? 0 : pow(lin, 1.0 / d->working);
	return lin;
}

/* the file's first two bytes */
static unsigned magic(const char *path)
{
	unsigned char b[2] = { 0, 0 };
	FILE *f = fopen(path, "rb");
	if (!f)
		return 0;
	size_t n = fread(b, 1, 2, f);
	fclose(f);
	return n == 2 ? (unsigned)b[0] << 8 | b[1] : 0;
}

static bool is_ppm(const char *path)
{
	unsigned m = magic(path);
	return (m >> 8) == 'P' && (m & 0xff) >= '1' && (m & 0xff) <= '6';
}

/* POV-Ray reads a grey PNG of 8 bits or less through a grey palette: the
 * decoded value's grey, in single precision, stored in 8 bits (truncated) */
static float grey8(double v)
{
	float g = (float)v;
	float y = g * 0.297f + g * 0.589f + g * 0.114f;
	float q = y * 255.0f;
	int k = q < 0 ? 0 : q > 255 ? 255 : (int)q;
	return (float)k / 255.0f;
}

static struct decode decode_of(const struct compile_image_req *q, const struct img_file *f)
{
	struct decode d = { false, C_NONE, 1.0, 1.0 };
	bool png = !f->linear && f->gamma_chunk != 0;
	if (q->gamma_given) {
		d.from = q->gamma == 0 ? C_SRGB : C_POWER;
		d.from_gamma = q->gamma;
		d.working = q->gamma_correct && q->mode != CGAMMA_NONE ? q->working_gamma : 1.0;
		return d;
	}
	if (!q->gamma_correct || q->mode == CGAMMA_NONE) {
		d.raw = true;
		return d;
	}
	d.working = q->working_gamma;
	if (f->linear) {
		d.from = C_NONE;
	} else if (png && f->gamma_chunk == 1) {
		d.from = C_SRGB;
	} else if (png && f->gamma_chunk == 2) {
		d.from = C_POWER;
		d.from_gamma = 1.0 / f->file_gamma;
	} else if (q->mode == CGAMMA_36) {
		d.raw = true; /* decoded with the working gamma and encoded with it */
	} else if (is_ppm(q->path)) {
		d.raw = true; /* POV-Ray 3.7 gives PPM/PGM no default gamma */
	} else {
		d.from = C_SRGB;
	}
	if (!d.raw && d.from == C_POWER && fabs(d.from_gamma - d.working) < 1e-12)
		d.raw = true;
	return d;
}

/* POT: the GIF's left half the high bytes, its right half the low bytes
 * of 16-bit grey values (no gamma, no palette) */
static bool pot_of(const struct compile_image_req *q, struct img_file *f, char *err, size_t errlen)
{
	if (!f->index || f->width % 2 != 0) {
		snprintf(err, errlen, "cannot read '%s': not a POT file (a GIF of even width)", q->path);
		return false;
	}
	int w = f->width / 2, h = f->height;
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++) {
			size_t row = (size_t)y * (size_t)f->width;
			unsigned v = (unsigned)f->index[row + x] << 8 | f->index[row + x + w];
			float *p = f->px + 4 * ((size_t)y * (size_t)w + x);
			p[0] = p[1] = p[2] = (float)(v / 65535.0);
			p[3] = 1;
		}
	free(f->index);
	free(f->pal);
	f->index = NULL;
	f->pal = NULL;
	f->width = w;
	f->grey = true;
	f->bits = 16;
	f->channels = 3;
	return true;
}

bool app_load_image(const struct compile_image_req *q, struct image_data *out, char *err,
		    size_t errlen)
{
	struct img_file f;
	memset(out, 0, sizeof *out);
	if (!img_read(q->path, &f, err, errlen))
		return false;
	if (q->pot && !pot_of(q, &f, err, errlen)) {
		img_file_release(&f);
		return false;
	}
	struct decode d = decode_of(q, &f);
	if (q->pot)
		d.raw = true; /* POV-Ray adjusts no gamma there */
	size_t n = (size_t)f.width * (size_t)f.height;
	bool requant = f.grey && f.bits <= 8 && f.channels == 3 && !f.index && magic(q->path) == 0x8950;
	for (size_t i = 0; i < n; i++)
		for (int c = 0; c < 3; c++) {
			double v = decode_value(&d, f.px[4 * i + c]);
			f.px[4 * i + c] = requant ? grey8(v) : (float)v;
		}
	if (f.index)
		for (int i = 0; i < f.npal; i++)
			for (int c = 0; c < 3; c++)
				f.pal[4 * i + c] = (float)decode_value(&d, f.pal[4 * i + c]);
	out->width = f.width;
	out->height = f.height;
	out->grey = f.grey;
	out->deep = f.bits > 8;
	out->has_alpha = f.channels == 4;
	out->px = f.px;
	out->index = f.index;
	out->npal = f.index ? f.npal : 0;
	out->pal = f.index ? f.pal : NULL;
	if (!f.index)
		free(f.pal);
	return true;
}
