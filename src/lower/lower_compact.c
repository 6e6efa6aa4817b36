/* lower_compact.c - compact spheres (rform.h RPRIM_CSPHERE): a plain
 * top-level sphere of a big scene becomes one 64-byte record, its object
 * record and texture shared with every sphere of its class.
 *
 * A sphere is plain when lowering it whole (lower_obj.c) would give an
 * untransformed sphere (the transform a similarity, folded into the
 * centre and radius) with the default interior, no interior texture, no
 * flag that skips a ray, inverts or takes part in photons, and a texture
 * of one layer: a solid pigment with filter and transmit 0, no normal, a
 * finish without the old finish { ior }.  Its class is what the rest of
 * its struct robj and struct rtex hold: finish, flags, radiosity
 * importance and light group; the tracer rebuilds the struct robj of a
 * hit (render/trace.h struct rcs_mat) field for field. */
#include "lower/lower_internal.h"

#include <stdlib.h>
#include <string.h>

/* the flags a compact sphere may carry (its class keeps them) */
#define CS_FLAGS (OBJ_HOLLOW | OBJ_HOLLOW_SET | OBJ_DOUBLE_ILLUMINATE)

/* FNV-1a over the finish's bytes (equal bytes: one class; a finish equal
 * field for field with other padding only costs a class more) */
static uint64_t fin_hash(const struct finish *f)
{
	const unsigned char *b = (const unsigned char *)f;
	uint64_t h = 0xcbf29ce484222325ull;
	for (size_t i = 0; i < sizeof *f; i++)
		h = (h ^ b[i]) * 0x100000001b3ull;
	return h;
}

static size_t key_hash(const struct cs_key *k, uint64_t fh, size_t cap)
{
	uint32_t imp;
	memcpy(&imp, &k->importance, sizeof imp);
	uint64_t h = fh;
	h ^= ((uint64_t)k->flags << 1 | k->lg_noglobal) * 0xC2B2AE3D27D4EB4Full;
	h ^= ((uint64_t)imp << 32 | k->lgroup) * 0x165667B19E3779F9ull;
	h ^= h >> 29;
	return (size_t)(h & (cap - 1));
}

static bool key_is(const struct rcs_class *c, const struct cs_key *k)
{
	return c->o.flags == k->flags && c->o.importance == k->importance && c->o.lgroup == k->lgroup &&
	       c->o.lg_noglobal == k->lg_noglobal && memcmp(c->tex.one.fin, k->fin, sizeof *k->fin) == 0;
}

static void map_grow(struct lctx *L)
{
	size_t cap = L->cls_mcap ? 2 * L->cls_mcap : 64;
	uint32_t *m = xcalloc(cap, sizeof *m);
	for (size_t i = 0; i < L->ncls; i++) {
		const struct rcs_class *c = &L->cls[i];
		struct cs_key k = { c->tex.one.fin, c->o.flags, c->o.importance, c->o.lgroup, c->o.lg_noglobal };
		size_t j = key_hash(&k, fin_hash(k.fin), cap);
		while (m[j])
			j = (j + 1) & (cap - 1);
		m[j] = (uint32_t)i + 1;
	}
	free(L->cls_map);
	L->cls_map = m;
	L->cls_mcap = cap;
}

/* The class of key k (textures, hence finishes, shared by content), made
 * when new; UINT32_MAX: no room for more. */
static uint32_t class_find(struct lctx *L, const struct cs_key *k)
{
	if (2 * (L->ncls + 1) > L->cls_mcap)
		map_grow(L);
	size_t j = key_hash(k, fin_hash(k->fin), L->cls_mcap);
	for (; L->cls_map[j]; j = (j + 1) & (L->cls_mcap - 1)) {
		const struct rcs_class *c = &L->cls[L->cls_map[j] - 1];
		if (key_is(c, k))
			return L->cls_map[j] - 1;
	}
	if (L->ncls >= RCS_MAX_CLASSES)
		return UINT32_MAX;
	if (L->ncls == L->cls_cap) {
		L->cls_cap = L->cls_cap ? 2 * L->cls_cap : 4;
		L->cls = xrealloc(L->cls, L->cls_cap * sizeof *L->cls);
	}
	struct rcs_class *c = &L->cls[L->ncls];
	memset(c, 0, sizeof *c);
	c->o.kind = SHAPE_SPHERE;
	c->o.flags = k->flags;
	c->o.xk = XK_NONE;
	c->o.interior = &L->rf->default_interior;
	c->o.bounded = true;
	c->o.importance = k->importance;
	c->o.lgroup = k->lgroup;
	c->o.lg_noglobal = k->lg_noglobal;
	/* the scene's finish, or (none) a copy of the default one, as lower_tex */
	const struct finish *f = k->fin;
	if (f == &L->cs_deffin) {
		struct finish *d = lalloc(L, sizeof *d);
		*d = L->cs_deffin;
		f = d;
	}
	c->tex.n = 1;
	c->tex.one.fin = f;
	c->tex.opaque = true;
	lower_finish_features(L, f);
	L->cls_map[j] = (uint32_t)L->ncls + 1;
	return (uint32_t)L->ncls++;
}

/* class_find, the last key's class first (a scene's spheres often share
 * one finish) */
static uint32_t class_of(struct lctx *L, const struct cs_key *k)
{
	if (!k->fin) {
		if (!L->cs_def_set) {
			L->cs_deffin = finish_default();
			L->cs_def_set = true;
		}
		struct cs_key d = *k;
		d.fin = &L->cs_deffin;
		return class_of(L, &d);
	}
	const struct cs_key *q = &L->cs_last;
	if (q->fin && q->fin == k->fin && q->flags == k->flags &&
	    q->importance == k->importance && q->lgroup == k->lgroup && q->lg_noglobal == k->lg_noglobal)
		return L->cs_last_cls;
	uint32_t c = class_find(L, k);
	L->cs_last = *k;
	L->cs_last_cls = c;
	return c;
}

bool lower_compact_sphere(struct lctx *L, const struct scene_object *so, struct inherit in)
{
	const struct rform *rf = L->rf;
	const unsigned pass = OBJ_NO_IMAGE | OBJ_NO_REFLECTION | OBJ_NO_SHADOW | OBJ_NO_RADIOSITY;
	if (!L->compact || so->kind != SHAPE_SPHERE || so->interior || in.interior || so->interior_texture)
		return false;
	unsigned flags = so->flags | (in.flags & pass);
	if (flags & ~(unsigned)CS_FLAGS)
		return false;
	const struct texture *t = so->texture ? so->texture : in.tex;
	if (!t)
		t = L->sc->default_texture;
	if (!t || t->pattern || t->nlayers != 1 || t->layers[0].normal)
		return false;
	const struct pigment *p = t->layers[0].pigment;
	const struct finish *fin = t->layers[0].finish;
	if ((p && p->kind != PAT_SOLID) || (p && (p->colour.f != 0 || p->colour.t != 0)) ||
	    (fin && fin->legacy_ior != 0))
		return false;
	if (rf->default_interior.fade_distance != 0 || rf->default_interior.ior != 1.0)
		return false;
	double m[4][3], s = 0;
	lower_centred(so->trans, rf->origin, m);
	if (!lower_similarity(m, &s))
		return false;
	struct cs_key k = { fin, flags, so->rad_importance > 0 ? so->rad_importance : in.importance, so->lgroup,
			    so->no_global_lights };
	uint32_t cls = class_of(L, &k);
	if (cls == UINT32_MAX)
		return false;
	if (L->ncs == L->cs_cap) {
		L->cs_cap = L->cs_cap ? 2 * L->cs_cap : 1024;
		L->cs = xrealloc(L->cs, L->cs_cap * sizeof *L->cs);
	}
	struct lcs *c = &L->cs[L->ncs++];
	c->c = xf_point(CM(m), so->u.sphere.centre);
	c->r = fabs(so->u.sphere.radius) * s;
	c->rgb[0] = p ? p->colour.r : 0;
	c->rgb[1] = p ? p->colour.g : 0;
	c->rgb[2] = p ? p->colour.b : 0;
	c->seq = L->seq++;
	c->cls = cls;
	/* what lowering the object whole records */
	if (so->trans && !xform_is_identity(so->trans))
		L->rf->features |= FEAT_TRANSFORMS;
	if (L->depth + 1 > L->max_depth)
		L->max_depth = L->depth + 1; /* its texture */
	return true;
}

void lower_compact_prim(struct rprim *p, const struct lcs *s, uint32_t rank)
{
	memset(p, 0, sizeof *p);
	p->c = s->c;
	p->r = s->r;
	memcpy(p->u.rgb, s->rgb, sizeof p->u.rgb);
	p->rank = rank;
	p->kind = RPRIM_CSPHERE;
	p->cls = s->cls;
}

void lower_compact_classes(struct lctx *L)
{
	struct rform *rf = L->rf;
	struct rcs_class *c = lalloc(L, (L->ncls ? L->ncls : 1) * sizeof *c);
	for (size_t i = 0; i < L->ncls; i++) {
		c[i] = L->cls[i];
		c[i].o.ikey = NULL;
	}
	rf->cs_cls = c;
	rf->ncs_cls = L->ncls;
	free(L->cls_map);
	L->cls_map = NULL;
	free(L->cls);
	L->cls = NULL;
	L->ncls = L->cls_cap = L->cls_mcap = 0;
}

void lower_compact_free(struct lctx *L)
{
	free(L->cs);
	L->cs = NULL;
	L->ncs = L->cs_cap = 0;
	free(L->cls_map);
	L->cls_map = NULL;
	free(L->cls);
	L->cls = NULL;
	L->ncls = L->cls_cap = L->cls_mcap = 0;
}
