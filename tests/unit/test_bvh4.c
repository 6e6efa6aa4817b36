/* test_bvh4.c - a mesh's 4-wide BVH (lower/mesh.c, render/bvh4.c): its
 * float boxes hold the double bounds of the triangles below them, the same
 * tree for 1 and 2 threads, and the traversal finds what testing every
 * triangle finds (nearest, any, all), with no crack along shared edges. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "lower/mesh.h"
#include "render/bvh4.h"
#include "util/arena.h"

static uint64_t rs = 0x9E3779B97F4A7C15ull;
static double ur(void)
{
	rs ^= rs << 13;
	rs ^= rs >> 7;
	rs ^= rs << 17;
	return (double)(rs >> 11) * (1.0 / 9007199254740992.0);
}

/* a K x K grid of vertices (two triangles a cell, shared edges), lifted by
 * a bumpy height, plus nrand random triangles above it */
static struct mesh_data *mk_mesh(int K, int nrand, double scale, vec3 off)
{
	struct mesh_data *m = calloc(1, sizeof *m);
	size_t nv = (size_t)K * K + 3 * (size_t)nrand, nt = 2 * (size_t)(K - 1) * (K - 1) + (size_t)nrand;
	m->vertices = calloc(nv, sizeof *m->vertices);
	m->tris = calloc(nt, sizeof *m->tris);
	for (int j = 0; j < K; j++)
		for (int i = 0; i < K; i++) {
			double x = (double)i / (K - 1) - 0.5, z = (double)j / (K - 1) - 0.5;
			m->vertices[m->nvertices++] = v3_add(v3_scale(v3(x, 0.05 * sin(25 * x) * cos(19 * z), z), scale), off);
		}
	for (int j = 0; j + 1 < K; j++)
		for (int i = 0; i + 1 < K; i++) {
			int32_t a = j * K + i, b = a + 1, c = a + K, d = c + 1;
			struct mesh_tri t1 = { { a, b, d }, { -1, -1, -1 }, -1 }, t2 = { { a, d, c }, { -1, -1, -1 }, -1 };
			m->tris[m->ntriangles++] = t1;
			m->tris[m->ntriangles++] = t2;
		}
	for (int k = 0; k < nrand; k++) {
		vec3 c = v3(ur() - 0.5, 0.1 + 0.3 * ur(), ur() - 0.5);
		struct mesh_tri t = { { 0, 0, 0 }, { -1, -1, -1 }, -1 };
		for (int v = 0; v < 3; v++) {
			vec3 p = v3_add(c, v3(0.1 * (ur() - 0.5), 0.1 * (ur() - 0.5), 0.1 * (ur() - 0.5)));
			t.v[v] = (int32_t)m->nvertices;
			m->vertices[m->nvertices++] = v3_add(v3_scale(p, scale), off);
		}
		m->tris[m->ntriangles++] = t;
	}
	return m;
}

static void mk_free(struct mesh_data *m)
{
	free(m->vertices);
	free(m->tris);
	free(m);
}

static vec3 vert(const struct mesh_data *m, size_t t, int k) { return m->vertices[m->tris[t].v[k]]; }

static void mesh4_node__is_128_bytes(void **st)
{
	(void)st;
	assert_int_equal(sizeof(struct mesh4_node), 128);
}

static void check_boxes(const struct mesh4 *M, const struct mesh_data *m)
{
	for (size_t n = 0; n < M->nnodes; n++)
		for (int k = 0; k < 4; k++) {
			const struct mesh4_node *nd = &M->nodes[n];
			if (nd->ref[k] == MESH4_NONE) {
				assert_true(nd->b[0][k] > nd->b[1][k]); /* empty */
				continue;
			}
			vec3 lo, hi;
			mesh4_child_bounds(M, m, (uint32_t)n, k, &lo, &hi);
			for (int a = 0; a < 3; a++) {
				/* strictly outside the double bounds */
				assert_true((double)nd->b[2 * a][k] < v3_comp(lo, a));
				assert_true((double)nd->b[2 * a + 1][k] > v3_comp(hi, a));
			}
			if (nd->cnt[k])
				assert_true(nd->cnt[k] <= MESH4_LEAF_MAX);
		}
}

static void mesh4_build__boxes_hold_the_double_bounds_and_one_tree_for_any_threads(void **st)
{
	(void)st;
	/* large enough for the parallel build (2 * 4096 triangles and more) */
	struct mesh_data *m = mk_mesh(80, 3000, 7.3, v3(1e3, -2, 0.25));
	struct arena *a1 = arena_new(), *a2 = arena_new();
	vec3 lo1, hi1, lo2, hi2;
	const struct mesh4 *M1 = mesh4_build(a1, m, 1, &lo1, &hi1);
	const struct mesh4 *M2 = mesh4_build(a2, m, 2, &lo2, &hi2);
	assert_non_null(M1);
	assert_non_null(M2);
	assert_int_equal(M1->ntris, m->ntriangles);
	assert_int_equal(M1->nnodes, M2->nnodes);
	assert_memory_equal(M1->nodes, M2->nodes, M1->nnodes * sizeof *M1->nodes);
	assert_memory_equal(M1->tid, M2->tid, M1->ntris * sizeof *M1->tid);
	assert_true(v3_comp(lo1, 0) == v3_comp(lo2, 0) && v3_comp(hi1, 2) == v3_comp(hi2, 2));
	assert_true(M1->depth >= 2 && M1->depth <= 80);
	assert_true(M1->nnodes * 2 < M1->ntris); /* leaves hold several triangles */
	/* the leaf order: a permutation, each with its own vertex indices */
	char *seen = calloc(m->ntriangles, 1);
	for (size_t i = 0; i < M1->ntris; i++) {
		assert_true(M1->tid[i] < m->ntriangles);
		assert_false(seen[M1->tid[i]]);
		seen[M1->tid[i]] = 1;
		for (int k = 0; k < 3; k++)
			assert_int_equal(M1->tv[i][k], (uint32_t)m->tris[M1->tid[i]].v[k]);
	}
	free(seen);
	check_boxes(M1, m);
	arena_free(a1);
	arena_free(a2);
	mk_free(m);
}

/* every triangle, as the old mesh traversal's leaves tested them */
static int brute(const struct mesh_data *m, vec3 ro, vec3 rd, double tmin, double tmax, double *tn,
		 int *tri)
{
	int n = 0;
	*tn = tmax;
	*tri = -1;
	for (size_t i = 0; i < m->ntriangles; i++) {
		double b1, b2, t = bvh4_tri(vert(m, i, 0), vert(m, i, 1), vert(m, i, 2), ro, rd, &b1, &b2);
		if (!(t > tmin && t < tmax))
			continue;
		n++;
		if (t < *tn) {
			*tn = t;
			*tri = (int)i;
		}
	}
	return n;
}

struct coll {
	int n;
	int tri[256];
};

static void collect(void *user, double t, int tri, double b1, double b2)
{
	struct coll *c = user;
	(void)t;
	(void)b1;
	(void)b2;
	if (c->n < 256)
		c->tri[c->n++] = tri;
}

static void traversal_case(double scale, vec3 off)
{
	struct mesh_data *m = mk_mesh(40, 400, scale, off);
	struct arena *a = arena_new();
	vec3 lo, hi;
	const struct mesh4 *M = mesh4_build(a, m, 1, &lo, &hi);
	check_boxes(M, m);
	int hits = 0, many = 0;
	for (int k = 0; k < 4000; k++) {
		/* from above, at a slant, some of them grazing; some from inside */
		vec3 ro = v3_add(v3_scale(v3(ur() - 0.5, 0.6 + ur(), ur() - 0.5), scale), off);
		vec3 to = v3_add(v3_scale(v3(ur() - 0.5, 0.05 * (ur() - 0.5), ur() - 0.5), scale), off);
		if (k % 4 == 0)
			ro = v3_add(v3_scale(v3(ur() - 0.5, 0.2 * ur(), ur() - 0.5), scale), off);
		vec3 rd = v3_sub(to, ro);
		if (k % 7 == 0)
			rd.y = 0; /* parallel to the slabs of y */
		double tmax = k % 5 == 0 ? 0.5 : INFINITY;
		double tb, t, b1, b2;
		int tb_tri, tri;
		int nb = brute(m, ro, rd, 0, tmax, &tb, &tb_tri);
		bool got = bvh4_nearest(M, m, ro, rd, 0, tmax, &t, &tri, &b1, &b2);
		assert_int_equal(got, nb > 0);
		assert_int_equal(bvh4_any(M, m, ro, rd, 0, tmax), nb > 0);
		if (got) {
			hits++;
			assert_true(t == tb); /* the same nearest t, on a triangle at that t */
			double c1, c2;
			assert_true(bvh4_tri(vert(m, (size_t)tri, 0), vert(m, (size_t)tri, 1), vert(m, (size_t)tri, 2), ro, rd,
					     &c1, &c2) == t);
			assert_true(c1 == b1 && c2 == b2);
		}
		struct coll c = { 0, { 0 } };
		int na = bvh4_all(M, m, ro, rd, 0, tmax, 256, collect, &c);
		assert_int_equal(na, nb < 256 ? nb : 256);
		many += na > 1;
		for (int i = 0; i < c.n; i++) {
			double c1, c2;
			double ti = bvh4_tri(vert(m, (size_t)c.tri[i], 0), vert(m, (size_t)c.tri[i], 1),
					     vert(m, (size_t)c.tri[i], 2), ro, rd, &c1, &c2);
			assert_true(ti > 0 && ti < tmax);
			for (int j = 0; j < i; j++)
				assert_int_not_equal(c.tri[i], c.tri[j]);
		}
	}
	assert_true(hits > 1000);
	assert_true(many > 100);
	arena_free(a);
	mk_free(m);
}

static void bvh4_traversal__finds_what_every_triangle_finds(void **st)
{
	(void)st;
	traversal_case(1, v3(0, 0, 0));
	traversal_case(3e-4, v3(1e5, 0, -7)); /* far from the origin, small */
	traversal_case(2e6, v3(-3e6, 1e7, 0));
}

/* rays through the grid's vertices and shared edges, straight down: every
 * one meets the mesh (no crack) */
static void bvh4_traversal__no_crack_along_shared_edges(void **st)
{
	(void)st;
	enum { K = 33 };
	struct mesh_data *m = mk_mesh(K, 0, 1, v3(0, 0, 0));
	struct arena *a = arena_new();
	vec3 lo, hi;
	const struct mesh4 *M = mesh4_build(a, m, 1, &lo, &hi);
	int miss = 0, n = 0;
	for (int j = 1; j + 1 < K; j++)
		for (int i = 1; i + 1 < K; i++)
			for (int e = 0; e < 4; e++) {
				/* a vertex, the midpoints of its right and upper edges
				 * and of the cell's diagonal */
				double x = (i + (e == 1 || e == 3 ? 0.5 : 0)) / (double)(K - 1) - 0.5;
				double z = (j + (e == 2 || e == 3 ? 0.5 : 0)) / (double)(K - 1) - 0.5;
				double t, b1, b2;
				int tri;
				vec3 ro = v3(x, 1, z), rd = v3(0, -1, 0);
				n++;
				miss += !bvh4_nearest(M, m, ro, rd, 0, INFINITY, &t, &tri, &b1, &b2);
				/* and at a slant, through the same point on the surface */
				vec3 rd2 = v3(0.3, -1, 0.2);
				miss += !bvh4_nearest(M, m, v3_sub(ro, v3(0.3, 0, 0.2)), rd2, 0, INFINITY, &t, &tri, &b1,
						      &b2);
			}
	assert_true(n > 3000);
	assert_int_equal(miss, 0);
	arena_free(a);
	mk_free(m);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(mesh4_node__is_128_bytes),
		cmocka_unit_test(mesh4_build__boxes_hold_the_double_bounds_and_one_tree_for_any_threads),
		cmocka_unit_test(bvh4_traversal__finds_what_every_triangle_finds),
		cmocka_unit_test(bvh4_traversal__no_crack_along_shared_edges),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
