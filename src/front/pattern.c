/* pattern.c - the later patterns (brick, cells, mandel, julia, magnet,
 * waves, ripples, bumps, dents, quilted, pigment_pattern), their
 * modifiers, and warp { } (POV-Ray 3.7's syntax and defaults). */
#include <math.h>
#include <string.h>

#include "front/function.h"
#include "front/image.h"
#include "front/parse_int.h"

#define POV_EPSILON 1.0e-10

/* POV-Ray's colours of brick without a list: grey mortar, red brick */
static const struct colour BRICK_COLOURS[2] = { { 0.5, 0.5, 0.5, 0, 0 }, { 0.6, 0.15, 0.15, 0, 0 } };

/* POV-Ray's colour map of mandel (exponent 2) written without one */
static struct blend_entry MANDEL_ENTRIES[5] = {
	{ 0.001, { 0, 0, 0, 0, 0 }, NULL }, { 0.001, { 0, 1, 1, 0, 0 }, NULL },
	{ 0.012, { 1, 1, 0, 0, 0 }, NULL }, { 0.015, { 1, 0, 1, 0, 0 }, NULL },
	{ 0.1, { 0, 1, 1, 0, 0 }, NULL },
};
static struct blend_map MANDEL_MAP = { 5, MANDEL_ENTRIES };

/* a private copy of p's parameters to change (they may be shared) */
static struct pat_params *pp_w(struct front *F, struct pigment *p)
{
	struct pat_params *n = sa(F, sizeof *n);
	if (p->pp)
		*n = *p->pp;
	p->pp = n;
	return n;
}

static struct pat_params *pp_new(struct front *F, struct pigment *p)
{
	struct pat_params *n = sa(F, sizeof *n);
	memset(n, 0, sizeof *n);
	p->pp = n;
	return n;
}

/* a number read as POV-Ray's (int) casts it, held to [lo, hi] first */
static int parse_int_in(struct front *F, double lo, double hi)
{
	double v = parse_float(F);
	if (!(v >= lo))
		v = lo;
	if (v > hi)
		v = hi;
	return (int)v;
}

static int parse_iterations(struct front *F)
{
	struct src_loc l = tloc(peek(F).t);
	double v = parse_float(F);
	if (!(v >= 1) || v > 1e9)
		fail_at(F, l, "the fractal's iteration limit must be at least 1");
	return (int)v;
}

static void fractal_defaults(struct pat_params *pp, enum fractal_kind k)
{
	pp->fractal = k;
	pp->exponent = 2;
	pp->ext_type = 1;
	pp->int_type = 0;
	pp->ext_factor = 1;
	pp->int_factor = 1;
}

/* magnet N mandel|julia <u, v>, ITERATIONS */
static void parse_magnet(struct front *F, struct pat_params *pp)
{
	struct src_loc l = tloc(peek(F).t);
	int type = parse_int_in(F, -1, 3);
	struct tv t = next(F);
	if (tkw(t) == KW_mandel) {
		if (type != 1 && type != 2)
			fail_at(F, l, "invalid magnet-mandel pattern type: valid types are 1 and 2");
		fractal_defaults(pp, type == 1 ? FRAC_MAGNET1M : FRAC_MAGNET2M);
	} else if (tkw(t) == KW_julia) {
		if (type != 1 && type != 2)
			fail_at(F, l, "invalid magnet-julia pattern type: valid types are 1 and 2");
		fractal_defaults(pp, type == 1 ? FRAC_MAGNET1J : FRAC_MAGNET2J);
		vec3 c = parse_vector(F);
		pp->cu = c.x;
		pp->cv = c.y;
		optional_comma(F);
	} else {
		fail_expected(F, t, "'mandel' or 'julia' after 'magnet'");
	}
	pp->exponent = 0;
	pp->iterations = parse_iterations(F);
}

/* a range "[, lo [, hi]]" as POV-Ray keeps it: lo and the width hi - lo,
 * both 0 when the range is empty */
static void parse_slope_range(struct front *F, double *lo, double *w, const char *what, struct src_loc l)
{
	double a = 0, b = 0;
	optional_comma(F);
	if (is_num_start(peek(F)))
		a = parse_float(F);
	optional_comma(F);
	if (is_num_start(peek(F)))
		b = parse_float(F);
	if (b != 0.0 && b == a) {
		warn_at(F, l, "zero %s range, ignoring", what);
		a = b = 0;
	} else {
		b -= a;
	}
	*lo = a;
	*w = b;
}

/* slope <dir> (POV-Ray 3.5's form) or slope { [point_at] <dir> [, lo, hi]
 * [altitude <dir> [, lo, hi]] } (3.7's rules: the directions' lengths
 * weigh slope against altitude) */
static void parse_slope(struct front *F, struct pat_params *pp, struct src_loc l)
{
	struct slope_params *s = sa(F, sizeof *s);
	memset(s, 0, sizeof *s);
	pp->slope = s;
	if (!accept_punct(F, '{')) {
		s->dir = parse_vector(F);
	} else {
		s->point_at = accept_kw(F, KW_point_at);
		s->dir = parse_vector(F);
		parse_slope_range(F, &s->slope_lo, &s->slope_w, "slope", l);
		struct tv t = peek(F);
		if (tkw(t) == KW_altitude) {
			next(F);
			if (s->point_at)
				fail_at(F, tloc(t.t), "'altitude' cannot be used with 'point_at' in a slope pattern");
			s->alt = parse_vector(F);
			parse_slope_range(F, &s->alt_lo, &s->alt_w, "gradient", tloc(t.t));
		}
		expect(F, '}', "to close 'slope'");
	}
	if (s->point_at) {
		s->slope_len = 1;
		return;
	}
	double ls = v3_len(s->dir), la = v3_len(s->alt);
	if (ls != 0)
		s->dir = v3_scale(s->dir, 1 / ls);
	if (la != 0)
		s->alt = v3_scale(s->alt, 1 / la);
	if (!(ls + la != 0))
		fail_at(F, l, "zero length for both slope and altitude");
	s->slope_len = ls / (ls + la);
	s->alt_len = 1 - s->slope_len;
}

/* object { OBJECT ... after 'object' (the caller reads the list of two and
 * the '}'): the object pattern, 1 inside the object, 0 outside; an object
 * strahl refuses is marked in u */
void parse_object_pattern(struct front *F, struct pigment *p, struct src_loc l, const struct unsup **u)
{
	expect(F, '{', "after 'object'");
	struct tv t = next(F);
	struct objv *ov = parse_object(F, t);
	if (!ov || !ov->o)
		fail_at(F, ov ? l : tloc(t.t), "an object or object identifier expected in the object pattern");
	if (ov->unsup)
		inherit_unsup(u, ov->unsup);
	struct pat_params *pp = pp_new(F, p);
	pp->object = ov->o;
	p->kind = PAT_OBJECT;
	p->frequency = 0;
	p->wave = WAVE_RAMP;
}

/* uv_mapping BODY: p shows sub (BODY, read from the default pigment) at
 * the hit's <u, v, 0>; its own transforms and warps are unused */
void set_uv_pattern(struct front *F, struct pigment *p, struct pigment *sub)
{
	pp_new(F, p)->sub = sub;
	p->kind = PAT_UV;
	p->map = NULL;
	p->trans = NULL;
	p->nwarps = 0;
	p->warps = NULL;
	p->has_turb = false;
	p->frequency = 0;
	p->wave = WAVE_RAMP;
}

/* The later pattern keyword t, if it is one, read into p (the pigment of
 * a pigment or of a normal); false when t is none of them.  brick is a
 * list pattern: the caller reads its list. */
bool parse_later_pattern(struct front *F, struct pigment *p, struct tv t, const struct unsup **u)
{
	int kw = tkw(t);
	if (kw == KW_image_pattern) {
		(void)parse_image_pattern(F, p, u); /* image.c; a refused form is marked in u */
		return true;
	}
	switch (kw) {
	case KW_cells: case KW_waves: case KW_ripples: case KW_bumps: case KW_dents: case KW_quilted:
	case KW_mandel: case KW_julia: case KW_magnet: case KW_pigment_pattern: case KW_function:
	case KW_slope: case KW_aoi:
		p->frequency = 1;
		break;
	default:
		return false;
	}
	switch (kw) {
	case KW_cells: p->kind = PAT_CELLS; break;
	case KW_waves: p->kind = PAT_WAVES; break;
	case KW_ripples: p->kind = PAT_RIPPLES; break;
	case KW_bumps: p->kind = PAT_BUMPS; break;
	case KW_dents: p->kind = PAT_DENTS; break;
	case KW_quilted: {
		struct pat_params *pp = pp_new(F, p);
		p->kind = PAT_QUILTED;
		p->frequency = 0;
		pp->control0 = pp->control1 = 1;
		break;
	}
	case KW_mandel: {
		struct pat_params *pp = pp_new(F, p);
		p->kind = PAT_MANDEL;
		fractal_defaults(pp, FRAC_MANDEL);
		pp->iterations = parse_iterations(F);
		break;
	}
	case KW_julia: {
		struct pat_params *pp = pp_new(F, p);
		p->kind = PAT_MANDEL;
		fractal_defaults(pp, FRAC_JULIA);
		vec3 c = parse_vector(F);
		pp->cu = c.x;
		pp->cv = c.y;
		optional_comma(F);
		pp->iterations = parse_iterations(F);
		break;
	}
	case KW_magnet:
		p->kind = PAT_MANDEL;
		parse_magnet(F, pp_new(F, p));
		break;
	case KW_aoi:
		p->kind = PAT_AOI;
		break;
	case KW_slope:
		p->kind = PAT_SLOPE;
		parse_slope(F, pp_new(F, p), tloc(t.t));
		break;
	case KW_function: {
		const char *refused = NULL;
		p->kind = PAT_FUNCTION;
		pp_new(F, p)->fn = parse_function(F, tloc(t.t), false, NULL, &refused);
		break;
	}
	case KW_pigment_pattern: {
		struct pigment base;
		struct src_loc l = tloc(t.t);
		memset(&base, 0, sizeof base);
		base.kind = PAT_SOLID;
		base.frequency = 1;
		expect(F, '{', "after 'pigment_pattern'");
		struct pigment *sub = parse_pigment_body(F, &base, u, l);
		p->kind = PAT_PIGMENT;
		pp_new(F, p)->sub = sub;
		break;
	}
	default:
		return false;
	}
	p->map = NULL;
	p->wave = WAVE_RAMP;
	return true;
}

/* brick: its parameters and its default list (the caller reads the list
 * into m, two entries) */
void set_brick(struct front *F, struct pigment *p, struct blend_map *m)
{
	if (p->kind != PAT_BRICK || !p->pp) {
		struct pat_params *pp = pp_new(F, p);
		pp->brick_size = v3(8.0, 3.0, 4.5);
		pp->mortar = (double)(float)(0.5 - POV_EPSILON * 2.0);
	}
	p->kind = PAT_BRICK;
	p->frequency = 0;
	p->wave = WAVE_RAMP;
	if (m) {
		m->e[0].value = 0;
		m->e[0].colour = BRICK_COLOURS[0];
		m->e[1].value = 1;
		m->e[1].colour = BRICK_COLOURS[1];
	}
}

/* mandel's own map when none is given (at the end of the pigment) */
void later_default_map(struct pigment *p)
{
	if (p->kind == PAT_MANDEL && !p->map && p->pp->fractal == FRAC_MANDEL && p->pp->exponent == 2)
		p->map = &MANDEL_MAP;
}

static void parse_exponent(struct front *F, struct pigment *p, struct src_loc l)
{
	struct pat_params *pp = pp_w(F, p);
	if (pp->fractal != FRAC_MANDEL && pp->fractal != FRAC_JULIA)
		fail_at(F, l, "'exponent' can only be used with mandel or julia");
	int e = parse_int_in(F, 0, 34);
	if (e < 2 || e > 33) {
		warn_at(F, l, "invalid %s pattern exponent: supported exponents are 2 to 33; using 2",
			pp->fractal == FRAC_MANDEL ? "mandel" : "julia");
		e = 2;
	}
	pp->exponent = e;
}

/* exterior TYPE, FACTOR and interior TYPE, FACTOR of the fractals */
static void parse_fractal_colouring(struct front *F, struct pigment *p, bool ext, struct src_loc l)
{
	struct pat_params *pp = pp_w(F, p);
	int type = parse_int_in(F, -1, 9);
	if (ext ? (type < 0 || type > 8) : (type < 0 || type > 6))
		fail_at(F, l, ext ? "invalid fractal pattern exterior type: valid types are 0 to 8"
				  : "invalid fractal pattern interior type: valid types are 0 to 6");
	optional_comma(F);
	double f = parse_float(F);
	if (ext && (type == 7 || type == 8) && !(f >= 1 && f < 2147483647.0))
		fail_at(F, l, "exterior types 7 and 8 need a factor of at least 1");
	if (ext) {
		pp->ext_type = type;
		pp->ext_factor = f;
	} else {
		pp->int_type = type;
		pp->int_factor = f;
	}
}

/* The later patterns' modifiers (brick_size, mortar, exponent, exterior,
 * interior, control0, control1) for p's pattern: false when t is none of
 * them or p's pattern does not take it. */
bool parse_later_modifier(struct front *F, struct pigment *p, struct tv t)
{
	int kw = tkw(t);
	struct src_loc l = tloc(t.t);
	if (p->kind == PAT_BRICK && kw == KW_brick_size) {
		pp_w(F, p)->brick_size = parse_vector(F);
	} else if (p->kind == PAT_BRICK && kw == KW_mortar) {
		pp_w(F, p)->mortar = (double)(float)(parse_float(F) - POV_EPSILON * 2.0);
	} else if (p->kind == PAT_MANDEL && kw == KW_exponent) {
		parse_exponent(F, p, l);
	} else if (p->kind == PAT_MANDEL && (kw == KW_exterior || kw == KW_interior)) {
		parse_fractal_colouring(F, p, kw == KW_exterior, l);
	} else if (p->kind == PAT_QUILTED && (kw == KW_control0 || kw == KW_control1)) {
		float c = (float)parse_float(F);
		if (kw == KW_control0)
			pp_w(F, p)->control0 = c;
		else
			pp_w(F, p)->control1 = c;
	} else {
		return false;
	}
	return true;
}

/* facets (a normal only): size 0.1, coords 0, metric 2 */
void set_facets(struct front *F, struct pigment *p)
{
	struct pat_params *pp = pp_new(F, p);
	pp->facets_size = 0.1;
	pp->facets_coords = 0;
	pp->facets_metric = 2;
}

/* size, coords and metric of facets: false when t is none of them */
bool parse_facets_modifier(struct front *F, struct pigment *p, struct tv t)
{
	int kw = tkw(t);
	if (kw == KW_size)
		pp_w(F, p)->facets_size = parse_float(F);
	else if (kw == KW_coords)
		pp_w(F, p)->facets_coords = parse_float(F);
	else if (kw == KW_metric)
		pp_w(F, p)->facets_metric = parse_vector(F).x; /* a vector for old scenes: x is used */
	else
		return false;
	return true;
}

/* ---- warp { } ------------------------------------------------------------------ */

static void parse_warp_turb(struct front *F, struct pat_warp *w)
{
	w->kind = WARP_TURBULENCE;
	w->v = parse_vector(F);
	w->octaves = 6;
	w->omega = 0.5f;
	w->lambda = 2.0f;
	for (;;) {
		int kw = tkw(peek(F));
		if (kw == KW_octaves) {
			next(F);
			double o = parse_float(F);
			w->octaves = o < 1 ? 1 : o > 10 ? 10 : (int)o;
		} else if (kw == KW_omega) {
			next(F);
			w->omega = (float)parse_float(F);
		} else if (kw == KW_lambda) {
			next(F);
			w->lambda = (float)parse_float(F);
		} else {
			return;
		}
	}
}

static void parse_warp_repeat(struct front *F, struct pat_warp *w, struct src_loc l)
{
	vec3 r = parse_vector(F);
	double c[3] = { r.x, r.y, r.z };
	w->kind = WARP_REPEAT;
	w->axis = -1;
	w->flip = v3(1, 1, 1);
	for (int i = 0; i < 3; i++) {
		if (c[i] == 0.0)
			continue;
		if (w->axis >= 0)
			fail_at(F, l, "a repeat warp can only repeat along one axis");
		w->axis = i;
	}
	if (w->axis < 0)
		fail_at(F, l, "no axis given in the repeat warp");
	w->width = (float)c[w->axis];
	if (!(w->width != 0.0f))
		fail_at(F, l, "the repeat warp's width is too small");
	for (;;) {
		int kw = tkw(peek(F));
		if (kw == KW_offset) {
			next(F);
			w->v = parse_vector(F);
		} else if (kw == KW_flip) {
			next(F);
			vec3 f = parse_vector(F);
			w->flip = v3(f.x != 0 ? -1 : 1, f.y != 0 ? -1 : 1, f.z != 0 ? -1 : 1);
		} else {
			return;
		}
	}
}

/* POV-Ray's adjustment of a repeated black hole's centre and repeat */
static void bh_check(struct front *F, struct pat_warp *w, struct src_loc l)
{
	double *c[3] = { &w->v.x, &w->v.y, &w->v.z }, *r[3] = { &w->bh_repeat.x, &w->bh_repeat.y, &w->bh_repeat.z };
	const double u[3] = { w->bh_turb.x, w->bh_turb.y, w->bh_turb.z };
	if (!w->has_repeat)
		return;
	for (int i = 0; i < 3; i++) {
		if (!(*r[i] > 0.0))
			continue;
		if (*c[i] < w->radius)
			*c[i] = w->radius;
		if (*r[i] < *c[i] + w->radius + u[i]) {
			*r[i] = *c[i] + w->radius + u[i];
			warn_at(F, l, "black hole repeat vector %c too small; increased to %g", "XYZ"[i], *r[i]);
		}
		if (*r[i] < POV_EPSILON) {
			warn_at(F, l, "black hole repeat vector %c is too small; ignored", "XYZ"[i]);
			*r[i] = 0.0;
		}
	}
}

static void parse_warp_black_hole(struct front *F, struct pat_warp *w)
{
	w->kind = WARP_BLACK_HOLE;
	w->v = parse_vector(F);
	optional_comma(F);
	w->radius = parse_float(F);
	w->strength = 1.0;
	w->falloff = 2.0;
	for (;;) {
		struct tv t = peek(F);
		int kw = tkw(t);
		if (kw == KW_strength) {
			next(F);
			w->strength = parse_float(F);
		} else if (kw == KW_falloff) {
			next(F);
			w->falloff = parse_float(F);
		} else if (kw == KW_inverse) {
			next(F);
			w->inverse = true;
		} else if (kw == KW_type) {
			next(F);
			w->bh_type = parse_int_in(F, -1, 1);
		} else if (kw == KW_repeat) {
			next(F);
			w->bh_repeat = parse_vector(F);
			w->has_repeat = true;
			bh_check(F, w, tloc(t.t));
		} else if (kw == KW_turbulence) {
			next(F);
			w->bh_turb = parse_vector(F);
			w->has_turb = true;
			bh_check(F, w, tloc(t.t));
		} else {
			return;
		}
	}
}

static vec3 parse_orientation(struct front *F, struct src_loc l)
{
	vec3 v = parse_vector(F);
	if (!(v3_len(v) > 0))
		fail_at(F, l, "the warp's orientation has zero length");
	return v3_norm(v);
}

/* cylindrical, spherical and toroidal: orientation, dist_exp (toroidal:
 * major_radius) */
static void parse_warp_mapping(struct front *F, struct pat_warp *w)
{
	w->orientation = v3(0, 0, 1);
	w->major_radius = 1.0;
	for (;;) {
		struct tv t = peek(F);
		int kw = tkw(t);
		if (kw == KW_orientation) {
			next(F);
			w->orientation = parse_orientation(F, tloc(t.t));
		} else if (kw == KW_dist_exp) {
			next(F);
			w->dist_exp = parse_float(F);
		} else if (kw == KW_major_radius && w->kind == WARP_TOROIDAL) {
			next(F);
			w->major_radius = parse_float(F);
		} else {
			return;
		}
	}
}

/* warp { KIND ... } after 'warp': appended to p's warps, in the space of
 * the transforms written so far */
void parse_warp(struct front *F, struct pigment *p)
{
	struct pat_warp w;
	struct tv t;
	memset(&w, 0, sizeof w);
	expect(F, '{', "after 'warp'");
	t = next(F);
	switch (tkw(t)) {
	case KW_turbulence: parse_warp_turb(F, &w); break;
	case KW_repeat: parse_warp_repeat(F, &w, tloc(t.t)); break;
	case KW_black_hole: parse_warp_black_hole(F, &w); break;
	case KW_cylindrical: w.kind = WARP_CYLINDRICAL; parse_warp_mapping(F, &w); break;
	case KW_spherical: w.kind = WARP_SPHERICAL; parse_warp_mapping(F, &w); break;
	case KW_toroidal: w.kind = WARP_TOROIDAL; parse_warp_mapping(F, &w); break;
	case KW_planar:
		w.kind = WARP_PLANAR;
		w.orientation = v3(0, 0, 1);
		if (is_num_start(peek(F))) {
			w.orientation = parse_orientation(F, tloc(peek(F).t));
			optional_comma(F);
			w.offset = parse_float(F);
		}
		break;
	case KW_cubic: w.kind = WARP_CUBIC; break;
	default:
		fail_expected(F, t, "a warp type (turbulence, repeat, black_hole, cylindrical, spherical, "
				    "toroidal, planar, cubic)");
	}
	expect(F, '}', "to close 'warp'");
	w.space = p->trans;
	struct pat_warp *a = sa(F, (p->nwarps + 1) * sizeof *a);
	if (p->nwarps)
		memcpy(a, p->warps, p->nwarps * sizeof *a);
	a[p->nwarps] = w;
	p->warps = a;
	p->nwarps++;
}
