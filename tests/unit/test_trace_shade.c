/* test_trace_shade.c - each shading term against POV-Ray's formulas and the
 * VERIFIED numbers of POVRAY_FACTS (single-pixel renders: the default
 * camera at the origin looks along +z, so a 1x1 image traces one ray down
 * the z axis). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "render_fixtures.h"

static struct render_opts opts1(void)
{
	struct render_opts o;
	render_opts_default(&o);
	o.width = 1;
	o.height = 1;
	o.threads = 1;
	return o;
}

static void pix(const struct scene *s, double out[4])
{
	struct render_opts o = opts1();
	struct image *im = fx_render_opts(s, &o);
	for (int i = 0; i < 4; i++)
		out[i] = im->px[i];
	img_free(im);
}

static void pix_alpha(const struct scene *s, double out[4])
{
	struct render_opts o = opts1();
	o.alpha = true;
	struct image *im = fx_render_opts(s, &o);
	for (int i = 0; i < 4; i++)
		out[i] = im->px[i];
	img_free(im);
}

static struct finish *flat(struct scene *s, double ambient, double diffuse)
{
	struct finish *f = fx_finish(s);
	f->ambient = fx_rgb(ambient, ambient, ambient);
	f->diffuse = diffuse;
	return f;
}

/* a wall z = 5 facing the camera */
static struct scene_object *wall(struct scene *s, struct texture *t)
{
	return fx_plane(s, v3(0, 0, -1), -5, t);
}

static void mirror_sphere__trace_levels__give_the_0_4_series(void **st)
{
	(void)st;
	int mtl[5] = { 1, 2, 3, 5, 10 };
	double want[5] = { 0.2, 0.3, 0.35, 0.3875, 0.4 * (1 - pow(0.5, 8)) };
	for (int i = 0; i < 5; i++) {
		struct scene *s = fx_scene();
		struct finish *f = flat(s, 0.2, 0);
		f->reflect_min = f->reflect_max = fx_rgb(0.5, 0.5, 0.5);
		fx_add(s, fx_sphere(s, v3(0, 0, 0), 10, fx_tex(s, fx_rgb(1, 1, 1), f)));
		s->max_trace_level = mtl[i];
		double p[4];
		pix(s, p);
		assert_near(p[0], want[i], 1e-6);
		scene_free(s);
	}
}

static void filter_transmit__against_background__match_povray(void **st)
{
	(void)st;
	struct colour cs[5] = { fx_rgbft(1, .5, .25, .6, 0), fx_rgbft(1, .5, .25, 0, .6),
				fx_rgbft(1, .5, .25, .3, .3), fx_rgbft(.5, .5, .5, .6, 0),
				fx_rgbft(.5, .5, .5, .6, 0) };
	int ver[5] = { 370, 370, 370, 370, 362 };
	double want[5][3] = { { .52, .32, .22 }, { .52, .44, .58 }, { .52, .38, .40 },
			      { .26, .32, .44 }, { .41, .47, .59 } };
	for (int i = 0; i < 5; i++) {
		struct scene *s = fx_scene();
		s->version = ver[i];
		s->background = fx_rgb(0.2, 0.4, 0.8);
		fx_add(s, wall(s, fx_tex(s, cs[i], flat(s, 1, 0))));
		double p[4];
		pix(s, p);
		for (int k = 0; k < 3; k++)
			assert_near(p[k], want[i][k], 1e-6);
		scene_free(s);
	}
}

/* floor value with a light at the camera and an invisible occluder */
static double lit(struct scene *s)
{
	double p[4];
	pix(s, p);
	return p[0];
}

static struct scene *shadow_scene(void)
{
	struct scene *s = fx_scene();
	fx_add(s, wall(s, fx_tex(s, fx_rgb(1, 1, 1), flat(s, 0, 1))));
	fx_light(s, v3(0, 0, 0), fx_rgb(1, 1, 1));
	return s;
}

static void shadow__through_filtering_slab__is_pigment_times_filter_squared(void **st)
{
	(void)st;
	struct scene *s = shadow_scene();
	struct scene_object *slab = fx_box(s, v3(-10, -10, 2), v3(10, 10, 3),
					   fx_tex(s, fx_rgbft(1, .5, .25, .8, 0), NULL));
	slab->flags |= OBJ_NO_IMAGE;
	fx_add(s, slab);
	double p[4];
	pix(s, p);
	assert_near(p[0], 0.64, 2e-7);
	assert_near(p[1], 0.16, 2e-7);
	assert_near(p[2], 0.04, 2e-7);
	scene_free(s);
}

static void shadow__single_sheet_and_transmit_slab__match_povray(void **st)
{
	(void)st;
	struct scene *s = shadow_scene();
	struct scene_object *d = fx_plane(s, v3(0, 0, 1), 2, fx_tex(s, fx_rgbft(1, .5, .25, .8, 0), NULL));
	d->flags |= OBJ_NO_IMAGE;
	fx_add(s, d);
	double p[4];
	pix(s, p);
	assert_near(p[1], 0.4, 2e-7);
	scene_free(s);

	s = shadow_scene();
	struct scene_object *slab = fx_box(s, v3(-10, -10, 2), v3(10, 10, 3),
					   fx_tex(s, fx_rgbft(1, .5, .25, 0, .8), NULL));
	slab->flags |= OBJ_NO_IMAGE;
	fx_add(s, slab);
	pix(s, p);
	assert_near(p[2], 0.64, 2e-7);
	scene_free(s);
}

static void shadow__slab_with_interior_fade__halves_the_light(void **st)
{
	(void)st;
	struct scene *s = shadow_scene();
	struct scene_object *slab = fx_box(s, v3(-10, -10, 2), v3(10, 10, 3),
					   fx_tex(s, fx_rgbft(1, .5, .25, .8, 0), NULL));
	slab->flags |= OBJ_NO_IMAGE;
	slab->interior = scene_alloc(s, sizeof *slab->interior);
	*slab->interior = interior_default();
	slab->interior->fade_distance = 1;
	slab->interior->fade_power = 2;
	fx_add(s, slab);
	double p[4];
	pix(s, p);
	assert_near(p[0], 0.32, 2e-7);
	scene_free(s);
}

static void shadow__opaque_occluder_and_no_shadow_flag(void **st)
{
	(void)st;
	struct scene *s = shadow_scene();
	struct scene_object *b = fx_sphere(s, v3(0, 0, 2.5), 0.5, fx_tex(s, fx_rgb(1, 1, 1), NULL));
	b->flags |= OBJ_NO_IMAGE;
	fx_add(s, b);
	assert_near(lit(s), 0, 0);
	b->flags |= OBJ_NO_SHADOW;
	assert_near(lit(s), 1, 2e-7);
	scene_free(s);
}

static double area_ratio(int blocked_u, int blocked_v, int adaptive)
{
	struct scene *s = shadow_scene();
	struct light *l = s->lights[0];
	l->area = true;
	l->axis1 = v3(2, 0, 0);
	l->axis2 = v3(0, 2, 0);
	l->size1 = l->size2 = 3;
	l->adaptive = adaptive;
	double full = lit(s);
	/* a small invisible sphere half way to sample (u, v) */
	vec3 sp = v3((blocked_u - 1) * 1.0, (blocked_v - 1) * 1.0, 0);
	vec3 mid = v3_scale(v3_add(sp, v3(0, 0, 5)), 0.5);
	struct scene_object *o = fx_sphere(s, mid, 0.1, fx_tex(s, fx_rgb(1, 1, 1), NULL));
	o->flags |= OBJ_NO_IMAGE;
	fx_add(s, o);
	double r = lit(s) / full;
	scene_free(s);
	return r;
}

static void area_light_3x3__one_blocked_sample__povray_weights(void **st)
{
	(void)st;
	assert_near(area_ratio(0, 0, 100), 0.9375, 2e-7);
	assert_near(area_ratio(1, 1, 100), 0.75, 2e-7);
	assert_near(area_ratio(1, 0, 100), 0.875, 2e-7);
	assert_near(area_ratio(1, 1, 0), 1.0, 2e-7);
}

static void light_fade__distance_10_fade_5__gives_0_4_and_two_thirds(void **st)
{
	(void)st;
	double pw[2] = { 2, 1 }, want[2] = { 0.4, 2.0 / 3.0 };
	for (int i = 0; i < 2; i++) {
		struct scene *s = fx_scene();
		fx_add(s, wall(s, fx_tex(s, fx_rgb(1, 1, 1), flat(s, 0, 1))));
		struct light *l = fx_light(s, v3(0, 0, -5), fx_rgb(1, 1, 1));
		l->fade_distance = 5;
		l->fade_power = pw[i];
		assert_near(lit(s), want[i], 2e-7);
		scene_free(s);
	}
}

static void spotlight__between_radius_and_falloff__smoothstep(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	fx_add(s, wall(s, fx_tex(s, fx_rgb(1, 1, 1), flat(s, 0, 1))));
	struct light *l = fx_light(s, v3(0, 0, 0), fx_rgb(1, 1, 1));
	l->kind = LIGHT_SPOT;
	double th = 27.5 * M_PI / 180;
	l->point_at = v3(5 * tan(th), 0, 5);
	l->radius_deg = 20;
	l->falloff_deg = 35;
	double cr = cos(20 * M_PI / 180), cf = cos(35 * M_PI / 180);
	double sv = (cos(th) - cf) / (cr - cf);
	assert_near(lit(s), sv * sv * (3 - 2 * sv), 2e-7);
	l->point_at = v3(5 * tan(40 * M_PI / 180), 0, 5);
	assert_near(lit(s), 0, 0);
	scene_free(s);
}

/* P = (0,0,5) on the wall, light at P + (3,4,-6) */
static void classic(double phong, double specular, double brilliance, double metallic,
		    bool shadowless, double out[3])
{
	struct scene *s = fx_scene();
	struct finish *f = fx_finish(s);
	f->phong = phong;
	f->specular = specular;
	f->brilliance = brilliance;
	f->metallic = metallic;
	fx_add(s, wall(s, fx_tex(s, fx_rgb(1, .5, .25), f)));
	struct light *l = fx_light(s, v3(3, 4, -1), fx_rgb(1, 1, 1));
	l->shadowless = shadowless;
	double p[4];
	pix(s, p);
	out[0] = p[0];
	out[1] = p[1];
	out[2] = p[2];
	scene_free(s);
}

static void classic_finish__ambient_diffuse_phong_specular__match_formulas(void **st)
{
	(void)st;
	vec3 L = v3_norm(v3(3, 4, -6)), N = v3(0, 0, -1), D = v3(0, 0, 1);
	double c[3] = { 1, .5, .25 };
	double nl = v3_dot(N, L);
	double out[3];
	classic(0, 0, 1, 0, false, out);
	for (int k = 0; k < 3; k++)
		assert_near(out[k], 0.1 * c[k] + 0.6 * nl * c[k], 2e-7);
	classic(0, 0, 3, 0, false, out);
	for (int k = 0; k < 3; k++)
		assert_near(out[k], 0.1 * c[k] + 0.6 * pow(nl, 3) * c[k], 2e-7);
	vec3 R = v3_madd(D, N, -2 * v3_dot(D, N));
	double ph = pow(v3_dot(R, L), 40);
	classic(1, 0, 1, 0, false, out);
	for (int k = 0; k < 3; k++)
		assert_near(out[k], 0.1 * c[k] + 0.6 * nl * c[k] + ph, 2e-7);
	vec3 H = v3_scale(v3_sub(L, D), 0.5);
	double sp = pow(v3_dot(H, N) / v3_len(H), 20);
	classic(0, 1, 1, 0, false, out);
	for (int k = 0; k < 3; k++)
		assert_near(out[k], 0.1 * c[k] + 0.6 * nl * c[k] + sp, 2e-7);
	/* shadowless: diffuse only */
	classic(1, 1, 1, 0, true, out);
	for (int k = 0; k < 3; k++)
		assert_near(out[k], 0.1 * c[k] + 0.6 * nl * c[k], 2e-7);
	/* metallic phong tints the highlight */
	double x = acos(nl) / (M_PI / 2);
	double F = fmin(1, fmax(0, 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903));
	classic(1, 0, 1, 1, false, out);
	for (int k = 0; k < 3; k++)
		assert_near(out[k], 0.1 * c[k] + 0.6 * nl * c[k] + ph * (1 + (1 - F) * (c[k] - 1)), 2e-7);
}

static struct scene *slabs(int n, int mtl)
{
	struct scene *s = fx_scene();
	s->background = fx_rgb(0.2, 0.4, 0.8);
	s->max_trace_level = mtl;
	for (int i = 0; i < n; i++) {
		struct scene_object *b = fx_box(s, v3(-10, -10, 2 + 2 * i), v3(10, 10, 3 + 2 * i),
						fx_tex(s, fx_rgbft(1, 1, 1, 0.9, 0), flat(s, 0, 0)));
		b->interior = scene_alloc(s, sizeof *b->interior);
		*b->interior = interior_default();
		b->interior->ior = 1.5;
		fx_add(s, b);
	}
	return s;
}

static void refraction__glass_slabs__count_trace_levels(void **st)
{
	(void)st;
	double p[4];
	struct scene *s = slabs(1, 3);
	pix(s, p);
	assert_near(p[2], 0.81 * 0.8, 2e-7);
	scene_free(s);
	s = slabs(1, 2);
	pix(s, p);
	assert_near(p[2], 0, 0);
	scene_free(s);
	s = slabs(2, 4);
	pix(s, p);
	assert_near(p[2], 0, 0);
	scene_free(s);
	s = slabs(2, 5);
	pix(s, p);
	assert_near(p[2], pow(0.9, 4) * 0.8, 2e-7);
	scene_free(s);
}

static void transmit_sheets__eta_one__do_not_use_trace_levels(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	s->background = fx_rgb(0.2, 0.4, 0.8);
	s->max_trace_level = 3;
	for (int i = 0; i < 10; i++)
		fx_add(s, fx_plane(s, v3(0, 0, -1), -(2.0 + i), fx_tex(s, fx_rgbft(1, 1, 1, 0, 0.9), flat(s, 0, 0))));
	double p[4];
	pix(s, p);
	assert_near(p[1], 0.4 * pow(0.9, 10), 2e-7);
	scene_free(s);
}

static void refraction__oblique_ray_through_slab__bends_back_parallel(void **st)
{
	(void)st;
	/* a slab of ior 1.5 shifts an oblique ray sideways; a checker wall behind
	 * it shows the cell predicted by Snell's law */
	struct scene *s = fx_scene();
	s->camera.direction = v3(0.3, 0, 1);
	struct scene_object *b = fx_box(s, v3(-100, -100, 1), v3(100, 100, 3),
					fx_tex(s, fx_rgbft(1, 1, 1, 1, 0), flat(s, 0, 0)));
	b->interior = scene_alloc(s, sizeof *b->interior);
	*b->interior = interior_default();
	b->interior->ior = 1.5;
	fx_add(s, b);
	/* gradient wall at z = 4: value = x */
	struct pigment *p = fx_solid(s, fx_rgb(0, 0, 0));
	p->kind = PAT_GRADIENT;
	p->vector = v3(1, 0, 0);
	p->frequency = 1;
	fx_add(s, fx_plane(s, v3(0, 0, -1), -4, fx_tex_pf(s, p, flat(s, 1, 0))));
	double px[4];
	pix(s, px);
	double si = 0.3 / sqrt(1.09), ci = 1 / sqrt(1.09);
	double st2 = si / 1.5, ct2 = sqrt(1 - st2 * st2);
	double x = 1 * si / ci + 2 * st2 / ct2 + 1 * si / ci;
	assert_near(px[0], x, 2e-7);
	scene_free(s);
}

static void total_internal_reflection__inside_glass__sees_the_mirror_image(void **st)
{
	(void)st;
	double ior[2] = { 1.5, 1.1 };
	double want[2][3] = { { 1, 0, 0 }, { 0.2, 0.4, 0.8 } };
	for (int i = 0; i < 2; i++) {
		struct scene *s = fx_scene();
		s->background = fx_rgb(0.2, 0.4, 0.8);
		s->camera.direction = v3(0, 1, 1.7); /* 59.5 degrees from the normal */
		struct scene_object *g = fx_plane(s, v3(0, 1, 0), 1, fx_tex(s, fx_rgbft(1, 1, 1, 1, 0), flat(s, 0, 0)));
		g->interior = scene_alloc(s, sizeof *g->interior);
		*g->interior = interior_default();
		g->interior->ior = ior[i];
		fx_add(s, g);
		fx_add(s, fx_plane(s, v3(0, 1, 0), -1, fx_tex(s, fx_rgb(1, 0, 0), flat(s, 1, 0))));
		double p[4];
		pix(s, p);
		for (int k = 0; k < 3; k++)
			assert_near(p[k], want[i][k], 2e-7);
		scene_free(s);
	}
}

static void alpha__backgrounds_and_transmit_sphere__match_povray(void **st)
{
	(void)st;
	double p[4];
	struct scene *s = fx_scene();
	pix_alpha(s, p);
	assert_near(p[3], 0, 1e-7);
	s->background = fx_rgb(0.2, 0.4, 0.8);
	pix_alpha(s, p);
	assert_near(p[3], 1, 0);
	s->background = fx_rgbft(0.2, 0.4, 0.8, 0, 0.5);
	pix_alpha(s, p);
	assert_near(p[3], 0.5, 2e-7);
	scene_free(s);
	s = fx_scene();
	fx_add(s, fx_sphere(s, v3(0, 0, 5), 1, fx_tex(s, fx_rgbft(1, 1, 1, 0, 0.5), flat(s, 0, 0))));
	pix_alpha(s, p);
	assert_near(p[3], 0.75, 2e-7);
	pix(s, p);
	assert_near(p[3], 1, 0);
	scene_free(s);
}

static void checker_and_colour_map__povray_rules(void **st)
{
	(void)st;
	/* checker: origin cell takes the first colour (default blue) */
	struct scene *s = fx_scene();
	struct pigment *p = fx_solid(s, fx_rgb(0, 0, 0));
	p->kind = PAT_CHECKER;
	p->frequency = 0;
	struct scene_object *w = fx_plane(s, v3(0, 0, -1), -5.5, fx_tex_pf(s, p, flat(s, 1, 0)));
	fx_add(s, w);
	double px[4];
	pix(s, px); /* point (0,0,5.5): floor sum 5 -> odd -> green */
	assert_near(px[1], 1, 0);
	w->u.plane.d = -4.5; /* sum 4: blue */
	pix(s, px);
	assert_near(px[2], 1, 0);
	scene_free(s);
	/* gradient with a map [0.25 red][0.75 blue]: 0.1 -> red, 0.5 -> mix, 0.9 -> blue */
	double xs[3] = { 0.1, 0.5, 0.9 }, wr[3] = { 1, 0.5, 0 };
	for (int i = 0; i < 3; i++) {
		s = fx_scene();
		p = fx_solid(s, fx_rgb(0, 0, 0));
		p->kind = PAT_GRADIENT;
		p->vector = v3(0, 0, 1);
		p->frequency = 1;
		p->map = scene_alloc(s, sizeof *p->map);
		p->map->n = 2;
		p->map->e = scene_alloc(s, 2 * sizeof *p->map->e);
		p->map->e[0].value = 0.25;
		p->map->e[0].colour = fx_rgb(1, 0, 0);
		p->map->e[1].value = 0.75;
		p->map->e[1].colour = fx_rgb(0, 0, 1);
		fx_add(s, fx_plane(s, v3(0, 0, -1), -(3 + xs[i]), fx_tex_pf(s, p, flat(s, 1, 0))));
		pix(s, px);
		assert_near(px[0], wr[i], 2e-7);
		scene_free(s);
	}
}

static void pattern_transform__pattern_evaluated_in_pattern_space(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct pigment *p = fx_solid(s, fx_rgb(0, 0, 0));
	p->kind = PAT_GRADIENT;
	p->vector = v3(0, 0, 1);
	p->frequency = 1;
	struct xform sc;
	xform_scale(&sc, v3(1, 1, 10));
	p->trans = fx_xform(s, &sc);
	fx_add(s, fx_plane(s, v3(0, 0, -1), -5, fx_tex_pf(s, p, flat(s, 1, 0))));
	double px[4];
	pix(s, px);
	assert_near(px[0], 0.5, 2e-7);
	scene_free(s);
}

static struct texture *two_layers(struct scene *s, struct colour top, struct colour bottom)
{
	struct texture *t = scene_alloc(s, sizeof *t);
	t->nlayers = 2;
	t->pattern = NULL;
	t->nmap = 0;
	t->map = NULL;
	t->layers = scene_alloc(s, 2 * sizeof *t->layers);
	t->layers[0].normal = t->layers[1].normal = NULL;
	t->layers[0].pigment = fx_solid(s, top);
	t->layers[0].finish = flat(s, 1, 0);
	t->layers[1].pigment = fx_solid(s, bottom);
	t->layers[1].finish = flat(s, 1, 0);
	return t;
}

static void layered_texture__transparent_top_layer__adds_filtered_lower_layer(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	fx_add(s, wall(s, two_layers(s, fx_rgbft(1, 0, 0, 0, 0.5), fx_rgb(0, 0, 1))));
	double p[4];
	pix(s, p);
	/* top: att 0.5 -> 0.5 red; filCol 0.5 -> bottom blue x 0.5 */
	assert_near(p[0], 0.5, 2e-7);
	assert_near(p[2], 0.5, 2e-7);
	/* quality 1: flat colours, the last layer reached wins */
	struct render_opts o = opts1();
	o.quality = 1;
	struct image *im = fx_render_opts(s, &o);
	assert_near(im->px[0], 0, 0);
	assert_near(im->px[2], 1, 0);
	img_free(im);
	scene_free(s);
	s = fx_scene();
	fx_add(s, wall(s, two_layers(s, fx_rgb(1, 0, 0), fx_rgb(0, 0, 1))));
	im = fx_render_opts(s, &o);
	assert_near(im->px[0], 1, 0);
	assert_near(im->px[2], 0, 0);
	img_free(im);
	scene_free(s);
}

static void trace_level_exhausted__returns_black_not_background(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	s->background = fx_rgb(0.2, 0.4, 0.8);
	s->max_trace_level = 1;
	struct finish *f = flat(s, 0, 0);
	f->reflect_min = f->reflect_max = fx_rgb(1, 1, 1);
	fx_add(s, wall(s, fx_tex(s, fx_rgb(1, 1, 1), f)));
	double px[4];
	pix(s, px);
	assert_near(px[2], 0, 0);
	s->max_trace_level = 2;
	pix(s, px);
	assert_near(px[2], 0.8, 2e-7);
	scene_free(s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(mirror_sphere__trace_levels__give_the_0_4_series),
		cmocka_unit_test(filter_transmit__against_background__match_povray),
		cmocka_unit_test(shadow__through_filtering_slab__is_pigment_times_filter_squared),
		cmocka_unit_test(shadow__single_sheet_and_transmit_slab__match_povray),
		cmocka_unit_test(shadow__slab_with_interior_fade__halves_the_light),
		cmocka_unit_test(shadow__opaque_occluder_and_no_shadow_flag),
		cmocka_unit_test(area_light_3x3__one_blocked_sample__povray_weights),
		cmocka_unit_test(light_fade__distance_10_fade_5__gives_0_4_and_two_thirds),
		cmocka_unit_test(spotlight__between_radius_and_falloff__smoothstep),
		cmocka_unit_test(classic_finish__ambient_diffuse_phong_specular__match_formulas),
		cmocka_unit_test(refraction__glass_slabs__count_trace_levels),
		cmocka_unit_test(transmit_sheets__eta_one__do_not_use_trace_levels),
		cmocka_unit_test(refraction__oblique_ray_through_slab__bends_back_parallel),
		cmocka_unit_test(total_internal_reflection__inside_glass__sees_the_mirror_image),
		cmocka_unit_test(alpha__backgrounds_and_transmit_sphere__match_povray),
		cmocka_unit_test(checker_and_colour_map__povray_rules),
		cmocka_unit_test(pattern_transform__pattern_evaluated_in_pattern_space),
		cmocka_unit_test(layered_texture__transparent_top_layer__adds_filtered_lower_layer),
		cmocka_unit_test(trace_level_exhausted__returns_black_not_background),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
