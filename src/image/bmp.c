/* bmp.c - Windows BMP output as POV-Ray 3.7 writes it (+FB), and input.
 *
 * Output: a 14-byte file header and a 40-byte BITMAPINFOHEADER, BI_RGB, no
 * resolution; 24 bits BGR with rows padded to 4 bytes, or with alpha 32
 * bits BGRA (straight alpha: an unofficial use of the fourth byte, which
 * POV-Ray makes with +UA); the bottom row first; values sRGB-encoded as for
 * PNG.  Input: 24 and 32-bit BI_RGB, 32-bit BI_BITFIELDS with the usual
 * masks, info headers of 40, 108 and 124 bytes, bottom-up or top-down; a
 * 32-bit BI_RGB file whose fourth bytes are all 0 counts as opaque. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "image/img_io.h"

bool img_bmp_write(FILE *fp, const char *path, const struct image *im,
		   const struct img_write_opts *o, char *err, size_t errlen)
{
	int w = im->width, h = im->height, ch = o->alpha ? 4 : 3;
	uint64_t stride = ((uint64_t)w * (uint64_t)ch * 8 + 31) / 32 * 4;
	uint64_t count = stride * (uint64_t)h;
	if (count > UINT32_MAX - 54) {
		snprintf(err, errlen, "cannot write '%s': too large for a BMP file", path);
		return false;
	}
	unsigned char head[54] = {'B', 'M'};
	img_put32le(head + 2, (uint32_t)(54 + count));
	img_put32le(head + 10, 54);
	img_put32le(head + 14, 40);
	img_put32le(head + 18, (uint32_t)w);
	img_put32le(head + 22, (uint32_t)h);
	img_put16le(head + 26, 1);
	img_put16le(head + 28, (unsigned)ch * 8);
	img_put32le(head + 34, (uint32_t)count); /* BI_RGB (0) at 30, resolution 0 */
	unsigned char *row = calloc(1, (size_t)stride);
	if (!row) {
		snprintf(err, errlen, "cannot write '%s': out of memory", path);
		return false;
	}
	bool ok = img_put(fp, head, sizeof head, path, err, errlen);
	for (int y = h - 1; y >= 0 && ok; y--) {
		img_bgr_row(im, o, y, ch, row);
		ok = img_put(fp, row, (size_t)stride, path, err, errlen);
	}
	free(row);
	return ok;
}

/* ---- input ----------------------------------------------------------------- */

static uint32_t get32(const unsigned char *p)
{
	return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

/* The byte of a 32-bit pixel a mask selects (0..3), -1 for another mask. */
static int mask_byte(uint32_t m)
{
	for (int i = 0; i < 4; i++)
		if (m == (uint32_t)0xff << (8 * i))
			return i;
	return -1;
}

bool img_bmp_read(const unsigned char *p, size_t n, const char *path, struct img_file *out,
		  char *err, size_t errlen)
{
	if (n < 54)
		return img_read_fail(out, path, err, errlen, "truncated BMP file");
	uint32_t data = get32(p + 10), hsize = get32(p + 14);
	if (hsize != 40 && hsize != 108 && hsize != 124)
		return img_read_fail(out, path, err, errlen, "BMP header kind not supported");
	int32_t w = (int32_t)get32(p + 18), hh = (int32_t)get32(p + 22);
	unsigned bpp = (unsigned)p[28] | (unsigned)p[29] << 8;
	uint32_t comp = get32(p + 30);
	int ib[4] = {2, 1, 0, 3}; /* bytes of r g b a */
	bool has_alpha = bpp == 32;
	if (comp == 3 && bpp == 32) { /* BI_BITFIELDS: the masks after the 40 bytes */
		if (n < 14 + 40 + 12 + (hsize > 40 ? 4 : 0))
			return img_read_fail(out, path, err, errlen, "truncated BMP file");
		for (int c = 0; c < 3; c++)
			ib[c] = mask_byte(get32(p + 54 + 4 * c));
		ib[3] = hsize > 40 && get32(p + 66) ? mask_byte(get32(p + 66)) : -2;
		has_alpha = ib[3] != -2;
		if (ib[0] < 0 || ib[1] < 0 || ib[2] < 0 || ib[3] == -1)
			return img_read_fail(out, path, err, errlen, "BMP colour masks not supported");
	} else if (comp != 0 || (bpp != 24 && bpp != 32)) {
		return img_read_fail(out, path, err, errlen,
				     "BMP kind not supported (24 or 32 bits, uncompressed)");
	}
	bool top_first = hh < 0;
	long h = top_first ? -(long)hh : (long)hh;
	size_t sz = bpp / 8, stride = w > 0 ? ((size_t)w * sz + 3) / 4 * 4 : 1;
	if (w > 0 && w <= 65536 && h > 0 && h <= 65536 && (data > n || (n - data) / stride < (size_t)h))
		return img_read_fail(out, path, err, errlen, "truncated BMP file");
	if (!img_file_alloc(out, (long)w, h, path, err, errlen))
		return false;
	if (has_alpha && comp == 0) { /* alpha bytes all 0: an unused fourth byte */
		has_alpha = false;
		for (long y = 0; y < h && !has_alpha; y++)
			for (size_t x = 0; x < (size_t)w && !has_alpha; x++)
				has_alpha = p[data + (size_t)y * stride + x * 4 + 3] != 0;
	}
	out->channels = has_alpha ? 4 : 3;
	out->bits = 8;
	out->linear = false;
	for (long y = 0; y < h; y++) {
		const unsigned char *row = p + data + (size_t)y * stride;
		long oy = top_first ? y : h - 1 - y;
		for (size_t x = 0; x < (size_t)w; x++) {
			float *px = out->px + ((size_t)oy * (size_t)w + x) * 4;
			for (int c = 0; c < (has_alpha ? 4 : 3); c++)
				px[c] = (float)(row[x * sz + (size_t)ib[c]] / 255.0);
			if (!has_alpha)
				px[3] = 1.0f;
		}
	}
	return true;
}
