/* focal.c - focal blur's fixed data and set-up (see focal.h); render.c
 * traces the rays.
 *
 * Origin of the tables: POV-Ray 3.7.0.10, source/backend/render/
 * tracepixel.cpp (the aperture grids Grid1, HexGrid2/3/4, their rings and
 * jitters).  POV-Ray is Copyright 1991-2013 Persistence of Vision
 * Raytracer Pty. Ltd. and licensed under the GNU Affero General Public
 * License version 3 (AGPL-3.0); these numbers are carried over unchanged
 * so that strahl's blurred pictures match POV-Ray's, and strahl as a whole
 * is therefore distributed under AGPL-3.0-or-later (see LICENSE). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "render/focal.h"
#include "util/arena.h"

static const double grid4[4][2] = { { -0.25, 0.25 }, { 0.25, 0.25 }, { -0.25, -0.25 }, { 0.25, -0.25 } };

static const int hex7_rounds[] = { 7, 0 };
static const double hex7[7][2] = {
	{ -0.288675, 0.000000 }, { 0.000000, 0.000000 }, { 0.288675, 0.000000 }, { -0.144338, 0.250000 },
	{ -0.144338, -0.250000 }, { 0.144338, 0.250000 }, { 0.144338, -0.250000 },
};

static const int hex19_rounds[] = { 7, 6, 6, 0 };
static const double hex19[19][2] = {
	{ -0.192450, 0.333333 }, { -0.192450, -0.333333 }, { 0.192450, 0.333333 }, { 0.192450, -0.333333 },
	{ 0.384900, 0.000000 }, { -0.384900, 0.000000 }, { 0.000000, 0.000000 },
	{ 0.000000, 0.333333 }, { 0.000000, -0.333333 }, { -0.288675, 0.166667 }, { -0.288675, -0.166667 },
	{ 0.288675, 0.166667 }, { 0.288675, -0.166667 },
	{ -0.096225, 0.166667 }, { -0.096225, -0.166667 }, { 0.096225, 0.166667 }, { 0.096225, -0.166667 },
	{ -0.192450, 0.000000 }, { 0.192450, 0.000000 },
};

static const int hex37_rounds[] = { 7, 6, 6, 4, 4, 4, 4, 2, 0 };
static const double hex37[37][2] = {
	{ 0.000000, 0.000000 }, { -0.216506, 0.375000 }, { 0.216506, -0.375000 }, { -0.216506, -0.375000 },
	{ 0.216506, 0.375000 }, { -0.433013, 0.000000 }, { 0.433013, 0.000000 },
	{ -0.144338, 0.250000 }, { 0.144338, -0.250000 }, { -0.144338, -0.250000 }, { 0.144338, 0.250000 },
	{ -0.288675, 0.000000 }, { 0.288675, 0.000000 },
	{ -0.072169, 0.125000 }, { 0.072169, -0.125000 }, { -0.072169, -0.125000 }, { 0.072169, 0.125000 },
	{ -0.144338, 0.000000 }, { 0.144338, 0.000000 },
	{ -0.360844, 0.125000 }, { -0.360844, -0.125000 }, { 0.360844, 0.125000 }, { 0.360844, -0.125000 },
	{ -0.288675, 0.250000 }, { -0.288675, -0.250000 }, { 0.288675, 0.250000 }, { 0.288675, -0.250000 },
	{ -0.072169, 0.375000 }, { -0.072169, -0.375000 }, { 0.072169, 0.375000 }, { 0.072169, -0.375000 },
	{ -0.216506, 0.125000 }, { -0.216506, -0.125000 }, { 0.216506, 0.125000 }, { 0.216506, -0.125000 },
	{ 0.000000, 0.250000 }, { 0.000000, -0.250000 },
};

/* ---- the chi-square quantile --------------------------------------------- */

/* the regularized upper incomplete gamma function Q(a, x): the series of
 * P below a + 1, the continued fraction (modified Lentz) above */
static double gamma_q(double a, double x)
{
	double lg = lgamma(a);
	if (x <= 0)
		return 1.0;
	if (x < a + 1) {
		double sum = 1.0 / a, term = sum, ap = a;
		for (int i = 0; i < 1000; i++) {
			ap += 1;
			term *= x / ap;
			sum += term;
			if (fabs(term) < fabs(sum) * 1e-16)
				break;
		}
		return 1.0 - sum * exp(-x + a * log(x) - lg);
	}
	double b = x + 1 - a, c = 1e300, d = 1 / b, h = d;
	for (int i = 1; i < 1000; i++) {
		double an = -i * (i - a), del;
		b += 2;
		d = an * d + b;
		if (fabs(d) < 1e-300)
			d = 1e-300;
		c = b + an / c;
		if (fabs(c) < 1e-300)
			c = 1e-300;
		d = 1 / d;
		del = d * c;
		h *= del;
		if (fabs(del - 1) < 1e-16)
			break;
	}
	return exp(-x + a * log(x) - lg) * h;
}

double focal_chdtri(double df, double y)
{
	/* Q(df/2, x/2) falls from 1 to 0 as x grows: bisection */
	double lo = 0, hi = df > 1 ? 2 * df : 2;
	if (!(y > 0 && y < 1) || !(df > 0))
		return 0;
	while (gamma_q(df / 2, hi / 2) > y && hi < 1e300)
		hi *= 2;
	for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; i++) {
		double mid = 0.5 * (lo + hi);
		if (gamma_q(df / 2, mid / 2) > y)
			lo = mid;
		else
			hi = mid;
	}
	return 0.5 * (lo + hi);
}

/* ---- the aperture positions ----------------------------------------------- */

/* the i-th (from 0) number of the Halton sequence of base b */
static double halton(unsigned b, size_t i)
{
	double h = 0, q = 1.0 / b;
	for (size_t k = i + 1; k > 0; k /= b, q /= b)
		h += (double)(k % b) * q;
	return h;
}

/* the points past the standard grid: Halton points on the disc of radius
 * 1/2 (bases 2 and 3), each in a cell of a coarse grid not yet used, as
 * long as enough candidates are left (POV-Ray's scheme) */
static void fill_rest(struct focal *f, int nstd)
{
	int g = 2 * (int)ceil(sqrt(f->n / M_PI)) + 1;
	char *cell = xcalloc((size_t)g * (size_t)g, 1);
	size_t remain = (size_t)f->n * 10, count = remain, k = 0;
	for (int i = 0; i < nstd; i++)
		cell[(int)((f->grid[i][1] + 0.5) * g) * g + (int)((f->grid[i][0] + 0.5) * g)]++;
	for (int i = nstd; i < f->n; i++) {
		double x, y;
		int xi, yi;
		do {
			double r = sqrt(halton(2, k % count) * 0.25), th = halton(3, k % count) * 2 * M_PI;
			k++;
			x = r * cos(th);
			y = r * sin(th);
			xi = (int)((x + 0.5) * g);
			yi = (int)((y + 0.5) * g);
			if (xi > g - 1)
				xi = g - 1;
			if (yi > g - 1)
				yi = g - 1;
			remain--;
		} while ((cell[yi * g + xi] || x * x + y * y > 0.25) && remain > (size_t)(f->n - i));
		f->grid[i][0] = x;
		f->grid[i][1] = y;
		cell[yi * g + xi]++;
	}
	free(cell);
}

static void make_grid(struct focal *f)
{
	const double (*std)[2] = grid4;
	int nstd = 4;
	f->rounds = NULL;
	if (f->n >= 37) {
		std = hex37, nstd = 37, f->rounds = hex37_rounds;
	} else if (f->n >= 19) {
		std = hex19, nstd = 19, f->rounds = hex19_rounds;
	} else if (f->n >= 7) {
		std = hex7, nstd = 7, f->rounds = hex7_rounds;
	}
	switch (f->n) {
	case 7: f->max_jitter = 0.144338; break;
	case 19: f->max_jitter = 0.096225; break;
	case 37: f->max_jitter = 0.0721688; break;
	default: f->max_jitter = 0.5 / sqrt((double)f->n); break;
	}
	for (int i = 0; i < nstd && i < f->n; i++) {
		f->grid[i][0] = std[i][0];
		f->grid[i][1] = std[i][1];
	}
	if (f->n > nstd)
		fill_rest(f, nstd);
}

bool focal_init(struct focal *f, const struct rform *rf)
{
	memset(f, 0, sizeof *f);
	if (rf->cam_aperture == 0 || rf->cam_blur <= 0 || rf->cam_kind != CAM_PERSPECTIVE)
		return false;
	f->n = rf->cam_blur;
	f->nmin = rf->cam_blur_min;
	f->r = rf->cam_aperture * 0.5;
	f->thr = xmalloc((size_t)f->n * sizeof *f->thr);
	f->grid = xmalloc((size_t)f->n * sizeof *f->grid);
	if (f->n > 1) {
		double t1 = rf->cam_variance / focal_chdtri(f->n - 1, rf->cam_confidence);
		for (int i = 0; i < f->n; i++)
			f->thr[i] = t1 * focal_chdtri(i + 1, rf->cam_confidence);
	} else {
		f->thr[0] = 0;
	}
	make_grid(f);
	f->xp = v3_norm(v3_cross(rf->cam_up, rf->cam_dir));
	f->yp = v3_norm(v3_cross(rf->cam_dir, f->xp));
	f->fdist = rf->cam_focal_distance / v3_len(rf->cam_dir);
	return true;
}

void focal_free(struct focal *f)
{
	free(f->thr);
	free(f->grid);
	memset(f, 0, sizeof *f);
}
