/* metrics.h - how two pictures differ (strahl compare), and pictures that
 * show it: a heat map with a legend, and A | B | diff side by side. */
#ifndef STRAHL_IMAGE_METRICS_H
#define STRAHL_IMAGE_METRICS_H

#include <stdbool.h>
#include <stddef.h>

#include "strahl/image.h"

/* Per-channel figures are indexed R G B A; nch is 4 when either file has
 * alpha.  "Stored" figures are in 0-255 units of the file values (a linear
 * file compared with a non-linear one is sRGB-encoded and clipped first);
 * "linear" figures are in 0-1 units after decoding sRGB (PNG) or as stored
 * (EXR).  PSNR follows ImageMagick 6.9's compare -metric PSNR: colour channels
 * weighted by alpha (premultiplied), alpha itself left out. */
struct img_metrics {
	int width, height;
	int nch;
	double psnr;          /* dB over all channels; INFINITY when identical */
	double psnr_ch[4];
	double rmse[4], mean_abs[4], max_abs[4];             /* stored, 0-255 */
	double lin_rmse[4], lin_mean_abs[4], lin_max_abs[4]; /* linear, 0-1 */
	double rmse_all;      /* stored, all channels, 0-255 */
	double tolerance;     /* in 0-1 file units */
	size_t bad;           /* pixels with any channel off by more than tolerance */
	double bad_pct;
	int bbox[4];          /* x0 y0 x1 y1 inclusive of the bad pixels; -1 none */
};

/* Compare two pictures of the same size; false with a message otherwise. */
bool img_metrics_compute(const struct img_file *a, const struct img_file *b, double tolerance,
			 struct img_metrics *m, char *err, size_t errlen);

/* Values as a viewer shows them: sRGB-encoded, clipped, alpha composited
 * over a grey checkerboard.  out has 3 floats per pixel. */
void img_display_rgb(const struct img_file *f, float *out);

/* A heat map of |A - B| (the largest channel difference, in stored units)
 * with a colour scale and labelled legend strip below it.  NULL when out of
 * memory.  The result holds display values: write it with linear encoding. */
struct image *img_heatmap(const struct img_file *a, const struct img_file *b,
			  const struct img_metrics *m);
/* A | B | heat map, with captions. */
struct image *img_side_by_side(const struct img_file *a, const struct img_file *b,
			       const struct img_metrics *m);

/* Draw text with the built-in 5x7 font (upper case, digits, . / - : % + =
 * ( ) and space; lower case is drawn as upper case) at scale s. */
void img_draw_text(struct image *im, int x, int y, int s, const char *text, const float rgb[3]);
int img_text_width(const char *text, int s);

#endif
