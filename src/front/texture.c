/* texture.c - textures, finishes and interiors, material. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "front/feature_list.h"
#include "front/image.h"
#include "front/parse_int.h"

static struct texture *tex_new(struct front *F, size_t nlayers, struct src_loc l)
{
	struct texture *t = sa(F, sizeof *t);
	t->loc = l;
	t->nlayers = nlayers;
	t->layers = sa(F, (nlayers ? nlayers : 1) * sizeof *t->layers);
	memset(t->layers, 0, (nlayers ? nlayers : 1) * sizeof *t->layers);
	t->pattern = NULL;
	t->nmap = 0;
	t->map = NULL;
	return t;
}

struct texture *tex_copy(struct front *F, const struct texture *s)
{
	struct texture *t = tex_new(F, s->nlayers, s->loc);
	memcpy(t->layers, s->layers, s->nlayers * sizeof *t->layers);
	t->pattern = s->pattern;
	t->nmap = s->nmap;
	t->map = s->map;
	return t;
}

/* a patterned texture: its pattern moves, and so does every entry (POV-Ray
 * evaluates the entries in the pattern's space) */
static struct texture *tex_xform_patterned(struct front *F, const struct texture *s, const struct xform *x)
{
	struct texture *t = tex_copy(F, s);
	struct texture_map_entry *m = sa(F, s->nmap * sizeof *m);
	t->pattern = pig_xform(F, s->pattern, x);
	for (size_t i = 0; i < s->nmap; i++) {
		m[i].value = s->map[i].value;
		m[i].tex = tex_xform(F, s->map[i].tex, x);
	}
	t->map = m;
	return t;
}

struct texture *tex_xform(struct front *F, const struct texture *s, const struct xform *x)
{
	struct texture *t;
	size_t i;
	if (!s)
		return NULL;
	if (s->pattern && s->pattern->kind == PAT_UV)
		return tex_copy(F, s); /* uv space does not move (POV-Ray moves only the unused pattern) */
	if (s->pattern)
		return tex_xform_patterned(F, s, x);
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
	if (bottom->pattern)
		fail_at(F, top->loc, "cannot layer over a patterned texture");
	if (top->pattern)
		fail_at(F, top->loc, "cannot layer a patterned texture over another texture");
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
	struct bm_mark mk;
	bool memo = bm_begin(F, &mk);
	if (memo) {
		const struct finish *m = bm_take(F, BM_FINISH, &mk, base, sizeof *base);
		if (m)
			return fin_keep(F, m);
		memo = !*u;
	}
	memcpy(&fb, base, sizeof fb);
	F->it.fin = &fb;
	F->it.u = u;
	scene_parse(F, SC_START_FINISH);
	F->it.fin = saved;
	F->it.u = su;
	if (memo && !*u)
		bm_keep(F, BM_FINISH, &mk, base, &fb, sizeof fb);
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

/* ---- patterned textures ---------------------------------------------------- */

static struct texture *parse_patterned(struct front *F, struct tv kw, int close);
static struct texture *parse_tex_upto(struct front *F, struct src_loc l, int close);
static void item_texture_pattern_upto(struct front *F, struct tv kw, int close);

/* every pattern keyword of the features table, modelled or not (the
 * statement grammar's PATTERN_KW, stmt.c) */
bool is_pattern_kw(int k)
{
	switch (k) {
#define FEATURE_(kw, kind, modelled) case KW_##kw: return FK_##kind == FK_PATTERN;
	FEATURES(FEATURE_)
#undef FEATURE_
	default:
		return false;
	}
}

/* the keywords that may start a patterned texture (the statement grammar
 * hands them to item_texture_pattern) */
bool is_texture_pattern_kw(int k)
{
	return k == KW_tiles || k == KW_material_map || k == KW_uv_mapping || k == KW_object || k == KW_cubic ||
	       is_pattern_kw(k) || is_unsup_pattern(k);
}

/* A texture body up to and including close (']' ends a texture_map entry):
 * what the statement grammar's texture rule reads, by hand */
static struct texture *tex_upto(struct front *F, struct src_loc l, int close)
{
	struct texture *saved = F->it.tex, *tx;
	bool first = true;
	F->it.tex = tex_default(F, l);
	for (;; first = false) {
		struct tv t = next(F);
		struct xform x;
		int k = tkw(t);
		if (tpunct(t, close))
			break;
		if (first && t.val && t.val->k == V_TEX) {
			item_texture_id(F, t);
		} else if (t.val && (t.val->k == V_PIG || t.val->k == V_FIN || t.val->k == V_NRM ||
				     t.val->k == V_UNSUP)) {
			item_texture_part(F, t);
		} else if ((k == KW_pigment || k == KW_finish || k == KW_normal) && accept_punct(F, '{')) {
			item_texture_body(F, t);
		} else if (parse_transform_item(F, t, &x)) {
			F->it.tex = tex_xform(F, F->it.tex, &x);
		} else if (first && is_texture_pattern_kw(k)) {
			item_texture_pattern_upto(F, t, close);
			break;
		} else {
			fail_expected(F, t, close == ']' ? "a texture item or ']'" : "a texture item or '}'");
		}
	}
	tx = F->it.tex;
	F->it.tex = saved;
	return tx;
}

/* texture_map { [v TEXTURE_BODY] ... } after its '{'; average may leave
 * out the value (a weight, 1) */
static void parse_texture_map(struct front *F, struct texture *t, bool average, struct src_loc l)
{
	struct texture_map_entry e[256];
	size_t n = 0;
	for (;;) {
		struct tv tk = next(F);
		if (tpunct(tk, '}'))
			break;
		if (!tpunct(tk, '['))
			fail_expected(F, tk, "'[' or '}' in 'texture_map'");
		if (n == 256)
			fail_at(F, l, "more than 256 entries in texture_map");
		e[n].value = average && !is_num_start(peek(F)) ? 1 : parse_float(F);
		optional_comma(F);
		e[n].tex = parse_tex_upto(F, tloc(tk.t), ']');
		n++;
	}
	if (n == 0)
		fail_at(F, l, "a texture_map needs at least one entry");
	t->map = sa(F, n * sizeof *t->map);
	memcpy(t->map, e, n * sizeof *e);
	t->nmap = n;
}

static void tex_map_new(struct front *F, struct texture *t, size_t n)
{
	t->nmap = n;
	t->map = sa(F, n * sizeof *t->map);
	for (size_t i = 0; i < n; i++) {
		t->map[i].value = (double)i;
		t->map[i].tex = NULL;
	}
}

/* checker texture {..} texture {..}, hexagon with three: the textures
 * left out are the default texture */
static void parse_texture_list(struct front *F, struct texture *t, size_t nl, struct src_loc l)
{
	size_t i;
	tex_map_new(F, t, nl);
	for (i = 0; i < nl; i++) {
		struct tv c = peek(F);
		if (tkw(c) != KW_texture)
			break;
		next(F);
		expect(F, '{', "after 'texture'");
		t->map[i].tex = parse_texture_body(F, F->it.u, tloc(c.t));
		optional_comma(F);
	}
	for (; i < nl; i++)
		t->map[i].tex = tex_default(F, l);
}

/* tiles { texture {..}.. tile2 texture {..}.. } after 'tiles': a checker
 * whose first tile is value 1 and tile2 value 0 (POV-Ray's old tiles);
 * several textures in a tile layer as an object's do */
static void parse_tiles(struct front *F, struct texture *t, struct src_loc l)
{
	struct texture *tile[2] = { NULL, NULL };
	expect(F, '{', "after 'tiles'");
	for (int k = 0; k < 2; k++) {
		for (;;) {
			struct tv c = peek(F);
			if (tkw(c) != KW_texture)
				break;
			next(F);
			expect(F, '{', "after 'texture'");
			struct texture *tx = parse_texture_body(F, F->it.u, tloc(c.t));
			tile[k] = tile[k] ? tex_stack(F, tx, tile[k]) : tx;
		}
		if (k == 0) {
			struct tv c = next(F);
			if (tkw(c) != KW_tile2)
				fail_expected(F, c, "'texture' or 'tile2' in 'tiles'");
		}
	}
	expect(F, '}', "to close 'tiles'");
	if (!tile[0])
		fail_at(F, l, "first texture missing from tiles");
	tex_map_new(F, t, 2);
	t->map[0].tex = tile[1] ? tile[1] : tex_default(F, l);
	t->map[1].tex = tile[0];
}

/* the pattern of a patterned texture after its keyword kw: its kind; false
 * when kw is no pattern strahl models */
static bool tex_pattern_kind(struct front *F, struct texture *t, struct tv kw)
{
	struct pigment *p = t->pattern;
	int k = tkw(kw);
	if (k == KW_checker || k == KW_hexagon) {
		p->kind = k == KW_checker ? PAT_CHECKER : PAT_HEXAGON;
		p->frequency = 0;
		parse_texture_list(F, t, k == KW_checker ? 2 : 3, tloc(kw.t));
	} else if (k == KW_tiles) {
		p->kind = PAT_CHECKER;
		p->frequency = 0;
		parse_tiles(F, t, tloc(kw.t));
	} else if (k == KW_gradient) {
		p->kind = PAT_GRADIENT;
		p->vector = parse_gradient(F, kw);
	} else if (k == KW_average) {
		p->kind = PAT_AVERAGE;
	} else if (k == KW_brick) {
		set_brick(F, p, NULL);
		parse_texture_list(F, t, 2, tloc(kw.t));
	} else if (k == KW_object) {
		parse_object_pattern(F, p, tloc(kw.t), F->it.u);
		parse_texture_list(F, t, 2, tloc(kw.t));
		expect(F, '}', "to close the object pattern");
	} else if (parse_later_pattern(F, p, kw, F->it.u)) {
		/* cells, the fractals, waves, ripples, bumps, ... */
	} else if (k == KW_material_map) {
		if (!parse_material_map(F, t, F->it.u)) { /* image.c */
			tex_map_new(F, t, 1);
			t->map[0].tex = tex_default(F, tloc(kw.t));
		}
	} else if (is_noise_pattern(k)) {
		set_noise_pattern(p, k);
		if (k == KW_spiral1 || k == KW_spiral2)
			p->arms = (double)(short)eval_dtoi(parse_float(F));
	} else {
		return false;
	}
	return true;
}

/* one modifier of a patterned texture (kw read): false when it is none */
static bool tex_pattern_mod(struct front *F, struct texture *t, struct tv tk, bool list)
{
	struct pigment *p = t->pattern;
	struct xform x;
	int m = tkw(tk);
	if (m == KW_texture_map) {
		if (list)
			fail_at(F, tloc(tk.t), "cannot use texture_map with this pattern type");
		expect(F, '{', "after 'texture_map'");
		parse_texture_map(F, t, p->kind == PAT_AVERAGE, tloc(tk.t));
	} else if (parse_transform_item(F, tk, &x)) {
		p->trans = xf_then(F, p->trans, &x);
	} else if (m == KW_quick_color || m == KW_quick_colour) {
		(void)parse_colour(F, false);
	} else if (p->kind == PAT_CRACKLE && parse_crackle_modifier(F, p, m)) {
		/* form, metric, offset, solid */
	} else if (m == KW_agate_turb && p->kind == PAT_AGATE) {
		p->agate_turb = parse_float(F);
	} else if (is_turb_kw(m)) {
		parse_turb_item(F, p, m);
	} else if (parse_later_modifier(F, p, tk)) {
		/* brick_size, mortar, exponent, exterior, interior, control0/1 */
	} else {
		return parse_pattern_modifier(F, p, m);
	}
	return true;
}

/* texture { PATTERN .. texture_map {..} .. } after the pattern's keyword,
 * through close; NULL when kw is no pattern strahl models */
static struct texture *parse_patterned(struct front *F, struct tv kw, int close)
{
	struct src_loc l = tloc(kw.t);
	struct texture *t = tex_new(F, 0, l);
	struct pigment *p = sa(F, sizeof *p);
	int k = tkw(kw);
	bool list = k == KW_checker || k == KW_hexagon || k == KW_tiles || k == KW_material_map || k == KW_object;
	memset(p, 0, sizeof *p);
	p->kind = PAT_SOLID;
	p->loc = l;
	p->frequency = 1;
	p->wave = WAVE_RAMP;
	t->pattern = p;
	if (!tex_pattern_kind(F, t, kw))
		return NULL;
	for (;;) {
		struct tv tk = next(F);
		if (tpunct(tk, close))
			break;
		if (tex_pattern_mod(F, t, tk, list))
			continue;
		if (tkw(tk) == KW_warp || tkw(tk) == KW_uv_mapping || is_unsup_pattern(tkw(tk))) {
			mark_unsup(F, F->it.u, tk.t->u.name->s, tloc(tk.t));
			skip_to(F, close);
			if (!t->map) {
				tex_map_new(F, t, 1);
				t->map[0].tex = tex_default(F, l);
			}
			return t;
		}
		fail_expected(F, tk, close == ']' ? "a texture pattern modifier or ']'"
						  : "a texture pattern modifier or '}'");
	}
	if (!t->map)
		fail_at(F, l, k == KW_average ? "average must have a texture_map"
					      : "a patterned texture must have a texture_map");
	/* POV-Ray evaluates the entries in the pattern's space: they move
	 * with every transform of the pattern */
	if (p->trans)
		for (size_t i = 0; i < t->nmap; i++)
			t->map[i].tex = tex_xform(F, t->map[i].tex, p->trans);
	return t;
}

/* the texture being read is still the default one: only then may a
 * pattern start it (POV-Ray takes none after a texture identifier, a
 * pigment, a normal or a finish) */
static bool tex_unmodified(struct front *F)
{
	const struct texture *t = F->it.tex;
	return !t->pattern && t->nlayers == 1 && t->layers[0].pigment == F->def.pig &&
	       t->layers[0].finish == F->def.fin &&
	       t->layers[0].normal == (F->def.nrm_typed ? F->def.nrm : NULL);
}

/* uv_mapping TEXTURE_BODY after the keyword, through close: the rest of
 * the body is a texture of its own, seen at the hit's <u, v, 0> (POV-Ray's
 * uv map pattern of one entry) */
static struct texture *uv_texture(struct front *F, struct src_loc l, int close)
{
	return tex_uv_wrap(F, tex_upto(F, l, close), l);
}

/* a texture seen at the hit's <u, v, 0>: a uv map pattern of the one entry
 * in (texture { uv_mapping ... } and the object modifier uv_mapping) */
struct texture *tex_uv_wrap(struct front *F, struct texture *inner, struct src_loc l)
{
	struct texture *t = tex_new(F, 0, l);
	struct pigment *p = sa(F, sizeof *p);
	memset(p, 0, sizeof *p);
	p->kind = PAT_UV;
	p->loc = l;
	p->wave = WAVE_RAMP;
	t->pattern = p;
	tex_map_new(F, t, 1);
	/* a copy: the entry is lowered in uv space, apart from other uses */
	struct texture *in = sa(F, sizeof *in);
	*in = *inner;
	t->map[0].tex = in;
	return t;
}

static void item_texture_pattern_upto(struct front *F, struct tv kw, int close)
{
	int k = tkw(kw);
	struct texture *t;
	if (k == KW_cubic) {
		mark_unsup(F, F->it.u, "patterned texture", tloc(kw.t));
		skip_to(F, close);
		return;
	}
	if (k == KW_uv_mapping) {
		if (!tex_unmodified(F))
			fail_at(F, tloc(kw.t), "a texture pattern cannot follow a texture identifier, pigment, "
					       "normal or finish");
		F->it.tex = uv_texture(F, tloc(kw.t), close);
		return;
	}
	if (is_texture_pattern_kw(k) && !tex_unmodified(F))
		fail_at(F, tloc(kw.t), "a texture pattern cannot follow a texture identifier, pigment, "
				       "normal or finish");
	t = parse_patterned(F, kw, close);
	if (!t && is_texture_pattern_kw(k)) {
		/* a pattern strahl does not model, or not in a texture */
		const char *name = kw.t->u.name->s;
		char *what = (char *)name;
		if (!is_unsup_pattern(k)) {
			size_t n = strlen(name) + sizeof " in a texture";
			what = fa(F, n);
			snprintf(what, n, "%s in a texture", name);
		}
		mark_unsup(F, F->it.u, what, tloc(kw.t));
		skip_to(F, close);
		return;
	}
	if (!t)
		fail_expected(F, kw, close == ']' ? "a texture item or ']'" : "a texture item or '}'");
	F->it.tex = t;
}

void item_texture_pattern(struct front *F, struct tv kw)
{
	item_texture_pattern_upto(F, kw, '}');
}

void item_texture_id(struct front *F, struct tv id)
{
	F->it.tex = tex_copy(F, id.val->p);
	inherit_unsup(F->it.u, id.val->unsup);
}

void item_texture_part(struct front *F, struct tv id)
{
	struct texture *tx = F->it.tex;
	if (tx->pattern && id.val->k != V_UNSUP)
		fail_at(F, tloc(id.t), "a patterned texture takes no pigment, normal or finish");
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
	if (tx->pattern)
		fail_at(F, l, "a patterned texture takes no pigment, normal or finish");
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

static struct texture *parse_tex_upto(struct front *F, struct src_loc l, int close)
{
	nest_in(F, l);
	struct texture *t = tex_upto(F, l, close);
	nest_out(F);
	if (t)
		tex_depth(F, t);
	return t;
}

/* texture { ... } after its '{' (the statement grammar reads it) */
struct texture *parse_texture_body(struct front *F, const struct unsup **u, struct src_loc l)
{
	struct texture *saved = F->it.tex, *tx;
	const struct unsup **su = F->it.u;
	F->it.tex = tex_default(F, l);
	F->it.u = u;
	nest_in(F, l);
	scene_parse(F, SC_START_TEXTURE);
	nest_out(F);
	tx = F->it.tex;
	if (tx)
		tex_depth(F, tx);
	F->it.tex = saved;
	F->it.u = su;
	return tx;
}

void item_material_id(struct front *F, struct tv id)
{
	*F->it.mat = *(const struct material *)id.val->p;
	inherit_unsup(F->it.u, id.val->unsup);
}

/* material { [Name] texture { } ... interior_texture { } ... interior { } }:
 * the textures (and the interior textures) layer as an object's do; the
 * last interior wins */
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
	case KW_interior_texture: {
		/* layered as the textures are (POV-Ray's Link_Textures) */
		struct texture *tx = parse_texture_body(F, F->it.u, tloc(kw.t));
		m->itex = m->itex ? tex_stack(F, tx, m->itex) : tx;
		break;
	}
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
	m->itex = NULL;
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
		else if (!isfinite(1.0 / v))
			fail_at(F, tloc(kw.t), "roughness %g is too small: its inverse is not a finite number", v);
		else
			f->roughness_inv = 1.0 / v;
		break;
	case KW_reflection_exponent:
		if (v == 0)
			fail_at(F, tloc(kw.t), "reflection_exponent must not be 0");
		if (!isfinite(1.0 / v))
			fail_at(F, tloc(kw.t), "reflection_exponent %g is too small: its inverse is not a finite number", v);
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
		/* POV-Ray 3.x moves it to the interior; strahl does not (yet) */
		if (v != 0)
			warn_at(F, tloc(kw.t), "'caustics' in a finish is not modelled by strahl; ignored "
				"(write 'interior { caustics %g }')", v);
		break;
	default: fail_expected(F, kw, "a finish item or '}'");
	}
}

void item_reflection(struct front *F)
{
	F->it.fin->reflect_min = F->it.fin->reflect_max = F->it.col;
	F->it.refl_two = false;
}

void item_reflection_max(struct front *F)
{
	F->it.fin->reflect_max = F->it.col;
	F->it.refl_two = true;
}

/* fresnel in reflection { }: with one colour, POV-Ray takes it as the
 * maximum and 0 as the minimum (else fresnel would change nothing) */
void item_reflection_fresnel(struct front *F, bool on)
{
	F->it.fin->reflect_fresnel = on;
	if (on && !F->it.refl_two)
		F->it.fin->reflect_min = (struct colour){ 0, 0, 0, 0, 0 };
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
	if (!isfinite(1.0 / e))
		fail_at(F, tloc(kw.t), "reflection exponent %g is too small: its inverse is not a finite number", e);
	F->it.fin->reflect_exponent_inv = 1.0 / e;
}

/* subsurface { translucency C anisotropy C } (POV-Ray 3.7's subsurface
 * light transport, render/subsurface.h), from its keyword through '}':
 * the items in any order, the last of each kind wins; the anisotropy is
 * read and unused, as POV-Ray 3.7 reads it */
void item_finish_subsurface(struct front *F, struct tv kw)
{
	struct finish *f = F->it.fin;
	if (tkw(kw) != KW_subsurface)
		fail_expected(F, kw, "a finish item or '}'");
	expect(F, '{', "after 'subsurface'");
	f->sss = true;
	for (;;) {
		struct tv t = next(F);
		if (tpunct(t, '}'))
			break;
		if (tkw(t) != KW_translucency && tkw(t) != KW_anisotropy)
			fail_expected(F, t, "'translucency', 'anisotropy' or '}'");
		struct colour c = parse_colour(F, false);
		double *d = tkw(t) == KW_translucency ? f->sss_translucency : f->sss_anisotropy;
		d[0] = c.r;
		d[1] = c.g;
		d[2] = c.b;
		/* the tracer divides by it (POV-Ray makes no number of a zero) */
		if (tkw(t) == KW_translucency && !(c.r > 0 && c.g > 0 && c.b > 0))
			fail_at(F, tloc(t.t), "subsurface translucency must be more than 0 in every channel, "
				"found <%g, %g, %g>", c.r, c.g, c.b);
	}
	if (!(f->sss_translucency[0] > 0))
		fail_at(F, tloc(kw.t), "subsurface without a translucency: strahl needs one more than 0 "
			"in every channel (POV-Ray's 0 makes no number)");
}

void item_interior_id(struct front *F, struct tv id)
{
	*F->it.in = *(const struct interior *)id.val->p;
}

void item_interior_float(struct front *F, struct tv kw, double v)
{
	struct interior *in = F->it.in;
	switch (tkw(kw)) {
	case KW_ior:
		positive(F, v, tloc(kw.t), "ior"); /* the tracer divides by it */
		in->ior = v;
		in->ior_given = true;
		break;
	case KW_dispersion:
		positive(F, v, tloc(kw.t), "dispersion"); /* a ratio of them is a power's base */
		in->dispersion = v;
		break;
	case KW_caustics: in->caustics = v; break;
	case KW_fade_distance: in->fade_distance = v; break;
	case KW_fade_power: in->fade_power = v; break;
	case KW_dispersion_samples:
		/* POV-Ray truncates the count */
		if (!(v >= 2))
			fail_at(F, tloc(kw.t), "dispersion_samples must be at least 2, found %g", v);
		if (v > 1000)
			fail_at(F, tloc(kw.t), "dispersion_samples %g is more than strahl's limit of 1000", v);
		in->dispersion_samples = (int)v;
		break;
	case KW_refraction: break;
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
	interior_add_media(F, F->it.in, kw);
}
