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
	t->layers[0].pigment = F->def_pig;
	t->layers[0].finish = F->def_fin;
	t->layers[0].normal = F->def_nrm_typed ? F->def_nrm : NULL;
	return t;
}

/* A finish equal to the last one made is that one: a loop of objects with
 * the same finish block holds one copy (memcmp is exact here: every
 * finish is a memcpy of another one with fields assigned) */
static struct finish *fin_keep(struct front *F, const struct finish *f)
{
	struct finish *k;
	if (F->last_fin && memcmp(F->last_fin, f, sizeof *f) == 0)
		return F->last_fin;
	k = sa(F, sizeof *k);
	memcpy(k, f, sizeof *k);
	F->last_fin = k;
	return k;
}

/* finish { ... } after its '{', on base (the statement grammar reads it) */
struct finish *parse_finish_body(struct front *F, const struct finish *base, const struct unsup **u)
{
	struct finish fb, *saved = F->it_fin;
	const struct unsup **su = F->it_u;
	memcpy(&fb, base, sizeof fb);
	F->it_fin = &fb;
	F->it_u = u;
	scene_parse(F, SC_START_FINISH);
	F->it_fin = saved;
	F->it_u = su;
	return fin_keep(F, &fb);
}

/* interior { ... } after its '{', on base (or the default) */
struct interior *parse_interior_body(struct front *F, const struct interior *base, const struct unsup **u)
{
	struct interior *in = sa(F, sizeof *in), *saved = F->it_in;
	const struct unsup **su = F->it_u;
	*in = base ? *base : interior_default();
	F->it_in = in;
	F->it_u = u;
	scene_parse(F, SC_START_INTERIOR);
	F->it_in = saved;
	F->it_u = su;
	return in;
}

/* ---- texture and material ---- */

void item_texture_pattern(struct front *F, struct tv kw)
{
	if (tkw(kw) == KW_object || tkw(kw) == KW_cubic || is_unsup_pattern(tkw(kw)) || tkw(kw) == KW_checker ||
	    tkw(kw) == KW_gradient || tkw(kw) == KW_material_map) {
		mark_unsup(F, F->it_u, "patterned texture", tloc(kw.t));
		skip_rest(F);
		return;
	}
	fail_expected(F, kw, "a texture item or '}'");
}

void item_texture_id(struct front *F, struct tv id)
{
	F->it_tex = tex_copy(F, id.val->p);
	inherit_unsup(F->it_u, id.val->unsup);
}

void item_texture_part(struct front *F, struct tv id)
{
	struct texture *tx = F->it_tex;
	switch (id.val->k) {
	case V_PIG: tx->layers[0].pigment = id.val->p; break;
	case V_FIN: tx->layers[0].finish = id.val->p; break;
	case V_NRM: tx->layers[0].normal = id.val->p; break;
	default: break;
	}
	inherit_unsup(F->it_u, id.val->unsup);
}

void item_texture_body(struct front *F, struct tv kw)
{
	struct texture *tx = F->it_tex;
	struct src_loc l = tloc(kw.t);
	switch (tkw(kw)) {
	case KW_pigment: tx->layers[0].pigment = parse_pigment_body(F, tx->layers[0].pigment, F->it_u, l); break;
	case KW_finish: tx->layers[0].finish = parse_finish_body(F, tx->layers[0].finish, F->it_u); break;
	case KW_normal: tx->layers[0].normal = parse_normal_body(F, tx->layers[0].normal, F->it_u, l); break;
	default: fail_expected(F, kw, "a texture item or '}'");
	}
}

void item_texture_xform(struct front *F, int xi)
{
	struct xform x = *xs_pop(F, xi);
	F->it_tex = tex_xform(F, F->it_tex, &x);
}

/* texture { ... } after its '{' (the statement grammar reads it) */
struct texture *parse_texture_body(struct front *F, const struct unsup **u, struct src_loc l)
{
	struct texture *saved = F->it_tex, *tx;
	const struct unsup **su = F->it_u;
	F->it_tex = tex_default(F, l);
	F->it_u = u;
	scene_parse(F, SC_START_TEXTURE);
	tx = F->it_tex;
	F->it_tex = saved;
	F->it_u = su;
	return tx;
}

void item_material_id(struct front *F, struct tv id)
{
	*F->it_mat = *(const struct material *)id.val->p;
	inherit_unsup(F->it_u, id.val->unsup);
}

/* material { [Name] texture { } ... interior { } }: the textures layer as
 * an object's do; the last interior wins */
void item_material_body(struct front *F, struct tv kw)
{
	struct material *m = F->it_mat;
	switch (tkw(kw)) {
	case KW_texture: {
		struct texture *tx = parse_texture_body(F, F->it_u, tloc(kw.t));
		m->tex = m->tex ? tex_stack(F, tx, m->tex) : tx;
		break;
	}
	case KW_interior:
		m->in = parse_interior_body(F, m->in ? m->in : F->it_mat_base, F->it_u);
		break;
	case KW_interior_texture:
		mark_unsup(F, F->it_u, "interior_texture", tloc(kw.t));
		skip_rest(F);
		break;
	default:
		fail_expected(F, kw, "'texture', 'interior' or '}' in 'material'");
	}
}

void parse_material_body(struct front *F, struct material *m, const struct interior *base,
				const struct unsup **u)
{
	struct material *saved = F->it_mat;
	const struct interior *sb = F->it_mat_base;
	const struct unsup **su = F->it_u;
	m->tex = NULL;
	m->in = NULL;
	F->it_mat = m;
	F->it_mat_base = base;
	F->it_u = u;
	scene_parse(F, SC_START_MATERIAL);
	F->it_mat = saved;
	F->it_mat_base = sb;
	F->it_u = su;
}

/* ---- finish and interior ---- */

void item_finish_id(struct front *F, struct tv id)
{
	memcpy(F->it_fin, id.val->p, sizeof *F->it_fin);
	inherit_unsup(F->it_u, id.val->unsup);
}

void item_finish_colour(struct front *F, struct tv kw)
{
	switch (tkw(kw)) {
	case KW_ambient: F->it_fin->ambient = F->it_col; break;
	case KW_emission: F->it_fin->emission = F->it_col; break;
	default: fail_expected(F, kw, "a finish item or '}'");
	}
}

void item_finish_diffuse(struct front *F, double d)
{
	F->it_fin->diffuse = d;
}

void item_finish_diffuse_back(struct front *F, double d)
{
	F->it_fin->diffuse_back = d;
}

void item_finish_float(struct front *F, struct tv kw, double v)
{
	struct finish *f = F->it_fin;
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
	case KW_ior: f->legacy_ior = v; break;
	case KW_refraction: f->legacy_refraction = v; break;
	case KW_caustics: break;
	default: fail_expected(F, kw, "a finish item or '}'");
	}
}

void item_reflection(struct front *F)
{
	F->it_fin->reflect_min = F->it_fin->reflect_max = F->it_col;
}

void item_reflection_max(struct front *F)
{
	F->it_fin->reflect_max = F->it_col;
}

void item_reflection_falloff(struct front *F, struct tv kw, double v)
{
	if (tkw(kw) != KW_falloff)
		fail_expected(F, kw, "a reflection item or '}'");
	F->it_fin->reflect_falloff = v;
}

void item_reflection_exponent(struct front *F, struct tv kw, double e)
{
	if (e == 0)
		fail_at(F, tloc(kw.t), "reflection exponent must not be 0");
	F->it_fin->reflect_exponent_inv = 1.0 / e;
}

void item_finish_unsupported(struct front *F, struct tv kw)
{
	if (tkw(kw) != KW_subsurface)
		fail_expected(F, kw, "a finish item or '}'");
	mark_unsup(F, F->it_u, "subsurface", tloc(kw.t));
	skip_braces(F);
}

void item_interior_id(struct front *F, struct tv id)
{
	*F->it_in = *(const struct interior *)id.val->p;
}

void item_interior_float(struct front *F, struct tv kw, double v)
{
	struct interior *in = F->it_in;
	switch (tkw(kw)) {
	case KW_ior: in->ior = v; break;
	case KW_dispersion: in->dispersion = v; break;
	case KW_caustics: in->caustics = v; break;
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
	F->it_in->fade_colour = F->it_col;
}

void item_interior_media(struct front *F, struct tv kw)
{
	if (tkw(kw) != KW_media)
		fail_expected(F, kw, "an interior item or '}'");
	mark_unsup(F, F->it_u, "media", tloc(kw.t));
	skip_braces(F);
}
