/* ppm.c - Netpbm PPM output as POV-Ray 3.7 writes it (+FP): binary P6,
 * sRGB-encoded like PNG, maxval 2^bits - 1 for 5 to 16 bits (two bytes a
 * sample, most significant first, above 8 bits), no alpha; a "# Software"
 * comment (POV-Ray's "# Render Date" is left out, so the same picture gives
 * the same file).  Grey output (Grayscale_Output) is a PGM (P5) of
 * 0.297 r + 0.589 g + 0.114 b, not gamma-encoded, as POV-Ray writes it;
 * at 8 bits or fewer one byte a sample (POV-Ray writes two there, against
 * its maxval: an invalid file).
 * Input: P6, P3 (plain) and the grey P5, P2, any maxval. */
#include <stdlib.h>
#include <string.h>

#include "image/img_io.h"

bool img_ppm_write(FILE *fp, const char *path, const struct image *im,
		   const struct img_write_opts *o, char *err, size_t errlen)
{
	int w = im->width, h = im->height;
	unsigned max = (1u << o->bits) - 1u;
	int ch = o->gray ? 1 : 3;
	size_t bytes = o->bits > 8 ? 2 : 1, stride = (size_t)w * (size_t)ch * bytes;
	char head[96];
	int hn = snprintf(head, sizeof head, "P%c\n# Software: strahl\n%d %d\n%u\n", o->gray ? '5' : '6', w, h, max);
	unsigned char *row = malloc(stride);
	if (!row) {
		snprintf(err, errlen, "cannot write '%s': out of memory", path);
		return false;
	}
	bool ok = img_put(fp, head, (size_t)hn, path, err, errlen);
	for (int y = 0; y < h && ok; y++) {
		unsigned char *b = row;
		for (int x = 0; x < w; x++) {
			unsigned q[4];
			const float *p = im->px + ((size_t)y * (size_t)w + (size_t)x) * 4;
			if (o->gray) /* the working value, unencoded */
				q[0] = img_quantise(p[0] * 0.297f + p[1] * 0.589f + p[2] * 0.114f, max);
			else
				img_pixel_codes(o, p, max, q);
			for (int c = 0; c < ch; c++) {
				if (bytes == 2)
					*b++ = (unsigned char)(q[c] >> 8);
				*b++ = (unsigned char)(q[c] & 0xff);
			}
		}
		ok = img_put(fp, row, stride, path, err, errlen);
	}
	free(row);
	return ok;
}

/* ---- input ----------------------------------------------------------------- */

struct cursor {
	const unsigned char *p;
	size_t n, at;
};

static bool is_space(int c)
{
	return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

/* The next decimal number of the header or of a plain file, skipping blanks
 * and comments; false at the end or on anything else. */
static bool number(struct cursor *c, unsigned long *v)
{
	while (c->at < c->n) {
		if (c->p[c->at] == '#') {
			while (c->at < c->n && c->p[c->at] != '\n')
				c->at++;
		} else if (is_space(c->p[c->at])) {
			c->at++;
		} else {
			break;
		}
	}
	if (c->at >= c->n || c->p[c->at] < '0' || c->p[c->at] > '9')
		return false;
	unsigned long x = 0;
	while (c->at < c->n && c->p[c->at] >= '0' && c->p[c->at] <= '9') {
		if (x > 1000000000ul)
			return false;
		x = x * 10 + (unsigned long)(c->p[c->at++] - '0');
	}
	*v = x;
	return true;
}

static int bits_of(unsigned long max)
{
	int b = 0;
	while (max >> b)
		b++;
	return b;
}

bool img_ppm_read(const unsigned char *p, size_t n, const char *path, struct img_file *out,
		  char *err, size_t errlen)
{
	char kind = (char)p[1];
	if (kind == '1' || kind == '4')
		return img_read_fail(out, path, err, errlen, "PBM bitmaps are not supported");
	struct cursor c = {p, n, 2};
	unsigned long w, h, max;
	if (!number(&c, &w) || !number(&c, &h) || !number(&c, &max))
		return img_read_fail(out, path, err, errlen, "bad PPM header");
	if (max < 1 || max > 65535)
		return img_read_fail(out, path, err, errlen, "PPM maxval out of range (1 to 65535)");
	bool plain = kind == '2' || kind == '3', grey = kind == '2' || kind == '5';
	size_t npx = (size_t)w * (size_t)h, spp = grey ? 1 : 3, bytes = max > 255 ? 2 : 1;
	if (w > 65536 || h > 65536)
		npx = 0; /* img_file_alloc says why */
	if (!plain) {
		if (c.at >= n || !is_space(p[c.at]))
			return img_read_fail(out, path, err, errlen, "bad PPM header");
		c.at++; /* the single blank after maxval */
	}
	/* binary: every sample's bytes; plain: a digit and a blank at least */
	if ((n - c.at) / (plain ? 2 : bytes) < npx * spp)
		return img_read_fail(out, path, err, errlen, "truncated PPM file");
	if (!img_file_alloc(out, (long)w, (long)h, path, err, errlen))
		return false;
	out->channels = 3;
	out->grey = grey;
	out->bits = bits_of(max);
	out->linear = false;
	for (size_t i = 0; i < npx; i++) {
		float v[3];
		for (size_t s = 0; s < spp; s++) {
			unsigned long x;
			if (plain) {
				if (!number(&c, &x))
					return img_read_fail(out, path, err, errlen,
							     "truncated or bad plain PPM data");
			} else if (bytes == 2) {
				x = (unsigned long)p[c.at] << 8 | p[c.at + 1];
				c.at += 2;
			} else {
				x = p[c.at++];
			}
			if (x > max)
				return img_read_fail(out, path, err, errlen, "PPM value above maxval");
			v[s] = (float)((double)x / (double)max);
		}
		for (int k = 0; k < 3; k++)
			out->px[i * 4 + (size_t)k] = v[grey ? 0 : k];
		out->px[i * 4 + 3] = 1.0f;
	}
	return true;
}
