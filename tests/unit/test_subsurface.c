/* test_subsurface.c - subsurface light transport: the model's terms
 * (render/subsurface.h) against values derived on their own (the Fresnel
 * equations from Snell's law, the dipole's reflectance integrated over the
 * plane against its closed-form total, the albedo table as the inverse of
 * that total), and what the front end reads (global_settings mm_per_unit
 * and subsurface { }, finish { subsurface { } }) with its refusals. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "render/subsurface.h"
#include "strahl/scene.h"
#include "front_fixtures.h"

/* ---- the terms ---- */

static void fdr__pov_rays_approximation(void **state)
{
	(void)state;
	/* ((1 - 1/eta) + 3 (1 - 1/eta)^4.5) / 4, and eta^2 - eta^2.25 below 1,
	 * evaluated to 30 digits elsewhere */
	assert_near(sss_fdr(1.5), 0.0886791691591632015, 1e-15);
	assert_near(sss_fdr(1.45), 0.0814620087433483776, 1e-15);
	assert_near(sss_fdr(2.4), 0.2121597960285793539, 1e-15);
	assert_near(sss_fdr(0.8), 0.0347253702379674795, 1e-15);
	assert_near(sss_fdr(1.0), 0, 0);
}

/* the Fresnel transmittance from Snell's law and the s and p reflectances */
static double snell_t(double ci, double eta)
{
	double si = sqrt(1 - ci * ci), st = si / eta;
	if (st >= 1)
		return 0;
	double ct = sqrt(1 - st * st);
	double rs = (ci - eta * ct) / (ci + eta * ct);
	double rp = (ct - eta * ci) / (ct + eta * ci);
	return 1 - 0.5 * (rs * rs + rp * rp);
}

static void fresnel__matches_snell(void **state)
{
	(void)state;
	const double etas[] = { 1.1, 1.33, 1.5, 2.4 };
	for (int e = 0; e < 4; e++)
		for (int i = 0; i <= 20; i++) {
			double ci = 0.02 + 0.049 * i;
			assert_near(sss_fresnel_t(ci, etas[e]), snell_t(ci, etas[e]), 1e-12);
		}
	/* normal incidence: 1 - ((eta - 1) / (eta + 1))^2 */
	assert_near(sss_fresnel_t(1, 1.5), 0.96, 1e-14);
	/* from the denser side past the critical angle: POV-Ray's 1 */
	assert_near(sss_fresnel_t(0.1, 1 / 1.5), 1, 0);
	assert_near(sss_fresnel_t(0.9, 1 / 1.5), snell_t(0.9, 1 / 1.5), 1e-12);
}

/* Rd(r) 2 pi r dr from r = 0 to far out, by Simpson's rule in log r */
static double dipole_total(double sps, double sa, double A)
{
	double lo = log(1e-7), hi = log(200 / sqrt(3 * sa * (sps + sa)) + 200 / (sps + sa));
	int n = 40000;
	double h = (hi - lo) / n, s = 0;
	for (int i = 0; i <= n; i++) {
		double r = exp(lo + i * h);
		double f = sss_dipole(sps, sa, A, r * r) * 2 * M_PI * r * r; /* dr = r du */
		s += f * (i == 0 || i == n ? 1 : i % 2 ? 4 : 2);
	}
	return s * h / 3;
}

static void dipole__integrates_to_the_total_reflectance(void **state)
{
	(void)state;
	/* Jensen et al.: the dipole's reflectance over the plane is
	 * alpha'/2 (1 + exp(-4/3 A sqrt(3 (1 - alpha')))) exp(-sqrt(3 (1 - alpha'))) */
	const double alb[] = { 0.3, 0.7, 0.95, 0.999 };
	const double ior[] = { 1.3, 1.5 };
	for (int i = 0; i < 4; i++)
		for (int k = 0; k < 2; k++) {
			double F = sss_fdr(ior[k]), A = (1 + F) / (1 - F);
			double sps = 2.5, spt = sps / alb[i];
			double want = sss_rd_total(A, alb[i]);
			assert_near(dipole_total(sps, spt - sps, A), want, 1e-6 * want + 1e-12);
			/* the scale does not matter: a tenfold coefficient, the same total */
			assert_near(dipole_total(10 * sps, 10 * (spt - sps), A), want, 1e-6 * want + 1e-12);
		}
	/* one value by hand: alpha' = 0.5, A = 1: sqrt(1.5) = 1.22474487,
	 * 0.25 (1 + exp(-1.63299316)) exp(-1.22474487) */
	assert_near(sss_rd_total(1, 0.5), 0.25 * (1 + 0.195344002) * 0.293832656, 1e-9);
	assert_near(sss_rd_total(3, 1), 1, 1e-15);
	assert_near(sss_rd_total(3, 0), 0, 0);
}

static void albedo__inverts_the_total_reflectance(void **state)
{
	(void)state;
	const double ior[] = { 1.0, 1.45, 1.5 };
	for (int k = 0; k < 3; k++) {
		double F = sss_fdr(ior[k]), A = (1 + F) / (1 - F);
		for (int i = 1; i < 100; i++) {
			double rd = i / 100.0, a = sss_reduced_albedo(ior[k], rd);
			assert_true(a > 0 && a < 1);
			/* on the table's steps: single precision (the total is
			 * steep near an albedo of 1) */
			assert_near(sss_rd_total(A, a), rd, 1e-5);
		}
		/* between the steps, the line between two of them */
		double a0 = sss_reduced_albedo(ior[k], 0.48), a1 = sss_reduced_albedo(ior[k], 0.49);
		assert_near(sss_reduced_albedo(ior[k], 0.4825), 0.75 * a0 + 0.25 * a1, 1e-12);
		assert_near(sss_rd_total(A, sss_reduced_albedo(ior[k], 0.4825)), 0.4825, 2e-4);
		assert_near(sss_reduced_albedo(ior[k], 0), 0, 0);
		assert_near(sss_reduced_albedo(ior[k], 1), 1, 0);
		assert_near(sss_reduced_albedo(ior[k], 7), 1, 0); /* clamped */
	}
	/* it grows with the reflectance */
	double prev = 0;
	for (int i = 1; i <= 100; i++) {
		double a = sss_reduced_albedo(1.5, i / 100.0);
		assert_true(a > prev);
		prev = a;
	}
}

static void refract__snells_law(void **state)
{
	(void)state;
	vec3 n = v3(0, 1, 0), out;
	double s = sin(0.6), c = cos(0.6);
	vec3 v = v3(s, -c, 0);
	assert_true(sss_refract(v, n, 1 / 1.5, &out));
	assert_near(out.x, s / 1.5, 1e-14);
	assert_true(out.y < 0);
	assert_near(v3_len(out), 1, 1e-14);
	/* the normal's side does not matter */
	vec3 out2;
	assert_true(sss_refract(v, v3(0, -1, 0), 1 / 1.5, &out2));
	assert_near(out2.x, out.x, 1e-15);
	assert_near(out2.y, out.y, 1e-15);
	/* out of the dense side past the critical angle (asin(1/1.5) = 0.7297) */
	vec3 w = v3(sin(0.8), cos(0.8), 0);
	assert_false(sss_refract(w, n, 1.5, &out));
	w = v3(sin(0.7), cos(0.7), 0);
	assert_true(sss_refract(w, n, 1.5, &out));
	assert_near(out.x, 1.5 * sin(0.7), 1e-14);
}

/* ---- the front end ---- */

static const struct finish *first_finish(const struct fx_run *x)
{
	return x->r.scene->objects[0]->texture->layers[0].finish;
}

static void settings__defaults_and_reading(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "sphere { 0, 1 }");
	assert_true(x.ok);
	const struct sss_settings *g = &x.r.scene->sss;
	assert_false(g->on);
	assert_near(g->mm_per_unit, 10, 0);
	assert_int_equal(g->samples_diffuse, 50);
	assert_int_equal(g->samples_single, 50);
	fx_release(&x);
	fx_compile(&x, "global_settings { mm_per_unit 40 subsurface { samples 400, 40 radiosity off } }\n"
		       "sphere { 0, 1 finish { subsurface { translucency <5, 3, 1> * 0.5 anisotropy 0.2 } } }");
	assert_true(x.ok);
	g = &x.r.scene->sss;
	assert_true(g->on);
	assert_near(g->mm_per_unit, 40, 0);
	assert_int_equal(g->samples_diffuse, 400);
	assert_int_equal(g->samples_single, 40);
	const struct finish *f = first_finish(&x);
	assert_true(f->sss);
	assert_near(f->sss_translucency[0], 2.5, 0);
	assert_near(f->sss_translucency[1], 1.5, 0);
	assert_near(f->sss_translucency[2], 0.5, 0);
	assert_near(f->sss_anisotropy[1], 0.2, 0);
	fx_release(&x);
	/* samples without the comma; a float translucency; a declared finish */
	fx_compile(&x, "global_settings { subsurface { samples 9 3 } }\n"
		       "#declare F = finish { subsurface { translucency 0.25 } }\n"
		       "sphere { 0, 1 finish { F diffuse 0.8 } }");
	assert_true(x.ok);
	assert_int_equal(x.r.scene->sss.samples_diffuse, 9);
	assert_int_equal(x.r.scene->sss.samples_single, 3);
	f = first_finish(&x);
	assert_true(f->sss);
	assert_near(f->sss_translucency[2], 0.25, 0);
	assert_near(f->diffuse, 0.8, 0);
	fx_release(&x);
	/* a finish without it */
	fx_compile(&x, "sphere { 0, 1 finish { diffuse 0.8 } }");
	assert_true(x.ok);
	assert_false(first_finish(&x)->sss);
	fx_release(&x);
}

static void settings__refusals(void **state)
{
	static const struct { const char *text, *msg; } bad[] = {
		{ "global_settings { subsurface { radiosity on } }",
		  "'radiosity on' in subsurface is not supported by strahl" },
		{ "global_settings { mm_per_unit 0 }", "mm_per_unit must be more than 0" },
		{ "global_settings { subsurface { samples 1e9, 1 } }", "more than strahl's limit" },
		{ "global_settings { subsurface { count 3 } }", "'samples', 'radiosity' or '}'" },
		{ "sphere { 0, 1 finish { subsurface { translucency <1, 0, 1> } } }",
		  "subsurface translucency must be more than 0 in every channel" },
		{ "sphere { 0, 1 finish { subsurface { } } }", "subsurface without a translucency" },
		{ "sphere { 0, 1 finish { subsurface { ior 1 } } }", "'translucency', 'anisotropy' or '}'" },
	};
	(void)state;
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		struct fx_run x;
		fx_compile(&x, bad[i].text);
		if (x.ok || !fx_contains(&x, bad[i].msg) || !fx_contains(&x, "t.scene:1:"))
			fprintf(stderr, "%s:\n%s\n", bad[i].text, x.out);
		assert_false(x.ok);
		assert_true(fx_contains(&x, bad[i].msg));
		assert_true(fx_contains(&x, "t.scene:1:"));
		fx_release(&x);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(fdr__pov_rays_approximation),
		cmocka_unit_test(fresnel__matches_snell),
		cmocka_unit_test(dipole__integrates_to_the_total_reflectance),
		cmocka_unit_test(albedo__inverts_the_total_reflectance),
		cmocka_unit_test(refract__snells_law),
		cmocka_unit_test(settings__defaults_and_reading),
		cmocka_unit_test(settings__refusals),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
