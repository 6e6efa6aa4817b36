/* metrics.c - differences between two pictures, and the heat map and
 * side-by-side pictures of strahl compare. */
#include "image/metrics.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "image/img_io.h"

/* Half a 16-bit step: float storage of k/65535 is far closer than this, so
 * "off by more than the tolerance" is not decided by rounding noise. */
#define TOL_SLACK (0.5 / 65535.0)

static double clip01(double v)
{
	if (!(v > 0.0))
		return 0.0;
	return v < 1.0 ? v : 1.0;
}

/* Stored value of channel c, in the space both files are compared in. */
static double stored(const struct img_file *f, bool to_srgb, size_t i, int c)
{
	double v = f->px[i * 4 + (size_t)c];
	if (to_srgb && c < 3)
		v = clip01(img_srgb_encode(v));
	return v;
}

/* sRGB decoding of stored integer codes, by table: PNG values are k/255
 * or k/65535, so the table for the file's depth is exact. */
struct decode_lut {
	int max;
	double *v;
};

static void lut_init(struct decode_lut *t, const struct img_file *f)
{
	t->max = f->bits == 16 ? 65535 : 255;
	t->v = f->linear ? NULL : malloc(sizeof(double) * (size_t)(t->max + 1));
	if (t->v)
		for (int k = 0; k <= t->max; k++)
			t->v[k] = img_srgb_decode((double)k / t->max);
}

static double linear(const struct img_file *f, const struct decode_lut *t, size_t i, int c)
{
	double v = f->px[i * 4 + (size_t)c];
	if (f->linear || c == 3)
		return v;
	if (t->v && v >= 0.0 && v <= 1.0) {
		double code = v * t->max;
		int k = (int)(code + 0.5);
		if (fabs(code - k) < 1e-3) /* a stored code, not a value made in memory */
			return t->v[k];
	}
	return img_srgb_decode(v);
}

/* ImageMagick 6 reports PSNR as 20 log10(1/sqrt(MSE)), "inf" when the MSE is
 * below its MagickEpsilon. */
static double psnr_of(double mse)
{
	if (fabs(mse) < 1e-12)
		return INFINITY;
	return 20.0 * log10(1.0 / sqrt(mse));
}

bool img_metrics_compute(const struct img_file *a, const struct img_file *b, double tolerance,
			 struct img_metrics *m, char *err, size_t errlen)
{
	memset(m, 0, sizeof *m);
	if (a->width != b->width || a->height != b->height) {
		snprintf(err, errlen, "images differ in size: %dx%d and %dx%d", a->width, a->height,
			 b->width, b->height);
		return false;
	}
	m->width = a->width;
	m->height = a->height;
	m->nch = (a->channels == 4 || b->channels == 4) ? 4 : 3;
	m->tolerance = tolerance;
	m->bbox[0] = m->bbox[1] = m->bbox[2] = m->bbox[3] = -1;
	/* a linear file against an encoded one: compare as a viewer would */
	bool a_srgb = a->linear && !b->linear, b_srgb = b->linear && !a->linear;
	double sq[4] = {0}, ab[4] = {0}, mx[4] = {0};
	double lsq[4] = {0}, lab[4] = {0}, lmx[4] = {0};
	double wsq[3] = {0}; /* ImageMagick's alpha-weighted colour differences */
	size_t n = (size_t)a->width * (size_t)a->height;
	struct decode_lut ta, tb;
	lut_init(&ta, a);
	lut_init(&tb, b);
	for (size_t i = 0; i < n; i++) {
		double worst = 0.0;
		double sa = a->px[4 * i + 3], da = b->px[4 * i + 3];
		for (int c = 0; c < 3; c++) {
			double d = sa * stored(a, a_srgb, i, c) - da * stored(b, b_srgb, i, c);
			wsq[c] += d * d;
		}
		for (int c = 0; c < m->nch; c++) {
			double d = fabs(stored(a, a_srgb, i, c) - stored(b, b_srgb, i, c));
			sq[c] += d * d;
			ab[c] += d;
			if (d > mx[c])
				mx[c] = d;
			if (d > worst)
				worst = d;
			double ld = fabs(linear(a, &ta, i, c) - linear(b, &tb, i, c));
			lsq[c] += ld * ld;
			lab[c] += ld;
			if (ld > lmx[c])
				lmx[c] = ld;
		}
		if (worst > tolerance + TOL_SLACK) {
			int x = (int)(i % (size_t)a->width), y = (int)(i / (size_t)a->width);
			if (m->bad == 0) {
				m->bbox[0] = m->bbox[2] = x;
				m->bbox[1] = m->bbox[3] = y;
			} else {
				if (x < m->bbox[0])
					m->bbox[0] = x;
				if (x > m->bbox[2])
					m->bbox[2] = x;
				if (y < m->bbox[1])
					m->bbox[1] = y;
				if (y > m->bbox[3])
					m->bbox[3] = y;
			}
			m->bad++;
		}
	}
	free(ta.v);
	free(tb.v);
	double area = (double)n, total = 0.0;
	for (int c = 0; c < m->nch; c++) {
		double mse = sq[c] / area;
		total += sq[c];
		m->psnr_ch[c] = psnr_of(c < 3 ? wsq[c] / area : mse);
		m->rmse[c] = sqrt(mse) * 255.0;
		m->mean_abs[c] = ab[c] / area * 255.0;
		m->max_abs[c] = mx[c] * 255.0;
		m->lin_rmse[c] = sqrt(lsq[c] / area);
		m->lin_mean_abs[c] = lab[c] / area;
		m->lin_max_abs[c] = lmx[c];
	}
	/* ImageMagick 6.9 (checked against compare -metric PSNR): the mean over
	 * R G B of (alphaA * A - alphaB * B)^2, values in 0..1; alpha itself
	 * does not enter */
	m->psnr = psnr_of((wsq[0] + wsq[1] + wsq[2]) / area / 3.0);
	m->rmse_all = sqrt(total / area / m->nch) * 255.0;
	m->bad_pct = 100.0 * (double)m->bad / area;
	return true;
}

/* ---- pictures ------------------------------------------------------------ */

void img_display_rgb(const struct img_file *f, float *out)
{
	size_t n = (size_t)f->width * (size_t)f->height;
	for (size_t i = 0; i < n; i++) {
		int x = (int)(i % (size_t)f->width), y = (int)(i / (size_t)f->width);
		double bg = (((x >> 3) + (y >> 3)) & 1) ? 0.6 : 0.4;
		double a = clip01(f->px[4 * i + 3]);
		for (int c = 0; c < 3; c++) {
			double v = f->px[4 * i + (size_t)c];
			if (f->linear) /* EXR: premultiplied linear */
				v = img_srgb_encode(clip01(v + (1.0 - a) * img_srgb_decode(bg)));
			else
				v = clip01(v) * a + (1.0 - a) * bg;
			out[3 * i + (size_t)c] = (float)clip01(v);
		}
	}
}

/* The colour scale: dark blue through cyan, green and yellow to red. */
static void ramp(double t, float rgb[3])
{
	static const float stops[5][3] = {
		{0.10f, 0.10f, 0.55f}, {0.00f, 0.60f, 1.00f}, {0.15f, 0.85f, 0.20f},
		{1.00f, 0.90f, 0.00f}, {1.00f, 0.10f, 0.10f},
	};
	t = clip01(t) * 4.0;
	int k = (int)t;
	if (k > 3)
		k = 3;
	double f = t - k;
	for (int c = 0; c < 3; c++)
		rgb[c] = (float)(stops[k][c] + (stops[k + 1][c] - stops[k][c]) * f);
}

/* Top of the scale, in 0-255 units: a round number at or above the largest
 * difference. */
static double scale_top(double maxd)
{
	static const double nice[] = {1, 2, 4, 5, 8, 10, 16, 20, 25, 32, 40, 50, 64, 80, 100, 128, 160, 200, 255};
	for (size_t i = 0; i < sizeof nice / sizeof nice[0]; i++)
		if (maxd <= nice[i] + 1e-9)
			return nice[i];
	return 255;
}

static void fill(struct image *im, int x0, int y0, int w, int h, const float rgb[3])
{
	for (int y = y0; y < y0 + h; y++)
		for (int x = x0; x < x0 + w; x++) {
			if (x < 0 || y < 0 || x >= im->width || y >= im->height)
				continue;
			float *p = im->px + ((size_t)y * (size_t)im->width + (size_t)x) * 4;
			p[0] = rgb[0];
			p[1] = rgb[1];
			p[2] = rgb[2];
			p[3] = 1.0f;
		}
}

static void fmt_num(char *buf, size_t n, double v)
{
	if (fabs(v - floor(v + 0.5)) < 1e-3)
		snprintf(buf, n, "%.0f", v);
	else
		snprintf(buf, n, "%.1f", v);
}

static double max_diff(const struct img_metrics *m)
{
	double d = 0;
	for (int c = 0; c < m->nch; c++)
		if (m->max_abs[c] > d)
			d = m->max_abs[c];
	return d;
}

struct image *img_heatmap(const struct img_file *a, const struct img_file *b,
			  const struct img_metrics *m)
{
	int w = a->width, h = a->height;
	int s = w >= 640 ? 2 : 1; /* text scale */
	int legend_h = 34 * s;
	char caption[128], mx[24], tl[24];
	double tol255 = m->tolerance * 255.0;
	fmt_num(mx, sizeof mx, max_diff(m));
	fmt_num(tl, sizeof tl, tol255);
	snprintf(caption, sizeof caption, "|A-B| 0-255  MAX %s  TOL %s  BAD %.2f%%", mx, tl, m->bad_pct);
	int cw = img_text_width(caption, s) + 12 * s;
	if (cw < 240 * s)
		cw = 240 * s;
	if (cw < w)
		cw = w;
	struct image *im = img_new(cw, h + legend_h);
	if (!im)
		return NULL;
	size_t n = (size_t)w * (size_t)h;
	float *disp = malloc(sizeof(float) * 3 * n);
	if (!disp) {
		img_free(im);
		return NULL;
	}
	img_display_rgb(a, disp);
	static const float bg[3] = {0.08f, 0.08f, 0.08f};
	fill(im, 0, 0, im->width, im->height, bg);
	double top = scale_top(max_diff(m));
	bool a_srgb = a->linear && !b->linear, b_srgb = b->linear && !a->linear;
	for (size_t i = 0; i < n; i++) {
		double d = 0;
		for (int c = 0; c < m->nch; c++) {
			double dc = fabs(stored(a, a_srgb, i, c) - stored(b, b_srgb, i, c));
			if (dc > d)
				d = dc;
		}
		float *p = im->px + ((i / (size_t)w) * (size_t)cw + i % (size_t)w) * 4;
		if (d * 255.0 < 1e-6) {
			/* identical: A's brightness, faint, for orientation */
			float l = 0.25f * (0.3f * disp[3 * i] + 0.59f * disp[3 * i + 1] + 0.11f * disp[3 * i + 2]);
			p[0] = p[1] = p[2] = l;
		} else {
			float rgb[3];
			ramp(d * 255.0 / top, rgb);
			memcpy(p, rgb, sizeof rgb);
		}
		p[3] = 1.0f;
	}
	free(disp);

	/* legend: colour bar, ticks with labels, and a caption */
	static const float white[3] = {0.92f, 0.92f, 0.92f};
	static const float grey[3] = {0.55f, 0.55f, 0.55f};
	int bx = 6 * s, bw = cw - 12 * s, by = h + 3 * s, bh = 6 * s;
	for (int x = 0; x < bw; x++) {
		float rgb[3];
		ramp((double)x / (double)(bw - 1), rgb);
		fill(im, bx + x, by, 1, bh, rgb);
	}
	char buf[96];
	int ty = by + bh + 1 * s;
	for (int k = 0; k <= 4; k++) {
		int x = bx + (int)((double)k / 4.0 * (bw - 1) + 0.5);
		fill(im, x, ty, s, 2 * s, white);
		fmt_num(buf, sizeof buf, top * k / 4.0);
		int tw = img_text_width(buf, s);
		int lx = x - tw / 2;
		if (lx < 0)
			lx = 0;
		if (lx + tw > cw)
			lx = cw - tw;
		img_draw_text(im, lx, ty + 3 * s, s, buf, white);
	}
	/* the tolerance on the scale */
	if (tol255 > 0 && tol255 < top) {
		int x = bx + (int)(tol255 / top * (bw - 1) + 0.5);
		fill(im, x, by - 2 * s, s, bh + 2 * s, white);
	}
	img_draw_text(im, bx, ty + 12 * s, s, caption, grey);
	return im;
}

struct image *img_side_by_side(const struct img_file *a, const struct img_file *b,
			       const struct img_metrics *m)
{
	struct image *heat = img_heatmap(a, b, m);
	if (!heat)
		return NULL;
	int w = a->width, h = a->height, gap = 4;
	int s = heat->width >= 480 && w >= 640 ? 2 : 1;
	int cap = 11 * s;
	int cw = 2 * (w + gap) + heat->width;
	int chh = cap + (h > heat->height ? h : heat->height);
	struct image *im = img_new(cw, chh);
	float *disp = malloc(sizeof(float) * 3 * (size_t)w * (size_t)h);
	if (!im || !disp) {
		img_free(im);
		img_free(heat);
		free(disp);
		return NULL;
	}
	static const float bg[3] = {0.08f, 0.08f, 0.08f};
	static const float white[3] = {0.92f, 0.92f, 0.92f};
	fill(im, 0, 0, cw, chh, bg);
	const struct img_file *src[2] = {a, b};
	for (int k = 0; k < 2; k++) {
		img_display_rgb(src[k], disp);
		int x0 = k * (w + gap);
		for (int y = 0; y < h; y++)
			for (int x = 0; x < w; x++) {
				float *p = im->px + ((size_t)(y + cap) * (size_t)cw + (size_t)(x0 + x)) * 4;
				const float *q = disp + 3 * ((size_t)y * (size_t)w + (size_t)x);
				p[0] = q[0];
				p[1] = q[1];
				p[2] = q[2];
				p[3] = 1.0f;
			}
		img_draw_text(im, x0 + 1, 2 * s, s, k ? "B" : "A", white);
	}
	int hx = 2 * (w + gap);
	for (int y = 0; y < heat->height; y++)
		memcpy(im->px + ((size_t)(y + cap) * (size_t)cw + (size_t)hx) * 4,
		       heat->px + (size_t)y * (size_t)heat->width * 4, sizeof(float) * 4 * (size_t)heat->width);
	img_draw_text(im, hx + 1, 2 * s, s, "DIFF", white);
	img_free(heat);
	free(disp);
	return im;
}
