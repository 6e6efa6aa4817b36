/* test_normal.c - normal { } perturbation: parsing, lowering and POV-Ray's
 * Perturb_Normal formulas (bumps, dents, wrinkles, ripples, waves and the
 * numerical gradient of other patterns). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "lower/rform.h"
#include "render/tables.h"
#include "strahl/lower.h"
#include "render/noise.h"
#include "render/normal.h"
#include "render/pigment.h"
#include "front_fixtures.h"

#define TOL 1e-12

/* A compiled scene (camera at the origin, so centred == world) and its
 * render form. */
struct fixture {
	struct fx_run x;
	struct rform *rf;
};

static void fx_open(struct fixture *f, const char *text)
{
	fx_compile(&f->x, text);
	if (!f->x.ok) {
		print_error("%s\n", f->x.out ? f->x.out : "");
		fail();
	}
	f->rf = lower_scene(f->x.r.scene, 1);
}

static void fx_close(struct fixture *f)
{
	lower_free(f->rf);
	fx_release(&f->x);
}

static const struct rnormal *obj_normal(const struct fixture *f, size_t obj, size_t layer)
{
	const struct rtex *t = f->rf->obj[obj]->tex;
	assert_true(layer < t->n);
	return t->layers[layer].nrm;
}

static const struct normal *scene_normal(const struct fixture *f, size_t obj, size_t layer)
{
	const struct texture *t = f->x.r.scene->objects[obj]->texture;
	assert_non_null(t);
	assert_true(layer < t->nlayers);
	return t->layers[layer].normal;
}

static void assert_vec_near(vec3 a, vec3 b, double tol)
{
	assert_near(a.x, b.x, tol);
	assert_near(a.y, b.y, tol);
	assert_near(a.z, b.z, tol);
}

static vec3 unit(vec3 v) { return v3_scale(v, 1.0 / v3_len(v)); }

static void parse__normal_in_texture__keeps_pattern_amount_and_defaults(void **st)
{
	struct fixture f;
	(void)st;
	fx_open(&f, "sphere { 0, 1 texture { pigment { rgb 1 } normal { dents 0.7 } } }\n"
		    "sphere { 0, 1 normal { bumps } }\n"
		    "sphere { 0, 1 normal { gradient x, 0.3 accuracy 0.05 no_bump_scale } }\n");
	const struct normal *a = scene_normal(&f, 0, 0);
	assert_non_null(a);
	assert_int_equal(a->kind, NRM_DENTS);
	assert_near(a->amount, 0.7, 0);
	assert_near(a->accuracy, 0.02, 0);
	assert_false(a->no_bump_scale);
	const struct normal *b = scene_normal(&f, 1, 0);
	assert_int_equal(b->kind, NRM_BUMPS);
	assert_near(b->amount, 0.5, 0); /* POV-Ray's default bump_size */
	const struct normal *c = scene_normal(&f, 2, 0);
	assert_int_equal(c->kind, NRM_PATTERN);
	assert_int_equal(c->pat.kind, PAT_GRADIENT);
	assert_near(c->amount, 0.3, 0);
	assert_near(c->accuracy, 0.05, 0);
	assert_true(c->no_bump_scale);
	fx_close(&f);
}

static void parse__declared_normal_scaled_again__composes_transforms(void **st)
{
	struct fixture f;
	(void)st;
	fx_open(&f, "#declare N = normal { ripples 0.4 frequency 3 scale 0.5 }\n"
		    "sphere { 0, 1 normal { N scale 4 bump_size 0.9 } }\n");
	const struct normal *n = scene_normal(&f, 0, 0);
	assert_non_null(n);
	assert_int_equal(n->kind, NRM_RIPPLES);
	assert_near(n->amount, 0.9, 0);
	assert_near(n->pat.frequency, 3, 0);
	assert_non_null(n->pat.trans);
	assert_near(n->pat.trans->m[0][0], 2, TOL);
	assert_near(n->pat.trans->m[2][2], 2, TOL);
	fx_close(&f);
}

static void parse__object_transform_after_texture__moves_the_normal(void **st)
{
	struct fixture f;
	(void)st;
	fx_open(&f, "sphere { 0, 1 texture { normal { bumps scale 0.5 } } translate <1, 2, 3> }\n");
	const struct normal *n = scene_normal(&f, 0, 0);
	assert_non_null(n->pat.trans);
	assert_near(n->pat.trans->m[0][0], 0.5, TOL);
	assert_near(n->pat.trans->m[3][0], 1, TOL);
	assert_near(n->pat.trans->m[3][1], 2, TOL);
	assert_near(n->pat.trans->m[3][2], 3, TOL);
	fx_close(&f);
}

static void parse__layered_texture__each_layer_keeps_its_own_normal(void **st)
{
	struct fixture f;
	(void)st;
	fx_open(&f, "sphere { 0, 1 texture { pigment { rgb 1 } normal { waves 0.2 } }\n"
		    "  texture { pigment { rgbt 1 } } }\n");
	/* layers[0] is the top (the last written) */
	assert_null(scene_normal(&f, 0, 0));
	const struct normal *n = scene_normal(&f, 0, 1);
	assert_non_null(n);
	assert_int_equal(n->kind, NRM_WAVES);
	assert_null(obj_normal(&f, 0, 0));
	assert_non_null(obj_normal(&f, 0, 1));
	assert_true(f.rf->obj[0]->tex->has_normal);
	fx_close(&f);
}

static void parse__normal_without_a_pattern__is_an_error(void **st)
{
	struct fx_run x;
	(void)st;
	fx_compile(&x, "sphere { 0, 1 normal { scale 2 } }\n");
	assert_false(x.ok);
	assert_non_null(strstr(x.out, "no normal type given"));
	fx_release(&x);
}

static void perturb__zero_amount__returns_the_unit_normal(void **st)
{
	struct fixture f;
	(void)st;
	fx_open(&f, "plane { y, 0 normal { bumps 0 scale 0.3 } }\n");
	const struct rnormal *n = obj_normal(&f, 0, 0);
	vec3 r = normal_perturb(n, v3(0, 1, 0), v3(0.37, 0, 1.21));
	assert_vec_near(r, v3(0, 1, 0), TOL);
	fx_close(&f);
}

static void perturb__bumps__adds_amount_times_dnoise_and_normalizes(void **st)
{
	struct fixture f;
	(void)st;
	fx_open(&f, "plane { y, 0 normal { bumps 0.8 } }\n");
	const struct rnormal *n = obj_normal(&f, 0, 0);
	vec3 P = v3(0.37, 0, 1.21);
	vec3 want = unit(v3_madd(v3(0, 1, 0), noise_dvec(P), 0.8));
	vec3 r = normal_perturb(n, v3(0, 1, 0), P);
	assert_vec_near(r, want, TOL);
	assert_near(v3_len(r), 1, TOL);
	/* the noise really bends it */
	assert_true(fabs(r.y - 1) > 1e-4);
	fx_close(&f);
}

static void perturb__dents__scales_dnoise_by_noise_cubed(void **st)
{
	struct fixture f;
	(void)st;
	fx_open(&f, "plane { y, 0 normal { dents 1.3 } }\n");
	const struct rnormal *n = obj_normal(&f, 0, 0);
	vec3 P = v3(-2.1, 0, 0.45);
	double v = noise_value(P, 2);
	vec3 want = unit(v3_madd(v3(0, 1, 0), noise_dvec(P), v * v * v * 1.3));
	assert_vec_near(normal_perturb(n, v3(0, 1, 0), P), want, TOL);
	fx_close(&f);
}

static void perturb__uniform_scale__samples_the_point_divided_by_the_scale(void **st)
{
	struct fixture f;
	(void)st;
	fx_open(&f, "plane { y, 0 normal { wrinkles 0.6 scale 0.25 } }\n"
		    "plane { y, 0 normal { wrinkles 0.6 } }\n");
	const struct rnormal *a = obj_normal(&f, 0, 0), *b = obj_normal(&f, 1, 0);
	vec3 N = unit(v3(0.2, 1, -0.1)), P = v3(0.3, 0.1, 0.7);
	assert_vec_near(normal_perturb(a, N, P), normal_perturb(b, N, v3_scale(P, 4)), 1e-12);
	fx_close(&f);
}

static void perturb__gradient_pattern__bends_against_the_slope_by_two_fifteenths(void **st)
{
	/* away from the ramp's wrap the pattern is x itself: the pyramid sum of
	 * v_i d_i is (4/3) delta x, times amount * -5 * 0.02 / delta */
	struct fixture f;
	(void)st;
	fx_open(&f, "plane { y, 0 normal { gradient x 0.75 } }\n"
		    "plane { y, 0 normal { gradient x 0.75 accuracy 0.1 } }\n");
	vec3 want = unit(v3(-0.75 * 0.4 / 3.0, 1, 0));
	/* POV-Ray's pyramid is written to 9 digits: the sum is exact to ~1e-9 */
	vec3 P = v3(0.4, 0, 0.3);
	assert_vec_near(normal_perturb(obj_normal(&f, 0, 0), v3(0, 1, 0), P), want, 2e-8);
	/* accuracy changes the step, not the slope of a linear pattern */
	assert_vec_near(normal_perturb(obj_normal(&f, 1, 0), v3(0, 1, 0), P), want, 2e-8);
	fx_close(&f);
}

static void perturb__rotated_normal__rotates_the_perturbation(void **st)
{
	/* gradient x rotated 90 degrees about z points along y: on a plane
	 * facing x it bends the normal towards -y */
	struct fixture f;
	(void)st;
	fx_open(&f, "plane { x, 0 normal { gradient x 0.75 rotate 90*z } }\n");
	vec3 r = normal_perturb(obj_normal(&f, 0, 0), v3(1, 0, 0), v3(0, 0.4, 0.3));
	assert_vec_near(r, unit(v3(1, -0.1, 0)), 2e-8);
	fx_close(&f);
}

static void waves__sources__are_unit_and_frequencies_in_povrays_range(void **st)
{
	(void)st;
	render_tables_init(true);
	double fsum = 0;
	for (int i = 0; i < NORMAL_NWAVES; i++) {
		assert_near(v3_len(normal_wave_source(i)), 1, 1e-12);
		double fr = normal_wave_frequency(i);
		assert_true(fr >= 0.01 && fr <= 1.01);
		fsum += fr;
	}
	/* the first source is DNoise at the origin, normalized */
	assert_vec_near(normal_wave_source(0), unit(noise_dvec(v3(0, 0, 0))), 1e-15);
	/* not all the same */
	assert_true(fabs(fsum - NORMAL_NWAVES * normal_wave_frequency(0)) > 1e-3);
}

static void perturb__ripples__sums_cycloidal_waves_from_the_sources(void **st)
{
	struct fixture f;
	(void)st;
	fx_open(&f, "plane { y, 0 normal { ripples 0.5 frequency 2 phase 0.1 } }\n");
	vec3 P = v3(1.3, 0, -0.4);
	vec3 m = v3(0, 1, 0);
	for (int i = 0; i < NORMAL_NWAVES; i++) {
		vec3 d = v3_sub(P, normal_wave_source(i));
		double len = v3_len(d);
		double s = sin(2 * M_PI * (len * 2 + 0.1)) * 0.5;
		m = v3_madd(m, d, s / (len * NORMAL_NWAVES));
	}
	assert_vec_near(normal_perturb(obj_normal(&f, 0, 0), v3(0, 1, 0), P), unit(m), 1e-12);
	fx_close(&f);
}

static void export__normal__round_trips_through_the_parser(void **st)
{
	struct fixture f;
	char *buf = NULL;
	size_t len = 0;
	FILE *m;
	(void)st;
	fx_open(&f, "sphere { 0, 1 texture { pigment { rgb 1 } normal { granite 0.35 scale 2 } } "
		    "translate x }\n");
	m = open_memstream(&buf, &len);
	(void)scene_export_sdl(m, f.x.r.scene);
	fclose(m);
	assert_non_null(strstr(buf, "normal { granite"));
	assert_non_null(strstr(buf, "bump_size 0.34999999999999998"));
	struct fixture g;
	fx_open(&g, buf);
	const struct normal *a = scene_normal(&f, 0, 0), *b = scene_normal(&g, 0, 0);
	assert_int_equal(b->kind, NRM_PATTERN);
	assert_int_equal(b->pat.kind, PAT_GRANITE);
	assert_near(b->amount, a->amount, 0);
	assert_near(b->pat.trans->m[0][0], 2, 1e-12);
	assert_near(b->pat.trans->m[3][0], 1, 1e-12);
	vec3 P = v3(0.3, 0.8, 0.52), N = unit(P);
	assert_vec_near(normal_perturb(obj_normal(&g, 0, 0), N, P), normal_perturb(obj_normal(&f, 0, 0), N, P),
			1e-12);
	fx_close(&g);
	fx_close(&f);
	free(buf);
}

static void slope_map__linear_and_constant_maps__keep_or_cancel_the_gradient(void **st)
{
	/* <0,1> to <1,1> is the identity cubic; a single entry is a constant
	 * height, so no slope at all */
	struct fixture f;
	(void)st;
	fx_open(&f, "plane { y, 0 normal { gradient x 0.75 } }\n"
		    "plane { y, 0 normal { gradient x 0.75 slope_map { [0 <0, 1>] [1 <1, 1>] } } }\n"
		    "plane { y, 0 normal { gradient x 0.75 slope_map { [0.5 <0.5, 0>] } } }\n"
		    "plane { y, 0 normal { gradient x 0.75 slope_map { [0 <0, 0>] [1 <1, 0>] } } }\n");
	vec3 P = v3(0.4, 0, 0.3), N = v3(0, 1, 0);
	vec3 plain = normal_perturb(obj_normal(&f, 0, 0), N, P);
	assert_true(fabs(plain.x) > 0.05);
	assert_vec_near(normal_perturb(obj_normal(&f, 1, 0), N, P), plain, 1e-12);
	/* (the 9-digit pyramid sums to zero within ~1e-9) */
	assert_vec_near(normal_perturb(obj_normal(&f, 2, 0), N, P), N, 2e-8);
	/* smoothstep 3t^2 - 2t^3 has slope 6t(1-t) = 1.44 at 0.4; the
	 * pyramid's finite difference is off by O(accuracy) */
	vec3 s = normal_perturb(obj_normal(&f, 3, 0), N, P);
	assert_near(s.x / s.y, 1.44 * plain.x / plain.y, 0.003);
	fx_close(&f);
}

static void default_normal__with_and_without_a_pattern__seeds_later_normals(void **st)
{
	struct fixture f;
	(void)st;
	fx_open(&f, "#default { normal { bumps 0.8 } }\n"
		    "sphere { 0, 1 }\n"
		    "#default { normal { bump_size 1.5 } }\n"
		    "sphere { 0, 1 normal { gradient x } }\n");
	const struct normal *a = scene_normal(&f, 0, 0);
	assert_non_null(a);
	assert_int_equal(a->kind, NRM_BUMPS);
	assert_near(a->amount, 0.8, 0);
	const struct normal *b = scene_normal(&f, 1, 0);
	assert_int_equal(b->kind, NRM_PATTERN);
	assert_near(b->amount, 1.5, 0);
	fx_close(&f);
}

static void normal_map__between_two_entries__blends_their_normals_by_the_value(void **st)
{
	/* gradient x is 0.4 at x = 0.4: 0.6 of the flat entry, 0.4 of the
	 * sloped one, then normalized */
	struct fixture f;
	(void)st;
	fx_open(&f, "plane { y, 0 normal { gradient x normal_map { [0 bumps 0] [1 gradient x 0.75] } } }\n"
		    "plane { y, 0 normal { gradient x 0.75 } }\n"
		    "plane { y, 0 normal { checker normal { dents } normal { waves 0.3 } } }\n");
	vec3 P = v3(0.4, 0, 0.3), N = v3(0, 1, 0);
	vec3 G = normal_perturb(obj_normal(&f, 1, 0), N, P);
	vec3 want = unit(v3_add(v3_scale(N, 0.6), v3_scale(G, 0.4)));
	assert_vec_near(normal_perturb(obj_normal(&f, 0, 0), N, P), want, 1e-12);
	const struct normal *c = scene_normal(&f, 2, 0);
	assert_int_equal(c->pat.kind, PAT_CHECKER);
	assert_int_equal(c->nmap, 2);
	assert_near(c->map[1].value, 1, 0);
	assert_int_equal(c->map[0].normal->kind, NRM_DENTS);
	assert_int_equal(c->map[1].normal->kind, NRM_WAVES);
	fx_close(&f);
}

static void average__weights__give_the_weighted_mean_of_the_entries(void **st)
{
	/* weights 3 and (left out) 1: (3 A + B) / 4, normalized */
	struct fixture f;
	(void)st;
	fx_open(&f, "global_settings { number_of_waves 3 }\n"
		    "plane { y, 0 normal { average normal_map { [3 gradient x 0.75] [bumps 0.5] } } }\n"
		    "plane { y, 0 normal { gradient x 0.75 } }\n"
		    "plane { y, 0 normal { bumps 0.5 } }\n"
		    "plane { y, 0 normal { waves 0.5 } }\n");
	vec3 P = v3(0.4, 0, 0.3), N = v3(0, 1, 0);
	vec3 A = normal_perturb(obj_normal(&f, 1, 0), N, P), B = normal_perturb(obj_normal(&f, 2, 0), N, P);
	vec3 want = unit(v3_add(v3_scale(A, 0.75), v3_scale(B, 0.25)));
	assert_vec_near(normal_perturb(obj_normal(&f, 0, 0), N, P), want, 1e-12);
	assert_near(scene_normal(&f, 0, 0)->map[1].value, 1, 0);
	assert_int_equal(obj_normal(&f, 3, 0)->nwaves, 3);
	fx_close(&f);
}

static void quilted__off_the_cell_centre__pushes_along_the_offset_by_the_quilt_cubic(void **st)
{
	/* offset 0.2 along x from the centre of a cell: (0.2^3 + 3 0.2 0.8^2
	 * + 3 0.2^2 0.8) / sqrt(3/4) times the offset; control0 0 and
	 * control1 0 leave only the cube */
	struct fixture f;
	(void)st;
	fx_open(&f, "plane { y, 0 normal { quilted 1 } }\n"
		    "plane { y, 0 normal { quilted 1 control0 0 control1 0 } }\n");
	vec3 P = v3(2.7, 0.5, -0.5), N = v3(0, 1, 0);
	double c = (0.008 + 3 * 0.2 * 0.64 + 3 * 0.04 * 0.8) * 1.154700538;
	assert_vec_near(normal_perturb(obj_normal(&f, 0, 0), N, P), unit(v3(0.2 * c, 1, 0)), 1e-12);
	c = 0.008 * 1.154700538;
	assert_vec_near(normal_perturb(obj_normal(&f, 1, 0), N, P), unit(v3(0.2 * c, 1, 0)), 1e-12);
	/* the centre of a cell is flat */
	assert_vec_near(normal_perturb(obj_normal(&f, 0, 0), N, v3(0.5, 0.5, 0.5)), N, 1e-15);
	fx_close(&f);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(parse__normal_in_texture__keeps_pattern_amount_and_defaults),
		cmocka_unit_test(parse__declared_normal_scaled_again__composes_transforms),
		cmocka_unit_test(parse__object_transform_after_texture__moves_the_normal),
		cmocka_unit_test(parse__layered_texture__each_layer_keeps_its_own_normal),
		cmocka_unit_test(parse__normal_without_a_pattern__is_an_error),
		cmocka_unit_test(perturb__zero_amount__returns_the_unit_normal),
		cmocka_unit_test(perturb__bumps__adds_amount_times_dnoise_and_normalizes),
		cmocka_unit_test(perturb__dents__scales_dnoise_by_noise_cubed),
		cmocka_unit_test(perturb__uniform_scale__samples_the_point_divided_by_the_scale),
		cmocka_unit_test(perturb__gradient_pattern__bends_against_the_slope_by_two_fifteenths),
		cmocka_unit_test(perturb__rotated_normal__rotates_the_perturbation),
		cmocka_unit_test(waves__sources__are_unit_and_frequencies_in_povrays_range),
		cmocka_unit_test(perturb__ripples__sums_cycloidal_waves_from_the_sources),
		cmocka_unit_test(export__normal__round_trips_through_the_parser),
		cmocka_unit_test(slope_map__linear_and_constant_maps__keep_or_cancel_the_gradient),
		cmocka_unit_test(default_normal__with_and_without_a_pattern__seeds_later_normals),
		cmocka_unit_test(normal_map__between_two_entries__blends_their_normals_by_the_value),
		cmocka_unit_test(average__weights__give_the_weighted_mean_of_the_entries),
		cmocka_unit_test(quilted__off_the_cell_centre__pushes_along_the_offset_by_the_quilt_cubic),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
