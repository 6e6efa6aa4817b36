/* test_export.c - scene_export_sdl() writes flat SDL that compiles back
 * to the same scene graph, and scene_dump() shows it. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "front_fixtures.h"

/* scene_dump text without the "(file:line:col)" locations */
static char *dump_text(const struct scene *s)
{
	char *buf = NULL, *r, *w;
	size_t len = 0;
	FILE *m = open_memstream(&buf, &len);
	scene_dump(m, s);
	fclose(m);
	for (r = w = buf; *r;) {
		if (*r == '(' && strchr(r, ')') && memchr(r, ':', (size_t)(strchr(r, ')') - r))) {
			r = strchr(r, ')') + 1;
			continue;
		}
		*w++ = *r++;
	}
	*w = 0;
	return buf;
}

static void round_trip(const char *text)
{
	struct fx_run a, b;
	char *sdl = NULL, *da, *db;
	size_t len = 0;
	FILE *m;
	fx_compile(&a, text);
	assert_true(a.ok);
	m = open_memstream(&sdl, &len);
	assert_true(scene_export_sdl(m, a.r.scene));
	fclose(m);
	fx_compile(&b, sdl);
	if (!b.ok)
		fprintf(stderr, "%s\n%s", sdl, b.out);
	assert_true(b.ok);
	da = dump_text(a.r.scene);
	db = dump_text(b.r.scene);
	if (strcmp(da, db) != 0)
		fprintf(stderr, "--- original\n%s--- exported\n%s", da, db);
	assert_string_equal(da, db);
	free(da);
	free(db);
	free(sdl);
	fx_release(&a);
	fx_release(&b);
}

static void export__transformed_textured_objects__compile_back_the_same(void **state)
{
	(void)state;
	round_trip("#version 3.7;\nglobal_settings { assumed_gamma 1 }\n"
		   "camera { location <1,2,-5> look_at 0 angle 50 }\n"
		   "light_source { <5,5,-5> rgb 1 spotlight point_at 0 radius 10 falloff 15 }\n"
		   "background { rgb <0.1,0.2,0.3> }\n"
		   "sphere { 1, 0.5 pigment { gradient y color_map { [0 rgb 0] [1 rgb <1,0,0>] } scale 2 } "
		   "translate x rotate y*30 }\n"
		   "box { -1, 1 scale <1,2,3> pigment { checker rgb 1, rgb 0 } finish { phong 0.5 reflection 0.2 } }\n");
}

static void export__csg_and_shapes__compile_back_the_same(void **state)
{
	(void)state;
	round_trip("difference { box { -1, 1 } sphere { 0, 1.3 } pigment { rgb <1,0,0> } rotate 20 }\n"
		   "union { cylinder { 0, y, 0.5 open } cone { 0, 1, y, 0 } torus { 1, 0.1 } "
		   "disc { 0, y, 1, 0.5 } translate z }\n"
		   "plane { <0,2,0>, -1 }\ntriangle { 0, x, y }\nsmooth_triangle { 0, z, x, z, y, z }\n"
		   "polygon { 4, <0,0>, <1,0>, <1,1>, <0,0> }\n"
		   "mesh2 { vertex_vectors { 3, 0, x, y } face_indices { 1, <0,1,2> } inside_vector z }\n"
		   "sphere { 0, 1 interior { ior 1.5 } hollow no_shadow }\n");
}

/* the job stack (export.c) keeps the recursive writer's order: members,
 * then the modifiers, a bounded_by's objects, clipped_by, flags */
static void export__nested_bounds_and_clips__compile_back_the_same(void **state)
{
	(void)state;
	round_trip("union {\n"
		   "  sphere { 0, 1 clipped_by { box { -0.5, 0.5 } sphere { 0, 0.8 } } no_shadow }\n"
		   "  merge { box { 0, 1 pigment { rgb x } } union { sphere { y, 1 } sphere { -y, 1 "
		   "bounded_by { box { -2, 2 } } } hollow } bounded_by { sphere { 0, 3 } } }\n"
		   "  blob { threshold 0.5 sphere { 0, 1, 1 } cylinder { 0, x, 0.5, 1 } "
		   "clipped_by { plane { y, 0 } } }\n"
		   "  bounded_by { union { sphere { 0, 9 } box { -9, 9 } } } no_image\n"
		   "  translate z }\n"
		   "intersection { sphere { 0, 1 } box { 0, 1 } inverse }\n");
}

static void dump__scene__lists_objects_with_locations(void **state)
{
	struct fx_run x;
	char *buf = NULL;
	size_t len = 0;
	FILE *m;
	(void)state;
	fx_compile(&x, "sphere { <1,2,3>, 4 }\n");
	assert_true(x.ok);
	m = open_memstream(&buf, &len);
	scene_dump(m, x.r.scene);
	fclose(m);
	assert_non_null(strstr(buf, "sphere (t.scene:1:1) <1, 2, 3> 4"));
	free(buf);
	fx_release(&x);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(export__transformed_textured_objects__compile_back_the_same),
		cmocka_unit_test(export__csg_and_shapes__compile_back_the_same),
		cmocka_unit_test(export__nested_bounds_and_clips__compile_back_the_same),
		cmocka_unit_test(dump__scene__lists_objects_with_locations),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
