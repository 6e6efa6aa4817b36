/* function.c - user functions: function [(params)] { expression }, read
 * from the token stream and compiled straight into the stack code of
 * src/math/fnvm.h, and their calls F(a, b, c) from ordinary expressions.
 *
 * The expression language is POV-Ray 3.7's for functions, not the SDL's:
 * | & (lowest), comparisons, + -, * /, unary - +, primaries; no '!' and
 * no ?:, select() instead; declared floats are constants taken when the
 * function is read; x/u, y/v and z name the parameters called so (0 when
 * there is none); sum(i, a, b, expr) and prod(...) loop over i.  Vector
 * functions (pigment, pattern, transform, spline), the parser's strings
 * and member access after a call are refused by name.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "front/function.h"
#include "front/parse_int.h"
#include "math/fnvm.h"
#include "math/xform.h"

#define FN_MAX_LOCALS 8

struct fnc {
	struct front *F;
	struct fn_ins *ins;
	int n, cap;
	int sp, maxsp;           /* the stack depth now and at most */
	int callneed;            /* the most a call takes above the frame */
	int np;
	const char *pname[FN_MAX_PARAMS];
	int nvars;               /* params, locals, hidden loop ends */
	int nloc;
	const char *lname[FN_MAX_LOCALS];
	int lslot[FN_MAX_LOCALS];
	int slot_x, slot_y, slot_z;
	int noise;
	int has_pig;
	bool had_params;         /* a parameter list was written */
	const char *refused;     /* a kind of function strahl does not model */
};

static int emit(struct fnc *c, int op, int a, int dsp)
{
	if (c->n == c->cap) {
		int nc = c->cap ? c->cap * 2 : 64;
		struct fn_ins *ni = fa(c->F, (size_t)nc * sizeof *ni);
		if (c->n)
			memcpy(ni, c->ins, (size_t)c->n * sizeof *ni);
		c->ins = ni;
		c->cap = nc;
	}
	memset(&c->ins[c->n], 0, sizeof c->ins[c->n]);
	c->ins[c->n].op = op;
	c->ins[c->n].a = a;
	c->sp += dsp;
	if (c->sp > c->maxsp)
		c->maxsp = c->sp;
	return c->n++;
}

static void emit_k(struct fnc *c, double k)
{
	int i = emit(c, FN_K, 0, 1);
	c->ins[i].u.k = k;
}

static void expr_or(struct fnc *c);

/* a variable: x/u y/v z, a sum/prod index, a parameter */
static bool variable(struct fnc *c, struct tv t)
{
	const char *s = t.t->u.name->s;
	int i;
	if (s[0] && !s[1] && strchr("xuyvz", s[0])) {
		int slot = s[0] == 'x' || s[0] == 'u' ? c->slot_x : s[0] == 'z' ? c->slot_z : c->slot_y;
		if (slot < 0)
			emit_k(c, 0.0);
		else
			emit(c, FN_VAR, slot, 1);
		return true;
	}
	for (i = c->nloc - 1; i >= 0; i--)
		if (strcmp(s, c->lname[i]) == 0) {
			emit(c, FN_VAR, c->lslot[i], 1);
			return true;
		}
	for (i = 0; i < c->np; i++)
		if (strcmp(s, c->pname[i]) == 0) {
			emit(c, FN_VAR, i, 1);
			return true;
		}
	return false;
}

/* "( expr , expr ... )": the count of arguments */
static int arguments(struct fnc *c, const char *what, struct src_loc l)
{
	int n = 0;
	expect(c->F, '(', what);
	if (accept_punct(c->F, ')'))
		fail_at(c->F, l, "a call needs at least one parameter");
	for (;;) {
		expr_or(c);
		n++;
		if (accept_punct(c->F, ')'))
			return n;
		expect(c->F, ',', "between the parameters of a function call");
	}
}

static void want_args(struct fnc *c, struct src_loc l, const char *name, int got, int lo, int hi)
{
	if (got < lo || got > hi) {
		if (lo == hi)
			fail_at(c->F, l, "'%s' takes %d parameter%s, not %d", name, lo, lo == 1 ? "" : "s", got);
		fail_at(c->F, l, "'%s' takes %d to %d parameters, not %d", name, lo, hi, got);
	}
}

static void call_code(struct fnc *c, const struct fn_code *f, struct src_loc l, const char *name)
{
	int got, i, base;
	got = arguments(c, "after the function's name", l);
	if (got != f->nparams)
		fail_at(c->F, l, "function '%s' takes %d parameter%s, not %d", name, f->nparams,
			f->nparams == 1 ? "" : "s", got);
	base = c->sp - got;
	if (base + f->need > c->callneed)
		c->callneed = base + f->need;
	i = emit(c, FN_CALL, got, 1 - got);
	c->ins[i].u.f = f;
	c->noise |= f->noise;
	c->has_pig |= f->has_pig;
}

/* ".member" after a call of a vector function: POV-Ray's member names,
 * as the component (0..4; 5 gray) */
static int member(struct fnc *c, const char *name, const char *what)
{
	static const struct { const char *s; int i; } members[] = {
		{ "x", 0 }, { "u", 0 }, { "y", 1 }, { "v", 1 }, { "z", 2 }, { "t", 3 }, { "red", 0 },
		{ "green", 1 }, { "blue", 2 }, { "filter", 3 }, { "transmit", 4 }, { "gray", 5 }, { "grey", 5 },
	};
	struct tv m;
	int i, k = -1;
	if (!accept_punct(c->F, '.'))
		fail_at(c->F, tloc(peek(c->F).t), "'%s' is a %s, so a member ('%s' ...) must follow", name, what,
			strncmp(what, "pigment", 7) == 0 ? ".red', '.gray" : ".x', '.y");
	m = next(c->F);
	if (m.t->kind == TK_WORD)
		for (i = 0; i < (int)(sizeof members / sizeof members[0]); i++)
			if (strcmp(m.t->u.name->s, members[i].s) == 0)
				k = members[i].i;
	if (k < 0)
		fail_at(c->F, tloc(m.t), "invalid member: the members are x, y, z, t, u, v, red, green, blue, "
			"filter, transmit, gray and grey");
	return k;
}

/* S(t).member of a spline function */
static void spline_call(struct fnc *c, const struct fn_code *f, struct src_loc l, const char *name)
{
	int got = arguments(c, "after the function's name", l), i;
	if (got != 1)
		fail_at(c->F, l, "spline function '%s' takes 1 parameter, not %d", name, got);
	i = emit(c, FN_SPL, member(c, name, "spline function: its value is a vector"), 0);
	c->ins[i].u.f = f;
}

/* P(x, y, z).member of a pigment function */
static void pigment_call(struct fnc *c, const struct fn_code *f, struct src_loc l, const char *name)
{
	int got, i, k;
	got = arguments(c, "after the function's name", l);
	if (got != 3)
		fail_at(c->F, l, "function '%s' takes 3 parameters, not %d", name, got);
	k = member(c, name, "pigment function: its value is a colour");
	i = emit(c, FN_PIG, k, -2);
	c->ins[i].u.f = f;
	c->noise = 1;
	c->has_pig = 1;
}

/* select(c, a, b [, d]): c < 0 a, else b (three), c == 0 b, c > 0 d (four);
 * only the chosen branch runs */
static void compile_select(struct fnc *c, struct src_loc l)
{
	int js, jend[3], tgt[3], k = 0, nb, i, sp0;
	expect(c->F, '(', "after 'select'");
	expr_or(c);
	expect(c->F, ',', "after the condition of 'select'");
	js = emit(c, FN_JSEL, 0, -1);
	sp0 = c->sp;
	for (nb = 0; nb < 3; nb++) {
		c->sp = sp0;
		tgt[nb] = c->n;
		expr_or(c);
		jend[nb] = emit(c, FN_JMP, 0, 0);
		if (accept_punct(c->F, ')'))
			break;
		expect(c->F, ',', "between the parameters of 'select'");
	}
	nb++;
	want_args(c, l, "select", nb + 1, 3, 4);
	if (nb == 2) {
		c->ins[js].a = tgt[0];
		c->ins[js].u.j[0] = tgt[1];
		c->ins[js].u.j[1] = tgt[1];
	} else {
		c->ins[js].a = tgt[0];
		c->ins[js].u.j[0] = tgt[1];
		c->ins[js].u.j[1] = tgt[2];
	}
	for (i = 0; i < nb; i++)
		c->ins[jend[i]].a = c->n;
	(void)k;
}

/* sum(i, from, to, expr) and prod(...) */
static void compile_loop(struct fnc *c, bool sum, struct src_loc l)
{
	struct tv v;
	int var, end, top, jgt;
	const char *what = sum ? "sum" : "prod";
	expect(c->F, '(', sum ? "after 'sum'" : "after 'prod'");
	v = next(c->F);
	if (v.t->kind != TK_WORD)
		fail_expected(c->F, v, "the name of the loop variable");
	if (c->nloc == FN_MAX_LOCALS || c->nvars + 2 > FN_MAX_PARAMS + 2 * FN_MAX_LOCALS)
		fail_at(c->F, l, "too many nested '%s' loops in one function", what);
	var = c->nvars++;
	end = c->nvars++;
	expect(c->F, ',', "after the loop variable");
	emit_k(c, sum ? 0.0 : 1.0);
	expr_or(c);
	emit(c, FN_SET, var, -1);
	expect(c->F, ',', "after the first value of the loop variable");
	expr_or(c);
	emit(c, FN_SET, end, -1);
	expect(c->F, ',', "after the last value of the loop variable");
	c->lname[c->nloc] = v.t->u.name->s;
	c->lslot[c->nloc] = var;
	c->nloc++;
	top = c->n;
	jgt = emit(c, FN_JGT, var, 0);
	expr_or(c);
	emit(c, sum ? FN_ADD : FN_MUL, 0, -1);
	emit(c, FN_INC, var, 0);
	emit(c, FN_JMP, top, 0);
	c->ins[jgt].u.j[0] = end;
	c->ins[jgt].u.j[1] = c->n;
	c->nloc--;
	expect(c->F, ')', "after the expression of the loop");
}

static const struct { int kw; int op; int a; int nargs; } builtins[] = {
	{ KW_sin, FN_M1, FM_SIN, 1 }, { KW_cos, FN_M1, FM_COS, 1 }, { KW_tan, FN_M1, FM_TAN, 1 },
	{ KW_asin, FN_M1, FM_ASIN, 1 }, { KW_acos, FN_M1, FM_ACOS, 1 }, { KW_atan, FN_M1, FM_ATAN, 1 },
	{ KW_sinh, FN_M1, FM_SINH, 1 }, { KW_cosh, FN_M1, FM_COSH, 1 }, { KW_tanh, FN_M1, FM_TANH, 1 },
	{ KW_asinh, FN_M1, FM_ASINH, 1 }, { KW_acosh, FN_M1, FM_ACOSH, 1 },
	{ KW_atanh, FN_M1, FM_ATANH, 1 }, { KW_abs, FN_M1, FM_ABS, 1 }, { KW_int, FN_M1, FM_INT, 1 },
	{ KW_floor, FN_M1, FM_FLOOR, 1 }, { KW_ceil, FN_M1, FM_CEIL, 1 },
	{ KW_sqrt, FN_M1, FM_SQRT, 1 }, { KW_exp, FN_M1, FM_EXP, 1 }, { KW_ln, FN_M1, FM_LN, 1 },
	{ KW_log, FN_M1, FM_LOG, 1 }, { KW_sqr, FN_M1, FM_SQR, 1 },
	{ KW_atan2, FN_M2, FM_ATAN2, 2 }, { KW_pow, FN_M2, FM_POW, 2 },
	{ KW_mod, FN_M2, FM_MOD, 2 }, { KW_div, FN_M2, FM_IDIV, 2 },
	{ KW_min, FN_MIN, 0, -1 }, { KW_max, FN_MAX, 0, -1 },
	{ KW_radians, FN_MUL, 1, 1 }, { KW_degrees, FN_MUL, 2, 1 },
};

/* a built-in of the function language; false when kw is none */
static bool builtin(struct fnc *c, int kw, struct src_loc l)
{
	size_t i;
	int got, k;
	const char *name = kw_name(kw);
	if (kw == KW_select) {
		compile_select(c, l);
		return true;
	}
	if (kw == KW_sum || kw == KW_prod) {
		compile_loop(c, kw == KW_sum, l);
		return true;
	}
	for (i = 0; i < sizeof builtins / sizeof builtins[0]; i++) {
		if (builtins[i].kw != kw)
			continue;
		got = arguments(c, "after the built-in's name", l);
		if (builtins[i].nargs < 0) {
			if (got < 2)
				fail_at(c->F, l, "'%s' takes at least 2 parameters, not %d", name, got);
			for (k = 1; k < got; k++)
				emit(c, builtins[i].op, 0, -1);
			return true;
		}
		want_args(c, l, name, got, builtins[i].nargs, builtins[i].nargs);
		if (builtins[i].op == FN_MUL) {
			emit_k(c, builtins[i].a == 1 ? M_PI / 180.0 : 180.0 / M_PI);
			emit(c, FN_MUL, 0, -1);
		} else {
			emit(c, builtins[i].op, builtins[i].a, builtins[i].nargs == 2 ? -1 : 0);
		}
		return true;
	}
	return false;
}

static void primary(struct fnc *c)
{
	struct tv t = next(c->F);
	struct src_loc l = tloc(t.t);
	int kw = tkw(t);
	if (t.t->kind == TK_NUM) {
		emit_k(c, t.t->u.num);
		return;
	}
	if (tpunct(t, '(')) {
		expr_or(c);
		expect(c->F, ')', "to close the '('");
		return;
	}
	if (tpunct(t, '!'))
		fail_at(c->F, l, "'!' is not an operator of functions (POV-Ray's function syntax has none)");
	if (t.t->kind != TK_WORD)
		fail_expected(c->F, t, "a function expression");
	if (kw == KW_pi) {
		emit_k(c, M_PI);
		return;
	}
	if (kw == KW_clock) {
		emit_k(c, c->F->ev.clock);
		return;
	}
	if (kw == KW_x || kw == KW_y || kw == KW_z || kw == KW_u || kw == KW_v || kw < 0) {
		if (kw < 0 && t.val && t.val->k == V_NUM) {
			if (t.val->n != 1)
				fail_at(c->F, l, "'%s' is a vector or colour: functions take only floats",
					t.t->u.name->s);
			emit_k(c, t.val->v[0]);
			return;
		}
		if (kw < 0 && t.val && t.val->k == V_FN) {
			const struct fn_code *f = t.val->p;
			if (f->pig && !f->pat) {
				pigment_call(c, f, l, t.t->u.name->s);
				return;
			}
			if (f->spl) {
				spline_call(c, f, l, t.t->u.name->s);
				return;
			}
			if (f->xf)
				fail_at(c->F, l, "'%s' is a transform function: 'a transform function in a function' is not supported by strahl",
					t.t->u.name->s);
			call_code(c, f, l, t.t->u.name->s);
			if (tpunct(peek(c->F), '.'))
				fail_at(c->F, tloc(peek(c->F).t), "'.' after a call of the float function '%s'",
					t.t->u.name->s);
			return;
		}
		if (kw < 0 && t.val && t.val->k == V_UNSUP && t.val->unsup)
			fail_expected(c->F, t, "a float function");
		if ((kw >= 0 || !t.val) && variable(c, t))
			return;
		if (kw < 0 && t.val)
			fail_at(c->F, l, "'%s' is not a float: a function may use floats and float functions only",
				t.t->u.name->s);
		fail_at(c->F, l, "'%s' is neither a parameter of the function nor a declared float",
			t.t->u.name->s);
	}
	if (builtin(c, kw, l))
		return;
	fail_at(c->F, l, "'%s' is not allowed in a function", kw_name(kw));
}

static void unary(struct fnc *c)
{
	struct tv t = peek(c->F);
	if (tpunct(t, '-')) {
		next(c->F);
		unary(c);
		emit(c, FN_NEG, 0, 0);
		return;
	}
	if (tpunct(t, '+')) {
		next(c->F);
		unary(c);
		return;
	}
	primary(c);
}

static void term(struct fnc *c)
{
	unary(c);
	for (;;) {
		struct tv t = peek(c->F);
		int op = tpunct(t, '*') ? FN_MUL : tpunct(t, '/') ? FN_DIV : -1;
		if (op < 0)
			return;
		next(c->F);
		unary(c);
		emit(c, op, 0, -1);
	}
}

static void sum(struct fnc *c)
{
	term(c);
	for (;;) {
		struct tv t = peek(c->F);
		int op = tpunct(t, '+') ? FN_ADD : tpunct(t, '-') ? FN_SUB : -1;
		if (op < 0)
			return;
		next(c->F);
		term(c);
		emit(c, op, 0, -1);
	}
}

static int relop(struct tv t)
{
	switch (t.t->kind) {
	case TK_LE: return FN_LE;
	case TK_GE: return FN_GE;
	case TK_NE: return FN_NE;
	case TK_PUNCT:
		return t.t->ch == '<' ? FN_LT : t.t->ch == '>' ? FN_GT : t.t->ch == '=' ? FN_EQ : -1;
	default:
		return -1;
	}
}

static void cmp(struct fnc *c)
{
	sum(c);
	for (;;) {
		int op = relop(peek(c->F));
		if (op < 0)
			return;
		next(c->F);
		sum(c);
		emit(c, op, 0, -1);
	}
}

static void expr_and(struct fnc *c)
{
	cmp(c);
	while (tpunct(peek(c->F), '&')) {
		next(c->F);
		cmp(c);
		emit(c, FN_AND, 0, -1);
	}
}

static void expr_or(struct fnc *c)
{
	if (c->F->lim.depth >= c->F->opts->limits.max_nesting)
		fail_at(c->F, tloc(peek(c->F).t), "function nested more than %d deep (raise it with --max-nesting)",
			c->F->opts->limits.max_nesting);
	c->F->lim.depth++;
	expr_and(c);
	while (tpunct(peek(c->F), '|')) {
		next(c->F);
		expr_and(c);
		emit(c, FN_OR, 0, -1);
	}
	c->F->lim.depth--;
}

/* "(a, b, c)" of a declaration */
static void parameters(struct fnc *c)
{
	for (;;) {
		struct tv t = next(c->F);
		int kw = tkw(t);
		if (t.t->kind != TK_WORD || (kw >= 0 && kw != KW_x && kw != KW_y && kw != KW_z && kw != KW_u &&
					       kw != KW_v) || (kw < 0 && t.val))
			fail_expected(c->F, t, "a parameter name (an undeclared identifier or x, y, z, u, v)");
		if (c->np == FN_MAX_PARAMS)
			fail_at(c->F, tloc(t.t), "a function takes at most %d parameters", FN_MAX_PARAMS);
		c->pname[c->np++] = t.t->u.name->s;
		if (accept_punct(c->F, ')'))
			return;
		optional_comma(c->F);
	}
}

static void register_slots(struct fnc *c)
{
	int i;
	c->slot_x = c->slot_y = c->slot_z = -1;
	for (i = 0; i < c->np; i++) {
		const char *s = c->pname[i];
		if (s[1])
			continue;
		if (s[0] == 'x' || s[0] == 'u')
			c->slot_x = i;
		else if (s[0] == 'y' || s[0] == 'v')
			c->slot_y = i;
		else if (s[0] == 'z')
			c->slot_z = i;
	}
}

/* internal(N) */
static void internal_call(struct fnc *c, struct src_loc l)
{
	struct tv t;
	int n, i, np;
	expect(c->F, '(', "after 'internal'");
	t = next(c->F);
	if (t.t->kind != TK_NUM)
		fail_expected(c->F, t, "the number of an internal function");
	n = t.t->u.num >= 0 && t.t->u.num < FN_NINTERNAL ? (int)t.t->u.num : -1;
	expect(c->F, ')', "after the number of the internal function");
	np = fn_internal_params(n);
	if (t.t->u.num != n || np == 0)
		fail_at(c->F, l, "internal function %g does not exist", t.t->u.num);
	if (!fn_internal_modelled(n)) {
		char *w = fa(c->F, 80);
		snprintf(w, 80, "internal(%d) ('%s' of functions.inc)", n, fn_internal_name(n));
		c->refused = w;
		return;
	}
	c->np = np;
	for (i = 0; i < np; i++) {
		c->pname[i] = "";
		emit(c, FN_VAR, i, 1);
	}
	i = emit(c, FN_INT, np, 1 - np);
	c->ins[i].u.j[0] = n;
	c->noise |= fn_internal_noise(n);
}

static struct fn_code *finish(struct fnc *c, struct src_loc l, const char *name)
{
	struct fn_code *f = sa(c->F, sizeof *f);
	struct fn_ins *ins;
	emit(c, FN_RET, 0, 0);
	ins = sa(c->F, (size_t)c->n * sizeof *ins);
	memcpy(ins, c->ins, (size_t)c->n * sizeof *ins);
	f->ins = ins;
	f->nins = c->n;
	f->nparams = c->np;
	f->nvars = c->nvars < c->np ? c->np : c->nvars;
	f->need = f->nvars + (c->maxsp > c->callneed ? c->maxsp : c->callneed) + 1;
	f->noise = c->noise;
	f->has_pig = c->has_pig;
	f->name = name ? name : "";
	if (f->need > FN_MEM)
		fail_at(c->F, l, "function too complex (it needs %d of %d stack entries)", f->need, FN_MEM);
	return f;
}

/* function { pigment { ... } }: a function of x, y, z whose value is the
 * pigment's colour there (used as P(x, y, z).red ... in functions) */
static struct fn_code *pigment_function(struct fnc *c, struct tv kw, struct src_loc l, const char *name,
					const char **refused)
{
	struct front *F = c->F;
	const struct unsup *u = NULL;
	struct fn_code *f;
	struct pigment *pig;
	if (c->had_params)
		fail_at(F, tloc(kw.t), "a pigment function takes no parameter list");
	next(F);
	expect(F, '{', "after 'pigment'");
	pig = parse_pigment_body(F, F->def.pig, &u, tloc(kw.t));
	expect(F, '}', "after the pigment of the function");
	if (u) {
		*refused = u->what;
		return NULL;
	}
	for (int i = 0; i < 3; i++)
		emit(c, FN_VAR, i, 1);
	emit(c, FN_PIG, 0, -2);
	c->noise = 1;
	c->has_pig = 1;
	f = finish(c, l, name);
	((struct fn_ins *)f->ins)[3].u.f = f;
	f->pig = pig;
	return f;
}

/* function { pattern { ... } }: a function of x, y, z whose value is the
 * pattern's (POV-Ray's f_pattern: warps, turbulence, transforms, frequency,
 * phase and wave applied); the pattern starts from a fresh pigment, not
 * the #default one, and has no colour map */
static struct fn_code *pattern_function(struct fnc *c, struct tv kw, struct src_loc l, const char *name,
					const char **refused)
{
	struct front *F = c->F;
	const struct unsup *u = NULL;
	struct fn_code *f;
	struct pigment *pig, *base = sa(F, sizeof *base);
	if (c->had_params)
		fail_at(F, tloc(kw.t), "a pattern function takes no parameter list");
	next(F);
	expect(F, '{', "after 'pattern'");
	base->kind = PAT_SOLID;
	base->frequency = 1;
	pig = parse_pigment_body(F, base, &u, tloc(kw.t));
	expect(F, '}', "after the pattern of the function");
	if (u) {
		*refused = u->what;
		return NULL;
	}
	if (pig->kind == PAT_SOLID || pig->kind == PAT_IMAGE || pig->kind == PAT_AVERAGE)
		fail_at(F, tloc(kw.t), "a pattern function needs a pattern (bozo, gradient, function ...)");
	for (int i = 0; i < 3; i++)
		emit(c, FN_VAR, i, 1);
	emit(c, FN_PIG, FN_PIG_PATTERN, -2);
	c->noise = 1;
	c->has_pig = 1;
	f = finish(c, l, name);
	((struct fn_ins *)f->ins)[3].u.f = f;
	f->pig = pig;
	f->pat = 1;
	return f;
}

static int spline_at(const void *s, double t, int kind, double out[5])
{
	return vspline_eval(s, t, kind, out);
}

/* function { spline { ... } }: a vector function of one parameter, the
 * spline's value there (used as S(t).x ... in functions) */
static struct fn_code *spline_function(struct fnc *c, struct tv kw, struct src_loc l, const char *name)
{
	struct front *F = c->F;
	struct fn_code *f;
	struct vspline *s;
	if (c->had_params)
		fail_at(F, tloc(kw.t), "a spline function takes no parameter list");
	next(F);
	expect(F, '{', "after 'spline'");
	s = parse_spline_body(F, tloc(kw.t));
	expect(F, '}', "after the spline of the function");
	{
		/* the spline lives in the language's memory: the tracer's copy in the scene's */
		struct vspline *k = sa(F, sizeof *k);
		*k = *s;
		k->cap = s->n;
		k->e = sa(F, (s->n ? s->n : 1) * sizeof *k->e);
		memcpy(k->e, s->e, s->n * sizeof *k->e);
		s = k;
	}
	c->np = 1;
	c->nvars = 1;
	emit(c, FN_VAR, 0, 1);
	emit(c, FN_SPL, 0, 0);
	f = finish(c, l, name);
	((struct fn_ins *)f->ins)[1].u.f = f;
	f->spl = s;
	f->spl_eval = spline_at;
	return f;
}

/* function { transform { ... } }: a vector function of (x, y, z), the
 * point through the transformation, for the scene's own expressions
 * (transforms.inc's vtransform); inside another function it is refused */
static struct fn_code *transform_function(struct fnc *c, struct tv kw, struct src_loc l, const char *name)
{
	struct front *F = c->F;
	struct fn_code *f;
	struct xform *x = sa(F, sizeof *x);
	if (c->had_params)
		fail_at(F, tloc(kw.t), "a transform function takes no parameter list");
	parse_transform_item(F, next(F), x);
	expect(F, '}', "after the transform of the function");
	c->np = 3;
	c->nvars = 3;
	emit_k(c, 0);
	f = finish(c, l, name);
	f->xf = x;
	return f;
}

struct fn_code *parse_function(struct front *F, struct src_loc l, bool params, const char *name,
			       const char **refused)
{
	struct fnc c;
	struct tv t;
	memset(&c, 0, sizeof c);
	c.F = F;
	t = peek(F);
	if (tpunct(t, '(')) {
		if (!params)
			fail_at(F, tloc(t.t), "a parameter list is allowed only where a function is declared");
		next(F);
		parameters(&c);
		c.had_params = true;
	} else {
		c.np = 3;
		c.pname[0] = "x";
		c.pname[1] = "y";
		c.pname[2] = "z";
	}
	register_slots(&c);
	c.nvars = c.np;
	expect(F, '{', "after 'function'");
	t = peek(F);
	switch (tkw(t)) {
	case KW_internal:
		if (!params)
			break;
		next(F);
		internal_call(&c, tloc(t.t));
		expect(F, '}', "after 'internal(N)'");
		if (c.refused) {
			*refused = c.refused;
			return NULL;
		}
		return finish(&c, l, name);
	case KW_pigment:
		if (!params)
			break;
		return pigment_function(&c, t, l, name, refused);
	case KW_pattern:
		if (!params)
			break;
		return pattern_function(&c, t, l, name, refused);
	case KW_spline:
		if (!params)
			break;
		return spline_function(&c, t, l, name);
	case KW_transform:
		if (!params)
			break;
		return transform_function(&c, t, l, name);
	default:
		break;
	}
	if (t.t->kind == TK_STR) {
		*refused = "a function given as a string";
		skip_rest(F);
		return NULL;
	}
	expr_or(&c);
	expect(F, '}', "after the function's expression");
	return finish(&c, l, name);
}

int call_function(struct front *F, struct tv id, double out[5])
{
	const struct fn_code *f = id.val->p;
	double args[FN_MAX_PARAMS];
	struct src_loc l = tloc(id.t);
	int i;
	bool tracer = f->pig || f->has_pig || f->noise;
	if (tracer && !F->opts->query.function) {
		if (f->pig)
			fail_at(F, l, "'%s' is a %s function: calling it while the scene is read is not supported by strahl",
				id.t->u.name->s, f->pat ? "pattern" : "pigment");
		if (f->has_pig)
			fail_at(F, l, "function '%s' uses a pigment function: calling it while the scene is read is not supported by strahl",
				id.t->u.name->s);
		fail_at(F, l, "function '%s' uses noise (f_noise3d and the like): calling it while the scene is read is not supported by strahl",
			id.t->u.name->s);
	}
	if (f->pig && !f->pat)
		fail_at(F, l, "'%s' is a pigment function: calling it while the scene is read is not supported by strahl",
			id.t->u.name->s);
	expect(F, '(', "after the function's name (a call)");
	for (i = 0; i < f->nparams; i++) {
		if (i)
			expect(F, ',', "between the parameters of a function call");
		args[i] = parse_float(F);
	}
	if (!accept_punct(F, ')')) {
		struct tv t = peek(F);
		if (tpunct(t, ','))
			fail_at(F, tloc(t.t), "function '%s' takes %d parameter%s", id.t->u.name->s, f->nparams,
				f->nparams == 1 ? "" : "s");
		expect(F, ')', "after the parameters of the function call");
	}
	F->st.events++;
	memset(out, 0, 5 * sizeof *out);
	if (f->spl)
		return f->spl_eval(f->spl, args[0], -1, out);
	if (f->xf) {
		vec3 p = xform_point(f->xf, v3(args[0], args[1], args[2]));
		out[0] = p.x;
		out[1] = p.y;
		out[2] = p.z;
		return 3;
	}
	if (tracer)
		F->opts->query.function(F->opts->query.user, F->scene, f, front_noise_gen(F), args, out);
	else
		out[0] = fn_eval(f, args, NULL);
	return 1;
}

int front_noise_gen(const struct front *F)
{
	int g = F->scene->noise_generator;
	return g >= 1 && g <= 3 ? g : F->ev.version < 350 ? 1 : 2;
}
