/* export.c - the scene graph as flat POV-Ray SDL (strahl export).
 *
 * Flat means: no declarations, every leaf object written with its complete
 * object-to-world transform as one matrix, and every texture written after
 * that matrix with its own complete pattern-to-world matrix, so POV-Ray
 * applies nothing twice.  CSG nodes carry no transform of their own. */
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene/export_int.h"
#include "scene/output.h"
#include "util/arena.h"

/* Indentation shows nesting up to IND_MAX levels and no deeper: a line's
 * indentation is then bounded and the output linear in the scene (8,000
 * nested unions wrote 451 MB with two blanks a level). */
#define IND_MAX 16

void ind(FILE *o, int d)
{
	static const char blanks[] = "                                "; /* 2 * IND_MAX */
	fputs(blanks + 2 * (IND_MAX - (d < IND_MAX ? (d > 0 ? d : 0) : IND_MAX)), o);
}

void wv(FILE *o, vec3 v)
{
	fprintf(o, "<" G ", " G ", " G ">", v.x, v.y, v.z);
}

static void wc(FILE *o, struct colour c)
{
	fprintf(o, "rgbft <" G ", " G ", " G ", " G ", " G ">", c.r, c.g, c.b, c.f, c.t);
}

void wrgb(FILE *o, struct colour c)
{
	fprintf(o, "rgb <" G ", " G ", " G ">", c.r, c.g, c.b);
}

/* an SDL string literal: quote, backslash and the control characters that
 * have an escape written as escapes */
static void wqstr(FILE *o, const char *s, size_t n)
{
	static const char ctl[] = "abtnvfr"; /* escape letters for 7..13 */
	size_t i;
	fputc('"', o);
	for (i = 0; i < n; i++) {
		if (s[i] == '"' || s[i] == '\\') {
			fputc('\\', o);
			fputc(s[i], o);
		} else if (s[i] >= 7 && s[i] <= 13) {
			fputc('\\', o);
			fputc(ctl[s[i] - 7], o);
		} else {
			fputc(s[i], o);
		}
	}
	fputc('"', o);
}

static void wmatrix(FILE *o, const struct xform *x)
{
	int i;
	fputs(" matrix <", o);
	for (i = 0; i < 4; i++)
		fprintf(o, "%s" G ", " G ", " G, i ? ", " : "", x->m[i][0], x->m[i][1], x->m[i][2]);
	fputs(">", o);
}

void wxf(FILE *o, const struct xform *x)
{
	if (x && !xform_is_identity(x))
		wmatrix(o, x);
}

/* pattern transform relative to an object transform written after it */
void wxf_rel(FILE *o, const struct xform *p, const struct xform *obj)
{
	struct xform inv, rel;
	if (!obj) {
		wxf(o, p);
		return;
	}
	inv = *obj;
	xform_invert(&inv);
	if (p)
		xform_compose(&rel, p, &inv);
	else
		rel = inv;
	wxf(o, &rel);
}

static void wpigment_entry(FILE *o, const struct pigment *p, const struct xform *outer);

static void wwarp(FILE *o, const struct pat_warp *w)
{
	fputs(" warp { ", o);
	switch (w->kind) {
	case WARP_REPEAT: {
		vec3 r = v3(w->axis == 0 ? w->width : 0, w->axis == 1 ? w->width : 0, w->axis == 2 ? w->width : 0);
		fputs("repeat ", o);
		wv(o, r);
		fputs(" offset ", o);
		wv(o, w->v);
		fputs(" flip ", o);
		wv(o, v3(w->flip.x < 0, w->flip.y < 0, w->flip.z < 0));
		break;
	}
	case WARP_BLACK_HOLE:
		fputs("black_hole ", o);
		wv(o, w->v);
		fprintf(o, ", " G " strength " G " falloff " G " type %d%s", w->radius, w->strength, w->falloff,
			w->bh_type, w->inverse ? " inverse" : "");
		if (w->has_repeat) {
			fputs(" repeat ", o);
			wv(o, w->bh_repeat);
		}
		if (w->has_turb) {
			fputs(" turbulence ", o);
			wv(o, w->bh_turb);
		}
		break;
	case WARP_TURBULENCE:
		fputs("turbulence ", o);
		wv(o, w->v);
		fprintf(o, " octaves %d omega " G " lambda " G, w->octaves, (double)w->omega, (double)w->lambda);
		break;
	case WARP_CYLINDRICAL:
	case WARP_SPHERICAL:
	case WARP_TOROIDAL:
		fputs(w->kind == WARP_CYLINDRICAL ? "cylindrical" : w->kind == WARP_SPHERICAL ? "spherical" : "toroidal", o);
		fputs(" orientation ", o);
		wv(o, w->orientation);
		fprintf(o, " dist_exp " G, w->dist_exp);
		if (w->kind == WARP_TOROIDAL)
			fprintf(o, " major_radius " G, w->major_radius);
		break;
	case WARP_PLANAR:
		fputs("planar ", o);
		wv(o, w->orientation);
		fprintf(o, ", " G, w->offset);
		break;
	case WARP_CUBIC:
		fputs("cubic", o);
		break;
	}
	fputs(" }", o);
}

/* a pattern's warps, each after the transforms written before it, then
 * the rest of its transform (relative to outer, when given) */
void wxf_pattern(FILE *o, const struct pigment *p, const struct xform *outer)
{
	const struct xform *prev = NULL, *t = p->trans;
	struct xform inv, rel;
	for (size_t i = 0; i < p->nwarps; i++) {
		const struct pat_warp *w = &p->warps[i];
		if (w->space != prev) {
			if (prev) {
				inv = *prev;
				xform_invert(&inv);
				if (w->space)
					xform_compose(&rel, &inv, w->space);
				else
					rel = inv;
				wxf(o, &rel);
			} else {
				wxf(o, w->space);
			}
			prev = w->space;
		}
		wwarp(o, w);
	}
	if (prev) {
		inv = *prev;
		xform_invert(&inv);
		if (t)
			xform_compose(&rel, &inv, t);
		else
			rel = inv;
		t = &rel;
	}
	if (outer)
		wxf_rel(o, t, outer);
	else
		wxf(o, t);
}

/* brick, the fractals, quilted, pigment_pattern: the keyword and its
 * parameters */
static void wpattern_later(FILE *o, const struct pigment *p)
{
	static const char *const ext[] = { "mandel", "julia", "magnet 1 mandel", "magnet 1 julia",
		"magnet 2 mandel", "magnet 2 julia" };
	const struct pat_params *pp = p->pp;
	switch (p->kind) {
	case PAT_CELLS: fputs("cells", o); break;
	case PAT_WAVES: fputs("waves", o); break;
	case PAT_RIPPLES: fputs("ripples", o); break;
	case PAT_BUMPS: fputs("bumps", o); break;
	case PAT_DENTS: fputs("dents", o); break;
	case PAT_QUILTED:
		fprintf(o, "quilted control0 " G " control1 " G, pp->control0, pp->control1);
		break;
	case PAT_MANDEL:
		fputs(ext[pp->fractal], o);
		if (pp->fractal != FRAC_MANDEL && pp->fractal != FRAC_MAGNET1M && pp->fractal != FRAC_MAGNET2M)
			fprintf(o, " <" G ", " G ">,", pp->cu, pp->cv);
		fprintf(o, " %d", pp->iterations);
		if (pp->fractal == FRAC_MANDEL || pp->fractal == FRAC_JULIA)
			fprintf(o, " exponent %d", pp->exponent);
		fprintf(o, " exterior %d, " G " interior %d, " G, pp->ext_type, pp->ext_factor, pp->int_type,
			pp->int_factor);
		break;
	case PAT_FUNCTION:
		/* the compiled code has no source form: the exported file says so */
		fputs("function { 0 }\n#error \"strahl export: a function pattern cannot be exported\"\n", o);
		break;
	case PAT_DENSITY_FILE:
		fprintf(o, "density_file df3 \"%s\" interpolate %d", pp->df3->name, pp->df3_interp);
		break;
	case PAT_AOI: fputs("aoi", o); break;
	case PAT_UV:
		fputs("uv_mapping ", o);
		wpigment_entry(o, pp->sub, NULL);
		break;
	case PAT_OBJECT:
		/* the object is not written inside a pattern */
		fputs("bozo\n#error \"strahl export: an object pattern cannot be exported\"\n", o);
		break;
	case PAT_SLOPE: {
		const struct slope_params *s = pp->slope;
		vec3 d = v3_scale(s->dir, s->slope_len), a = v3_scale(s->alt, s->alt_len);
		fprintf(o, "slope { %s<" G ", " G ", " G ">, " G ", " G, s->point_at ? "point_at " : "", d.x, d.y, d.z,
			s->slope_lo, s->slope_lo + s->slope_w);
		if (s->alt_len != 0)
			fprintf(o, " altitude <" G ", " G ", " G ">, " G ", " G, a.x, a.y, a.z, s->alt_lo,
				s->alt_lo + s->alt_w);
		fputs(" }", o);
		break;
	}
	case PAT_PIGMENT:
		fputs("pigment_pattern { ", o);
		wpigment_entry(o, pp->sub, NULL);
		fputs(" }", o);
		break;
	case PAT_IMAGE: case PAT_IMAGE_PATTERN: case PAT_MATERIAL:
		/* the image is not written: the exported file says so */
		fputs("bozo\n#error \"strahl export: an image_map or image_pattern cannot be exported\"\n", o);
		break;
	default:
		break;
	}
}

/* a map block, " KW { [v E] ... }": entry i's value is value(m, i), its
 * body what entry(o, m, i) writes */
void wmap(FILE *o, const char *kw, const void *m, size_t n, double (*value)(const void *, size_t),
	  void (*entry)(FILE *, const void *, size_t))
{
	fprintf(o, " %s {", kw);
	for (size_t i = 0; i < n; i++) {
		fprintf(o, " [" G " ", value(m, i));
		entry(o, m, i);
		fputs("]", o);
	}
	fputs(" }", o);
}

static double pmap_value(const void *m, size_t i)
{
	return ((const struct pigment *)m)->map->e[i].value;
}

static void pmap_colour(FILE *o, const void *m, size_t i)
{
	wc(o, ((const struct pigment *)m)->map->e[i].colour);
}

/* entries carry their complete transforms: written relative to the map's
 * pigment's, which POV-Ray applies to them as well */
static void pmap_pigment(FILE *o, const void *m, size_t i)
{
	const struct pigment *p = m;
	if (p->map->e[i].pigment)
		wpigment_entry(o, p->map->e[i].pigment, p->trans);
	else
		wc(o, p->map->e[i].colour);
}

void wpattern_body(FILE *o, const struct pigment *p)
{
	static const char *const waves[] = { "ramp_wave", "sine_wave", "triangle_wave", "scallop_wave",
		"cubic_wave", "poly_wave" };
	size_t i;
	bool mapped = p->kind != PAT_SOLID && p->kind != PAT_CHECKER && p->kind != PAT_HEXAGON &&
		      p->kind != PAT_BRICK && p->kind != PAT_UV && p->kind != PAT_OBJECT;
	if (p->kind == PAT_AGATE)
		fprintf(o, " agate_turb " G, p->agate_turb);
	bool pigs = false;
	for (i = 0; p->map && i < p->map->n; i++)
		pigs = pigs || p->map->e[i].pigment != NULL;
	if (mapped && p->map && pigs) {
		/* entries carry their complete transforms: written relative to
		 * this pigment's, which POV-Ray applies to them as well */
		wmap(o, "pigment_map", p, p->map->n, pmap_value, pmap_pigment);
	} else if (mapped && p->map) {
		wmap(o, "color_map", p, p->map->n, pmap_value, pmap_colour);
	}
	if (mapped) {
		fprintf(o, " frequency " G " phase " G, p->frequency, p->phase);
		/* always written: marble and wood default to triangle_wave */
		fprintf(o, " %s", waves[p->wave]);
		if (p->wave == WAVE_POLY)
			fprintf(o, " " G, p->wave_exponent);
	}
	if (p->has_turb && p->kind != PAT_SOLID) {
		fputs(" turbulence ", o);
		wv(o, p->turbulence);
		fprintf(o, " octaves %d omega " G " lambda " G, p->octaves, p->omega, p->lambda);
	}
	if (p->noise_generator)
		fprintf(o, " noise_generator %d", p->noise_generator);
}

/* the pattern's name and its own arguments */
void wpattern_head(FILE *o, const struct pigment *p)
{
	switch (p->kind) {
	case PAT_SOLID:
		wc(o, p->colour);
		break;
	case PAT_CHECKER:
	case PAT_HEXAGON:
	case PAT_BRICK: {
		int i, nl = p->kind == PAT_HEXAGON ? 3 : 2;
		fputs(p->kind == PAT_CHECKER ? "checker" : p->kind == PAT_BRICK ? "brick" : "hexagon", o);
		for (i = 0; i < nl && p->map && (size_t)i < p->map->n; i++) {
			fputs(i ? ", " : " ", o);
			if (p->map->e[i].pigment)
				wpigment(o, p->map->e[i].pigment, p->trans);
			else
				wc(o, p->map->e[i].colour);
		}
		if (p->kind == PAT_BRICK) {
			fputs(" brick_size ", o);
			wv(o, p->pp->brick_size);
			/* POV-Ray takes 2e-10 off the mortar it reads */
			fprintf(o, " mortar " G, p->pp->mortar + 2e-10);
		}
		break;
	}
	case PAT_GRADIENT:
		fputs("gradient ", o);
		wv(o, p->vector);
		break;
	case PAT_BOZO: fputs("bozo", o); break;
	case PAT_SPOTTED: fputs("spotted", o); break;
	case PAT_GRANITE: fputs("granite", o); break;
	case PAT_MARBLE: fputs("marble", o); break;
	case PAT_WOOD: fputs("wood", o); break;
	case PAT_AGATE: fputs("agate", o); break;
	case PAT_LEOPARD: fputs("leopard", o); break;
	case PAT_ONION: fputs("onion", o); break;
	case PAT_WRINKLES: fputs("wrinkles", o); break;
	case PAT_RADIAL: fputs("radial", o); break;
	case PAT_PLANAR: fputs("planar", o); break;
	case PAT_SPHERICAL: fputs("spherical", o); break;
	case PAT_CYLINDRICAL: fputs("cylindrical", o); break;
	case PAT_BOXED: fputs("boxed", o); break;
	case PAT_SPIRAL1: fprintf(o, "spiral1 " G, p->arms); break;
	case PAT_SPIRAL2: fprintf(o, "spiral2 " G, p->arms); break;
	case PAT_AVERAGE: fputs("average", o); break;
	case PAT_CRACKLE:
		fputs("crackle form ", o);
		wv(o, p->crackle_form);
		fprintf(o, " metric " G " offset " G "%s", p->crackle_metric, p->crackle_offset,
			p->crackle_solid ? " solid" : "");
		break;
	default:
		wpattern_later(o, p);
		break;
	}
}

/* a pigment_map entry: the pigment's body without 'pigment { }' (POV-Ray
 * reads none there), its transform relative to the map's pigment */
static void wpigment_entry(FILE *o, const struct pigment *p, const struct xform *outer)
{
	wpattern_head(o, p);
	wpattern_body(o, p);
	wxf_pattern(o, p, outer);
}

void wpigment(FILE *o, const struct pigment *p, const struct xform *obj)
{
	fputs("pigment { ", o);
	wpattern_head(o, p);
	wpattern_body(o, p);
	wxf_pattern(o, p, obj);
	fputs(" }", o);
}

/* prism, lathe, sor: the head as written (a linear prism closed) */
static void wspline(FILE *o, const struct scene_object *ob)
{
	static const char *const kinds[] = { "linear_spline", "quadratic_spline", "cubic_spline", "bezier_spline" };
	const struct scene_spline *s = ob->u.spline;
	size_t i;
	if (ob->kind == SHAPE_SOR)
		fputs("sor {", o);
	else
		fprintf(o, "%s { %s", ob->kind == SHAPE_PRISM ? "prism" : "lathe", kinds[s->kind]);
	if (ob->kind == SHAPE_PRISM)
		fprintf(o, " %s " G ", " G ",", s->conic ? "conic_sweep" : "linear_sweep", s->h1, s->h2);
	fprintf(o, " %zu", s->npoints);
	for (i = 0; i < s->npoints; i++)
		fprintf(o, ", <" G ", " G ">", s->p[i][0], s->p[i][1]);
	fputs(s->open ? " open" : "", o);
	fputs(s->sturm ? " sturm\n" : "\n", o);
}


/* Objects are written from a stack of jobs, not by recursion: a scene's
 * nesting (up to --max-nesting) never outgrows the C stack.  A job writes
 * what it can at once; once it has left a piece of work for later (an
 * object, the modifiers, a line), everything after that piece is left for
 * later too, and the pieces run in the order they were left, before
 * anything queued earlier (the output is that of the recursive writer). */
enum wjob_kind { WJ_OBJECT, WJ_MODS, WJ_LINE, WJ_FLAGS };
struct wjob {
	enum wjob_kind kind;
	int d;
	const struct scene_object *ob; /* WJ_OBJECT, WJ_MODS */
	const char *line;              /* WJ_LINE */
	unsigned flags;                /* WJ_FLAGS: the object's, by value */
	float importance;
};
static struct {
	struct wjob *v;
	size_t n, cap;
	size_t mark; /* the running job's pieces start here */
	bool active;
} wq;

static void wq_push(struct wjob j)
{
	if (wq.n == wq.cap) {
		wq.cap = wq.cap ? 2 * wq.cap : 64;
		wq.v = xrealloc(wq.v, wq.cap * sizeof *wq.v);
	}
	wq.v[wq.n++] = j;
}

/* has the running job left something for later? */
static bool wq_deferring(void) { return wq.active && wq.n > wq.mark; }

/* ind(o, d) and s, now or after what was left for later */
static void wline(FILE *o, int d, const char *s)
{
	if (wq_deferring()) {
		struct wjob j = { WJ_LINE, d, NULL, s, 0, 0 };
		wq_push(j);
		return;
	}
	ind(o, d);
	fputs(s, o);
}

static void wflags_now(FILE *o, int d, unsigned flags, float importance)
{
	ind(o, d);
	if (flags & OBJ_INVERSE) fputs(" inverse", o);
	/* hollow as written on the object (a CSG's reaches the members that
	 * do not say it themselves when the file is read again) */
	if (flags & OBJ_HOLLOW_SET)
		fputs(flags & OBJ_HOLLOW ? " hollow" : " hollow off", o);
	if (flags & OBJ_NO_SHADOW) fputs(" no_shadow", o);
	if (flags & OBJ_NO_IMAGE) fputs(" no_image", o);
	if (flags & OBJ_NO_REFLECTION) fputs(" no_reflection", o);
	if (flags & OBJ_DOUBLE_ILLUMINATE) fputs(" double_illuminate", o);
	if (flags & OBJ_NO_RADIOSITY) fputs(" no_radiosity", o);
	if (importance > 0) fprintf(o, " radiosity { importance " G " }", (double)importance);
	fputs("\n", o);
}

static void wflags(FILE *o, int d, unsigned flags, float importance)
{
	if (wq_deferring()) {
		struct wjob j = { WJ_FLAGS, d, NULL, NULL, flags, importance };
		wq_push(j);
		return;
	}
	wflags_now(o, d, flags, importance);
}

static void wmods_now(FILE *o, int d, const struct scene_object *ob);

static void wmods(FILE *o, int d, const struct scene_object *ob)
{
	if (wq_deferring()) {
		struct wjob j = { WJ_MODS, d, ob, NULL, 0, 0 };
		wq_push(j);
		return;
	}
	wmods_now(o, d, ob);
}

static void wobject_now(FILE *o, int d, const struct scene_object *ob);

/* the whole object: inside a job, left for later; else the job loop */
void wobject(FILE *o, int d, const struct scene_object *ob)
{
	struct wjob j = { WJ_OBJECT, d, ob, NULL, 0, 0 };
	if (wq.active) {
		wq_push(j);
		return;
	}
	wq.active = true;
	wq.n = 0;
	wq_push(j);
	while (wq.n) {
		j = wq.v[--wq.n];
		wq.mark = wq.n;
		if (j.kind == WJ_OBJECT) {
			wobject_now(o, j.d, j.ob);
		} else if (j.kind == WJ_MODS) {
			wmods_now(o, j.d, j.ob);
		} else if (j.kind == WJ_LINE) {
			ind(o, j.d);
			fputs(j.line, o);
		} else {
			wflags_now(o, j.d, j.flags, j.importance);
		}
		/* the pieces it left, first to last on top */
		for (size_t a = wq.mark, b = wq.n; a + 1 < b; a++, b--) {
			struct wjob t = wq.v[a];
			wq.v[a] = wq.v[b - 1];
			wq.v[b - 1] = t;
		}
	}
	wq.active = false;
	free(wq.v);
	wq.v = NULL;
	wq.cap = 0;
}

static void wmods_now(FILE *o, int d, const struct scene_object *ob)
{
	if (ob->trans && !xform_is_identity(ob->trans)) {
		ind(o, d);
		wmatrix(o, ob->trans);
		fputs("\n", o);
	}
	if (ob->flags & OBJ_NO_SURFACE) {
		/* a clipping object shows no surface: POV-Ray refuses a texture
		 * there (3.7 stops with no message) */
		if (ob->flags & OBJ_INVERSE)
			fputs(" inverse\n", o);
		return;
	}
	if (ob->kind != SHAPE_MESH || !ob->u.mesh->ntextures) {
		if (ob->texture && ob->kind < SHAPE_UNION)
			wtexture(o, d, "texture", ob->texture, NULL);
	} else if (ob->texture) {
		wtexture(o, d, "texture", ob->texture, NULL);
	}
	if (ob->interior_texture && ob->kind < SHAPE_UNION)
		wtexture(o, d, "interior_texture", ob->interior_texture, NULL);
	if (ob->interior) {
		const struct interior *in = ob->interior;
		ind(o, d);
		fprintf(o, "interior { ior " G " fade_distance " G " fade_power " G " fade_colour ", in->ior,
			in->fade_distance, in->fade_power);
		wrgb(o, in->fade_colour);
		/* without an ior of its own the dispersion is dropped (lower_obj.c) */
		fprintf(o, " caustics " G " dispersion " G, in->caustics, in->ior_given ? in->dispersion : 1.0);
		if (in->dispersion_samples != 7)
			fprintf(o, " dispersion_samples %d", in->dispersion_samples);
		fputs(" }\n", o);
		if (in->media) /* its densities carry the world's transforms: no source form yet */
			fputs("#error \"strahl export: media cannot be exported\"\n", o);
	}
	if (ob->nbound) {
		size_t b;
		ind(o, d);
		fputs("bounded_by {\n", o);
		for (b = 0; b < ob->nbound; b++)
			wobject(o, d + 1, ob->bound[b]);
		wline(o, d, "}\n");
	}
	wflags(o, d, ob->flags, ob->rad_importance);
}

static void wmesh(FILE *o, int d, const struct scene_object *ob)
{
	const struct mesh_data *m = ob->u.mesh;
	size_t i;
	ind(o, d);
	fprintf(o, "mesh2 {\n");
	ind(o, d + 1);
	fprintf(o, "vertex_vectors { %zu", m->nvertices);
	for (i = 0; i < m->nvertices; i++) {
		fputs(", ", o);
		wv(o, m->vertices[i]);
	}
	fputs(" }\n", o);
	if (m->nnormals) {
		ind(o, d + 1);
		fprintf(o, "normal_vectors { %zu", m->nnormals);
		for (i = 0; i < m->nnormals; i++) {
			fputs(", ", o);
			wv(o, m->normals[i]);
		}
		fputs(" }\n", o);
	}
	if (m->ntextures) {
		ind(o, d + 1);
		fprintf(o, "texture_list { %zu\n", m->ntextures);
		for (i = 0; i < m->ntextures; i++) {
			const struct texture *t = m->textures[i];
			size_t k;
			ind(o, d + 2);
			if (t->pattern) {
				fputs("texture { ", o);
				wtex_patterned(o, t, ob->trans);
				fputs(" }", o);
			}
			for (k = t->nlayers; k-- > 0;) {
				fputs("texture { ", o);
				if (t->layers[k].pigment)
					wpigment(o, t->layers[k].pigment, ob->trans);
				fputs(" ", o);
				if (t->layers[k].normal) {
					wnormal(o, t->layers[k].normal, ob->trans);
					fputs(" ", o);
				}
				if (t->layers[k].finish)
					wfinish(o, t->layers[k].finish);
				fputs(" }", o);
				break; /* texture_list entries are single textures */
			}
			fputs("\n", o);
		}
		ind(o, d + 1);
		fputs("}\n", o);
	}
	ind(o, d + 1);
	fprintf(o, "face_indices { %zu", m->ntriangles);
	for (i = 0; i < m->ntriangles; i++) {
		fprintf(o, ", <%d, %d, %d>", (int)m->tris[i].v[0], (int)m->tris[i].v[1], (int)m->tris[i].v[2]);
		if (m->ntextures && m->tris[i].tex >= 0)
			fprintf(o, ", %d", (int)m->tris[i].tex); /* none: the mesh's own texture */
	}
	fputs(" }\n", o);
	if (m->nnormals) {
		ind(o, d + 1);
		fprintf(o, "normal_indices { %zu", m->ntriangles);
		for (i = 0; i < m->ntriangles; i++)
			fprintf(o, ", <%d, %d, %d>", (int)m->tris[i].n[0], (int)m->tris[i].n[1], (int)m->tris[i].n[2]);
		fputs(" }\n", o);
	}
	if (m->has_inside_vector) {
		ind(o, d + 1);
		fputs("inside_vector ", o);
		wv(o, m->inside_vector);
		fputs("\n", o);
	}
	wmods(o, d + 1, ob);
	wline(o, d, "}\n");
}

/* a blob's head and its components, each on a line of its own */
static void wblob(FILE *o, int d, const struct scene_blob *bl)
{
	fprintf(o, "blob { threshold " G "\n", bl->threshold);
	for (size_t i = 0; i < bl->n; i++) {
		const struct blob_comp *c = &bl->c[i];
		ind(o, d + 1);
		fputs(c->cylinder ? "cylinder { " : "sphere { ", o);
		wv(o, c->a);
		if (c->cylinder) {
			fputs(", ", o);
			wv(o, c->b);
		}
		fprintf(o, ", " G ", strength " G, c->radius, c->strength);
		if (c->xf) {
			fputs(" ", o);
			wmatrix(o, c->xf);
		}
		fputs(" }\n", o);
	}
}

/* the parser adds POV-Ray's rotate <0.001, 0.001, 0.001> again: undo it
 * before the complete matrix */
static void wtext(FILE *o, const struct scene_text *tx)
{
	fputs("text { ttf ", o);
	wqstr(o, tx ? tx->font : "", tx ? strlen(tx->font) : 0);
	fputs(" ", o);
	wqstr(o, tx ? tx->string : "", tx ? tx->len : 0);
	fprintf(o, " " G ", ", tx ? tx->thickness : 0.0);
	wv(o, tx ? tx->offset : v3(0, 0, 0));
	fputs(" rotate <0, 0, -0.001> rotate <0, -0.001, 0> rotate <-0.001, 0, 0>\n", o);
}

/* julia_fractal: POV-Ray drops an inverse written in the block (and one a
 * later transform follows), so the inversion strahl keeps for the leaf is
 * written on an object { } around it, the only place POV-Ray keeps it */
static void wjulia(FILE *o, int d, const struct scene_object *ob)
{
	static const char *const fn[] = { "sqr", "cube", "reciprocal", "exp", "ln", "sin", "asin", "cos", "acos",
		"tan", "atan", "sinh", "asinh", "cosh", "acosh", "tanh", "atanh", "pwr" };
	const struct julia_params *p = ob->u.julia.p;
	struct scene_object t;
	bool inv = ((ob->flags & OBJ_INVERSE) != 0) ^ ((ob->u.julia.inv ^ ob->u.julia.all) & 1);
	memcpy(&t, ob, offsetof(struct scene_object, u) + sizeof ob->u.julia);
	t.flags = (ob->flags & ~(unsigned)OBJ_INVERSE) | (inv ? OBJ_INVERSE : 0);
	ind(o, d);
	fprintf(o, "%sjulia_fractal { <" G ", " G ", " G ", " G "> %s %s", inv ? "object { " : "", p->c[0], p->c[1],
		p->c[2], p->c[3], p->algebra == JULIA_QUATERNION ? "quaternion" : "hypercomplex", fn[p->func]);
	if (p->func == JF_PWR)
		fprintf(o, "(" G ", " G ")", p->pwr[0], p->pwr[1]);
	fprintf(o, " max_iteration %d precision " G " slice <" G ", " G ", " G ", " G ">, " G "%s\n", p->iter,
		1.0 / p->step, p->slice[0], p->slice[1], p->slice[2], p->slice[3], p->slice_d, inv ? " }" : "");
	wmods(o, d + 1, &t);
	wline(o, d, "}\n");
}


/* an isosurface's or a parametric's contained_by */
static void wcontained(FILE *o, bool sphere, vec3 c, double r, vec3 lo, vec3 hi)
{
	if (sphere)
		fprintf(o, " contained_by { sphere { <" G ", " G ", " G ">, " G " } }", c.x, c.y, c.z, r);
	else
		fprintf(o, " contained_by { box { <" G ", " G ", " G ">, <" G ", " G ", " G "> } }", lo.x, lo.y, lo.z,
			hi.x, hi.y, hi.z);
}

/* the shapes of wobject_now's switch with a head of their own: ovus,
 * sphere_sweep, the polynomials, isosurface and parametric (false: another
 * kind) */
static bool wshape_more(FILE *o, const struct scene_object *ob)
{
	size_t i;
	switch (ob->kind) {
	case SHAPE_OVUS:
		fprintf(o, "ovus { " G ", " G "\n", ob->u.ovus.bottom, ob->u.ovus.top);
		break;
	case SHAPE_SWEEP: {
		const struct scene_sweep *w = ob->u.sweep;
		fprintf(o, "sphere_sweep { %s %zu", w->kind == SWEEP_LINEAR ? "linear_spline"
			: w->kind == SWEEP_CUBIC ? "cubic_spline" : "b_spline", w->n);
		for (i = 0; i < w->n; i++) {
			fputs(", ", o);
			wv(o, w->c[i]);
			fprintf(o, ", " G, w->r[i]);
		}
		if (w->tolerance != 0)
			fprintf(o, " tolerance " G, w->tolerance);
		fputs("\n", o);
		break;
	}
	case SHAPE_POLY: {
		int n = (ob->u.poly.order + 1) * (ob->u.poly.order + 2) * (ob->u.poly.order + 3) / 6;
		fprintf(o, "poly { %d, <", ob->u.poly.order);
		for (i = 0; i < (size_t)n; i++)
			fprintf(o, "%s%.17g", i ? ", " : "", ob->u.poly.coef[i]);
		fputs(ob->u.poly.sturm ? "> sturm\n" : ">\n", o);
		break;
	}
	case SHAPE_ISOSURFACE: {
		/* the compiled function has no source form: the exported file says so */
		const struct iso_params *p = ob->u.iso;
		fputs("#error \"strahl export: an isosurface's function cannot be exported\"\n", o);
		fputs("isosurface { function { 0 }", o);
		wcontained(o, p->sphere, p->centre, p->radius, p->lo, p->hi);
		fprintf(o, " threshold " G " accuracy " G " max_gradient " G " max_trace %d%s\n", p->threshold,
			p->accuracy, p->max_gradient, p->max_trace, p->closed ? "" : " open");
		break;
	}
	case SHAPE_PARAMETRIC: {
		/* the compiled functions have no source form: the exported file says so */
		const struct param_params *p = ob->u.param;
		fputs("#error \"strahl export: a parametric's functions cannot be exported\"\n", o);
		fprintf(o, "parametric { function { u } function { v } function { 0 } <" G ", " G ">, <" G ", " G ">",
			p->umin, p->vmin, p->umax, p->vmax);
		wcontained(o, p->sphere, p->centre, p->radius, p->lo, p->hi);
		fprintf(o, " accuracy " G " max_gradient " G "\n", p->accuracy, p->max_gradient);
		break;
	}
	default:
		return false;
	}
	return true;
}

static void wobject_now(FILE *o, int d, const struct scene_object *ob)
{
	static const char *const csg[] = { "union", "merge", "intersection", "difference" };
	size_t i;
	if (ob->kind == SHAPE_MESH) {
		wmesh(o, d, ob);
		return;
	}
	if (ob->kind == SHAPE_JULIA) {
		wjulia(o, d, ob);
		return;
	}
	ind(o, d);
	switch (ob->kind) {
	case SHAPE_SPHERE:
		fputs("sphere { ", o);
		wv(o, ob->u.sphere.centre);
		fprintf(o, ", " G "\n", ob->u.sphere.radius);
		break;
	case SHAPE_BOX:
		fputs("box { ", o);
		wv(o, ob->u.box.lo);
		fputs(", ", o);
		wv(o, ob->u.box.hi);
		fputs("\n", o);
		break;
	case SHAPE_PLANE:
		fputs("plane { ", o);
		wv(o, ob->u.plane.normal);
		fprintf(o, ", " G "\n", ob->u.plane.d);
		break;
	case SHAPE_CYLINDER:
		fputs("cylinder { ", o);
		wv(o, ob->u.cylinder.base);
		fputs(", ", o);
		wv(o, ob->u.cylinder.cap);
		fprintf(o, ", " G "%s\n", ob->u.cylinder.radius, ob->flags & OBJ_OPEN ? " open" : "");
		break;
	case SHAPE_CONE:
		fputs("cone { ", o);
		wv(o, ob->u.cone.base);
		fprintf(o, ", " G ", ", ob->u.cone.base_radius);
		wv(o, ob->u.cone.cap);
		fprintf(o, ", " G "%s\n", ob->u.cone.cap_radius, ob->flags & OBJ_OPEN ? " open" : "");
		break;
	case SHAPE_DISC:
		fputs("disc { ", o);
		wv(o, ob->u.disc.centre);
		fputs(", ", o);
		wv(o, ob->u.disc.normal);
		fprintf(o, ", " G ", " G "\n", ob->u.disc.radius, ob->u.disc.hole);
		break;
	case SHAPE_TORUS:
		fprintf(o, "torus { " G ", " G "\n", ob->u.torus.major, ob->u.torus.minor);
		break;
	case SHAPE_TRIANGLE:
		fputs("triangle { ", o);
		for (i = 0; i < 3; i++) {
			if (i)
				fputs(", ", o);
			wv(o, ob->u.triangle.p[i]);
		}
		fputs("\n", o);
		break;
	case SHAPE_SMOOTH_TRIANGLE:
		fputs("smooth_triangle { ", o);
		for (i = 0; i < 3; i++) {
			if (i)
				fputs(", ", o);
			wv(o, ob->u.triangle.p[i]);
			fputs(", ", o);
			wv(o, ob->u.triangle.n[i]);
		}
		fputs("\n", o);
		break;
	case SHAPE_POLYGON:
		fprintf(o, "polygon { %zu", ob->u.polygon.npoints);
		for (i = 0; i < ob->u.polygon.npoints; i++) {
			fputs(", ", o);
			wv(o, ob->u.polygon.points[i]);
		}
		fputs("\n", o);
		break;
	case SHAPE_SUPERELLIPSOID:
		fprintf(o, "superellipsoid { <" G ", " G ">\n", ob->u.superell.e, ob->u.superell.n);
		break;
	case SHAPE_BLOB:
		wblob(o, d, ob->u.blob);
		break;
	case SHAPE_TEXT:
		wtext(o, ob->u.text);
		break;
	case SHAPE_HFIELD:
		/* the heights have no source form but the image: the file says so */
		fputs("#error \"strahl export: a height_field cannot be exported\"\n", o);
		fputs("box { <0, 0, 0>, <1, 1, 1>\n", o);
		break;
	case SHAPE_PRISM: case SHAPE_LATHE: case SHAPE_SOR:
		wspline(o, ob);
		break;
	case SHAPE_BICUBIC:
		fprintf(o, "bicubic_patch { type %d flatness " G " u_steps %d v_steps %d\n", ob->u.patch->type,
			ob->u.patch->flatness, ob->u.patch->u_steps, ob->u.patch->v_steps);
		for (i = 0; i < 16; i++) {
			fputs(i % 4 ? ", " : (i ? ",\n" : ""), o);
			wv(o, ob->u.patch->p[i / 4][i % 4]);
		}
		fputs("\n", o);
		break;
	default:
		if (wshape_more(o, ob))
			break;
		if (ob->kind == SHAPE_INTERSECTION && ob->u.csg.n >= 2 &&
		    (ob->u.csg.children[1]->flags & OBJ_NO_SURFACE)) {
			/* A clipped_by { B ... }, as it was written */
			fputs("object {\n", o);
			wobject(o, d + 1, ob->u.csg.children[0]);
			wline(o, d + 1, "clipped_by {\n");
			for (i = 1; i < ob->u.csg.n; i++)
				wobject(o, d + 2, ob->u.csg.children[i]);
			wline(o, d + 1, "}\n");
			break;
		}
		fprintf(o, "%s {\n", csg[ob->kind - SHAPE_UNION]);
		for (i = 0; i < ob->u.csg.n; i++)
			wobject(o, d + 1, ob->u.csg.children[i]);
		break;
	}
	wmods(o, d + 1, ob);
	wline(o, d, "}\n");
}

/* global_settings { radiosity { } }: every setting, as read */
static void wradiosity(FILE *o, const struct rad_settings *r)
{
	if (!r->on)
		return;
	fprintf(o, " radiosity { brightness " G " count %d, %d error_bound " G " gray_threshold " G, r->brightness,
		r->count, r->pool, r->error_bound, r->gray_threshold);
	fprintf(o, " low_error_factor " G " minimum_reuse " G " maximum_reuse " G " nearest_count %d",
		r->low_error_factor, r->minimum_reuse, r->maximum_reuse, r->nearest_count);
	fprintf(o, " recursion_limit %d max_sample " G " adc_bailout " G " normal %s always_sample %s",
		r->recursion_limit, r->max_sample, r->adc_bailout, r->normal ? "on" : "off",
		r->always_sample ? "on" : "off");
	fprintf(o, " pretrace_start " G " pretrace_end " G " }", r->pretrace_start, r->pretrace_end);
}

bool scene_export_sdl(FILE *o, const struct scene *s)
{
	const struct camera *c = &s->camera;
	size_t i;
	fputs("// flat SDL written by strahl export\n", o);
	if (s->version_given)
		fprintf(o, "#version %d.%02d;\n", s->version / 100, s->version % 100);
	fputs("global_settings {", o);
	if (s->gamma_mode == GAMMA_ASSUMED)
		fprintf(o, " assumed_gamma " G, s->assumed_gamma);
	fprintf(o, " max_trace_level %d adc_bailout " G " ambient_light ", s->max_trace_level, s->adc_bailout);
	wrgb(o, s->ambient_light);
	if (s->noise_generator)
		fprintf(o, " noise_generator %d", s->noise_generator);
	if (s->number_of_waves)
		fprintf(o, " number_of_waves %d", s->number_of_waves);
	fputs(" irid_wavelength ", o);
	wrgb(o, (struct colour){ s->irid_wavelength.x, s->irid_wavelength.y, s->irid_wavelength.z, 0, 0 });
	wradiosity(o, &s->radiosity);
	if (s->sss.mm_per_unit != 10)
		fprintf(o, " mm_per_unit " G, s->sss.mm_per_unit);
	if (s->sss.on)
		fprintf(o, " subsurface { samples %d, %d }", s->sss.samples_diffuse, s->sss.samples_single);
	fputs(" }\n", o);
	if (s->radiosity.importance != 1)
		fprintf(o, "#default { radiosity { importance " G " } }\n", s->radiosity.importance);
	if (s->has_background) {
		fputs("background { ", o);
		wc(o, s->background);
		fputs(" }\n", o);
	}
	if (s->sky_sphere) {
		const struct sky_sphere *sk = s->sky_sphere;
		fputs("sky_sphere {", o);
		for (i = 0; i < sk->npigments; i++) {
			fputs("\n\t", o);
			wpigment(o, sk->pigments[i], NULL);
		}
		fputs("\n\temission ", o);
		wrgb(o, sk->emission);
		fputs("\n\t", o);
		wxf(o, sk->trans);
		fputs("\n}\n", o);
	}
	if (s->media)
		fputs("#error \"strahl export: media cannot be exported\"\n", o);
	for (i = 0; i < s->nfogs; i++) {
		const struct fog *f = &s->fogs[i];
		fprintf(o, "fog { fog_type %d distance " G " ", f->type, f->distance);
		wc(o, f->colour);
		fprintf(o, " fog_offset " G " fog_alt " G " turb_depth " G " up ", f->offset, f->alt,
			f->turb_depth);
		wv(o, f->up);
		if (f->has_turb) {
			fputs(" turbulence ", o);
			wv(o, f->turbulence);
			fprintf(o, " octaves %d omega " G " lambda " G, f->octaves, f->omega, f->lambda);
		}
		fputs(" }\n", o);
	}
	if (s->has_camera) {
		fprintf(o, "camera { %s location ", c->kind == CAM_ORTHOGRAPHIC ? "orthographic" : "perspective");
		wv(o, c->location);
		fputs(" direction ", o);
		wv(o, c->direction);
		fputs(" up ", o);
		wv(o, c->up);
		fputs(" right ", o);
		wv(o, c->right);
		fputs(" }\n", o);
	}
	layered_reset();
	for (i = 0; i < s->nobjects; i++)
		layered_collect_obj(s->objects[i]);
	for (i = 0; i < s->nlights; i++)
		if (s->lights[i]->projected_through)
			layered_collect_obj(s->lights[i]->projected_through);
	wlayered_declarations(o);
	/* a light_group's lights are written in it (wobject_lg) */
	for (i = 0; i < s->nlights; i++)
		if (!s->lights[i]->lgroup)
			wlight(o, s->lights[i]);
	for (i = 0; i < s->nobjects; i++)
		wobject_lg(o, s, s->objects[i]);
	layered_reset();
	return !ferror(o);
}
