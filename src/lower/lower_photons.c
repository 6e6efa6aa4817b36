/* lower_photons.c - photons into the render form: the settings with the
 * scene's max_trace_level and adc_bailout filled in, the lights' photon
 * flags, and the targets in POV-Ray's search order (a target at the top,
 * or a member of a CSG that is not one) with the bounds of the objects
 * that carry their number (front/photons.c numbered them). */
#include <math.h>

#include "lower/lower_internal.h"

#define PH_HUGE 1.0e7 /* POV-Ray's BOUND_HUGE / 2 around an unbounded target */

static unsigned ph_id(unsigned flags)
{
	return (flags >> OBJ_PH_ID_SHIFT) & OBJ_PH_ID_MAX;
}

/* the targets of the scene graph, in order: their number, flags, density */
static void ph_find(struct lctx *L, const struct scene_object *o, struct rph_target *t, size_t *n,
		    size_t cap)
{
	if (o->flags & OBJ_PH_TARGET) {
		if (*n < cap && (*n == 0 || ph_id(o->flags) > t[*n - 1].id)) {
			struct rph_target *r = &t[(*n)++];
			r->id = ph_id(o->flags);
			r->flags = o->flags;
			r->density = o->ph_density;
			r->lo = v3(INFINITY, INFINITY, INFINITY);
			r->hi = v3(-INFINITY, -INFINITY, -INFINITY);
		}
		return;
	}
	if (o->kind < SHAPE_UNION)
		return;
	for (size_t i = 0; i < o->u.csg.n; i++)
		ph_find(L, o->u.csg.children[i], t, n, cap);
}

static size_t ph_count(const struct scene_object *o)
{
	if (o->flags & OBJ_PH_TARGET)
		return 1;
	size_t n = 0;
	if (o->kind >= SHAPE_UNION)
		for (size_t i = 0; i < o->u.csg.n; i++)
			n += ph_count(o->u.csg.children[i]);
	return n;
}

/* the bounds of the lowered objects with target number id */
static void ph_bounds(const struct robj *o, struct rph_target *t)
{
	if (ph_id(o->flags) == t->id && (o->flags & OBJ_PH_TARGET)) {
		if (!o->bounded) {
			t->lo = v3(-PH_HUGE, -PH_HUGE, -PH_HUGE);
			t->hi = v3(PH_HUGE, PH_HUGE, PH_HUGE);
		} else {
			t->lo = v3_min(t->lo, o->lo);
			t->hi = v3_max(t->hi, o->hi);
		}
		return;
	}
	if (o->kind >= SHAPE_UNION && o->kind <= SHAPE_DIFFERENCE)
		for (size_t i = 0; i < o->g.csg.n; i++)
			ph_bounds(o->g.csg.child[i], t);
}

void lower_photons(struct lctx *L, const struct scene *sc)
{
	struct rform *rf = L->rf;
	if (!sc->photons.on)
		return;
	for (size_t i = 0; i < sc->nlights && i < rf->nlights; i++) {
		rf->lights[i].ph_flags = sc->lights[i]->ph_flags;
		rf->lights[i].ph_area = sc->lights[i]->ph_area_light;
	}
	size_t cap = 0;
	for (size_t i = 0; i < sc->nobjects; i++)
		cap += ph_count(sc->objects[i]);
	if (cap == 0)
		return;
	struct rphotons *p = lalloc(L, sizeof *p);
	p->set = sc->photons;
	if (p->set.max_trace_level < 0)
		p->set.max_trace_level = sc->max_trace_level;
	if (p->set.adc_bailout < 0)
		p->set.adc_bailout = sc->adc_bailout;
	p->targets = lalloc(L, cap * sizeof *p->targets);
	for (size_t i = 0; i < sc->nobjects; i++)
		ph_find(L, sc->objects[i], p->targets, &p->ntargets, cap);
	size_t k = 0;
	for (size_t j = 0; j < p->ntargets; j++) {
		struct rph_target *t = &p->targets[j];
		for (size_t i = 0; i < rf->nobj; i++)
			ph_bounds(rf->obj[i], t);
		if (t->lo.x <= t->hi.x) /* some object of it is left */
			p->targets[k++] = *t;
	}
	p->ntargets = k;
	if (k)
		rf->photons = p;
}
