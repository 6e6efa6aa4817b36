/* test_photons_media.c - photons in media (photons { media N, F }): the
 * photons left along a photon's path through a hollow media box (their
 * places, directions and light, the steps capped at N), the light dimmed
 * on its way, the map the same for any thread count, none without media
 * N, and the media map's gather in a sphere and its radius. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "render/photons.h"
#include "strahl/compile.h"
#include "strahl/lower.h"
#include "util/arena.h"

/* a parallel light along +x through a hollow box of constant media, x in
 * [-1, 1]: every photon's path inside is 2 long; spacing 0.05 is its
 * spread; F 0.01 would ask for 400 steps, N caps them */
#define SCENE_FMT \
	"#version 3.7;\n" \
	"global_settings { assumed_gamma 1 photons { spacing 0.05 jitter 0 %s } }\n" \
	"camera { location <0, 0, -5> look_at 0 }\n" \
	"light_source { <-10, 0, 0> rgb 1 parallel point_at <0, 0, 0> }\n" \
	"box { <-1, -0.5, -0.5>, <1, 0.5, 0.5> hollow pigment { rgbf 1 }\n" \
	"  interior { media { scattering { 1, 0.5 } %s intervals 1 } }\n" \
	"  photons { target refraction on } }\n"

struct shot {
	struct compile_result r;
	struct rform *rf;
	struct photon_map *m;
	char text[1024];
};

static void shoot(struct shot *s, const char *settings, const char *media, int threads)
{
	snprintf(s->text, sizeof s->text, SCENE_FMT, settings, media);
	struct compile_opts o;
	compile_opts_default(&o);
	o.path = "media_photons.pov";
	o.text = s->text;
	o.same_thread = true;
	assert_true(strahl_compile(&o, &s->r));
	s->rf = lower_scene(s->r.scene, 1);
	assert_non_null(s->rf->photons);
	s->m = photons_build(s->rf, threads, 8u << 20, 9, NULL, NULL, 0);
	assert_non_null(s->m);
}

static void unshoot(struct shot *s)
{
	photons_free(s->m);
	lower_free(s->rf);
	compile_result_release(&s->r);
}

static vec3 world(const struct shot *s, const struct photon *p)
{
	return v3_add(p->pos, s->rf->origin);
}

static int cmp_x(const void *a, const void *b)
{
	double x = ((const vec3 *)a)->x, y = ((const vec3 *)b)->x;
	return x < y ? -1 : x > y;
}

static void deposit__parallel_path__n_steps_carry_the_light_of_its_length(void **st)
{
	(void)st;
	struct shot s;
	shoot(&s, "media 20, 0.01", "", 1);
	const struct photon_map *mm = s.m->media;
	assert_non_null(mm);
	assert_true(mm->volume);
	assert_true(mm->n >= 20 * 100);
	assert_int_equal(mm->n % 20, 0); /* 20 a path */
	/* every photon inside the box, facing back to the light */
	for (size_t i = 0; i < mm->n; i++) {
		vec3 w = world(&s, &mm->p[i]);
		assert_true(w.x > -1 && w.x < 1 && fabs(w.y) <= 0.5 && fabs(w.z) <= 0.5);
		assert_true(v3_dot(photon_dir(&mm->p[i]), v3(-1, 0, 0)) > cos(2.5 * M_PI / 127));
	}
	/* the path through the box's centre: 20 photons at the middles of
	 * its 20 steps of 0.1 (jitter 0), each with a 20th of the light that
	 * crosses its spacing squared over the path's length 2 */
	vec3 at[64];
	double sum = 0;
	int n = 0;
	for (size_t i = 0; i < mm->n; i++) {
		vec3 w = world(&s, &mm->p[i]);
		if (fabs(w.y) < 1e-9 && fabs(w.z) < 1e-9 && n < 64) {
			at[n++] = w;
			sum += mm->p[i].col[0] * mm->unit * mm->unit; /* stored over unit^2 */
		}
	}
	assert_int_equal(n, 20);
	qsort(at, (size_t)n, sizeof *at, cmp_x);
	for (int j = 0; j < n; j++)
		assert_true(fabs(at[j].x - (-1 + (j + 0.5) * 0.1)) < 1e-6);
	double want = 2 * 0.05 * 0.05; /* length x spread^2 x the light's 1 */
	assert_true(sum <= want * (1 + 1e-9) && sum > want * (1 - 1.0 / 128));
	unshoot(&s);
}

static void deposit__factor__sets_the_steps_below_the_cap(void **st)
{
	(void)st;
	struct shot s;
	/* F 7.5: 5.33 steps of 0.375 in the length 2, 5 whole ones (the cap
	 * of 100 not reached) */
	shoot(&s, "media 100, 7.5", "", 1);
	const struct photon_map *mm = s.m->media;
	assert_non_null(mm);
	int n = 0;
	for (size_t i = 0; i < mm->n; i++) {
		vec3 w = world(&s, &mm->p[i]);
		if (fabs(w.y) < 1e-9 && fabs(w.z) < 1e-9) {
			n++;
			/* each a step of F's spacing: 7.5 x 0.05^3 */
			double c = 7.5 * 0.05 * 0.05 * 0.05;
			double v = mm->p[i].col[1] * mm->unit * mm->unit; /* stored over unit^2 */
			assert_true(v <= c * (1 + 1e-9) && v > c * (1 - 1.0 / 128));
		}
	}
	assert_int_equal(n, 5);
	unshoot(&s);
}

/* the photons that reached the box's far wall x = 1 from inside: their
 * mean colour */
static double far_wall(const struct shot *s)
{
	double sum = 0;
	size_t n = 0;
	for (size_t i = 0; i < s->m->n; i++) {
		vec3 w = world(s, &s->m->p[i]);
		if (fabs(w.x - 1) < 1e-6) {
			sum += s->m->p[i].col[0];
			n++;
		}
	}
	assert_true(n > 100);
	return sum / (double)n;
}

static void deposit__absorbing_media__dims_the_photon_on_its_way(void **st)
{
	(void)st;
	struct shot a, b;
	shoot(&a, "media 20, 0.01", "", 1);
	shoot(&b, "media 20, 0.01", "absorption 0.5", 1);
	/* extinction 0.5 more over the length 2: exp(-1) */
	double ratio = far_wall(&b) / far_wall(&a);
	assert_true(fabs(ratio - exp(-1.0)) < 0.02);
	/* the photons left in the media carry the light that entered: the same */
	assert_int_equal(a.m->media->n, b.m->media->n);
	unshoot(&a);
	unshoot(&b);
	/* without media photons the light is dimmed all the same */
	shoot(&a, "", "", 1);
	shoot(&b, "", "absorption 0.5", 1);
	assert_null(a.m->media);
	ratio = far_wall(&b) / far_wall(&a);
	assert_true(fabs(ratio - exp(-1.0)) < 0.02);
	unshoot(&a);
	unshoot(&b);
}

static void deposit__jittered__same_map_for_any_thread_count(void **st)
{
	(void)st;
	struct shot a, b;
	shoot(&a, "media 20, 0.01 jitter 0.4", "", 1);
	shoot(&b, "media 20, 0.01 jitter 0.4", "", 3);
	assert_int_equal(a.m->media->n, b.m->media->n);
	assert_memory_equal(a.m->media->p, b.m->media->p, a.m->media->n * sizeof *a.m->media->p);
	assert_true(a.m->media->min_rad == b.m->media->min_rad && a.m->media->min_rad > 0);
	unshoot(&a);
	unshoot(&b);
}

static void gather__media_map__sphere_and_given_radius(void **st)
{
	(void)st;
	struct shot s;
	/* radius's third and fourth values: the media map's, doubled */
	shoot(&s, "media 20, 0.01 radius 0, 1, 0.05, 1.5", "", 1);
	const struct photon_map *mm = s.m->media;
	assert_true(fabs(mm->min_rad - 0.05 * 1.5 * 2) < 1e-12);
	assert_true(fabs(mm->rad_step - 2 * mm->min_rad) < 1e-12);
	/* the gather is a sphere: around a photon on the centre path, its
	 * neighbours along the path (0.1 apart) and across (0.05 apart) alike */
	struct ph_gather g;
	ph_gather_init(&g, mm->set->set.gather_max);
	vec3 q = v3_sub(v3(0.05, 0, 0), s.rf->origin);
	double r = photons_gather_adaptive_vol(mm, &g, q);
	assert_true(g.n > 0 && r <= mm->min_rad + 1e-12);
	for (int i = 0; i < g.n; i++) {
		vec3 v = v3_sub(g.p[i]->pos, q);
		assert_true(fabs(v3_dot(v, v) - g.d[i]) < 1e-12); /* no disc */
		assert_true(g.d[i] <= r * r + 1e-12);
	}
	ph_gather_release(&g);
	unshoot(&s);
	/* estimated: from the photons per volume (20 a path of 2, paths 0.05
	 * apart: 4000 a unit volume), gather_max 100 in a sphere, doubled */
	shoot(&s, "media 20, 0.01", "", 1);
	double r0 = pow(3.0 * 100 / (4000 * M_PI * 4.0), 0.3333);
	assert_true(s.m->media->min_rad >= 2 * r0 * 0.9 && s.m->media->min_rad <= 2 * r0 * 21);
	unshoot(&s);
}

static void settings__media_zero__leaves_no_media_map(void **st)
{
	(void)st;
	struct shot s;
	shoot(&s, "media 0", "", 1);
	assert_null(s.m->media);
	assert_true(s.m->n > 0);
	unshoot(&s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(deposit__parallel_path__n_steps_carry_the_light_of_its_length),
		cmocka_unit_test(deposit__factor__sets_the_steps_below_the_cap),
		cmocka_unit_test(deposit__absorbing_media__dims_the_photon_on_its_way),
		cmocka_unit_test(deposit__jittered__same_map_for_any_thread_count),
		cmocka_unit_test(gather__media_map__sphere_and_given_radius),
		cmocka_unit_test(settings__media_zero__leaves_no_media_map),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
