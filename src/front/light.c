/* light.c - light sources: the item functions of light_source { } that the
 * statement grammar (grammar/scene.y) calls (kinds, area lights,
 * looks_like, projected_through) and its checks. */
#include <float.h>
#include <math.h>

#include "front/parse_int.h"

#define AREA_LIGHT_MAX_SAMPLES 1000000

void item_light_begin(struct front *F, struct tv kw)
{
	struct objv *v = objv_new(F);
	struct light *L = sa(F, sizeof *L);
	L->loc = tloc(kw.t);
	L->kind = LIGHT_POINT;
	L->point_at = v3(0, 0, 1);
	L->radius_deg = 30;
	L->falloff_deg = 45;
	L->adaptive = 100;
	L->media_interaction = true;
	v->l = L;
	item_push(F, v, "light_source");
	cur(F)->kw = tkw(kw);
	cur(F)->loc = L->loc;
	cur(F)->spot = false;
}

/* light_source { L ... }: a copy of the light L, then object modifiers */
void item_light_like(struct front *F, struct tv id)
{
	struct item_cur *c = cur(F);
	const struct objv *s = id.val->p;
	if (!s->l)
		fail_expected(F, id, "a numeric expression");
	c->v = objv_copy(F, s);
	c->o = c->v->o;
	c->kw = -1;
}

void item_light_head(struct front *F, vec3 at)
{
	struct light *L = cur(F)->v->l;
	L->location = at;
	L->colour = F->it.col;
}

void item_colour(struct front *F, struct tv t)
{
	give_back(F, t);
	F->it.col = parse_colour(F, true);
}

void item_light_kind(struct front *F, struct tv kw)
{
	struct item_cur *c = cur(F);
	struct light *L = c->v->l;
	if (tkw(kw) == KW_spotlight) {
		L->kind = LIGHT_SPOT;
		L->radius_deg = 30;
		L->falloff_deg = 45;
	} else {
		L->kind = LIGHT_CYLINDER;
		L->radius_deg = 0.75;
		L->falloff_deg = 1;
		L->parallel = true;
	}
	L->tightness = 0;
	c->spot = true;
}

void item_light_flag(struct front *F, struct tv kw)
{
	struct light *L = cur(F)->v->l;
	switch (tkw(kw)) {
	case KW_parallel: L->parallel = true; break;
	case KW_shadowless: L->shadowless = true; break;
	case KW_jitter: L->jitter = true; break;
	case KW_circular: L->circular = true; break;
	default: L->orient = true; break;
	}
}

void item_light_needs_direction(struct front *F, struct tv kw)
{
	struct item_cur *c = cur(F);
	if (!c->spot && !c->v->l->parallel)
		fail_at(F, tloc(kw.t), "'point_at' needs 'spotlight', 'cylinder' or 'parallel' first");
}

void item_light_point_at(struct front *F, vec3 v)
{
	cur(F)->v->l->point_at = v;
}

void item_light_needs_spot(struct front *F, struct tv kw)
{
	if (!cur(F)->spot)
		fail_at(F, tloc(kw.t), "'%s' cannot be used with a point light (write 'spotlight' or 'cylinder' first)",
			tok_text(kw));
}

void item_light_float(struct front *F, struct tv kw, double d)
{
	struct light *L = cur(F)->v->l;
	switch (tkw(kw)) {
	case KW_radius: L->radius_deg = d; break;
	case KW_falloff: L->falloff_deg = d; break;
	case KW_tightness: L->tightness = d; break;
	case KW_fade_distance: L->fade_distance = d; break;
	case KW_fade_power: L->fade_power = d; break;
	case KW_adaptive: L->adaptive = eval_dtoi(d); break;
	default: fail_expected(F, kw, "a light_source item or '}'");
	}
}

void item_light_area(struct front *F, vec3 a1, vec3 a2, double n1, struct src_loc l, double n2)
{
	struct light *L = cur(F)->v->l;
	L->area = true;
	L->axis1 = a1;
	L->axis2 = a2;
	if (eval_dtoi(n1) <= 0 || eval_dtoi(n2) <= 0)
		fail_at(F, l, "area_light sizes must be at least 1, found %g, %g", n1, n2);
	/* every rendering thread holds a colour per sample of the largest
	 * area light: a bound instead of running out of memory (POV-Ray) */
	if ((double)eval_dtoi(n1) * (double)eval_dtoi(n2) > AREA_LIGHT_MAX_SAMPLES)
		fail_at(F, l, "area_light %d x %d is %.0f samples: at most %d (as 1000 x 1000) are allowed",
			eval_dtoi(n1), eval_dtoi(n2), (double)eval_dtoi(n1) * (double)eval_dtoi(n2),
			AREA_LIGHT_MAX_SAMPLES);
	L->size1 = eval_dtoi(n1);
	L->size2 = eval_dtoi(n2);
}

void item_light_bool(struct front *F, struct tv kw, bool on)
{
	struct light *L = cur(F)->v->l;
	switch (tkw(kw)) {
	case KW_area_illumination: L->area_illumination = on; break;
	case KW_media_interaction: L->media_interaction = on; break;
	default: L->media_attenuation = on; break;
	}
}

/* the object placed at the light's location, casting no shadow */
void item_looks_like(struct front *F, struct objv *c)
{
	struct objv *v = cur(F)->v;
	struct light *L = v->l;
	struct xform x;
	inherit_unsup(&v->unsup, c->unsup);
	if (c->o) {
		xform_translate(&x, L->location);
		obj_xform(F, c->o, &x);
		c->o->flags |= OBJ_NO_SHADOW;
		L->looks_like = c->o;
	}
}

/* the object the light is projected through: not placed in the scene,
 * moved by the light's transforms (not to its location), its texture and
 * interior unused (POV-Ray) */
void item_projected_through(struct front *F, struct tv kw, struct objv *c)
{
	struct objv *v = cur(F)->v;
	struct light *L = v->l;
	inherit_unsup(&v->unsup, c->unsup);
	if (!c->o)
		fail_at(F, tloc(kw.t), "'projected_through' needs an object, not a light_source");
	if (L->projected_through)
		fail_at(F, tloc(kw.t), "only one 'projected_through' is allowed in a light_source");
	L->projected_through = c->o;
}

struct objv *item_light_end(struct front *F)
{
	struct item_cur *c = cur(F);
	struct light *L = c->v->l;
	struct src_loc l = c->loc;
	if (c->kw < 0)
		return item_pop(F); /* from an identifier: already checked */
	if (L->circular && !L->area)
		warn_at(F, l, "'circular' only affects area lights");
	if (L->orient && !L->area)
		warn_at(F, l, "'orient' only affects area lights");
	if (L->circular && L->area && (L->size1 < 2 || L->size2 < 2))
		fail_at(F, l, "'circular' needs both area_light sizes above 1");
	if (L->kind == LIGHT_POINT && L->parallel)
		L->kind = LIGHT_PARALLEL_POINT;
	if (!isfinite(v3_maxabs(L->location)) || !isfinite(v3_maxabs(L->point_at)))
		fail_at(F, l, "the light's location or point_at is not a finite number");
	if (c->spot || L->parallel) {
		/* the light's direction is point_at - location: it must exist,
		 * judged against the size of the coordinates it came from */
		double sc = fmax(v3_maxabs(L->point_at), v3_maxabs(L->location));
		double d = v3_len(v3_sub(L->point_at, L->location));
		if (!(d > 64.0 * DBL_EPSILON * sc) || !isfinite(d))
			fail_at(F, l, "light_source point_at equals its location: the %s light has no direction",
				L->kind == LIGHT_SPOT ? "spot" : L->kind == LIGHT_CYLINDER ? "cylinder" : "parallel");
	}
	if (L->area) {
		double l1 = v3_len(L->axis1), l2 = v3_len(L->axis2);
		double sc = fmax(l1, l2);
		if (!(l1 > 0) || !(l2 > 0))
			warn_at(F, l, "area_light axis %d has zero length: the lights of that axis coincide",
				!(l1 > 0) ? 1 : 2);
		else if (!(v3_len(v3_cross(L->axis1, L->axis2)) > 64.0 * DBL_EPSILON * sc * sc))
			warn_at(F, l, "area_light axes are parallel: the area light is a line of lights");
	}
	return item_pop(F);
}
