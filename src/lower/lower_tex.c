/* lower_tex.c - pigments, normals and textures into the render form
 * (lower_internal.h): each texture once, its pigments with their
 * centred-world to pattern-space matrices and their colour maps (POV-Ray's
 * default map where none is written). */
#include "lower/lower_fn.h"
#include "lower/lower_internal.h"

#include <stdlib.h>
#include <string.h>

/* ---- the texture map: scene texture -> lowered texture ------------------- */

static size_t hptr(const void *p, size_t cap)
{
	uintptr_t x = (uintptr_t)p;
	/* the high half of the product: every key bit reaches it (the low
	 * bits, used before, clustered arena pointers) */
	x = (x >> 4) * 0x9E3779B97F4A7C15ull;
	return (size_t)(x >> 32 ^ x >> 48) & (cap - 1);
}

static void *map_get(struct lctx *L, const void *k)
{
	if (L->cap == 0)
		return NULL;
	for (size_t i = hptr(k, L->cap);; i = (i + 1) & (L->cap - 1)) {
		if (L->slots[i].key == NULL)
			return NULL;
		if (L->slots[i].key == k)
			return L->slots[i].val;
	}
}

static void map_put(struct lctx *L, const void *k, void *v)
{
	if (2 * (L->used + 1) > L->cap) {
		size_t oc = L->cap, nc = oc ? oc * 2 : 64;
		struct lslot *os = L->slots;
		L->slots = xcalloc(nc, sizeof *L->slots);
		L->cap = nc;
		L->used = 0;
		for (size_t i = 0; i < oc; i++)
			if (os[i].key)
				map_put(L, os[i].key, os[i].val);
		free(os);
	}
	size_t i = hptr(k, L->cap);
	while (L->slots[i].key != NULL && L->slots[i].key != k)
		i = (i + 1) & (L->cap - 1);
	if (L->slots[i].key == NULL)
		L->used++;
	L->slots[i].key = k;
	L->slots[i].val = v;
}

/* ---- pigments and textures ------------------------------------------------ */

static const struct colour C_BLACK = { 0, 0, 0, 0, 0 };

static bool colour_opaque(struct colour c) { return c.f == 0 && c.t == 0; }

/* ---- default colour maps (POV-Ray's pigment.cpp defaults) ------------------ */

#define E(v, r, g, b) { v, { r, g, b, 0, 0 }, NULL }
static const struct rmap_entry MAP_GREY[] = { E(0, 0, 0, 0), E(1, 1, 1, 1) };
static const struct rmap_entry MAP_RADIAL[] = {
	E(0.0, 0, 1, 1), E(0.333, 1, 1, 0), E(0.666, 1, 0, 1), E(1.0, 0, 1, 1),
};
static const struct rmap_entry MAP_BOZO[] = {
	E(0.4, 1, 1, 1), E(0.4, 0, 1, 0), E(0.6, 0, 1, 0),
	E(0.6, 0, 0, 1), E(0.8, 0, 0, 1), E(0.8, 1, 0, 0),
};
static const struct rmap_entry MAP_WOOD[] = { E(0.6, 0.666, 0.312, 0.2), E(0.6, 0.4, 0.1333, 0.066) };
static const struct rmap_entry MAP_MARBLE[] = {
	E(0.0, 0.9, 0.8, 0.8), E(0.9, 0.9, 0.08, 0.08), E(0.9, 0, 0, 0),
};
static const struct rmap_entry MAP_AGATE[] = {
	E(0.0, 1.0, 1.0, 1.0), E(0.5, 0.95, 0.75, 0.5), E(0.5, 0.9, 0.7, 0.5),
	E(0.6, 0.9, 0.7, 0.4), E(0.6, 1.0, 0.7, 0.4), E(1.0, 0.6, 0.3, 0.0),
};
#undef E

/* POV-Ray's colour map for a pattern written without one; *n receives the
 * number of entries.  checker and hexagon: the scene's list colours
 * (scene_list_colours), values 0, 1 (, 2). */
static struct rmap_entry *default_map(struct lctx *L, enum pattern_kind kind, size_t *n)
{
	if (kind == PAT_CHECKER || kind == PAT_HEXAGON) {
		*n = kind == PAT_CHECKER ? 2 : 3;
		struct rmap_entry *m = lalloc(L, *n * sizeof *m);
		for (size_t i = 0; i < *n; i++) {
			m[i].value = (double)i;
			m[i].colour = scene_list_colours[i];
		}
		return m;
	}
#define RET(m) do { *n = sizeof m / sizeof m[0]; return (struct rmap_entry *)m; } while (0)
	switch (kind) {
	case PAT_RADIAL: RET(MAP_RADIAL);
	case PAT_BOZO: RET(MAP_BOZO);
	case PAT_WOOD: RET(MAP_WOOD);
	case PAT_MARBLE: RET(MAP_MARBLE);
	case PAT_AGATE: RET(MAP_AGATE);
	default: RET(MAP_GREY);
	}
#undef RET
}

/* Pigments and normals are lowered once per scene pigment and frame (the
 * camera-centred world or the zero origin of a normal's own space): a
 * pigment that names another twice in its map would otherwise be lowered
 * 2^depth times.  The key is the pointer plus a tag; a struct's address is
 * aligned, so no tagged key is another struct's plain address. */
enum { KEY_PIG = 1, KEY_NRM = 3 };

static const void *memo_key(const void *p, int tag, const struct lctx *L)
{
	vec3 o = L->rf->origin;
	bool zero = o.x == 0 && o.y == 0 && o.z == 0;
	return (const char *)p + tag + (zero ? 1 : 0);
}

struct pig_memo {
	struct rpig *r;
	bool opaque;
};

static void depth_in(struct lctx *L)
{
	if (++L->depth > L->max_depth)
		L->max_depth = L->depth;
}

static struct rpig *lower_pig_once(struct lctx *L, const struct pigment *p, bool *opaque);

struct rpig *lower_pig(struct lctx *L, const struct pigment *p, bool *opaque)
{
	if (!p || p->kind == PAT_SOLID)
		return lower_pig_once(L, p, opaque);
	const void *k = memo_key(p, KEY_PIG, L);
	struct pig_memo *m = map_get(L, k);
	if (!m) {
		bool op = true;
		m = lalloc(L, sizeof *m);
		depth_in(L);
		m->r = lower_pig_once(L, p, &op);
		L->depth--;
		m->opaque = op;
		map_put(L, k, m);
	}
	if (!m->opaque)
		*opaque = false;
	return m->r;
}

static struct rpig *lower_pig_once(struct lctx *L, const struct pigment *p, bool *opaque)
{
	if (!p || p->kind == PAT_SOLID) {
		/* kind and colour are all pig_eval reads of a solid pigment */
		struct rpig *r = lalloc(L, RPIG_SIZE_SOLID);
		r->kind = PAT_SOLID;
		r->colour = p ? p->colour : C_BLACK;
		if (p && !colour_opaque(p->colour))
			*opaque = false;
		return r;
	}
	struct rpig *r = lalloc(L, sizeof *r);
	r->kind = p->kind;
	r->colour = p->colour;
	r->vector = p->vector;
	r->frequency = p->frequency;
	r->phase = p->phase;
	r->wave = p->wave;
	r->exponent = p->wave_exponent;
	r->has_turb = p->has_turb;
	r->turbulence = p->turbulence;
	r->octaves = p->octaves;
	r->omega = p->omega;
	r->lambda = p->lambda;
	r->agate_turb = p->agate_turb;
	r->arms = p->arms;
	r->crackle_form = p->crackle_form;
	r->crackle_metric = p->crackle_metric;
	r->crackle_offset = p->crackle_offset;
	r->crackle_solid = p->crackle_solid;
	r->noise_gen = p->noise_generator ? p->noise_generator : L->noise_gen;
	/* the later patterns' parameters and the warps (render/pattern.h) */
	r->pp = p->pp;
	if (p->kind == PAT_FUNCTION && p->pp && p->pp->fn && p->pp->fn->has_pig) {
		/* a function reaching pigment functions: their pigments lowered */
		struct pat_params *np = lalloc(L, sizeof *np);
		*np = *p->pp;
		np->fn = lower_fn(L, p->pp->fn);
		r->pp = np;
	}
	if (p->kind == PAT_SLOPE && p->pp->slope->point_at) {
		/* slope's point_at: a point of the centred world */
		struct pat_params *np = lalloc(L, sizeof *np);
		struct slope_params *ns = lalloc(L, sizeof *ns);
		*np = *p->pp;
		*ns = *p->pp->slope;
		ns->dir = v3_sub(ns->dir, L->rf->origin);
		np->slope = ns;
		r->pp = np;
	}
	r->nwarps = p->nwarps;
	r->warps = p->warps;
	r->nwaves = L->sc->number_of_waves > 0 ? L->sc->number_of_waves : NORMAL_NWAVES;
	if (r->nwaves > NORMAL_MAX_WAVES)
		r->nwaves = NORMAL_MAX_WAVES;
	if (p->kind == PAT_OBJECT && p->pp->object) {
		/* the object pattern's object lives in this pattern's space */
		vec3 o = L->rf->origin;
		struct inherit none;
		memset(&none, 0, sizeof none);
		L->rf->origin = v3(0, 0, 0);
		r->obj = lower_obj(L, p->pp->object, none);
		L->rf->origin = o;
	}
	if (p->pp && p->pp->sub) {
		/* pigment_pattern's pigment lives in this pattern's space */
		vec3 o = L->rf->origin;
		bool sub_opaque = true;
		L->rf->origin = v3(0, 0, 0);
		r->sub = lower_pig(L, p->pp->sub, &sub_opaque);
		L->rf->origin = o;
		if (p->kind == PAT_UV && !sub_opaque)
			*opaque = false; /* uv_mapping shows its pigment's colours */
	}
	vec3 org = L->rf->origin;
	if (p->trans || org.x != 0 || org.y != 0 || org.z != 0) {
		double m[4][3];
		/* pattern -> centred world, inverted */
		lower_centred(p->trans, org, m);
		r->has_xf = true;
		if (!lower_inverse(r->inv, m)) {
			memset(r->inv, 0, sizeof r->inv);
			r->inv[0][0] = r->inv[1][1] = r->inv[2][2] = 1;
		}
	}
	if (p->kind == PAT_SOLID) {
		if (!colour_opaque(p->colour))
			*opaque = false;
		return r;
	}
	if (p->kind == PAT_IMAGE) {
		/* clear where off the image (once, a map type's poles), its alpha,
		 * filter and transmit */
		const struct image_map *im = p->pp->image;
		if (im->once || im->map_type != 0 || im->img->has_alpha || im->all_filter != 0 ||
		    im->all_transmit != 0 || im->pal5)
			*opaque = false;
		L->rf->features |= FEAT_PATTERNS;
		return r;
	}
	if (p->map && p->map->n > 0) {
		r->nmap = p->map->n;
		r->map = lalloc(L, r->nmap * sizeof *r->map);
		for (size_t i = 0; i < r->nmap; i++) {
			r->map[i].value = p->map->e[i].value;
			r->map[i].colour = p->map->e[i].colour;
			if (p->map->e[i].pigment) {
				r->map[i].pig = lower_pig(L, p->map->e[i].pigment, opaque);
				r->map_pigs = true;
			} else if (!colour_opaque(p->map->e[i].colour)) {
				*opaque = false;
			}
		}
	} else {
		/* POV-Ray's default map for the pattern (static entries) */
		r->map = default_map(L, p->kind, &r->nmap);
	}
	L->rf->features |= FEAT_PATTERNS | FEAT_NOISE;
	return r;
}

static const struct rnormal *lower_normal_once(struct lctx *L, const struct normal *n);

static const struct rnormal *lower_normal(struct lctx *L, const struct normal *n)
{
	const void *k = memo_key(n, KEY_NRM, L);
	const struct rnormal *r = map_get(L, k);
	if (!r) {
		depth_in(L);
		r = lower_normal_once(L, n);
		L->depth--;
		map_put(L, k, (void *)r);
	}
	return r;
}

static const struct rnormal *lower_normal_once(struct lctx *L, const struct normal *n)
{
	struct rnormal *r = lalloc(L, sizeof *r);
	bool dummy = true;
	r->kind = n->kind;
	r->amount = n->amount;
	r->delta = n->accuracy;
	r->no_bump_scale = n->no_bump_scale;
	r->nslope = n->nslope;
	r->control0 = n->control0;
	r->control1 = n->control1;
	r->nwaves = L->sc->number_of_waves > 0 ? L->sc->number_of_waves : NORMAL_NWAVES;
	if (r->nwaves > NORMAL_MAX_WAVES)
		r->nwaves = NORMAL_MAX_WAVES;
	r->slope = n->slope;
	struct rpig *pat = lower_pig(L, &n->pat, &dummy);
	r->pat = pat;
	L->rf->features |= FEAT_NOISE;
	if (n->kind == NRM_PATTERN) {
		struct rpig *raw = lalloc(L, sizeof *raw);
		*raw = *pat;
		raw->has_xf = false;
		raw->nwarps = 0;
		/* the warp happens once, at the centre point; marble and wood
		 * keep turbulence inside their own formula */
		if (raw->kind != PAT_MARBLE && raw->kind != PAT_WOOD)
			raw->turbulence = v3(0, 0, 0);
		r->raw = raw;
	}
	if (n->pat.trans) {
		r->has_lin = true;
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 3; j++)
				r->lin[i][j] = n->pat.trans->m[i][j];
	}
	if (n->nmap) {
		/* the entries live in this normal's space, not the centred
		 * world: lower them without the camera shift */
		vec3 org = L->rf->origin;
		L->rf->origin = v3(0, 0, 0);
		r->nmap = n->nmap;
		r->map = lalloc(L, n->nmap * sizeof *r->map);
		for (size_t i = 0; i < n->nmap; i++) {
			r->map[i].value = n->map[i].value;
			r->map[i].n = lower_normal(L, n->map[i].normal);
		}
		L->rf->origin = org;
	}
	return r;
}

const struct rnormal *lower_camera_normal(struct lctx *L, const struct normal *n)
{
	vec3 org = L->rf->origin;
	const struct rnormal *r;
	L->rf->origin = v3(0, 0, 0);
	r = lower_normal(L, n);
	L->rf->origin = org;
	return r;
}

/* a patterned texture: its pattern and its entries, each lowered once */
static void lower_patterned(struct lctx *L, const struct texture *t, struct rtex *r)
{
	bool dummy = true;
	struct rtex_pattern *rp = lalloc(L, sizeof *rp);
	struct rtmap *m = lalloc(L, t->nmap * sizeof *m);
	const struct pigment *p = t->pattern;
	r->n = 0;
	r->layers = &r->one;
	rp->pig = lower_pig(L, p, &dummy);
	/* uv_mapping: its texture lives in uv space, not the centred world */
	vec3 org = L->rf->origin;
	if (p->kind == PAT_UV)
		L->rf->origin = v3(0, 0, 0);
	rp->shift = p->has_turb && p->kind != PAT_MARBLE && p->kind != PAT_WOOD &&
		    (p->turbulence.x != 0 || p->turbulence.y != 0 || p->turbulence.z != 0);
	rp->warp = p->nwarps > 0;
	if (rp->shift || rp->warp)
		lower_centred(p->trans, L->rf->origin, rp->fwd);
	for (size_t i = 0; i < t->nmap; i++) {
		m[i].value = t->map[i].value;
		m[i].tex = lower_tex(L, t->map[i].tex);
		r->opaque &= m[i].tex->opaque;
		r->has_normal |= m[i].tex->has_normal;
	}
	L->rf->origin = org;
	rp->nmap = t->nmap;
	rp->map = m;
	r->pat = rp;
}

/* a texture's memo key: its pointer, tagged when it is lowered without the
 * camera shift (uv_mapping's texture lives in uv space) */
static const void *tex_key(const struct texture *t, const struct lctx *L)
{
	vec3 o = L->rf->origin;
	return o.x == 0 && o.y == 0 && o.z == 0 ? (const void *)((const char *)t + 5) : (const void *)t;
}

void lower_finish_features(struct lctx *L, const struct finish *f)
{
	if (f->phong > 0 || f->specular > 0)
		L->rf->features |= FEAT_HIGHLIGHTS;
	if (f->reflect_max.r != 0 || f->reflect_max.g != 0 || f->reflect_max.b != 0 ||
	    f->reflect_min.r != 0 || f->reflect_min.g != 0 || f->reflect_min.b != 0)
		L->rf->features |= FEAT_REFLECTION;
	if (f->irid != 0 && f->irid_turbulence != 0)
		L->rf->features |= FEAT_NOISE; /* the film's thickness */
}

const struct rtex *lower_tex(struct lctx *L, const struct texture *t)
{
	struct rtex *r = t ? map_get(L, tex_key(t, L)) : L->black;
	if (r)
		return r;
	depth_in(L);
	r = lalloc(L, sizeof *r);
	r->opaque = true;
	r->has_normal = false;
	r->pat = NULL;
	if (t && t->pattern) {
		lower_patterned(L, t, r);
	} else if (!t || t->nlayers == 0) {
		struct finish *f = lalloc(L, sizeof *f);
		*f = finish_default();
		r->n = 1;
		r->layers = &r->one;
		r->layers[0].pig = lower_pig(L, NULL, &r->opaque);
		r->layers[0].fin = f;
	} else {
		r->n = t->nlayers;
		r->layers = r->n == 1 ? &r->one : lalloc(L, r->n * sizeof *r->layers);
		for (size_t i = 0; i < r->n; i++) {
			r->layers[i].pig = lower_pig(L, t->layers[i].pigment, &r->opaque);
			if (t->layers[i].normal) {
				r->layers[i].nrm = lower_normal(L, t->layers[i].normal);
				r->has_normal = true;
			}
			if (t->layers[i].finish) {
				r->layers[i].fin = t->layers[i].finish;
			} else {
				struct finish *f = lalloc(L, sizeof *f);
				*f = finish_default();
				r->layers[i].fin = f;
			}
			lower_finish_features(L, r->layers[i].fin);
		}
	}
	if (!r->opaque)
		L->rf->features |= FEAT_TRANSPARENCY;
	L->depth--;
	if (t)
		map_put(L, tex_key(t, L), r);
	else
		L->black = r;
	return r;
}

