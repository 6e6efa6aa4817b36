/* hdr.c - Radiance RGBE output as POV-Ray 3.7 writes it (+FH), and input.
 *
 * Output: the header "#?RADIANCE", SOFTWARE, FORMAT=32-bit_rle_rgbe, a blank
 * line and "-Y height +X width" (POV-Ray's CREATION_TIME and COMMENT lines
 * are left out, so the same picture gives the same file); values linear
 * (img_linear_value), not clipped, no alpha; each pixel's shared exponent
 * from its largest component, mantissas truncated, as POV-Ray does in single
 * precision.  Rows 8 to 32767 pixels wide are run-length coded one component
 * after the other, with POV-Ray's (Radiance's) choice of runs: a run is 4 or
 * more equal bytes (127 at most), 2 or 3 equal bytes just before a run are a
 * short run, anything else goes in literal packets of up to 128.  Other
 * widths are written flat.
 * Input: new and old (flat, and 1-1-1 repeat) scanlines, "-Y h +X w" only. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "image/img_io.h"

enum { MINLEN = 8, MAXLEN = 0x7fff, MINRUN = 4 };

static void rgbe_of(const struct img_encoding *enc, const float *px, unsigned char q[4])
{
	float r = (float)img_linear_value(enc, px[0]);
	float g = (float)img_linear_value(enc, px[1]);
	float b = (float)img_linear_value(enc, px[2]);
	float d = r > g ? r : g;
	if (b > d)
		d = b;
	if (!(d > 1.0e-32f)) { /* also NaN */
		q[0] = q[1] = q[2] = q[3] = 0;
		return;
	}
	int e;
	float m = frexpf(d, &e);
	float scale = (float)((double)m * 256.0 / (double)d);
	float v[3] = {r * scale, g * scale, b * scale};
	for (int c = 0; c < 3; c++)
		q[c] = (unsigned char)(v[c] > 0.0f ? (v[c] < 255.0f ? v[c] : 255.0f) : 0.0f);
	int x = e + 128;
	q[3] = (unsigned char)(x < 0 ? 0 : x > 255 ? 255 : x);
}

/* One component (i) of a row of RGBE pixels, run-length coded into out;
 * returns the bytes used (at most w + w/128 + 2). */
static size_t rle_component(const unsigned char (*s)[4], int w, int i, unsigned char *out)
{
	size_t o = 0;
	int col = 0, cnt = 1;
	while (col < w) {
		int beg;
		for (beg = col; beg < w; beg += cnt) { /* the next run of MINRUN or more */
			cnt = 1;
			while (cnt < 127 && beg + cnt < w && s[beg + cnt][i] == s[beg][i])
				cnt++;
			if (cnt >= MINRUN)
				break;
		}
		if (beg - col > 1 && beg - col < MINRUN) { /* 2 or 3 equal bytes: a short run */
			int k = col + 1;
			while (k < beg && s[k][i] == s[col][i])
				k++;
			if (k == beg) {
				out[o++] = (unsigned char)(128 + beg - col);
				out[o++] = s[col][i];
				col = beg;
			}
		}
		while (col < beg) { /* literal bytes */
			int n = beg - col > 128 ? 128 : beg - col;
			out[o++] = (unsigned char)n;
			for (int k = 0; k < n; k++)
				out[o++] = s[col++][i];
		}
		if (cnt >= MINRUN) {
			out[o++] = (unsigned char)(128 + cnt);
			out[o++] = s[beg][i];
			col = beg + cnt;
		}
	}
	return o;
}

bool img_hdr_write(FILE *fp, const char *path, const struct image *im,
		   const struct img_write_opts *o, char *err, size_t errlen)
{
	int w = im->width, h = im->height;
	char head[128];
	int hn = snprintf(head, sizeof head,
			  "#?RADIANCE\nSOFTWARE=strahl\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n", h, w);
	unsigned char (*row)[4] = malloc((size_t)w * 4);
	unsigned char *packed = malloc(4 + 4 * ((size_t)w + (size_t)w / 128 + 2));
	if (!row || !packed) {
		free(row);
		free(packed);
		snprintf(err, errlen, "cannot write '%s': out of memory", path);
		return false;
	}
	bool ok = img_put(fp, head, (size_t)hn, path, err, errlen);
	bool flat = w < MINLEN || w > MAXLEN;
	for (int y = 0; y < h && ok; y++) {
		for (int x = 0; x < w; x++)
			rgbe_of(&o->enc, im->px + ((size_t)y * (size_t)w + (size_t)x) * 4, row[x]);
		if (flat) {
			ok = img_put(fp, row, (size_t)w * 4, path, err, errlen);
			continue;
		}
		size_t n = 0;
		packed[n++] = 2;
		packed[n++] = 2;
		packed[n++] = (unsigned char)(w >> 8);
		packed[n++] = (unsigned char)(w & 0xff);
		for (int i = 0; i < 4; i++)
			n += rle_component((const unsigned char (*)[4])row, w, i, packed + n);
		ok = img_put(fp, packed, n, path, err, errlen);
	}
	free(row);
	free(packed);
	return ok;
}

/* ---- input ----------------------------------------------------------------- */

static void store(struct img_file *out, int y, const unsigned char (*s)[4])
{
	for (int x = 0; x < out->width; x++) {
		float *px = out->px + ((size_t)y * (size_t)out->width + (size_t)x) * 4;
		px[3] = 1.0f;
		if (s[x][3] == 0) {
			px[0] = px[1] = px[2] = 0.0f;
			continue;
		}
		double v = ldexp(1.0, (int)s[x][3] - (128 + 8));
		for (int c = 0; c < 3; c++)
			px[c] = (float)((s[x][c] + 0.5) * v);
	}
}

/* A scanline in the old form: flat RGBE, where 1 1 1 n repeats the pixel
 * before n times (shifted by 8 bits for each such pixel in a row). */
static bool old_line(const unsigned char *p, size_t n, size_t *at, unsigned char (*s)[4], int w)
{
	int x = 0, shift = 0;
	while (x < w) {
		if (*at + 4 > n)
			return false;
		const unsigned char *q = p + *at;
		*at += 4;
		if (q[0] == 1 && q[1] == 1 && q[2] == 1) {
			if (x == 0)
				return false;
			size_t count = (size_t)q[3] << shift;
			if (count > (size_t)(w - x))
				return false;
			for (size_t k = 0; k < count; k++, x++)
				memcpy(s[x], s[x - 1], 4);
			shift += 8;
			if (shift > 16)
				shift = 16;
		} else {
			memcpy(s[x++], q, 4);
			shift = 0;
		}
	}
	return true;
}

static bool new_line(const unsigned char *p, size_t n, size_t *at, unsigned char (*s)[4], int w)
{
	*at += 4;
	for (int i = 0; i < 4; i++) {
		int x = 0;
		while (x < w) {
			if (*at >= n)
				return false;
			unsigned c = p[(*at)++];
			if (c > 128) {
				c -= 128;
				if (*at >= n || c > (unsigned)(w - x))
					return false;
				unsigned char v = p[(*at)++];
				while (c--)
					s[x++][i] = v;
			} else {
				if (c == 0 || c > (unsigned)(w - x) || *at + c > n)
					return false;
				while (c--)
					s[x++][i] = p[(*at)++];
			}
		}
	}
	return true;
}

/* The header: lines up to a blank one, then "-Y h +X w". */
static const char *header(const unsigned char *p, size_t n, size_t *at, long *w, long *h)
{
	static const char fmt[] = "FORMAT=32-bit_rle_rgbe";
	size_t i = 0;
	for (;;) {
		size_t e = i;
		while (e < n && p[e] != '\n')
			e++;
		if (e >= n)
			return "truncated Radiance HDR header";
		if (e == i) { /* the blank line */
			i = e + 1;
			break;
		}
		if (e - i >= 7 && memcmp(p + i, fmt, 7) == 0 &&
		    !(e - i == sizeof fmt - 1 && memcmp(p + i, fmt, sizeof fmt - 1) == 0))
			return "Radiance HDR format not supported (32-bit_rle_rgbe only)";
		i = e + 1;
	}
	size_t e = i;
	while (e < n && p[e] != '\n')
		e++;
	if (e >= n || e - i > 60)
		return "bad Radiance HDR resolution line";
	char line[64];
	memcpy(line, p + i, e - i);
	line[e - i] = '\0';
	char sy[3], sx[3];
	int used = 0;
	if (sscanf(line, "%2s %ld %2s %ld%n", sy, h, sx, w, &used) != 4 || line[used] != '\0')
		return "bad Radiance HDR resolution line";
	if (strcmp(sy, "-Y") != 0 || strcmp(sx, "+X") != 0)
		return "Radiance HDR orientation not supported (\"-Y h +X w\" only)";
	*at = e + 1;
	return NULL;
}

bool img_hdr_read(const unsigned char *p, size_t n, const char *path, struct img_file *out,
		  char *err, size_t errlen)
{
	size_t at = 0;
	long w = 0, h = 0;
	const char *why = header(p, n, &at, &w, &h);
	if (why)
		return img_read_fail(out, path, err, errlen, why);
	if (w > 0 && w <= 65536 && h > 0 && h <= 65536 && (size_t)h > (n - at) / 4) /* 4 bytes a row */
		return img_read_fail(out, path, err, errlen, "truncated or bad Radiance HDR data");
	if (!img_file_alloc(out, w, h, path, err, errlen))
		return false;
	out->channels = 3;
	out->bits = 32;
	out->linear = true;
	unsigned char (*s)[4] = malloc((size_t)w * 4);
	if (!s)
		return img_read_fail(out, path, err, errlen, "out of memory");
	bool ok = true;
	for (int y = 0; y < h && ok; y++) {
		bool rle = w >= MINLEN && w <= MAXLEN && at + 4 <= n && p[at] == 2 && p[at + 1] == 2 &&
			   !(p[at + 2] & 0x80);
		if (rle && ((long)p[at + 2] << 8 | p[at + 3]) != w) {
			free(s);
			return img_read_fail(out, path, err, errlen, "bad Radiance HDR scanline length");
		}
		ok = rle ? new_line(p, n, &at, s, (int)w) : old_line(p, n, &at, s, (int)w);
		if (ok)
			store(out, y, (const unsigned char (*)[4])s);
	}
	free(s);
	if (!ok)
		return img_read_fail(out, path, err, errlen, "truncated or bad Radiance HDR data");
	return true;
}
