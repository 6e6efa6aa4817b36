/* test_mesh_stream.c - a mesh2 too long for its tokens to stay (the lists
 * let the memory of the tokens they have read go, src/front/source.c's
 * stream_release): every vertex and index as written, a loop around the
 * mesh and loops inside its lists read again what they must, an error at
 * the end located with its source line. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include <cmocka.h>

#include "front_fixtures.h"
#include "strahl/scene.h"

enum { NV = 200000, NF = 150000 }; /* far more tokens than one 4 MiB step holds */

static double vx(int i) { return (i % 1000) * 0.25; }
static double vz(int i) { return (i / 1000) * 0.5; }

/* mesh2 text: NV vertices, NF faces; bad: the last face's index out of range */
static char *mesh_text(const char *before, const char *after, bool bad)
{
	size_t cap = (size_t)NV * 40 + (size_t)NF * 40 + 4096, n = 0;
	char *s = malloc(cap);
	n += (size_t)snprintf(s + n, cap - n, "%smesh2 {\n vertex_vectors { %d", before, NV);
	for (int i = 0; i < NV; i++)
		n += (size_t)snprintf(s + n, cap - n, ",\n  <%g, %d, %g>", vx(i), i % 7, vz(i));
	n += (size_t)snprintf(s + n, cap - n, "\n }\n face_indices { %d", NF);
	for (int i = 0; i < NF; i++)
		n += (size_t)snprintf(s + n, cap - n, ",\n  <%d, %d, %d>", i, i + 1, bad && i == NF - 1 ? NV : i + 1000);
	n += (size_t)snprintf(s + n, cap - n, "\n }\n pigment { rgb 1 }\n}\n%s", after);
	return s;
}

static void check_mesh(const struct scene_object *o)
{
	const struct mesh_data *m = o->u.mesh;
	int bad = 0;
	assert_int_equal(m->nvertices, NV);
	assert_int_equal(m->ntriangles, NF);
	for (int i = 0; i < NV; i++)
		bad += m->vertices[i].x != vx(i) || m->vertices[i].y != i % 7 || m->vertices[i].z != vz(i);
	for (int i = 0; i < NF; i++)
		bad += m->tris[i].v[0] != i || m->tris[i].v[1] != i + 1 || m->tris[i].v[2] != i + 1000;
	assert_int_equal(bad, 0);
}

static void mesh2_long__every_vertex_and_index_as_written(void **st)
{
	(void)st;
	char *t = mesh_text("", "sphere { 0, 1 pigment { rgb 1 } }\n", false);
	struct fx_run x;
	fx_compile(&x, t);
	assert_true(x.ok);
	assert_int_equal(x.r.scene->nobjects, 2);
	check_mesh(x.r.scene->objects[0]);
	fx_release(&x);
	free(t);
}

static void mesh2_long__in_a_loop_is_read_again(void **st)
{
	(void)st;
	char *t = mesh_text("#for (K, 0, 1)\n", "#end\n", false);
	struct fx_run x;
	fx_compile(&x, t);
	assert_true(x.ok);
	assert_int_equal(x.r.scene->nobjects, 2);
	check_mesh(x.r.scene->objects[0]);
	check_mesh(x.r.scene->objects[1]);
	fx_release(&x);
	free(t);
}

static void mesh2_long__loop_inside_the_list(void **st)
{
	(void)st;
	enum { N = 60000 };
	char t[512];
	snprintf(t, sizeof t,
		 "mesh2 { vertex_vectors { %d, #for (I, 0, %d) <I, 0, 0>, <I, 1, 0>, #end }\n"
		 " face_indices { 1, <0, 1, 2> } pigment { rgb 1 } }\n",
		 2 * N, N - 1);
	struct fx_run x;
	fx_compile(&x, t);
	assert_true(x.ok);
	const struct mesh_data *m = x.r.scene->objects[0]->u.mesh;
	assert_int_equal(m->nvertices, 2 * N);
	int bad = 0;
	for (int i = 0; i < 2 * N; i++)
		bad += m->vertices[i].x != i / 2 || m->vertices[i].y != i % 2;
	assert_int_equal(bad, 0);
	fx_release(&x);
}

static void mesh2_long__error_at_the_end_is_located(void **st)
{
	(void)st;
	char *t = mesh_text("", "", true);
	struct fx_run x;
	char want[128];
	fx_compile(&x, t);
	assert_false(x.ok);
	/* the line of the last face: 4 + NV + NF */
	snprintf(want, sizeof want, "t.scene:%d:3: error: mesh2 face index %d out of range", 4 + NV + NF, NV);
	if (!fx_contains(&x, want))
		fprintf(stderr, "%s\n", x.out);
	assert_true(fx_contains(&x, want));
	snprintf(want, sizeof want, "<%d, %d, %d>", NF - 1, NF, NV);
	assert_true(fx_contains(&x, want)); /* the source line */
	fx_release(&x);
	free(t);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(mesh2_long__every_vertex_and_index_as_written),
		cmocka_unit_test(mesh2_long__in_a_loop_is_read_again),
		cmocka_unit_test(mesh2_long__loop_inside_the_list),
		cmocka_unit_test(mesh2_long__error_at_the_end_is_located),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
