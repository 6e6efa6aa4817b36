/* test_noise.c - POV-Ray's lattice noise, turbulence and the noise-based
 * patterns (bozo, granite, agate, wood, marble ...), against values read
 * from POV-Ray 3.7 renders (16-bit linear output, so 1/65535 apart). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "lower/rform.h"
#include "render/tables.h"
#include "strahl/lower.h"
#include "render/noise.h"
#include "render/pigment.h"
#include "front_fixtures.h"

/* one 16-bit step of POV-Ray's output, plus its rounding */
#define Q16 (1.0 / 65535.0)

static const vec3 PTS[3] = { { 0.3, 0.7, 1.9 }, { -2.25, 3.5, -0.8 }, { 12.6, -7.1, 100.3 } };

static void noise_value__povray_points__match_povray_bozo(void **st)
{
	/* bozo with a black-white map and ramp wave is the noise itself */
	static const double want[3] = { 24063, 28945, 31579 };
	(void)st;
	render_tables_init(true);
	for (int i = 0; i < 3; i++)
		assert_near(noise_value(PTS[i], 2), want[i] / 65535.0, Q16);
}

static void noise_value__generator_3__matches_povray_perlin_noise(void **st)
{
	static const double want[3] = { 34411, 50519, 24387 };
	(void)st;
	render_tables_init(true);
	for (int i = 0; i < 3; i++)
		assert_near(noise_value(PTS[i], 3), want[i] / 65535.0, Q16);
}

static void pattern_rand__first_draws__are_mt19937_default_seed_over_2_32(void **st)
{
	(void)st;
	render_tables_init(true);
	/* mt19937 seeded 5489: 3499211612, 581869302, ... (the standard's
	 * reference output); the 10000th draw is 4123659995 */
	assert_near(noise_pattern_rand(0), 3499211612.0 / 4294967296.0, 0);
	assert_near(noise_pattern_rand(1), 581869302.0 / 4294967296.0, 0);
	assert_near(noise_pattern_rand(9999), 4123659995.0 / 4294967296.0, 0);
	assert_near(noise_pattern_rand(32768), noise_pattern_rand(0), 0);
}

static void noise_value__lattice_point__is_one_corner_term(void **st)
{
	/* at an integer point every smoothstep weight but one corner's is 0,
	 * and that corner's linear part reduces to its constant */
	(void)st;
	render_tables_init(true);
	for (int p = -3; p < 4; p++) {
		double v = noise_value(v3(p, 2 * p + 1, 7 - p), 2);
		bool found = false;
		for (int k = 0; k < 256 && !found; k++)
			found = fabs(v - (0.5 * noise_rtable[k] + 1.05242) * 0.48985582) < 1e-15;
		assert_true(found);
	}
}

static void noise_value__many_points__stay_within_0_1_and_vary(void **st)
{
	double lo = 1, hi = 0;
	(void)st;
	render_tables_init(true);
	for (int i = 0; i < 2000; i++) {
		vec3 p = v3(i * 0.173 - 150, sin(i) * 40, i * -0.0371);
		double a = noise_value(p, 2), b = noise_value(p, 1);
		assert_true(a >= 0 && a <= 1 && b >= 0 && b <= 1);
		lo = fmin(lo, a);
		hi = fmax(hi, a);
	}
	assert_true(lo < 0.2 && hi > 0.8);
}

static void noise_value__generators_1_and_2__differ_by_their_range_mapping(void **st)
{
	/* same raw sum s: gen 1 gives s + 0.5, gen 2 (s + 1.05242) 0.48985582 */
	vec3 p = v3(0.41, 1.3, -2.7);
	(void)st;
	render_tables_init(true);
	double s = noise_value(p, 1) - 0.5;
	assert_near(noise_value(p, 2), (s + 1.05242) * 0.48985582, 1e-14);
}

static void turbulence__one_octave__is_the_clipped_first_term(void **st)
{
	struct noise_turb t = { 1, 0.5, 2.0 };
	vec3 p = v3(3.3, -1.2, 0.6);
	(void)st;
	render_tables_init(true);
	double n = 2 * noise_value(p, 2) - 0.5;
	n = n < 0 ? 0 : n > 1 ? 1 : n;
	assert_near(noise_turbulence(p, &t, 2), n, 0);
	vec3 d = noise_dturbulence(p, &t), e = noise_dvec(p);
	assert_near(d.x, e.x, 0);
	assert_near(d.y, e.y, 0);
	assert_near(d.z, e.z, 0);
}

static void dturbulence__two_octaves__adds_omega_times_the_scaled_noise(void **st)
{
	struct noise_turb t = { 2, 0.3, 2.5 };
	vec3 p = v3(-0.7, 2.2, 5.1);
	(void)st;
	render_tables_init(true);
	vec3 d = noise_dturbulence(p, &t), a = noise_dvec(p), b = noise_dvec(v3_scale(p, 2.5));
	assert_near(d.y, a.y + 0.3 * b.y, 1e-15);
	assert_true(fabs(b.y) > 1e-6);
}

/* The lowered pigment of the first object of a one-plane scene. */
struct lowered {
	struct fx_run x;
	struct rform *rf;
	const struct rpig *pig;
};

static void lower_pigment(struct lowered *L, const char *pigment)
{
	char text[1024];
	snprintf(text, sizeof text,
		 "#version 3.7;\ncamera { location <1,2,3> look_at 0 }\n"
		 "plane { y, 0 pigment { %s } }\n", pigment);
	fx_compile(&L->x, text);
	if (!L->x.ok)
		fprintf(stderr, "%s\n", L->x.out);
	assert_true(L->x.ok);
	L->rf = lower_scene(L->x.r.scene, 1);
	assert_true(L->rf->nobj == 1);
	L->pig = L->rf->obj[0]->tex->layers[0].pig;
}

static void lowered_free(struct lowered *L)
{
	lower_free(L->rf);
	fx_release(&L->x);
}

/* the pattern value at the world point P (the render form is centred on
 * the camera) */
static double value_at(const struct lowered *L, vec3 P)
{
	return pig_value(L->pig, v3_sub(P, L->rf->origin));
}

static void patterns__povray_points__match_povray(void **st)
{
	static const struct {
		const char *pig;
		double want[3];
	} cases[] = {
		{ "granite", { 14223, 35885, 15421 } },
		{ "agate", { 46566, 836, 38369 } },
		{ "wood turbulence 0.3", { 19028, 55159, 16837 } },
		{ "marble turbulence 0.7", { 24299, 13020, 30152 } },
		{ "wrinkles", { 24781, 20794, 30073 } },
		{ "crackle", { 3034, 16608, 590 } },
	};
	(void)st;
	for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
		struct lowered L;
		lower_pigment(&L, cases[c].pig);
		for (int i = 0; i < 3; i++)
			assert_near(value_at(&L, PTS[i]), cases[c].want[i] / 65535.0, Q16);
		lowered_free(&L);
	}
}

static void wood__no_turbulence__is_triangle_wave_of_axis_distance(void **st)
{
	struct lowered L;
	(void)st;
	lower_pigment(&L, "wood");
	/* distance 0.25 from the z axis: triangle wave 0.5; 0.5: 1.0; 1.5
	 * wraps by POV-Ray's 1.00001 to 0.49999, so 0.99998 */
	assert_near(value_at(&L, v3(0.15, 0.2, 9)), 0.5, 1e-12);
	assert_near(value_at(&L, v3(0.3, 0.4, -4)), 1.0, 1e-12);
	assert_near(value_at(&L, v3(0.9, 1.2, -4)), 0.99998, 1e-12);
	lowered_free(&L);
}

static void onion_and_leopard__match_their_closed_forms(void **st)
{
	struct lowered L;
	(void)st;
	lower_pigment(&L, "onion");
	assert_near(value_at(&L, v3(1.2, 1.6, 0)), 0.0 + fmod(2.0, 1.0), 1e-12);
	assert_near(value_at(&L, v3(0.3, 0.4, 0)), 0.5, 1e-12);
	lowered_free(&L);
	lower_pigment(&L, "leopard");
	double s = (sin(0.5) + sin(1.0) + sin(-0.2)) / 3;
	assert_near(value_at(&L, v3(0.5, 1.0, -0.2)), s * s, 1e-12);
	lowered_free(&L);
}

static void turbulence__on_a_gradient__moves_the_pattern(void **st)
{
	struct lowered a, b;
	(void)st;
	lower_pigment(&a, "gradient x");
	lower_pigment(&b, "gradient x turbulence 0.5");
	vec3 P = v3(0.37, 0.2, 0.9);
	assert_near(value_at(&a, P), 0.37, 1e-12);
	assert_true(fabs(value_at(&b, P) - 0.37) > 1e-3);
	assert_true(b.pig->octaves == 6 && b.pig->omega == 0.5 && b.pig->lambda == 2.0);
	lowered_free(&a);
	lowered_free(&b);
}

static void bozo__default_map__is_povrays_white_green_blue_red(void **st)
{
	struct lowered L;
	(void)st;
	lower_pigment(&L, "bozo");
	assert_true(L.pig->nmap == 6);
	struct colour c = pig_map(L.pig, 0.3, v3(0, 0, 0));
	assert_near(c.r + c.g + c.b, 3, 0);
	c = pig_map(L.pig, 0.5, v3(0, 0, 0));
	assert_true(c.r == 0 && c.g == 1 && c.b == 0);
	c = pig_map(L.pig, 0.9, v3(0, 0, 0));
	assert_true(c.r == 1 && c.g == 0 && c.b == 0);
	lowered_free(&L);
}

static void pigment_modifiers__octaves_clamped_and_agate_turb_only_on_agate(void **st)
{
	struct fx_run x;
	(void)st;
	fx_compile(&x, "plane { y, 0 pigment { bozo octaves 40 } }");
	assert_true(x.ok);
	assert_true(x.r.scene->objects[0]->texture->layers[0].pigment->octaves == 10);
	fx_release(&x);
	fx_compile(&x, "plane { y, 0 pigment { bozo agate_turb 2 } }");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "agate_turb"));
	fx_release(&x);
	fx_compile(&x, "plane { y, 0 pigment { agate agate_turb 0.25 } }");
	assert_true(x.ok);
	assert_near(x.r.scene->objects[0]->texture->layers[0].pigment->agate_turb, 0.25, 0);
	fx_release(&x);
}

static void radial_boxed_spherical__match_their_closed_forms(void **st)
{
	struct lowered L;
	(void)st;
	lower_pigment(&L, "radial");
	/* 0.25 + (atan2(x, z) + pi) / 2pi; near the y axis 0.25 */
	assert_near(value_at(&L, v3(1, 5, 1)), 0.25 + (M_PI / 4 + M_PI) / (2 * M_PI), 1e-12);
	assert_near(value_at(&L, v3(0.0005, 3, -0.0005)), 0.25, 0);
	lowered_free(&L);
	lower_pigment(&L, "boxed");
	assert_near(value_at(&L, v3(0.2, -0.6, 0.1)), 0.4, 1e-12);
	assert_near(value_at(&L, v3(2, 0, 0)), 0, 0);
	lowered_free(&L);
	lower_pigment(&L, "spherical");
	assert_near(value_at(&L, v3(0.3, 0.4, 0)), 0.5, 1e-12);
	lowered_free(&L);
}

static void hexagon__three_colours__tile_the_xz_plane(void **st)
{
	struct lowered L;
	(void)st;
	lower_pigment(&L, "hexagon");
	assert_true(L.pig->nmap == 3);
	/* the hexagon around the origin takes the first colour; moving one
	 * hexagon width along x (sqrt 3 ... here 1.5 along x, 0.866 along z)
	 * reaches the others */
	assert_near(value_at(&L, v3(0.1, 0, 0.1)), 0, 0);
	double a = value_at(&L, v3(1.5, 0, 0.866025404)), b = value_at(&L, v3(1.5, 0, -0.866025404));
	assert_true(a != 0 && b != 0 && a != b);
	lowered_free(&L);
}

static void pigment_map__entries__are_pigments_moved_with_the_outer_transform(void **st)
{
	struct fx_run x;
	(void)st;
	fx_compile(&x, "#declare P = pigment { bozo }\n"
		       "plane { y, 0 pigment { gradient x pigment_map { [0 rgb 1] [1 P scale 2] } scale 3 } }");
	assert_true(x.ok);
	const struct pigment *p = x.r.scene->objects[0]->texture->layers[0].pigment;
	assert_true(p->map && p->map->n == 2);
	assert_true(p->map->e[0].pigment && p->map->e[0].pigment->kind == PAT_SOLID);
	const struct pigment *q = p->map->e[1].pigment;
	assert_true(q && q->kind == PAT_BOZO && q->trans);
	/* the entry's own scale 2, then the outer scale 3 */
	assert_near(q->trans->m[0][0], 6, 1e-12);
	assert_near(p->trans->m[0][0], 3, 1e-12);
	fx_release(&x);
	fx_compile(&x, "plane { y, 0 pigment { checker pigment_map { [0 rgb 1] } } }");
	assert_false(x.ok);
	fx_release(&x);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(noise_value__povray_points__match_povray_bozo),
		cmocka_unit_test(noise_value__generator_3__matches_povray_perlin_noise),
		cmocka_unit_test(noise_value__lattice_point__is_one_corner_term),
		cmocka_unit_test(pattern_rand__first_draws__are_mt19937_default_seed_over_2_32),
		cmocka_unit_test(noise_value__many_points__stay_within_0_1_and_vary),
		cmocka_unit_test(noise_value__generators_1_and_2__differ_by_their_range_mapping),
		cmocka_unit_test(turbulence__one_octave__is_the_clipped_first_term),
		cmocka_unit_test(dturbulence__two_octaves__adds_omega_times_the_scaled_noise),
		cmocka_unit_test(patterns__povray_points__match_povray),
		cmocka_unit_test(wood__no_turbulence__is_triangle_wave_of_axis_distance),
		cmocka_unit_test(onion_and_leopard__match_their_closed_forms),
		cmocka_unit_test(turbulence__on_a_gradient__moves_the_pattern),
		cmocka_unit_test(bozo__default_map__is_povrays_white_green_blue_red),
		cmocka_unit_test(pigment_modifiers__octaves_clamped_and_agate_turb_only_on_agate),
		cmocka_unit_test(pigment_map__entries__are_pigments_moved_with_the_outer_transform),
		cmocka_unit_test(radial_boxed_spherical__match_their_closed_forms),
		cmocka_unit_test(hexagon__three_colours__tile_the_xz_plane),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
