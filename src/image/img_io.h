/* img_io.h - what the image module's files share: the encoders behind
 * img_write and the readers behind img_read. */
#ifndef STRAHL_IMAGE_IMG_IO_H
#define STRAHL_IMAGE_IMG_IO_H

#include <stdbool.h>
#include <stddef.h>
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

/* Encoders writing to an open stream; false with a message on error. */
bool img_png_write(FILE *fp, const char *path, const struct image *im,
		   const struct img_write_opts *o, char *err, size_t errlen);
bool img_exr_write(FILE *fp, const char *path, const struct image *im,
		   const struct img_write_opts *o, char *err, size_t errlen);

bool img_png_read(FILE *fp, const char *path, struct img_file *out, char *err, size_t errlen);
bool img_exr_read(const char *path, struct img_file *out, char *err, size_t errlen);

/* true when path ends in ".exr" (any case). */
bool img_path_is_exr(const char *path);

#endif
