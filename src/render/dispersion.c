/* dispersion.c - the spectral bands of dispersion (render/dispersion.h). */
#include "render/dispersion.h"

#include <math.h>

#include "render/trace.h"

#define DISP_VIOLET 380.0
#define DISP_BANDWIDTH 350.0                 /* to 730 nm, the red end */
#define DISP_CENTRE (DISP_VIOLET + DISP_BANDWIDTH / 2)
#define DISP_TABLE_BASE 375.0
#define DISP_TABLE_STEP 5.0

struct disp_band disp_band(int i, int n)
{
	struct disp_band b;
	double fi = (float)i, fn = (float)n;
	b.wl = (float)(DISP_VIOLET + DISP_BANDWIDTH * ((fi + 0.5) / fn));
	b.bw = (float)(DISP_BANDWIDTH / fn);
	return b;
}

double disp_band_ior(struct disp_band b, double eta, double d)
{
	return eta * pow(d, -((double)b.wl - DISP_CENTRE) / DISP_BANDWIDTH);
}

/* the hue integral at wavelength wl: linear between the table's rows,
 * clamped to its ends */
static void hue_integral(double wl, double out[3])
{
	double x = (wl - DISP_TABLE_BASE) / DISP_TABLE_STEP;
	if (!(x > 0))
		x = 0;
	if (x > DISP_HUE_N - 1)
		x = DISP_HUE_N - 1;
	int k = (int)x;
	if (k > DISP_HUE_N - 2)
		k = DISP_HUE_N - 2;
	double f = x - k;
	for (int c = 0; c < 3; c++)
		out[c] = (1 - f) * disp_hue_integral[k][c] + f * disp_hue_integral[k + 1][c];
}

void disp_band_hue(struct disp_band b, double hue[3])
{
	float half = b.bw / 2;
	double hi[3], lo[3];
	hue_integral((float)(b.wl + half), hi);
	hue_integral((float)(b.wl - half), lo);
	double k = DISP_BANDWIDTH / b.bw;
	for (int c = 0; c < 3; c++)
		hue[c] = (hi[c] - lo[c]) * k;
}

struct col5 disp_refract(struct tctx *c, const struct refr_in *r, double eta, double d, int n)
{
	double sum[3] = { 0, 0, 0 };
	for (int i = 0; i < n; i++) {
		struct disp_band b = disp_band(i, n);
		struct col5 t;
		double hue[3];
		/* a band totally reflected counts as one that passed */
		(void)trace_refract_one(c, r, disp_band_ior(b, eta, d), &b, &t);
		disp_band_hue(b, hue);
		sum[0] += t.r * hue[0];
		sum[1] += t.g * hue[1];
		sum[2] += t.b * hue[2];
	}
	struct col5 out = { sum[0] / n, sum[1] / n, sum[2] / n, 0, 0 };
	return out;
}
