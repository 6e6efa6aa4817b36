/* export_tex.c - strahl export: normals, finishes and textures (layered
 * textures in maps declared before the objects); export.c writes the rest. */
#include <stdio.h>
#include <stdlib.h>

#include "scene/export_int.h"
#include "util/arena.h"

static void wnormal_body(FILE *o, const struct normal *n, const struct xform *obj);

static double nmap_value(const void *m, size_t i)
{
	return ((const struct normal *)m)->map[i].value;
}

static void nmap_entry(FILE *o, const void *m, size_t i)
{
	wnormal_body(o, ((const struct normal *)m)->map[i].normal, NULL);
}

static void wnormal_map(FILE *o, const struct normal *n)
{
	wmap(o, "normal_map", n, n->nmap, nmap_value, nmap_entry);
}

/* the inside of normal { }, or of a normal_map entry (obj NULL: its
 * transform is written as it is) */
static void wnormal_body(FILE *o, const struct normal *n, const struct xform *obj)
{
	static const char *const kinds[] = { "bumps", "dents", "wrinkles", "ripples", "waves" };
	const struct pigment *p = &n->pat;
	if (n->kind == NRM_PATTERN) {
		bool list = p->kind == PAT_CHECKER || p->kind == PAT_HEXAGON || p->kind == PAT_BRICK;
		wpattern_head(o, p);
		if (list) {
			for (size_t i = 0; i < n->nmap; i++) {
				fputs(i ? ", " : " ", o);
				wnormal(o, n->map[i].normal, NULL);
			}
		} else {
			wpattern_body(o, p);
		}
		if (n->nmap && !list)
			wnormal_map(o, n);
		if (n->nslope) {
			fputs(" slope_map {", o);
			for (size_t i = 0; i < n->nslope; i++)
				fprintf(o, " [" G " <" G ", " G ">]", n->slope[i].value, n->slope[i].height,
					n->slope[i].slope);
			fputs(" }", o);
		}
	} else if (n->kind == NRM_QUILTED) {
		fprintf(o, "quilted control0 " G " control1 " G, n->control0, n->control1);
		if (p->has_turb) {
			fputs(" turbulence ", o);
			wv(o, p->turbulence);
			fprintf(o, " octaves %d omega " G " lambda " G, p->octaves, p->omega, p->lambda);
		}
	} else if (n->kind == NRM_FACETS) {
		fprintf(o, "facets size " G " coords " G " metric " G, p->pp->facets_size, p->pp->facets_coords,
			p->pp->facets_metric);
	} else if (n->kind == NRM_BUMP_MAP) {
		/* the image is not written: the exported file says so */
		fputs("bumps\n#error \"strahl export: a bump_map cannot be exported\"\n", o);
	} else if (n->kind == NRM_AVERAGE) {
		fputs("average", o);
		if (n->nmap)
			wnormal_map(o, n);
	} else {
		fputs(kinds[n->kind], o);
		if (n->kind == NRM_RIPPLES || n->kind == NRM_WAVES)
			fprintf(o, " frequency " G " phase " G, p->frequency, p->phase);
		if (p->has_turb) {
			fputs(" turbulence ", o);
			wv(o, p->turbulence);
			fprintf(o, " octaves %d omega " G " lambda " G, p->octaves, p->omega, p->lambda);
		}
		if (p->noise_generator)
			fprintf(o, " noise_generator %d", p->noise_generator);
	}
	fprintf(o, " bump_size " G " accuracy " G, n->amount, n->accuracy);
	if (n->no_bump_scale)
		fputs(" no_bump_scale", o);
	wxf_pattern(o, p, obj);
}

void wnormal(FILE *o, const struct normal *n, const struct xform *obj)
{
	fputs("normal { ", o);
	wnormal_body(o, n, obj);
	fputs(" }", o);
}

void wfinish(FILE *o, const struct finish *f)
{
	fputs("finish { ambient ", o);
	wrgb(o, f->ambient);
	fputs(" emission ", o);
	wrgb(o, f->emission);
	fprintf(o, " diffuse " G ", " G " brilliance " G " phong " G " phong_size " G " specular " G,
		f->diffuse, f->diffuse_back, f->brilliance, f->phong, f->phong_size, f->specular);
	if (f->roughness_inv > 0)
		fprintf(o, " roughness " G, 1.0 / f->roughness_inv);
	fprintf(o, " metallic " G " crand " G, f->metallic, f->crand);
	fputs(" reflection { ", o);
	wrgb(o, f->reflect_min);
	fputs(", ", o);
	wrgb(o, f->reflect_max);
	fprintf(o, " fresnel %d falloff " G, f->reflect_fresnel ? 1 : 0, f->reflect_falloff);
	if (f->reflect_exponent_inv > 0)
		fprintf(o, " exponent " G, 1.0 / f->reflect_exponent_inv);
	fprintf(o, " metallic " G " }", f->reflect_metallic);
	if (f->conserve_energy)
		fputs(" conserve_energy", o);
	if (f->irid != 0)
		fprintf(o, " irid { " G " thickness " G " turbulence " G " }", f->irid, f->irid_thickness,
			f->irid_turbulence);
	if (f->legacy_refraction != 1)
		fprintf(o, " refraction " G, f->legacy_refraction);
	if (f->legacy_ior != 0)
		fprintf(o, " ior " G, f->legacy_ior);
	if (f->sss) {
		const double *t = f->sss_translucency, *a = f->sss_anisotropy;
		fputs(" subsurface { translucency ", o);
		wrgb(o, (struct colour){ t[0], t[1], t[2], 0, 0 });
		fputs(" anisotropy ", o);
		wrgb(o, (struct colour){ a[0], a[1], a[2], 0, 0 });
		fputs(" }", o);
	}
	fputs(" }", o);
}

/* The layered textures inside patterned textures: POV-Ray reads one
 * texture in a map entry, so they are declared before the objects (a
 * #declare inside a texture is not found there), named by their place in
 * this list, with the transform of the pattern that holds them (POV-Ray
 * evaluates them in its space). */
static struct layered_list {
	struct layered_item { const struct texture *t; const struct xform *outer; } *e;
	size_t n, cap;
} layered;

static void layered_collect(const struct texture *t)
{
	if (!t || !t->pattern)
		return;
	for (size_t i = 0; i < t->nmap; i++) {
		const struct texture *e = t->map[i].tex;
		layered_collect(e);
		if (e->pattern || e->nlayers < 2)
			continue;
		if (layered.n == layered.cap) {
			size_t nc = layered.cap ? 2 * layered.cap : 16;
			struct layered_item *ne = realloc(layered.e, nc * sizeof *ne);
			if (!ne)
				continue; /* written as its top layer: see wtex_body */
			layered.e = ne;
			layered.cap = nc;
		}
		layered.e[layered.n].t = e;
		layered.e[layered.n].outer = t->pattern->trans;
		layered.n++;
	}
}

/* the object and its CSG members, depth first in scene order, from a
 * stack of its own (the nesting may be deeper than the C stack allows) */
void layered_collect_obj(const struct scene_object *top)
{
	const struct scene_object **st = xmalloc(16 * sizeof *st);
	size_t n = 0, cap = 16;
	st[n++] = top;
	while (n) {
		const struct scene_object *ob = st[--n];
		layered_collect(ob->texture);
		layered_collect(ob->interior_texture);
		if (ob->kind == SHAPE_MESH)
			for (size_t i = 0; i < ob->u.mesh->ntextures; i++)
				layered_collect(ob->u.mesh->textures[i]);
		if (ob->kind < SHAPE_UNION)
			continue;
		if (n + ob->u.csg.n > cap) {
			cap = 2 * (n + ob->u.csg.n);
			st = xrealloc(st, cap * sizeof *st);
		}
		for (size_t i = ob->u.csg.n; i-- > 0;) /* the first on top */
			st[n++] = ob->u.csg.children[i];
	}
	free(st);
}

static size_t layered_index(const struct texture *t)
{
	for (size_t i = 0; i < layered.n; i++)
		if (layered.e[i].t == t)
			return i;
	return layered.n;
}

static void wtex_body(FILE *o, const struct texture *t, const struct xform *outer);

/* one plain layer's items, transforms relative to outer */
static void wlayer(FILE *o, const struct texture_layer *y, const struct xform *outer)
{
	if (y->pigment)
		wpigment(o, y->pigment, outer);
	fputs(" ", o);
	if (y->normal) {
		wnormal(o, y->normal, outer);
		fputs(" ", o);
	}
	if (y->finish)
		wfinish(o, y->finish);
}

/* a patterned texture's items: the pattern, its entries (with transforms
 * relative to the pattern's: POV-Ray evaluates them in its space), its
 * transform relative to outer */
static double tmap_value(const void *m, size_t i)
{
	return ((const struct texture *)m)->map[i].value;
}

/* an entry's transform is relative to the pattern's */
static void tmap_entry(FILE *o, const void *m, size_t i)
{
	const struct texture *t = m;
	wtex_body(o, t->map[i].tex, t->pattern->trans);
}

void wtex_patterned(FILE *o, const struct texture *t, const struct xform *outer)
{
	const struct pigment *p = t->pattern;
	const struct xform *in = p->trans;
	if (p->kind == PAT_UV) {
		/* uv_mapping TEXTURE_BODY */
		fputs("uv_mapping ", o);
		wtex_body(o, t->map[0].tex, NULL);
		return;
	}
	wpattern_head(o, p);
	if (p->kind == PAT_CHECKER || p->kind == PAT_HEXAGON) {
		for (size_t i = 0; i < t->nmap; i++) {
			fputs(" texture { ", o);
			wtex_body(o, t->map[i].tex, in);
			fputs(" }", o);
		}
	} else {
		wmap(o, "texture_map", t, t->nmap, tmap_value, tmap_entry);
	}
	wpattern_body(o, p);
	if (outer)
		wxf_rel(o, p->trans, outer);
	else
		wxf(o, p->trans);
}

/* a texture's body (inside texture { } or a texture_map entry); a layered
 * one is declared on the spot (a map entry holds one texture) */
static void wtex_body(FILE *o, const struct texture *t, const struct xform *outer)
{
	if (t->pattern) {
		wtex_patterned(o, t, outer);
	} else if (t->nlayers == 1) {
		wlayer(o, &t->layers[0], outer);
	} else {
		size_t k = layered_index(t);
		if (k < layered.n)
			fprintf(o, "strahl_layered_%zu", k);
		else
			wlayer(o, &t->layers[0], outer); /* out of memory: the top layer */
	}
}

void wlayered_declarations(FILE *o)
{
	for (size_t k = 0; k < layered.n; k++) {
		const struct texture *e = layered.e[k].t;
		fprintf(o, "#declare strahl_layered_%zu =", k);
		for (size_t j = e->nlayers; j-- > 0;) {
			fputs(" texture { ", o);
			wlayer(o, &e->layers[j], layered.e[k].outer);
			fputs(" }", o);
		}
		fputs("\n", o);
	}
}

void wtexture(FILE *o, int d, const char *kw, const struct texture *t, const struct xform *obj)
{
	size_t i;
	if (t->pattern) {
		ind(o, d);
		fprintf(o, "%s { ", kw);
		wtex_patterned(o, t, obj);
		fputs(" }\n", o);
		return;
	}
	/* layers[0] is the top: POV-Ray wants the bottom first */
	for (i = t->nlayers; i-- > 0;) {
		ind(o, d);
		fprintf(o, "%s { ", kw);
		if (t->layers[i].pigment)
			wpigment(o, t->layers[i].pigment, obj);
		fputs(" ", o);
		if (t->layers[i].normal) {
			wnormal(o, t->layers[i].normal, obj);
			fputs(" ", o);
		}
		if (t->layers[i].finish)
			wfinish(o, t->layers[i].finish);
		fputs(" }\n", o);
	}
}

void layered_reset(void)
{
	free(layered.e);
	layered.e = NULL;
	layered.n = layered.cap = 0;
}
