/* test_eval.c - scene items and their POV-Ray semantics, through strahl_compile. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "front_fixtures.h"

static struct scene *ok_scene(struct fx_run *x, const char *text)
{
	fx_compile(x, text);
	if (!x->ok)
		fprintf(stderr, "%s", x->out);
	assert_true(x->ok);
	return x->r.scene;
}

static void texture__given_before_a_transform__moves_with_the_object(void **state)
{
	struct fx_run x;
	struct scene *s;
	(void)state;
	s = ok_scene(&x, "sphere { 0, 1 pigment { gradient x } translate x*0.25 }\n"
			 "sphere { 0, 1 translate x*0.25 pigment { gradient x } }\n");
	assert_non_null(s->objects[0]->texture->layers[0].pigment->trans);
	assert_near(s->objects[0]->texture->layers[0].pigment->trans->m[3][0], 0.25, 0);
	assert_null(s->objects[1]->texture->layers[0].pigment->trans);
	assert_near(s->objects[1]->trans->m[3][0], 0.25, 0);
	fx_release(&x);
}

static void csg__transform__goes_to_every_child_and_its_texture(void **state)
{
	struct fx_run x;
	struct scene *s;
	struct scene_object *u, *a, *b;
	(void)state;
	s = ok_scene(&x, "union { sphere { 0, 1 pigment { rgb 1 } } box { 0, 1 translate y } scale 2 translate z }\n");
	u = s->objects[0];
	assert_int_equal(u->kind, SHAPE_UNION);
	assert_null(u->trans);
	a = u->u.csg.children[0];
	b = u->u.csg.children[1];
	assert_near(a->trans->m[0][0], 2, 0);
	assert_near(a->trans->m[3][2], 1, 0);
	assert_near(b->trans->m[3][1], 2, 0);
	assert_near(b->trans->m[3][2], 1, 0);
	assert_near(a->texture->layers[0].pigment->trans->m[0][0], 2, 0);
	fx_release(&x);
}

static void csg__children_without_texture__share_the_parents(void **state)
{
	struct fx_run x;
	struct scene *s;
	struct scene_object *u;
	(void)state;
	s = ok_scene(&x, "union { sphere { 0, 1 } sphere { x, 1 pigment { rgb <1,0,0> } } pigment { rgb <0,1,0> } "
			 "translate y }\n");
	u = s->objects[0];
	assert_ptr_equal(u->u.csg.children[0]->texture, u->texture);
	assert_near(u->texture->layers[0].pigment->colour.g, 1, 0);
	assert_near(u->u.csg.children[1]->texture->layers[0].pigment->colour.r, 1, 0);
	fx_release(&x);
}

static void default_texture__is_taken_when_the_object_is_placed(void **state)
{
	struct fx_run x;
	struct scene *s;
	(void)state;
	s = ok_scene(&x, "#declare S = sphere { 0, 1 }\n#default { pigment { rgb <1,0,0> } }\nobject { S }\n"
			 "#default { finish { ambient 0.3 } }\n#default { finish { diffuse 0.2 } }\nsphere { 0, 1 }\n");
	assert_near(s->objects[0]->texture->layers[0].pigment->colour.r, 1, 0);
	assert_near(s->objects[1]->texture->layers[0].finish->ambient.r, 0.3, 0);
	assert_near(s->objects[1]->texture->layers[0].finish->diffuse, 0.2, 0);
	assert_near(s->objects[0]->texture->layers[0].finish->ambient.r, 0.1, 0);
	fx_release(&x);
}

static void every_leaf__has_a_texture_after_compile(void **state)
{
	struct fx_run x;
	struct scene *s;
	(void)state;
	s = ok_scene(&x, "difference { box { -1, 1 } sphere { 0, 1.2 } }\nplane { y, 0 }\n");
	assert_non_null(s->objects[0]->u.csg.children[0]->texture);
	assert_non_null(s->objects[0]->u.csg.children[1]->texture);
	assert_non_null(s->objects[1]->texture);
	assert_near(s->objects[1]->texture->layers[0].finish->diffuse, 0.6, 0);
	fx_release(&x);
}

static void layered_textures__last_written_is_the_top_layer(void **state)
{
	struct fx_run x;
	struct scene *s;
	(void)state;
	s = ok_scene(&x, "#declare T = texture { pigment { rgb <1,0,0> } } texture { pigment { rgbt <0,1,0,0.5> } }\n"
			 "sphere { 0, 1 texture { T } texture { pigment { rgbf <0,0,1,1> } } }\n");
	assert_int_equal(s->objects[0]->texture->nlayers, 3);
	assert_near(s->objects[0]->texture->layers[0].pigment->colour.b, 1, 0);
	assert_near(s->objects[0]->texture->layers[1].pigment->colour.t, 0.5, 0);
	assert_near(s->objects[0]->texture->layers[2].pigment->colour.r, 1, 0);
	fx_release(&x);
}

static void shapes__parse_rules__sort_box_and_normalise_plane_and_disc(void **state)
{
	struct fx_run x;
	struct scene *s;
	(void)state;
	s = ok_scene(&x, "box { <1,-2,3>, <-1,2,-3> }\nplane { <0,2,0>, 1 }\ndisc { 0, <0,0,3>, 2, 1 }\n"
			 "sphere { 1, 2 }\ncone { 0, 1, y, 0 open }\ntorus { 2, 0.5 }\n"
			 "smooth_triangle { 0, <0,0,2>, x, z, y, z }\npolygon { 4, <0,0>, <1,0>, <1,1>, <0,0> }\n");
	assert_near(s->objects[0]->u.box.lo.x, -1, 0);
	assert_near(s->objects[0]->u.box.hi.z, 3, 0);
	assert_near(s->objects[0]->u.box.lo.y, -2, 0);
	assert_near(s->objects[1]->u.plane.normal.y, 1, 0);
	assert_near(s->objects[1]->u.plane.d, 1, 0);
	assert_near(s->objects[2]->u.disc.normal.z, 1, 0);
	assert_near(s->objects[2]->u.disc.hole, 1, 0);
	assert_near(s->objects[3]->u.sphere.centre.y, 1, 0);
	assert_true(s->objects[4]->flags & OBJ_OPEN);
	assert_near(s->objects[5]->u.torus.minor, 0.5, 0);
	assert_near(s->objects[6]->u.triangle.n[0].z, 1, 0);
	assert_int_equal(s->objects[7]->u.polygon.npoints, 4);
	fx_release(&x);
}

static void mesh2__indices__are_read_and_checked(void **state)
{
	struct fx_run x;
	struct scene *s;
	(void)state;
	s = ok_scene(&x, "mesh2 { vertex_vectors { 4, 0, x, y, z } face_indices { 2, <0,1,2>, <0,2,3> } }\n"
			 "mesh { triangle { 0, x, y } smooth_triangle { 0, z, x, z, y, z } inside_vector z }\n");
	assert_int_equal(s->objects[0]->u.mesh->nvertices, 4);
	assert_int_equal(s->objects[0]->u.mesh->ntriangles, 2);
	assert_int_equal(s->objects[0]->u.mesh->tris[1].v[2], 3);
	assert_int_equal(s->objects[1]->u.mesh->ntriangles, 2);
	assert_true(s->objects[1]->u.mesh->has_inside_vector);
	fx_release(&x);
	fx_compile(&x, "mesh2 { vertex_vectors { 2, 0, x } face_indices { 1, <0,1,2> } }\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "face index 2 out of range"));
	fx_release(&x);
}

static void colours__forms__fill_the_channels_as_povray(void **state)
{
	struct fx_run x;
	struct scene *s;
	struct colour c[5];
	int i;
	(void)state;
	s = ok_scene(&x, "#declare C = color red 0.5 green 0.25;\n"
			 "sphere{0,1 pigment { color 0.5 }}\nsphere{0,1 pigment { rgbt <1,1,1,0.3> }}\n"
			 "sphere{0,1 pigment { C blue 1 }}\nsphere{0,1 pigment { rgb 1 filter 0.2 }}\n"
			 "sphere{0,1 pigment { C * 2 }}\n");
	for (i = 0; i < 5; i++)
		c[i] = s->objects[i]->texture->layers[0].pigment->colour;
	assert_near(c[0].f, 0.5, 0);
	assert_near(c[0].t, 0.5, 0);
	assert_near(c[1].t, 0.3, 0);
	assert_near(c[1].f, 0, 0);
	assert_near(c[2].r, 0.5, 0);
	assert_near(c[2].b, 1, 0);
	assert_near(c[3].f, 0.2, 0);
	assert_near(c[4].r, 1, 0);
	assert_near(c[4].g, 0.5, 0);
	fx_release(&x);
}

static void pigments__checker_and_gradient__get_defaults_and_maps(void **state)
{
	struct fx_run x;
	struct scene *s;
	const struct pigment *p, *q;
	(void)state;
	s = ok_scene(&x, "sphere{0,1 pigment { checker }}\n"
			 "sphere{0,1 pigment { gradient <0,2,0> color_map { [0 rgb 0] [0.5 rgb 1] } frequency 2 "
			 "phase 0.1 triangle_wave scale 2 }}\n");
	p = s->objects[0]->texture->layers[0].pigment;
	q = s->objects[1]->texture->layers[0].pigment;
	assert_int_equal(p->kind, PAT_CHECKER);
	assert_near(p->map->e[0].colour.b, 1, 0);
	assert_near(p->map->e[1].colour.g, 1, 0);
	assert_near(p->frequency, 0, 0);
	assert_int_equal(q->kind, PAT_GRADIENT);
	assert_near(q->vector.y, 1, 0);
	assert_int_equal(q->map->n, 2);
	assert_near(q->frequency, 2, 0);
	assert_near(q->phase, 0.1, 0);
	assert_int_equal(q->wave, WAVE_TRIANGLE);
	assert_near(q->trans->m[1][1], 2, 0);
	fx_release(&x);
}

static void finish__fields__are_stored(void **state)
{
	struct fx_run x;
	struct scene *s;
	const struct finish *f;
	(void)state;
	s = ok_scene(&x, "sphere{0,1 finish { ambient 0.2 diffuse 0.7 brilliance 2 phong 0.5 phong_size 20 "
			 "specular 0.3 roughness 0.1 metallic reflection { 0.1, 0.9 fresnel falloff 2 exponent 2 } "
			 "conserve_energy crand 0.05 emission 0.4 } }\n");
	f = s->objects[0]->texture->layers[0].finish;
	assert_near(f->ambient.g, 0.2, 0);
	assert_near(f->diffuse, 0.7, 0);
	assert_near(f->brilliance, 2, 0);
	assert_near(f->roughness_inv, 10, 1e-12);
	assert_near(f->metallic, 1, 0);
	assert_near(f->reflect_min.r, 0.1, 0);
	assert_near(f->reflect_max.b, 0.9, 0);
	assert_true(f->reflect_fresnel);
	assert_near(f->reflect_exponent_inv, 0.5, 0);
	assert_true(f->conserve_energy);
	assert_near(f->emission.r, 0.4, 0);
	fx_release(&x);
}

static void interior__fields__are_stored(void **state)
{
	struct fx_run x;
	struct scene *s;
	const struct interior *in;
	(void)state;
	s = ok_scene(&x, "sphere{0,1 interior { ior 1.5 fade_distance 2 fade_power 1001 fade_color rgb <1,0,0> "
			 "caustics 0.5 dispersion 1.1 } }\n");
	in = s->objects[0]->interior;
	assert_near(in->ior, 1.5, 0);
	assert_near(in->fade_power, 1001, 0);
	assert_near(in->fade_colour.r, 1, 0);
	assert_near(in->dispersion, 1.1, 0);
	fx_release(&x);
}

static void camera__look_at__is_finished_in_povray_order(void **state)
{
	struct fx_run x;
	struct scene *s;
	(void)state;
	s = ok_scene(&x, "camera { location <0,0,-5> look_at <0,0,0> angle 90 }\nsphere{0,1}\n");
	assert_true(s->has_camera);
	assert_near(s->camera.location.z, -5, 0);
	assert_near(s->camera.direction.z, 0.665, 1e-12);
	assert_near(s->camera.right.x, 1.33, 1e-12);
	fx_release(&x);
	fx_compile(&x, "camera { location 1 look_at 1 }\nsphere{0,1}\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "t.scene:1:1: error: camera look_at equals its location"));
	fx_release(&x);
}

static void light__spotlight_and_area__are_stored_and_transformed(void **state)
{
	struct fx_run x;
	struct scene *s;
	const struct light *l;
	(void)state;
	s = ok_scene(&x, "light_source { <0,10,0> color rgb 1 spotlight point_at 0 radius 10 falloff 20 "
			 "tightness 5 area_light x, z, 3, 4 adaptive 1 jitter translate x }\n"
			 "union { light_source { 0, 1 } sphere { 0, 1 } translate y*2 }\n");
	assert_int_equal(s->nlights, 2);
	l = s->lights[0];
	assert_int_equal(l->kind, LIGHT_SPOT);
	assert_near(l->location.x, 1, 0);
	assert_near(l->point_at.x, 1, 0);
	assert_near(l->radius_deg, 10, 0);
	assert_true(l->area);
	assert_int_equal(l->size2, 4);
	assert_true(l->jitter);
	assert_near(s->lights[1]->location.y, 2, 0);
	fx_release(&x);
	fx_compile(&x, "light_source { 0, 1 radius 5 }\n");
	assert_false(x.ok);
	fx_release(&x);
}

static void global_settings__gamma_and_limits__set_the_scene(void **state)
{
	struct fx_run x;
	struct scene *s;
	(void)state;
	s = ok_scene(&x, "global_settings { assumed_gamma 2.2 max_trace_level 300 adc_bailout 0.01 "
			 "ambient_light rgb 0.5 }\nbackground { rgb <0,0,1> }\nsphere{0,1}\n");
	assert_int_equal(s->gamma_mode, GAMMA_ASSUMED);
	assert_near(s->assumed_gamma, 2.2, 0);
	assert_int_equal(s->max_trace_level, 256);
	assert_near(s->ambient_light.r, 0.5, 0);
	assert_near(s->background.b, 1, 0);
	assert_near(s->background.t, 0, 0);
	assert_int_equal(x.r.nwarnings, 1);
	fx_release(&x);
	s = ok_scene(&x, "#version 3.7;\nsphere{0,1}\n");
	assert_int_equal(s->gamma_mode, GAMMA_IMPLIED);
	fx_release(&x);
	s = ok_scene(&x, "sphere{0,1}\n");
	assert_int_equal(s->gamma_mode, GAMMA_NONE);
	fx_release(&x);
}

static void transforms__block_with_inverse__inverts_the_whole_block(void **state)
{
	struct fx_run x;
	struct scene *s;
	(void)state;
	s = ok_scene(&x, "#declare T = transform { scale 2 translate x }\n"
			 "sphere { 0, 1 transform { T inverse } }\nsphere { 0, 1 transform T rotate <0,0,90> }\n"
			 "sphere { 0, 1 matrix <1,0,0, 0,1,0, 0,0,1, 1,2,3> }\n");
	assert_near(s->objects[0]->trans->m[0][0], 0.5, 1e-15);
	assert_near(s->objects[0]->trans->m[3][0], -0.5, 1e-15);
	assert_near(s->objects[1]->trans->m[3][1], 1, 1e-15);
	assert_near(s->objects[2]->trans->m[3][2], 3, 0);
	fx_release(&x);
}

static void scale_zero__warns_and_uses_one(void **state)
{
	struct fx_run x;
	struct scene *s;
	(void)state;
	s = ok_scene(&x, "sphere { 0, 1 scale <2, 0, 1> }\n");
	assert_int_equal(x.r.nwarnings, 1);
	assert_near(s->objects[0]->trans->m[1][1], 1, 0);
	assert_true(fx_contains(&x, "warning: scale by 0 (in y) changed to 1"));
	fx_release(&x);
}

static void object_flags__modifiers__are_set_and_inherited(void **state)
{
	struct fx_run x;
	struct scene *s;
	(void)state;
	s = ok_scene(&x, "union { sphere { 0, 1 hollow } sphere { 0, 1 inverse } no_shadow no_image }\n");
	assert_true(s->objects[0]->u.csg.children[0]->flags & OBJ_HOLLOW);
	assert_true(s->objects[0]->u.csg.children[1]->flags & OBJ_INVERSE);
	assert_true(s->objects[0]->u.csg.children[1]->flags & OBJ_NO_SHADOW);
	assert_true(s->objects[0]->u.csg.children[0]->flags & OBJ_NO_IMAGE);
	fx_release(&x);
}

static void loop__many_objects__are_all_placed(void **state)
{
	struct fx_run x;
	struct scene *s;
	(void)state;
	s = ok_scene(&x, "#for (I, 1, 1000) sphere { <I,0,0>, 1 pigment { rgb I/1000 } } #end\n");
	assert_int_equal(s->nobjects, 1000);
	assert_near(s->objects[999]->u.sphere.centre.x, 1000, 0);
	assert_near(s->objects[499]->texture->layers[0].pigment->colour.g, 0.5, 0);
	fx_release(&x);
}

static void light__looks_like__is_moved_to_the_light_and_placed_without_shadow(void **state)
{
	struct fx_run x;
	struct scene *s;
	(void)state;
	s = ok_scene(&x, "light_source { <1,2,3> rgb 1 looks_like { sphere { 0, 0.1 } } translate x }\n");
	assert_int_equal(s->nlights, 1);
	assert_int_equal(s->nobjects, 1);
	assert_ptr_equal(s->objects[0], s->lights[0]->looks_like);
	assert_true(s->objects[0]->flags & OBJ_NO_SHADOW);
	assert_near(s->objects[0]->trans->m[3][0], 2, 0);
	assert_near(s->objects[0]->trans->m[3][2], 3, 0);
	assert_non_null(s->objects[0]->texture);
	fx_release(&x);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(texture__given_before_a_transform__moves_with_the_object),
		cmocka_unit_test(csg__transform__goes_to_every_child_and_its_texture),
		cmocka_unit_test(csg__children_without_texture__share_the_parents),
		cmocka_unit_test(default_texture__is_taken_when_the_object_is_placed),
		cmocka_unit_test(every_leaf__has_a_texture_after_compile),
		cmocka_unit_test(layered_textures__last_written_is_the_top_layer),
		cmocka_unit_test(shapes__parse_rules__sort_box_and_normalise_plane_and_disc),
		cmocka_unit_test(mesh2__indices__are_read_and_checked),
		cmocka_unit_test(colours__forms__fill_the_channels_as_povray),
		cmocka_unit_test(pigments__checker_and_gradient__get_defaults_and_maps),
		cmocka_unit_test(finish__fields__are_stored),
		cmocka_unit_test(interior__fields__are_stored),
		cmocka_unit_test(camera__look_at__is_finished_in_povray_order),
		cmocka_unit_test(light__spotlight_and_area__are_stored_and_transformed),
		cmocka_unit_test(global_settings__gamma_and_limits__set_the_scene),
		cmocka_unit_test(transforms__block_with_inverse__inverts_the_whole_block),
		cmocka_unit_test(scale_zero__warns_and_uses_one),
		cmocka_unit_test(object_flags__modifiers__are_set_and_inherited),
		cmocka_unit_test(loop__many_objects__are_all_placed),
		cmocka_unit_test(light__looks_like__is_moved_to_the_light_and_placed_without_shadow),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
