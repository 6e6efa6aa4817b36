/* image.h - pixel buffers, picture files in the formats POV-Ray 3.7 writes
 * (PNG, OpenEXR, TGA, PPM, Radiance HDR, BMP, JPEG), and image comparison. */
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

/* The file formats, one for each POV-Ray +F type (+FC is IMG_TGA_RLE). */
enum img_format {
	IMG_AUTO = 0, /* by the path's extension; PNG when it has none known */
	IMG_PNG,
	IMG_EXR,
	IMG_TGA,
	IMG_TGA_RLE,
	IMG_PPM,
	IMG_HDR,
	IMG_BMP,
	IMG_JPEG
};

/* The format of an extension, with or without its dot, any case: png exr
 * tga ppm hdr bmp jpg jpeg (tga is the uncompressed IMG_TGA).  false when
 * the extension is none of them. */
bool img_format_from_ext(const char *ext, enum img_format *f);
/* The extension POV-Ray gives each type's files: ".png", ".exr", ".tga"
 * (both TGA kinds), ".ppm", ".hdr", ".bmp", ".jpg"; NULL for IMG_AUTO. */
const char *img_format_ext(enum img_format f);
/* The format img_write uses for path with IMG_AUTO: by its extension, else PNG. */
enum img_format img_format_of_path(const char *path);
/* Whether a format stores an alpha channel (PNG, EXR, TGA 32-bit, BMP
 * 32-bit, as POV-Ray writes +UA); PPM, HDR and JPEG have none, and
 * img_write writes them without one whatever o->alpha says. */
bool img_format_has_alpha(enum img_format f);

/* How each format is written (as POV-Ray 3.7 writes it):
 *   PNG   5 to 16 bits (in 8- or 16-bit samples, the low bits a copy of
 *         the high ones, the depth in sBIT), sRGB-encoded (enc), straight
 *         alpha with +UA; grey (gray): 16 bits, 0.297 r + 0.589 g + 0.114 b;
 *   EXR   half or float, linear, premultiplied alpha, unclipped;
 *   TGA   8 bits BGR(A), top row first, straight alpha, sRGB-encoded,
 *         with a TGA 2.0 extension area and footer; TGA_RLE run-length coded;
 *   PPM   binary P6, bits 5..16 (maxval 2^bits-1, two bytes above 8),
 *         sRGB-encoded; grey (gray): a PGM (P5) of the same depth, not
 *         gamma-encoded;
 *   HDR   Radiance RGBE, linear, run-length coded scanlines, unclipped;
 *   BMP   24-bit BGR bottom-up (32-bit BGRA with alpha), sRGB-encoded;
 *   JPEG  8 bits, sRGB-encoded, quality jpeg_quality (0 or 1: 85), no chroma
 *         subsampling.
 * bits matters for PNG and PPM (5..16); the other formats have one
 * depth and ignore it, as POV-Ray does; gray is refused for them. */
struct img_write_opts {
	int bits;   /* PNG, PPM: 5..16; 0 means 8 */
	bool gray;  /* PNG, PPM: a grey picture (POV-Ray's Grayscale_Output; PNG 16-bit) */
	bool alpha; /* write an alpha channel (POV-Ray +UA) */
	bool exr_float; /* EXR: 32-bit float instead of half */
	struct img_encoding enc;
	enum img_format format; /* IMG_AUTO: by the path's extension */
	int jpeg_quality;       /* 2..100; 0 or 1: POV-Ray's default, 85 */
};

/* Write to a temporary file beside path and rename it into place only when
 * complete.  The format is o->format, or with IMG_AUTO follows the
 * extension (img_format_of_path).  On failure returns false with a message
 * in err; an existing file at path is untouched and no temporary file is
 * left. */
bool img_write(const char *path, const struct image *im, const struct img_write_opts *o,
	       char *err, size_t errlen);

/* Encode one linear channel value to [0,1] file space. */
double img_encode_value(const struct img_encoding *enc, double x);

/* A picture read back from a file, for comparison: values in [0,1] as stored
 * (encoded), 4 channels (alpha 1 when the file has none), and whether the
 * file was linear (EXR, HDR: values as stored, not clipped) or not.  The
 * format is found from the file's contents (TGA, which has no signature,
 * by its footer or the extension). */
struct img_file {
	int width, height;
	int channels;   /* channels present in the file: 3 or 4 */
	int bits;       /* 8, 16 (PPM: 1..16), or 16/32 for EXR half/float, 32 for HDR */
	bool linear;    /* EXR, HDR */
	float *px;      /* width*height*4 */
	/* What image_map and height_field need besides (POV-Ray 3.7's
	 * rules, src/app/imgload.c): */
	bool grey;      /* a grey file (PNG grey, PGM, grey TGA or JPEG) */
	/* a palette image (GIF, paletted PNG): one palette index a pixel, and
	 * the palette's npal entries (r g b alpha file values); px holds the
	 * colours as well */
	unsigned char *index;
	int npal;
	float *pal;
	/* PNG: 1 when the file has an sRGB chunk, 2 when (without one) it
	 * has a gAMA chunk (file_gamma: its encoding gamma), else 0 */
	int gamma_chunk;
	double file_gamma;
};

bool img_read(const char *path, struct img_file *out, char *err, size_t errlen);
/* The most pixels (width x height) img_read accepts, checked against each
 * file's header before anything is decoded or allocated; the default is
 * IMG_MAX_PIXELS_DEFAULT (the --max-pixels default). */
#define IMG_MAX_PIXELS_DEFAULT 200000000L
void img_set_max_pixels(long n);
long img_max_pixels(void);
void img_file_release(struct img_file *f);

#endif
