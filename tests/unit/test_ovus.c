/* test_ovus.c - the ovus (render/ovus.c, scene_ovus_spindle): its three
 * pieces meet tangentially where POV-Ray's parameters say, every hit lies
 * on the surface, hits and the inside test agree, and the hits scale with
 * the object at every scale. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>

#include "lower/rform.h"
#include "render/ovus.h"
#include "strahl/scene.h"

static uint64_t rng_state = 7;
static double urand(void)
{
	rng_state = rng_state * 6364136223846793005ull + 1442695040888963407ull;
	return (double)(rng_state >> 11) * 0x1.0p-53;
}

static struct rovus make(double B, double T)
{
	struct ovus_spindle s = scene_ovus_spindle(B, T);
	struct rovus o = { B, T, s.c, s.v, s.h, s.bv, s.tv };
	return o;
}

/* |residual| of part at p, relative to the object's size */
static double residual(const struct rovus *o, int part, vec3 p)
{
	double s = o->B > o->T ? o->B : o->T;
	if (part == 0)
		return fabs(sqrt(v3_dot(p, p)) - o->B) / s;
	if (part == 1)
		return fabs(v3_len(v3(p.x, p.y - o->B, p.z)) - o->T) / s;
	double a = sqrt(p.x * p.x + p.z * p.z) + o->h, dy = p.y - o->v;
	return fabs(sqrt(a * a + dy * dy) - o->c) / s;
}

static const double radii[][2] = { { 1, 0.5 }, { 1, 1 }, { 0.6, 1 }, { 1, 1.9 }, { 1, 0.05 } };

static void spindle__meets_both_spheres_tangentially(void **st)
{
	(void)st;
	for (size_t i = 0; i < sizeof radii / sizeof radii[0]; i++) {
		struct rovus o = make(radii[i][0], radii[i][1]);
		assert_true(o.bv < o.tv);
		/* the seam with the bottom sphere: the point at height bv on it */
		double yb = o.bv, xb = sqrt(o.B * o.B - yb * yb);
		vec3 pb = v3(xb, yb, 0);
		assert_true(residual(&o, 2, pb) < 1e-12);
		vec3 n0 = ovus_normal(&o, 0, pb), n2 = ovus_normal(&o, 2, pb);
		assert_true(v3_dot(n0, n2) > 1 - 1e-12);
		double yt = o.tv, xt = sqrt(o.T * o.T - (yt - o.B) * (yt - o.B));
		vec3 pt = v3(xt, yt, 0);
		assert_true(residual(&o, 2, pt) < 1e-12);
		vec3 n1 = ovus_normal(&o, 1, pt), n3 = ovus_normal(&o, 2, pt);
		assert_true(v3_dot(n1, n3) > 1 - 1e-12);
	}
}

static void hits__lie_on_the_surface_and_bracket_the_inside(void **st)
{
	(void)st;
	int crossings = 0;
	for (size_t i = 0; i < sizeof radii / sizeof radii[0]; i++) {
		struct rovus o = make(radii[i][0], radii[i][1]);
		for (int k = 0; k < 2000; k++) {
			vec3 ro = v3(6 * urand() - 3, 6 * urand() - 2, -4);
			vec3 at = v3(2 * urand() - 1, 2.5 * urand() - 1, 2 * urand() - 1);
			vec3 rd = v3_norm(v3_sub(at, ro));
			double t[6];
			int part[6];
			int n = ovus_hits(&o, ro, rd, 0, INFINITY, t, part, 6);
			assert_true(n == 0 || n == 2); /* convex, entered from outside */
			for (int j = 0; j < n; j++) {
				assert_true(residual(&o, part[j], v3_madd(ro, rd, t[j])) < 1e-9);
				if (j)
					assert_true(t[j] >= t[j - 1]);
			}
			assert_false(ovus_inside(&o, ro));
			if (n == 2) {
				crossings++;
				if (t[1] - t[0] > 1e-6)
					assert_true(ovus_inside(&o, v3_madd(ro, rd, 0.5 * (t[0] + t[1]))));
				assert_false(ovus_inside(&o, v3_madd(ro, rd, t[1] + 1e-3)));
			}
		}
	}
	assert_true(crossings > 1000);
}

static void hits__scale_with_the_object_from_1e_minus_150_to_1e150(void **st)
{
	(void)st;
	static const double scales[] = { 1e-150, 1e-30, 1e-6, 3, 1e6, 1e30, 1e150 };
	struct rovus u = make(1, 0.7);
	for (int k = 0; k < 200; k++) {
		vec3 ro = v3(4 * urand() - 2, 4 * urand() - 1.5, -4);
		vec3 rd = v3_norm(v3_sub(v3(urand() - 0.5, 1.5 * urand() - 0.5, 0), ro));
		double t1[6];
		int p1[6];
		int n1 = ovus_hits(&u, ro, rd, 0, INFINITY, t1, p1, 6);
		for (size_t i = 0; i < sizeof scales / sizeof scales[0]; i++) {
			double s = scales[i];
			struct rovus o = make(s, 0.7 * s);
			double ts[6];
			int ps[6];
			int n = ovus_hits(&o, v3_scale(ro, s), rd, 0, INFINITY, ts, ps, 6);
			assert_int_equal(n, n1);
			for (int j = 0; j < n; j++) {
				assert_int_equal(ps[j], p1[j]);
				assert_true(fabs(ts[j] / s - t1[j]) <= 1e-12 * fabs(t1[j]));
			}
		}
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(spindle__meets_both_spheres_tangentially),
		cmocka_unit_test(hits__lie_on_the_surface_and_bracket_the_inside),
		cmocka_unit_test(hits__scale_with_the_object_from_1e_minus_150_to_1e150),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
