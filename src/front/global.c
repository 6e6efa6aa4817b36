/* global.c - scene-wide items: global_settings, background, sky_sphere, fog,
 * rainbow,
 * #default. */
#include <math.h>
#include <string.h>

#include "front/parse_int.h"

/* sky_sphere { [SKY_SPHERE_ID] pigment {..}.. emission C transforms }
 * after the '{' */
static void scene_add_fog(struct front *F, const struct fog *f)
{
	struct scene *sc = F->scene;
	struct fog *nf = sa(F, (sc->nfogs + 1) * sizeof *nf);
	if (sc->nfogs)
		memcpy(nf, sc->fogs, sc->nfogs * sizeof *nf);
	nf[sc->nfogs] = *f;
	sc->fogs = nf;
	sc->nfogs++;
}

void item_background(struct front *F)
{
	F->scene->background = parse_colour(F, false);
	F->scene->has_background = true;
}

void item_default(struct front *F, struct tv kw)
{
	warn_at(F, tloc(kw.t), "'default' should be written '#default'");
	parse_default(F);
}

void item_needs_hash(struct front *F, struct tv kw)
{
	if (tkw(kw) == KW_version)
		fail_at(F, tloc(kw.t), "'version' needs a '#' in front (POV-Ray would silently stop reading here)");
	/* the 3.0-era forms POV-Ray still reads between statements, warning */
	if (tkw(kw) == KW_declare || tkw(kw) == KW_include) {
		warn_at(F, tloc(kw.t), "'%s' should be written '#%s'", tok_text(kw), tok_text(kw));
		if (tkw(kw) == KW_declare)
			dir_declare(F, tloc(kw.t), false);
		else
			dir_include(F, tloc(kw.t));
		return;
	}
	fail_at(F, tloc(kw.t), "'%s' needs a '#' in front", tok_text(kw));
}

void item_max_trace_level(struct front *F, struct tv kw, double v)
{
	warn_at(F, tloc(kw.t), "'max_trace_level' belongs in global_settings");
	F->scene->max_trace_level = (int)dclamp(v, 1, 256);
}

void item_sky_sphere(struct front *F, struct tv kw)
{
	const struct unsup *u = NULL;
	struct src_loc l = tloc(kw.t);
	struct sky_sphere *sk = parse_sky_sphere_body(F, l, &u);
	if (u) {
		error_unsup(F, u, l);
		return;
	}
	if (F->scene->sky_sphere)
		warn_at(F, l, "only one sky_sphere is used: the last one");
	F->scene->sky_sphere = sk;
}

void item_fog(struct front *F, struct tv kw)
{
	scene_add_fog(F, parse_fog_body(F, tloc(kw.t)));
}

void item_sky_id(struct front *F, struct tv id)
{
	struct item_sky *s = F->it.sky;
	const struct sky_sphere *from = id.val->p;
	struct src_loc l = s->sk->loc;
	inherit_unsup(F->it.u, id.val->unsup);
	*s->sk = *from;
	s->sk->loc = l;
	s->n = from->npigments;
	memcpy(s->pigs, from->pigments, s->n * sizeof *s->pigs);
}

void item_sky_pigment(struct front *F, struct tv kw)
{
	struct item_sky *s = F->it.sky;
	struct src_loc pl = tloc(kw.t);
	if (tkw(kw) != KW_pigment)
		fail_expected(F, kw, "a sky_sphere item or '}'");
	if (s->n == 256)
		fail_at(F, pl, "more than 256 pigments in sky_sphere");
	s->pigs[s->n++] = parse_pigment_body(F, &s->base, F->it.u, pl);
}

void item_sky_emission(struct front *F, struct tv kw)
{
	if (tkw(kw) != KW_emission)
		fail_expected(F, kw, "a sky_sphere item or '}'");
	F->it.sky->sk->emission = F->it.col;
}

void item_sky_xform(struct front *F, int xi)
{
	struct xform x = *xs_pop(F, xi);
	F->it.sky->sk->trans = xf_then(F, F->it.sky->sk->trans, &x);
}

/* sky_sphere { ... } after its '{' */
struct sky_sphere *parse_sky_sphere_body(struct front *F, struct src_loc l, const struct unsup **u)
{
	struct item_sky *s = fa(F, sizeof *s), *saved = F->it.sky;
	const struct unsup **su = F->it.u;
	struct sky_sphere *sk;
	s->sk = sk = sa(F, sizeof *sk);
	s->base.kind = PAT_SOLID;
	s->base.frequency = 1;
	sk->emission = (struct colour){ 1, 1, 1, 0, 0 };
	sk->loc = l;
	F->it.sky = s;
	F->it.u = u;
	scene_parse(F, SC_START_SKY);
	F->it.sky = saved;
	F->it.u = su;
	if (s->n == 0)
		fail_at(F, l, "empty sky_sphere: it needs a pigment");
	sk->npigments = s->n;
	sk->pigments = sa(F, s->n * sizeof *sk->pigments);
	memcpy(sk->pigments, s->pigs, s->n * sizeof *s->pigs);
	return sk;
}

void item_fog_id(struct front *F, struct tv id)
{
	struct src_loc l = F->it.fog->loc;
	*F->it.fog = *(const struct fog *)id.val->p;
	F->it.fog->loc = l;
}

void item_fog_value(struct front *F, struct tv t)
{
	give_back(F, t);
	if (is_colour_start(t)) {
		F->it.fog->colour = parse_colour(F, false);
		return;
	}
	warn_at(F, tloc(t.t), "the fog distance should follow the 'distance' keyword");
	F->it.fog->distance = parse_float(F);
}

static void fog_turb_defaults(struct fog *f)
{
	if (!f->has_turb) {
		f->has_turb = true;
		f->octaves = 6;
		f->omega = 0.5;
		f->lambda = 2.0;
	}
}

void item_fog_float(struct front *F, struct tv kw, double v)
{
	struct fog *f = F->it.fog;
	switch (tkw(kw)) {
	case KW_fog_type:
		f->type = eval_dtoi(v);
		if (f->type != FOG_CONSTANT && f->type != FOG_GROUND)
			warn_at(F, tloc(kw.t), "unknown fog_type %g: treated as constant fog", v);
		break;
	case KW_fog_alt: f->alt = v; break;
	case KW_fog_offset: f->offset = v; break;
	case KW_turb_depth: f->turb_depth = v; break;
	case KW_octaves: fog_turb_defaults(f); f->octaves = v < 1 ? 1 : v > 10 ? 10 : (int)v; break;
	case KW_omega: fog_turb_defaults(f); f->omega = v; break;
	case KW_lambda: fog_turb_defaults(f); f->lambda = v; break;
	default: fail_expected(F, kw, "a fog item or '}'");
	}
}

void item_fog_up(struct front *F, struct tv kw, vec3 v)
{
	if (tkw(kw) != KW_up)
		fail_expected(F, kw, "a fog item or '}'");
	F->it.fog->up = v;
}

void item_fog_turbulence(struct front *F, vec3 v)
{
	fog_turb_defaults(F->it.fog);
	F->it.fog->turbulence = v;
}

/* transformations turn the fog's up vector only */
void item_fog_xform(struct front *F, int xi)
{
	int kw = F->it.xs[xi].kw;
	struct xform x = *xs_pop(F, xi);
	if (kw == KW_translate)
		warn_at(F, F->it.xf_loc, "a fog's up vector cannot be translated");
	F->it.fog->up = xform_dir(&x, F->it.fog->up);
}

/* fog { [FOG_ID] ... } after the '{' */
struct fog *parse_fog_body(struct front *F, struct src_loc l)
{
	struct fog *f = sa(F, sizeof *f), *saved = F->it.fog;
	f->type = FOG_CONSTANT;
	f->up = v3(0, 1, 0);
	f->turb_depth = 0.5;
	f->loc = l;
	F->it.fog = f;
	scene_parse(F, SC_START_FOG);
	F->it.fog = saved;
	if (f->type == FOG_GROUND && f->alt == 0)
		warn_at(F, l, "ground fog with fog_alt 0 has no height");
	f->up = v3_norm(f->up);
	return f;
}

void item_default_body(struct front *F, struct tv kw)
{
	const struct unsup *u = NULL;
	struct src_loc l = tloc(kw.t);
	switch (tkw(kw)) {
	case KW_texture: {
		struct texture *tx = parse_texture_body(F, &u, l);
		if (u)
			fail_at(F, u->loc, "'%s' is not supported by strahl", u->what);
		if (tx->pattern)
			fail_at(F, l, "the default texture cannot be a patterned texture");
		F->def.pig = tx->layers[0].pigment;
		F->def.fin = tx->layers[0].finish;
		F->def.nrm = tx->layers[0].normal;
		F->def.nrm_typed = F->def.nrm != NULL;
		break;
	}
	case KW_pigment:
		F->def.pig = parse_pigment_body(F, F->def.pig, &u, l);
		if (u)
			fail_at(F, u->loc, "'%s' is not supported by strahl", u->what);
		break;
	case KW_finish:
		F->def.fin = parse_finish_body(F, F->def.fin, &u);
		break;
	case KW_normal: {
		bool typed;
		F->def.nrm = parse_normal_typed(F, NULL, &u, l, &typed, '}');
		F->def.nrm_typed = typed;
		if (u)
			fail_at(F, u->loc, "'%s' is not supported by strahl", u->what);
		break;
	}
	default:
		fail_expected(F, kw, "'texture', 'pigment' or 'finish' in '#default'");
	}
}

/* radiosity { importance V } after its '{' (#default and objects): V */
double parse_rad_importance(struct front *F)
{
	double v = -1;
	for (;;) {
		struct tv t = next(F);
		if (tpunct(t, '}'))
			break;
		if (tkw(t) != KW_importance)
			fail_expected(F, t, "'importance' or '}'");
		v = parse_float(F);
		if (!(v > 0 && v <= 1))
			fail_at(F, tloc(t.t), "radiosity importance must be greater than 0 and at most 1");
	}
	return v;
}

void item_default_radiosity(struct front *F, struct tv kw)
{
	if (tkw(kw) != KW_radiosity)
		fail_expected(F, kw, "'texture', 'pigment' or 'finish' in '#default'");
	double v = parse_rad_importance(F);
	if (v > 0)
		F->scene->radiosity.importance = v;
}

/* #default { ... } (and 'default' without its '#') */
void parse_default(struct front *F)
{
	struct tv t = next(F);
	if (!tpunct(t, '{'))
		fail_expected(F, t, "'{' after '#default'");
	unget(F, t);
	scene_parse(F, SC_START_DEFAULT);
}

/* ---- global_settings ---- */

void item_gamma_kw(struct front *F, struct tv kw, struct tv value)
{
	if (tkw(value) != KW_srgb)
		fail_expected(F, value, "a numeric expression or 'srgb'");
	item_gamma(F, kw, 2.2);
}

void item_gamma(struct front *F, struct tv kw, double g)
{
	struct scene *s = F->scene;
	struct src_loc l = tloc(kw.t);
	if (F->lang.gamma_given) {
		warn_at(F, l, "a second assumed_gamma is ignored");
		return;
	}
	if (!(g > 0))
		fail_at(F, l, "assumed_gamma must be positive, found %g", g);
	F->lang.gamma_given = true;
	s->gamma_mode = GAMMA_ASSUMED;
	s->assumed_gamma = g;
}

void item_gs_max_trace_level(struct front *F, struct tv kw, double m)
{
	int i = eval_dtoi(m);
	if (i < 1)
		i = 1;
	if (m > 256) {
		warn_at(F, tloc(kw.t), "max_trace_level %g is above the maximum 256; using 256", m);
		i = 256;
	}
	F->scene->max_trace_level = i;
}

void item_gs_float(struct front *F, struct tv kw, double v)
{
	struct scene *s = F->scene;
	switch (tkw(kw)) {
	case KW_adc_bailout: s->adc_bailout = v; break;
	case KW_noise_generator: s->noise_generator = v < 1 ? 1 : v > 3 ? 3 : (int)v; break;
	case KW_number_of_waves: s->number_of_waves = v < 1 ? 1 : v > 1000 ? 1000 : (int)v; break;
	case KW_max_intersections: break;
	default: fail_expected(F, kw, "a global_settings item or '}'");
	}
}

/* strahl's bound on subsurface's sample counts (POV-Ray has none) */
#define SSS_SAMPLES_MAX 100000

static int sss_count(struct front *F, const char *which)
{
	struct tv at = peek(F);
	double v = parse_float(F);
	if (!(v < SSS_SAMPLES_MAX + 1.0))
		fail_at(F, tloc(at.t), "subsurface %s %g is more than strahl's limit of %d", which, v,
			SSS_SAMPLES_MAX);
	return v < 0 ? 0 : (int)v; /* POV-Ray truncates; none below 0 */
}

/* global_settings mm_per_unit F and subsurface { samples D, S radiosity B }
 * (POV-Ray 3.7's subsurface light transport, render/subsurface.h), from
 * the keyword on */
void item_gs_subsurface(struct front *F, struct tv kw)
{
	struct sss_settings *g = &F->scene->sss;
	if (tkw(kw) == KW_mm_per_unit) {
		struct tv at = peek(F);
		double v = parse_float(F);
		if (!(v > 0) || !isfinite(v))
			fail_at(F, tloc(at.t), "mm_per_unit must be more than 0, found %g", v);
		g->mm_per_unit = v;
		return;
	}
	if (tkw(kw) != KW_subsurface)
		fail_expected(F, kw, "a global_settings item or '}'");
	expect(F, '{', "after 'subsurface'");
	g->on = true;
	for (;;) {
		struct tv t = next(F);
		if (tpunct(t, '}'))
			break;
		if (tkw(t) == KW_samples) {
			g->samples_diffuse = sss_count(F, "samples");
			if (tpunct(peek(F), ','))
				(void)next(F);
			g->samples_single = sss_count(F, "samples");
		} else if (tkw(t) == KW_radiosity) {
			if (fabs(parse_float(F)) >= 1)
				fail_at(F, tloc(t.t), "'radiosity on' in subsurface is not supported by strahl");
		} else {
			fail_expected(F, t, "'samples', 'radiosity' or '}'");
		}
	}
}

void item_gs_colour(struct front *F, struct tv kw)
{
	struct colour c = F->it.col;
	if (tkw(kw) == KW_ambient_light)
		F->scene->ambient_light = c;
	else if (tkw(kw) == KW_irid_wavelength)
		F->scene->irid_wavelength = v3(c.r, c.g, c.b);
	else
		fail_expected(F, kw, "a global_settings item or '}'");
}

void item_charset(struct front *F)
{
	(void)next(F);
}

void item_gs_radiosity(struct front *F, struct tv kw)
{
	(void)F;
	(void)kw;
}

/* strahl's bound on count and its pool (POV-Ray's is its memory) */
#define RAD_COUNT_MAX 1000000

/* a radiosity knob: its value, checked as POV-Ray checks it */
static double rad_value(struct front *F, struct tv kw, double lo, double hi, bool lo_open, const char *what)
{
	double v = parse_float(F);
	if (!(lo_open ? v > lo : v >= lo) || !(v <= hi))
		fail_at(F, tloc(kw.t), "radiosity %s must be %s", tok_text(kw), what);
	return v;
}

/* an optional ', N' after a knob: -1 when absent */
static double rad_second(struct front *F)
{
	if (tpunct(peek(F), ','))
		(void)next(F);
	return is_num_start(peek(F)) ? parse_float(F) : -1;
}

/* POV-Ray's checks of minimum_reuse against maximum_reuse (after the block) */
static void rad_check_reuse(struct front *F, struct src_loc l, bool min_set, bool max_set)
{
	struct rad_settings *r = &F->scene->radiosity;
	if (r->pretrace_end > r->pretrace_start)
		fail_at(F, l, "radiosity pretrace_end must be smaller than or equal to pretrace_start");
	if (!(r->minimum_reuse > r->maximum_reuse * 0.5))
		return;
	if (!min_set) {
		r->minimum_reuse = r->maximum_reuse * 0.5;
		warn_at(F, l, "radiosity maximum_reuse should be well above minimum_reuse: minimum_reuse lowered to %g",
			r->minimum_reuse);
	} else if (!max_set) {
		r->maximum_reuse = r->minimum_reuse * 2.0;
		warn_at(F, l, "radiosity maximum_reuse should be well above minimum_reuse: maximum_reuse raised to %g",
			r->maximum_reuse);
	} else if (r->minimum_reuse >= r->maximum_reuse) {
		fail_at(F, l, "radiosity maximum_reuse must be larger than minimum_reuse");
	} else {
		warn_at(F, l, "radiosity maximum_reuse should be well above minimum_reuse");
	}
}

/* one knob of global_settings { radiosity { } } */
static void rad_item(struct front *F, struct tv t, bool *min_set, bool *max_set)
{
	struct rad_settings *r = &F->scene->radiosity;
	double v;
	switch (tkw(t)) {
	case KW_pretrace_start: r->pretrace_start = rad_value(F, t, 0, 1, true, "greater than 0 and at most 1"); break;
	case KW_pretrace_end: r->pretrace_end = rad_value(F, t, 0, 1, true, "greater than 0 and at most 1"); break;
	case KW_brightness: r->brightness = rad_value(F, t, 0, HUGE_VAL, true, "positive"); break;
	case KW_count:
		r->count = (int)rad_value(F, t, 1, RAD_COUNT_MAX, false, "a positive number up to 1000000 in strahl");
		v = rad_second(F);
		if (v > RAD_COUNT_MAX)
			fail_at(F, tloc(t.t), "radiosity count's second value (the direction pool) must be at most 1000000 in strahl");
		r->pool = v < 0 ? (r->count > 1600 ? r->count : 1600) : (int)v;
		if (r->pool < r->count)
			fail_at(F, tloc(t.t), "radiosity count can not be more than its second value (the direction pool)");
		break;
	case KW_error_bound: r->error_bound = rad_value(F, t, 0, HUGE_VAL, true, "positive"); break;
	case KW_gray_threshold: r->gray_threshold = rad_value(F, t, 0, 1, false, "from 0 to 1"); break;
	case KW_low_error_factor: r->low_error_factor = rad_value(F, t, 0, HUGE_VAL, true, "positive"); break;
	case KW_maximum_reuse:
		r->maximum_reuse = rad_value(F, t, 0, HUGE_VAL, true, "positive");
		*max_set = true;
		break;
	case KW_minimum_reuse:
		r->minimum_reuse = rad_value(F, t, 0, HUGE_VAL, false, "0 or more");
		*min_set = true;
		break;
	case KW_nearest_count:
		r->nearest_count = (int)rad_value(F, t, 1, 20, false, "from 1 to 20");
		if (rad_second(F) > 0)
			fail_at(F, tloc(t.t), "'nearest_count' with a second value (adaptive pretrace) is not supported by strahl");
		break;
	case KW_recursion_limit: r->recursion_limit = (int)rad_value(F, t, 1, 20, false, "from 1 to 20"); break;
	case KW_max_sample: r->max_sample = parse_float(F); break;
	case KW_adc_bailout: r->adc_bailout = rad_value(F, t, 0, HUGE_VAL, true, "positive"); break;
	case KW_normal: r->normal = fabs(parse_float(F)) >= 1; break;
	case KW_always_sample: r->always_sample = fabs(parse_float(F)) >= 1; break;
	case KW_media:
	case KW_subsurface:
		if (fabs(parse_float(F)) >= 1)
			fail_at(F, tloc(t.t), "'%s on' in radiosity is not supported by strahl", tok_text(t));
		break;
	case KW_load_file:
	case KW_save_file:
		(void)parse_string(F);
		warn_at(F, tloc(t.t), "radiosity '%s' is not modelled: ignored, as POV-Ray 3.7 ignores it in a scene",
			tok_text(t));
		break;
	default: fail_expected(F, t, "a radiosity item or '}'");
	}
}

/* radiosity { ... } of global_settings, after its '{' */
static void parse_radiosity_body(struct front *F, struct src_loc l)
{
	bool min_set = false, max_set = false;
	F->scene->radiosity.on = true;
	for (;;) {
		struct tv t = next(F);
		if (tpunct(t, '}'))
			break;
		rad_item(F, t, &min_set, &max_set);
	}
	rad_check_reuse(F, l, min_set, max_set);
}

void item_gs_photons(struct front *F, struct tv kw)
{
	if (tkw(kw) == KW_radiosity) {
		parse_radiosity_body(F, tloc(kw.t));
		return;
	}
	photons_global_body(F, tloc(kw.t));
}

/* ---- rainbow ---------------------------------------------------------------- */

static double rainbow_half_angle(struct front *F, struct tv kw)
{
	double v = parse_float(F);
	if (v < 0 || v > 360)
		fail_at(F, tloc(kw.t), "%s %g in a rainbow: it takes 0 to 360 degrees", tok_text(kw), v);
	return v * (M_PI / 360.0);
}

/* POV-Ray's parser's checks and post-processing (also on a copy of a
 * declared rainbow, as POV-Ray does them again there); a direction or up
 * vector is refused only when it is zero (POV-Ray: shorter than 1e-5) */
static void rainbow_finish(struct front *F, struct rainbow *r, bool arc, bool falloff)
{
	if (arc && !falloff)
		r->falloff_angle = r->arc_angle;
	if (r->arc_angle < r->falloff_angle)
		fail_at(F, r->loc, "the arc_angle of a rainbow is smaller than its falloff_angle");
	r->falloff_width = r->arc_angle - r->falloff_angle;
	if (v3_dot(r->antisolar, r->antisolar) == 0)
		fail_at(F, r->loc, "a rainbow's direction is zero (write 'direction <x, y, z>', away from the sun)");
	if (v3_dot(r->up, r->up) == 0)
		fail_at(F, r->loc, "a rainbow's up vector is zero");
	r->antisolar = v3_norm(r->antisolar);
	r->up = v3_norm(r->up);
	if (fabs(1.0 - fabs(v3_dot(r->up, r->antisolar))) < 1e-10) /* unit vectors: POV-Ray's bound */
		fail_at(F, r->loc, "a rainbow's up and direction vectors are parallel");
	r->right = v3_cross(r->up, r->antisolar);
	r->up = v3_norm(v3_cross(r->antisolar, r->right));
	r->right = v3_norm(r->right);
	r->angle = (r->angle - 0.5 * r->width) * (M_PI / 180.0);
	r->width *= M_PI / 180.0;
}

struct rainbow *parse_rainbow_body(struct front *F, struct src_loc l)
{
	struct rainbow *r = sa(F, sizeof *r);
	bool arc = false, falloff = false;
	struct tv t = next(F);
	if (t.val && t.val->k == V_RAINBOW) {
		*r = *(const struct rainbow *)t.val->p;
	} else {
		unget(F, t);
		r->distance = 1e7; /* POV-Ray's MAX_DISTANCE */
		r->arc_angle = r->falloff_angle = 180;
		r->up = v3(0, 1, 0);
		r->right = v3(1, 0, 0);
	}
	r->loc = l;
	for (;;) {
		t = next(F);
		if (tpunct(t, '}'))
			break;
		switch (tkw(t)) {
		case KW_angle: r->angle = parse_float(F); break;
		case KW_width: r->width = parse_float(F); break;
		case KW_distance: r->distance = parse_float(F); break;
		case KW_jitter: r->jitter = parse_float(F); break;
		case KW_direction: r->antisolar = parse_vector(F); break;
		case KW_up: r->up = parse_vector(F); break;
		case KW_falloff_angle: falloff = true; r->falloff_angle = rainbow_half_angle(F, t); break;
		case KW_arc_angle: arc = true; r->arc_angle = rainbow_half_angle(F, t); break;
		case KW_color_map: case KW_colour_map: {
			struct pigment *p = sa(F, sizeof *p);
			expect(F, '{', "after 'color_map'");
			p->kind = PAT_GRADIENT;
			p->loc = tloc(t.t);
			p->vector = v3(1, 0, 0);
			p->frequency = 1;
			p->wave = WAVE_RAMP;
			p->octaves = 6;
			p->omega = 0.5;
			p->lambda = 2;
			p->agate_turb = 1;
			p->map = parse_colour_map_body(F, tloc(t.t));
			r->pigment = p;
			break;
		}
		default:
			fail_expected(F, t, "a rainbow item or '}'");
		}
	}
	rainbow_finish(F, r, arc, falloff);
	return r;
}

void item_rainbow(struct front *F, struct tv kw)
{
	struct scene *sc = F->scene;
	struct rainbow *r = parse_rainbow_body(F, tloc(kw.t));
	struct rainbow *nr = sa(F, (sc->nrainbows + 1) * sizeof *nr);
	if (sc->nrainbows)
		memcpy(nr, sc->rainbows, sc->nrainbows * sizeof *nr);
	nr[sc->nrainbows++] = *r;
	sc->rainbows = nr;
}
