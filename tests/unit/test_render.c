/* test_render.c - sampling, determinism, numerics at extreme scales,
 * self-intersection, features and statistics. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "lower/rform.h"
#include "strahl/lower.h"
#include "render/render_internal.h"
#include "render/tables.h"
#include "render/trace.h"
#include "render_fixtures.h"

/* ---- anti-aliasing: an edge at x = 0.3 inside pixel 5 (POVRAY_FACTS 9.3-9.5) */

static struct scene *edge_scene(void)
{
	struct scene *s = fx_scene();
	s->camera.kind = CAM_ORTHOGRAPHIC;
	s->camera.location = v3(5, 0, -1);
	s->camera.direction = v3(0, 0, 1);
	s->camera.right = v3(10, 0, 0);
	s->camera.up = v3(0, 1, 0);
	struct finish *f = fx_finish(s);
	f->ambient = fx_rgb(1, 1, 1);
	f->diffuse = 0;
	fx_add(s, fx_box(s, v3(5.3, -10, 0), v3(100, 10, 1), fx_tex(s, fx_rgb(1, 1, 1), f)));
	return s;
}

static double edge_pixel(int method, int depth, bool jitter)
{
	struct scene *s = edge_scene();
	struct render_opts o;
	render_opts_default(&o);
	o.width = 10;
	o.height = 1;
	o.aa_method = method;
	o.aa_depth = depth;
	o.jitter = jitter;
	struct image *im = fx_render_opts(s, &o);
	double v = fx_px(im, 5, 0)[0];
	/* neighbours stay flat */
	assert_near(fx_px(im, 4, 0)[0], 0, 0);
	assert_near(fx_px(im, 6, 0)[0], 1, 1e-7);
	img_free(im);
	scene_free(s);
	return v;
}

static void aa_off__edge_pixel__is_its_centre_sample(void **st)
{
	(void)st;
	assert_near(edge_pixel(0, 3, false), 1, 0);
}

static void aa_method1__edge_at_0_3__gives_0_7_and_0_6(void **st)
{
	(void)st;
	assert_near(edge_pixel(1, 3, false), 0.7, 1e-7);
	assert_near(edge_pixel(1, 2, false), 0.6, 1e-7);
}

static void aa_method2__edge_at_0_3__gives_0_625(void **st)
{
	(void)st;
	assert_near(edge_pixel(2, 3, false), 0.625, 1e-7);
}

static void aa_method1__frame_pixels__make_output_depend_on_block_size(void **st)
{
	(void)st;
	double v[2];
	int bs[2] = { 32, 4 };
	for (int k = 0; k < 2; k++) {
		struct scene *s = edge_scene();
		s->objects[0]->u.box.lo.x = 3.7; /* edge inside pixel 3, centre dark */
		struct render_opts o;
		render_opts_default(&o);
		o.width = 10;
		o.height = 1;
		o.aa_method = 1;
		o.jitter = false;
		o.block_size = bs[k];
		struct image *im = fx_render_opts(s, &o);
		v[k] = fx_px(im, 3, 0)[0];
		img_free(im);
		scene_free(s);
	}
	/* one block: pixel 4 differs from pixel 3, which gets supersampled
	 * (3 of 10 samples bright); blocks of 4: pixel 3 is only the frame of
	 * the block holding pixel 4, and frame pixels are never supersampled */
	assert_near(v[0], 0.3, 1e-7);
	assert_near(v[1], 0, 0);
}

static void spp__four_samples__averages_a_stratified_grid(void **st)
{
	(void)st;
	struct scene *s = edge_scene();
	struct render_opts o;
	render_opts_default(&o);
	o.width = 10;
	o.height = 1;
	o.spp = 4;
	o.jitter = false;
	struct image *im = fx_render_opts(s, &o);
	/* sample columns at 0.25 and 0.75: one of two is bright */
	assert_near(fx_px(im, 5, 0)[0], 0.5, 1e-7);
	img_free(im);
	scene_free(s);
}

/* ---- a general scene, built at any scale and offset ---------------------- */

static struct scene *general_scene(double k, vec3 T)
{
	struct scene *s = fx_scene();
	fx_camera(s, v3_add(v3_scale(v3(0, 2, -6), k), T), v3_add(v3_scale(v3(0, 1, 0), k), T));
	fx_light(s, v3_add(v3_scale(v3(4, 6, -5), k), T), fx_rgb(1, 1, 1));
	fx_add(s, fx_plane(s, v3(0, 1, 0), T.y, fx_tex(s, fx_rgb(0.8, 0.8, 0.8), NULL)));
	struct finish *f = fx_finish(s);
	f->phong = 1;
	fx_add(s, fx_sphere(s, v3_add(v3_scale(v3(-1.5, 1, 0), k), T), k, fx_tex(s, fx_rgb(1, .5, .25), f)));
	struct finish *m = fx_finish(s);
	m->reflect_min = m->reflect_max = fx_rgb(0.5, 0.5, 0.5);
	fx_add(s, fx_box(s, v3_add(v3_scale(v3(0.5, 0, -0.5), k), T), v3_add(v3_scale(v3(1.5, 1.2, 0.5), k), T),
			 fx_tex(s, fx_rgb(.2, .4, 1), m)));
	fx_add(s, fx_cylinder(s, v3_add(v3_scale(v3(-0.2, 0, -2), k), T), v3_add(v3_scale(v3(-0.2, 1.5, -2), k), T),
			      0.3 * k, fx_tex(s, fx_rgb(.2, .9, .2), NULL)));
	struct scene_object *g = fx_sphere(s, v3_add(v3_scale(v3(1.6, 0.5, -2.2), k), T), 0.5 * k,
					   fx_tex(s, fx_rgbft(1, 1, 1, 0.9, 0), NULL));
	g->interior = scene_alloc(s, sizeof *g->interior);
	*g->interior = interior_default();
	g->interior->ior = 1.5;
	fx_add(s, g);
	return s;
}

static struct image *render_general(double k, vec3 T, int threads, int aa)
{
	struct scene *s = general_scene(k, T);
	struct render_opts o;
	render_opts_default(&o);
	o.width = 64;
	o.height = 48;
	o.threads = threads;
	o.aa_method = aa;
	o.block_size = 16;
	struct image *im = fx_render_opts(s, &o);
	scene_free(s);
	return im;
}

static int count_differing(const struct image *a, const struct image *b, double tol)
{
	int n = 0;
	for (int i = 0; i < a->width * a->height; i++) {
		double d = 0;
		for (int c = 0; c < 4; c++)
			d = fmax(d, fabs(a->px[4 * i + c] - b->px[4 * i + c]));
		if (d > tol)
			n++;
	}
	return n;
}

static void threads_1_2_and_3__give_bit_identical_buffers(void **st)
{
	(void)st;
	for (int aa = 0; aa <= 2; aa++) {
		struct image *a = render_general(1, v3(0, 0, 0), 1, aa);
		struct image *b = render_general(1, v3(0, 0, 0), 2, aa);
		struct image *c = render_general(1, v3(0, 0, 0), 3, aa);
		size_t n = (size_t)a->width * a->height * 4 * sizeof(float);
		assert_memory_equal(a->px, b->px, n);
		assert_memory_equal(a->px, c->px, n);
		img_free(a);
		img_free(b);
		img_free(c);
	}
}

static void general_scene__scaled_1e_minus_12_1e12_or_moved_1e10__same_pixels(void **st)
{
	(void)st;
	struct image *ref = render_general(1, v3(0, 0, 0), 1, 0);
	/* the unit scene has real shadows and highlights to lose */
	double sum = 0;
	for (int i = 0; i < ref->width * ref->height; i++)
		sum += ref->px[4 * i];
	assert_true(sum > 1);
	double ks[3] = { 1e-12, 1e12, 1 };
	vec3 ts[3] = { v3(0, 0, 0), v3(0, 0, 0), v3(1e10, -1e10, 1e10) };
	for (int i = 0; i < 3; i++) {
		struct image *im = render_general(ks[i], ts[i], 1, 0);
		int n = count_differing(ref, im, 1e-4);
		if (n > 3)
			print_error("case %d: %d pixels differ\n", i, n);
		assert_true(n <= 3);
		img_free(im);
	}
	img_free(ref);
}

/* ---- secondary rays never re-hit their own surface at t ~ 0 --------------- */

static uint64_t rng_state = 88172645463325252ull;
static double urand(void)
{
	rng_state ^= rng_state << 13;
	rng_state ^= rng_state >> 7;
	rng_state ^= rng_state << 17;
	return (rng_state >> 11) * (1.0 / 9007199254740992.0);
}

static vec3 rand_dir(void)
{
	for (;;) {
		vec3 v = v3(2 * urand() - 1, 2 * urand() - 1, 2 * urand() - 1);
		double l = v3_len(v);
		if (l > 0.1 && l <= 1)
			return v3_scale(v, 1 / l);
	}
}

static void secondary_rays__from_random_hits__never_rehit_own_surface(void **st)
{
	(void)st;
	double scales[4] = { 1e-8, 1, 1e8, 1e-3 };
	vec3 offs[4] = { v3(0, 0, 0), v3(0, 0, 0), v3(0, 0, 0), v3(1e6, 1e6, -1e6) };
	int self_hits = 0, tried = 0;
	for (int si = 0; si < 4; si++) {
		double k = scales[si];
		vec3 T = offs[si];
		for (int kind = 0; kind < 3; kind++) {
			struct scene *s = fx_scene();
			struct texture *t = fx_tex(s, fx_rgb(1, 1, 1), NULL);
			vec3 c = v3_add(T, v3(0, 0, 0));
			if (kind == 0)
				fx_add(s, fx_sphere(s, c, k, t));
			else if (kind == 1)
				fx_add(s, fx_box(s, v3_sub(c, v3(k, 0.5 * k, 2 * k)), v3_add(c, v3(k, 0.5 * k, 2 * k)), t));
			else
				fx_add(s, fx_cylinder(s, v3_sub(c, v3(0, k, 0)), v3_add(c, v3(0, k, 0)), 0.7 * k, t));
			struct rform *rf = lower_scene(s, 1);
			struct tctx tc;
			trace_ctx_init(&tc, rf, 9, false);
			for (int i = 0; i < 2000; i++) {
				vec3 ro = v3_add(T, v3_scale(rand_dir(), 5 * k));
				vec3 aim = v3_add(T, v3_scale(v3(urand() - 0.5, urand() - 0.5, urand() - 0.5), k));
				vec3 rd = v3_norm(v3_sub(aim, ro));
				struct hit h;
				if (!trace_intersect(&tc, ro, rd, 0, INFINITY, RT_CAMERA, &h))
					continue;
				vec3 P = v3_madd(ro, rd, h.t), ns, ng;
				shape_normals(&h, P, &ns, &ng);
				/* outward: nothing to hit on a convex object */
				vec3 d = rand_dir();
				if (v3_dot(d, ng) < 0)
					d = v3_neg(d);
				vec3 o = trace_offset(P, ng, d, h.obj->mag, ro, h.t, rd);
				struct hit h2;
				tried++;
				if (trace_intersect(&tc, o, d, 0, INFINITY, RT_CAMERA, &h2))
					self_hits++;
				/* inward: the far side, never a root near 0 */
				d = v3_neg(d);
				o = trace_offset(P, ng, d, h.obj->mag, ro, h.t, rd);
				if (trace_intersect(&tc, o, d, 0, INFINITY, RT_CAMERA, &h2) && h2.t < 1e-9 * k)
					self_hits++;
			}
			trace_ctx_release(&tc);
			lower_free(rf);
			scene_free(s);
		}
	}
	assert_true(tried > 10000);
	assert_int_equal(self_hits, 0);
}

static void jittered_area_light_and_crand__threads_1_and_2__identical(void **st)
{
	(void)st;
	struct image *im[2];
	for (int k = 0; k < 2; k++) {
		struct scene *s = general_scene(1, v3(0, 0, 0));
		struct light *l = s->lights[0];
		l->area = true;
		l->axis1 = v3(1, 0, 0);
		l->axis2 = v3(0, 0, 1);
		l->size1 = l->size2 = 4;
		l->jitter = true;
		l->adaptive = 1;
		s->objects[0]->texture->layers[0].finish->crand = 0.2;
		struct render_opts o;
		render_opts_default(&o);
		o.width = 48;
		o.height = 36;
		o.threads = k + 1;
		o.block_size = 8;
		im[k] = fx_render_opts(s, &o);
		scene_free(s);
	}
	assert_memory_equal(im[0]->px, im[1]->px, (size_t)48 * 36 * 4 * sizeof(float));
	img_free(im[0]);
	img_free(im[1]);
}

static double quality_pixel(int q, int x, int y)
{
	struct scene *s = general_scene(1, v3(0, 0, 0));
	struct render_opts o;
	render_opts_default(&o);
	o.width = 64;
	o.height = 48;
	o.quality = q;
	struct image *im = fx_render_opts(s, &o);
	double v = fx_px(im, x, y)[0];
	img_free(im);
	scene_free(s);
	return v;
}

static void quality_levels__drop_lighting_shadows_and_reflection(void **st)
{
	(void)st;
	/* the orange sphere's centre pixel: flat pigment at quality 0-1 */
	int sx = 16, sy = 18;
	assert_near(quality_pixel(0, sx, sy), 1.0, 1e-7);
	assert_true(quality_pixel(9, sx, sy) < 1.0);
	/* a floor pixel in the sphere's shadow: lit below quality 4 */
	int fx = 12, fy = 30;
	double q3 = quality_pixel(3, fx, fy), q4 = quality_pixel(4, fx, fy);
	assert_true(q3 > q4 + 0.2);
}

static void noise_hash_and_jitter_tables__permutation_and_range(void **st)
{
	(void)st;
	render_tables_init(false); /* the hash and the jitter need no noise tables */
	static unsigned char seen[4096];
	memset(seen, 0, sizeof seen);
	for (int i = 0; i < 4096; i++) {
		unsigned h = render_hash(i);
		assert_true(h < 4096);
		seen[h]++;
	}
	for (int i = 0; i < 4096; i++)
		assert_int_equal(seen[i], 1);
	assert_true(render_hash(0) != 0 || render_hash(1) != 1);
	double lo = 1, hi = -1;
	for (int i = 0; i < 2000; i++) {
		double jx, jy, kx, ky;
		render_jitter2d(i * 0.37, i * 0.11, &jx, &jy);
		render_jitter2d(i * 0.37, i * 0.11, &kx, &ky);
		assert_true(jx == kx && jy == ky);
		lo = fmin(lo, fmin(jx, jy));
		hi = fmax(hi, fmax(jx, jy));
	}
	assert_true(lo >= -0.5 && hi < 0.5 && hi - lo > 0.9);
}

/* ---- features, statistics, cancel --------------------------------------- */

static void features__plain_scene__pays_only_for_what_it_uses(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	fx_add(s, fx_sphere(s, v3(0, 0, 5), 1, fx_tex(s, fx_rgb(1, 1, 1), NULL)));
	struct render_opts o;
	render_opts_default(&o);
	o.width = 16;
	o.height = 12;
	struct image *im = img_new(16, 12);
	struct render_stats st2;
	char err[64];
	assert_true(fx_render_scene(s, &o, im, &st2, err, sizeof err));
	assert_int_equal(st2.features & (FEAT_SHADOWS | FEAT_REFLECTION | FEAT_TRANSPARENCY | FEAT_TRANSFORMS), 0);
	assert_int_equal(st2.rays_camera, 16 * 12);
	assert_int_equal(st2.rays_shadow, 0);
	assert_int_equal(st2.rays_refracted, 0);
	assert_true(st2.bytes_render_form > 0);
	img_free(im);
	scene_free(s);

	s = general_scene(1, v3(0, 0, 0));
	im = img_new(16, 12);
	assert_true(fx_render_scene(s, &o, im, &st2, err, sizeof err));
	unsigned want = FEAT_SHADOWS | FEAT_REFLECTION | FEAT_TRANSPARENCY | FEAT_REFRACTION | FEAT_HIGHLIGHTS;
	assert_int_equal(st2.features & want, want);
	assert_true(st2.rays_shadow > 0);
	assert_true(st2.rays_reflected > 0);
	assert_true(st2.rays_refracted > 0);
	img_free(im);
	scene_free(s);
}

static void cancel__flag_set__render_returns_false(void **st)
{
	(void)st;
	struct scene *s = general_scene(1, v3(0, 0, 0));
	volatile sig_atomic_t flag = 1;
	struct render_opts o;
	render_opts_default(&o);
	o.width = 32;
	o.height = 24;
	o.cancel = &flag;
	struct image *im = img_new(32, 24);
	char err[64];
	struct render_stats st2;
	assert_false(fx_render_scene(s, &o, im, &st2, err, sizeof err));
	assert_int_equal(st2.rays_camera, 0);
	img_free(im);
	scene_free(s);
}

static int progress_calls;
static void on_progress(void *ud, double frac, uint64_t rays)
{
	(void)ud;
	(void)rays;
	if (frac > 0 && frac <= 1)
		progress_calls++;
}

static void progress__is_reported_with_fractions(void **st)
{
	(void)st;
	struct scene *s = general_scene(1, v3(0, 0, 0));
	struct render_opts o;
	render_opts_default(&o);
	o.width = 32;
	o.height = 24;
	o.block_size = 8;
	o.threads = 1;
	o.progress = on_progress;
	struct image *im = fx_render_opts(s, &o);
	assert_int_equal(progress_calls, 13); /* each of the 12 blocks, then 100% at the end */
	img_free(im);
	scene_free(s);
}

static uint32_t lcg(uint32_t *s)
{
	*s = *s * 1664525u + 1013904223u;
	return *s >> 8;
}

static double u01(uint32_t *s) { return lcg(s) / 16777216.0; }

/* 400 spheres (a few transformed, a few no_shadow), a box and a plane */
static struct scene *crowd_scene(void)
{
	struct scene *s = fx_scene();
	fx_camera(s, v3(0, 8, -30), v3(0, 0, 0));
	fx_light(s, v3(20, 40, -20), fx_rgb(1, 1, 1));
	fx_light(s, v3(-20, 10, -5), fx_rgb(0.5, 0.5, 0.5));
	struct texture *t = fx_tex(s, fx_rgb(0.8, 0.6, 0.4), NULL);
	fx_add(s, fx_plane(s, v3(0, 1, 0), -1, t));
	uint32_t seed = 99;
	for (int i = 0; i < 400; i++) {
		vec3 c = v3(20 * u01(&seed) - 10, 3 * u01(&seed) - 0.5, 20 * u01(&seed) - 10);
		struct scene_object *o = fx_sphere(s, c, 0.2 + 0.5 * u01(&seed), t);
		if (i % 37 == 0) {
			struct xform x;
			xform_scale(&x, v3(1.5, 0.5, 1));
			fx_transform(s, o, &x);
		}
		if (i % 53 == 0)
			o->flags |= OBJ_NO_SHADOW;
		fx_add(s, o);
	}
	fx_add(s, fx_box(s, v3(-2, 0, -2), v3(2, 1, 2), t));
	return s;
}

static void trace_intersect__crowd__same_hit_as_testing_every_object(void **st)
{
	(void)st;
	struct scene *s = crowd_scene();
	struct rform *rf = lower_scene(s, 1);
	struct tctx c;
	trace_ctx_init(&c, rf, 9, false);
	uint32_t seed = 7;
	int nhit = 0;
	for (int i = 0; i < 5000; i++) {
		vec3 ro = v3(30 * u01(&seed) - 15, 10 * u01(&seed) - 1, 30 * u01(&seed) - 15);
		vec3 rd = v3_norm(v3(u01(&seed) - 0.5, u01(&seed) - 0.5, u01(&seed) - 0.5));
		enum ray_type ty = i % 2 ? RT_CAMERA : RT_SHADOW;
		double tmax = i % 3 ? INFINITY : 10 * u01(&seed);
		struct hit h;
		bool got = trace_intersect(&c, ro, rd, 0, tmax, ty, &h);
		/* brute force: the first nearest of all objects, shadow flags honoured */
		double best = tmax;
		const struct robj *bo = NULL;
		for (size_t k = 0; k < rf->nobj; k++) {
			struct hit hk;
			const struct robj *o = rf->obj[k];
			if (ty == RT_SHADOW && (o->flags & OBJ_NO_SHADOW))
				continue;
			if (shape_nearest(o, ro, rd, 0, best, &hk)) {
				best = hk.t;
				bo = o;
			}
		}
		assert_int_equal(got, bo != NULL);
		if (got) {
			nhit++;
			assert_memory_equal(&h.t, &best, sizeof best);
			assert_ptr_equal(h.obj, bo);
		}
	}
	assert_true(nhit > 1000);
	trace_ctx_release(&c);
	lower_free(rf);
	scene_free(s);
}

/* a ray that starts below the stack floor is cut (black) and counted */
static void trace_ray__below_stack_floor__cut_and_counted(void **st)
{
	(void)st;
	struct scene *s = crowd_scene();
	struct rform *rf = lower_scene(s, 1);
	struct tctx c;
	double depth;
	struct containers cont;
	trace_ctx_init(&c, rf, 9, false);
	trace_containers_at(rf, v3(0, 5, -20), &cont);
	struct col5 a = trace_ray(&c, v3(0, 5, -20), v3_norm(v3(0, -0.2, 1)), 0, 1.0, RT_CAMERA, &cont, &depth);
	assert_true(a.r + a.g + a.b > 0);
	assert_int_equal(c.stack_cuts, 0);
	c.stack_floor = UINTPTR_MAX; /* every stack address is below it */
	struct col5 b = trace_ray(&c, v3(0, 5, -20), v3_norm(v3(0, -0.2, 1)), 0, 1.0, RT_CAMERA, &cont, &depth);
	assert_true(b.r == 0 && b.g == 0 && b.b == 0);
	assert_int_equal(c.stack_cuts, 1);
	trace_ctx_release(&c);
	lower_free(rf);
	scene_free(s);
}

static void shadow_cache__any_cached_record__same_answer_as_no_cache(void **st)
{
	(void)st;
	struct scene *s = crowd_scene();
	struct rform *rf = lower_scene(s, 1);
	struct tctx c;
	trace_ctx_init(&c, rf, 9, false);
	assert_false(rf->features & FEAT_TRANSPARENCY); /* the any-hit path */
	uint32_t seed = 3;
	int nshadow = 0, nlit = 0;
	for (int i = 0; i < 3000; i++) {
		/* a world point, centred as the render form is */
		vec3 P = v3_sub(v3(24 * u01(&seed) - 12, 4 * u01(&seed) - 0.9, 24 * u01(&seed) - 12),
				rf->origin);
		vec3 to = rf->lights[i % 2].pos;
		vec3 d = v3_sub(to, P);
		double dist = v3_len(d);
		vec3 L = v3_scale(d, 1 / dist);
		c.occ_slot = NULL;
		struct col5 want = trace_shadow(&c, P, L, dist);
		/* the slot holding: nothing, a random record, the plane, the
		 * record of the last shadowing ray */
		const struct rprim *cands[3] = { NULL, &rf->prim[lcg(&seed) % rf->bvh.nitems], &rf->uprim[0] };
		for (int k = 0; k < 4; k++) {
			const struct rprim *slot = k < 3 ? cands[k] : c.occ[0];
			c.occ[1] = slot;
			c.occ_slot = &c.occ[1];
			struct col5 got = trace_shadow(&c, P, L, dist);
			assert_memory_equal(&got.r, &want.r, sizeof got.r);
			assert_memory_equal(&got.g, &want.g, sizeof got.g);
			assert_memory_equal(&got.b, &want.b, sizeof got.b);
			if (k == 3 && want.r == 0)
				c.occ[0] = c.occ[1]; /* what the last shadowing ray left */
		}
		if (want.r == 0)
			nshadow++;
		else
			nlit++;
	}
	c.occ_slot = NULL;
	assert_true(nshadow > 200);
	assert_true(nlit > 200);
	trace_ctx_release(&c);
	lower_free(rf);
	scene_free(s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(aa_off__edge_pixel__is_its_centre_sample),
		cmocka_unit_test(aa_method1__edge_at_0_3__gives_0_7_and_0_6),
		cmocka_unit_test(aa_method2__edge_at_0_3__gives_0_625),
		cmocka_unit_test(aa_method1__frame_pixels__make_output_depend_on_block_size),
		cmocka_unit_test(spp__four_samples__averages_a_stratified_grid),
		cmocka_unit_test(threads_1_2_and_3__give_bit_identical_buffers),
		cmocka_unit_test(general_scene__scaled_1e_minus_12_1e12_or_moved_1e10__same_pixels),
		cmocka_unit_test(secondary_rays__from_random_hits__never_rehit_own_surface),
		cmocka_unit_test(jittered_area_light_and_crand__threads_1_and_2__identical),
		cmocka_unit_test(quality_levels__drop_lighting_shadows_and_reflection),
		cmocka_unit_test(noise_hash_and_jitter_tables__permutation_and_range),
		cmocka_unit_test(features__plain_scene__pays_only_for_what_it_uses),
		cmocka_unit_test(cancel__flag_set__render_returns_false),
		cmocka_unit_test(progress__is_reported_with_fractions),
		cmocka_unit_test(trace_intersect__crowd__same_hit_as_testing_every_object),
		cmocka_unit_test(shadow_cache__any_cached_record__same_answer_as_no_cache),
		cmocka_unit_test(trace_ray__below_stack_floor__cut_and_counted),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
