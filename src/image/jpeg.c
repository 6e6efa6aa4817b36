/* jpeg.c - JPEG output as POV-Ray 3.7 writes it (+FJ), through libjpeg
 * (libjpeg-turbo), and JPEG input.
 *
 * Output: 8-bit RGB, sRGB-encoded as for PNG, no alpha; libjpeg's defaults
 * (JFIF, YCbCr) at quality jpeg_quality (0 or 1: 85, POV-Ray's default) without
 * chroma subsampling, and a comment marker "Software: strahl" (POV-Ray's
 * comment also carries the render date; left out, so the same picture gives
 * the same file).  The file is made in memory and written in one piece.
 * Input: anything libjpeg turns into RGB (grey is widened), 8 bits. */
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <jpeglib.h>
#include <jerror.h>

#include "image/img_io.h"

/* libjpeg's error handler: the message kept, out of memory noted. */
struct jpeg_fail {
	struct jpeg_error_mgr pub;
	jmp_buf jb;
	bool oom;
	char msg[JMSG_LENGTH_MAX];
};

static void on_jpeg_error(j_common_ptr ci)
{
	struct jpeg_fail *f = (struct jpeg_fail *)ci->err;
	if (ci->err->msg_code == JERR_OUT_OF_MEMORY)
		f->oom = true;
	(*ci->err->format_message)(ci, f->msg);
	longjmp(f->jb, 1);
}

static void on_jpeg_message(j_common_ptr ci)
{
	(void)ci; /* warnings are counted (num_warnings), not printed */
}

static void handlers(struct jpeg_fail *f)
{
	jpeg_std_error(&f->pub);
	f->pub.error_exit = on_jpeg_error;
	f->pub.output_message = on_jpeg_message;
}

static void reason(const struct jpeg_fail *f, char *buf, size_t len)
{
	if (f->oom)
		snprintf(buf, len, "out of memory");
	else
		snprintf(buf, len, "libjpeg: %s", f->msg[0] ? f->msg : "unknown error");
}

/* Everything a longjmp must find again lives here, not in locals. */
struct jpeg_w {
	struct jpeg_compress_struct ci;
	struct jpeg_fail fail;
	unsigned char *buf;
	unsigned long size;
	JSAMPLE *row;
	bool created;
};

static bool jpeg_encode(struct jpeg_w *s, const struct image *im, const struct img_write_opts *o)
{
	if (setjmp(s->fail.jb)) {
		if (s->created)
			jpeg_destroy_compress(&s->ci);
		return false;
	}
	s->ci.err = &s->fail.pub;
	jpeg_create_compress(&s->ci);
	s->created = true;
	jpeg_mem_dest(&s->ci, &s->buf, &s->size);
	s->ci.image_width = (JDIMENSION)im->width;
	s->ci.image_height = (JDIMENSION)im->height;
	s->ci.in_color_space = JCS_RGB;
	s->ci.input_components = 3;
	jpeg_set_defaults(&s->ci);
	jpeg_set_colorspace(&s->ci, JCS_YCbCr);
	/* 0 and 1 (POV-Ray: "compression on") mean its default, 85 */
	jpeg_set_quality(&s->ci, o->jpeg_quality > 1 ? o->jpeg_quality : 85, TRUE);
	s->ci.comp_info[0].h_samp_factor = 1; /* no chroma subsampling */
	s->ci.comp_info[0].v_samp_factor = 1;
	jpeg_start_compress(&s->ci, TRUE);
	static const char comment[] = "Software: strahl\n";
	jpeg_write_marker(&s->ci, JPEG_COM, (const JOCTET *)comment, sizeof comment - 1);
	for (int y = 0; y < im->height; y++) {
		JSAMPLE *b = s->row;
		for (int x = 0; x < im->width; x++) {
			unsigned q[4];
			img_pixel_codes(o, im->px + ((size_t)y * (size_t)im->width + (size_t)x) * 4, 255,
					q);
			*b++ = (JSAMPLE)q[0];
			*b++ = (JSAMPLE)q[1];
			*b++ = (JSAMPLE)q[2];
		}
		JSAMPROW rows[1] = {s->row};
		jpeg_write_scanlines(&s->ci, rows, 1);
	}
	jpeg_finish_compress(&s->ci);
	jpeg_destroy_compress(&s->ci);
	s->created = false;
	return true;
}

bool img_jpeg_write(FILE *fp, const char *path, const struct image *im,
		    const struct img_write_opts *o, char *err, size_t errlen)
{
	if (im->width > JPEG_MAX_DIMENSION || im->height > JPEG_MAX_DIMENSION) {
		snprintf(err, errlen, "cannot write '%s': %dx%d is too large for JPEG (%d at most)",
			 path, im->width, im->height, (int)JPEG_MAX_DIMENSION);
		return false;
	}
	struct jpeg_w *s = calloc(1, sizeof *s);
	if (s)
		s->row = malloc((size_t)im->width * 3);
	if (!s || !s->row) {
		free(s);
		snprintf(err, errlen, "cannot write '%s': out of memory", path);
		return false;
	}
	handlers(&s->fail);
	bool ok = jpeg_encode(s, im, o);
	if (ok) {
		ok = img_put(fp, s->buf, (size_t)s->size, path, err, errlen);
	} else {
		char why[JMSG_LENGTH_MAX + 16];
		reason(&s->fail, why, sizeof why);
		snprintf(err, errlen, "cannot write '%s': %s", path, why);
	}
	free(s->buf);
	free(s->row);
	free(s);
	return ok;
}

/* ---- input ----------------------------------------------------------------- */

struct jpeg_r {
	struct jpeg_decompress_struct ci;
	struct jpeg_fail fail;
	JSAMPLE *row;
	bool created;
};

/* NULL when read, else why not. */
static const char *jpeg_decode(struct jpeg_r *s, const unsigned char *p, size_t n,
			       const char *path, struct img_file *out, char *err, size_t errlen)
{
	if (setjmp(s->fail.jb)) {
		if (s->created)
			jpeg_destroy_decompress(&s->ci);
		return s->fail.oom ? "out of memory" : s->fail.msg[0] ? s->fail.msg : "bad JPEG file";
	}
	s->ci.err = &s->fail.pub;
	jpeg_create_decompress(&s->ci);
	s->created = true;
	jpeg_mem_src(&s->ci, p, (unsigned long)n);
	jpeg_read_header(&s->ci, TRUE);
	if (s->ci.jpeg_color_space == JCS_CMYK || s->ci.jpeg_color_space == JCS_YCCK) {
		jpeg_destroy_decompress(&s->ci);
		return "CMYK JPEG files are not supported";
	}
	out->grey = s->ci.jpeg_color_space == JCS_GRAYSCALE;
	s->ci.out_color_space = JCS_RGB;
	jpeg_start_decompress(&s->ci);
	if (!img_file_alloc(out, (long)s->ci.output_width, (long)s->ci.output_height, path, err,
			    errlen)) {
		jpeg_destroy_decompress(&s->ci);
		return ""; /* err says it */
	}
	out->channels = 3;
	out->bits = 8;
	out->linear = false;
	s->row = malloc((size_t)s->ci.output_width * 3);
	if (!s->row) {
		jpeg_destroy_decompress(&s->ci);
		return "out of memory";
	}
	while (s->ci.output_scanline < s->ci.output_height) {
		size_t y = s->ci.output_scanline;
		JSAMPROW rows[1] = {s->row};
		jpeg_read_scanlines(&s->ci, rows, 1);
		float *px = out->px + y * (size_t)out->width * 4;
		for (size_t x = 0; x < (size_t)out->width; x++)
		{
			for (int c = 0; c < 3; c++)
				px[x * 4 + (size_t)c] = (float)(s->row[x * 3 + (size_t)c] / 255.0);
			px[x * 4 + 3] = 1.0f;
		}
	}
	bool damaged = s->fail.pub.num_warnings > 0;
	jpeg_finish_decompress(&s->ci);
	jpeg_destroy_decompress(&s->ci);
	s->created = false;
	return damaged ? "truncated or damaged JPEG data" : NULL;
}

bool img_jpeg_read(const unsigned char *p, size_t n, const char *path, struct img_file *out,
		   char *err, size_t errlen)
{
	struct jpeg_r *s = calloc(1, sizeof *s);
	if (!s)
		return img_read_fail(out, path, err, errlen, "out of memory");
	handlers(&s->fail);
	const char *why = jpeg_decode(s, p, n, path, out, err, errlen);
	char buf[JMSG_LENGTH_MAX];
	snprintf(buf, sizeof buf, "%s", why ? why : ""); /* why may be in s */
	free(s->row);
	free(s);
	if (!why)
		return true;
	if (!buf[0]) { /* img_file_alloc's message is in err */
		free(out->px);
		out->px = NULL;
		return false;
	}
	return img_read_fail(out, path, err, errlen, buf);
}
