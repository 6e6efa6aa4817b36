/* uvcheck.c - uv_mapping where strahl computes no uv coordinates.  POV-Ray
 * 3.7 gives spheres, boxes, tori, lathes, sors and bicubic patches uv
 * coordinates of their own, which strahl does not model (meshes have
 * theirs, every other shape takes the hit point's x and y, as in POV-Ray:
 * render/shape_uv.c).  After the scene is read, a uv_mapping pigment that
 * such a shape shows (through its texture or interior texture, its own or
 * its CSG parents', at any depth of maps) is refused by name.  The same
 * pass carries the object modifier uv_mapping of a CSG down to the objects
 * below it. */
#include <stdlib.h>

#include "front/parse_int.h"

/* the pigments and textures already looked at: pointer -> the uv_mapping
 * pigment found below it (or none) */
struct uvmemo {
	const void **key;
	const struct pigment **val;
	size_t cap, n;
};

static size_t slot_of(const struct uvmemo *m, const void *k)
{
	size_t h = ((size_t)(uintptr_t)k >> 4) * 0x9E3779B97F4A7C15ull;
	size_t i = h & (m->cap - 1);
	while (m->key[i] && m->key[i] != k)
		i = (i + 1) & (m->cap - 1);
	return i;
}

static bool memo_get(const struct uvmemo *m, const void *k, const struct pigment **v)
{
	if (!m->cap)
		return false;
	size_t i = slot_of(m, k);
	if (!m->key[i])
		return false;
	*v = m->val[i];
	return true;
}

static void memo_put(struct uvmemo *m, const void *k, const struct pigment *v)
{
	if (2 * (m->n + 1) > m->cap) {
		struct uvmemo g = { NULL, NULL, m->cap ? 2 * m->cap : 256, 0 };
		g.key = xcalloc(g.cap, sizeof *g.key);
		g.val = xcalloc(g.cap, sizeof *g.val);
		for (size_t i = 0; i < m->cap; i++)
			if (m->key[i]) {
				size_t j = slot_of(&g, m->key[i]);
				g.key[j] = m->key[i];
				g.val[j] = m->val[i];
				g.n++;
			}
		free(m->key);
		free(m->val);
		*m = g;
	}
	size_t i = slot_of(m, k);
	if (!m->key[i])
		m->n++;
	m->key[i] = k;
	m->val[i] = v;
}

static const struct pigment *pig_uv(struct uvmemo *m, const struct pigment *p)
{
	const struct pigment *r = NULL;
	if (!p || p->kind == PAT_SOLID)
		return NULL;
	if (memo_get(m, p, &r))
		return r;
	if (p->kind == PAT_UV)
		r = p;
	for (size_t i = 0; !r && p->map && i < p->map->n; i++)
		r = pig_uv(m, p->map->e[i].pigment);
	if (!r && p->pp && p->pp->sub)
		r = pig_uv(m, p->pp->sub);
	memo_put(m, p, r);
	return r;
}

/* a texture of layers of plain colours (or none): no uv_mapping below it,
 * and no need to remember it (a million objects of their own colours would
 * fill the memo with them) */
static bool tex_plain(const struct texture *t)
{
	if (t->pattern || t->nmap)
		return false;
	for (size_t i = 0; i < t->nlayers; i++)
		if (t->layers[i].pigment && t->layers[i].pigment->kind != PAT_SOLID)
			return false;
	return true;
}

static const struct pigment *tex_uv(struct uvmemo *m, const struct texture *t)
{
	const struct pigment *r = NULL;
	if (!t || tex_plain(t))
		return NULL;
	if (memo_get(m, t, &r))
		return r;
	if (t->pattern && t->pattern->kind == PAT_UV)
		r = t->pattern;
	for (size_t i = 0; !r && i < t->nlayers; i++)
		r = pig_uv(m, t->layers[i].pigment);
	for (size_t i = 0; !r && i < t->nmap; i++)
		r = tex_uv(m, t->map[i].tex);
	memo_put(m, t, r);
	return r;
}

/* the shapes whose own uv coordinates strahl does not compute */
static const char *uv_refused(enum shape_kind k)
{
	switch (k) {
	case SHAPE_SPHERE: return "uv_mapping on a sphere";
	case SHAPE_BOX: return "uv_mapping on a box";
	case SHAPE_TORUS: return "uv_mapping on a torus";
	case SHAPE_LATHE: return "uv_mapping on a lathe";
	case SHAPE_SOR: return "uv_mapping on a sor";
	case SHAPE_BICUBIC: return "uv_mapping on a bicubic_patch";
	default: return NULL;
	}
}

struct uvitem {
	struct scene_object *o;
	const struct texture *tex, *itex;
	bool uv; /* below a CSG with uv_mapping */
};

/* uv_mapping on a CSG reaches every object below it, their own textures
 * too (as POV-Ray sets the flag on them when the scene is read: their
 * textures moved with every transform until then) */
static void uv_below(struct front *F, struct scene_object *o)
{
	if (o->texture && !(o->texture->pattern && o->texture->pattern->kind == PAT_UV))
		o->texture = tex_uv_wrap(F, o->texture, o->loc);
	if (o->interior_texture && !(o->interior_texture->pattern && o->interior_texture->pattern->kind == PAT_UV))
		o->interior_texture = tex_uv_wrap(F, o->interior_texture, o->loc);
	o->flags |= OBJ_UV;
}

/* one leaf: an error when it shows a uv_mapping it has no coordinates for */
static void check_leaf(struct front *F, struct uvmemo *m, const struct uvitem *it)
{
	const char *what = uv_refused(it->o->kind);
	if (!what)
		return;
	const struct pigment *p = tex_uv(m, it->tex);
	if (!p)
		p = tex_uv(m, it->itex);
	if (!p)
		return;
	struct unsup u = { what, p->loc };
	error_unsup(F, &u, it->o->loc);
}

void check_uv_shapes(struct front *F, struct scene *s)
{
	struct uvmemo m = { NULL, NULL, 0, 0 };
	struct uvitem *st = NULL;
	size_t n = 0, cap = 0;
	for (size_t i = 0; i < s->nobjects && F->err.diag.nerrors == 0; i++) {
		struct uvitem top = { s->objects[i], NULL, NULL, false };
		n = 0;
		for (;;) {
			struct uvitem it = top;
			if (it.uv)
				uv_below(F, it.o);
			it.uv = it.uv || (it.o->flags & OBJ_UV);
			if (it.o->texture)
				it.tex = it.o->texture;
			if (it.o->interior_texture)
				it.itex = it.o->interior_texture;
			if (it.o->kind < SHAPE_UNION) {
				check_leaf(F, &m, &it);
			} else {
				for (size_t c = 0; c < it.o->u.csg.n; c++) {
					if (n == cap) {
						cap = cap ? 2 * cap : 32;
						st = xrealloc(st, cap * sizeof *st);
					}
					st[n].o = it.o->u.csg.children[c];
					st[n].tex = it.tex;
					st[n].itex = it.itex;
					st[n].uv = it.uv;
					n++;
				}
			}
			if (n == 0 || F->err.diag.nerrors)
				break;
			top = st[--n];
		}
	}
	free(st);
	free(m.key);
	free(m.val);
}
