/* test_xform.c - affine transforms: inverses, normals, POV-Ray rotations. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "lower/rform.h"
#include "strahl/lower.h"
#include "render/shape.h"
#include "render_fixtures.h"

static void affine_inverse__general_matrix__multiplies_to_identity(void **st)
{
	(void)st;
	double a[4][3] = { { 2, 1, 0 }, { 0.5, 3, 1 }, { -1, 0.25, 4 }, { 7, -3, 11 } };
	double inv[4][3];
	assert_true(affine_inverse(inv, a));
	vec3 p = v3(0.3, -1.7, 2.9);
	vec3 q = xf_point((const double(*)[3])inv, xf_point((const double(*)[3])a, p));
	assert_near(q.x, p.x, 1e-14);
	assert_near(q.y, p.y, 1e-14);
	assert_near(q.z, p.z, 1e-14);
}

static void affine_inverse__singular_matrix__is_refused(void **st)
{
	(void)st;
	double a[4][3] = { { 1, 2, 3 }, { 2, 4, 6 }, { 0, 0, 1 }, { 0, 0, 0 } };
	double inv[4][3];
	assert_false(affine_inverse(inv, a));
}

static void rotate_y_90__takes_x_to_minus_z_and_z_to_x(void **st)
{
	(void)st;
	struct xform r;
	xform_rotate(&r, v3(0, 90, 0));
	vec3 a = xform_point(&r, v3(1, 0, 0)), b = xform_point(&r, v3(0, 0, 1));
	assert_near(a.z, -1, 0);
	assert_near(b.x, 1, 0);
}

static void rotate_xyz__applies_x_then_y(void **st)
{
	(void)st;
	struct xform r, rx, ry, c;
	xform_rotate(&r, v3(90, 90, 0));
	xform_rotate(&rx, v3(90, 0, 0));
	xform_rotate(&ry, v3(0, 90, 0));
	xform_compose(&c, &rx, &ry);
	vec3 p = xform_point(&r, v3(0, 1, 0)), q = xform_point(&c, v3(0, 1, 0));
	assert_near(p.x, 1, 1e-15);
	assert_near(q.x, 1, 1e-15);
	vec3 z = xform_point(&rx, v3(0, 1, 0));
	assert_near(z.z, 1, 0);
}

static void matrix_keyword__rows_fill_row_vector_matrix(void **st)
{
	(void)st;
	struct xform m;
	double v[12] = { 0, 0, 1, 0, 1, 0, 1, 0, 0, 0, 0, 1 };
	assert_true(xform_matrix(&m, v));
	vec3 p = xform_point(&m, v3(1, 0, 0));
	assert_near(p.x, 0, 0);
	assert_near(p.z, 2, 0);
}

static void normal_transform__uses_inverse_transpose(void **st)
{
	(void)st;
	struct xform s;
	xform_scale(&s, v3(1, 4, 1));
	/* plane x + y = 0 scaled in y: tangent (1,-1,0) becomes (1,-4,0) */
	vec3 n = v3_norm(xform_normal(&s, v3(1, 1, 0)));
	vec3 tg = xform_dir(&s, v3(1, -1, 0));
	assert_near(v3_dot(n, tg), 0, 1e-15);
}

static void lowering__rigid_transform__gets_fast_inverse_that_is_exact(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct scene_object *o = fx_obj(s, SHAPE_TORUS, fx_tex(s, fx_rgb(1, 1, 1), NULL));
	o->u.torus.major = 1;
	o->u.torus.minor = 0.25;
	struct xform r, t;
	xform_rotate(&r, v3(30, 40, 50));
	xform_translate(&t, v3(1, 2, 3));
	fx_transform(s, o, &r);
	fx_transform(s, o, &t);
	fx_add(s, o);
	struct rform *rf = lower_scene(s, 1);
	const struct robj *ro = rf->obj[0];
	assert_int_equal(ro->xk, XK_MATRIX);
	vec3 p = v3(0.5, -0.25, 2);
	vec3 q = xf_point(ro->xf.inv, xf_point(ro->xf.m, p));
	assert_near(q.x, p.x, 1e-14);
	assert_near(q.y, p.y, 1e-14);
	assert_near(q.z, p.z, 1e-14);
	lower_free(rf);
	scene_free(s);
}

static void lowering__camera_far_away__world_is_recentred_on_camera(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	fx_camera(s, v3(1e10, 0, 0), v3(1e10, 0, 1));
	fx_add(s, fx_sphere(s, v3(1e10 + 1, 2, 3), 1, fx_tex(s, fx_rgb(1, 1, 1), NULL)));
	struct rform *rf = lower_scene(s, 1);
	assert_near(rf->obj[0]->g.sphere.c.x, 1, 0);
	assert_near(rf->obj[0]->g.sphere.c.z, 3, 0);
	assert_int_equal(rf->obj[0]->xk, XK_NONE);
	lower_free(rf);
	scene_free(s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(affine_inverse__general_matrix__multiplies_to_identity),
		cmocka_unit_test(affine_inverse__singular_matrix__is_refused),
		cmocka_unit_test(rotate_y_90__takes_x_to_minus_z_and_z_to_x),
		cmocka_unit_test(rotate_xyz__applies_x_then_y),
		cmocka_unit_test(matrix_keyword__rows_fill_row_vector_matrix),
		cmocka_unit_test(normal_transform__uses_inverse_transpose),
		cmocka_unit_test(lowering__rigid_transform__gets_fast_inverse_that_is_exact),
		cmocka_unit_test(lowering__camera_far_away__world_is_recentred_on_camera),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
