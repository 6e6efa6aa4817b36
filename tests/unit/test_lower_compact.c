/* test_lower_compact.c - compact spheres (lower/rform.h RPRIM_CSPHERE): a big
 * scene lowered with them traces as the same scene lowered with an robj
 * for every object (lower_scene_records): the same hits, bit for bit, on
 * objects whose records agree field by field, the same containers. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#include "lower/rform.h"
#include "strahl/lower.h"
#include "render/trace.h"
#include "render_fixtures.h"

static uint64_t rs = 0x9E3779B97F4A7C15ull;
static double ur(void)
{
	rs = rs * 6364136223846793005ull + 1442695040888963407ull;
	return (double)(rs >> 11) * (1.0 / 9007199254740992.0);
}

/* 1600 spheres on a 40 x 40 grid in every variety a compact sphere may and
 * may not take, some of them coincident (the tie goes to the first), and
 * a plane. */
static struct scene *mixed_scene(void)
{
	struct scene *s = fx_scene();
	fx_camera(s, v3(3, 9, -25), v3(0, 0, 0));
	struct finish *shiny = fx_finish(s), *dull = fx_finish(s);
	shiny->phong = 0.8;
	shiny->reflect_max = shiny->reflect_min = fx_rgb(0.15, 0.15, 0.15);
	dull->diffuse = 0.3;
	fx_add(s, fx_plane(s, v3(0, 1, 0), -1, fx_tex(s, fx_rgb(0.7, 0.7, 0.7), NULL)));
	for (int i = 0; i < 1600; i++) {
		int kind = i % 10;
		struct finish *f = kind < 4 ? shiny : kind < 7 ? dull : NULL;
		struct texture *t = fx_tex(s, fx_rgb(ur(), ur(), ur()), f);
		if (kind == 7)
			t->layers[0].finish = NULL; /* the default finish */
		if (kind == 8 && i % 20 == 8)
			t = fx_tex(s, fx_rgbft(ur(), ur(), ur(), 0.4, 0.2), shiny); /* lets light through */
		vec3 c = v3((i % 40) - 20, 0, (i / 40) - 20);
		if (i % 97 == 3) /* coincident with the previous one */
			c = v3(((i - 1) % 40) - 20, 0, ((i - 1) / 40) - 20);
		struct scene_object *o = fx_sphere(s, c, 0.2 + 0.25 * ur(), t);
		if (kind == 9 && i % 30 == 9)
			o->flags |= OBJ_NO_SHADOW;
		if (kind == 5)
			o->rad_importance = 0.5f;
		if (kind == 6 && i % 3 == 0) {
			struct xform x;
			xform_scale(&x, v3(1.5, 1.5, 1.5)); /* a similarity: folded */
			fx_transform(s, o, &x);
		}
		if (kind == 6 && i % 3 == 1) {
			struct xform x;
			xform_scale(&x, v3(1.5, 1, 1)); /* keeps its matrix */
			fx_transform(s, o, &x);
		}
		fx_add(s, o);
	}
	fx_light(s, v3(10, 20, -10), fx_rgb(1, 1, 1));
	return s;
}

static void same_object(const struct robj *a, const struct robj *b)
{
	assert_int_equal(a->kind, b->kind);
	assert_int_equal(a->flags, b->flags);
	assert_int_equal(a->xk, b->xk);
	assert_int_equal(a->rank, b->rank);
	assert_memory_equal(&a->mag, &b->mag, sizeof a->mag);
	assert_int_equal(a->bounded, b->bounded);
	assert_memory_equal(&a->lo, &b->lo, sizeof a->lo);
	assert_memory_equal(&a->hi, &b->hi, sizeof a->hi);
	assert_true(a->importance == b->importance);
	assert_int_equal(a->lgroup, b->lgroup);
	assert_int_equal(a->lg_noglobal, b->lg_noglobal);
	assert_memory_equal(a->interior, b->interior, sizeof *a->interior);
	assert_ptr_equal(a->itex, b->itex);
	assert_non_null(a->ikey);
	if (a->kind == SHAPE_SPHERE && a->xk == XK_NONE)
		assert_memory_equal(&a->g.sphere, &b->g.sphere, sizeof a->g.sphere);
	const struct rtex *ta = a->tex, *tb = b->tex;
	assert_int_equal(ta->n, tb->n);
	assert_int_equal(ta->opaque, tb->opaque);
	assert_int_equal(ta->has_normal, tb->has_normal);
	assert_ptr_equal(ta->pat, tb->pat);
	assert_ptr_equal(ta->layers, &ta->one);
	assert_memory_equal(ta->layers[0].fin, tb->layers[0].fin, sizeof *ta->layers[0].fin);
	assert_ptr_equal(ta->layers[0].nrm, tb->layers[0].nrm);
	assert_int_equal(ta->layers[0].pig->kind, tb->layers[0].pig->kind);
	assert_memory_equal(&ta->layers[0].pig->colour, &tb->layers[0].pig->colour, sizeof(struct colour));
}

static void compact_spheres__mixed_scene__trace_as_whole_records(void **st)
{
	(void)st;
	struct scene *s = mixed_scene();
	struct rform *a = lower_scene(s, 2), *b = lower_scene_records(s, 1);
	/* the plain ones compact: all but the filtered, no_shadow and
	 * non-uniformly scaled spheres and the plane */
	assert_int_equal(b->ncs, 0);
	assert_int_equal(b->nobj, 1601);
	assert_true(a->ncs > 1400 && a->nobj >= 2 && a->ncs + a->nobj == 1601);
	assert_int_equal(a->ntop, 1601);
	assert_int_equal(a->ncs_cls, 4); /* shiny, dull, dull with importance, default */
	assert_int_equal(a->features, b->features);
	assert_int_equal(a->map_depth, b->map_depth);
	assert_memory_equal(&a->fog_miss_depth, &b->fog_miss_depth, sizeof(double));
	struct tctx ca, cb;
	trace_ctx_init(&ca, a, 9, false);
	trace_ctx_init(&cb, b, 9, false);
	int nhit = 0, ncs = 0;
	for (int i = 0; i < 20000; i++) {
		vec3 ro = v3_sub(v3(44 * ur() - 22, 6 * ur() - 1, 44 * ur() - 22), a->origin);
		vec3 rd = v3_norm(v3(ur() - 0.5, ur() - 0.5, ur() - 0.5));
		if (i % 4 == 0) /* straight down the coincident pairs' axis */
			rd = v3(0, -1, 0);
		enum ray_type ty = i % 2 ? RT_CAMERA : RT_SHADOW;
		struct hit ha, hb;
		bool ga = trace_intersect(&ca, ro, rd, 0, INFINITY, ty, &ha);
		bool is_cs = ga && ca.hit_cs != NULL;
		bool gb = trace_intersect(&cb, ro, rd, 0, INFINITY, ty, &hb);
		assert_int_equal(ga, gb);
		if (!ga)
			continue;
		nhit++;
		ncs += is_cs;
		assert_memory_equal(&ha.t, &hb.t, sizeof ha.t);
		assert_int_equal(ha.part, hb.part);
		assert_int_equal(ha.flip, hb.flip);
		same_object(ha.obj, hb.obj);
		/* the point's containers: the same interiors in the same order */
		struct containers xa, xb;
		vec3 P = v3_madd(ro, rd, ha.t + 1e-3);
		trace_containers_at(a, P, &xa);
		trace_containers_at(b, P, &xb);
		assert_int_equal(xa.n, xb.n);
		for (int k = 0; k < xa.n; k++) {
			assert_memory_equal(&xa.ior[k], &xb.ior[k], sizeof(double));
			assert_int_equal(xa.hollow[k], xb.hollow[k]);
			assert_memory_equal(xa.in[k], xb.in[k], sizeof(struct interior));
		}
	}
	assert_true(nhit > 5000 && ncs > 3000);
	trace_ctx_release(&ca);
	trace_ctx_release(&cb);
	lower_free(a);
	lower_free(b);
	scene_free(s);
}

/* A kept hit's object outlives the hits traced after it (trace_level
 * shades one while its reflections are traced); the stack falls back. */
static void trace_intersect_kept__later_hits__leave_the_object_alone(void **st)
{
	(void)st;
	struct scene *s = mixed_scene();
	struct rform *a = lower_scene(s, 1);
	struct tctx c;
	trace_ctx_init(&c, a, 9, false);
	struct hit h1, h2;
	assert_true(trace_intersect_kept(&c, v3_sub(v3(0, 5, 0), a->origin), v3(0, -1, 0), 0, INFINITY, RT_CAMERA, &h1));
	assert_non_null(c.hit_cs);
	struct robj keep;
	memcpy(&keep, h1.obj, offsetof(struct robj, g) + sizeof keep.g.sphere);
	struct colour col = h1.obj->tex->layers[0].pig->colour;
	size_t mark = c.cs_sp;
	for (int i = 0; i < 100; i++) {
		vec3 ro = v3_sub(v3(40 * ur() - 20, 5, 40 * ur() - 20), a->origin);
		if (trace_intersect_kept(&c, ro, v3(0, -1, 0), 0, INFINITY, RT_CAMERA, &h2))
			(void)trace_intersect(&c, ro, v3(0, -1, 0), 0, INFINITY, RT_CAMERA, &h2);
	}
	assert_true(c.cs_sp > mark);
	assert_memory_equal(&keep.g.sphere, &h1.obj->g.sphere, sizeof keep.g.sphere);
	assert_int_equal(keep.rank, h1.obj->rank);
	assert_memory_equal(&col, &h1.obj->tex->layers[0].pig->colour, sizeof col);
	c.cs_sp = mark;
	trace_ctx_release(&c);
	lower_free(a);
	scene_free(s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(compact_spheres__mixed_scene__trace_as_whole_records),
		cmocka_unit_test(trace_intersect_kept__later_hits__leave_the_object_alone),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
