/* test_bvh.c - the binned-SAH BVH gives the same nearest hits as brute force. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "lower/lower.h"
#include "render/trace.h"
#include "render_fixtures.h"

static uint64_t rs = 0x243F6A8885A308D3ull;
static double ur(void)
{
	rs ^= rs << 13;
	rs ^= rs >> 7;
	rs ^= rs << 17;
	return (rs >> 11) * (1.0 / 9007199254740992.0);
}

static void bvh_node__is_at_most_32_bytes(void **st)
{
	(void)st;
	assert_true(sizeof(struct bvh_node) <= 32);
}

static void bvh_traversal__many_spheres__matches_brute_force(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct texture *t = fx_tex(s, fx_rgb(1, 1, 1), NULL);
	for (int i = 0; i < 500; i++)
		fx_add(s, fx_sphere(s, v3(20 * ur() - 10, 20 * ur() - 10, 20 * ur() + 5), 0.1 + 0.5 * ur(), t));
	fx_add(s, fx_plane(s, v3(0, 1, 0), -12, t));
	struct rform *rf = lower_scene(s);
	assert_int_equal(rf->nunbounded, 1);
	assert_true(rf->bvh.nnodes > 1);
	struct tctx tc;
	trace_ctx_init(&tc, rf, 9, false);
	int hits = 0;
	for (int k = 0; k < 3000; k++) {
		vec3 ro = v3(4 * ur() - 2, 4 * ur() - 2, 0);
		vec3 rd = v3_norm(v3(ur() - 0.5, ur() - 0.5, 1));
		struct hit h;
		bool a = trace_intersect(&tc, ro, rd, 0, INFINITY, RT_CAMERA, &h);
		double best = INFINITY;
		for (size_t i = 0; i < rf->nobj; i++) {
			struct hit h2;
			if (shape_nearest(rf->obj[i], ro, rd, 0, INFINITY, &h2) && h2.t < best)
				best = h2.t;
		}
		assert_int_equal(a, isfinite(best));
		if (a) {
			assert_true(h.t == best);
			hits++;
		}
	}
	assert_true(hits > 100);
	/* far fewer primitive tests than brute force */
	assert_true(tc.tests_prim < 3000ull * 501 / 10);
	trace_ctx_release(&tc);
	lower_free(rf);
	scene_free(s);
}

static void bvh_slab__axis_parallel_ray_on_box_face__is_not_lost(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct texture *t = fx_tex(s, fx_rgb(1, 1, 1), NULL);
	for (int i = 0; i < 8; i++)
		fx_add(s, fx_box(s, v3(i, 0, 5), v3(i + 0.5, 1, 6), t));
	struct rform *rf = lower_scene(s);
	struct tctx tc;
	trace_ctx_init(&tc, rf, 9, false);
	struct hit h;
	/* ray in the plane y = 0 (a face plane), along +x */
	assert_true(trace_intersect(&tc, v3(-1, 0, 5.5), v3(1, 0, 0), 0, INFINITY, RT_CAMERA, &h));
	assert_near(h.t, 1, 0);
	trace_ctx_release(&tc);
	lower_free(rf);
	scene_free(s);
}

static void bvh_build__exponentially_spaced_objects__no_subtree_is_lost(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct texture *t = fx_tex(s, fx_rgb(1, 1, 1), NULL);
	enum { N = 3000 };
	for (int k = 0; k < N; k++) {
		double x = pow(1.01, k);
		fx_add(s, fx_sphere(s, v3(x, 0, 0), 1e-3 * x, t));
	}
	struct rform *rf = lower_scene(s);
	struct tctx tc;
	trace_ctx_init(&tc, rf, 9, false);
	int missed = 0;
	for (int k = 0; k < N; k++) {
		double x = pow(1.01, k), r = 1e-3 * x;
		struct hit h;
		if (!trace_intersect(&tc, v3(x, 3 * r, 0), v3(0, -1, 0), 0, INFINITY, RT_CAMERA, &h) ||
		    fabs(h.t - 2 * r) > 1e-9 * r)
			missed++;
	}
	assert_int_equal(missed, 0);
	trace_ctx_release(&tc);
	lower_free(rf);
	scene_free(s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(bvh_node__is_at_most_32_bytes),
		cmocka_unit_test(bvh_traversal__many_spheres__matches_brute_force),
		cmocka_unit_test(bvh_slab__axis_parallel_ray_on_box_face__is_not_lost),
		cmocka_unit_test(bvh_build__exponentially_spaced_objects__no_subtree_is_lost),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
