/* tga.c - Truevision TGA output as POV-Ray 3.7 writes it (+FT, and +FC
 * run-length coded), and TGA input for comparison.
 *
 * Output: an 18-byte header (type 2, or 10 for RLE; 24 bits BGR or 32 bits
 * BGRA with 8 alpha bits; the top row first), the pixels sRGB-encoded as
 * for PNG (straight alpha), then the TGA 2.0 extension area (software name,
 * gamma, alpha type) and footer.  The render date POV-Ray puts there is
 * left out (zero, "not given"), so the same picture gives the same file.
 * The run-length coder makes POV-Ray's packets, with one fix: after a
 * packet of 128 pixels POV-Ray 3.7 goes on comparing with the packet's last
 * pixel instead of the next one, and where that pixel equals the one after
 * the next, repeats it in place of the next (a 130-pixel row of A except one
 * B at column 128 comes back without its B).  The coder here makes the same
 * comparisons, so wherever POV-Ray's file is right the bytes are the same,
 * and only in that one case takes the next pixel instead. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "image/img_io.h"

enum {
	EXT_SIZE = 495,
	EXT_SOFTWARE = 426, /* 41 bytes */
	EXT_VERSION = 467,
	EXT_GAMMA = 478,    /* numerator, denominator: 2 x 16 bits */
	EXT_SCANLINE = 490, /* offset of the pixels */
	EXT_ALPHA = 494,    /* 0 none, 3 straight, 4 premultiplied */
	FOOTER_SIZE = 26
};

static const char footer_sig[18] = "TRUEVISION-XFILE."; /* with its NUL */

/* The gamma POV-Ray records: its approximate decoding gamma of the file's
 * transfer, 2.2 for sRGB over a linear working space, 2.2/g over a power
 * law g, 1 in gamma mode None (no correction), in units of 1/6553. */
static unsigned gamma_field(const struct img_encoding *enc)
{
	float approx = 1.0f;
	if (!enc->linear) {
		double g = enc->working_gamma;
		approx = (g > 0.0 && g != 1.0) ? 2.2f / (float)g : 2.2f;
	}
	return (unsigned)(int)(6553.0 * (double)approx) & 0xffff;
}

/* Run-length code one row of w pixels of ch bytes into out (at most
 * w*(ch+1) bytes); returns the bytes used.  POV-Ray's packet choice: a
 * repeat packet for two or more equal pixels, a raw packet otherwise, a
 * raw packet ending before the pixel that starts a repeat, 128 at most. */
static size_t rle_row(const unsigned char *px, int w, int ch, unsigned char *out)
{
	size_t o = 0, sz = (size_t)ch;
	int start = 0, cnt = 1;
	bool raw = false, flush = false, stale = false;
	const unsigned char *cur = px;
	for (;;) {
		const unsigned char *next = start + cnt < w ? px + (size_t)(start + cnt) * sz : cur;
		bool same = memcmp(cur, next, sz) == 0;
		if (stale) { /* cur is the pixel before start, as POV-Ray keeps it */
			stale = false;
			const unsigned char *here = px + (size_t)start * sz;
			if (same && memcmp(here, cur, sz) != 0) { /* where POV-Ray goes wrong */
				next = next == cur ? here : next;
				cur = here;
				same = memcmp(cur, next, sz) == 0;
			}
		}
		if (same) {
			if (!raw) {
				cnt++;
				flush = cnt >= 128 || start + cnt >= w;
			} else {
				cnt--; /* the last raw pixel begins the repeat */
				flush = true;
			}
		} else if (raw || cnt <= 1) {
			cur = next;
			raw = true;
			cnt++;
			flush = cnt >= 128 || start + cnt >= w;
		} else {
			flush = true;
		}
		if (!flush)
			continue;
		if (start + cnt > w)
			cnt = w - start;
		if (raw) {
			out[o++] = (unsigned char)(cnt - 1);
			memcpy(out + o, px + (size_t)start * sz, (size_t)cnt * sz);
			o += (size_t)cnt * sz;
		} else {
			out[o++] = (unsigned char)(0x80 | (cnt - 1));
			memcpy(out + o, cur, sz);
			o += sz;
		}
		start += cnt;
		if (start >= w)
			return o;
		/* after 128 pixels POV-Ray compares on with the packet's last one */
		stale = cnt == 128;
		cur = px + (size_t)(stale ? start - 1 : start) * sz;
		raw = flush = false;
		cnt = 1;
	}
}

bool img_tga_write(FILE *fp, const char *path, const struct image *im,
		   const struct img_write_opts *o, bool rle, char *err, size_t errlen)
{
	int w = im->width, h = im->height, ch = o->alpha ? 4 : 3;
	unsigned char head[18] = {0};
	head[2] = rle ? 10 : 2;
	img_put16le(head + 12, (unsigned)w);
	img_put16le(head + 14, (unsigned)h);
	head[16] = (unsigned char)(ch * 8);
	head[17] = o->alpha ? 0x28 : 0x20; /* top row first; 8 alpha bits */
	unsigned char *row = malloc((size_t)w * (size_t)ch);
	unsigned char *packed = rle ? malloc((size_t)w * (size_t)(ch + 1)) : NULL;
	if (!row || (rle && !packed)) {
		free(row);
		snprintf(err, errlen, "cannot write '%s': out of memory", path);
		return false;
	}
	bool ok = img_put(fp, head, sizeof head, path, err, errlen);
	uint64_t pos = sizeof head;
	for (int y = 0; y < h && ok; y++) {
		img_bgr_row(im, o, y, ch, row);
		size_t n = rle ? rle_row(row, w, ch, packed) : (size_t)w * (size_t)ch;
		ok = img_put(fp, rle ? packed : row, n, path, err, errlen);
		pos += n;
	}
	free(row);
	free(packed);
	if (!ok)
		return false;
	if (pos > UINT32_MAX) {
		snprintf(err, errlen, "cannot write '%s': too large for a TGA file", path);
		return false;
	}
	unsigned char tail[EXT_SIZE + FOOTER_SIZE] = {0};
	unsigned char *ext = tail, *foot = tail + EXT_SIZE;
	img_put16le(ext, EXT_SIZE);
	memcpy(ext + EXT_SOFTWARE, "strahl", 6);
	ext[EXT_VERSION + 2] = ' ';
	img_put16le(ext + EXT_GAMMA, gamma_field(&o->enc));
	img_put16le(ext + EXT_GAMMA + 2, 6553);
	img_put32le(ext + EXT_SCANLINE, 18);
	ext[EXT_ALPHA] = o->alpha ? 3 : 0;
	img_put32le(foot, (uint32_t)pos);
	memcpy(foot + 8, footer_sig, sizeof footer_sig);
	return img_put(fp, tail, sizeof tail, path, err, errlen);
}

/* ---- input ----------------------------------------------------------------- */

bool img_tga_has_footer(const unsigned char *p, size_t n)
{
	return n >= 18 + FOOTER_SIZE &&
	       memcmp(p + n - sizeof footer_sig, footer_sig, sizeof footer_sig) == 0;
}

static unsigned get16(const unsigned char *p)
{
	return (unsigned)p[0] | (unsigned)p[1] << 8;
}

/* Store pixel number i (in file order) of the given bytes. */
static void put_pixel(struct img_file *out, size_t i, const unsigned char *b, int bpp,
		      bool top_first, bool right_first)
{
	size_t w = (size_t)out->width, h = (size_t)out->height;
	size_t x = i % w, y = i / w;
	if (!top_first)
		y = h - 1 - y;
	if (right_first)
		x = w - 1 - x;
	float *px = out->px + (y * w + x) * 4;
	if (bpp == 8) {
		px[0] = px[1] = px[2] = (float)(b[0] / 255.0);
		px[3] = 1.0f;
		return;
	}
	px[0] = (float)(b[2] / 255.0);
	px[1] = (float)(b[1] / 255.0);
	px[2] = (float)(b[0] / 255.0);
	px[3] = out->channels == 4 ? (float)(b[3] / 255.0) : 1.0f;
}

bool img_tga_read(const unsigned char *p, size_t n, const char *path, struct img_file *out,
		  char *err, size_t errlen)
{
	if (n < 18)
		return img_read_fail(out, path, err, errlen, "truncated TGA file");
	unsigned type = p[2], bpp = p[16], desc = p[17];
	unsigned cmap_len = get16(p + 5), cmap_bits = p[7];
	if (type == 1 || type == 9)
		return img_read_fail(out, path, err, errlen, "colour-mapped TGA files are not supported");
	if (type != 2 && type != 10 && type != 3 && type != 11)
		return img_read_fail(out, path, err, errlen, "not a TGA file (unknown image type)");
	bool grey = type == 3 || type == 11, rle = type >= 9;
	if (grey ? bpp != 8 : bpp != 24 && bpp != 32)
		return img_read_fail(out, path, err, errlen,
				     "TGA pixel size not supported (8-bit grey, 24 or 32-bit colour)");
	size_t off = 18 + (size_t)p[0] + (p[1] ? (size_t)cmap_len * ((cmap_bits + 7) / 8) : 0);
	size_t npx = (size_t)get16(p + 12) * get16(p + 14), psz = bpp / 8;
	/* the least data the pixels need: all of them raw, or 128 to a packet */
	size_t least = rle ? (npx + 127) / 128 * (1 + psz) : npx * psz;
	if (off > n || n - off < least)
		return img_read_fail(out, path, err, errlen, "truncated TGA file");
	if (!img_file_alloc(out, (long)get16(p + 12), (long)get16(p + 14), path, err, errlen))
		return false;
	out->channels = bpp == 32 && (desc & 0x0f) ? 4 : 3;
	out->grey = grey;
	out->bits = 8;
	out->linear = false;
	size_t sz = bpp / 8, total = (size_t)out->width * (size_t)out->height;
	bool top = desc & 0x20, right = desc & 0x10;
	size_t i = 0;
	while (i < total) {
		size_t count = 1;
		bool repeat = false;
		if (rle) {
			if (off >= n)
				break;
			repeat = p[off] & 0x80;
			count = (size_t)(p[off] & 0x7f) + 1;
			off++;
			if (count > total - i)
				count = total - i;
		}
		if (off + (repeat ? 1 : count) * sz > n)
			break;
		for (size_t k = 0; k < count; k++, i++) {
			put_pixel(out, i, p + off, (int)bpp, top, right);
			if (!repeat)
				off += sz;
		}
		if (repeat)
			off += sz;
	}
	if (i < total)
		return img_read_fail(out, path, err, errlen, "truncated TGA file");
	return true;
}
