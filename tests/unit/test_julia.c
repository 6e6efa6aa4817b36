/* test_julia.c - julia_fractal (src/render/julia.c): the complex functions
 * against C99's <complex.h> away from their branch cuts, the hypercomplex
 * product and inverse, the duplex form reducing to the complex function on
 * the complex plane, the quaternion square and cube, and the ray march on
 * a set whose surface is known (c = 0: the unit ball): its hit, its polish
 * to POV-Ray's tolerance, both crossings in CSG, the normal, the inside
 * test and POV-Ray's minimum depth of a hit (POV-Ray's
 * inverse functions may take other branches than C99's: checked through
 * the forward function). */
#include <complex.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "render/julia.h"

static struct julia_params params(enum julia_algebra a, enum julia_func f)
{
	struct julia_params p;
	memset(&p, 0, sizeof p);
	p.algebra = a;
	p.func = f;
	p.iter = 20;
	p.step = 1.0 / 20;
	p.slice[3] = 1;
	p.pwr[0] = 2.5;
	p.pwr[1] = -0.5;
	return p;
}

/* the bounding values lowering gives (lower_julia) */
static void bound_as_lowered(struct julia_params *p)
{
	if (p->algebra == JULIA_QUATERNION) {
		double R = 1.0 + sqrt(p->c[0] * p->c[0] + p->c[1] * p->c[1] + p->c[2] * p->c[2] + p->c[3] * p->c[3]) + 1e-7;
		p->radius = R > 2 ? 2 : R;
		p->exit2 = p->radius * p->radius + 1e-7;
	} else {
		p->radius = 4;
		p->exit2 = 16;
	}
}

static double complex reference(enum julia_func f, double complex z)
{
	switch (f) {
	case JF_EXP: return cexp(z);
	case JF_LN: return clog(z);
	case JF_SIN: return csin(z);
	case JF_ASIN: return casin(z);
	case JF_COS: return ccos(z);
	case JF_ACOS: return cacos(z);
	case JF_TAN: return ctan(z);
	case JF_ATAN: return catan(z);
	case JF_SINH: return csinh(z);
	case JF_ASINH: return casinh(z);
	case JF_COSH: return ccosh(z);
	case JF_ACOSH: return cacosh(z);
	case JF_TANH: return ctanh(z);
	case JF_ATANH: return catanh(z);
	case JF_PWR: return cpow(z, 2.5 - 0.5 * I);
	default: return 0;
	}
}

/* the forward function of an inverse one (0: not an inverse) */
static enum julia_func inverse_of(enum julia_func f)
{
	switch (f) {
	case JF_LN: return JF_EXP;
	case JF_ASIN: return JF_SIN;
	case JF_ACOS: return JF_COS;
	case JF_ATAN: return JF_TAN;
	case JF_ASINH: return JF_SINH;
	case JF_ACOSH: return JF_COSH;
	case JF_ATANH: return JF_TANH;
	default: return JF_SQR;
	}
}

static void complex_functions__agree_with_c99(void **state)
{
	(void)state;
	for (int f = JF_EXP; f <= JF_PWR; f++) {
		struct julia_params p = params(JULIA_HYPERCOMPLEX, (enum julia_func)f);
		for (int i = 0; i < 200; i++) {
			/* away from every cut: 0.1 <= x <= 0.7, -0.6 <= y <= 0.6 */
			double z[2] = { 0.1 + 0.6 * (i % 10) / 9.0, -0.6 + 1.2 * (i / 10) / 19.0 }, out[2];
			julia_cfun(&p, z, out);
			double complex r = reference((enum julia_func)f, z[0] + z[1] * I);
			if (inverse_of((enum julia_func)f)) {
				/* POV-Ray's inverses may take another branch: the
				 * forward function must give z back */
				double complex w = reference(inverse_of((enum julia_func)f), out[0] + out[1] * I);
				if (cabs(w - (z[0] + z[1] * I)) > 1e-12)
					fail_msg("function %d at %g%+gi: its inverse gives %g%+gi", f, z[0], z[1],
						 creal(w), cimag(w));
				continue;
			}
			double m = cabs(r) > 1 ? cabs(r) : 1;
			if (fabs(out[0] - creal(r)) > 1e-12 * m || fabs(out[1] - cimag(r)) > 1e-12 * m)
				fail_msg("function %d at %g%+gi: %.17g%+.17gi, C99 %.17g%+.17gi", f, z[0], z[1], out[0],
					 out[1], creal(r), cimag(r));
		}
	}
}

static void complex_functions__povray_special_cases(void **state)
{
	(void)state;
	struct julia_params p = params(JULIA_HYPERCOMPLEX, JF_ATANH);
	double z[2] = { 0, 2 }, out[2];
	julia_cfun(&p, z, out); /* the imaginary axis: i atan(y) */
	assert_true(out[0] == 0 && fabs(out[1] - atan(2.0)) < 1e-15);
	z[0] = 0.5;
	z[1] = 0;
	julia_cfun(&p, z, out); /* inside (-1, 1) on the real axis */
	assert_true(fabs(out[0] - atanh(0.5)) < 1e-15 && out[1] == 0);
	p.func = JF_PWR;
	z[0] = z[1] = 0;
	julia_cfun(&p, z, out); /* 0 to any power: 0, as in POV-Ray */
	assert_true(out[0] == 0 && out[1] == 0);
}

static void hypercomplex_product__commutes_and_extends_the_complex_one(void **state)
{
	(void)state;
	double a[4] = { 0.3, -1.2, 0.7, 0.25 }, b[4] = { -0.8, 0.4, 1.1, -0.6 }, ab[4], ba[4];
	julia_hmul(a, b, ab);
	julia_hmul(b, a, ba);
	for (int k = 0; k < 4; k++)
		assert_true(fabs(ab[k] - ba[k]) < 1e-15);
	double u[4] = { 0.3, -1.2, 0, 0 }, v[4] = { -0.8, 0.4, 0, 0 }, uv[4];
	julia_hmul(u, v, uv);
	double complex c = (0.3 - 1.2 * I) * (-0.8 + 0.4 * I);
	assert_true(fabs(uv[0] - creal(c)) < 1e-15 && fabs(uv[1] - cimag(c)) < 1e-15 && uv[2] == 0 && uv[3] == 0);
}

static void hypercomplex_reciprocal__is_the_inverse(void **state)
{
	(void)state;
	struct julia_params p = params(JULIA_HYPERCOMPLEX, JF_RECIPROCAL);
	double a[4] = { 0.9, -0.3, 0.45, 0.2 }, r[4], one[4];
	julia_map(&p, a, r);
	julia_hmul(a, r, one);
	assert_true(fabs(one[0] - 1) < 1e-14);
	for (int k = 1; k < 4; k++)
		assert_true(fabs(one[k]) < 1e-14);
}

static void duplex_function__is_the_complex_function_on_the_plane(void **state)
{
	(void)state;
	struct julia_params p = params(JULIA_HYPERCOMPLEX, JF_SIN);
	double a[4] = { 0.4, -0.7, 0, 0 }, r[4];
	julia_map(&p, a, r);
	double complex s = csin(0.4 - 0.7 * I);
	assert_true(fabs(r[0] - creal(s)) < 1e-15 && fabs(r[1] - cimag(s)) < 1e-15);
	assert_true(r[2] == 0 && r[3] == 0);
	/* and the hypercomplex square is the product with itself */
	struct julia_params q = params(JULIA_HYPERCOMPLEX, JF_SQR);
	double b[4] = { 0.3, 0.2, -0.5, 0.6 }, sq[4], bb[4];
	julia_map(&q, b, sq);
	julia_hmul(b, b, bb);
	for (int k = 0; k < 4; k++)
		assert_true(fabs(sq[k] - bb[k]) < 1e-15);
}

static void quaternion_square_and_cube(void **state)
{
	(void)state;
	struct julia_params p = params(JULIA_QUATERNION, JF_SQR);
	double v[4] = { 0, 0.3, -0.4, 1.2 }, r[4]; /* a pure quaternion squares to -|v|^2 */
	julia_map(&p, v, r);
	assert_true(fabs(r[0] + (0.09 + 0.16 + 1.44)) < 1e-15 && r[1] == 0 && r[2] == 0 && r[3] == 0);
	p.func = JF_CUBE; /* on the complex plane: the complex cube */
	double w[4] = { 0.7, -0.6, 0, 0 };
	julia_map(&p, w, r);
	double complex c = cpow(0.7 - 0.6 * I, 3);
	assert_true(fabs(r[0] - creal(c)) < 1e-14 && fabs(r[1] - cimag(c)) < 1e-14);
}

/* c = 0, z -> z^2: the orbit stays bounded exactly in the unit ball */
static void march__finds_the_unit_ball(void **state)
{
	(void)state;
	struct julia_params p = params(JULIA_QUATERNION, JF_SQR);
	p.iter = 30;
	bound_as_lowered(&p);
	struct julia_hit h[4];
	vec3 P = v3(0.2, 0.1, -3), D = v3(0, 0, 1);
	double s_true = 3 - sqrt(1 - 0.05);
	int n = julia_hits(&p, P, D, INFINITY, false, h, 4);
	assert_int_equal(n, 1);
	assert_true(fabs(h[0].s - s_true) < 1e-6);
	vec3 nn = v3_norm(h[0].n), radial = v3_norm(v3_madd(P, D, h[0].s));
	assert_true(v3_dot(nn, radial) > 1 - 1e-6);
	/* in CSG every crossing the march meets: the entry first */
	n = julia_hits(&p, P, D, INFINITY, true, h, 4);
	assert_true(n >= 1);
	assert_true(fabs(h[0].s - s_true) < 1e-6);
	/* smax ends the march */
	assert_int_equal(julia_hits(&p, P, D, 1.5, true, h, 4), 0);
	assert_true(julia_inside(&p, v3(0.3, 0.3, 0.3)));
	assert_false(julia_inside(&p, v3(0.8, 0.7, 0)));
}

static void march__a_hit_nearer_than_povrays_minimum_depth_is_dropped(void **state)
{
	(void)state;
	struct julia_params p = params(JULIA_QUATERNION, JF_SQR);
	p.iter = 30;
	bound_as_lowered(&p);
	struct julia_hit h[4];
	/* the surface 5e-5 ahead (POV-Ray drops hits nearer than 1e-4, here in
	 * the set's space): nothing; 1e-3 ahead: the hit */
	assert_int_equal(julia_hits(&p, v3(0, 0, -1.00005), v3(0, 0, 1), INFINITY, false, h, 4), 0);
	int n = julia_hits(&p, v3(0, 0, -1.00005), v3(0, 0, 1), INFINITY, true, h, 4);
	for (int i = 0; i < n; i++) /* in CSG the march goes on past it */
		assert_true(h[i].s > 1);
	assert_int_equal(julia_hits(&p, v3(0, 0, -1.001), v3(0, 0, 1), INFINITY, false, h, 4), 1);
	assert_true(fabs(h[0].s - 0.001) < 1e-6);
}

static void normal_packing__round_trip(void **state)
{
	(void)state;
	vec3 ns[] = { v3(1, 2, 3), v3(-0.3, 0.1, -2), v3(0, 0, -1), v3(1e-9, -1, 1e-12), v3(-5, -5, 0.001) };
	for (size_t i = 0; i < sizeof ns / sizeof ns[0]; i++) {
		double u, v;
		julia_pack_normal(ns[i], &u, &v);
		vec3 b = julia_unpack_normal(u, v), a = v3_norm(ns[i]);
		assert_true(v3_len(v3_sub(a, b)) < 1e-14);
	}
	double u, v;
	julia_pack_normal(v3(0, 0, 0), &u, &v);
	vec3 z = julia_unpack_normal(u, v);
	assert_true(z.x == 0 && z.y == 0 && z.z == 1);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(complex_functions__agree_with_c99),
		cmocka_unit_test(complex_functions__povray_special_cases),
		cmocka_unit_test(hypercomplex_product__commutes_and_extends_the_complex_one),
		cmocka_unit_test(hypercomplex_reciprocal__is_the_inverse),
		cmocka_unit_test(duplex_function__is_the_complex_function_on_the_plane),
		cmocka_unit_test(quaternion_square_and_cube),
		cmocka_unit_test(march__finds_the_unit_ball),
		cmocka_unit_test(march__a_hit_nearer_than_povrays_minimum_depth_is_dropped),
		cmocka_unit_test(normal_packing__round_trip),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
