/* normal.c - normals: normal patterns, slope and normal maps. */
#include <string.h>

#include "front/image.h"
#include "front/parse_int.h"

static void parse_normal_map_body(struct front *F, struct normal *n, const struct unsup **u,
				  struct src_loc l);

/* Room for one more element in an arena array of n (capacity *cap,
 * doubled when full): the old elements are copied, the old block stays in
 * the arena. */
static void *sa_grow(struct front *F, void *old, size_t n, size_t *cap, size_t size)
{
	void *b;
	if (n < *cap)
		return old;
	*cap = *cap ? *cap * 2 : 8;
	b = sa(F, *cap * size);
	if (n)
		memcpy(b, old, n * size);
	return b;
}

/* slope_map { [value <height, slope>] ... } after the '{' */
static void parse_slope_map_body(struct front *F, struct normal *n, struct src_loc l)
{
	size_t cap = 0;
	struct slope_entry *e = NULL;
	n->nslope = 0;
	for (;;) {
		struct tv t = next(F);
		if (tpunct(t, '}'))
			break;
		if (!tpunct(t, '['))
			fail_expected(F, t, "'[' or '}' in 'slope_map'");
		e = sa_grow(F, e, n->nslope, &cap, sizeof *e);
		struct slope_entry *x = &e[n->nslope++];
		x->value = parse_float(F);
		optional_comma(F);
		vec3 hs = parse_vector(F);
		x->height = hs.x;
		x->slope = hs.y;
		expect(F, ']', "to close a 'slope_map' entry");
	}
	if (n->nslope == 0)
		fail_at(F, l, "slope_map has no entries");
	n->slope = e;
}

/* a fresh normal n for normal { }: a copy of base, else bumps 0.5 */
static void nrm_init(struct normal *n, const struct normal *base, struct src_loc l)
{
	struct pigment *p = &n->pat;
	if (base) {
		*n = *base;
	} else {
		n->kind = NRM_BUMPS;
		n->amount = 0.5;
		n->accuracy = 0.02;
		p->kind = PAT_BOZO;
		p->frequency = 1;
	}
	n->loc = l;
}

/* checker normal { } normal { } (hexagon: three) is a normal_map with
 * entries at 0 and 1 (0, 1, 2); an entry not given is flat */
static void nrm_list_pattern(struct front *F, struct normal *n, int kw, const struct unsup **u)
{
	struct pigment *p = &n->pat;
	int nl = kw == KW_hexagon ? 3 : 2, got = 0;
	struct normal *ent[3] = { NULL, NULL, NULL };
	n->kind = NRM_PATTERN;
	p->kind = kw == KW_checker ? PAT_CHECKER : PAT_HEXAGON;
	p->frequency = 0;
	if (kw == KW_brick)
		set_brick(F, p, NULL);
	p->wave = WAVE_RAMP;
	p->map = NULL;
	n->nmap = 0;
	n->map = NULL;
	while (got < nl && tkw(peek(F)) == KW_normal) {
		struct tv c = next(F);
		expect(F, '{', "after 'normal'");
		ent[got++] = parse_normal_body(F, NULL, u, tloc(c.t));
		optional_comma(F);
	}
	if (got == 0)
		return;
	n->nmap = (size_t)nl;
	n->map = sa(F, (size_t)nl * sizeof *n->map);
	for (int i = 0; i < nl; i++) {
		n->map[i].value = i;
		n->map[i].normal = ent[i];
		if (!ent[i]) {
			struct normal *z = sa(F, sizeof *z);
			z->kind = NRM_BUMPS;
			z->accuracy = 0.02;
			z->pat.kind = PAT_BOZO;
			z->pat.frequency = 1;
			n->map[i].normal = z;
		}
	}
}

enum nrm_typed { NT_NONE, NT_TYPED, NT_STOP };

/* the normal's pattern keyword t, if it is one: NT_TYPED; NT_STOP: an
 * unsupported one (marked, the body skipped to close) */
static enum nrm_typed nrm_pattern(struct front *F, struct normal *n, struct tv t, const struct unsup **u,
				  int close)
{
	struct pigment *p = &n->pat;
	int kw = tkw(t);
	if (kw == KW_bumps || kw == KW_dents || kw == KW_wrinkles || kw == KW_ripples || kw == KW_waves) {
		n->kind = kw == KW_bumps ? NRM_BUMPS : kw == KW_dents ? NRM_DENTS
			: kw == KW_wrinkles ? NRM_WRINKLES : kw == KW_ripples ? NRM_RIPPLES : NRM_WAVES;
		p->kind = PAT_BOZO;
		p->frequency = 1;
		p->phase = 0;
		p->wave = WAVE_RAMP;
	} else if (kw == KW_gradient) {
		n->kind = NRM_PATTERN;
		p->kind = PAT_GRADIENT;
		p->vector = parse_gradient(F, t);
		p->frequency = 1;
		p->wave = WAVE_RAMP;
	} else if (is_noise_pattern(kw)) {
		n->kind = NRM_PATTERN;
		p->wave = WAVE_RAMP;
		set_noise_pattern(p, kw);
		if (kw == KW_spiral1 || kw == KW_spiral2)
			p->arms = (double)(short)eval_dtoi(parse_float(F));
	} else if (kw == KW_quilted) {
		n->kind = NRM_QUILTED;
		p->kind = PAT_BOZO;
		p->frequency = 1;
		p->wave = WAVE_RAMP;
		n->control0 = n->control1 = 1;
	} else if (kw == KW_facets) {
		n->kind = NRM_FACETS;
		p->kind = PAT_BOZO;
		p->frequency = 1;
		p->wave = WAVE_RAMP;
		set_facets(F, p);
	} else if (kw == KW_average) {
		n->kind = NRM_AVERAGE;
		p->kind = PAT_BOZO;
		p->frequency = 1;
		p->wave = WAVE_RAMP;
		n->nmap = 0;
	} else if (kw == KW_bump_map) {
		p->kind = PAT_BOZO;
		p->frequency = 1;
		p->wave = WAVE_RAMP;
		if (!parse_bump_map(F, n, u)) /* image.c */
			n->kind = NRM_BUMPS;
	} else if (kw == KW_checker || kw == KW_hexagon || kw == KW_brick) {
		nrm_list_pattern(F, n, kw, u);
	} else if (kw == KW_density_file) {
		/* a df3 file's density as the pattern whose gradient bends the normal */
		n->kind = NRM_PATTERN;
		p->frequency = 1;
		p->wave = WAVE_RAMP;
		parse_density_file(F, p, t); /* media.c */
	} else if (kw == KW_slope || kw == KW_aoi || kw == KW_object) {
		/* modelled in pigments and textures only */
		mark_unsup(F, u, kw == KW_slope ? "slope in a normal" : kw == KW_aoi ? "aoi in a normal"
				 : "object pattern in a normal", tloc(t.t));
		skip_to(F, close);
		return NT_STOP;
	} else if (parse_later_pattern(F, p, t, u)) {
		/* cells, the fractals, pigment_pattern: their value's gradient */
		n->kind = NRM_PATTERN;
	} else if (is_unsup_normal_pattern(kw)) {
		mark_unsup(F, u, t.t->u.name->s, tloc(t.t));
		skip_to(F, close);
		return NT_STOP;
	} else {
		return NT_NONE;
	}
	return NT_TYPED;
}

/* one modifier t of the normal's body; false: an unsupported one (marked,
 * the body skipped to close) */
static bool nrm_modifier(struct front *F, struct normal *n, struct tv t, const struct unsup **u, int close)
{
	struct pigment *p = &n->pat;
	struct xform x;
	int kw = tkw(t);
	if (kw == KW_bump_size) {
		n->amount = parse_float(F);
	} else if (kw == KW_interpolate && p->kind == PAT_DENSITY_FILE) {
		parse_density_interpolate(F, p); /* media.c */
	} else if (kw == KW_accuracy) {
		n->accuracy = parse_float(F);
		if (!(n->accuracy != 0))
			fail_at(F, tloc(t.t), "accuracy must not be 0");
	} else if (kw == KW_no_bump_scale) {
		n->no_bump_scale = true;
	} else if (n->kind == NRM_QUILTED && (kw == KW_control0 || kw == KW_control1)) {
		if (kw == KW_control0)
			n->control0 = parse_float(F);
		else
			n->control1 = parse_float(F);
	} else if (parse_pattern_modifier(F, p, kw)) {
		/* frequency, phase, a wave form, noise_generator */
	} else if (parse_transform_item(F, t, &x)) {
		p->trans = xf_then(F, p->trans, &x);
	} else if (is_turb_kw(kw)) {
		parse_turb_item(F, p, kw);
	} else if (kw == KW_agate_turb) {
		if (p->kind != PAT_AGATE || n->kind != NRM_PATTERN)
			fail_at(F, tloc(t.t), "cannot use agate_turb with a non-agate pattern");
		p->agate_turb = parse_float(F);
	} else if (n->kind == NRM_PATTERN && p->kind == PAT_CRACKLE && parse_crackle_modifier(F, p, kw)) {
		/* form, metric, offset, solid */
	} else if (n->kind == NRM_FACETS && parse_facets_modifier(F, p, t)) {
		/* size, coords, metric */
	} else if (n->kind == NRM_PATTERN && parse_later_modifier(F, p, t)) {
		/* brick_size, mortar, exponent, exterior, interior */
	} else if (kw == KW_slope_map) {
		if (n->kind != NRM_PATTERN)
			fail_at(F, tloc(t.t), "cannot use slope_map with this normal type");
		expect(F, '{', "after 'slope_map'");
		parse_slope_map_body(F, n, tloc(t.t));
	} else if (kw == KW_normal_map) {
		if (n->kind != NRM_PATTERN && n->kind != NRM_AVERAGE)
			fail_at(F, tloc(t.t), "cannot use normal_map with this normal type");
		expect(F, '{', "after 'normal_map'");
		parse_normal_map_body(F, n, u, tloc(t.t));
	} else if (kw == KW_warp || kw == KW_uv_mapping || is_unsup_pattern(kw)) {
		mark_unsup(F, u, t.t->u.name->s, tloc(t.t));
		skip_to(F, close);
		return false;
	} else {
		fail_expected(F, t, "a normal modifier or '}'");
	}
	return true;
}

static struct normal *normal_typed(struct front *F, const struct normal *base,
				   const struct unsup **u, struct src_loc l, bool *typed, int close)
{
	struct normal *n = sa(F, sizeof *n);
	bool have = base != NULL;
	enum nrm_typed nt;
	struct tv t;
	if (!base && F->def.nrm) {
		base = F->def.nrm;
		have = F->def.nrm_typed;
	}
	t = next(F);
	nrm_init(n, base, l);
	if (t.val && t.val->k == V_NRM) {
		*n = *(const struct normal *)t.val->p;
		n->loc = l;
		have = true;
		if (t.val->unsup) {
			inherit_unsup(u, t.val->unsup);
			skip_to(F, close);
			if (typed)
				*typed = have;
			return n;
		}
		t = next(F);
	}
	nt = nrm_pattern(F, n, t, u, close);
	if (nt == NT_STOP) {
		/* an unsupported pattern (u is set): *typed is still read */
		if (typed)
			*typed = have;
		return n;
	}
	if (nt == NT_TYPED)
		have = true;
	else
		unget(F, t);
	if (typed)
		*typed = have;
	else if (!have)
		fail_at(F, l, "no normal type given");
	/* the amount may follow the pattern, after an optional comma */
	optional_comma(F);
	if (is_num_start(peek(F)))
		n->amount = parse_float(F);
	for (;;) {
		t = next(F);
		if (tpunct(t, close))
			break;
		if (!nrm_modifier(F, n, t, u, close))
			return n;
	}
	return n;
}

struct normal *parse_normal_typed(struct front *F, const struct normal *base,
					 const struct unsup **u, struct src_loc l, bool *typed, int close)
{
	nest_in(F, l);
	struct normal *n = normal_typed(F, base, u, l, typed, close);
	nest_out(F);
	if (n)
		nrm_depth(F, n);
	return n;
}

struct normal *parse_normal_body(struct front *F, const struct normal *base,
					const struct unsup **u, struct src_loc l)
{
	return parse_normal_typed(F, base, u, l, NULL, '}');
}

/* normal_map { [value NORMAL_BODY] ... } after the '{': each entry starts
 * from the #default normal, as POV-Ray's do */
static void parse_normal_map_body(struct front *F, struct normal *n, const struct unsup **u,
				  struct src_loc l)
{
	size_t cap = 0;
	struct normal_map_entry *e = NULL;
	n->nmap = 0;
	for (;;) {
		struct tv t = next(F);
		if (tpunct(t, '}'))
			break;
		if (!tpunct(t, '['))
			fail_expected(F, t, "'[' or '}' in 'normal_map'");
		e = sa_grow(F, e, n->nmap, &cap, sizeof *e);
		struct normal_map_entry *x = &e[n->nmap++];
		/* average's weights may be left out: 1 */
		x->value = n->kind == NRM_AVERAGE && !is_num_start(peek(F)) ? 1 : parse_float(F);
		optional_comma(F);
		x->normal = parse_normal_typed(F, NULL, u, tloc(t.t), NULL, ']');
	}
	if (n->nmap == 0)
		fail_at(F, l, "normal_map has no entries");
	n->map = e;
}
