/* test_photons.c - the photon map's kd-tree and gather against brute force,
 * the flattened (disc) gather, the adaptive radius, the RGBE and direction
 * rounding, and the map shot from a scene: the same for 1 and 3 threads. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "render/photons.h"
#include "strahl/compile.h"
#include "strahl/lower.h"
#include "util/arena.h"

static uint64_t rs = 0x9E3779B97F4A7C15ull;
static double ur(void)
{
	rs ^= rs << 13;
	rs ^= rs >> 7;
	rs ^= rs << 17;
	return (rs >> 11) * (1.0 / 9007199254740992.0);
}

static struct photon *random_photons(size_t n)
{
	struct photon *p = calloc(n, sizeof *p);
	for (size_t i = 0; i < n; i++) {
		p[i].pos = v3(4 * ur() - 2, 0.5 * ur(), 4 * ur() - 2);
		p[i].col[0] = p[i].col[1] = p[i].col[2] = 1;
	}
	return p;
}

static int cmp_dbl(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

/* the k smallest (flattened) squared distances below r^2, by brute force */
static int brute(const struct photon *p, size_t n, vec3 q, double r, vec3 nrm, bool flat, int k, double *out)
{
	double *d = malloc(n * sizeof *d);
	int m = 0;
	for (size_t i = 0; i < n; i++) {
		vec3 v = v3_sub(p[i].pos, q);
		double dd = v3_dot(v, v);
		if (flat)
			dd += fabs(v3_dot(nrm, v)) * dd * 16;
		if (dd < r * r)
			d[m++] = dd;
	}
	qsort(d, (size_t)m, sizeof *d, cmp_dbl);
	if (m > k)
		m = k;
	memcpy(out, d, (size_t)m * sizeof *d);
	free(d);
	return m;
}

static void check_queries(struct photon_map *m, struct photon *orig, bool flat)
{
	struct ph_gather g;
	ph_gather_init(&g, 40);
	double want[40], got[40];
	for (int t = 0; t < 200; t++) {
		vec3 q = v3(4 * ur() - 2, 0.25, 4 * ur() - 2);
		double r = 0.05 + 0.4 * ur(), ru;
		vec3 nrm = v3(0, 1, 0);
		int n = photons_gather(m, &g, q, r, nrm, flat, &ru);
		int w = brute(orig, m->n, q, r, nrm, flat, 40, want);
		assert_int_equal(n, w);
		for (int i = 0; i < n; i++)
			got[i] = g.d[i];
		qsort(got, (size_t)n, sizeof *got, cmp_dbl);
		for (int i = 0; i < n; i++)
			assert_true(fabs(got[i] - want[i]) < 1e-12);
		/* full: the radius shrinks to the farthest kept */
		if (n < 40)
			assert_true(ru == r);
		else
			assert_true(ru * ru >= want[39] - 1e-12 && ru <= r);
	}
	ph_gather_release(&g);
}

static void gather__kd_tree__matches_brute_force(void **st)
{
	(void)st;
	size_t n = 5000;
	struct photon *orig = random_photons(n);
	struct photon_map m;
	memset(&m, 0, sizeof m);
	m.n = n;
	m.p = malloc(n * sizeof *m.p);
	memcpy(m.p, orig, n * sizeof *m.p);
	photons_tree(m.p, m.n);
	check_queries(&m, orig, false);
	check_queries(&m, orig, true);
	free(m.p);
	free(orig);
}

static void gather__tree__is_balanced_median_split(void **st)
{
	(void)st;
	size_t n = 1023;
	struct photon *p = random_photons(n);
	photons_tree(p, n);
	/* every node splits its range: the lower half at or below it, the
	 * upper half at or above it, on its axis */
	size_t stack[128][2];
	int top = 0;
	stack[top][0] = 0;
	stack[top][1] = n - 1;
	top++;
	while (top) {
		top--;
		size_t a = stack[top][0], b = stack[top][1], mid = a + (b - a) / 2;
		int ax = p[mid].axis;
		double c = ax == 0 ? p[mid].pos.x : ax == 1 ? p[mid].pos.y : p[mid].pos.z;
		for (size_t i = a; i <= b; i++) {
			double v = ax == 0 ? p[i].pos.x : ax == 1 ? p[i].pos.y : p[i].pos.z;
			if (i < mid)
				assert_true(v <= c);
			if (i > mid)
				assert_true(v >= c);
		}
		/* the widest axis of this range: x or z here, never y */
		if (b - a > 16)
			assert_int_not_equal(ax, 1);
		if (mid > a) {
			stack[top][0] = a;
			stack[top][1] = mid - 1;
			top++;
		}
		if (mid < b) {
			stack[top][0] = mid + 1;
			stack[top][1] = b;
			top++;
		}
	}
	free(p);
}

static void gather__adaptive__expands_until_gather_min(void **st)
{
	(void)st;
	/* a sparse grid: the first radius finds too few, the steps widen it */
	size_t n = 0;
	struct photon *p = calloc(41 * 41, sizeof *p);
	for (int i = -20; i <= 20; i++)
		for (int j = -20; j <= 20; j++) {
			p[n].pos = v3(i * 0.1, 0, j * 0.1);
			n++;
		}
	photons_tree(p, n);
	struct rphotons set;
	memset(&set, 0, sizeof set);
	set.set.gather_min = 20;
	set.set.gather_max = 100;
	set.set.expand_tol = 0.2;
	set.set.expand_min = 35;
	struct photon_map m;
	memset(&m, 0, sizeof m);
	m.n = n;
	m.p = p;
	m.set = &set;
	m.min_rad = 0.15;
	m.rad_step = 0.3;
	m.nsteps = 2;
	struct ph_gather g;
	ph_gather_init(&g, 100);
	double r = photons_gather_adaptive(&m, &g, v3(0.01, 0, 0.01), v3(0, 1, 0));
	/* 0.15 holds 8 of the grid (< 20): one step to 0.45, with about 60 */
	assert_true(r > 0.4 && r <= 0.45);
	assert_true(g.n > 35 && g.n <= 100);
	/* gather_min reached at once: no step (8 of the grid within 0.15) */
	set.set.gather_min = 5;
	r = photons_gather_adaptive(&m, &g, v3(0.01, 0, 0.01), v3(0, 1, 0));
	assert_true(r == 0.15);
	assert_int_equal(g.n, 8);
	ph_gather_release(&g);
	free(p);
}

static void photon__rgbe_and_direction__round_as_povray(void **st)
{
	(void)st;
	float c[3] = { 0.5f, 0.25f, 0.125f };
	photon_rgbe(c);
	assert_true(c[0] == 0.5f && c[1] == 0.25f && c[2] == 0.125f);
	float d[3] = { 0.3f, 0.2f, 0.0f };
	photon_rgbe(d);
	/* 8 bits of mantissa below the largest channel's power of two */
	assert_true(fabsf(d[0] - 0.3f) < 0.3f / 128 && fabsf(d[1] - 0.2f) < 0.3f / 128 && d[2] == 0);
	assert_true(d[0] <= 0.3f && d[1] <= 0.2f);
	struct photon p;
	for (int t = 0; t < 100; t++) {
		vec3 v = v3_norm(v3(2 * ur() - 1, 2 * ur() - 1, 2 * ur() - 1));
		photon_set_dir(&p, v);
		vec3 w = photon_dir(&p);
		assert_true(fabs(v3_len(w) - 1) < 1e-12);
		assert_true(v3_dot(v, w) > cos(2.5 * M_PI / 127)); /* two steps of rounding */
	}
}

static const char *SCENE =
	"#version 3.7;\n"
	"global_settings { assumed_gamma 1 photons { spacing 0.02 } }\n"
	"camera { location <0, 3, -4> look_at 0 }\n"
	"light_source { <1, 4, -0.5> rgb 1 }\n"
	"plane { y, 0 pigment { rgb 1 } }\n"
	"plane { z, 3 pigment { rgb 1 } photons { collect off } }\n"
	"sphere { <0, 0.8, 0>, 0.7 pigment { rgbf <1, 1, 1, 0.9> }\n"
	"  interior { ior 1.5 } photons { target refraction on reflection on } }\n";

static struct rform *compile_lower(struct compile_result *r)
{
	struct compile_opts o;
	compile_opts_default(&o);
	o.path = "photons.pov";
	o.text = SCENE;
	o.same_thread = true;
	assert_true(strahl_compile(&o, r));
	return lower_scene(r->scene, 1);
}

static void shoot__scene__same_map_for_any_thread_count(void **st)
{
	(void)st;
	struct compile_result r;
	struct rform *rf = compile_lower(&r);
	assert_non_null(rf->photons);
	assert_int_equal(rf->photons->ntargets, 1);
	struct photon_map *a = photons_build(rf, 1, 8u << 20, 9, NULL, NULL, 0);
	struct photon_map *b = photons_build(rf, 3, 8u << 20, 9, NULL, NULL, 0);
	assert_true(a->n > 1000);
	assert_int_equal(a->n, b->n);
	assert_memory_equal(a->p, b->p, a->n * sizeof *a->p);
	assert_true(a->min_rad == b->min_rad && a->min_rad > 0);
	/* every photon landed on the floor or on the sphere (photons stored
	 * on its far side from inside), none on the back wall: it does not
	 * collect */
	size_t floor = 0;
	for (size_t i = 0; i < a->n; i++) {
		vec3 w = v3_add(a->p[i].pos, rf->origin);
		bool on_floor = fabs(w.y) < 1e-6;
		bool on_sphere = fabs(v3_len(v3_sub(w, v3(0, 0.8, 0))) - 0.7) < 1e-6;
		assert_true(on_floor || on_sphere);
		floor += on_floor;
	}
	assert_true(floor > a->n / 4 && floor < a->n);
	photons_free(a);
	photons_free(b);
	lower_free(rf);
	compile_result_release(&r);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(gather__kd_tree__matches_brute_force),
		cmocka_unit_test(gather__tree__is_balanced_median_split),
		cmocka_unit_test(gather__adaptive__expands_until_gather_min),
		cmocka_unit_test(photon__rgbe_and_direction__round_as_povray),
		cmocka_unit_test(shoot__scene__same_map_for_any_thread_count),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
