/* test_stmt.c - the statement grammar (grammar/scene.y): scene
 * items, objects, CSG, object modifiers and transformations, read through
 * strahl_compile and checked on the scene graph.  Where the result is
 * POV-Ray's, it is POV-Ray 3.7's reading of the same text (SDL_SUBSET 3). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "strahl/scene.h"
#include "front_fixtures.h"

static const struct scene_object *obj(const struct fx_run *x, size_t i)
{
	assert_true(x->ok);
	assert_true(i < x->r.scene->nobjects);
	return x->r.scene->objects[i];
}

/* the world position of object point p */
static vec3 world(const struct scene_object *o, vec3 p)
{
	return o->trans ? xform_point(o->trans, p) : p;
}

static void commas__optional_between_the_values_of_a_shape(void **state)
{
	struct fx_run x;
	const struct scene_object *o;
	(void)state;
	fx_compile(&x, "sphere { <1,2,3> 4 }\ncylinder { 0 y 0.5 open }\ncone { 0, 1 y, 0.5 }");
	o = obj(&x, 0);
	assert_int_equal(o->kind, SHAPE_SPHERE);
	assert_near(o->u.sphere.centre.z, 3, 0);
	assert_near(o->u.sphere.radius, 4, 0);
	o = obj(&x, 1);
	assert_int_equal(o->kind, SHAPE_CYLINDER);
	assert_near(o->u.cylinder.radius, 0.5, 0);
	assert_true(o->flags & OBJ_OPEN);
	o = obj(&x, 2);
	assert_int_equal(o->kind, SHAPE_CONE);
	assert_near(o->u.cone.cap_radius, 0.5, 0);
	assert_false(o->flags & OBJ_OPEN);
	fx_release(&x);
}

static void directive__between_any_two_tokens_of_an_item(void **state)
{
	struct fx_run x;
	const struct scene_object *o;
	(void)state;
	/* the radius is read before the #declare runs; scale sees the new R */
	fx_compile(&x, "#declare R = 1;\nsphere { 0, R #declare R = 2; scale R }");
	o = obj(&x, 0);
	assert_near(o->u.sphere.radius, 1, 0);
	assert_near(world(o, v3(1, 0, 0)).x, 2, 1e-15);
	fx_release(&x);
	/* an object declared among another object's modifiers */
	fx_compile(&x, "sphere { 0, 1 #declare S = box { 0, 1 } translate x }\nobject { S }");
	assert_int_equal(x.r.scene->nobjects, 2);
	assert_int_equal(obj(&x, 1)->kind, SHAPE_BOX);
	assert_near(world(obj(&x, 0), v3(0, 0, 0)).x, 1, 0);
	fx_release(&x);
}

static void shape__may_start_from_an_identifier(void **state)
{
	struct fx_run x;
	const struct scene_object *o;
	(void)state;
	fx_compile(&x, "#declare S = sphere { 0, 2 }\nsphere { S translate 3*x }");
	o = obj(&x, 0);
	assert_int_equal(o->kind, SHAPE_SPHERE);
	assert_near(o->u.sphere.radius, 2, 0);
	assert_near(world(o, v3(0, 0, 0)).x, 3, 0);
	fx_release(&x);
}

static void transform_block__composes_in_order_and_inverts(void **state)
{
	struct fx_run x;
	vec3 p;
	(void)state;
	fx_compile(&x, "#declare T = transform { scale 2 translate x }\n"
		       "sphere { 0, 1 transform { T inverse } }\nsphere { 0, 1 transform T }");
	p = world(obj(&x, 0), v3(1, 0, 0)); /* (1 - 1) / 2 */
	assert_near(p.x, 0, 1e-15);
	p = world(obj(&x, 1), v3(1, 0, 0)); /* 1 * 2 + 1 */
	assert_near(p.x, 3, 1e-15);
	fx_release(&x);
}

static void csg__members_then_modifiers_lights_kept(void **state)
{
	struct fx_run x;
	const struct scene_object *o;
	(void)state;
	fx_compile(&x, "difference { box { -1, 1 } sphere { 0, 1.2 } light_source { 0, 1 } inverse no_shadow }");
	o = obj(&x, 0);
	assert_int_equal(o->kind, SHAPE_DIFFERENCE);
	assert_int_equal(o->u.csg.n, 2);
	assert_true(o->flags & OBJ_INVERSE);
	assert_true(o->flags & OBJ_NO_SHADOW);
	assert_int_equal(x.r.scene->nlights, 1);
	fx_release(&x);
	/* an object after the modifiers is an error, as in POV-Ray */
	fx_compile(&x, "union { sphere { 0, 1 } box { 0, 1 } translate x sphere { 0, 1 } }");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "t.scene:1:50: error: expected an object modifier or '}' to close 'union', "
				   "found keyword 'sphere'"));
	fx_release(&x);
}

static void disc__hole_and_flag_values(void **state)
{
	struct fx_run x;
	const struct scene_object *o;
	(void)state;
	fx_compile(&x, "disc { 0, y, 2, 1 hollow off }\nsphere { 0, 1 hollow no_image 0 no_reflection }");
	o = obj(&x, 0);
	assert_near(o->u.disc.hole, 1, 0);
	assert_false(o->flags & OBJ_HOLLOW);
	o = obj(&x, 1);
	assert_true(o->flags & OBJ_HOLLOW);
	assert_false(o->flags & OBJ_NO_IMAGE);
	assert_true(o->flags & OBJ_NO_REFLECTION);
	fx_release(&x);
}

static void errors__one_per_statement_and_recovery(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "sphere <0,0,0>, 1 }\nsphere { 0, 1 pigment rgb 1 }\nbox { 0, 1 }\ntorus { 1 }");
	assert_false(x.ok);
	assert_int_equal(x.r.nerrors, 3);
	assert_true(fx_contains(&x, "t.scene:1:8: error: expected '{' after 'sphere', found '<'"));
	assert_true(fx_contains(&x, "t.scene:2:23: error: expected '{' after 'pigment', found keyword 'rgb'"));
	assert_true(fx_contains(&x, "t.scene:4:11: error: expected a numeric expression, found '}'"));
	fx_release(&x);
	/* transformation items read from inside item bodies use the grammar */
	fx_compile(&x, "sphere { 0, 1 pigment { checker scale 0 } }");
	assert_true(x.ok);
	assert_true(fx_contains(&x, "warning: scale by 0 (in x y z) changed to 1"));
	fx_release(&x);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(commas__optional_between_the_values_of_a_shape),
		cmocka_unit_test(directive__between_any_two_tokens_of_an_item),
		cmocka_unit_test(shape__may_start_from_an_identifier),
		cmocka_unit_test(transform_block__composes_in_order_and_inverts),
		cmocka_unit_test(csg__members_then_modifiers_lights_kept),
		cmocka_unit_test(disc__hole_and_flag_values),
		cmocka_unit_test(errors__one_per_statement_and_recovery),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
