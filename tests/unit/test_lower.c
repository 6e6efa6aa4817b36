/* test_lower.c - the render form: folding, inheritance, CSG rewriting. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "lower/rform.h"
#include "strahl/lower.h"
#include "render_fixtures.h"

static void difference__becomes_intersection_with_inverted_later_children(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct texture *t = fx_tex(s, fx_rgb(1, 1, 1), NULL);
	struct scene_object *ch[2] = { fx_sphere(s, v3(0, 0, 5), 1, NULL), fx_sphere(s, v3(0, 0, 6), 1, NULL) };
	struct scene_object *d = fx_csg(s, SHAPE_DIFFERENCE, 2, ch);
	d->texture = t;
	d->flags |= OBJ_NO_SHADOW;
	fx_add(s, d);
	struct rform *rf = lower_scene(s, 1);
	const struct robj *o = rf->obj[0];
	assert_int_equal(o->kind, SHAPE_INTERSECTION);
	assert_int_equal(o->g.csg.n, 2);
	assert_false(o->g.csg.child[0]->flags & OBJ_INVERSE);
	assert_true(o->g.csg.child[1]->flags & OBJ_INVERSE);
	/* texture inherited, no_shadow pushed down, default interior */
	assert_ptr_equal(o->g.csg.child[1]->tex, o->g.csg.child[0]->tex);
	assert_true(o->g.csg.child[1]->flags & OBJ_NO_SHADOW);
	assert_near(o->g.csg.child[0]->interior->ior, 1, 0);
	assert_true(rf->features & FEAT_CSG);
	/* bounds of the difference: those of the first child */
	assert_true(o->bounded);
	assert_near(o->hi.z, 6, 0);
	lower_free(rf);
	scene_free(s);
}

static void textures__shared_scene_texture__lowered_once_and_opacity_known(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct texture *t = fx_tex(s, fx_rgb(1, 1, 1), NULL);
	struct texture *g = fx_tex(s, fx_rgbft(1, 1, 1, 0.5, 0), NULL);
	fx_add(s, fx_sphere(s, v3(0, 0, 5), 1, t));
	fx_add(s, fx_sphere(s, v3(3, 0, 5), 1, t));
	fx_add(s, fx_sphere(s, v3(6, 0, 5), 1, g));
	struct rform *rf = lower_scene(s, 1);
	assert_ptr_equal(rf->obj[0]->tex, rf->obj[1]->tex);
	assert_true(rf->obj[0]->tex->opaque);
	assert_false(rf->obj[2]->tex->opaque);
	assert_true(rf->features & FEAT_TRANSPARENCY);
	assert_false(rf->features & FEAT_REFRACTION);
	lower_free(rf);
	scene_free(s);
}

static void plane__any_affine_transform__is_folded_exactly(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct scene_object *p = fx_plane(s, v3(0, 1, 0), 1, fx_tex(s, fx_rgb(1, 1, 1), NULL));
	struct xform r, t;
	xform_rotate(&r, v3(0, 0, 90)); /* y -> -x */
	xform_translate(&t, v3(5, 0, 0));
	fx_transform(s, p, &r);
	fx_transform(s, p, &t);
	fx_add(s, p);
	struct rform *rf = lower_scene(s, 1);
	const struct robj *o = rf->obj[0];
	assert_int_equal(o->xk, XK_NONE);
	assert_near(o->g.plane.n.x, -1, 0);
	assert_near(o->g.plane.d, -4, 1e-15); /* -x = -4, i.e. x = 4 */
	assert_true(rf->features & FEAT_TRANSFORMS);
	lower_free(rf);
	scene_free(s);
}

static void lights__spot_cosines_and_centred_positions(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	fx_camera(s, v3(0, 0, 10), v3(0, 0, 20));
	struct light *l = fx_light(s, v3(1, 2, 3), fx_rgb(1, 1, 1));
	l->kind = LIGHT_SPOT;
	l->radius_deg = 60;
	l->point_at = v3(1, 2, 13);
	struct rform *rf = lower_scene(s, 1);
	assert_near(rf->lights[0].pos.z, -7, 0);
	assert_near(rf->lights[0].cos_radius, 0.5, 1e-15);
	assert_near(rf->lights[0].dir.z, 1, 0);
	assert_true(rf->features & FEAT_SPOTLIGHTS);
	assert_true(rf->features & FEAT_SHADOWS);
	lower_free(rf);
	scene_free(s);
}

static void prim_records__leaf_order__plain_spheres_and_planes_inline_the_rest_by_object(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct texture *t = fx_tex(s, fx_rgb(1, 1, 1), NULL);
	fx_add(s, fx_plane(s, v3(0, 1, 0), -1, t));
	for (int i = 0; i < 9; i++) {
		struct scene_object *o = fx_sphere(s, v3(i * 3.0, 0, 5 + (i % 3)), 0.5 + 0.1 * i, t);
		if (i == 4)
			o->flags |= OBJ_NO_SHADOW | OBJ_INVERSE;
		fx_add(s, o);
	}
	/* a non-uniformly scaled sphere keeps its matrix: tested by object */
	struct scene_object *e = fx_sphere(s, v3(0, 4, 5), 1, t);
	struct xform sc;
	xform_scale(&sc, v3(2, 1, 1));
	fx_transform(s, e, &sc);
	fx_add(s, e);
	fx_add(s, fx_box(s, v3(-1, 6, 4), v3(1, 7, 6), t));
	struct rform *rf = lower_scene(s, 1);
	assert_int_equal(rf->nunbounded, 1);
	assert_int_equal(rf->uprim[0].kind, RPRIM_PLANE);
	assert_ptr_equal(rf->uprim[0].u.x.o, rf->obj[rf->unbounded[0]]);
	assert_near(rf->uprim[0].c.y, rf->obj[rf->unbounded[0]]->g.plane.n.y, 0);
	assert_near(rf->uprim[0].r, rf->obj[rf->unbounded[0]]->g.plane.d, 0);
	assert_int_equal(rf->bvh.nitems, 11);
	int nsph = 0, nobj = 0;
	for (size_t i = 0; i < rf->bvh.nitems; i++) {
		const struct rprim *p = &rf->prim[i];
		const struct robj *o = p->u.x.o;
		/* each record is one of the objects, once */
		size_t k = 0;
		while (k < rf->nobj && rf->obj[k] != o)
			k++;
		assert_true(k < rf->nobj);
		for (size_t j = 0; j < i; j++)
			assert_ptr_not_equal(rf->prim[j].u.x.o, o);
		assert_int_equal(p->u.x.flags, o->flags);
		assert_int_equal(p->rank, o->rank);
		if (p->kind == RPRIM_SPHERE) {
			nsph++;
			assert_int_equal(o->kind, SHAPE_SPHERE);
			assert_int_equal(o->xk, XK_NONE);
			assert_near(p->c.x, o->g.sphere.c.x, 0);
			assert_near(p->c.z, o->g.sphere.c.z, 0);
			assert_near(p->r, o->g.sphere.r, 0);
		} else {
			assert_int_equal(p->kind, RPRIM_OBJ);
			nobj++;
		}
	}
	assert_int_equal(nsph, 9);
	assert_int_equal(nobj, 2);
	/* every leaf's items are records [off, off + count) */
	for (size_t i = 0; i < rf->bvh.nnodes; i++) {
		const struct bvh_node *nd = &rf->bvh.nodes[i];
		if (nd->count > 0)
			assert_true((size_t)nd->off + (size_t)nd->count <= rf->bvh.nitems);
	}
	lower_free(rf);
	scene_free(s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(difference__becomes_intersection_with_inverted_later_children),
		cmocka_unit_test(textures__shared_scene_texture__lowered_once_and_opacity_known),
		cmocka_unit_test(plane__any_affine_transform__is_folded_exactly),
		cmocka_unit_test(lights__spot_cosines_and_centred_positions),
		cmocka_unit_test(prim_records__leaf_order__plain_spheres_and_planes_inline_the_rest_by_object),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
