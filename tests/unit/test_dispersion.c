/* test_dispersion.c - the spectral bands of dispersion (render/dispersion.h)
 * against POV-Ray 3.7's rule: band i of n centred at
 * 380 + 350 (i + 0.5) / n nm, its ior eta * d^-((wl - 555) / 350), its hue
 * the table's integral across the band over the band's width. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>

#include "render/dispersion.h"

static void bands__seven__centres_and_widths(void **state)
{
	(void)state;
	struct disp_band b0 = disp_band(0, 7), b3 = disp_band(3, 7), b6 = disp_band(6, 7);
	assert_true(fabs(b0.wl - 405.0f) < 1e-4);
	assert_true(fabs(b3.wl - 555.0f) < 1e-4);
	assert_true(fabs(b6.wl - 705.0f) < 1e-4);
	assert_true(fabs(b0.bw - 50.0f) < 1e-4);
}

static void band_ior__violet_bends_most_when_dispersion_above_1(void **state)
{
	(void)state;
	/* the middle band of an odd count refracts at the nominal ratio */
	struct disp_band mid = disp_band(2, 5);
	assert_true(fabs(disp_band_ior(mid, 1 / 1.5, 1 / 1.2) - 1 / 1.5) < 1e-12);
	/* entering glass (ratios 1/ior, 1/d): violet's ratio is the smallest,
	 * so it bends most; the ends are d^-+0.5 from the middle */
	struct disp_band v = disp_band(0, 2), r = disp_band(1, 2);
	double ev = disp_band_ior(v, 1 / 1.5, 1 / 1.2), er = disp_band_ior(r, 1 / 1.5, 1 / 1.2);
	assert_true(ev < er);
	assert_true(fabs(ev - (1 / 1.5) * pow(1 / 1.2, 0.25)) < 1e-9);
	assert_true(fabs(er - (1 / 1.5) * pow(1 / 1.2, -0.25)) < 1e-9);
}

/* The hues of any count sum, over the count, to the table's integral from
 * 380 to 730 nm: white seen through dispersion is nearly white. */
static void hues__sum_to_the_spectrum_integral(void **state)
{
	(void)state;
	static const int counts[] = { 2, 3, 7, 10, 64 };
	for (size_t k = 0; k < sizeof counts / sizeof counts[0]; k++) {
		int n = counts[k];
		double s[3] = { 0, 0, 0 };
		for (int i = 0; i < n; i++) {
			double h[3];
			disp_band_hue(disp_band(i, n), h);
			for (int c = 0; c < 3; c++) {
				assert_true(h[c] >= 0);
				s[c] += h[c] / n;
			}
		}
		/* POV-Ray's table: 0.9947 - 0.0009, 1 - 0, 1 - 0.0038 */
		assert_true(fabs(s[0] - 0.9938) < 2e-4);
		assert_true(fabs(s[1] - 1.0) < 2e-4);
		assert_true(fabs(s[2] - 0.9962) < 2e-4);
	}
	/* with 2 bands the violet half is blue, the red half red and green */
	double hv[3], hr[3];
	disp_band_hue(disp_band(0, 2), hv);
	disp_band_hue(disp_band(1, 2), hr);
	assert_true(hv[2] > hr[2] && hr[0] > hv[0] && hr[1] > hv[1]);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(bands__seven__centres_and_widths),
		cmocka_unit_test(band_ior__violet_bends_most_when_dispersion_above_1),
		cmocka_unit_test(hues__sum_to_the_spectrum_integral),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
