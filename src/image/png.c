/* png.c - PNG output with the chunks POV-Ray writes (POVRAY_FACTS 8.5), and
 * PNG input of any colour type for comparison. */
#include <errno.h>
#include <png.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "image/img_io.h"

/* I/O state shared with libpng's callbacks: the stream and the first
 * errno seen, whether an allocation failed, and libpng's own message.
 * libpng words an allocation failure in many ways ("Out of memory",
 * "Insufficient memory to store text", even "too many text chunks"), so
 * its allocations go through on_png_alloc below, which records the failure
 * itself; that record, not libpng's wording, makes the message. */
struct png_io {
	FILE *fp;
	int sys_errno;
	bool oom;
	char msg[128];
};

static png_voidp on_png_alloc(png_structp png, png_alloc_size_t n)
{
	void *p = malloc(n ? n : 1);
	if (!p) {
		struct png_io *io = png_get_mem_ptr(png);
		if (io)
			io->oom = true;
	}
	return p;
}

static void on_png_free(png_structp png, png_voidp p)
{
	(void)png;
	free(p);
}

/* The reason of a failed libpng call, for "cannot read/write 'PATH': ..." */
static void failure_reason(const struct png_io *io, const char *what, char *buf, size_t len)
{
	if (io->sys_errno && io->sys_errno != ENOMEM)
		snprintf(buf, len, "%s", strerror(io->sys_errno));
	else if (io->oom || io->sys_errno == ENOMEM) /* stdio's buffer, libpng, zlib */
		snprintf(buf, len, "out of memory");
	else
		snprintf(buf, len, "%s: %s", what, io->msg[0] ? io->msg : "unknown error");
}

static void on_png_error(png_structp png, png_const_charp msg)
{
	struct png_io *io = png_get_error_ptr(png);
	if (io && !io->msg[0])
		snprintf(io->msg, sizeof io->msg, "%s", msg);
	png_longjmp(png, 1);
}

static void on_png_warning(png_structp png, png_const_charp msg)
{
	(void)png;
	(void)msg;
}

static void on_png_write(png_structp png, png_bytep data, size_t n)
{
	struct png_io *io = png_get_io_ptr(png);
	if (fwrite(data, 1, n, io->fp) != n) {
		if (!io->sys_errno)
			io->sys_errno = errno ? errno : EIO;
		png_error(png, "write error");
	}
}

static void on_png_flush(png_structp png)
{
	(void)png; /* atomic_commit flushes */
}

static void on_png_read(png_structp png, png_bytep data, size_t n)
{
	struct png_io *io = png_get_io_ptr(png);
	if (fread(data, 1, n, io->fp) != n) {
		if (!io->sys_errno && ferror(io->fp))
			io->sys_errno = errno ? errno : EIO;
		png_error(png, "file is truncated");
	}
}

/* samples per pixel and bytes per sample */
static int png_channels(const struct img_write_opts *o)
{
	return (o->gray ? 1 : 3) + (o->alpha ? 1 : 0);
}
static int png_bytes(const struct img_write_opts *o)
{
	return o->bits > 8 ? 2 : 1;
}

/* A code of o->bits bits in its 8- or 16-bit sample: the high bits, the low
 * ones a copy of the code's top bits (POV-Ray's left-bit replication) */
static unsigned lbr(unsigned q, int bits)
{
	int box = bits > 8 ? 16 : 8;
	if (bits == box)
		return q;
	return ((q << (box - bits)) | (q >> (2 * bits - box))) & ((1u << box) - 1u);
}

static void fill_rows(const struct image *im, const struct img_write_opts *o, unsigned char *buf,
		      png_bytep *rows)
{
	int ch = png_channels(o);
	unsigned max = (1u << o->bits) - 1u;
	size_t stride = (size_t)im->width * (size_t)ch * (size_t)png_bytes(o);
	struct img_codes codes; /* the sRGB curve by table where that pays */
	img_codes_init(&codes, o, max, (size_t)im->width * (size_t)im->height);
	for (int y = 0; y < im->height; y++) {
		unsigned char *row = buf + (size_t)y * stride;
		rows[y] = row;
		for (int x = 0; x < im->width; x++) {
			const float *p = im->px + ((size_t)y * (size_t)im->width + (size_t)x) * 4;
			unsigned qc[4];
			if (o->gray) {
				double v[4];
				img_gray_pixel(o, p, v);
				for (int c = 0; c < ch; c++)
					qc[c] = img_quantise(v[c], max);
			} else {
				img_codes_pixel(&codes, p, qc);
			}
			for (int c = 0; c < ch; c++) {
				unsigned q = lbr(qc[c], o->bits);
				if (o->bits > 8) {
					*row++ = (unsigned char)(q >> 8);
					*row++ = (unsigned char)(q & 0xff);
				} else {
					*row++ = (unsigned char)q;
				}
			}
		}
	}
}

/* The libpng part of a write; rows are ready.  Kept apart from the
 * allocations so nothing live across setjmp changes. */
static bool png_encode(struct png_io *io, png_bytep *rows, const struct image *im,
		       const struct img_write_opts *o)
{
	png_structp png = png_create_write_struct_2(PNG_LIBPNG_VER_STRING, io, on_png_error,
						    on_png_warning, io, on_png_alloc, on_png_free);
	png_infop info = png ? png_create_info_struct(png) : NULL;
	if (!png || !info) {
		png_destroy_write_struct(&png, NULL);
		io->oom = true;
		return false;
	}
	if (setjmp(png_jmpbuf(png))) {
		png_destroy_write_struct(&png, &info);
		return false;
	}
	png_set_write_fn(png, io, on_png_write, on_png_flush);
	int type = o->gray ? (o->alpha ? PNG_COLOR_TYPE_GRAY_ALPHA : PNG_COLOR_TYPE_GRAY)
			   : (o->alpha ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB);
	png_set_IHDR(png, info, (png_uint_32)im->width, (png_uint_32)im->height, 8 * png_bytes(o), type,
		     PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
	png_set_gAMA_fixed(png, info, 45455);
	png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
	png_color_8 sbit;
	sbit.red = sbit.green = sbit.blue = o->gray ? 0 : (png_byte)o->bits;
	sbit.alpha = o->alpha ? (png_byte)o->bits : 0;
	sbit.gray = o->gray ? (png_byte)o->bits : 0;
	png_set_sBIT(png, info, &sbit);
	png_set_oFFs(png, info, 0, 0, PNG_OFFSET_PIXEL);
	png_text text;
	memset(&text, 0, sizeof text);
	text.compression = PNG_TEXT_COMPRESSION_NONE;
	text.key = (png_charp) "Software";
	text.text = (png_charp) "strahl";
	png_set_text(png, info, &text, 1);
	png_set_compression_level(png, 3); /* issue #16: 36% fewer instructions than the default 6 for a 9% larger file (640x480 grid, callgrind) */
	png_set_rows(png, info, rows);
	png_write_png(png, info, PNG_TRANSFORM_IDENTITY, NULL);
	png_destroy_write_struct(&png, &info);
	return true;
}

bool img_png_write(FILE *fp, const char *path, const struct image *im,
		   const struct img_write_opts *o, char *err, size_t errlen)
{
	size_t stride = (size_t)im->width * (size_t)png_channels(o) * (size_t)png_bytes(o);
	unsigned char *buf = malloc(stride * (size_t)im->height);
	png_bytep *rows = malloc(sizeof *rows * (size_t)im->height);
	struct png_io io = {fp, 0, false, {0}};
	if (!buf || !rows) {
		free(buf);
		free(rows);
		snprintf(err, errlen, "cannot write '%s': out of memory", path);
		return false;
	}
	fill_rows(im, o, buf, rows);
	bool ok = png_encode(&io, rows, im, o);
	free(buf);
	free(rows);
	if (ok)
		return true;
	char why[160];
	failure_reason(&io, "PNG encoder", why, sizeof why);
	snprintf(err, errlen, "cannot write '%s': %s", path, why);
	return false;
}

/* Everything a read needs after a longjmp lives here, not in locals. */
struct png_read_state {
	struct png_io io;
	png_structp png;
	png_infop info;
	unsigned char *buf;
	png_bytep *rows;
};

static bool read_fail(struct png_read_state *s, const char *path, char *err, size_t errlen)
{
	char why[160];
	png_destroy_read_struct(&s->png, &s->info, NULL);
	free(s->buf);
	free(s->rows);
	failure_reason(&s->io, "bad PNG", why, sizeof why);
	snprintf(err, errlen, "cannot read '%s': %s", path, why);
	return false;
}

/* The sRGB and gAMA chunks (struct img_file's gamma_chunk). */
static void png_chunks(png_structp png, png_infop info, struct img_file *out)
{
	double g = 0;
	if (png_get_valid(png, info, PNG_INFO_sRGB)) {
		out->gamma_chunk = 1;
	} else if (png_get_valid(png, info, PNG_INFO_gAMA) && png_get_gAMA(png, info, &g) && g > 0) {
		out->gamma_chunk = 2;
		out->file_gamma = g;
	}
}

/* A paletted PNG: its indices and palette (tRNS as the entries' alpha),
 * and px from them.  Runs under the caller's setjmp; false: out of memory. */
static bool png_read_palette(struct png_read_state *s, struct img_file *out, int w, int h, int depth,
			     bool has_alpha)
{
	png_structp png = s->png;
	png_infop info = s->info;
	png_colorp plte = NULL;
	int nplte = 0, ntrans = 0;
	png_bytep trans = NULL;
	png_get_PLTE(png, info, &plte, &nplte);
	if (has_alpha)
		png_get_tRNS(png, info, &trans, &ntrans, NULL);
	if (depth < 8)
		png_set_packing(png);
	png_set_interlace_handling(png);
	png_read_update_info(png, info);
	size_t n = (size_t)w * (size_t)h;
	unsigned char *idx = malloc(n ? n : 1);
	png_bytep *rows = malloc(sizeof *rows * (size_t)h);
	s->rows = rows; /* freed by read_fail after a longjmp */
	float *pal = malloc(sizeof(float) * 4 * 256);
	float *px = malloc(sizeof(float) * 4 * (n ? n : 1));
	if (!idx || !rows || !pal || !px) {
		free(idx);
		free(rows);
		free(pal);
		free(px);
		s->rows = NULL;
		return false;
	}
	for (int i = 0; i < 256; i++) {
		bool in = i < nplte;
		pal[4 * i] = in ? (float)(plte[i].red / 255.0) : 0;
		pal[4 * i + 1] = in ? (float)(plte[i].green / 255.0) : 0;
		pal[4 * i + 2] = in ? (float)(plte[i].blue / 255.0) : 0;
		pal[4 * i + 3] = trans && i < ntrans ? (float)(trans[i] / 255.0) : 1;
	}
	for (int y = 0; y < h; y++)
		rows[y] = idx + (size_t)y * (size_t)w;
	/* the buffers belong to out before libpng may longjmp */
	out->index = idx;
	out->pal = pal;
	out->px = px;
	out->npal = nplte > 0 ? nplte : 1;
	out->width = w;
	out->height = h;
	out->channels = has_alpha ? 4 : 3;
	out->bits = 8;
	png_read_image(png, rows);
	png_read_end(png, NULL);
	free(rows);
	s->rows = NULL;
	for (size_t i = 0; i < n; i++)
		memcpy(px + 4 * i, pal + 4 * idx[i], 4 * sizeof(float));
	return true;
}

bool img_png_read(FILE *fp, const char *path, struct img_file *out, char *err, size_t errlen)
{
	struct png_read_state *s = calloc(1, sizeof *s);
	if (!s) {
		snprintf(err, errlen, "cannot read '%s': out of memory", path);
		return false;
	}
	s->io.fp = fp;
	s->png = png_create_read_struct_2(PNG_LIBPNG_VER_STRING, &s->io, on_png_error, on_png_warning,
					  &s->io, on_png_alloc, on_png_free);
	if (s->png)
		s->info = png_create_info_struct(s->png);
	if (!s->png || !s->info) {
		s->io.oom = true;
		read_fail(s, path, err, errlen);
		free(s);
		return false;
	}
	if (setjmp(png_jmpbuf(s->png))) {
		img_file_release(out);
		read_fail(s, path, err, errlen);
		free(s);
		return false;
	}
	png_set_read_fn(s->png, &s->io, on_png_read);
	png_set_sig_bytes(s->png, 8);
	png_set_user_limits(s->png, 1u << 16, 1u << 16);
	png_read_info(s->png, s->info);
	png_uint_32 w = png_get_image_width(s->png, s->info);
	png_uint_32 h = png_get_image_height(s->png, s->info);
	if (!img_check_size((long)w, (long)h, path, err, errlen)) {
		png_destroy_read_struct(&s->png, &s->info, NULL);
		free(s);
		return false;
	}
	int depth = png_get_bit_depth(s->png, s->info);
	int ctype = png_get_color_type(s->png, s->info);
	bool has_alpha = (ctype & PNG_COLOR_MASK_ALPHA) || png_get_valid(s->png, s->info, PNG_INFO_tRNS);
	png_chunks(s->png, s->info, out);
	out->grey = !(ctype & PNG_COLOR_MASK_COLOR);
	if (ctype == PNG_COLOR_TYPE_PALETTE) {
		bool ok = png_read_palette(s, out, (int)w, (int)h, depth, has_alpha);
		png_destroy_read_struct(&s->png, &s->info, NULL);
		if (!ok)
			snprintf(err, errlen, "cannot read '%s': out of memory", path);
		free(s);
		return ok;
	}
	if (ctype == PNG_COLOR_TYPE_GRAY || ctype == PNG_COLOR_TYPE_GRAY_ALPHA)
		png_set_gray_to_rgb(s->png);
	if (depth < 8)
		png_set_expand_gray_1_2_4_to_8(s->png);
	if (png_get_valid(s->png, s->info, PNG_INFO_tRNS))
		png_set_tRNS_to_alpha(s->png);
	if (!(ctype & PNG_COLOR_MASK_ALPHA) && !png_get_valid(s->png, s->info, PNG_INFO_tRNS))
		png_set_add_alpha(s->png, depth == 16 ? 0xffff : 0xff, PNG_FILLER_AFTER);
	png_set_interlace_handling(s->png);
	png_read_update_info(s->png, s->info);
	size_t rowbytes = png_get_rowbytes(s->png, s->info);
	int bytes = depth == 16 ? 2 : 1;
	if (rowbytes != (size_t)w * 4 * (size_t)bytes) {
		snprintf(s->io.msg, sizeof s->io.msg, "unexpected row layout");
		png_error(s->png, s->io.msg);
	}
	s->buf = malloc(rowbytes * h);
	s->rows = malloc(sizeof *s->rows * h);
	float *px = malloc(sizeof(float) * 4 * (size_t)w * h);
	if (!s->buf || !s->rows || !px) {
		free(px);
		s->io.oom = true;
		png_error(s->png, "out of memory");
	}
	for (png_uint_32 y = 0; y < h; y++)
		s->rows[y] = s->buf + (size_t)y * rowbytes;
	/* px is owned by out from here, so a longjmp below cannot leak it */
	out->px = px;
	out->width = (int)w;
	out->height = (int)h;
	out->channels = has_alpha ? 4 : 3;
	out->bits = depth == 16 ? 16 : 8;
	out->linear = false;
	png_read_image(s->png, s->rows);
	png_read_end(s->png, NULL);
	size_t n = (size_t)w * h * 4;
	if (depth == 16) {
		for (size_t i = 0; i < n; i++) {
			unsigned v = (unsigned)s->buf[2 * i] << 8 | s->buf[2 * i + 1]; /* big-endian */
			px[i] = (float)(v / 65535.0);
		}
	} else {
		for (size_t i = 0; i < n; i++)
			px[i] = (float)(s->buf[i] / 255.0);
	}
	png_destroy_read_struct(&s->png, &s->info, NULL);
	free(s->buf);
	free(s->rows);
	free(s);
	return true;
}
