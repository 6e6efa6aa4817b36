/* declare.c - declarations: #declare / #local, #undef, arrays, and the
 * right-hand sides of declarations (parse_rvalue). */
#include <string.h>

#include "front/function.h"
#include "front/parse_int.h"

static struct array *parse_array(struct front *F, struct src_loc l);

void dir_declare(struct front *F, struct src_loc at, bool local)
{
	struct name *nm;
	const struct token *t = raw_peek_here(F);
	struct value *v;
	struct tv tv;
	int top;
	(void)at;
	if (is_word(t, KW_deprecated)) {
		raw_here(F);
		if (is_word(raw_peek_here(F), KW_once))
			raw_here(F);
		(void)parse_string(F);
	}
	t = raw_peek_here(F);
	if (t->kind == TK_WORD && t->u.name->kw < 0) {
		struct binding *b = bref(t->u.name->bind);
		if (b && b->val && b->val->k == V_MACRO)
			fail_at(F, tloc(t), "cannot redeclare macro '%s' as a value", t->u.name->s);
	}
	nm = raw_name(F, local ? "#local" : "#declare");
	t = raw_peek_here(F);
	if (is_punct(t, '[')) {
		struct binding *b = bref(nm->bind);
		struct value **slot;
		if (!b || !b->val || b->val->k != V_ARRAY)
			fail_at(F, tloc(t), "'%s' is not an array", nm->s);
		slot = array_slot(F, b->val->p, tloc(t));
		while (*slot && (*slot)->k == V_ARRAY && is_punct(raw_peek_here(F), '['))
			slot = array_slot(F, (*slot)->p, tloc(t)); /* M[i][j] of an array of arrays */
		t = raw_here(F);
		if (!is_punct(t, '='))
			fail_at(F, tloc(t), "expected '=' after the array element");
		v = parse_rvalue(F, tloc(t));
		*slot = v;
		tv = next(F);
		if (!is_punct(tv.t, ';')) {
			if (v->k == V_NUM && F->ev.version >= 350)
				fail_at(F, tloc(tv.t), "expected ';' after the value of '%s[...]'", nm->s);
			unget(F, tv);
		}
		return;
	}
	t = raw_here(F);
	if (!is_punct(t, '='))
		fail_at(F, tloc(t), "expected '=' after '%s %s'", local ? "#local" : "#declare", nm->s);
	/* the scope is the one the declaration is in: a macro called on the
	 * right (#local M = Matrix_Trans(...)) has not reached its #end when
	 * its value is complete */
	top = F->sc.nscopes - 1;
	F->decl.rv_scratch_ok = true;
	v = parse_rvalue(F, tloc(t));
	F->decl.rv_scratch_ok = false;
	if (v == &F->decl.rv_scratch) {
		/* a number: update the binding's own value in place when it has one
		 * (numeric values held by bindings are never shared), so a loop
		 * counter costs no memory per iteration */
		struct binding *b = bref(nm->bind);
		bool here = b && (!local || nm->bind->scope == F->sc.nscopes - 1);
		if (here && b->val && b->val->k == V_NUM) {
			struct src_loc keep = b->val->loc;
			*b->val = F->decl.rv_scratch;
			b->val->loc = keep;
			v = b->val;
		} else {
			v = val_new(F, V_NUM, F->decl.rv_scratch.loc);
			*v = F->decl.rv_scratch;
			if (local)
				declare_local(F, nm, v);
			else
				declare_global(F, nm, v);
		}
	} else if (local) {
		declare_local_in(F, nm, v, top);
	} else {
		declare_global(F, nm, v);
	}
	refresh_push(F, nm);
	tv = next(F);
	if (!is_punct(tv.t, ';')) {
		if (v->k == V_NUM && F->ev.version >= 350)
			fail_at(F, tloc(tv.t), "expected ';' after the value of '%s' (required for floats, vectors and colours)",
				nm->s);
		unget(F, tv);
	}
}

void dir_undef(struct front *F, struct src_loc at)
{
	struct name *nm = raw_name(F, "#undef");
	(void)at;
	if (!nm->bind) {
		warn_at(F, at, "'#undef %s': no such identifier", nm->s);
		return;
	}
	nm->bind = nm->bind->down;
	refresh_push(F, nm);
}

static bool is_unsup_rvalue(int kw)
{
	switch (kw) {
	case KW_material:
	case KW_pigment_map: case KW_normal_map: case KW_slope_map: case KW_texture_map:
	case KW_density_map: case KW_material_map: case KW_interior_texture:
		return true;
	default:
		return false;
	}
}

/* [i][j]... after an array name: the element's slot */
struct value **array_slot(struct front *F, struct array *a, struct src_loc l)
{
	size_t idx = 0;
	int d;
	for (d = 0; d < a->ndims; d++) {
		double i;
		struct src_loc il;
		const struct token *t = raw_here(F);
		if (!is_punct(t, '['))
			fail_at(F, tloc(t), "expected '[' : the array has %d dimensions", a->ndims);
		il = tloc(peek(F).t);
		i = parse_float(F);
		expect(F, ']', "after the subscript");
		if (!(i >= 0 && i < (double)a->dims[d]))
			fail_at(F, il, "array subscript %g out of range (0..%zu)", i, a->dims[d] - 1);
		idx = idx * a->dims[d] + (size_t)i;
	}
	(void)l;
	return &a->e[idx];
}

static void array_init(struct front *F, struct array *a, int d, size_t base, size_t stride)
{
	size_t i;
	expect(F, '{', "to start the array elements");
	for (i = 0; i < a->dims[d]; i++) {
		if (d + 1 == a->ndims)
			a->e[base + i] = parse_rvalue(F, tloc(peek(F).t));
		else
			array_init(F, a, d + 1, base + i * (stride / a->dims[d]) * 1, stride / a->dims[d]);
		optional_comma(F); /* POV-Ray reads "{ 1 2 3 }" and "{ 1, 2, 3, }" */
	}
	expect(F, '}', "after the last array element");
}

/* array [N] {[M]} [ { elements } ] after the keyword */
static struct array *parse_array(struct front *F, struct src_loc l)
{
	struct array *a = fa(F, sizeof *a);
	size_t n = 1;
	for (;;) {
		/* the look past "]" leaves a directive for later: it may use
		 * the array, which is bound only when this is done */
		struct tv t = a->ndims ? peek_nodir(F) : peek(F);
		struct src_loc dl;
		double d;
		if (!tpunct(t, '['))
			break;
		next(F);
		if (a->ndims == 5)
			fail_at(F, tloc(t.t), "arrays have at most 5 dimensions");
		dl = tloc(peek(F).t);
		d = parse_float(F);
		expect(F, ']', "after the array size");
		if (!(d >= 1) || d > 1e8 || n * (size_t)d > 100000000)
			fail_at(F, dl, "bad array size %g", d);
		a->dims[a->ndims++] = (size_t)d;
		n *= (size_t)d;
	}
	if (!a->ndims)
		fail_at(F, l, "expected '[' and a size after 'array'");
	a->n = n;
	a->e = fa(F, n * sizeof *a->e);
	if (tpunct(peek_nodir(F), '{'))
		array_init(F, a, 0, 0, n);
	return a;
}

/* ---- right-hand sides: one function per kind of value ------------------ */

static struct value *rv_colour(struct front *F, struct tv t, struct src_loc l)
{
	struct colour c;
	struct value *v;
	unget(F, t);
	c = parse_colour(F, false);
	v = val_new(F, V_NUM, l);
	v->n = 5;
	v->v[0] = c.r; v->v[1] = c.g; v->v[2] = c.b; v->v[3] = c.f; v->v[4] = c.t;
	return v;
}

/* a number; one declared in place (dir_declare) goes to F->decl.rv_scratch */
static struct value *rv_number(struct front *F, struct tv t, struct src_loc l)
{
	int terms = 1;
	struct num r;
	struct value *v;
	bool scratch = F->decl.rv_scratch_ok;
	F->decl.rv_scratch_ok = false;
	unget(F, t);
	r = parse_sum(F, &terms);
	if (scratch) {
		v = &F->decl.rv_scratch;
		memset(v, 0, sizeof *v);
		v->k = V_NUM;
		v->loc = l;
	} else {
		v = val_new(F, V_NUM, l);
	}
	v->n = r.n;
	memcpy(v->v, r.v, sizeof r.v);
	return v;
}

/* an identifier: its value (objects and arrays copied) */
static struct value *rv_ident(struct front *F, struct tv t, struct src_loc l)
{
	struct value *v;
	if (!t.val) {
		diag_msg(&F->err.diag, DIAG_ERROR, l, "undeclared identifier '%s'", t.t->u.name->s);
		suggest(F, t);
		context_notes(F);
		check_error_limit(F);
		longjmp(*F->err.recover, 2);
	}
	if (t.val->k == V_OBJ) {
		v = val_new(F, V_OBJ, l);
		v->p = objv_copy(F, t.val->p);
		v->unsup = t.val->unsup;
		return v;
	}
	if (t.val->k == V_UNSUP && tpunct(peek(F), '(')) /* a call: S(0.5) of a spline */
		fail_expected(F, t, "a value to declare");
	if (t.val->k == V_ARRAY) {
		/* arrays are copied: elements of the copy are assigned apart */
		const struct array *src = t.val->p;
		struct array *a = fa(F, sizeof *a);
		*a = *src;
		a->e = fa(F, (a->n + 1) * sizeof *a->e);
		memcpy(a->e, src->e, a->n * sizeof *a->e);
		v = val_new(F, V_ARRAY, l);
		v->p = a;
		return v;
	}
	return t.val;
}

/* The item bodies a declaration can hold: KEYWORD { body } */
static void *rv_texture(struct front *F, const struct unsup **u, struct src_loc l)
{
	struct texture *tx = parse_texture_body(F, u, l);
	for (;;) {
		/* texture { } texture { }: layered */
		struct tv n2 = peek_nodir(F);
		if (tkw(n2) != KW_texture)
			break;
		next(F);
		expect(F, '{', "after 'texture'");
		tx = tex_stack(F, parse_texture_body(F, u, tloc(n2.t)), tx);
	}
	return tx;
}
static void *rv_pigment(struct front *F, const struct unsup **u, struct src_loc l)
{
	return parse_pigment_body(F, F->def.pig, u, l);
}
static void *rv_finish(struct front *F, const struct unsup **u, struct src_loc l)
{
	(void)l;
	return parse_finish_body(F, F->def.fin, u);
}
static void *rv_normal(struct front *F, const struct unsup **u, struct src_loc l)
{
	return parse_normal_body(F, NULL, u, l);
}
static void *rv_interior(struct front *F, const struct unsup **u, struct src_loc l)
{
	(void)l;
	return parse_interior_body(F, NULL, u);
}
static void *rv_camera(struct front *F, const struct unsup **u, struct src_loc l)
{
	(void)u;
	return parse_camera_body(F, l);
}
static void *rv_sky_sphere(struct front *F, const struct unsup **u, struct src_loc l)
{
	return parse_sky_sphere_body(F, l, u);
}
static void *rv_fog(struct front *F, const struct unsup **u, struct src_loc l)
{
	(void)u;
	return parse_fog_body(F, l);
}
static void *rv_rainbow(struct front *F, const struct unsup **u, struct src_loc l)
{
	(void)u;
	return parse_rainbow_body(F, l);
}
static void *rv_colour_map(struct front *F, const struct unsup **u, struct src_loc l)
{
	(void)u;
	return parse_colour_map_body(F, l);
}
static void *rv_material(struct front *F, const struct unsup **u, struct src_loc l)
{
	struct material *m = fa(F, sizeof *m);
	(void)l;
	parse_material_body(F, m, NULL, u);
	return m;
}

static void *rv_spline(struct front *F, const struct unsup **u, struct src_loc l)
{
	(void)u;
	return parse_spline_body(F, l);
}

static void *rv_media(struct front *F, const struct unsup **u, struct src_loc l)
{
	return parse_media_body(F, l, u);
}
static void *rv_density(struct front *F, const struct unsup **u, struct src_loc l)
{
	return parse_density_body(F, l, u);
}

static const struct rv_body {
	int kw;
	enum vkind k;
	const char *after;      /* for "expected '{' after ..." */
	void *(*body)(struct front *F, const struct unsup **u, struct src_loc l);
} rv_bodies[] = {
	{ KW_texture, V_TEX, "after 'texture'", rv_texture },
	{ KW_pigment, V_PIG, "after 'pigment'", rv_pigment },
	{ KW_finish, V_FIN, "after 'finish'", rv_finish },
	{ KW_normal, V_NRM, "after 'normal'", rv_normal },
	{ KW_interior, V_INT, "after 'interior'", rv_interior },
	{ KW_camera, V_CAM, "after 'camera'", rv_camera },
	{ KW_sky_sphere, V_SKY, "after 'sky_sphere'", rv_sky_sphere },
	{ KW_fog, V_FOG, "after 'fog'", rv_fog },
	{ KW_rainbow, V_RAINBOW, "after 'rainbow'", rv_rainbow },
	{ KW_color_map, V_CMAP, "after 'color_map'", rv_colour_map },
	{ KW_colour_map, V_CMAP, "after 'color_map'", rv_colour_map },
	{ KW_material, V_MAT, "after 'material'", rv_material },
	{ KW_spline, V_SPLINE, "after 'spline'", rv_spline },
	{ KW_media, V_MEDIA, "after 'media'", rv_media },
	{ KW_density, V_PIG, "after 'density'", rv_density }, /* a density is a pigment */
};

/* KEYWORD { body } of rv_bodies; NULL when kw is none of them */
static struct value *rv_item(struct front *F, int kw, struct src_loc l)
{
	for (size_t i = 0; i < sizeof rv_bodies / sizeof rv_bodies[0]; i++) {
		const struct rv_body *b = &rv_bodies[i];
		const struct unsup *u = NULL;
		struct value *v;
		if (b->kw != kw)
			continue;
		expect(F, '{', b->after);
		v = val_new(F, b->k, l);
		v->p = b->body(F, &u, l);
		v->unsup = u;
		return v;
	}
	return NULL;
}

/* skips the balanced open..close group that t opens (t is open) */
static void rv_skip_group(struct front *F, int open, int close)
{
	int d = 1;
	while (d) {
		struct tv x = next(F);
		if (x.t->kind == TK_EOF)
			fail_expected(F, x, close == ')' ? "')'" : "']'");
		if (tpunct(x, open)) d++;
		else if (tpunct(x, close)) d--;
	}
}

/* a feature strahl does not model: KEYWORD [( ... )] [[ ... ]]... [{ ... }],
 * carried as a V_UNSUP value until it is used */
static struct value *rv_unsup(struct front *F, struct tv t, struct src_loc l)
{
	struct unsup *u = fa(F, sizeof *u);
	struct value *v;
	struct tv n2;
	u->what = t.t->u.name->s;
	u->loc = l;
	n2 = next(F);
	if (tpunct(n2, '(')) {
		rv_skip_group(F, '(', ')');
		n2 = next(F);
	}
	while (tpunct(n2, '[')) {
		rv_skip_group(F, '[', ']');
		n2 = next(F);
	}
	if (tpunct(n2, '{'))
		skip_rest(F);
	else
		unget(F, n2);
	v = val_new(F, V_UNSUP, l);
	v->unsup = u;
	return v;
}

struct value *parse_rvalue(struct front *F, struct src_loc at)
{
	struct tv t = next(F);
	bool num = is_num_start(t);
	int kw = tkw(t);
	struct src_loc l = tloc(t.t);
	struct value *v;
	struct objv *o;
	(void)at;
	if (!num || is_colour_kw(kw))
		F->decl.rv_scratch_ok = false;
	if (is_colour_kw(kw))
		return rv_colour(F, t, l);
	if (num && t.val && t.val->k == V_SPLINE && !tpunct(peek_nodir(F), '('))
		return rv_ident(F, t, l); /* a copy of the spline */
	if (t.val && t.val->k == V_FN && !tpunct(peek(F), '('))
		return t.val; /* #declare G = F: the same function */
	if (num)
		return rv_number(F, t, l);
	if (is_string_start(t)) {
		unget(F, t);
		v = val_new(F, V_STR, l);
		v->s = parse_string(F);
		return v;
	}
	if (t.t->kind == TK_WORD && kw < 0)
		return rv_ident(F, t, l);
	if ((v = rv_item(F, kw, l)) != NULL)
		return v;
	if (kw == KW_transform) {
		struct xform *x = fa(F, sizeof *x);
		(void)parse_transform_item(F, t, x);
		v = val_new(F, V_XF, l);
		v->p = x;
		return v;
	}
	if (kw == KW_function) {
		const char *refused = NULL;
		void *code = parse_function(F, l, true, NULL, &refused);
		if (!code) {
			struct unsup *u = fa(F, sizeof *u);
			u->what = refused;
			u->loc = l;
			v = val_new(F, V_UNSUP, l);
			v->unsup = u;
			return v;
		}
		v = val_new(F, V_FN, l);
		v->p = code;
		return v;
	}
	if (kw == KW_array) {
		v = val_new(F, V_ARRAY, l);
		v->p = parse_array(F, l);
		return v;
	}
	if (is_unsup_rvalue(kw))
		return rv_unsup(F, t, l);
	o = parse_object(F, t);
	if (o) {
		v = val_new(F, V_OBJ, l);
		v->p = o;
		v->unsup = o->unsup;
		return v;
	}
	fail_expected(F, t, "a value to declare");
}
