/* test_radiosity.c - radiosity: the settings global_settings { radiosity }
 * reads (POV-Ray 3.7's defaults, every knob, rad_def.inc's presets through
 * its macro), importance through #default, objects and CSG into the render
 * form, no_radiosity, and the sample cache's reuse rules. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "lower/rform.h"
#include "render/radiosity.h"
#include "strahl/lower.h"
#include "strahl/scene.h"
#include "front_fixtures.h"

static void settings__defaults_are_pov_rays(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "global_settings { radiosity { } } sphere { 0, 1 }");
	assert_true(x.ok);
	const struct rad_settings *r = &x.r.scene->radiosity;
	assert_true(r->on);
	assert_int_equal(r->count, 35);
	assert_int_equal(r->pool, 1600);
	assert_near(r->error_bound, 1.8, 0);
	assert_near(r->low_error_factor, 0.5, 0);
	assert_near(r->minimum_reuse, 0.015, 0);
	assert_near(r->maximum_reuse, 0.2, 0);
	assert_int_equal(r->nearest_count, 5);
	assert_int_equal(r->recursion_limit, 2);
	assert_near(r->pretrace_start, 0.08, 0);
	assert_near(r->pretrace_end, 0.04, 0);
	assert_near(r->adc_bailout, 0.01, 0);
	assert_near(r->brightness, 1, 0);
	assert_true(r->max_sample < 0);
	assert_false(r->normal);
	assert_false(r->always_sample);
	fx_release(&x);
	fx_compile(&x, "sphere { 0, 1 }");
	assert_false(x.r.scene->radiosity.on);
	fx_release(&x);
}

static void settings__every_knob_is_read(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "global_settings { radiosity { count 80, 400 error_bound 0.4 gray_threshold 0.25\n"
		       " low_error_factor 0.9 minimum_reuse 0.02 maximum_reuse 0.3 nearest_count 7\n"
		       " recursion_limit 3 max_sample 2 adc_bailout 0.005 normal on always_sample 1\n"
		       " pretrace_start 0.1 pretrace_end 0.01 brightness 1.5 media off subsurface off } }\n"
		       "sphere { 0, 1 }");
	assert_true(x.ok);
	const struct rad_settings *r = &x.r.scene->radiosity;
	assert_int_equal(r->count, 80);
	assert_int_equal(r->pool, 400);
	assert_near(r->error_bound, 0.4, 0);
	assert_near(r->gray_threshold, 0.25, 0);
	assert_near(r->low_error_factor, 0.9, 0);
	assert_near(r->minimum_reuse, 0.02, 0);
	assert_near(r->maximum_reuse, 0.3, 0);
	assert_int_equal(r->nearest_count, 7);
	assert_int_equal(r->recursion_limit, 3);
	assert_near(r->max_sample, 2, 0);
	assert_near(r->adc_bailout, 0.005, 0);
	assert_true(r->normal);
	assert_true(r->always_sample);
	assert_near(r->pretrace_start, 0.1, 0);
	assert_near(r->pretrace_end, 0.01, 0);
	assert_near(r->brightness, 1.5, 0);
	fx_release(&x);
	/* count above 1600 widens the pool to itself */
	fx_compile(&x, "global_settings { radiosity { count 2000 } } sphere { 0, 1 }");
	assert_int_equal(x.r.scene->radiosity.pool, 2000);
	fx_release(&x);
	/* minimum_reuse left at its default is lowered to half maximum_reuse */
	fx_compile(&x, "global_settings { radiosity { maximum_reuse 0.02 } } sphere { 0, 1 }");
	assert_true(x.ok);
	assert_near(x.r.scene->radiosity.minimum_reuse, 0.01, 1e-15);
	assert_true(fx_contains(&x, "minimum_reuse lowered to 0.01"));
	fx_release(&x);
}

static void settings__rad_def_presets_parse(void **state)
{
	static const char *const dirs[] = { "/usr/share/povray-3.7/include" };
	static const struct { const char *name; int count, nearest, limit; } want[] = {
		{ "Radiosity_Default", 35, 5, 2 }, { "Radiosity_Debug", 10, 1, 1 },
		{ "Radiosity_Fast", 80, 5, 1 },    { "Radiosity_Normal", 200, 7, 1 },
		{ "Radiosity_2Bounce", 200, 7, 2 }, { "Radiosity_Final", 800, 9, 1 },
		{ "Radiosity_OutdoorLQ", 80, 4, 1 }, { "Radiosity_OutdoorHQ", 500, 7, 1 },
		{ "Radiosity_OutdoorLight", 50, 4, 1 }, { "Radiosity_IndoorLQ", 80, 5, 2 },
		{ "Radiosity_IndoorHQ", 400, 8, 3 },
	};
	FILE *f = fopen("/usr/share/povray-3.7/include/rad_def.inc", "r");
	(void)state;
	if (!f)
		skip();
	fclose(f);
	for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
		char text[256];
		struct fx_run x;
		struct compile_opts o;
		compile_opts_default(&o);
		o.include_dirs = dirs;
		o.ninclude_dirs = 1;
		snprintf(text, sizeof text,
			 "#include \"rad_def.inc\"\nglobal_settings { radiosity { Rad_Settings(%s, on, off) } }\n"
			 "sphere { 0, 1 }\n", want[i].name);
		fx_compile_opts(&x, &o, text);
		if (!x.ok)
			print_error("%s: %s\n", want[i].name, x.out);
		assert_true(x.ok);
		assert_int_equal(x.r.scene->radiosity.count, want[i].count);
		assert_int_equal(x.r.scene->radiosity.nearest_count, want[i].nearest);
		assert_int_equal(x.r.scene->radiosity.recursion_limit, want[i].limit);
		assert_true(x.r.scene->radiosity.normal);
		fx_release(&x);
	}
}

static void importance__default_objects_and_csg_members(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "#default { radiosity { importance 0.3 } }\n"
		       "global_settings { radiosity { } }\n"
		       "sphere { 0, 1 radiosity { importance 0.5 } }\n"
		       "intersection { sphere { 0, 1 } sphere { x, 1 radiosity { importance 0.8 } } radiosity { importance 0.6 } }\n"
		       "sphere { 2*x, 1 no_radiosity }\n"
		       "sphere { 4*x, 1 }\n");
	assert_true(x.ok);
	assert_near(x.r.scene->radiosity.importance, 0.3, 1e-7);
	assert_true(x.r.scene->radiosity.any_importance);
	struct rform *rf = lower_scene(x.r.scene, 1);
	assert_non_null(rf);
	assert_true(rf->rad.on);
	assert_int_equal(rf->nobj, 4);
	assert_near(rf->obj[0]->importance, 0.5, 1e-7);
	assert_int_equal(rf->obj[1]->kind, SHAPE_INTERSECTION);
	assert_near(rf->obj[1]->g.csg.child[0]->importance, 0.6, 1e-7);
	assert_near(rf->obj[1]->g.csg.child[1]->importance, 0.8, 1e-7);
	assert_true(rf->obj[2]->flags & OBJ_NO_RADIOSITY);
	assert_near(rf->obj[3]->importance, 0, 0); /* the default's */
	lower_free(rf);
	fx_release(&x);
}

static struct rad_sample sample_at(vec3 P, vec3 N, double hm)
{
	struct rad_sample s;
	memset(&s, 0, sizeof s);
	s.P = P;
	s.N = N;
	s.hm = hm;
	s.nearest = INFINITY;
	s.quality = 1;
	s.illum[0] = 1;
	s.illum[1] = 0.5;
	s.illum[2] = 0.25;
	return s;
}

static void cache__reuse_by_distance_normal_and_depth(void **state)
{
	struct rad_cache k;
	(void)state;
	memset(&k, 0, sizeof k);
	rad_cache_clear(&k);
	struct rad_sample s = sample_at(v3(0, 0, 0), v3(0, 1, 0), 1.0);
	rad_cache_add(&k, &s, 2.0);
	double sum[3] = { 0, 0, 0 };
	/* at the sample itself: full weight, its value */
	double w = rad_cache_find(&k, v3(0, 0, 0), v3(0, 1, 0), 0, 1.0, false, sum);
	assert_near(w, 1, 1e-12);
	assert_near(sum[1], 0.5, 1e-12);
	/* half the error bound away: linear weight 1/2 */
	sum[0] = sum[1] = sum[2] = 0;
	w = rad_cache_find(&k, v3(0.5, 0, 0), v3(0, 1, 0), 0, 1.0, false, sum);
	assert_near(w, 0.5, 1e-12);
	/* the final pass's smooth weight at t = 1/2 */
	w = rad_cache_find(&k, v3(0.5, 0, 0), v3(0, 1, 0), 0, 1.0, true, sum);
	assert_near(w, 0.5, 1e-12);
	w = rad_cache_find(&k, v3(0.25, 0, 0), v3(0, 1, 0), 0, 1.0, true, sum);
	assert_near(w, 0.875, 1e-12);
	/* beyond the bound, a turned normal, another depth: nothing */
	assert_near(rad_cache_find(&k, v3(1.01, 0, 0), v3(0, 1, 0), 0, 1.0, false, sum), 0, 0);
	assert_near(rad_cache_find(&k, v3(0, 0, 0), v3(1, 0, 0), 0, 1.0, false, sum), 0, 0);
	assert_near(rad_cache_find(&k, v3(0, 0, 0), v3(0, 1, 0), 1, 1.0, false, sum), 0, 0);
	/* a sample well in front of the point (the point lies below the
	 * sample's surface) is not reused; a point above it is */
	assert_near(rad_cache_find(&k, v3(0, -0.5, 0), v3(0, 1, 0), 0, 1.0, false, sum), 0, 0);
	assert_near(rad_cache_find(&k, v3(0, 0.5, 0), v3(0, 1, 0), 0, 1.0, false, sum), 0.5, 1e-12);
	/* many samples: every one found across cell borders */
	for (int i = 0; i < 1000; i++) {
		struct rad_sample t = sample_at(v3(0.001 * i - 0.5, 0, 0.3), v3(0, 1, 0), 0.01);
		rad_cache_add(&k, &t, 0.02);
	}
	w = rad_cache_find(&k, v3(0.0005, 0, 0.3), v3(0, 1, 0), 0, 2.0, false, sum);
	/* the first sample (0.3 away, reach 2) weighs 1 - 0.3/2; the samples
	 * within 0.02 of the point 1 - d/0.02 each */
	double want = 0.85;
	for (int i = 0; i < 1000; i++) {
		double d = fabs(0.001 * i - 0.5 - 0.0005);
		if (d < 0.02)
			want += 1 - d / 0.02;
	}
	assert_near(w, want, 1e-6); /* the first is sqrt(0.3^2 + 0.0005^2) away */
	rad_cache_free(&k);
}

/* a fixed pseudo-random sequence in [0, 1) */
static double next01(uint64_t *st)
{
	*st = *st * 6364136223846793005ull + 1442695040888963407ull;
	return (double)(*st >> 11) * (1.0 / 9007199254740992.0);
}

/* the grid's look-up finds what a look at every sample finds: samples of
 * many reaches on two walls and a floor, queried with bounds below the
 * filing radius (the final pass), at it (the pretrace's extra), on both
 * depths */
static void cache__grid_finds_every_reusable_sample(void **state)
{
	(void)state;
	enum { NS = 600 };
	struct rad_cache all, one[NS];
	memset(&all, 0, sizeof all);
	rad_cache_clear(&all);
	uint64_t st = 12345;
	double radius_factor = 0.75;
	for (int i = 0; i < NS; i++) {
		int wall = i % 3;
		double u = next01(&st) * 4 - 2, v = next01(&st) * 3;
		vec3 P = wall == 0 ? v3(u, 0, v) : wall == 1 ? v3(-2, v, u) : v3(u, v, 2);
		vec3 N = wall == 0 ? v3(0, 1, 0) : wall == 1 ? v3(1, 0, 0) : v3(0, 0, -1);
		struct rad_sample s = sample_at(P, N, 0.01 + 0.5 * next01(&st) * next01(&st));
		s.depth = i % 2;
		s.near_dir = v3_norm(v3(next01(&st) - 0.5, next01(&st), next01(&st) - 0.5));
		s.nearest = s.hm * (0.3 + next01(&st));
		s.illum[0] = next01(&st);
		rad_cache_add(&all, &s, s.hm * radius_factor * (1 + s.depth));
		memset(&one[i], 0, sizeof one[i]);
		rad_cache_clear(&one[i]);
		rad_cache_add(&one[i], &s, s.hm * radius_factor * (1 + s.depth));
	}
	int found = 0;
	for (int q = 0; q < 400; q++) {
		int wall = q % 3, depth = (q / 3) % 2;
		double u = next01(&st) * 4 - 2, v = next01(&st) * 3;
		vec3 P = wall == 0 ? v3(u, 0, v) : wall == 1 ? v3(-2, v, u) : v3(u, v, 2);
		vec3 N = wall == 0 ? v3(0, 1, 0) : wall == 1 ? v3(1, 0, 0) : v3(0, 0, -1);
		double eb = (q % 4 == 0 ? 0.75 : q % 4 == 1 ? 0.5 : 0.25) * (1 + depth);
		bool smooth = q % 2;
		double sum[3] = { 0, 0, 0 }, want[3] = { 0, 0, 0 }, wsum = 0;
		double w = rad_cache_find(&all, P, N, depth, eb, smooth, sum);
		for (int i = 0; i < NS; i++)
			wsum += rad_cache_find(&one[i], P, N, depth, eb, smooth, want);
		assert_near(w, wsum, 1e-9);
		assert_near(sum[0], want[0], 1e-9);
		found += wsum > 0;
	}
	assert_true(found > 100); /* the test looks at reuse, not only at misses */
	for (int i = 0; i < NS; i++)
		rad_cache_free(&one[i]);
	rad_cache_free(&all);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(settings__defaults_are_pov_rays),
		cmocka_unit_test(settings__every_knob_is_read),
		cmocka_unit_test(settings__rad_def_presets_parse),
		cmocka_unit_test(importance__default_objects_and_csg_members),
		cmocka_unit_test(cache__reuse_by_distance_normal_and_depth),
		cmocka_unit_test(cache__grid_finds_every_reusable_sample),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
