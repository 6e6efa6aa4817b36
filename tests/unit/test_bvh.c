/* test_bvh.c - the binned-SAH BVH gives the same nearest hits as brute force. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "lower/rform.h"
#include "strahl/lower.h"
#include "render/trace.h"
#include "render_fixtures.h"
#include "util/arena.h"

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
	struct rform *rf = lower_scene(s, 1);
	assert_int_equal(rf->nunbounded, 1);
	assert_true(rf->bvh.nnodes > 1);
	struct tctx tc;
	trace_ctx_init(&tc, rf, 9, false);
	int hits = 0, mismatches = 0;
	for (int k = 0; k < 3000; k++) {
		vec3 ro = v3(0, 0, 0);
		vec3 rd = v3_norm(v3(ur() - 0.5, ur() - 0.5, 1));
		struct hit h, hb;
		bool got = trace_intersect(&tc, ro, rd, 0, INFINITY, RT_CAMERA, &h);
		/* brute force over every object */
		bool want = false;
		memset(&hb, 0, sizeof hb);
		hb.t = INFINITY;
		for (size_t i = 0; i < rf->nobj; i++) {
			struct hit hh;
			if (shape_nearest(rf->obj[i], ro, rd, 0, hb.t, &hh)) {
				hb = hh;
				want = true;
			}
		}
		hits += got;
		if (got != want || (got && (h.obj != hb.obj || h.t != hb.t)))
			mismatches++;
	}
	assert_int_equal(mismatches, 0);
	assert_true(hits > 100);
	/* far fewer primitive tests than brute force */
	assert_true(tc.tests_prim < 3000ull * 501 / 10);
	trace_ctx_release(&tc);
	lower_free(rf);
	scene_free(s);
}

static void bvh_build__random_boxes__leaves_hold_a_permutation_inside_their_bounds(void **st)
{
	(void)st;
	enum { N = 2000 };
	static vec3 lo[N], hi[N];
	for (int i = 0; i < N; i++) {
		lo[i] = v3(100 * ur(), 100 * ur(), 10 * ur());
		hi[i] = v3_add(lo[i], v3(ur(), ur(), ur()));
	}
	struct arena *a = arena_new();
	struct bvh b;
	bvh_build(&b, a, N, lo, hi);
	assert_int_equal(b.nitems, N);
	static unsigned char seen[N];
	memset(seen, 0, sizeof seen);
	size_t leaf_items = 0;
	int outside = 0;
	for (size_t n = 0; n < b.nnodes; n++) {
		const struct bvh_node *nd = &b.nodes[n];
		if (nd->count <= 0)
			continue;
		for (int32_t k = 0; k < nd->count; k++) {
			uint32_t id = b.items[nd->off + k];
			assert_true(id < N);
			seen[id]++;
			leaf_items++;
			if (!(nd->lo[0] < lo[id].x && nd->lo[1] < lo[id].y && nd->lo[2] < lo[id].z &&
			      nd->hi[0] > hi[id].x && nd->hi[1] > hi[id].y && nd->hi[2] > hi[id].z))
				outside++;
		}
	}
	assert_int_equal(leaf_items, N);
	for (int i = 0; i < N; i++)
		assert_int_equal(seen[i], 1);
	assert_int_equal(outside, 0);
	arena_free(a);
}

static void bvh_build_mt__two_and_three_threads_and_from_boxes__same_tree_node_for_node(void **st)
{
	(void)st;
	/* large enough for several levels of tasks (halves of 2048 items and more) */
	enum { N = 70000 };
	vec3 *lo = malloc(N * sizeof *lo), *hi = malloc(N * sizeof *hi);
	assert_non_null(lo);
	assert_non_null(hi);
	for (int i = 0; i < N; i++) {
		lo[i] = v3(300 * ur(), 5 * ur(), 300 * ur());
		hi[i] = v3_add(lo[i], v3(ur(), ur(), ur()));
	}
	struct arena *a = arena_new();
	struct bvh one, two, three;
	bvh_build(&one, a, N, lo, hi);
	bvh_build_mt(&two, a, N, lo, hi, 2);
	bvh_build_mt(&three, a, N, lo, hi, 3);
	assert_true(one.nnodes > N / 2);
	assert_int_equal(two.nnodes, one.nnodes);
	assert_int_equal(three.nnodes, one.nnodes);
	assert_memory_equal(two.nodes, one.nodes, one.nnodes * sizeof *one.nodes);
	assert_memory_equal(three.nodes, one.nodes, one.nnodes * sizeof *one.nodes);
	assert_memory_equal(two.items, one.items, N * sizeof *one.items);
	assert_memory_equal(three.items, one.items, N * sizeof *one.items);
	/* built from the caller's box array (lowering's way): the same tree */
	struct bvh_box *bx = malloc(N * sizeof *bx);
	assert_non_null(bx);
	for (int i = 0; i < N; i++) {
		bx[i].lo = lo[i];
		bx[i].hi = hi[i];
		bx[i].id = (uint32_t)i;
	}
	struct bvh four;
	bvh_build_boxes(&four, a, N, bx, 2); /* frees bx */
	assert_int_equal(four.nnodes, one.nnodes);
	assert_memory_equal(four.nodes, one.nodes, one.nnodes * sizeof *one.nodes);
	assert_memory_equal(four.items, one.items, N * sizeof *one.items);
	/* every inner node's right child lies after its left subtree */
	for (size_t n = 0; n < one.nnodes; n++)
		if (one.nodes[n].count <= 0)
			assert_true((size_t)one.nodes[n].off > n + 1 && (size_t)one.nodes[n].off < one.nnodes);
	arena_free(a);
	free(lo);
	free(hi);
}

static void lowering__ten_thousand_textured_spheres__compact_records_under_130_bytes_each(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	enum { N = 10000 };
	for (int i = 0; i < N; i++) {
		struct texture *t = fx_tex(s, fx_rgb(ur(), ur(), ur()), NULL);
		fx_add(s, fx_sphere(s, v3(i % 100, 0, i / 100 + 5), 0.4, t));
	}
	struct rform *rf = lower_scene(s, 1);
	/* plain spheres of a big scene: compact records, no robj each */
	assert_int_equal(rf->nobj, 0);
	assert_int_equal(rf->ncs, N);
	assert_int_equal(rf->ntop, N);
	assert_int_equal(rf->ncs_cls, 1);
	/* 900 bytes each before the first compact form, 425 before the
	 * compact spheres; arena chunks are 1 MB */
	assert_true(rf->bytes < (size_t)N * 130);
	lower_free(rf);
	scene_free(s);
}

static void fmax_fmin__nan_infinite_and_tiny_operands__match_libm(void **st)
{
	(void)st;
	const double v[] = { NAN, -NAN, INFINITY, -INFINITY, 0.0, -0.0, 1.0, -2.5, 1e-310, DBL_MAX };
	int n = (int)(sizeof v / sizeof v[0]), bad = 0;
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++) {
			/* +0 against -0: C leaves the sign open (and the compiler's
			 * builtin and libm differ), no bound depends on it */
			if (v[i] == 0 && v[j] == 0)
				continue;
			double a = v3_fmax(v[i], v[j]), b = fmax(v[i], v[j]);
			double c = v3_fmin(v[i], v[j]), d = fmin(v[i], v[j]);
			if (memcmp(&a, &b, sizeof a) != 0 && !(isnan(a) && isnan(b)))
				bad++;
			if (memcmp(&c, &d, sizeof c) != 0 && !(isnan(c) && isnan(d)))
				bad++;
		}
	assert_int_equal(bad, 0);
}

static void bvh_slab__axis_parallel_ray_on_box_face__is_not_lost(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct texture *t = fx_tex(s, fx_rgb(1, 1, 1), NULL);
	for (int i = 0; i < 8; i++)
		fx_add(s, fx_box(s, v3(i, 0, 5), v3(i + 0.5, 1, 6), t));
	struct rform *rf = lower_scene(s, 1);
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
	struct rform *rf = lower_scene(s, 1);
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
		cmocka_unit_test(bvh_build__random_boxes__leaves_hold_a_permutation_inside_their_bounds),
		cmocka_unit_test(bvh_build_mt__two_and_three_threads_and_from_boxes__same_tree_node_for_node),
		cmocka_unit_test(lowering__ten_thousand_textured_spheres__compact_records_under_130_bytes_each),
		cmocka_unit_test(fmax_fmin__nan_infinite_and_tiny_operands__match_libm),
		cmocka_unit_test(bvh_slab__axis_parallel_ray_on_box_face__is_not_lost),
		cmocka_unit_test(bvh_build__exponentially_spaced_objects__no_subtree_is_lost),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
