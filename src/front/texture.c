/* texture.c - textures, finishes and interiors, material. */
#include <string.h>

#include "front/parse_int.h"

static struct texture *tex_new(struct front *F, size_t nlayers, struct src_loc l)
{
	struct texture *t = sa(F, sizeof *t);
	t->loc = l;
	t->nlayers = nlayers;
	t->layers = sa(F, (nlayers ? nlayers : 1) * sizeof *t->layers);
	return t;
}

struct texture *tex_copy(struct front *F, const struct texture *s)
{
	struct texture *t = tex_new(F, s->nlayers, s->loc);
	memcpy(t->layers, s->layers, s->nlayers * sizeof *t->layers);
	return t;
}

struct texture *tex_xform(struct front *F, const struct texture *s, const struct xform *x)
{
	struct texture *t;
	size_t i;
	if (!s)
		return NULL;
	t = tex_copy(F, s);
	for (i = 0; i < t->nlayers; i++) {
		if (t->layers[i].pigment)
			t->layers[i].pigment = pig_xform(F, t->layers[i].pigment, x);
		if (t->layers[i].normal) {
			struct normal *nm = sa(F, sizeof *nm);
			*nm = *t->layers[i].normal;
			nm->pat.trans = xf_then(F, nm->pat.trans, x);
			t->layers[i].normal = nm;
		}
	}
	return t;
}

/* top on top of bottom: layers[0] is the top */
struct texture *tex_stack(struct front *F, const struct texture *top, const struct texture *bottom)
{
	struct texture *t = tex_new(F, top->nlayers + bottom->nlayers, top->loc);
	memcpy(t->layers, top->layers, top->nlayers * sizeof *t->layers);
	memcpy(t->layers + top->nlayers, bottom->layers, bottom->nlayers * sizeof *t->layers);
	return t;
}

struct texture *tex_default(struct front *F, struct src_loc l)
{
	struct texture *t = tex_new(F, 1, l);
	t->layers[0].pigment = F->def.pig;
	t->layers[0].finish = F->def.fin;
	t->layers[0].normal = F->def.nrm_typed ? F->def.nrm : NULL;
	return t;
}

/* A finish equal to the last one made is that one: a loop of objects with
 * the same finish block holds one copy (memcmp is exact here: every
 * finish is a memcpy of another one with fields assigned) */
static struct finish *fin_keep(struct front *F, const struct finish *f)
{
	struct finish *k;
	if (F->def.last_fin && memcmp(F->def.last_fin, f, sizeof *f) == 0)
		return F->def.last_fin;
	k = sa(F, sizeof *k);
	memcpy(k, f, sizeof *k);
	F->def.last_fin = k;
	return k;
}

/* finish { ... } after its '{', on base (the statement grammar reads it) */
struct finish *parse_finish_body(struct front *F, const struct finish *base, const struct unsup **u)
{
	struct finish fb, *saved = F->it.fin;
	const struct unsup **su = F->it.u;
	memcpy(&fb, base, sizeof fb);
	F->it.fin = &fb;
	F->it.u = u;
	scene_parse(F, SC_START_FINISH);
	F->it.fin = saved;
	F->it.u = su;
	return fin_keep(F, &fb);
}

/* interior { ... } after its '{', on base (or the default) */
struct interior *parse_interior_body(struct front *F, const struct interior *base, const struct unsup **u)
{
	struct interior *in = sa(F, sizeof *in), *saved = F->it.in;
	const struct unsup **su = F->it.u;
	*in = base ? *base : interior_default();
	F->it.in = in;
	F->it.u = u;
	scene_parse(F, SC_START_INTERIOR);
	F->it.in = saved;
	F->it.u = su;
	return in;
}

/* ---- texture and material ---- */

void item_texture_pattern(struct front *F, struct tv kw)
{
	if (tkw(kw) == KW_object || tkw(kw) == KW_cubic || is_unsup_pattern(tkw(kw)) || tkw(kw) == KW_checker ||
	    tkw(kw) == KW_gradient || tkw(kw) == KW_material_map) {
		mark_unsup(F, F->it.u, "patterned texture", tloc(kw.t));
		skip_rest(F);
		return;
	}
	if (tkw(kw) == KW_tiles || tkw(kw) == KW_uv_mapping) {
		mark_unsup(F, F->it.u, tkw(kw) == KW_tiles ? "tiles" : "uv_mapping", tloc(kw.t));
		skip_rest(F);
		return;
	}
	fail_expected(F, kw, "a texture item or '}'");
}

void item_texture_id(struct front *F, struct tv id)
{
	F->it.tex = tex_copy(F, id.val->p);
	inherit_unsup(F->it.u, id.val->unsup);
}

void item_texture_part(struct front *F, struct tv id)
{
	struct texture *tx = F->it.tex;
	switch (id.val->k) {
	case V_PIG: tx->layers[0].pigment = id.val->p; break;
	case V_FIN: tx->layers[0].finish = id.val->p; break;
	case V_NRM: tx->layers[0].normal = id.val->p; break;
	default: break;
	}
	inherit_unsup(F->it.u, id.val->unsup);
}

void item_texture_body(struct front *F, struct tv kw)
{
	struct texture *tx = F->it.tex;
	struct src_loc l = tloc(kw.t);
	switch (tkw(kw)) {
	case KW_pigment: tx->layers[0].pigment = parse_pigment_body(F, tx->layers[0].pigment, F->it.u, l); break;
	case KW_finish: tx->layers[0].finish = parse_finish_body(F, tx->layers[0].finish, F->it.u); break;
	case KW_normal: tx->layers[0].normal = parse_normal_body(F, tx->layers[0].normal, F->it.u, l); break;
	default: fail_expected(F, kw, "a texture item or '}'");
	}
}

void item_texture_xform(struct front *F, int xi)
{
	struct xform x = *xs_pop(F, xi);
	F->it.tex = tex_xform(F, F->it.tex, &x);
}

/* texture { ... } after its '{' (the statement grammar reads it) */
struct texture *parse_texture_body(struct front *F, const struct unsup **u, struct src_loc l)
{
	struct texture *saved = F->it.tex, *tx;
	const struct unsup **su = F->it.u;
	F->it.tex = tex_default(F, l);
	F->it.u = u;
	scene_parse(F, SC_START_TEXTURE);
	tx = F->it.tex;
	F->it.tex = saved;
	F->it.u = su;
	return tx;
}

void item_material_id(struct front *F, struct tv id)
{
	*F->it.mat = *(const struct material *)id.val->p;
	inherit_unsup(F->it.u, id.val->unsup);
}

/* material { [Name] texture { } ... interior { } }: the textures layer as
 * an object's do; the last interior wins */
void item_material_body(struct front *F, struct tv kw)
{
	struct material *m = F->it.mat;
	switch (tkw(kw)) {
	case KW_texture: {
		struct texture *tx = parse_texture_body(F, F->it.u, tloc(kw.t));
		m->tex = m->tex ? tex_stack(F, tx, m->tex) : tx;
		break;
	}
	case KW_interior:
		m->in = parse_interior_body(F, m->in ? m->in : F->it.mat_base, F->it.u);
		break;
	case KW_interior_texture:
		mark_unsup(F, F->it.u, "interior_texture", tloc(kw.t));
		skip_rest(F);
		break;
	default:
		fail_expected(F, kw, "'texture', 'interior' or '}' in 'material'");
	}
}

void parse_material_body(struct front *F, struct material *m, const struct interior *base,
				const struct unsup **u)
{
	struct material *saved = F->it.mat;
	const struct interior *sb = F->it.mat_base;
	const struct unsup **su = F->it.u;
	m->tex = NULL;
	m->in = NULL;
	F->it.mat = m;
	F->it.mat_base = base;
	F->it.u = u;
	scene_parse(F, SC_START_MATERIAL);
	F->it.mat = saved;
	F->it.mat_base = sb;
	F->it.u = su;
}

/* ---- finish and interior ---- */

void item_finish_id(struct front *F, struct tv id)
{
	memcpy(F->it.fin, id.val->p, sizeof *F->it.fin);
	inherit_unsup(F->it.u, id.val->unsup);
}

void item_finish_colour(struct front *F, struct tv kw)
{
	switch (tkw(kw)) {
	case KW_ambient: F->it.fin->ambient = F->it.col; break;
	case KW_emission: F->it.fin->emission = F->it.col; break;
	default: fail_expected(F, kw, "a finish item or '}'");
	}
}

void item_finish_diffuse(struct front *F, double d)
{
	F->it.fin->diffuse = d;
}

void item_finish_diffuse_back(struct front *F, double d)
{
	F->it.fin->diffuse_back = d;
}

void item_finish_float(struct front *F, struct tv kw, double v)
{
	struct finish *f = F->it.fin;
	switch (tkw(kw)) {
	case KW_phong: f->phong = v; break;
	case KW_specular: f->specular = v; break;
	case KW_brilliance: f->brilliance = v; break;
	case KW_phong_size: f->phong_size = v; break;
	case KW_crand: f->crand = v; break;
	case KW_roughness:
		if (v == 0)
			warn_at(F, tloc(kw.t), "zero roughness ignored");
		else
			f->roughness_inv = 1.0 / v;
		break;
	case KW_reflection_exponent:
		if (v == 0)
			fail_at(F, tloc(kw.t), "reflection_exponent must not be 0");
		f->reflect_exponent_inv = 1.0 / v;
		break;
	case KW_ior:
		/* POV-Ray 3.x moves it to the object's interior (lower_obj.c) */
		warn_at(F, tloc(kw.t), "'ior' in a finish is old syntax: it becomes the object's "
			"interior ior (write 'interior { ior %g }')", v);
		f->legacy_ior = v;
		break;
	case KW_refraction: f->legacy_refraction = v; break;
	case KW_caustics:
		if (v != 0)
			warn_at(F, tloc(kw.t), "'caustics' is not modelled by strahl; ignored");
		break;
	default: fail_expected(F, kw, "a finish item or '}'");
	}
}

void item_reflection(struct front *F)
{
	F->it.fin->reflect_min = F->it.fin->reflect_max = F->it.col;
}

void item_reflection_max(struct front *F)
{
	F->it.fin->reflect_max = F->it.col;
}

void item_reflection_falloff(struct front *F, struct tv kw, double v)
{
	if (tkw(kw) != KW_falloff)
		fail_expected(F, kw, "a reflection item or '}'");
	F->it.fin->reflect_falloff = v;
}

void item_reflection_exponent(struct front *F, struct tv kw, double e)
{
	if (e == 0)
		fail_at(F, tloc(kw.t), "reflection exponent must not be 0");
	F->it.fin->reflect_exponent_inv = 1.0 / e;
}

void item_finish_unsupported(struct front *F, struct tv kw)
{
	if (tkw(kw) != KW_subsurface)
		fail_expected(F, kw, "a finish item or '}'");
	mark_unsup(F, F->it.u, "subsurface", tloc(kw.t));
	skip_braces(F);
}

void item_interior_id(struct front *F, struct tv id)
{
	*F->it.in = *(const struct interior *)id.val->p;
}

void item_interior_float(struct front *F, struct tv kw, double v)
{
	struct interior *in = F->it.in;
	switch (tkw(kw)) {
	case KW_ior: in->ior = v; break;
	case KW_dispersion:
		in->dispersion = v;
		if (v != 1)
			warn_at(F, tloc(kw.t), "'dispersion' is not modelled by strahl; ignored");
		break;
	case KW_caustics:
		in->caustics = v;
		if (v != 0)
			warn_at(F, tloc(kw.t), "'caustics' is not modelled by strahl; ignored");
		break;
	case KW_fade_distance: in->fade_distance = v; break;
	case KW_fade_power: in->fade_power = v; break;
	case KW_dispersion_samples: case KW_refraction: break;
	default: fail_expected(F, kw, "an interior item or '}'");
	}
}

void item_interior_colour(struct front *F, struct tv kw)
{
	if (tkw(kw) != KW_fade_color && tkw(kw) != KW_fade_colour)
		fail_expected(F, kw, "an interior item or '}'");
	F->it.in->fade_colour = F->it.col;
}

void item_interior_media(struct front *F, struct tv kw)
{
	if (tkw(kw) != KW_media)
		fail_expected(F, kw, "an interior item or '}'");
	mark_unsup(F, F->it.u, "media", tloc(kw.t));
	skip_braces(F);
}
