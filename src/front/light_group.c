/* light_group.c - light_group { objects lights transforms global_lights }
 * as POV-Ray 3.7 reads it (its Parse_Light_Group and lightgrp.cpp):
 *  - the light_sources written directly in the group are the group's: they
 *    light only its objects, never the rest of the scene (a light inside a
 *    union inside the group stays global);
 *  - when the group has both lights and objects, every object in it, down
 *    through its CSG, is lit by the group's lights, except inside a light
 *    group in it that has lights and objects of its own: those stay lit by
 *    their own group's lights only;
 *  - global_lights (off by default) decides whether the global lights light
 *    the group's objects too; the outermost group's setting holds for every
 *    object in it, those of inner groups included;
 *  - the group is a union otherwise (transforms move its lights too);
 *  - a copy of a group (object { G }) is a group of its own, lit by its own
 *    lights only.
 * Groups are numbered (scene_object.lgroup, light.lgroup); lowering and
 * the tracer read the numbers (render/trace_shade.c). */
#include <stdlib.h>

#include "front/parse_int.h"

static bool lg_is_csg(const struct scene_object *o)
{
	return o->kind == SHAPE_UNION || o->kind == SHAPE_MERGE || o->kind == SHAPE_INTERSECTION ||
	       o->kind == SHAPE_DIFFERENCE;
}

/* a light written directly in the group: marked until the group numbers
 * it (no group has this number) */
#define LG_DIRECT (~0u)

void item_lg_member(struct front *F, struct olist *l, struct objv *v)
{
	if (v->l)
		v->l->lgroup = LG_DIRECT;
	item_list_add(F, l, v);
}

/* every node of o's tree without a group of its own joins group g */
static void lg_promote(struct scene_object *o, unsigned g)
{
	if (o->lgroup != 0)
		return; /* an inner group with lights and objects */
	o->lgroup = g;
	if (lg_is_csg(o))
		for (size_t i = 0; i < o->u.csg.n; i++)
			lg_promote(o->u.csg.children[i], g);
}

void item_light_group(struct front *F, struct olist *kids)
{
	struct item_cur *c = cur(F);
	struct scene_object *o = c->o;
	size_t nl = 0;
	for (size_t i = 0; i < kids->nlights; i++)
		if (kids->lights[i]->lgroup == LG_DIRECT)
			nl++;
	unsigned g = 0;
	if (nl > 0 && kids->n > 0) {
		if (F->lgroup_last == LG_DIRECT - 1)
			fail_at(F, c->loc, "too many light_groups");
		g = ++F->lgroup_last;
	}
	/* the group's lights belong to no object when it has none: they
	 * light nothing (still not global) */
	for (size_t i = 0; i < kids->nlights; i++)
		if (kids->lights[i]->lgroup == LG_DIRECT)
			kids->lights[i]->lgroup = g ? g : ++F->lgroup_last;
	o->u.csg.children = item_list_take(F, c->v, kids);
	o->u.csg.n = kids->n;
	if (g) {
		o->lgroup = g;
		for (size_t i = 0; i < kids->n; i++)
			lg_promote(o->u.csg.children[i], g);
	}
	o->no_global_lights = true;
}

void item_global_lights(struct front *F, double v)
{
	cur(F)->o->no_global_lights = !(v > 0.5);
}

void item_lg_photons(struct front *F, struct tv kw)
{
	if (tkw(kw) != KW_photons)
		fail_at(F, tloc(kw.t), "'%s' is not allowed in a light_group (only transforms, "
			"global_lights and photons)", tok_text(kw));
	item_photons_rad(F, kw);
}

/* POV-Ray's Set_CSG_Children_Flag: the group's setting on every object
 * below it, through unions, merges, intersections and differences */
static void lg_set_global(struct scene_object *o, bool no_global)
{
	if (!lg_is_csg(o)) {
		o->no_global_lights = no_global;
		return;
	}
	for (size_t i = 0; i < o->u.csg.n; i++)
		lg_set_global(o->u.csg.children[i], no_global);
}

struct objv *item_light_group_end(struct front *F)
{
	struct scene_object *o = cur(F)->o;
	for (size_t i = 0; i < o->u.csg.n; i++)
		lg_set_global(o->u.csg.children[i], o->no_global_lights);
	return item_end(F);
}

/* ---- copies ------------------------------------------------------------------ */

struct lg_map {
	size_t n, cap;
	unsigned *from, *to;
};

/* the number of group g in the copy (new on first sight; more groups than
 * numbers would need more objects than memory holds) */
static unsigned lg_map_get(struct front *F, struct lg_map *m, unsigned g)
{
	if (g == 0)
		return 0;
	for (size_t i = 0; i < m->n; i++)
		if (m->from[i] == g)
			return m->to[i];
	if (m->n == m->cap) {
		m->cap = m->cap ? 2 * m->cap : 8;
		m->from = xrealloc(m->from, m->cap * sizeof *m->from);
		m->to = xrealloc(m->to, m->cap * sizeof *m->to);
	}
	m->from[m->n] = g;
	m->to[m->n] = ++F->lgroup_last;
	return m->to[m->n++];
}

static void lg_map_obj(struct front *F, struct lg_map *m, struct scene_object *o)
{
	o->lgroup = lg_map_get(F, m, o->lgroup);
	if (lg_is_csg(o))
		for (size_t i = 0; i < o->u.csg.n; i++)
			lg_map_obj(F, m, o->u.csg.children[i]);
}

void lg_renumber(struct front *F, struct objv *v)
{
	if (F->lgroup_last == 0)
		return; /* no light_group read so far: nothing to number */
	struct lg_map m = { 0, 0, NULL, NULL };
	for (size_t i = 0; i < v->nlights; i++)
		v->lights[i]->lgroup = lg_map_get(F, &m, v->lights[i]->lgroup);
	if (v->l)
		v->l->lgroup = lg_map_get(F, &m, v->l->lgroup);
	if (v->o)
		lg_map_obj(F, &m, v->o);
	free(m.from);
	free(m.to);
}
