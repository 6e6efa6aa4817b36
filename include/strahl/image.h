/* image.h - pixel buffers, PNG/OpenEXR files, and image comparison. */
#ifndef STRAHL_IMAGE_H
#define STRAHL_IMAGE_H

#include <stdbool.h>
#include <stddef.h>

#include "util/pixels.h" /* struct image */

struct image *img_new(int width, int height); /* NULL when out of memory */
void img_free(struct image *im);

/* How working-space values become file values (POVRAY_FACTS 8.2-8.4). */
struct img_encoding {
	bool linear;          /* gamma mode None: values written as they are */
	double working_gamma; /* decode working (x^g) then sRGB-encode; 1 = plain sRGB */
};

struct img_write_opts {
	int bits;   /* PNG: 8 or 16 */
	bool alpha; /* write an alpha channel (POV-Ray +UA) */
	bool exr_float; /* EXR: 32-bit float instead of half */
	struct img_encoding enc;
};

/* Write to a temporary file beside path and rename it into place only when
 * complete.  The format follows the extension (.png, .exr).  On failure
 * returns false with a message in err; an existing file at path is untouched
 * and no temporary file is left. */
bool img_write(const char *path, const struct image *im, const struct img_write_opts *o,
	       char *err, size_t errlen);

/* Encode one linear channel value to [0,1] file space. */
double img_encode_value(const struct img_encoding *enc, double x);

/* A picture read back from a file, for comparison: values in [0,1] as stored
 * (encoded), 4 channels (alpha 1 when the file has none), and whether the
 * file was linear (EXR) or not. */
struct img_file {
	int width, height;
	int channels;   /* channels present in the file: 3 or 4 */
	int bits;       /* 8, 16, or 16/32 for EXR half/float */
	bool linear;    /* EXR */
	float *px;      /* width*height*4 */
};

bool img_read(const char *path, struct img_file *out, char *err, size_t errlen);
void img_file_release(struct img_file *f);

#endif
