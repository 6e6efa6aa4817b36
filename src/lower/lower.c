/* lower.c - scene graph -> render form (strahl/lower.h, lower/rform.h):
 * the top-level objects (lower_obj.c) into a BVH, lights, sky, fogs and
 * the scene-wide settings. */
#include "strahl/lower.h"

#include <omp.h>
#include <stdlib.h>
#include <string.h>

#include "lower/lower_internal.h"
#include "lower/lower_media.h"
#include "util/team.h"

/* The scene's noise generator: global_settings noise_generator, else
 * POV-Ray's default (2; 1 for language versions before 3.5). */
static int noise_scene_generator(const struct scene *sc)
{
	if (sc->noise_generator >= 1 && sc->noise_generator <= 3)
		return sc->noise_generator;
	return sc->version < 350 ? 1 : 2;
}

/* ---- the scene ------------------------------------------------------------ */

static void prim_of(struct rprim *p, const struct robj *o)
{
	memset(p, 0, sizeof *p);
	p->u.x.o = o;
	p->u.x.flags = o->flags;
	p->rank = o->rank;
	p->kind = RPRIM_OBJ;
	if (o->kind == SHAPE_SPHERE && o->xk == XK_NONE) {
		p->kind = RPRIM_SPHERE;
		p->c = o->g.sphere.c;
		p->r = o->g.sphere.r;
	} else if (o->kind == SHAPE_PLANE && o->xk == XK_NONE) {
		p->kind = RPRIM_PLANE;
		p->c = o->g.plane.n;
		p->r = o->g.plane.d;
	}
}

/* The sky_sphere's pigments act on directions, not centred positions:
 * they are lowered with the origin shift switched off. */
static void lower_sky(struct lctx *L, const struct scene *sc)
{
	const struct sky_sphere *sk = sc->sky_sphere;
	struct rform *rf = L->rf;
	if (!sk || sk->npigments == 0)
		return;
	vec3 org = rf->origin;
	bool opaque = true;
	rf->origin = v3(0, 0, 0);
	rf->nsky = sk->npigments;
	rf->sky = lalloc(L, sk->npigments * sizeof *rf->sky);
	for (size_t i = 0; i < sk->npigments; i++)
		rf->sky[i] = lower_pig(L, sk->pigments[i], &opaque);
	rf->origin = org;
	rf->sky_emission = sk->emission;
	if (sk->trans && !xform_is_identity(sk->trans)) {
		rf->sky_has_xf = true;
		memcpy(rf->sky_inv, sk->trans->inv, sizeof rf->sky_inv);
	}
}

/* POV-Ray links the members of a top-level union (not a merge, not an
 * inverted one) to the scene one by one (LinkToFrame), so each keeps its
 * own no_shadow, interior and bounds; so does strahl (and the union costs
 * no CSG code) */
static bool splits(const struct scene_object *so)
{
	return so->kind == SHAPE_UNION && !(so->flags & OBJ_INVERSE);
}

/* A node of the walks over the top-level unions: on a heap stack, in the
 * order of a recursive walk (the depth is the scene's). */
struct top_item {
	const struct scene_object *so;
	struct inherit in;
};

struct top_stack {
	struct top_item *v;
	size_t n, cap;
};

static void top_push(struct top_stack *s, const struct scene_object *so, struct inherit in)
{
	if (s->n == s->cap) {
		s->cap = s->cap ? 2 * s->cap : 64;
		s->v = xrealloc(s->v, s->cap * sizeof *s->v);
	}
	s->v[s->n].so = so;
	s->v[s->n].in = in;
	s->n++;
}

static size_t count_top(const struct scene_object *so)
{
	if (!splits(so))
		return 1;
	size_t n = 0;
	struct top_stack s = { NULL, 0, 0 };
	struct inherit none;
	memset(&none, 0, sizeof none);
	top_push(&s, so, none);
	while (s.n) {
		const struct scene_object *o = s.v[--s.n].so;
		if (!splits(o)) {
			n++;
			continue;
		}
		for (size_t i = 0; i < o->u.csg.n; i++)
			top_push(&s, o->u.csg.children[i], none);
	}
	free(s.v);
	return n;
}

/* A top-level object that is not split: a compact sphere, else its robj
 * (whose rank holds its place until all are lowered). */
static void top_leaf(struct lctx *L, const struct scene_object *so, struct inherit in)
{
	struct rform *rf = L->rf;
	if (lower_compact_sphere(L, so, in))
		return;
	struct robj *o = lower_obj(L, so, in);
	if (!o)
		return;
	if (rf->nobj == L->obj_cap) { /* only a compact scene's table grows */
		L->obj_cap = L->obj_cap ? 2 * L->obj_cap : 64;
		rf->obj = xrealloc(rf->obj, L->obj_cap * sizeof *rf->obj);
	}
	o->rank = L->seq++;
	rf->obj[rf->nobj++] = o;
}

static void lower_top(struct lctx *L, const struct scene_object *top, struct inherit top_in)
{
	if (!splits(top)) {
		top_leaf(L, top, top_in);
		return;
	}
	struct top_stack s = { NULL, 0, 0 };
	top_push(&s, top, top_in);
	while (s.n && !lower_cancelled(L)) {
		struct top_item e = s.v[--s.n];
		const struct scene_object *so = e.so;
		struct inherit in = e.in;
		if (!splits(so)) {
			top_leaf(L, so, in);
			continue;
		}
		/* what obj_head hands a CSG's members */
		const unsigned pass = OBJ_NO_IMAGE | OBJ_NO_REFLECTION | OBJ_NO_SHADOW | OBJ_NO_RADIOSITY;
		struct inherit ci = in;
		if (so->rad_importance > 0)
			ci.importance = so->rad_importance;
		if (so->texture)
			ci.tex = so->texture;
		if (so->interior)
			ci.interior = so->interior;
		ci.interior = lower_legacy_ior(L, so, ci);
		ci.shared = true;
		ci.flags = so->flags | (in.flags & pass);
		/* pushed last to first: lowered first to last */
		for (size_t i = so->u.csg.n; i-- > 0;) {
			struct inherit cc = ci;
			cc.ikey = so->u.csg.children[i]; /* each its own object */
			top_push(&s, so->u.csg.children[i], cc);
		}
	}
	free(s.v);
}

/* The depth fog sees on a ray that hits nothing: POV-Ray's fixed 2e10 for a
 * scene of up to 20 units, growing with the scene beyond that (its bounded
 * objects, lights and look_at, from the camera), so that the sky behind a
 * fog is as fogged in the scene scaled up as at unit scale. */
static double fog_miss_depth(const struct rform *rf, const struct scene *sc, double cs_size)
{
	double size = cs_size;
	for (size_t i = 0; i < rf->nobj; i++)
		if (rf->obj[i]->bounded)
			size = fmax(size, fmax(v3_maxabs(rf->obj[i]->lo), v3_maxabs(rf->obj[i]->hi)));
	for (size_t i = 0; i < rf->nlights; i++)
		size = fmax(size, v3_maxabs(rf->lights[i].pos));
	if (sc->camera.has_look_at)
		size = fmax(size, v3_maxabs(v3_sub(sc->camera.look_at, sc->camera.location)));
	double d = 1e9 * size;
	return isfinite(d) && d > FOG_MISS_DEPTH ? d : FOG_MISS_DEPTH;
}

/* The rainbows that show something; their colour maps are read at
 * <index, 0, 0>, not at a centred position: lowered with the origin shift
 * off. */
static void lower_rainbows(struct lctx *L, const struct scene *sc)
{
	struct rform *rf = L->rf;
	vec3 org = rf->origin;
	bool opaque = true;
	rf->rainbows = lalloc(L, (sc->nrainbows ? sc->nrainbows : 1) * sizeof *rf->rainbows);
	rf->origin = v3(0, 0, 0);
	for (size_t i = 0; i < sc->nrainbows; i++) {
		const struct rainbow *r = &sc->rainbows[i];
		if (!r->pigment || r->distance == 0 || r->width == 0)
			continue;
		struct rrainbow *q = &rf->rainbows[rf->nrainbows++];
		q->angle = r->angle;
		q->width = r->width;
		q->distance = r->distance;
		q->jitter = r->jitter;
		q->arc_angle = r->arc_angle;
		q->falloff_angle = r->falloff_angle;
		q->falloff_width = r->falloff_width;
		q->antisolar = r->antisolar;
		q->up = r->up;
		q->right = r->right;
		q->pig = lower_pig(L, r->pigment, &opaque);
	}
	rf->origin = org;
}

/* The scene-wide settings the tracer reads, and the fogs. */
static void lower_settings(struct lctx *L, const struct scene *sc)
{
	struct rform *rf = L->rf;
	rf->version = sc->version;
	rf->gamma_mode = sc->gamma_mode;
	rf->assumed_gamma = sc->assumed_gamma;
	rf->background = sc->background;
	rf->ambient_light = sc->ambient_light;
	rf->max_trace_level = sc->max_trace_level;
	rf->adc_bailout = sc->adc_bailout;
	rf->irid_wavelength = sc->irid_wavelength;
	rf->sss = sc->sss;
	rf->rad = sc->radiosity;
	rf->nfogs = sc->nfogs;
	if (sc->nfogs)
		rf->features |= FEAT_NOISE;
	rf->fog_miss_depth = fog_miss_depth(rf, sc, L->cs_size);
	rf->fogs = lalloc(L, (sc->nfogs ? sc->nfogs : 1) * sizeof *rf->fogs);
	for (size_t i = 0; i < sc->nfogs; i++) {
		const struct fog *f = &sc->fogs[i];
		struct rfog *r = &rf->fogs[i];
		r->type = f->type;
		r->distance = f->distance;
		r->colour = f->colour;
		r->offset = f->offset;
		r->alt = f->alt;
		r->up = f->up;
		r->has_turb = f->has_turb;
		r->turbulence = f->turbulence;
		r->octaves = f->octaves;
		r->omega = f->omega;
		r->lambda = f->lambda;
		r->turb_depth = f->turb_depth;
		r->noise_gen = L->noise_gen;
	}
}

/* A light: its centred position and axis, spot cosines, and the rest as
 * written. */
static void lower_light(struct rform *rf, const struct light *l, struct rlight *r)
{
	r->pos = v3_sub(l->location, rf->origin);
	r->dir = v3_norm(v3_sub(l->point_at, l->location));
	r->colour = l->colour;
	if (l->kind == LIGHT_SPOT) {
		r->cos_radius = cos(l->radius_deg * (M_PI / 180));
		r->cos_falloff = cos(l->falloff_deg * (M_PI / 180));
		rf->features |= FEAT_SPOTLIGHTS;
	} else if (l->kind == LIGHT_CYLINDER) {
		r->cos_radius = l->radius_deg;
		r->cos_falloff = l->falloff_deg;
		rf->features |= FEAT_SPOTLIGHTS;
	}
	r->area = l->area && (l->size1 > 1 || l->size2 > 1);
	if (r->area)
		rf->features |= FEAT_AREA_LIGHTS;
	r->axis1 = l->axis1;
	r->axis2 = l->axis2;
	if (!l->shadowless)
		rf->features |= FEAT_SHADOWS;
	if (l->fade_power > 0 && l->fade_distance != 0)
		rf->features |= FEAT_FADE;
	r->kind = l->kind;
	r->parallel = l->parallel;
	r->shadowless = l->shadowless;
	r->tightness = l->tightness;
	r->fade_distance = l->fade_distance;
	r->fade_power = l->fade_power;
	r->size1 = l->size1;
	r->size2 = l->size2;
	r->adaptive = l->adaptive;
	r->jitter = l->jitter;
	r->circular = l->circular;
	r->orient = l->orient;
	r->media_interaction = l->media_interaction;
	r->media_attenuation = l->media_attenuation;
	r->lgroup = l->lgroup;
}

static struct rform *lower_scene_here(const struct scene *sc, int threads, volatile sig_atomic_t *cancel,
				      bool compact);

struct lower_job {
	const struct scene *sc;
	int threads;
	volatile sig_atomic_t *cancel;
	bool compact;
	struct rform *rf;
};

static void lower_job_run(void *arg, int i)
{
	struct lower_job *j = arg;
	(void)i;
	j->rf = lower_scene_here(j->sc, j->threads, j->cancel, j->compact);
}

/* Pigments, normals and textures are lowered recursively (lower_tex.c):
 * a scene whose nesting (the front end's depth, bounded by --max-nesting)
 * outgrows the caller's stack is lowered on a thread with a stack sized
 * for it. */
#if defined(__SANITIZE_ADDRESS__)
#define LOWER_PER_DEPTH ((size_t)4 << 10)
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LOWER_PER_DEPTH ((size_t)4 << 10)
#endif
#endif
#ifndef LOWER_PER_DEPTH
#define LOWER_PER_DEPTH ((size_t)1 << 10)
#endif
#define LOWER_HERE_DEPTH 1000

struct rform *lower_scene(const struct scene *sc, int threads)
{
	return lower_scene_cancel(sc, threads, NULL);
}

static struct rform *lower_scene_how(const struct scene *sc, int threads, volatile sig_atomic_t *cancel,
				     bool compact)
{
	if (sc->map_depth <= LOWER_HERE_DEPTH)
		return lower_scene_here(sc, threads, cancel, compact);
	struct lower_job j = { sc, threads, cancel, compact, NULL };
	team_run(1, ((size_t)8 << 20) + (size_t)sc->map_depth * LOWER_PER_DEPTH, lower_job_run, &j);
	return j.rf;
}

struct rform *lower_scene_cancel(const struct scene *sc, int threads, volatile sig_atomic_t *cancel)
{
	return lower_scene_how(sc, threads, cancel, true);
}

struct rform *lower_scene_records(const struct scene *sc, int threads)
{
	return lower_scene_how(sc, threads, NULL, false);
}

static struct rform *lower_cancel_free(struct lctx *L)
{
	free(L->slots);
	if (L->obj_heap)
		free(L->rf->obj);
	free(L->rf->bvh.nodes);
	free(L->rf->bvh.items);
	lower_compact_free(L);
	arena_free(L->a);
	return NULL;
}

/* The BVH over the bounded objects, table objects and compact spheres in
 * scene order, and its records in leaf order. */
static void lower_bvh(struct lctx *L, size_t nb)
{
	struct rform *rf = L->rf;
	size_t n = nb + L->ncs;
	uint32_t *map = xmalloc((n + 1) * sizeof *map); /* >= nobj: compact sphere map - nobj */
	struct bvh_box *boxes = xmalloc((n + 1) * sizeof *boxes); /* the build frees it */
	size_t k = 0, j = 0;
	double size = 0;
	for (size_t i = 0; i <= rf->nobj; i++) {
		/* the compact spheres before table object i */
		const struct robj *o = i < rf->nobj ? rf->obj[i] : NULL;
		uint32_t before = !o ? UINT32_MAX : o->bounded ? (uint32_t)(o->rank - rf->ntop) : o->rank;
		for (; j < L->ncs && L->cs[j].seq < before; j++, k++) {
			const struct lcs *c = &L->cs[j];
			vec3 e = v3(c->r, c->r, c->r);
			map[k] = (uint32_t)(rf->nobj + j);
			boxes[k].lo = v3_sub(c->c, e);
			boxes[k].hi = v3_add(c->c, e);
			boxes[k].id = (uint32_t)k;
			size = fmax(size, fmax(v3_maxabs(boxes[k].lo), v3_maxabs(boxes[k].hi)));
		}
		if (i == rf->nobj)
			break;
		if (rf->obj[i]->bounded) {
			map[k] = (uint32_t)i;
			boxes[k].lo = rf->obj[i]->lo;
			boxes[k].hi = rf->obj[i]->hi;
			boxes[k].id = (uint32_t)k;
			k++;
		} else {
			rf->unbounded[rf->nunbounded++] = (uint32_t)i;
		}
	}
	L->cs_size = size;
	bvh_build_boxes_cancel(&rf->bvh, NULL, n, boxes, L->threads, L->cancel);
	if (L->cancel && *L->cancel) {
		free(map);
		return;
	}
	size_t ntop = rf->ntop;
	rf->prim = arena_alloc(L->a, (rf->bvh.nitems + 1) * sizeof *rf->prim);
	for (size_t i = 0; i < rf->bvh.nitems; i++) {
		/* items: box indices; the records take their place */
		uint32_t m = map[rf->bvh.items[i]];
		if (m < rf->nobj)
			prim_of(&rf->prim[i], rf->obj[m]);
		else
			lower_compact_prim(&rf->prim[i], &L->cs[m - rf->nobj], (uint32_t)(ntop + L->cs[m - rf->nobj].seq));
	}
	free(map);
	free(rf->bvh.items);
	rf->bvh.items = NULL;
}

static struct rform *lower_scene_here(const struct scene *sc, int threads, volatile sig_atomic_t *cancel,
				      bool compact)
{
	if (threads <= 0)
		threads = omp_get_max_threads();
	struct arena *a = arena_new();
	struct rform *rf = arena_alloc(a, sizeof *rf);
	struct lctx L;
	memset(&L, 0, sizeof L);
	L.rf = rf;
	L.sc = sc;
	L.noise_gen = noise_scene_generator(sc);
	rf->noise_gen = L.noise_gen;
	L.threads = threads;
	L.a = a;
	L.cancel = cancel;
	rf->arena = a;
	rf->default_interior = interior_default();
	rf->origin = sc->camera.location;
	rf->cam_dir = sc->camera.direction;
	rf->cam_up = sc->camera.up;
	rf->cam_right = sc->camera.right;
	rf->cam_kind = sc->camera.kind;
	rf->cam_angle = sc->camera.angle;
	rf->cam_vangle = sc->camera.v_angle;
	if (sc->camera.normal)
		rf->cam_normal = lower_camera_normal(&L, sc->camera.normal);
	if (sc->camera.kind == CAM_MESH)
		rf->meshcam = lower_meshcam(&L, &sc->camera, rf->origin);
	rf->cam_aperture = sc->camera.aperture;
	rf->cam_blur = sc->camera.blur_samples;
	rf->cam_blur_min = sc->camera.blur_min;
	rf->cam_confidence = sc->camera.confidence;
	rf->cam_variance = sc->camera.variance;
	rf->cam_focal_distance = sc->camera.focal_distance;
	size_t ntop = 0;
	for (size_t i = 0; i < sc->nobjects; i++)
		ntop += count_top(sc->objects[i]);
	L.compact = compact && ntop >= LOWER_COMPACT_MIN;
	/* a compact scene's table grows (xmalloc'd) and takes no room for the
	 * compact spheres */
	if (L.compact)
		L.obj_heap = true;
	else
		rf->obj = arena_alloc(a, (ntop ? ntop : 1) * sizeof *rf->obj);
	L.obj_cap = L.compact ? 0 : ntop;
	if (L.compact) { /* room for all: no copies as it grows (untouched pages cost nothing) */
		L.cs_cap = ntop;
		L.cs = xmalloc(ntop * sizeof *L.cs);
	}
	for (size_t i = 0; i < sc->nobjects && !lower_cancelled(&L); i++) {
		struct inherit in = { NULL, NULL, sc->objects[i], 0, 0, false };
		lower_top(&L, sc->objects[i], in);
	}
	if (L.obj_heap) {
		struct robj **t = arena_alloc(a, (rf->nobj ? rf->nobj : 1) * sizeof *t);
		if (rf->nobj)
			memcpy(t, rf->obj, rf->nobj * sizeof *t);
		free(rf->obj);
		rf->obj = t;
		L.obj_heap = false;
	}
	if (L.cancelled || (cancel && *cancel))
		return lower_cancel_free(&L);
	/* the order that wins a tie between coincident surfaces: POV-Ray's,
	 * the unbounded objects first, each kind in scene order (an robj's
	 * rank holds its place so far) */
	rf->ncs = L.ncs;
	rf->ntop = rf->nobj + L.ncs;
	for (size_t i = 0; i < rf->nobj; i++)
		rf->obj[i]->rank = (uint32_t)(rf->obj[i]->bounded ? rf->ntop + rf->obj[i]->rank : rf->obj[i]->rank);
	/* BVH over bounded objects */
	size_t nb = 0;
	for (size_t i = 0; i < rf->nobj; i++)
		if (rf->obj[i]->bounded)
			nb++;
	rf->unbounded = arena_alloc(a, (rf->nobj - nb + 1) * sizeof *rf->unbounded);
	lower_bvh(&L, nb);
	lower_compact_classes(&L);
	free(L.cs);
	L.cs = NULL;
	L.ncs = 0;
	if (cancel && *cancel)
		return lower_cancel_free(&L);
	rf->uprim = arena_alloc(a, (rf->nunbounded + 1) * sizeof *rf->uprim);
	for (size_t i = 0; i < rf->nunbounded; i++)
		prim_of(&rf->uprim[i], rf->obj[rf->unbounded[i]]);
	/* lights */
	rf->lights = arena_alloc(a, (sc->nlights ? sc->nlights : 1) * sizeof *rf->lights);
	for (size_t i = 0; i < sc->nlights; i++)
		lower_light(rf, sc->lights[i], &rf->lights[rf->nlights++]);
	/* optics: projected_through's objects, outside the scene's lists */
	for (size_t i = 0; i < sc->nlights; i++) {
		const struct scene_object *po = sc->lights[i]->projected_through;
		if (!po)
			continue;
		struct inherit none;
		memset(&none, 0, sizeof none);
		struct rlight *r = &rf->lights[i];
		r->proj = lower_obj(&L, po, none);
		if (!r->proj) /* nothing to be projected through: no light */
			r->colour = (struct colour){ 0, 0, 0, 0, 0 };
		rf->features |= FEAT_SHADOWS;
	}
	lower_sky(&L, sc);
	lower_rainbows(&L, sc);
	lower_media_atmos(&L, sc);
	lower_settings(&L, sc);
	lower_photons(&L, sc);
	free(L.slots);
	rf->map_depth = L.max_depth;
	rf->bytes = arena_bytes(a) + rf->bvh.nnodes * sizeof *rf->bvh.nodes;
	return rf;
}

void lower_free(struct rform *rf)
{
	if (!rf)
		return;
	free(rf->bvh.nodes); /* xmalloc'd (lower_bvh), NULL for a function's */
	arena_free(rf->arena);
}

