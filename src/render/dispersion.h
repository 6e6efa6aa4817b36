/* dispersion.h - interior { dispersion, dispersion_samples } as POV-Ray 3.7
 * computes it (its trace.cpp and colour/spectral.h).
 *
 * A refracted ray that crosses a surface where the dispersions of the two
 * sides differ (their ratio d != 1) and that is not yet monochromatic is
 * split into N = dispersion_samples rays, one per spectral band: band i of
 * N covers [380 + 350 i/N, 380 + 350 (i+1)/N] nm, its centre wl refracts
 * with the ratio of IORs eta * d^-((wl - 555) / 350) (violet bends most
 * when d > 1), and the colour each brings back is weighted by the band's
 * hue; the weighted colours are summed and divided by N (filter and
 * transmit of the result are 0).  Every ray traced after that (inside the
 * glass and beyond) keeps its band and refracts at the band's IOR alone.
 * The band rays are refracted rays of the next trace level with the
 * weight of the one they replace: dispersion_samples costs rays, never
 * levels.  N is the samples of the interior crossed into, or, leaving one
 * object into another, the larger of the two. */
#ifndef STRAHL_RENDER_DISPERSION_H
#define STRAHL_RENDER_DISPERSION_H

/* the hue integral table (spectral_table.c): 375 nm to 740 nm, step 5 */
#define DISP_HUE_N 74
extern const float disp_hue_integral[DISP_HUE_N][3];

/* POV-Ray's default dispersion_samples */
#define DISP_SAMPLES_DEFAULT 7

/* One spectral band: its centre and width in nm, in single precision as
 * POV-Ray keeps them. */
struct disp_band {
	float wl, bw;
};

/* band i of n (0 <= i < n) */
struct disp_band disp_band(int i, int n);

/* the ratio of IORs eta for the band, where the dispersions' ratio is d */
double disp_band_ior(struct disp_band b, double eta, double d);

/* the band's hue (linear rgb): the hue integral across the band over its
 * width, in units of the whole spectrum */
void disp_band_hue(struct disp_band b, double hue[3]);

#endif
