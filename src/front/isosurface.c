/* isosurface.c - the head of isosurface { }: its function and the items
 * POV-Ray 3.7 reads before the object modifiers (contained_by, threshold,
 * accuracy, max_gradient, max_trace, evaluate, open, all_intersections),
 * with its defaults and its warnings for values it replaces. */
#include <string.h>

#include "front/function.h"
#include "front/parse_int.h"

/* contained_by { box { a, b } | sphere { c, r } } */
static void container(struct front *F, struct iso_params *p)
{
	struct tv t;
	expect(F, '{', "after 'contained_by'");
	t = next(F);
	if (tkw(t) == KW_box) {
		vec3 a, b;
		expect(F, '{', "after 'box'");
		a = parse_vector(F);
		optional_comma(F);
		b = parse_vector(F);
		expect(F, '}', "after the corners of the box");
		p->sphere = false;
		p->lo = v3(a.x < b.x ? a.x : b.x, a.y < b.y ? a.y : b.y, a.z < b.z ? a.z : b.z);
		p->hi = v3(a.x < b.x ? b.x : a.x, a.y < b.y ? b.y : a.y, a.z < b.z ? b.z : a.z);
	} else if (tkw(t) == KW_sphere) {
		expect(F, '{', "after 'sphere'");
		p->centre = parse_vector(F);
		optional_comma(F);
		p->radius = parse_float(F);
		expect(F, '}', "after the radius of the sphere");
		p->sphere = true;
	} else {
		unget(F, t);
	}
	expect(F, '}', "after the container of the isosurface");
}

static void check_values(struct front *F, struct iso_params *p, struct src_loc l)
{
	if (p->accuracy <= 0.0) {
		warn_at(F, l, "isosurface 'accuracy' is not positive: using 0.001 (the default)");
		p->accuracy = 0.001;
	}
	if (p->max_gradient <= 0.0) {
		warn_at(F, l, "isosurface 'max_gradient' is not positive: using 1.1 (the default)");
		p->max_gradient = 1.1;
	}
	if (p->max_trace > ISO_MAX_TRACE) {
		warn_at(F, l, "isosurface 'max_trace' exceeds the maximum of %d: using %d", ISO_MAX_TRACE,
			ISO_MAX_TRACE);
		p->max_trace = ISO_MAX_TRACE;
	}
	if (p->max_trace < 1) {
		warn_at(F, l, "isosurface 'max_trace' is not positive: using 1 (the default)");
		p->max_trace = 1;
	}
}

void parse_isosurface(struct front *F, struct scene_object *o, struct src_loc l)
{
	struct iso_params *p = sa(F, sizeof *p);
	struct tv t = next(F);
	const char *refused = NULL;
	memset(p, 0, sizeof *p);
	p->lo = v3(-1, -1, -1);
	p->hi = v3(1, 1, 1);
	p->accuracy = 0.001;
	p->max_gradient = 1.1;
	p->closed = true;
	p->max_trace = 1;
	p->found = sa(F, sizeof *p->found);
	*p->found = 0.0;
	if (tkw(t) != KW_function)
		fail_expected(F, t, "'function' (the isosurface's function)");
	p->fn = parse_function(F, tloc(t.t), false, NULL, &refused);
	for (;;) {
		struct tv k = next(F);
		double v;
		switch (tkw(k)) {
		case KW_contained_by: container(F, p); break;
		case KW_threshold: p->threshold = parse_float(F); break;
		case KW_accuracy: p->accuracy = parse_float(F); break;
		case KW_max_gradient: p->max_gradient = parse_float(F); break;
		case KW_max_trace:
			v = parse_float(F);
			p->max_trace = v >= 32767.0 ? 32767 : v <= -32768.0 ? -32768 : (int)(short)v;
			break;
		case KW_evaluate:
			p->eval = true;
			p->ev[0] = parse_float(F);
			optional_comma(F);
			p->ev[1] = parse_float(F);
			optional_comma(F);
			p->ev[2] = parse_float(F);
			break;
		case KW_open: p->closed = false; break;
		case KW_all_intersections: p->max_trace = ISO_MAX_TRACE; break;
		default:
			unget(F, k);
			check_values(F, p, l);
			p->owner = o;
			o->u.iso = p;
			return;
		}
	}
}
