/* pigment.c - colours, pigments and patterns: colour maps, pigment maps,
 * turbulence, noise patterns. */
#include <math.h>
#include <string.h>

#include "front/image.h"
#include "front/parse_int.h"

static void pig_turb(struct pigment *p);
static bool map_has_pigments(const struct blend_map *m);
static struct blend_map *parse_pigment_map_body(struct front *F, const struct unsup **u, struct src_loc l,
						bool average);

/* ---- colours ------------------------------------------------------------- */

static double srgb_decode(double c)
{
	return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

bool is_colour_start(struct tv t)
{
	if (is_colour_kw(tkw(t)))
		return true;
	return t.val && t.val->k == V_NUM && t.val->n == 5;
}

/* SDL_SUBSET 2.5.  rgb_only: light, finish and ambient colours (3 terms). */
struct colour parse_colour(struct front *F, bool rgb_only)
{
	struct colour c = { 0, 0, 0, 0, 0 };
	double *ch[5];
	struct tv t = next(F);
	struct src_loc l = tloc(t.t);
	int kw;
	ch[0] = &c.r; ch[1] = &c.g; ch[2] = &c.b; ch[3] = &c.f; ch[4] = &c.t;
	if (tkw(t) == KW_color || tkw(t) == KW_colour) {
		t = next(F);
		if (t.t->kind == TK_WORD && t.t->u.name->kw < 0 && !t.val)
			fail_expected(F, t, "a colour after 'color'");
	}
	kw = tkw(t);
	switch (kw) {
	case KW_rgb: case KW_rgbf: case KW_rgbt: case KW_rgbft:
	case KW_srgb: case KW_srgbf: case KW_srgbt: case KW_srgbft: {
		int n = (kw == KW_rgb || kw == KW_srgb) ? 3 : (kw == KW_rgbft || kw == KW_srgbft) ? 5 : 4;
		int terms = n, i;
		struct num r;
		struct src_loc el = tloc(peek(F).t);
		if ((kw == KW_srgb || kw == KW_srgbf || kw == KW_srgbt || kw == KW_srgbft) && !F->lang.gamma_given)
			fail_at(F, l, "'%s' colours need assumed_gamma to be set first", t.t->u.name->s);
		r = parse_full(F, &terms);
		if (r.n > n)
			warn_at(F, el, "suspicious expression after '%s': %d components for %d", t.t->u.name->s, r.n, n);
		r = promote(r, n);
		for (i = 0; i < r.n && i < 5; i++)
			*ch[i] = r.v[i];
		if ((kw == KW_rgbt || kw == KW_srgbt) && r.n == 4) {
			c.t = c.f;
			c.f = 0;
		}
		if (kw >= KW_srgb && kw <= KW_srgbt) {
			c.r = srgb_decode(c.r);
			c.g = srgb_decode(c.g);
			c.b = srgb_decode(c.b);
			if (!isfinite(c.r) || !isfinite(c.g) || !isfinite(c.b))
				fail_at(F, el, "the linear value of this '%s' colour is not a finite number",
					t.t->u.name->s);
		}
		break;
	}
	case KW_red: case KW_green: case KW_blue: case KW_filter: case KW_transmit: case KW_alpha:
		unget(F, t);
		break;
	default:
		if (is_num_start(t)) {
			int n = rgb_only ? 3 : 5, terms = n, i;
			struct num r;
			unget(F, t);
			r = parse_full(F, &terms);
			if (r.n > 5)
				r.n = 5;
			r = promote(r, n);
			for (i = 0; i < r.n; i++)
				*ch[i] = r.v[i];
		} else {
			unget(F, t);
			return c;
		}
	}
	for (;;) {
		t = next(F);
		switch (tkw(t)) {
		case KW_red: c.r = parse_float(F); continue;
		case KW_green: c.g = parse_float(F); continue;
		case KW_blue: c.b = parse_float(F); continue;
		case KW_filter: case KW_alpha: c.f = parse_float(F); continue;
		case KW_transmit: c.t = parse_float(F); continue;
		default: break;
		}
		unget(F, t);
		break;
	}
	if (rgb_only && (c.f != 0 || c.t != 0)) {
		warn_at(F, l, "expected a pure RGB colour: filter and transmit have no effect here");
		c.f = c.t = 0;
	}
	return c;
}

/* ---- pigments ------------------------------------------------------------ */

static struct pigment *pig_copy(struct front *F, const struct pigment *p)
{
	struct pigment *r = sa(F, sizeof *r);
	*r = *p;
	return r;
}

struct pigment *pig_xform(struct front *F, const struct pigment *p, const struct xform *x)
{
	struct pigment *r = pig_copy(F, p);
	r->trans = xf_then(F, p->trans, x);
	if (p->map) {
		size_t i;
		bool any = false;
		for (i = 0; i < p->map->n; i++)
			any |= p->map->e[i].pigment != NULL;
		if (any) {
			struct blend_map *m = sa(F, sizeof *m);
			m->n = p->map->n;
			m->e = sa(F, m->n * sizeof *m->e);
			for (i = 0; i < m->n; i++) {
				m->e[i] = p->map->e[i];
				if (m->e[i].pigment)
					m->e[i].pigment = pig_xform(F, m->e[i].pigment, x);
			}
			r->map = m;
		}
	}
	return r;
}

struct blend_map *parse_colour_map_body(struct front *F, struct src_loc l)
{
	struct blend_entry e[256];
	size_t n = 0;
	struct blend_map *m;
	struct tv t = next(F);
	if (t.val && t.val->k == V_CMAP) {
		expect(F, '}', "to close 'color_map'");
		return t.val->p;
	}
	unget(F, t);
	for (;;) {
		double v;
		t = next(F);
		if (tpunct(t, '}'))
			break;
		if (!tpunct(t, '['))
			fail_expected(F, t, "'[' or '}' in 'color_map'");
		v = parse_float(F);
		optional_comma(F);
		t = peek(F);
		if (!is_colour_start(t) && is_num_start(t)) {
			/* old form: [v1, v2 colour c1 colour c2] */
			double v2 = parse_float(F);
			struct colour c1, c2;
			c1 = parse_colour(F, false);
			t = next(F);
			if (tkw(t) != KW_color && tkw(t) != KW_colour)
				fail_expected(F, t, "'color' before the second colour of an old-style map entry");
			unget(F, t);
			c2 = parse_colour(F, false);
			if (n + 2 > 256)
				fail_at(F, l, "more than 256 entries in color_map");
			e[n].value = v; e[n].colour = c1; e[n].pigment = NULL; n++;
			e[n].value = v2; e[n].colour = c2; e[n].pigment = NULL; n++;
		} else {
			if (!is_colour_start(t))
				fail_expected(F, t, "a colour in the 'color_map' entry");
			if (n == 256)
				fail_at(F, l, "more than 256 entries in color_map");
			e[n].value = v;
			e[n].colour = parse_colour(F, false);
			e[n].pigment = NULL;
			n++;
		}
		expect(F, ']', "to close the 'color_map' entry");
	}
	if (n == 0)
		fail_at(F, l, "a color_map needs at least one entry");
	{
		size_t i, k = 0;
		m = sa(F, sizeof *m);
		m->e = sa(F, n * sizeof *m->e);
		for (i = 0; i < n; i++) {
			if (k && memcmp(&m->e[k - 1], &e[i], sizeof e[i]) == 0)
				continue;
			m->e[k++] = e[i];
		}
		m->n = k;
	}
	return m;
}

bool is_wave(int kw)
{
	return kw == KW_ramp_wave || kw == KW_sine_wave || kw == KW_triangle_wave ||
	       kw == KW_scallop_wave || kw == KW_cubic_wave || kw == KW_poly_wave;
}

/* The modifiers every pattern takes (frequency, phase, a wave form,
 * noise_generator, warp): false when kw is none of them. */
bool parse_pattern_modifier(struct front *F, struct pigment *p, int kw)
{
	if (kw == KW_frequency) {
		p->frequency = parse_float(F);
	} else if (kw == KW_phase) {
		p->phase = parse_float(F);
	} else if (is_wave(kw)) {
		set_wave(F, p, kw);
	} else if (kw == KW_noise_generator) {
		double g = parse_float(F);
		p->noise_generator = g < 1 ? 1 : g > 3 ? 3 : (int)g;
	} else if (kw == KW_warp) {
		parse_warp(F, p);
	} else {
		return false;
	}
	return true;
}

/* crackle's modifiers (form, metric, offset, solid): false when kw is
 * none of them */
bool parse_crackle_modifier(struct front *F, struct pigment *p, int kw)
{
	if (kw == KW_form)
		p->crackle_form = parse_vector(F);
	else if (kw == KW_metric)
		p->crackle_metric = parse_vector(F).x; /* a vector for old scenes: x is used */
	else if (kw == KW_offset)
		p->crackle_offset = parse_float(F);
	else if (kw == KW_solid)
		p->crackle_solid = true;
	else
		return false;
	return true;
}

/* gradient's direction after the keyword kw: a unit vector */
vec3 parse_gradient(struct front *F, struct tv kw)
{
	vec3 v = parse_vector(F);
	if (v3_len(v) == 0)
		fail_at(F, tloc(kw.t), "gradient direction has zero length");
	return v3_norm(v);
}

void set_wave(struct front *F, struct pigment *p, int kw)
{
	switch (kw) {
	case KW_ramp_wave: p->wave = WAVE_RAMP; break;
	case KW_sine_wave: p->wave = WAVE_SINE; break;
	case KW_triangle_wave: p->wave = WAVE_TRIANGLE; break;
	case KW_scallop_wave: p->wave = WAVE_SCALLOP; break;
	case KW_cubic_wave: p->wave = WAVE_CUBIC; break;
	default: {
		struct tv t = peek(F);
		p->wave = WAVE_POLY;
		p->wave_exponent = 1;
		if (is_num_start(t))
			p->wave_exponent = parse_float(F);
	}
	}
}

/* pigment { [PIGMENT_ID] [PATTERN] { PATTERN_MOD } } after the '{' */
/* The pigment parsed into *p, shared with the previous one when they are
 * equal (a loop placing a million spheres makes one pigment, not a million). */
static struct pigment *pig_keep(struct front *F, const struct pigment *p)
{
	const struct pigment *q = F->def.last_pig;
	if (q && q->kind == p->kind && q->loc.file == p->loc.file && q->loc.line == p->loc.line &&
	    q->loc.col == p->loc.col && memcmp(&q->colour, &p->colour, sizeof p->colour) == 0 &&
	    q->map == p->map && q->vector.x == p->vector.x && q->vector.y == p->vector.y &&
	    q->vector.z == p->vector.z && q->frequency == p->frequency && q->phase == p->phase &&
	    q->wave == p->wave && q->wave_exponent == p->wave_exponent && q->trans == p->trans &&
	    q->has_turb == p->has_turb && q->turbulence.x == p->turbulence.x &&
	    q->turbulence.y == p->turbulence.y && q->turbulence.z == p->turbulence.z &&
	    q->octaves == p->octaves && q->omega == p->omega && q->lambda == p->lambda &&
	    q->agate_turb == p->agate_turb && q->noise_generator == p->noise_generator &&
	    q->arms == p->arms && q->crackle_form.x == p->crackle_form.x &&
	    q->crackle_form.y == p->crackle_form.y && q->crackle_form.z == p->crackle_form.z &&
	    q->crackle_metric == p->crackle_metric && q->crackle_offset == p->crackle_offset &&
	    q->crackle_solid == p->crackle_solid && q->pp == p->pp && q->nwarps == p->nwarps &&
	    q->warps == p->warps)
		return F->def.last_pig;
	F->def.last_pig = pig_copy(F, p);
	return F->def.last_pig;
}

bool is_turb_kw(int kw)
{
	return kw == KW_turbulence || kw == KW_octaves || kw == KW_omega || kw == KW_lambda;
}

/* turbulence, octaves, omega or lambda of a pattern (the first one sets
 * the others' defaults) */
void parse_turb_item(struct front *F, struct pigment *p, int kw)
{
	pig_turb(p);
	if (kw == KW_turbulence) {
		p->turbulence = parse_vector(F);
	} else if (kw == KW_octaves) {
		double o = parse_float(F);
		p->octaves = o < 1 ? 1 : o > 10 ? 10 : (int)o;
	} else if (kw == KW_omega) {
		p->omega = parse_float(F);
	} else {
		p->lambda = parse_float(F);
	}
}

static struct pigment *parse_pigment_upto(struct front *F, const struct pigment *base,
					  const struct unsup **u, struct src_loc l, int close);

/* The body of a pigment up to and including `close` ('}' for pigment {},
 * ']' for a pigment_map entry). */
static struct pigment *pigment_upto(struct front *F, const struct pigment *base,
				     const struct unsup **u, struct src_loc l, int close)
{
	struct pigment tmp, *p = &tmp;
	struct tv t = next(F);
	int kw;
	tmp = *base;
	p->loc = l;
	if (t.val && t.val->k == V_PIG) {
		tmp = *(const struct pigment *)t.val->p;
		p->loc = l;
		if (t.val->unsup) {
			inherit_unsup(u, t.val->unsup);
			skip_to(F, close);
			return pig_keep(F, p);
		}
		t = next(F);
	}
	kw = tkw(t);
	if (is_colour_start(t)) {
		unget(F, t);
		p->kind = PAT_SOLID;
		p->colour = parse_colour(F, false);
		p->map = NULL;
	} else if (kw == KW_uv_mapping) {
		/* the rest of the body is a pigment of its own, seen at the
		 * hit's <u, v, 0> (POV-Ray's uv map pattern) */
		struct pigment *sub = parse_pigment_upto(F, F->def.pig, u, tloc(t.t), close);
		set_uv_pattern(F, p, sub);
		return pig_keep(F, p);
	} else if (kw == KW_checker || kw == KW_hexagon || kw == KW_brick || kw == KW_object) {
		/* list patterns: checker (blue, green), hexagon (blue, green,
		 * red), brick (grey mortar, red brick), object (blue outside,
		 * green inside) */
		int nl = kw == KW_hexagon ? 3 : 2;
		struct blend_map *m = sa(F, sizeof *m);
		m->n = (size_t)nl;
		m->e = sa(F, (size_t)nl * sizeof *m->e);
		m->e[0].value = 0;
		m->e[0].colour = scene_list_colours[0];
		m->e[1].value = 1;
		m->e[1].colour = scene_list_colours[1];
		if (nl == 3) {
			m->e[2].value = 2;
			m->e[2].colour = scene_list_colours[2];
		}
		p->kind = kw == KW_checker ? PAT_CHECKER : PAT_HEXAGON;
		p->frequency = 0;
		if (kw == KW_brick)
			set_brick(F, p, m);
		if (kw == KW_object)
			parse_object_pattern(F, p, tloc(t.t), u);
		{
			int i;
			for (i = 0; i < nl; i++) {
				struct tv c = peek(F);
				if (is_colour_start(c)) {
					m->e[i].colour = parse_colour(F, false);
				} else if (tkw(c) == KW_pigment || (tkw(c) == KW_density && F->it.density)) {
					next(F);
					expect(F, '{', tkw(c) == KW_pigment ? "after 'pigment'" : "after 'density'");
					m->e[i].pigment = parse_pigment_body(F, F->def.pig, u, tloc(c.t));
				} else {
					break;
				}
				optional_comma(F);
			}
		}
		if (kw == KW_object)
			expect(F, '}', "to close the object pattern");
		p->map = m;
	} else if (kw == KW_gradient) {
		p->kind = PAT_GRADIENT;
		p->vector = parse_gradient(F, t);
		p->frequency = 1;
		p->map = NULL;
	} else if (is_noise_pattern(kw)) {
		set_noise_pattern(p, kw);
		if (kw == KW_spiral1 || kw == KW_spiral2)
			p->arms = (double)(short)eval_dtoi(parse_float(F));
	} else if (kw == KW_average) {
		p->kind = PAT_AVERAGE;
		p->map = NULL;
	} else if (kw == KW_density_file) {
		parse_density_file(F, p, t); /* media.c */
	} else if (kw == KW_image_map) {
		(void)parse_image_map(F, p, u); /* image.c; a refused form is marked in u */
	} else if (parse_later_pattern(F, p, t, u)) {
		/* brick's relatives: cells, the fractals, waves, ... */
	} else if (is_unsup_pattern(kw)) {
		mark_unsup(F, u, t.t->u.name->s, tloc(t.t));
		skip_to(F, close);
		return pig_keep(F, p);
	} else {
		unget(F, t);
	}
	for (;;) {
		struct xform x;
		t = next(F);
		kw = tkw(t);
		if (tpunct(t, close))
			break;
		if (kw == KW_color_map || kw == KW_colour_map) {
			if (p->kind == PAT_SOLID || p->kind == PAT_CHECKER || p->kind == PAT_HEXAGON ||
			    p->kind == PAT_BRICK)
				fail_at(F, tloc(t.t), "cannot use color_map with this pattern type");
			expect(F, '{', "after 'color_map'");
			p->map = parse_colour_map_body(F, tloc(t.t));
		} else if (kw == KW_interpolate && p->kind == PAT_DENSITY_FILE) {
			parse_density_interpolate(F, p); /* media.c */
		} else if (parse_pattern_modifier(F, p, kw)) {
			/* frequency, phase, a wave form, noise_generator */
		} else if (kw == KW_quick_color || kw == KW_quick_colour) {
			(void)parse_colour(F, false);
		} else if (parse_transform_item(F, t, &x)) {
			if (map_has_pigments(p->map))
				tmp = *pig_xform(F, p, &x); /* the entries move with it */
			else
				p->trans = xf_then(F, p->trans, &x);
		} else if (kw == KW_pigment_map && F->it.density) {
			fail_at(F, tloc(t.t), "a density has a density_map, not a pigment_map");
		} else if (kw == KW_pigment_map || (kw == KW_density_map && F->it.density)) {
			if (p->kind == PAT_SOLID || p->kind == PAT_CHECKER || p->kind == PAT_HEXAGON ||
			    p->kind == PAT_BRICK)
				fail_at(F, tloc(t.t), "cannot use pigment_map with this pattern type");
			expect(F, '{', "after 'pigment_map'");
			p->map = parse_pigment_map_body(F, u, tloc(t.t), p->kind == PAT_AVERAGE);
		} else if (is_turb_kw(kw)) {
			parse_turb_item(F, p, kw);
		} else if (kw == KW_agate_turb) {
			if (p->kind != PAT_AGATE)
				fail_at(F, tloc(t.t), "cannot use agate_turb with a non-agate pattern");
			p->agate_turb = parse_float(F);
		} else if (p->kind == PAT_CRACKLE && parse_crackle_modifier(F, p, kw)) {
			/* form, metric, offset, solid */
		} else if (parse_later_modifier(F, p, t)) {
			/* brick_size, mortar, exponent, exterior, interior, control0/1 */
		} else if (kw == KW_warp || kw == KW_uv_mapping || is_unsup_pattern(kw)) {
			mark_unsup(F, u, t.t->u.name->s, tloc(t.t));
			skip_to(F, close);
			return pig_keep(F, p);
		} else {
			fail_expected(F, t, "a pigment modifier or '}'");
		}
	}
	later_default_map(p);
	if (p->kind == PAT_AVERAGE && !p->map)
		fail_at(F, l, "average must have a pigment_map");
	return pig_keep(F, p);
}

static struct pigment *parse_pigment_upto(struct front *F, const struct pigment *base,
					  const struct unsup **u, struct src_loc l, int close)
{
	nest_in(F, l);
	struct pigment *p = pigment_upto(F, base, u, l, close);
	nest_out(F);
	pig_depth(F, p);
	return p;
}

struct pigment *parse_pigment_body(struct front *F, const struct pigment *base,
					  const struct unsup **u, struct src_loc l)
{
	return parse_pigment_upto(F, base, u, l, '}');
}

/* ---- noise patterns, pigment maps ------------------------------------------ */

bool is_noise_pattern(int kw)
{
	switch (kw) {
	case KW_agate: case KW_bozo: case KW_granite: case KW_leopard: case KW_marble: case KW_onion:
	case KW_spotted: case KW_wood: case KW_wrinkles: case KW_radial: case KW_planar:
	case KW_spherical: case KW_cylindrical: case KW_boxed: case KW_spiral1: case KW_spiral2:
	case KW_crackle:
		return true;
	default:
		return false;
	}
}

/* The pigment's classic turbulence warp, created with POV-Ray's defaults
 * the first time a turbulence item (or agate) asks for it. */
static void pig_turb(struct pigment *p)
{
	if (p->has_turb)
		return;
	p->has_turb = true;
	p->turbulence = v3(0, 0, 0);
	p->octaves = 6;
	p->omega = 0.5;
	p->lambda = 2.0;
}

void set_noise_pattern(struct pigment *p, int kw)
{
	p->frequency = 1;
	p->map = NULL;
	switch (kw) {
	case KW_agate:
		p->kind = PAT_AGATE;
		p->agate_turb = 1;
		pig_turb(p);
		break;
	case KW_bozo: p->kind = PAT_BOZO; break;
	case KW_granite: p->kind = PAT_GRANITE; break;
	case KW_leopard: p->kind = PAT_LEOPARD; break;
	case KW_marble: p->kind = PAT_MARBLE; p->wave = WAVE_TRIANGLE; break;
	case KW_onion: p->kind = PAT_ONION; break;
	case KW_spotted: p->kind = PAT_SPOTTED; break;
	case KW_wrinkles: p->kind = PAT_WRINKLES; break;
	case KW_radial: p->kind = PAT_RADIAL; break;
	case KW_planar: p->kind = PAT_PLANAR; break;
	case KW_spherical: p->kind = PAT_SPHERICAL; break;
	case KW_cylindrical: p->kind = PAT_CYLINDRICAL; break;
	case KW_boxed: p->kind = PAT_BOXED; break;
	case KW_spiral1: p->kind = PAT_SPIRAL1; p->wave = WAVE_TRIANGLE; break;
	case KW_spiral2: p->kind = PAT_SPIRAL2; p->wave = WAVE_TRIANGLE; break;
	case KW_crackle:
		p->kind = PAT_CRACKLE;
		p->crackle_form = v3(-1, 1, 0);
		p->crackle_metric = 2;
		p->crackle_offset = 0;
		p->crackle_solid = false;
		break;
	default: p->kind = PAT_WOOD; p->wave = WAVE_TRIANGLE; break;
	}
}

/* Skip through the `close` that ends the current block or map entry. */
void skip_to(struct front *F, int close)
{
	int depth = 0;
	for (;;) {
		struct tv t = next(F);
		if (t.t->kind == TK_EOF)
			fail_expected(F, t, close == ']' ? "']'" : "'}'");
		if (tpunct(t, '{') || tpunct(t, '['))
			depth++;
		else if (depth == 0 && tpunct(t, close))
			return;
		else if (tpunct(t, '}') || tpunct(t, ']'))
			depth--;
	}
}

static bool map_has_pigments(const struct blend_map *m)
{
	size_t i;
	for (i = 0; m && i < m->n; i++)
		if (m->e[i].pigment)
			return true;
	return false;
}

/* pigment_map { [v PIGMENT_BODY] ... } after the '{' */
static struct blend_map *parse_pigment_map_body(struct front *F, const struct unsup **u, struct src_loc l,
						bool average)
{
	struct blend_entry e[256];
	struct pigment base;
	size_t n = 0;
	struct blend_map *m;
	memset(&base, 0, sizeof base);
	base.kind = PAT_SOLID;
	base.frequency = 1;
	for (;;) {
		struct tv t = next(F);
		struct src_loc el;
		if (tpunct(t, '}'))
			break;
		if (!tpunct(t, '['))
			fail_expected(F, t, "'[' or '}' in 'pigment_map'");
		if (n == 256)
			fail_at(F, l, "more than 256 entries in pigment_map");
		el = tloc(t.t);
		/* average: the weight may be left out (1) */
		e[n].value = average && !is_num_start(peek(F)) ? 1 : parse_float(F);
		optional_comma(F);
		memset(&e[n].colour, 0, sizeof e[n].colour);
		e[n].pigment = parse_pigment_upto(F, &base, u, el, ']');
		n++;
	}
	if (n == 0)
		fail_at(F, l, "a pigment_map needs at least one entry");
	m = sa(F, sizeof *m);
	m->n = n;
	m->e = sa(F, n * sizeof *m->e);
	memcpy(m->e, e, n * sizeof *e);
	return m;
}
