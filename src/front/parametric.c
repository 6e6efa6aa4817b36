/* parametric.c - the head of parametric { } as POV-Ray 3.7 reads it:
 *   parametric { function { X } [,] function { Y } [,] function { Z }
 *                <u1, v1> [,] <u2, v2>
 *                [contained_by { box { A, B } | sphere { C, R } }]
 *                [max_gradient G] [accuracy A] [precompute D [, x] [, y] [, z]] ... }
 * the functions of u and v (x/u and y/v name them); the (u, v) corners
 * swapped into order; precompute's bounds made here, over POV-Ray's tree
 * of the (u, v) rectangle, as POV-Ray makes them while it parses. */
#include <string.h>

#include "front/function.h"
#include "front/parse_int.h"

/* contained_by { box { a, b } | sphere { c, r } } */
static void container(struct front *F, struct param_params *p)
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
	expect(F, '}', "after the container of the parametric");
}

struct pre_ctx {
	struct front *F;
	const struct fn_code *f;
	int gen;
};

static double pre_at(const void *user, double u, double v)
{
	const struct pre_ctx *c = user;
	double a[3] = { u, v, 0 }, out[5] = { 0, 0, 0, 0, 0 };
	if (c->f->noise || c->f->has_pig || c->f->pig) {
		c->F->opts->query.function(c->F->opts->query.user, c->F->scene, c->f, c->gen, a, out);
		return out[0];
	}
	return fn_eval(c->f, a, NULL);
}

/* node k of the tree over [u0,u1] x [v0,v1]: its leaves evaluated, the
 * others the union of their halves' bounds (POV-Ray's Precomp_Par_Int) */
static void pre_node(const struct param_params *p, struct pre_ctx *c, double **lo, double **hi, int k, int last,
		     double u0, double v0, double u1, double v1)
{
	int j;
	if (k >= last) {
		for (j = 0; j < 3; j++)
			if (p->pre_flags & (1 << j)) {
				c->f = p->fn[j];
				fn_uv_bounds(pre_at, c, p->accuracy, u0, v0, u1, v1, p->max_gradient, &lo[j][k], &hi[j][k]);
			}
		return;
	}
	if (u1 - u0 < v1 - v0) {
		pre_node(p, c, lo, hi, 2 * k, last, u0, v0, u1, (v0 + v1) / 2.0);
		pre_node(p, c, lo, hi, 2 * k + 1, last, u0, (v0 + v1) / 2.0, u1, v1);
	} else {
		pre_node(p, c, lo, hi, 2 * k, last, u0, v0, (u0 + u1) / 2.0, v1);
		pre_node(p, c, lo, hi, 2 * k + 1, last, (u0 + u1) / 2.0, v0, u1, v1);
	}
	for (j = 0; j < 3; j++)
		if (p->pre_flags & (1 << j)) {
			hi[j][k] = hi[j][2 * k] > hi[j][2 * k + 1] ? hi[j][2 * k] : hi[j][2 * k + 1];
			lo[j][k] = lo[j][2 * k] < lo[j][2 * k + 1] ? lo[j][2 * k] : lo[j][2 * k + 1];
		}
}

static void precompute(struct front *F, struct param_params *p, struct src_loc l)
{
	struct pre_ctx c;
	double *lo[3] = { NULL, NULL, NULL }, *hi[3] = { NULL, NULL, NULL };
	size_t n = (size_t)1 << p->pre_depth;
	int j;
	for (j = 0; j < 3; j++) {
		const struct fn_code *f = p->fn[j];
		if (!(p->pre_flags & (1 << j)))
			continue;
		if ((f->noise || f->has_pig || f->pig) && !F->opts->query.function)
			fail_at(F, l, "precompute of a function that needs the tracer (noise, pigment or pattern "
				"functions) is not supported here");
		lo[j] = sa(F, n * sizeof *lo[j]);
		hi[j] = sa(F, n * sizeof *hi[j]);
		memset(lo[j], 0, n * sizeof *lo[j]);
		memset(hi[j], 0, n * sizeof *hi[j]);
	}
	c.F = F;
	c.f = NULL;
	c.gen = front_noise_gen(F);
	pre_node(p, &c, lo, hi, 1, 1 << (p->pre_depth - 1), p->umin, p->vmin, p->umax, p->vmax);
	for (j = 0; j < 3; j++) {
		p->pre_lo[j] = lo[j];
		p->pre_hi[j] = hi[j];
	}
}

/* precompute D [,] [x] [,] [y] [,] [z] */
static void parse_precompute(struct front *F, struct param_params *p)
{
	struct src_loc l = tloc(peek(F).t);
	double d = parse_float(F);
	int axis;
	if (!(d >= 1) || d >= 21)
		fail_at(F, l, "precompute: invalid depth %g (1 to 20)", d);
	p->pre_depth = (int)d;
	for (axis = 0; axis < 3; axis++) {
		optional_comma(F);
		if (tkw(peek(F)) == (axis == 0 ? KW_x : axis == 1 ? KW_y : KW_z)) {
			next(F);
			p->pre_flags |= 1 << axis;
		}
	}
}

static const struct fn_code *uv_function(struct front *F, int which)
{
	static const char *const what[3] = { "'function' (the parametric's x)", "'function' (the parametric's y)",
					     "'function' (the parametric's z)" };
	const char *refused = NULL;
	struct tv t = next(F);
	struct fn_code *f;
	if (tkw(t) != KW_function)
		fail_expected(F, t, what[which]);
	f = parse_function(F, tloc(t.t), false, NULL, &refused);
	if (!f)
		fail_at(F, tloc(t.t), "'%s' is not supported by strahl", refused ? refused : "this function");
	return f;
}

void parse_parametric(struct front *F, struct scene_object *o, struct src_loc l)
{
	struct param_params *p = sa(F, sizeof *p);
	struct src_loc pl = l;
	double t;
	vec3 a, b;
	int i;
	memset(p, 0, sizeof *p);
	p->lo = v3(-1, -1, -1);
	p->hi = v3(1, 1, 1);
	p->accuracy = 0.001;
	p->max_gradient = 1;
	for (i = 0; i < 3; i++) {
		p->fn[i] = uv_function(F, i);
		optional_comma(F);
	}
	a = parse_vector(F);
	optional_comma(F);
	b = parse_vector(F);
	p->umin = a.x;
	p->vmin = a.y;
	p->umax = b.x;
	p->vmax = b.y;
	if (p->umin > p->umax) {
		t = p->umin;
		p->umin = p->umax;
		p->umax = t;
	}
	if (p->vmin > p->vmax) {
		t = p->vmin;
		p->vmin = p->vmax;
		p->vmax = t;
	}
	for (;;) {
		struct tv k = next(F);
		switch (tkw(k)) {
		case KW_contained_by: container(F, p); break;
		case KW_accuracy: p->accuracy = parse_float(F); break;
		case KW_max_gradient: p->max_gradient = parse_float(F); break;
		case KW_precompute:
			pl = tloc(k.t);
			parse_precompute(F, p);
			break;
		default:
			unget(F, k);
			if (!(p->accuracy > 0))
				fail_at(F, l, "parametric 'accuracy' must be positive");
			if (!(p->max_gradient > 0))
				fail_at(F, l, "parametric 'max_gradient' must be positive");
			if (p->pre_flags)
				precompute(F, p, pl);
			o->u.param = p;
			return;
		}
	}
}
