/* export_light.c - strahl export's lights: light_source with its
 * area light and projected_through, and the light groups around the
 * objects they light (export_int.h). */
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>

#include "scene/export_int.h"
#include "util/arena.h"

void wlight(FILE *o, const struct light *l)
{
	fputs("light_source { ", o);
	wv(o, l->location);
	fputs(", ", o);
	wrgb(o, l->colour);
	if (l->kind == LIGHT_SPOT || l->kind == LIGHT_CYLINDER)
		fprintf(o, " %s radius " G " falloff " G " tightness " G, l->kind == LIGHT_SPOT ? "spotlight" : "cylinder",
			l->radius_deg, l->falloff_deg, l->tightness);
	if (l->parallel)
		fputs(" parallel", o);
	if (l->kind != LIGHT_POINT) {
		fputs(" point_at ", o);
		wv(o, l->point_at);
	}
	if (l->shadowless)
		fputs(" shadowless", o);
	if (l->fade_distance != 0 || l->fade_power != 0)
		fprintf(o, " fade_distance " G " fade_power " G, l->fade_distance, l->fade_power);
	if (l->area) {
		fputs(" area_light ", o);
		wv(o, l->axis1);
		fputs(", ", o);
		wv(o, l->axis2);
		fprintf(o, ", %d, %d adaptive %d", l->size1, l->size2, l->adaptive);
		if (l->jitter) fputs(" jitter", o);
		if (l->circular) fputs(" circular", o);
		if (l->orient) fputs(" orient", o);
		if (l->area_illumination) fputs(" area_illumination on", o);
	}
	fprintf(o, " media_interaction %s media_attenuation %s", l->media_interaction ? "on" : "off",
		l->media_attenuation ? "on" : "off");
	/* a looks_like object is in scene->objects too (no_shadow): written there */
	if (l->projected_through) {
		fputs("\n\tprojected_through {\n", o);
		wobject(o, 2, l->projected_through);
		fputs("\t}", o);
	}
	fputs("\n}\n", o);
}
/* ---- optics: light_group ------------------------------------------------------ */

/* a stack of objects to visit (the nesting is the input's: no recursion) */
struct objstack {
	const struct scene_object **v;
	size_t n, cap;
};

static void os_push(struct objstack *st, const struct scene_object *ob)
{
	if (st->n == st->cap) {
		st->cap = st->cap ? 2 * st->cap : 64;
		st->v = xrealloc(st->v, st->cap * sizeof *st->v);
	}
	st->v[st->n++] = ob;
}

/* whether every leaf of top is in the same light group with the same
 * global_lights (*g, *ng; *none stays true when top has no leaf) */
static bool lg_uniform(const struct scene_object *top, unsigned *g, bool *ng, bool *none)
{
	struct objstack st = { NULL, 0, 0 };
	bool ok = true;
	os_push(&st, top);
	while (st.n && ok) {
		const struct scene_object *ob = st.v[--st.n];
		if (ob->kind >= SHAPE_UNION) {
			for (size_t i = ob->u.csg.n; i-- > 0;)
				os_push(&st, ob->u.csg.children[i]);
		} else if (*none) {
			*none = false;
			*g = ob->lgroup;
			*ng = ob->no_global_lights;
		} else {
			ok = *g == ob->lgroup && *ng == ob->no_global_lights;
		}
	}
	free(st.v);
	return ok;
}

/* a top-level object: in a light_group of its own with its group's lights
 * when it is in one, a union split into its members when they are in
 * different ones (a union only groups: its members carry its textures,
 * flags and transforms) */
void wobject_lg(FILE *o, const struct scene *s, const struct scene_object *top)
{
	struct objstack st = { NULL, 0, 0 };
	os_push(&st, top);
	while (st.n) {
		const struct scene_object *ob = st.v[--st.n];
		unsigned g = 0;
		bool ng = false, none = true;
		if (lg_uniform(ob, &g, &ng, &none)) {
			if (none || (g == 0 && !ng)) {
				wobject(o, 0, ob);
				continue;
			}
			fputs("light_group {\n", o);
			for (size_t i = 0; g && i < s->nlights; i++)
				if (s->lights[i]->lgroup == g)
					wlight(o, s->lights[i]);
			wobject(o, 1, ob);
			fprintf(o, "\tglobal_lights %s\n}\n", ng ? "off" : "on");
		} else if (ob->kind == SHAPE_UNION) {
			for (size_t i = ob->u.csg.n; i-- > 0;)
				os_push(&st, ob->u.csg.children[i]);
		} else {
			fputs("#error \"strahl export: light groups inside one merge, intersection or difference "
			      "cannot be written\"\n", o);
		}
	}
	free(st.v);
}
