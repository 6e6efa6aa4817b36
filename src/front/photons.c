/* photons.c - photons { } in global_settings, objects and lights (POV-Ray
 * 3.7's photon mapping: POVRAY_FACTS, its parser's defaults and checks);
 * and, once the scene is read, the targets numbered and the flags of a
 * CSG pushed down to its members as POV-Ray's post-processing does. */
#include <math.h>
#include <string.h>

#include "front/parse_int.h"

static void ph_defaults(struct photon_settings *p)
{
	memset(p, 0, sizeof *p);
	p->on = true;
	p->spacing = 1;
	p->gather_min = 20;
	p->gather_max = 100;
	p->jitter = 0.4;
	p->max_trace_level = -1;
	p->adc_bailout = -1;
	p->autostop = 0.5;
	p->expand_tol = 0.2;
	p->expand_min = 35;
	p->radius = -1;
	p->radius_mult = 1;
	p->media_factor = 1;
	p->media_radius = -1;
	p->media_radius_mult = 1;
}

/* an optional ', V' (POV-Ray's Parse_Comma then Allow_Float) */
static bool ph_more(struct front *F, double *v)
{
	if (tpunct(peek(F), ','))
		(void)next(F);
	if (!is_num_start(peek(F)))
		return false;
	*v = parse_float(F);
	return true;
}

static void ph_file(struct front *F, struct tv t)
{
	(void)parse_string(F);
	if (tkw(t) == KW_load_file)
		fail_at(F, tloc(t.t), "photons 'load_file' is not supported by strahl (the photon map is always shot anew)");
	warn_at(F, tloc(t.t), "photons 'save_file' is not modelled: no file is written (the picture is the same)");
}

/* a count of the photons block as an int, clamped: a float past INT_MAX
 * made the conversion undefined (fuzz finding) */
static int ph_int(struct front *F)
{
	return (int)dclamp(parse_float(F), -1e9, 1e9);
}

/* an on/off value: what its integer part says (no conversion to int) */
static bool ph_bool(struct front *F)
{
	return fabs(parse_float(F)) >= 1;
}

static void ph_item(struct front *F, struct photon_settings *p, struct tv t)
{
	double v;
	switch (tkw(t)) {
	case KW_spacing: p->spacing = parse_float(F); break;
	case KW_count: p->count = ph_int(F); break;
	case KW_gather:
		p->gather_min = ph_int(F);
		optional_comma(F);
		v = parse_float(F);
		if (v > 1000000)
			fail_at(F, tloc(t.t), "photons gather: the maximum %g is above strahl's limit of 1,000,000 photons "
				"a gather", v);
		p->gather_max = (int)dclamp(v, -1e9, 1e9);
		break;
	case KW_jitter: p->jitter = parse_float(F); break;
	case KW_autostop: p->autostop = parse_float(F); break;
	case KW_adc_bailout: p->adc_bailout = parse_float(F); break;
	case KW_max_trace_level: p->max_trace_level = ph_int(F); break;
	case KW_expand_thresholds:
		p->expand_tol = parse_float(F);
		optional_comma(F);
		p->expand_min = ph_int(F);
		if (p->expand_tol < 0) {
			warn_at(F, tloc(t.t), "expand_thresholds' first value must be at least 0: 0 is used");
			p->expand_tol = 0;
		}
		if (p->expand_min < 0) {
			warn_at(F, tloc(t.t), "expand_thresholds' second value must be at least 0: 0 is used");
			p->expand_min = 0;
		}
		break;
	case KW_radius:
		/* surface radius and multiplier, then media's */
		p->radius = is_num_start(peek(F)) ? parse_float(F) : -1;
		if (ph_more(F, &v))
			p->radius_mult = v;
		if (ph_more(F, &v))
			p->media_radius = v;
		if (ph_more(F, &v))
			p->media_radius_mult = v;
		break;
	case KW_media:
		/* the most steps of a photon's path through media, the spacing factor */
		v = parse_float(F);
		if (v < 0)
			fail_at(F, tloc(t.t), "photons media: the number of steps must not be negative");
		p->media_steps = v > 1e6 ? 1000000 : (int)v;
		p->media_factor = 1;
		if (ph_more(F, &v)) {
			if (!(v > 0))
				fail_at(F, tloc(t.t), "photons media: the spacing factor must be greater than zero");
			p->media_factor = v;
		}
		break;
	case KW_load_file:
	case KW_save_file: ph_file(F, t); break;
	default: fail_expected(F, t, "a photons item or '}'");
	}
}

/* global_settings { photons { ... } } after its '{', through '}' */
void photons_global_body(struct front *F, struct src_loc l)
{
	struct photon_settings *p = &F->scene->photons;
	ph_defaults(p);
	for (;;) {
		struct tv t = next(F);
		if (tpunct(t, '}'))
			break;
		ph_item(F, p, t);
	}
	if (p->gather_max <= 0) {
		p->on = false; /* POV-Ray: a gather maximum of 0 means no photons */
		return;
	}
	if (p->gather_min < 0)
		fail_at(F, l, "photons gather: the minimum must not be negative");
	if (p->gather_min > p->gather_max)
		fail_at(F, l, "photons gather: the minimum must be less than the maximum");

	if (p->count <= 0 && !(p->spacing > 0))
		warn_at(F, l, "photons spacing %g is not positive: no photons are shot (as in POV-Ray)", p->spacing);
}

/* POV-Ray's CheckPassThru: pass_through and refraction exclude each other
 * on a target; the one set last gives way as POV-Ray's does */
static void ph_pass_check(struct front *F, struct scene_object *o, unsigned set, struct src_loc l)
{
	unsigned f = o->flags;
	if (!(f & OBJ_PH_PASS) || !(f & OBJ_PH_TARGET) || (f & OBJ_PH_RFR_OFF))
		return;
	bool off_pass = set == OBJ_PH_RFR_ON || (set == OBJ_PH_TARGET && (f & OBJ_PH_RFR_ON));
	if (off_pass) {
		warn_at(F, l, "pass_through cannot go with refraction on a photon target: pass_through is turned off");
		o->flags &= ~(unsigned)OBJ_PH_PASS;
	} else {
		warn_at(F, l, "pass_through cannot go with refraction on a photon target: refraction is turned off");
		o->flags = (o->flags | OBJ_PH_RFR_OFF) & ~(unsigned)OBJ_PH_RFR_ON;
	}
}

static unsigned ph_onoff(unsigned flags, unsigned on, unsigned off, bool v)
{
	return v ? (flags | on) & ~off : (flags | off) & ~on;
}

/* an object's photons { ... } after its '{', through '}' */
void photons_object_body(struct front *F, struct scene_object *o)
{
	struct scene_object dummy;
	memset(&dummy, 0, sizeof dummy);
	if (!o)
		o = &dummy;
	for (;;) {
		struct tv t = next(F);
		if (tpunct(t, '}'))
			break;
		struct src_loc l = tloc(t.t);
		switch (tkw(t)) {
		case KW_target: {
			double d = is_num_start(peek(F)) ? parse_float(F) : 1;
			o->ph_density = (float)d;
			if (d > 0) {
				o->flags |= OBJ_PH_TARGET;
				ph_pass_check(F, o, OBJ_PH_TARGET, l);
			} else {
				o->flags &= ~(unsigned)OBJ_PH_TARGET;
			}
			break;
		}
		case KW_refraction: {
			bool v = ph_bool(F);
			o->flags = ph_onoff(o->flags, OBJ_PH_RFR_ON, OBJ_PH_RFR_OFF, v);
			if (v)
				ph_pass_check(F, o, OBJ_PH_RFR_ON, l);
			break;
		}
		case KW_reflection:
			o->flags = ph_onoff(o->flags, OBJ_PH_RFL_ON, OBJ_PH_RFL_OFF, ph_bool(F));
			break;
		case KW_pass_through: {
			bool v = is_num_start(peek(F)) ? ph_bool(F) : true;
			if (v) {
				o->flags |= OBJ_PH_PASS;
				ph_pass_check(F, o, OBJ_PH_PASS, l);
			} else {
				o->flags &= ~(unsigned)OBJ_PH_PASS;
			}
			break;
		}
		case KW_collect:
			if (opt_bool(F))
				o->flags &= ~(unsigned)OBJ_PH_NO_COLLECT;
			else
				o->flags |= OBJ_PH_NO_COLLECT;
			break;
		default: fail_expected(F, t, "target, refraction, reflection, pass_through, collect or '}'");
		}
	}
}

/* a light's photons { ... } after its '{', through '}' */
void photons_light_body(struct front *F, struct light *L)
{
	for (;;) {
		struct tv t = next(F);
		if (tpunct(t, '}'))
			break;
		switch (tkw(t)) {
		case KW_refraction:
			L->ph_flags = ph_onoff(L->ph_flags, OBJ_PH_RFR_ON, OBJ_PH_RFR_OFF, ph_bool(F));
			break;
		case KW_reflection:
			L->ph_flags = ph_onoff(L->ph_flags, OBJ_PH_RFL_ON, OBJ_PH_RFL_OFF, ph_bool(F));
			break;
		case KW_area_light: L->ph_area_light = true; break;
		default: fail_expected(F, t, "refraction, reflection, area_light or '}'");
		}
	}
}

/* POV-Ray's promotion of a CSG's photon flags to its members: the parent's
 * setting wins where it has one */
static unsigned ph_promote(unsigned child, unsigned parent)
{
	unsigned c = child;
	if (parent & OBJ_PH_TARGET)
		c = (c & ~((unsigned)OBJ_PH_ID_MAX << OBJ_PH_ID_SHIFT)) | OBJ_PH_TARGET |
		    (parent & ((unsigned)OBJ_PH_ID_MAX << OBJ_PH_ID_SHIFT));
	if (parent & OBJ_PH_PASS)
		c |= OBJ_PH_PASS;
	if (parent & OBJ_PH_RFL_ON)
		c = (c | OBJ_PH_RFL_ON) & ~(unsigned)OBJ_PH_RFL_OFF;
	else if (parent & OBJ_PH_RFL_OFF)
		c = (c | OBJ_PH_RFL_OFF) & ~(unsigned)OBJ_PH_RFL_ON;
	if (parent & OBJ_PH_RFR_ON)
		c = (c | OBJ_PH_RFR_ON) & ~(unsigned)OBJ_PH_RFR_OFF;
	else if (parent & OBJ_PH_RFR_OFF)
		c = (c | OBJ_PH_RFR_OFF) & ~(unsigned)OBJ_PH_RFR_ON;
	if (parent & OBJ_PH_NO_COLLECT)
		c |= OBJ_PH_NO_COLLECT;
	return c;
}

/* a photon target's number in o and every member below it, and the
 * flags pushed down (the recursion is as deep as the scene's CSG, which
 * the front end's nesting limit bounds) */
static void ph_walk(struct scene_object *o, unsigned *next_id, bool under_target)
{
	if (!under_target && (o->flags & OBJ_PH_TARGET)) {
		unsigned id = *next_id <= OBJ_PH_ID_MAX ? (*next_id)++ : OBJ_PH_ID_MAX;
		o->flags = (o->flags & ~((unsigned)OBJ_PH_ID_MAX << OBJ_PH_ID_SHIFT)) | (id << OBJ_PH_ID_SHIFT);
		under_target = true;
	}
	if (o->kind < SHAPE_UNION)
		return;
	for (size_t i = 0; i < o->u.csg.n; i++) {
		struct scene_object *k = o->u.csg.children[i];
		k->flags = ph_promote(k->flags, o->flags);
		if (o->flags & OBJ_PH_TARGET)
			k->ph_density = o->ph_density;
		ph_walk(k, next_id, under_target);
	}
}

void photons_scene_finish(struct scene *s)
{
	unsigned next_id = 1;
	if (!s->photons.on)
		return;
	for (size_t i = 0; i < s->nobjects; i++)
		ph_walk(s->objects[i], &next_id, false);
}
