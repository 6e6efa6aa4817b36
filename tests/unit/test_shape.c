/* test_shape.c - intersections, normals and inside tests of every shape. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "lower/rform.h"
#include "math/roots.h"
#include "strahl/lower.h"
#include "render/shape.h"
#include "render_fixtures.h"

/* Lower a scene holding just o (camera at the origin) and return its robj. */
static struct rform *one(struct scene *s, struct scene_object *o)
{
	fx_add(s, o);
	return lower_scene(s, 1);
}

static int sorted_hits(const struct robj *o, vec3 ro, vec3 rd, double *t, int cap)
{
	struct hit h[64];
	int n = shape_hits(o, ro, rd, 0, INFINITY, h, 64);
	for (int i = 0; i < n; i++)
		for (int j = i + 1; j < n; j++)
			if (h[j].t < h[i].t) {
				struct hit x = h[i];
				h[i] = h[j];
				h[j] = x;
			}
	for (int i = 0; i < n && i < cap; i++)
		t[i] = h[i].t;
	return n;
}

static void sphere_hit__ray_from_outside__returns_both_roots(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct rform *rf = one(s, fx_sphere(s, v3(0, 0, 5), 1, fx_tex(s, fx_rgb(1, 1, 1), NULL)));
	double t[4];
	assert_int_equal(sorted_hits(rf->obj[0], v3(0, 0, 0), v3(0, 0, 1), t, 4), 2);
	assert_near(t[0], 4, 1e-15);
	assert_near(t[1], 6, 1e-15);
	struct hit h;
	assert_true(shape_nearest(rf->obj[0], v3(0, 0, 0), v3(0, 0, 1), 0, INFINITY, &h));
	vec3 ns, ng;
	shape_normals(&h, v3(0, 0, 4), &ns, &ng);
	assert_near(ns.z, -1, 1e-15);
	lower_free(rf);
	scene_free(s);
}

static void sphere_hit__ray_from_inside__returns_far_root(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct rform *rf = one(s, fx_sphere(s, v3(0, 0, 0), 2, fx_tex(s, fx_rgb(1, 1, 1), NULL)));
	struct hit h;
	assert_true(shape_nearest(rf->obj[0], v3(0.5, 0, 0), v3(1, 0, 0), 0, INFINITY, &h));
	assert_near(h.t, 1.5, 1e-15);
	assert_true(shape_inside(rf->obj[0], v3(0.5, 0, 0)));
	assert_false(shape_inside(rf->obj[0], v3(2.5, 0, 0)));
	lower_free(rf);
	scene_free(s);
}

static void sphere_hit__sphere_behind_or_beside__misses(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct rform *rf = one(s, fx_sphere(s, v3(0, 0, -5), 1, fx_tex(s, fx_rgb(1, 1, 1), NULL)));
	struct hit h;
	assert_false(shape_nearest(rf->obj[0], v3(0, 0, 0), v3(0, 0, 1), 0, INFINITY, &h));
	assert_false(shape_nearest(rf->obj[0], v3(1.0000001, 0, 0), v3(0, 0, -1), 0, INFINITY, &h));
	assert_true(shape_nearest(rf->obj[0], v3(0.9999999, 0, 0), v3(0, 0, -1), 0, INFINITY, &h));
	lower_free(rf);
	scene_free(s);
}

static void sphere_hit__tiny_sphere_far_away__is_accurate(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct rform *rf = one(s, fx_sphere(s, v3(0, 0, 1e9), 1e-3, fx_tex(s, fx_rgb(1, 1, 1), NULL)));
	struct hit h;
	assert_true(shape_nearest(rf->obj[0], v3(0.0005, 0, 0), v3(0, 0, 1), 0, INFINITY, &h));
	double expect = 1e9 - sqrt(1e-6 - 0.25e-6);
	assert_near(h.t, expect, 4 * 1e9 * DBL_EPSILON);
	lower_free(rf);
	scene_free(s);
}

static void ellipsoid__scaled_sphere__hits_at_scaled_radius_with_normal(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct scene_object *o = fx_sphere(s, v3(0, 0, 0), 1, fx_tex(s, fx_rgb(1, 1, 1), NULL));
	struct xform sc;
	xform_scale(&sc, v3(2, 1, 1));
	fx_transform(s, o, &sc);
	struct rform *rf = one(s, o);
	assert_int_equal(rf->obj[0]->xk, XK_MATRIX);
	struct hit h;
	assert_true(shape_nearest(rf->obj[0], v3(-5, 0, 0), v3(1, 0, 0), 0, INFINITY, &h));
	assert_near(h.t, 3, 1e-14);
	/* normal at a point off the axis follows the inverse transpose */
	vec3 d = v3_norm(v3(1, 1, 0));
	vec3 ro = v3(-3, -3, 0);
	assert_true(shape_nearest(rf->obj[0], ro, d, 0, INFINITY, &h));
	vec3 P = v3_madd(ro, d, h.t), ns, ng;
	shape_normals(&h, P, &ns, &ng);
	vec3 expect = v3_norm(v3(P.x / 4, P.y, 0));
	assert_near(ns.x, expect.x, 1e-12);
	assert_near(ns.y, expect.y, 1e-12);
	assert_near(P.x * P.x / 4 + P.y * P.y, 1, 1e-12);
	lower_free(rf);
	scene_free(s);
}

static void sphere_fold__translate_and_uniform_scale__needs_no_matrix(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct scene_object *o = fx_sphere(s, v3(0, 0, 0), 1, fx_tex(s, fx_rgb(1, 1, 1), NULL));
	struct xform a, b;
	xform_scale(&a, v3(3, 3, 3));
	xform_translate(&b, v3(1, 2, 3));
	fx_transform(s, o, &a);
	fx_transform(s, o, &b);
	struct rform *rf = one(s, o);
	assert_int_equal(rf->obj[0]->xk, XK_NONE);
	assert_near(rf->obj[0]->g.sphere.r, 3, 1e-15);
	assert_near(rf->obj[0]->g.sphere.c.y, 2, 1e-15);
	lower_free(rf);
	scene_free(s);
}

static void box_hit__outside_inside_and_parallel_rays(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct rform *rf = one(s, fx_box(s, v3(-1, -1, -1), v3(1, 1, 1), fx_tex(s, fx_rgb(1, 1, 1), NULL)));
	const struct robj *o = rf->obj[0];
	struct hit h;
	vec3 ns, ng;
	assert_true(shape_nearest(o, v3(0, 0, -5), v3(0, 0, 1), 0, INFINITY, &h));
	assert_near(h.t, 4, 0);
	shape_normals(&h, v3(0, 0, -1), &ns, &ng);
	assert_near(ns.z, -1, 0);
	assert_true(shape_nearest(o, v3(0, 0, 0), v3(1, 0, 0), 0, INFINITY, &h));
	assert_near(h.t, 1, 0);
	shape_normals(&h, v3(1, 0, 0), &ns, &ng);
	assert_near(ns.x, 1, 0);
	/* axis-parallel ray lying exactly in the face plane y = 1: closed box */
	assert_true(shape_nearest(o, v3(-5, 1, 0), v3(1, 0, 0), 0, INFINITY, &h));
	assert_false(shape_nearest(o, v3(-5, 1.0000001, 0), v3(1, 0, 0), 0, INFINITY, &h));
	assert_true(shape_inside(o, v3(1, 1, 1)));
	assert_false(shape_inside(o, v3(1.0000001, 0, 0)));
	lower_free(rf);
	scene_free(s);
}

static void plane_hit__front_back_and_parallel(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct rform *rf = one(s, fx_plane(s, v3(0, 2, 0), 1, fx_tex(s, fx_rgb(1, 1, 1), NULL)));
	const struct robj *o = rf->obj[0];
	struct hit h;
	assert_true(shape_nearest(o, v3(0, 5, 0), v3(0, -1, 0), 0, INFINITY, &h));
	assert_near(h.t, 4, 0); /* plane{<0,2,0>,1} is y = 1 */
	assert_false(shape_nearest(o, v3(0, 5, 0), v3(1, 0, 0), 0, INFINITY, &h));
	assert_false(shape_nearest(o, v3(0, 5, 0), v3(0, 1, 0), 0, INFINITY, &h));
	assert_true(shape_inside(o, v3(0, 0, 0)));
	assert_false(shape_inside(o, v3(0, 2, 0)));
	assert_false(rf->obj[0]->bounded);
	lower_free(rf);
	scene_free(s);
}

static void cylinder_hit__side_caps_and_open(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct texture *t = fx_tex(s, fx_rgb(1, 1, 1), NULL);
	struct scene_object *c = fx_cylinder(s, v3(0, 0, 0), v3(0, 2, 0), 1, t);
	struct scene_object *c2 = fx_cylinder(s, v3(5, 0, 0), v3(5, 2, 0), 1, t);
	c2->flags |= OBJ_OPEN;
	fx_add(s, c);
	fx_add(s, c2);
	struct rform *rf = lower_scene(s, 1);
	double tt[4];
	/* through the side */
	assert_int_equal(sorted_hits(rf->obj[0], v3(-3, 1, 0), v3(1, 0, 0), tt, 4), 2);
	assert_near(tt[0], 2, 1e-15);
	assert_near(tt[1], 4, 1e-15);
	/* down the axis: both caps */
	assert_int_equal(sorted_hits(rf->obj[0], v3(0.5, 5, 0), v3(0, -1, 0), tt, 4), 2);
	assert_near(tt[0], 3, 1e-15);
	assert_near(tt[1], 5, 1e-15);
	struct hit h;
	vec3 ns, ng;
	assert_true(shape_nearest(rf->obj[0], v3(0.5, 5, 0), v3(0, -1, 0), 0, INFINITY, &h));
	shape_normals(&h, v3(0.5, 2, 0), &ns, &ng);
	assert_near(ns.y, 1, 1e-15);
	/* open: no caps */
	assert_int_equal(sorted_hits(rf->obj[1], v3(5.5, 5, 0), v3(0, -1, 0), tt, 4), 0);
	assert_true(shape_inside(rf->obj[0], v3(0.5, 1, 0.5)));
	assert_false(shape_inside(rf->obj[0], v3(0.5, 2.5, 0)));
	lower_free(rf);
	scene_free(s);
}

static void cone_hit__side_normal_and_caps(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct scene_object *o = fx_obj(s, SHAPE_CONE, fx_tex(s, fx_rgb(1, 1, 1), NULL));
	o->u.cone.base = v3(0, 0, 0);
	o->u.cone.base_radius = 1;
	o->u.cone.cap = v3(0, 1, 0);
	o->u.cone.cap_radius = 0;
	struct rform *rf = one(s, o);
	double tt[4];
	/* horizontal ray at y = 0.5: radius 0.5 */
	assert_int_equal(sorted_hits(rf->obj[0], v3(-2, 0.5, 0), v3(1, 0, 0), tt, 4), 2);
	assert_near(tt[0], 1.5, 1e-14);
	assert_near(tt[1], 2.5, 1e-14);
	struct hit h;
	vec3 ns, ng;
	assert_true(shape_nearest(rf->obj[0], v3(-2, 0.5, 0), v3(1, 0, 0), 0, INFINITY, &h));
	shape_normals(&h, v3(-0.5, 0.5, 0), &ns, &ng);
	assert_near(ns.x, -sqrt(0.5), 1e-12);
	assert_near(ns.y, sqrt(0.5), 1e-12);
	/* vertical ray hits side then the base cap */
	assert_int_equal(sorted_hits(rf->obj[0], v3(0.25, 5, 0), v3(0, -1, 0), tt, 4), 2);
	assert_near(tt[0], 4.25, 1e-14);
	assert_near(tt[1], 5, 1e-14);
	lower_free(rf);
	scene_free(s);
}

static void disc_hit__ring_between_hole_and_radius_only(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct scene_object *o = fx_obj(s, SHAPE_DISC, fx_tex(s, fx_rgb(1, 1, 1), NULL));
	o->u.disc.centre = v3(0, 0, 3);
	o->u.disc.normal = v3(0, 0, -1);
	o->u.disc.radius = 1;
	o->u.disc.hole = 0.5;
	struct rform *rf = one(s, o);
	struct hit h;
	assert_false(shape_nearest(rf->obj[0], v3(0.2, 0, 0), v3(0, 0, 1), 0, INFINITY, &h));
	assert_true(shape_nearest(rf->obj[0], v3(0.7, 0, 0), v3(0, 0, 1), 0, INFINITY, &h));
	assert_near(h.t, 3, 0);
	assert_false(shape_nearest(rf->obj[0], v3(1.2, 0, 0), v3(0, 0, 1), 0, INFINITY, &h));
	lower_free(rf);
	scene_free(s);
}

static void torus_hit__ray_along_x__finds_four_roots(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct scene_object *o = fx_obj(s, SHAPE_TORUS, fx_tex(s, fx_rgb(1, 1, 1), NULL));
	o->u.torus.major = 2;
	o->u.torus.minor = 0.5;
	struct rform *rf = one(s, o);
	double tt[4];
	assert_int_equal(sorted_hits(rf->obj[0], v3(-5, 0, 0), v3(1, 0, 0), tt, 4), 4);
	assert_near(tt[0], 2.5, 1e-12);
	assert_near(tt[1], 3.5, 1e-12);
	assert_near(tt[2], 6.5, 1e-12);
	assert_near(tt[3], 7.5, 1e-12);
	/* through the hole along y: none */
	assert_int_equal(sorted_hits(rf->obj[0], v3(0, 5, 0), v3(0, -1, 0), tt, 4), 0);
	struct hit h;
	vec3 ns, ng;
	assert_true(shape_nearest(rf->obj[0], v3(2, 5, 0), v3(0, -1, 0), 0, INFINITY, &h));
	assert_near(h.t, 4.5, 1e-12);
	shape_normals(&h, v3(2, 0.5, 0), &ns, &ng);
	assert_near(ns.y, 1, 1e-12);
	assert_true(shape_inside(rf->obj[0], v3(2.2, 0, 0)));
	assert_false(shape_inside(rf->obj[0], v3(0, 0, 0)));
	lower_free(rf);
	scene_free(s);
}

static void torus_hit__scaled_by_1e_minus_9__same_roots_relative(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct scene_object *o = fx_obj(s, SHAPE_TORUS, fx_tex(s, fx_rgb(1, 1, 1), NULL));
	o->u.torus.major = 2e-9;
	o->u.torus.minor = 0.5e-9;
	struct rform *rf = one(s, o);
	double tt[4];
	assert_int_equal(sorted_hits(rf->obj[0], v3(-5e-9, 0, 0), v3(1, 0, 0), tt, 4), 4);
	assert_near(tt[0] * 1e9, 2.5, 1e-9);
	assert_near(tt[3] * 1e9, 7.5, 1e-9);
	lower_free(rf);
	scene_free(s);
}

static void poly_roots__quartic_with_close_roots__finds_all(void **st)
{
	(void)st;
	/* (x-1)(x-1.001)(x-3)(x+2) */
	double r[4] = { 1, 1.001, 3, -2 };
	double c[5] = { 1, 0, 0, 0, 0 };
	for (int k = 0; k < 4; k++) {
		double n[5] = { 0 };
		for (int i = 0; i < 4; i++) {
			n[i + 1] += c[i];
			n[i] -= r[k] * c[i];
		}
		memcpy(c, n, sizeof c);
	}
	double out[4];
	int n = poly_roots_in(c, 4, -10, 10, out);
	assert_int_equal(n, 4);
	assert_near(out[0], -2, 1e-12);
	assert_near(out[1], 1, 1e-9);
	assert_near(out[2], 1.001, 1e-9);
	assert_near(out[3], 3, 1e-12);
}

static struct scene_object *tri(struct scene *s, vec3 a, vec3 b, vec3 c, struct texture *t)
{
	struct scene_object *o = fx_obj(s, SHAPE_TRIANGLE, t);
	o->u.triangle.p[0] = a;
	o->u.triangle.p[1] = b;
	o->u.triangle.p[2] = c;
	return o;
}

static void triangle_hit__shared_edge__is_watertight(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct texture *t = fx_tex(s, fx_rgb(1, 1, 1), NULL);
	fx_add(s, tri(s, v3(0, 0, 1), v3(1, 0, 1), v3(0, 1, 1), t));
	fx_add(s, tri(s, v3(1, 0, 1), v3(1, 1, 1), v3(0, 1, 1), t));
	struct rform *rf = lower_scene(s, 1);
	/* rays through points on the shared diagonal x + y = 1 */
	int missed = 0;
	for (int i = 1; i < 1000; i++) {
		double x = i / 1000.0;
		vec3 ro = v3(0.3, 0.2, -1);
		vec3 d = v3_sub(v3(x, 1 - x, 1), ro);
		struct hit h;
		bool a = shape_nearest(rf->obj[0], ro, d, 0, INFINITY, &h);
		bool b = shape_nearest(rf->obj[1], ro, d, 0, INFINITY, &h);
		if (!a && !b)
			missed++;
	}
	assert_int_equal(missed, 0);
	struct hit h;
	assert_true(shape_nearest(rf->obj[0], v3(0.25, 0.25, 0), v3(0, 0, 1), 0, INFINITY, &h));
	assert_near(h.t, 1, 0);
	assert_false(shape_nearest(rf->obj[0], v3(0.75, 0.75, 0), v3(0, 0, 1), 0, INFINITY, &h));
	lower_free(rf);
	scene_free(s);
}

static void smooth_triangle_normal__interpolates_vertex_normals(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct scene_object *o = tri(s, v3(0, 0, 1), v3(1, 0, 1), v3(0, 1, 1), fx_tex(s, fx_rgb(1, 1, 1), NULL));
	o->kind = SHAPE_SMOOTH_TRIANGLE;
	o->u.triangle.n[0] = v3(0, 0, -1);
	o->u.triangle.n[1] = v3(1, 0, -1);
	o->u.triangle.n[2] = v3(0, 1, -1);
	struct rform *rf = one(s, o);
	struct hit h;
	assert_true(shape_nearest(rf->obj[0], v3(0.5, 0, 0), v3(0, 0, 1), 0, INFINITY, &h));
	vec3 ns, ng;
	shape_normals(&h, v3(0.5, 0, 1), &ns, &ng);
	/* halfway along edge 0-1: (n0 + n1/|n1|) / 2, renormalized */
	vec3 e = v3_norm(v3_add(v3(0, 0, -1), v3_norm(v3(1, 0, -1))));
	assert_near(ns.x, e.x, 1e-12);
	assert_near(ns.z, e.z, 1e-12);
	assert_near(fabs(ng.z), 1, 1e-15);
	lower_free(rf);
	scene_free(s);
}

static void mesh_hit__nearest_triangle_and_its_texture(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct mesh_data *m = scene_alloc(s, sizeof *m);
	m->nvertices = 6;
	m->vertices = scene_alloc(s, 6 * sizeof(vec3));
	m->vertices[0] = v3(-1, -1, 2);
	m->vertices[1] = v3(1, -1, 2);
	m->vertices[2] = v3(0, 1, 2);
	m->vertices[3] = v3(-1, -1, 4);
	m->vertices[4] = v3(1, -1, 4);
	m->vertices[5] = v3(0, 1, 4);
	m->ntriangles = 2;
	m->tris = scene_alloc(s, 2 * sizeof *m->tris);
	for (int i = 0; i < 2; i++) {
		for (int k = 0; k < 3; k++) {
			m->tris[i].v[k] = 3 * (1 - i) + k;
			m->tris[i].n[k] = -1;
		}
		m->tris[i].tex = -1;
	}
	m->ntextures = 1;
	m->textures = scene_alloc(s, sizeof *m->textures);
	m->textures[0] = fx_tex(s, fx_rgb(1, 0, 0), NULL);
	m->tris[1].tex = 0;
	struct scene_object *o = fx_obj(s, SHAPE_MESH, fx_tex(s, fx_rgb(0, 1, 0), NULL));
	o->u.mesh = m;
	struct rform *rf = one(s, o);
	struct hit h;
	assert_true(shape_nearest(rf->obj[0], v3(0, 0, 0), v3(0, 0, 1), 0, INFINITY, &h));
	assert_near(h.t, 2, 1e-15);
	assert_int_equal(h.part, 1);
	assert_near(rf->obj[0]->g.mesh.tex[1]->layers[0].pig->colour.r, 1, 0);
	assert_near(rf->obj[0]->g.mesh.tex[0]->layers[0].pig->colour.g, 1, 0);
	double tt[4];
	assert_int_equal(sorted_hits(rf->obj[0], v3(0, 0, 0), v3(0, 0, 1), tt, 4), 2);
	lower_free(rf);
	scene_free(s);
}

static void mesh_inside__closed_tetrahedron_with_inside_vector(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct mesh_data *m = scene_alloc(s, sizeof *m);
	m->nvertices = 4;
	m->vertices = scene_alloc(s, 4 * sizeof(vec3));
	m->vertices[0] = v3(0, 0, 0);
	m->vertices[1] = v3(1, 0, 0);
	m->vertices[2] = v3(0, 1, 0);
	m->vertices[3] = v3(0, 0, 1);
	int f[4][3] = { { 0, 1, 2 }, { 0, 1, 3 }, { 0, 2, 3 }, { 1, 2, 3 } };
	m->ntriangles = 4;
	m->tris = scene_alloc(s, 4 * sizeof *m->tris);
	for (int i = 0; i < 4; i++) {
		for (int k = 0; k < 3; k++) {
			m->tris[i].v[k] = f[i][k];
			m->tris[i].n[k] = -1;
		}
		m->tris[i].tex = -1;
	}
	m->has_inside_vector = true;
	m->inside_vector = v3(0.3, 0.2, 0.9);
	struct scene_object *o = fx_obj(s, SHAPE_MESH, fx_tex(s, fx_rgb(1, 1, 1), NULL));
	o->u.mesh = m;
	struct xform t;
	xform_translate(&t, v3(5, 0, 0));
	fx_transform(s, o, &t);
	struct rform *rf = one(s, o);
	assert_int_equal(rf->obj[0]->xk, XK_TRANSLATE);
	assert_true(shape_inside(rf->obj[0], v3(5.2, 0.2, 0.2)));
	assert_false(shape_inside(rf->obj[0], v3(5.6, 0.6, 0.6)));
	assert_false(shape_inside(rf->obj[0], v3(0.2, 0.2, 0.2)));
	m->has_inside_vector = false;
	assert_false(shape_inside(rf->obj[0], v3(5.2, 0.2, 0.2)));
	lower_free(rf);
	scene_free(s);
}

static void polygon_hit__square_with_square_hole__even_odd(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct scene_object *o = fx_obj(s, SHAPE_POLYGON, fx_tex(s, fx_rgb(1, 1, 1), NULL));
	vec3 pts[10] = { v3(-2, -2, 1), v3(2, -2, 1), v3(2, 2, 1), v3(-2, 2, 1), v3(-2, -2, 1),
			 v3(-1, -1, 1), v3(1, -1, 1), v3(1, 1, 1), v3(-1, 1, 1), v3(-1, -1, 1) };
	o->u.polygon.npoints = 10;
	o->u.polygon.points = scene_alloc(s, sizeof pts);
	memcpy(o->u.polygon.points, pts, sizeof pts);
	struct rform *rf = one(s, o);
	struct hit h;
	assert_true(shape_nearest(rf->obj[0], v3(1.5, 0, 0), v3(0, 0, 1), 0, INFINITY, &h));
	assert_near(h.t, 1, 0);
	assert_false(shape_nearest(rf->obj[0], v3(0, 0, 0), v3(0, 0, 1), 0, INFINITY, &h));
	assert_false(shape_nearest(rf->obj[0], v3(2.5, 0, 0), v3(0, 0, 1), 0, INFINITY, &h));
	lower_free(rf);
	scene_free(s);
}

static struct rform *two_sphere_csg(struct scene *s, enum shape_kind k)
{
	struct texture *t = fx_tex(s, fx_rgb(1, 1, 1), NULL);
	struct scene_object *ch[2] = { fx_sphere(s, v3(0, 0, 5), 1, t), fx_sphere(s, v3(0, 0, 6), 1, t) };
	return one(s, fx_csg(s, k, 2, ch));
}

static void csg_union__returns_nearest_of_all_children(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct rform *rf = two_sphere_csg(s, SHAPE_UNION);
	double tt[8];
	/* a top-level union is split into its members, as POV-Ray links them */
	assert_int_equal((int)rf->nobj, 2);
	assert_int_equal(sorted_hits(rf->obj[0], v3(0, 0, 0), v3(0, 0, 1), tt, 8), 2);
	assert_near(tt[0], 4, 1e-15);
	assert_int_equal(sorted_hits(rf->obj[1], v3(0, 0, 0), v3(0, 0, 1), tt, 8), 2);
	assert_near(tt[1], 7, 1e-15);
	lower_free(rf);
	scene_free(s);
	/* inside another CSG it stays one: all hits of both members */
	s = fx_scene();
	{
		struct texture *t = fx_tex(s, fx_rgb(1, 1, 1), NULL);
		struct scene_object *ch[2] = { fx_sphere(s, v3(0, 0, 5), 1, t), fx_sphere(s, v3(0, 0, 6), 1, t) };
		struct scene_object *u = fx_csg(s, SHAPE_UNION, 2, ch);
		struct scene_object *big = fx_sphere(s, v3(0, 0, 5.5), 10, t);
		struct scene_object *both[2] = { u, big };
		rf = one(s, fx_csg(s, SHAPE_INTERSECTION, 2, both));
	}
	assert_int_equal(sorted_hits(rf->obj[0], v3(0, 0, 0), v3(0, 0, 1), tt, 8), 4);
	assert_near(tt[0], 4, 1e-15);
	assert_near(tt[3], 7, 1e-15);
	lower_free(rf);
	scene_free(s);
}

static void csg_merge__drops_internal_surfaces(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct rform *rf = two_sphere_csg(s, SHAPE_MERGE);
	double tt[8];
	assert_int_equal(sorted_hits(rf->obj[0], v3(0, 0, 0), v3(0, 0, 1), tt, 8), 2);
	assert_near(tt[0], 4, 1e-15);
	assert_near(tt[1], 7, 1e-15);
	lower_free(rf);
	scene_free(s);
}

static void csg_intersection__keeps_hits_inside_every_other_child(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct rform *rf = two_sphere_csg(s, SHAPE_INTERSECTION);
	double tt[8];
	assert_int_equal(sorted_hits(rf->obj[0], v3(0, 0, 0), v3(0, 0, 1), tt, 8), 2);
	assert_near(tt[0], 5, 1e-15);
	assert_near(tt[1], 6, 1e-15);
	assert_true(shape_inside(rf->obj[0], v3(0, 0, 5.5)));
	assert_false(shape_inside(rf->obj[0], v3(0, 0, 4.5)));
	lower_free(rf);
	scene_free(s);
}

/* Two boxes sharing their front face z = 1.5 (a scale of 3 makes the hit
 * points round): every ray through the face meets it, and the first child
 * wins the tie, whichever way P rounded against the other box's face. */
static void csg_intersection__coincident_faces__first_child_wins_every_ray(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct texture *t = fx_tex(s, fx_rgb(1, 1, 1), NULL);
	struct scene_object *ch[2] = { fx_box(s, v3(-1, -1, 0.5), v3(1, 1, 2), t),
				       fx_box(s, v3(0, -1, 0.5), v3(2, 1, 2), t) };
	struct scene_object *o = fx_csg(s, SHAPE_INTERSECTION, 2, ch);
	struct xform sc;
	xform_identity(&sc);
	xform_scale(&sc, v3(3, 3, 3));
	fx_transform(s, o, &sc);
	struct rform *rf = one(s, o);
	const struct robj *first = rf->obj[0]->g.csg.child[0];
	int bad = 0;
	for (int i = 1; i < 40; i++)
		for (int j = 1; j < 40; j++) {
			vec3 q = v3(3 * i / 40.0, 3 * (2 * j / 40.0 - 1), 1.5);
			struct hit h;
			vec3 d = v3_norm(q);
			if (!shape_nearest(rf->obj[0], v3(0, 0, 0), d, 0, INFINITY, &h) ||
			    h.obj != first || !(fabs(h.t * d.z - 1.5) <= 1e-14 * 1.5))
				bad++;
		}
	assert_int_equal(bad, 0);
	lower_free(rf);
	scene_free(s);
}

static void csg_difference__subtracts_later_children_with_flipped_normals(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct rform *rf = two_sphere_csg(s, SHAPE_DIFFERENCE);
	double tt[8];
	assert_int_equal(sorted_hits(rf->obj[0], v3(0, 0, 0), v3(0, 0, 1), tt, 8), 2);
	assert_near(tt[0], 4, 1e-15);
	assert_near(tt[1], 5, 1e-15);
	struct hit buf[8];
	int n = shape_hits(rf->obj[0], v3(0, 0, 0), v3(0, 0, 1), 4.5, INFINITY, buf, 8);
	assert_int_equal(n, 1);
	vec3 ns, ng;
	shape_normals(&buf[0], v3(0, 0, 5), &ns, &ng);
	/* the subtracted sphere is inverted: its outward normal -z is flipped */
	assert_near(ns.z, 1, 1e-15);
	assert_true(buf[0].flip);
	lower_free(rf);
	scene_free(s);
}

static void csg_inverse__flips_the_inside_test(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct scene_object *o = fx_sphere(s, v3(0, 0, 0), 1, fx_tex(s, fx_rgb(1, 1, 1), NULL));
	o->flags |= OBJ_INVERSE;
	struct rform *rf = one(s, o);
	assert_false(shape_inside(rf->obj[0], v3(0, 0, 0)));
	assert_true(shape_inside(rf->obj[0], v3(3, 0, 0)));
	lower_free(rf);
	scene_free(s);
}

static void convex_polyhedron__intersection_of_planes__is_a_cube(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct texture *t = fx_tex(s, fx_rgb(1, 1, 1), NULL);
	struct scene_object *ch[6];
	vec3 n[6] = { v3(1, 0, 0), v3(-1, 0, 0), v3(0, 1, 0), v3(0, -1, 0), v3(0, 0, 1), v3(0, 0, -1) };
	for (int i = 0; i < 6; i++)
		ch[i] = fx_plane(s, n[i], 1, t);
	struct rform *rf = one(s, fx_csg(s, SHAPE_INTERSECTION, 6, ch));
	double tt[8];
	assert_int_equal(sorted_hits(rf->obj[0], v3(0.5, 0.25, -4), v3(0, 0, 1), tt, 8), 2);
	assert_near(tt[0], 3, 1e-15);
	assert_near(tt[1], 5, 1e-15);
	assert_int_equal(sorted_hits(rf->obj[0], v3(1.5, 0, -4), v3(0, 0, 1), tt, 8), 0);
	lower_free(rf);
	scene_free(s);
}

/* a small deterministic generator for the agreement tests */
static double urand(uint32_t *s)
{
	*s = *s * 1664525u + 1013904223u;
	return (*s >> 8) / 16777216.0;
}

static void sphere_and_plane_records__random_rays__same_bits_as_shape_nearest(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct texture *tx = fx_tex(s, fx_rgb(1, 1, 1), NULL);
	fx_add(s, fx_sphere(s, v3(0.3, -0.2, 5), 1.25, tx));
	fx_add(s, fx_plane(s, v3(0.2, 1, -0.1), -0.75, tx));
	struct rform *rf = lower_scene(s, 1);
	const struct robj *sp = rf->obj[0], *pl = rf->obj[1];
	assert_int_equal(sp->kind, SHAPE_SPHERE);
	assert_int_equal(pl->kind, SHAPE_PLANE);
	uint32_t seed = 12345;
	int nhit_s = 0, nhit_p = 0, ninside = 0;
	for (int i = 0; i < 20000; i++) {
		/* origins around, on and inside the sphere; all directions */
		vec3 ro = v3(4 * urand(&seed) - 2 + 0.3, 4 * urand(&seed) - 2.2, 4 * urand(&seed) + 3);
		if (i % 7 == 0) /* exactly on the surface's own rounding */
			ro = v3_madd(sp->g.sphere.c, v3_norm(v3(urand(&seed) - 0.5, urand(&seed) - 0.5, 0.3)),
				     sp->g.sphere.r);
		vec3 rd = v3(urand(&seed) - 0.5, urand(&seed) - 0.5, urand(&seed) - 0.5);
		if (i % 3 == 0)
			rd = v3_norm(rd);
		double tmin = (i % 5 == 0) ? 0.5 * urand(&seed) : 0;
		double tmax = (i % 4 == 0) ? 1 + 5 * urand(&seed) : INFINITY;
		struct hit h;
		double t = -1;
		bool a = shape_nearest(sp, ro, rd, tmin, tmax, &h);
		bool b = shape_sphere_nearest(sp->g.sphere.c, sp->g.sphere.r, ro, rd, tmin, tmax, &t);
		assert_int_equal(a, b);
		if (a) {
			nhit_s++;
			assert_memory_equal(&h.t, &t, sizeof t);
			if (v3_len(v3_sub(ro, sp->g.sphere.c)) < sp->g.sphere.r)
				ninside++;
		}
		a = shape_nearest(pl, ro, rd, tmin, tmax, &h);
		b = shape_plane_hit(pl->g.plane.n, pl->g.plane.d, ro, rd, tmin, tmax, &t);
		assert_int_equal(a, b);
		if (a) {
			nhit_p++;
			assert_memory_equal(&h.t, &t, sizeof t);
		}
	}
	/* the cases were all exercised */
	assert_true(nhit_s > 2000);
	assert_true(nhit_p > 2000);
	assert_true(ninside > 100);
	lower_free(rf);
	scene_free(s);
}

static void sphere_roots__ray_from_inside__returns_far_root_as_nearest(void **st)
{
	(void)st;
	double t0, t1, t;
	assert_true(shape_sphere_roots(v3(0, 0, 5), 2, v3(0, 0, 5), v3(0, 0, 1), &t0, &t1));
	assert_near(t0, -2, 1e-15);
	assert_near(t1, 2, 1e-15);
	assert_true(shape_sphere_nearest(v3(0, 0, 5), 2, v3(0, 0, 5), v3(0, 0, 1), 0, INFINITY, &t));
	assert_near(t, 2, 1e-15);
	/* the far root beyond tmax: no hit */
	assert_false(shape_sphere_nearest(v3(0, 0, 5), 2, v3(0, 0, 5), v3(0, 0, 1), 0, 1.5, &t));
	/* a miss by 1e-9 of the radius */
	assert_false(shape_sphere_roots(v3(0, 0, 5), 1, v3(1 + 1e-9, 0, 0), v3(0, 0, 1), &t0, &t1));
	/* a plane seen edge-on is never hit */
	assert_false(shape_plane_hit(v3(0, 1, 0), 0, v3(0, 0, 0), v3(1, 0, 0), 0, INFINITY, &t));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(sphere_hit__ray_from_outside__returns_both_roots),
		cmocka_unit_test(sphere_hit__ray_from_inside__returns_far_root),
		cmocka_unit_test(sphere_hit__sphere_behind_or_beside__misses),
		cmocka_unit_test(sphere_hit__tiny_sphere_far_away__is_accurate),
		cmocka_unit_test(ellipsoid__scaled_sphere__hits_at_scaled_radius_with_normal),
		cmocka_unit_test(sphere_fold__translate_and_uniform_scale__needs_no_matrix),
		cmocka_unit_test(box_hit__outside_inside_and_parallel_rays),
		cmocka_unit_test(plane_hit__front_back_and_parallel),
		cmocka_unit_test(cylinder_hit__side_caps_and_open),
		cmocka_unit_test(cone_hit__side_normal_and_caps),
		cmocka_unit_test(disc_hit__ring_between_hole_and_radius_only),
		cmocka_unit_test(torus_hit__ray_along_x__finds_four_roots),
		cmocka_unit_test(torus_hit__scaled_by_1e_minus_9__same_roots_relative),
		cmocka_unit_test(poly_roots__quartic_with_close_roots__finds_all),
		cmocka_unit_test(triangle_hit__shared_edge__is_watertight),
		cmocka_unit_test(smooth_triangle_normal__interpolates_vertex_normals),
		cmocka_unit_test(mesh_hit__nearest_triangle_and_its_texture),
		cmocka_unit_test(mesh_inside__closed_tetrahedron_with_inside_vector),
		cmocka_unit_test(polygon_hit__square_with_square_hole__even_odd),
		cmocka_unit_test(csg_union__returns_nearest_of_all_children),
		cmocka_unit_test(csg_merge__drops_internal_surfaces),
		cmocka_unit_test(csg_intersection__keeps_hits_inside_every_other_child),
		cmocka_unit_test(csg_intersection__coincident_faces__first_child_wins_every_ray),
		cmocka_unit_test(csg_difference__subtracts_later_children_with_flipped_normals),
		cmocka_unit_test(csg_inverse__flips_the_inside_test),
		cmocka_unit_test(convex_polyhedron__intersection_of_planes__is_a_cube),
		cmocka_unit_test(sphere_and_plane_records__random_rays__same_bits_as_shape_nearest),
		cmocka_unit_test(sphere_roots__ray_from_inside__returns_far_root_as_nearest),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
