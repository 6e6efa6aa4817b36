/* pattern.c - the patterns of struct pat_params and the other later
 * additions: brick, cells, mandel, julia, magnet, waves, ripples, bumps,
 * dents, quilted and pigment_pattern, as POV-Ray 3.7 computes them (its
 * pattern.cpp; the code is strahl's). */
#include "render/pattern.h"

#include <math.h>

#include "render/noise.h"
#include "render/warp.h"

#define PAT_EPSILON 1.0e-10

/* sin(2 pi frac(v)), as POV-Ray's cycloidal() computes it */
static double cycloidal(double v)
{
	if (v >= 0.0)
		return sin((v - floor(v)) * 50000.0 / 50000.0 * (2 * M_PI));
	return -sin((-(v + floor(-v))) * 50000.0 / 50000.0 * (2 * M_PI));
}

/* the fractional part of v / size as POV-Ray's brick takes it: truncated,
 * then lifted into [0, 1) */
static double brick_frac(double v)
{
	double f = v - trunc(v);
	return f < 0.0 ? f + 1.0 : f;
}

/* 0 in the mortar, 1 in a brick */
static double brick(const struct pat_params *pp, vec3 q)
{
	double m = pp->mortar, fudge = PAT_EPSILON + m;
	double x = q.x + fudge, y = q.y + fudge, z = q.z + fudge;
	vec3 s = pp->brick_size;
	double mw = m / s.x, mh = m / s.y, md = m / s.z;
	if (brick_frac(y / s.y) <= mh)
		return 0.0;
	double row = brick_frac(y / s.y * 0.5);
	if (brick_frac(x / s.x) <= mw && row <= 0.5)
		return 0.0;
	if (brick_frac(x / s.x + 0.5) <= mw && row > 0.5)
		return 0.0;
	if (brick_frac(z / s.z) <= md && row > 0.5)
		return 0.0;
	if (brick_frac(z / s.z + 0.5) <= md && row <= 0.5)
		return 0.0;
	return 1.0;
}

static double fractal_exterior(const struct pat_params *pp, int iters, double a, double b)
{
	double f = pp->ext_factor;
	switch (pp->ext_type) {
	case 0: return f;
	case 1: return (double)iters / (double)pp->iterations;
	case 2: return a * f;
	case 3: return b * f;
	case 4: return a * a * f;
	case 5: return b * b * f;
	case 6: return sqrt(a * a + b * b) * f;
	case 7: return (double)((unsigned)iters % (unsigned)f) / f;
	case 8: return (double)((unsigned)iters % (unsigned)(1 + f)) / f;
	default: return 0;
	}
}

static double fractal_interior(const struct pat_params *pp, double a, double b, double mindist2)
{
	double f = pp->int_factor;
	switch (pp->int_type) {
	case 0: return f;
	case 1: return sqrt(mindist2) * f;
	case 2: return a * f;
	case 3: return b * f;
	case 4: return a * a * f;
	case 5: return b * b * f;
	case 6: return a * a + b * b * f; /* POV-Ray's precedence, kept */
	default: return 0;
	}
}

/* (a + bi)^n by the binomial expansion, as POV-Ray's mandelx and juliax
 * sum it (the signs of i^k folded into the coefficients) */
static void cpow_binomial(int n, double a, double b, double *ra, double *rb)
{
	double re = pow(a, n), im = 0, c = 1;
	for (int k = 1; k <= n; k++) {
		c = c * (n - k + 1) / k; /* C(n, k), exact for n <= 33 */
		double t = c * pow(a, n - k) * pow(b, k);
		int sign = (k & 2) ? -1 : 1;
		if (k & 1)
			im += sign * t;
		else
			re += sign * t;
	}
	*ra = re;
	*rb = im;
}

/* mandel and julia, exponent 2..33: start z = (a, b), add c = (cr, ci) */
static double escape_time(const struct pat_params *pp, double a, double b, double cr, double ci)
{
	double a2 = a * a, b2 = b * b, mindist2 = a2 + b2;
	int n = pp->exponent, col;
	for (col = 0; col < pp->iterations; col++) {
		if (n == 2) {
			b = 2.0 * a * b + ci;
			a = a2 - b2 + cr;
		} else if (n == 3) {
			b = 3.0 * a2 * b - b2 * b + ci;
			a = a2 * a - 3.0 * a * b2 + cr;
		} else if (n == 4) {
			b = 4.0 * (a2 * a * b - a * b2 * b) + ci;
			a = a2 * a2 - 6.0 * a2 * b2 + b2 * b2 + cr;
		} else {
			double na, nb;
			cpow_binomial(n, a, b, &na, &nb);
			a = na + cr;
			b = nb + ci;
		}
		a2 = a * a;
		b2 = b * b;
		double d2 = a2 + b2;
		if (d2 < mindist2)
			mindist2 = d2;
		if (d2 > 4.0)
			return fractal_exterior(pp, col, a, b);
	}
	return fractal_interior(pp, a, b, mindist2);
}

/* the magnet fractals: type 1 or 2, c = (cr, ci), z starting at (a, b) */
static double magnet(const struct pat_params *pp, int type, double a, double b, double cr, double ci,
		     double mindist2)
{
	double a2 = a * a, b2 = b * b;
	double c1r = cr - 1, c2r = cr - 2, c1c2r = c1r * c2r - ci * ci, c1c2i = (c1r + c2r) * ci;
	int col;
	for (col = 0; col < pp->iterations; col++) {
		double t1r, t1i, t2r, t2i;
		if (type == 1) {
			t1r = a2 - b2 + cr - 1;
			t1i = 2 * a * b + ci;
			t2r = 2 * a + cr - 2;
			t2i = 2 * b + ci;
		} else {
			t1r = a2 * a - 3 * a * b2 + 3 * (a * c1r - b * ci) + c1c2r;
			t1i = 3 * a2 * b - b2 * b + 3 * (a * ci + b * c1r) + c1c2i;
			t2r = 3 * (a2 - b2) + 3 * (a * c2r - b * ci) + c1c2r + 1;
			t2i = 6 * a * b + 3 * (a * ci + b * c2r) + c1c2i;
		}
		double t = t2r * t2r + t2i * t2i;
		a = (t1r * t2r + t1i * t2i) / t;
		b = (t1i * t2r - t1r * t2i) / t;
		b2 = b * b;
		b = 2 * a * b;
		a = a * a - b2;
		a2 = a * a;
		b2 = b * b;
		double d2 = a2 + b2;
		if (d2 < mindist2)
			mindist2 = d2;
		double am1 = a - 1;
		if (d2 > 10000.0 || am1 * am1 + b2 < 1 / 10000.0)
			return fractal_exterior(pp, col, a, b);
	}
	return fractal_interior(pp, a, b, mindist2);
}

static double fractal(const struct pat_params *pp, vec3 q)
{
	double x = q.x, y = q.y;
	switch (pp->fractal) {
	case FRAC_MANDEL: return escape_time(pp, x, y, x, y);
	case FRAC_JULIA: return escape_time(pp, x, y, pp->cu, pp->cv);
	case FRAC_MAGNET1M: return magnet(pp, 1, 0, 0, x, y, 10000);
	case FRAC_MAGNET2M: return magnet(pp, 2, 0, 0, x, y, 10000);
	case FRAC_MAGNET1J: return magnet(pp, 1, x, y, pp->cu, pp->cv, x * x + y * y);
	case FRAC_MAGNET2J: return magnet(pp, 2, x, y, pp->cu, pp->cv, x * x + y * y);
	}
	return 0;
}

/* ripples (waves == false) and waves over the scene's wave sources */
static double wave_field(const struct rpig *p, vec3 q, bool waves)
{
	double sum = 0;
	int n = p->nwaves;
	for (int i = 0; i < n; i++) {
		double len = v3_len(v3_sub(q, normal_waves_src[i]));
		if (len == 0.0)
			len = 1.0;
		if (waves)
			sum += cycloidal(len * p->frequency * normal_waves_freq[i] + p->phase) / normal_waves_freq[i];
		else
			sum += cycloidal(len * p->frequency + p->phase);
	}
	return waves ? 0.2 * (2.5 + sum / (double)n) : 0.5 * (1.0 + sum / (double)n);
}

static double quilted(const struct pat_params *pp, vec3 q)
{
	vec3 v = v3(q.x - floor(q.x) - 0.5, q.y - floor(q.y) - 0.5, q.z - floor(q.z) - 0.5);
	double t = sqrt(v.x * v.x + v.y * v.y + v.z * v.z), it = 1 - t;
	double c = (t * t * t + 3.0 * t * it * it * pp->control0 + 3.0 * t * t * it * pp->control1) * 1.154700538;
	return (fabs(v.x * c) + fabs(v.y * c) + fabs(v.z * c)) / 3.0;
}

double pattern_value(const struct rpig *p, vec3 q)
{
	switch (p->kind) {
	case PAT_BRICK:
		return brick(p->pp, q);
	case PAT_CELLS: {
		int h = noise_hash3(pattern_int(floor(q.x + PAT_EPSILON)), pattern_int(floor(q.y + PAT_EPSILON)),
				    pattern_int(floor(q.z + PAT_EPSILON)));
		return fmin(noise_pattern_rand((size_t)h), 1.0);
	}
	case PAT_MANDEL:
		return fractal(p->pp, q);
	case PAT_WAVES:
	case PAT_RIPPLES:
		return wave_field(p, q, p->kind == PAT_WAVES);
	case PAT_BUMPS:
		return noise_value(q, p->noise_gen);
	case PAT_DENTS: {
		double n = noise_value(q, p->noise_gen);
		return n * n * n;
	}
	case PAT_QUILTED:
		return quilted(p->pp, q);
	default:
		return 0;
	}
}
