/* img_io.h - what the image module's files share: the encoders behind
 * img_write and the readers behind img_read. */
#ifndef STRAHL_IMAGE_IMG_IO_H
#define STRAHL_IMAGE_IMG_IO_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "strahl/image.h"

/* The exact piecewise sRGB curve and its inverse (no clipping). */
double img_srgb_encode(double x);
double img_srgb_decode(double v);

/* File values of one pixel for PNG: rgb encoded, alpha straight when
 * o->alpha (POVRAY_FACTS 7.3), all clipped to [0,1]. */
void img_png_pixel(const struct img_write_opts *o, const float *px, double out[4]);
/* Quantise a [0,1] file value: floor(clip(v)*max + 0.5). */
unsigned img_quantise(double v, unsigned max);
/* img_png_pixel quantised to 0..max: the codes every integer format
 * (PNG, TGA, PPM, BMP, JPEG) stores; q[3] is max without o->alpha. */
/* The grey file value of one pixel and its straight alpha (1 without +UA):
 * 0.297 r + 0.589 g + 0.114 b of the working values, encoded, as POV-Ray */
void img_gray_pixel(const struct img_write_opts *o, const float *px, double out[2]);
void img_pixel_codes(const struct img_write_opts *o, const float *px, unsigned max, unsigned q[4]);
/* img_pixel_codes by table for 8-bit codes of an opaque picture (o->alpha
 * false) of npixels or more (8192): the least float input of each code,
 * found by bisection on img_pixel_codes's own arithmetic (which is
 * monotone in the input), then a binary search per channel instead of the
 * sRGB curve's pow: the same codes, bit for bit.  Elsewhere the direct
 * computation.  The table lives in the struct (no allocation). */
struct img_codes {
	const struct img_write_opts *o;
	unsigned max;
	bool table;
	float least[256]; /* least[k]: the least input of code k (k >= 1) */
};
void img_codes_init(struct img_codes *c, const struct img_write_opts *o, unsigned max, size_t npixels);
void img_codes_pixel(const struct img_codes *c, const float *px, unsigned q[4]);
/* A working-space value as the linear formats (HDR) store it: the working
 * gamma decoded; in gamma mode None the display's sRGB decoded, as POV-Ray
 * 3.7 does (working and display gamma are the same then).  Not clipped. */
double img_linear_value(const struct img_encoding *enc, double x);

/* fwrite that says why it failed: "cannot write 'PATH': REASON". */
bool img_put(FILE *fp, const void *p, size_t n, const char *path, char *err, size_t errlen);

/* Encoders writing to an open stream; false with a message on error. */
bool img_png_write(FILE *fp, const char *path, const struct image *im,
		   const struct img_write_opts *o, char *err, size_t errlen);
bool img_exr_write(FILE *fp, const char *path, const struct image *im,
		   const struct img_write_opts *o, char *err, size_t errlen);
bool img_tga_write(FILE *fp, const char *path, const struct image *im,
		   const struct img_write_opts *o, bool rle, char *err, size_t errlen);
bool img_ppm_write(FILE *fp, const char *path, const struct image *im,
		   const struct img_write_opts *o, char *err, size_t errlen);
bool img_hdr_write(FILE *fp, const char *path, const struct image *im,
		   const struct img_write_opts *o, char *err, size_t errlen);
bool img_bmp_write(FILE *fp, const char *path, const struct image *im,
		   const struct img_write_opts *o, char *err, size_t errlen);
bool img_jpeg_write(FILE *fp, const char *path, const struct image *im,
		    const struct img_write_opts *o, char *err, size_t errlen);

bool img_png_read(FILE *fp, const char *path, struct img_file *out, char *err, size_t errlen);
bool img_exr_read(const char *path, struct img_file *out, char *err, size_t errlen);
/* Readers of a whole file in memory (p, n). */
bool img_tga_read(const unsigned char *p, size_t n, const char *path, struct img_file *out,
		  char *err, size_t errlen);
bool img_ppm_read(const unsigned char *p, size_t n, const char *path, struct img_file *out,
		  char *err, size_t errlen);
bool img_hdr_read(const unsigned char *p, size_t n, const char *path, struct img_file *out,
		  char *err, size_t errlen);
bool img_bmp_read(const unsigned char *p, size_t n, const char *path, struct img_file *out,
		  char *err, size_t errlen);
bool img_jpeg_read(const unsigned char *p, size_t n, const char *path, struct img_file *out,
		   char *err, size_t errlen);
/* GIF (giflib): the first image, its palette and indices (struct
 * img_file's index, pal), the transparent colour as alpha 0. */
bool img_gif_read(const unsigned char *p, size_t n, const char *path, struct img_file *out,
		  char *err, size_t errlen);
/* true when p..n ends in the TGA 2.0 footer. */
bool img_tga_has_footer(const unsigned char *p, size_t n);

/* For the readers, from the header before anything else: false with
 * "cannot read 'PATH': WxH pixels exceed the limit of N (--max-pixels)"
 * when w*h is over img_max_pixels(), or "image size WxH (1 to 65536 a
 * side)" when a side is out of range. */
bool img_check_size(long w, long h, const char *path, char *err, size_t errlen);
/* For the readers: out's size and a zeroed pixel buffer (every reader sets
 * each pixel's alpha, 1 where the file has none), with
 * "cannot read 'PATH': ..." when img_check_size refuses the size or the
 * memory is not there. */
bool img_file_alloc(struct img_file *out, long w, long h, const char *path, char *err,
		    size_t errlen);
/* "cannot read 'PATH': WHY" in err, out's pixels released; returns false. */
bool img_read_fail(struct img_file *out, const char *path, char *err, size_t errlen,
		   const char *why);

/* true when path ends in ".exr" (any case). */
bool img_path_is_exr(const char *path);

/* Row y of im as 8-bit codes, blue green red (and alpha when ch is 4), as
 * TGA and BMP store them. */
void img_bgr_row(const struct image *im, const struct img_write_opts *o, int y, int ch, unsigned char *row);

/* little-endian fields of the TGA and BMP headers */
static inline void img_put16le(unsigned char *p, unsigned v)
{
	p[0] = (unsigned char)(v & 0xff);
	p[1] = (unsigned char)(v >> 8 & 0xff);
}

static inline void img_put32le(unsigned char *p, uint32_t v)
{
	for (int i = 0; i < 4; i++)
		p[i] = (unsigned char)(v >> (8 * i) & 0xff);
}

#endif
