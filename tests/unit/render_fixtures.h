/* render_fixtures.h - hand-built scenes for the renderer's unit tests.
 * Header-only (static functions) so every test program can include it. */
#ifndef STRAHL_TESTS_RENDER_FIXTURES_H
#define STRAHL_TESTS_RENDER_FIXTURES_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "strahl/image.h"
#include "strahl/lower.h"
#include "strahl/render.h"
#include "strahl/scene.h"

#define assert_near(a, b, tol)                                                              \
	do {                                                                                \
		double a_ = (a), b_ = (b), t_ = (tol);                                      \
		if (!(fabs(a_ - b_) <= t_)) {                                               \
			print_error("%s = %.9g, expected %.9g (tol %g)\n", #a, a_, b_, t_); \
			fail();                                                             \
		}                                                                           \
	} while (0)

static inline struct scene *fx_scene(void)
{
	struct scene *s = scene_new();
	s->version = 370;
	s->version_given = true;
	s->gamma_mode = GAMMA_IMPLIED;
	return s;
}

static inline void fx_camera(struct scene *s, vec3 loc, vec3 look_at)
{
	const char *why;
	s->camera.location = loc;
	s->camera.look_at = look_at;
	s->camera.has_look_at = true;
	scene_camera_finish(&s->camera, &why);
}

static inline struct colour fx_rgb(double r, double g, double b)
{
	struct colour c = { r, g, b, 0, 0 };
	return c;
}

static inline struct colour fx_rgbft(double r, double g, double b, double f, double t)
{
	struct colour c = { r, g, b, f, t };
	return c;
}

static inline struct finish *fx_finish(struct scene *s)
{
	struct finish *f = scene_alloc(s, sizeof *f);
	*f = finish_default();
	return f;
}

static inline struct pigment *fx_solid(struct scene *s, struct colour c)
{
	struct pigment *p = scene_alloc(s, sizeof *p);
	p->kind = PAT_SOLID;
	p->colour = c;
	p->frequency = 1;
	return p;
}

static inline struct texture *fx_tex_pf(struct scene *s, struct pigment *p, struct finish *f)
{
	struct texture *t = scene_alloc(s, sizeof *t);
	t->nlayers = 1;
	t->pattern = NULL;
	t->nmap = 0;
	t->map = NULL;
	t->layers = scene_alloc(s, sizeof *t->layers);
	t->layers[0].normal = NULL;
	t->layers[0].pigment = p;
	t->layers[0].finish = f ? f : fx_finish(s);
	return t;
}

static inline struct texture *fx_tex(struct scene *s, struct colour c, struct finish *f)
{
	return fx_tex_pf(s, fx_solid(s, c), f);
}

static inline struct scene_object *fx_obj(struct scene *s, enum shape_kind k, struct texture *t)
{
	struct scene_object *o = scene_alloc(s, sizeof *o);
	o->kind = k;
	o->texture = t;
	return o;
}

static inline void fx_add(struct scene *s, struct scene_object *o)
{
	struct scene_object **n = scene_alloc(s, (s->nobjects + 1) * sizeof *n);
	if (s->nobjects)
		memcpy(n, s->objects, s->nobjects * sizeof *n);
	n[s->nobjects++] = o;
	s->objects = n;
}

static inline struct scene_object *fx_sphere(struct scene *s, vec3 c, double r, struct texture *t)
{
	struct scene_object *o = fx_obj(s, SHAPE_SPHERE, t);
	o->u.sphere.centre = c;
	o->u.sphere.radius = r;
	return o;
}

static inline struct scene_object *fx_box(struct scene *s, vec3 lo, vec3 hi, struct texture *t)
{
	struct scene_object *o = fx_obj(s, SHAPE_BOX, t);
	o->u.box.lo = lo;
	o->u.box.hi = hi;
	return o;
}

static inline struct scene_object *fx_plane(struct scene *s, vec3 n, double d, struct texture *t)
{
	struct scene_object *o = fx_obj(s, SHAPE_PLANE, t);
	o->u.plane.normal = v3_norm(n);
	o->u.plane.d = d;
	return o;
}

static inline struct scene_object *fx_cylinder(struct scene *s, vec3 a, vec3 b, double r,
					       struct texture *t)
{
	struct scene_object *o = fx_obj(s, SHAPE_CYLINDER, t);
	o->u.cylinder.base = a;
	o->u.cylinder.cap = b;
	o->u.cylinder.radius = r;
	return o;
}

static inline struct scene_object *fx_csg(struct scene *s, enum shape_kind k, size_t n,
					  struct scene_object **ch)
{
	struct scene_object *o = fx_obj(s, k, NULL);
	o->u.csg.n = n;
	o->u.csg.children = scene_alloc(s, n * sizeof *ch);
	memcpy(o->u.csg.children, ch, n * sizeof *ch);
	return o;
}

static inline struct xform *fx_xform(struct scene *s, const struct xform *x)
{
	struct xform *r = scene_alloc(s, sizeof *r);
	*r = *x;
	return r;
}

/* apply t after the object's current transform */
static inline void fx_transform(struct scene *s, struct scene_object *o, const struct xform *t)
{
	if (!o->trans) {
		o->trans = fx_xform(s, t);
	} else {
		xform_compose(o->trans, o->trans, t);
	}
	if (o->kind >= SHAPE_UNION)
		for (size_t i = 0; i < o->u.csg.n; i++)
			fx_transform(s, o->u.csg.children[i], t);
}

static inline struct light *fx_light(struct scene *s, vec3 pos, struct colour c)
{
	struct light *l = scene_alloc(s, sizeof *l);
	l->kind = LIGHT_POINT;
	l->location = pos;
	l->point_at = v3(0, 0, 1);
	l->colour = c;
	l->radius_deg = 30;
	l->falloff_deg = 45;
	l->adaptive = 100;
	struct light **n = scene_alloc(s, (s->nlights + 1) * sizeof *n);
	if (s->nlights)
		memcpy(n, s->lights, s->nlights * sizeof *n);
	n[s->nlights++] = l;
	s->lights = n;
	return l;
}

/* compile -> lower -> render, as the application does */
static inline bool fx_render_scene(const struct scene *s, const struct render_opts *o,
				   struct image *im, struct render_stats *st, char *err,
				   size_t errlen)
{
	struct rform *rf = lower_scene(s, o->threads);
	memset(st, 0, sizeof *st);
	bool ok = render_frame(rf, o, im, st, err, errlen);
	lower_free(rf);
	return ok;
}

static inline struct image *fx_render_opts(const struct scene *s, const struct render_opts *o)
{
	struct image *im = img_new(o->width, o->height);
	char err[128];
	struct render_stats st;
	if (!im || !fx_render_scene(s, o, im, &st, err, sizeof err)) {
		fprintf(stderr, "render failed\n");
		abort();
	}
	return im;
}

static inline struct image *fx_render(const struct scene *s, int w, int h)
{
	struct render_opts o;
	render_opts_default(&o);
	o.width = w;
	o.height = h;
	return fx_render_opts(s, &o);
}

static inline const float *fx_px(const struct image *im, int x, int y)
{
	return &im->px[((size_t)y * (size_t)im->width + (size_t)x) * 4];
}

#endif
