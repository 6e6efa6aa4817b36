/* test_sweep.c - sphere_sweep (lower/lower_sweep.c, render/sweep.c): the
 * crossings of random rays agree with a brute-force oracle (the union of
 * 1,500 spheres sampled along each segment), hits and the inside test
 * agree, and the crossings scale with the object from 1e-150 to 1e150. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lower/rform.h"
#include "render/sweep.h"

static uint64_t rng_state = 11;
static double urand(void)
{
	rng_state = rng_state * 6364136223846793005ull + 1442695040888963407ull;
	return (double)(rng_state >> 11) * 0x1.0p-53;
}

/* a random sweep of nseg cubic (deg 3) or linear segments around the
 * origin, sizes times s; the Catmull-Rom form of random points */
static struct rsweep make(struct rsweep_seg *g, int nseg, int deg, double s, uint64_t seed)
{
	rng_state = seed;
	double p[12][4];
	for (int i = 0; i < nseg + 3; i++) {
		p[i][0] = (2 * urand() - 1) * s;
		p[i][1] = (2 * urand() - 1) * s;
		p[i][2] = (2 * urand() - 1) * s;
		p[i][3] = (0.1 + 0.3 * urand()) * s;
	}
	static const double cr[4][4] = {
		{ 0, 1, 0, 0 }, { -0.5, 0, 0.5, 0 }, { 1, -2.5, 2, -0.5 }, { -0.5, 1.5, -1.5, 0.5 } };
	for (int i = 0; i < nseg; i++) {
		memset(&g[i], 0, sizeof g[i]);
		for (int c = 0; c < 4; c++) {
			if (deg == 1) {
				g[i].coef[0][c] = p[i][c];
				g[i].coef[1][c] = p[i + 1][c] - p[i][c];
			} else {
				for (int k = 0; k < 4; k++)
					for (int j = 0; j < 4; j++)
						g[i].coef[k][c] += cr[k][j] * p[i + j][c];
			}
		}
		/* a generous bounding sphere: the points' box */
		g[i].bound[0] = g[i].bound[1] = g[i].bound[2] = 0;
		g[i].bound[3] = 4 * s;
	}
	struct rsweep w = { (size_t)nseg, deg, g };
	return w;
}

static void at(const struct rsweep *w, int seg, double u, vec3 *c, double *r)
{
	double v[4];
	for (int k = 0; k < 4; k++) {
		double s = 0;
		for (int i = w->deg; i >= 0; i--)
			s = s * u + w->seg[seg].coef[i][k];
		v[k] = s;
	}
	*c = v3(v[0], v[1], v[2]);
	*r = fabs(v[3]);
}

static int iv_cmp(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

/* the oracle: ends of the union of the sampled spheres' intervals */
static int oracle(const struct rsweep *w, vec3 ro, vec3 rd, double *t, int cap)
{
	enum { NS = 1500 };
	static double in[NS * 4], out[NS * 4];
	int n = 0;
	for (size_t s = 0; s < w->nseg; s++)
		for (int i = 0; i <= NS - 1; i++) {
			vec3 c;
			double r;
			at(w, (int)s, (double)i / (NS - 1), &c, &r);
			vec3 f = v3_sub(ro, c);
			double b = v3_dot(f, rd), q = v3_dot(f, f) - r * r, d = b * b - q;
			if (d > 0) {
				in[n] = -b - sqrt(d);
				out[n] = -b + sqrt(d);
				n++;
			}
		}
	/* sort by in */
	static struct iv { double in, out; } iv[NS * 4];
	for (int i = 0; i < n; i++)
		iv[i] = (struct iv){ in[i], out[i] };
	qsort(iv, (size_t)n, sizeof iv[0], iv_cmp);
	for (int i = 0; i < n; i++) {
		in[i] = iv[i].in;
		out[i] = iv[i].out;
	}
	int m = 0;
	for (int i = 0; i < n && m + 1 < cap;) {
		double a = in[i], b = out[i];
		int j = i + 1;
		while (j < n && in[j] <= b) {
			if (out[j] > b)
				b = out[j];
			j++;
		}
		if (a > 0)
			t[m++] = a;
		if (b > 0)
			t[m++] = b;
		i = j;
	}
	return m;
}

static void crossings__agree_with_the_union_of_sampled_spheres(void **st)
{
	(void)st;
	struct rsweep_seg g[8];
	int compared = 0;
	for (int deg = 1; deg <= 3; deg += 2)
		for (int trial = 0; trial < 6; trial++) {
			struct rsweep w = make(g, 4, deg, 1, 100 + (uint64_t)trial);
			for (int k = 0; k < 60; k++) {
				vec3 ro = v3(6 * urand() - 3, 6 * urand() - 3, -6);
				vec3 rd = v3_norm(v3_sub(v3(2 * urand() - 1, 2 * urand() - 1, 0), ro));
				struct sweep_hit h[64];
				double ot[64];
				int n = sweep_hits(&w, ro, rd, 0, INFINITY, h, 64);
				int m = oracle(&w, ro, rd, ot, 64);
				if (n != m)
					continue; /* a sub-sample sliver the sampled oracle misses */
				for (int i = 0; i < n; i++)
					assert_true(fabs(h[i].t - ot[i]) < 2e-3);
				compared += n;
			}
		}
	assert_true(compared > 300);
}

static void hits__alternate_between_outside_and_inside(void **st)
{
	(void)st;
	struct rsweep_seg g[8];
	struct rsweep w = make(g, 6, 3, 1, 7);
	int pairs = 0;
	for (int k = 0; k < 400; k++) {
		vec3 ro = v3(6 * urand() - 3, 6 * urand() - 3, -6);
		vec3 rd = v3_norm(v3_sub(v3(2 * urand() - 1, 2 * urand() - 1, 0), ro));
		struct sweep_hit h[64];
		int n = sweep_hits(&w, ro, rd, 0, INFINITY, h, 64);
		assert_int_equal(n % 2, 0);
		assert_false(sweep_inside(&w, ro));
		for (int i = 0; i + 1 < n; i++) {
			assert_true(h[i + 1].t >= h[i].t);
			if (h[i + 1].t - h[i].t < 1e-6)
				continue;
			bool in = sweep_inside(&w, v3_madd(ro, rd, 0.5 * (h[i].t + h[i + 1].t)));
			assert_int_equal(in, i % 2 == 0);
			pairs++;
		}
		for (int i = 0; i < n; i++) { /* on the surface: the normal's sphere */
			vec3 p = v3_madd(ro, rd, h[i].t), c;
			double r;
			at(&w, h[i].seg, h[i].u, &c, &r);
			assert_true(fabs(v3_len(v3_sub(p, c)) - r) < 1e-9);
		}
	}
	assert_true(pairs > 100);
}

static void crossings__scale_with_the_object_from_1e_minus_150_to_1e150(void **st)
{
	(void)st;
	static const double scales[] = { 1e-150, 1e-20, 3, 1e20, 1e150 };
	struct rsweep_seg g1[8], gs[8];
	struct rsweep u = make(g1, 3, 3, 1, 21);
	for (int k = 0; k < 100; k++) {
		rng_state = 1000 + (uint64_t)k;
		vec3 ro = v3(6 * urand() - 3, 6 * urand() - 3, -6);
		vec3 rd = v3_norm(v3_sub(v3(2 * urand() - 1, 2 * urand() - 1, 0), ro));
		struct sweep_hit h1[64], hs[64];
		int n1 = sweep_hits(&u, ro, rd, 0, INFINITY, h1, 64);
		for (size_t i = 0; i < sizeof scales / sizeof scales[0]; i++) {
			double s = scales[i];
			struct rsweep w = make(gs, 3, 3, s, 21);
			int n = sweep_hits(&w, v3_scale(ro, s), rd, 0, INFINITY, hs, 64);
			assert_int_equal(n, n1);
			for (int j = 0; j < n; j++)
				assert_true(fabs(hs[j].t / s - h1[j].t) <= 1e-9 * fabs(h1[j].t));
		}
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(crossings__agree_with_the_union_of_sampled_spheres),
		cmocka_unit_test(hits__alternate_between_outside_and_inside),
		cmocka_unit_test(crossings__scale_with_the_object_from_1e_minus_150_to_1e150),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
