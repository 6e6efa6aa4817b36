/* eval.c - the evaluator of the expression language (see eval.h).
 *
 * The tree comes from grammar/expr.y; this file gives it POV-Ray 3.7's
 * meaning: term counts and promotion, 1e-10 comparisons, the built-in
 * functions, rand() with POV-Ray's exact generator, string functions.
 */
#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "eval/clock.h"
#include "eval/eval.h"
#include "eval/spline.h"
#include "math/vec.h"
#include "math/xform.h"
#include "util/arena.h"
#include "util/lcg.h"

#define EPS 1e-10

void eval_fail(const struct eval_env *E, struct src_loc l, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	E->verror(E->user, l, fmt, ap);
	va_end(ap);
	E->abandon(E->user);
	abort(); /* abandon does not return */
}

EVAL_PRINTF(3, 4) static void eval_warn(const struct eval_env *E, struct src_loc l, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	E->vwarn(E->user, l, fmt, ap);
	va_end(ap);
}

EVAL_NORETURN static void eval_fail_found(const struct eval_env *E, const struct ast *leaf, const char *what)
{
	E->fail_found(E->user, leaf, what);
	abort(); /* fail_found does not return */
}

static bool flt_tree(const struct ast *n);
static double eval_flt(struct eval_env *E, const struct ast *n);

struct num eval_fill(double x, int terms)
{
	struct num r;
	r.n = terms < 1 ? 1 : terms;
	/* unrolled: this runs for every number an expression touches */
	r.v[0] = x;
	r.v[1] = r.n > 1 ? x : 0;
	r.v[2] = r.n > 2 ? x : 0;
	r.v[3] = r.n > 3 ? x : 0;
	r.v[4] = r.n > 4 ? x : 0;
	return r;
}

struct num eval_promote(struct num a, int n)
{
	int i;
	if (a.n >= n)
		return a;
	if (a.n == 1)
		for (i = 1; i < n; i++)
			a.v[i] = a.v[0];
	else
		for (i = a.n; i < n; i++)
			a.v[i] = 0;
	a.n = n;
	return a;
}

static void balance(struct num *a, struct num *b)
{
	if (a->n < b->n)
		*a = eval_promote(*a, b->n);
	else
		*b = eval_promote(*b, a->n);
}

/* The one rule of strahl-scene(5): no value of the language is NaN or
 * infinite.  Numbers enter finite (literals, val(), -D, clock) and every
 * operator and built-in result is checked here, so the items that read
 * parameters never see a non-finite one. */
static bool all_finite(const struct num *r)
{
	int i;
	for (i = 0; i < r->n; i++)
		if (!isfinite(r->v[i]))
			return false;
	return true;
}

static void check_finite(struct eval_env *E, const struct num *r, struct src_loc l)
{
	if (!all_finite(r))
		eval_fail(E, l, "the result is not a finite number");
}

static double want_float(struct eval_env *E, struct num r, struct src_loc l)
{
	if (r.n != 1)
		eval_fail(E, l, "expected a float, found a %s with %d components", r.n == 5 ? "colour" : "vector", r.n);
	return r.v[0];
}

struct num eval_vec_result(vec3 v, int *terms)
{
	struct num r;
	memset(&r, 0, sizeof r);
	r.n = 3;
	r.v[0] = v.x;
	r.v[1] = v.y;
	r.v[2] = v.z;
	if (*terms < 3)
		*terms = 3;
	return r;
}

/* ---- strings --------------------------------------------------------------- */

struct lstr *eval_lstr(struct eval_env *E, const char *s, size_t n)
{
	struct lstr *r = arena_alloc(E->arena, sizeof *r + n + 1);
	memcpy(r->s, s, n);
	r->s[n] = 0;
	r->len = (uint32_t)n;
	return r;
}

struct lstr *eval_unescape(struct eval_env *E, const struct lstr *raw, struct src_loc l)
{
	char *b = arena_alloc(E->arena, (size_t)raw->len * 2 + 1);
	size_t i, j = 0;
	for (i = 0; i < raw->len; i++) {
		char c = raw->s[i];
		if (c == 0)
			eval_fail(E, l, "a NUL byte inside a string literal (strings hold no NUL)");
		if (c != '\\') {
			b[j++] = c;
			continue;
		}
		c = raw->s[++i];
		switch (c) {
		case 'a': b[j++] = '\a'; break;
		case 'b': b[j++] = '\b'; break;
		case 'f': b[j++] = '\f'; break;
		case 'n': b[j++] = '\n'; break;
		case 'r': b[j++] = '\r'; break;
		case 't': b[j++] = '\t'; break;
		case 'v': b[j++] = '\v'; break;
		case '\\': b[j++] = '\\'; break;
		case '\'': b[j++] = '\''; break;
		case '"': b[j++] = '"'; break;
		case 'u': {
			char hex[5];
			unsigned long u;
			if (raw->len - i - 1 < 4)
				eval_fail(E, l, "'\\u' needs four hexadecimal digits");
			memcpy(hex, raw->s + i + 1, 4);
			hex[4] = 0;
			u = strtoul(hex, NULL, 16);
			if (!isxdigit((unsigned char)hex[0]) || !isxdigit((unsigned char)hex[1]) ||
			    !isxdigit((unsigned char)hex[2]) || !isxdigit((unsigned char)hex[3]))
				eval_fail(E, l, "'\\u' needs four hexadecimal digits, found '%s'", hex);
			if (u == 0)
				eval_fail(E, l, "'\\u0000' in a string (strings hold no NUL)");
			i += 4;
			if (u < 0x80) {
				b[j++] = (char)u;
			} else if (u < 0x800) {
				b[j++] = (char)(0xc0 | (u >> 6));
				b[j++] = (char)(0x80 | (u & 0x3f));
			} else {
				b[j++] = (char)(0xe0 | (u >> 12));
				b[j++] = (char)(0x80 | ((u >> 6) & 0x3f));
				b[j++] = (char)(0x80 | (u & 0x3f));
			}
			break;
		}
		default:
			eval_fail(E, l, "illegal escape sequence '\\%c' in string", c);
		}
	}
	return eval_lstr(E, b, j);
}

static struct lstr *check_len(struct eval_env *E, struct lstr *s, struct src_loc l)
{
	if (s->len > E->max_string_length)
		eval_fail(E, l, "string longer than %zu bytes (raise it with --max-string-length)",
			E->max_string_length);
	return s;
}

static double dclampd(double x, double lo, double hi)
{
	return x < lo ? lo : x > hi ? hi : x;
}

static int fmt_one(char *out, size_t n, double v, int li, int pi, bool g)
{
	int w = li < 0 ? -li : li;
	if (li < 0) {
		if (pi >= 0)
			return g ? snprintf(out, n, "%0*.*g", w, pi, v) : snprintf(out, n, "%0*.*f", w, pi, v);
		return g ? snprintf(out, n, "%0*g", w, v) : snprintf(out, n, "%0*f", w, v);
	}
	if (pi >= 0)
		return g ? snprintf(out, n, "%*.*g", w, pi, v) : snprintf(out, n, "%*.*f", w, pi, v);
	return g ? snprintf(out, n, "%*g", w, v) : snprintf(out, n, "%*f", w, v);
}

static struct lstr *fmt_num(struct eval_env *E, double v, double L, double P)
{
	char out[512];
	int li = (int)dclampd(L, -200, 200), pi = (int)dclampd(P, -1, 200);
	if (fmt_one(out, sizeof out, v, li, pi, false) >= 255)
		fmt_one(out, sizeof out, v, li, pi, true);
	return eval_lstr(E, out, strlen(out));
}

static bool is_str_kw(int kw)
{
	switch (kw) {
	case EV_str: case EV_concat: case EV_chr: case EV_substr: case EV_strupr: case EV_strlwr:
	case EV_vstr: case EV_datetime:
		return true;
	default:
		return false;
	}
}

bool eval_is_str(const struct ast *n)
{
	switch (n->kind) {
	case AST_STR: case AST_SVAL:
		return true;
	case AST_CALL:
		return is_str_kw(n->op);
	default:
		return false;
	}
}

/* ---- built-in functions ---------------------------------------------------- */

static const unsigned char op_class[EV_COUNT] = {
	KC_OTHER,
#define EVAL_OP_(name, cls) KC_##cls,
	EVAL_BUILTINS(EVAL_OP_)
#undef EVAL_OP_
};

static const char *const op_name[EV_COUNT] = {
	"",
#define EVAL_OP_(name, cls) #name,
	EVAL_BUILTINS(EVAL_OP_)
#undef EVAL_OP_
};

int eval_op_class(int op)
{
	return op > 0 && op < EV_COUNT ? op_class[op] : KC_OTHER;
}

const char *eval_op_name(int op)
{
	return op > 0 && op < EV_COUNT ? op_name[op] : "";
}

struct args {
	const struct ast *call;
	const struct ast *e[8];
	int n;
};

static const char *fn_name(const struct ast *call)
{
	return eval_op_name(call->op);
}

/* the arguments of a call; lo..hi of them, commas optional unless
 * comma_from >= 0: then every argument from that index on needs one */
static void get_args(struct eval_env *E, const struct ast *call, struct args *a, int lo, int hi, int comma_from)
{
	const struct ast *e;
	a->call = call;
	a->n = 0;
	for (e = call->a->list; e; e = e->next) {
		if (a->n >= hi) {
			eval_fail(E, e->sep == ',' ? e->cloc : e->loc, "too many arguments to '%s' (it takes %s%d)",
				fn_name(call), lo == hi ? "" : "at most ", hi);
		}
		if (comma_from >= 0 && a->n >= comma_from && e->sep != ',')
			eval_fail(E, e->loc, "expected ',' or ')' in the arguments of '%s'", fn_name(call));
		a->e[a->n++] = e;
	}
	if (a->n < lo)
		eval_fail(E, call->loc, "'%s' needs %s%d argument%s, found %d", fn_name(call),
			lo == hi ? "" : "at least ", lo, lo == 1 ? "" : "s", a->n);
}

static double arg_float(struct eval_env *E, const struct ast *e)
{
	int terms = 1;
	if (flt_tree(e))
		return eval_flt(E, e);
	return want_float(E, eval_num(E, e, &terms), e->loc);
}

vec3 eval_arg_vector(struct eval_env *E, const struct ast *e)
{
	int terms = 3;
	struct num r = eval_num(E, e, &terms);
	if (r.n > 3)
		eval_fail(E, e->loc, "expected a vector, found a colour");
	r = eval_promote(r, 3);
	return v3(r.v[0], r.v[1], r.v[2]);
}

static double rng_next(struct eval_env *E, double idx, struct src_loc l)
{
	long i = eval_dtoi(idx);
	if (i < 0 || (size_t)i >= E->nrng)
		eval_fail(E, l, "rand(%g): no random stream with that number (use seed())", idx);
	return lcg_step(&E->rng[i]) / 4294967295.0;
}

static double rng_seed(struct eval_env *E, double s)
{
	if (E->nrng == E->caprng) {
		E->caprng = E->caprng ? E->caprng * 2 : 8;
		E->rng = xrealloc(E->rng, E->caprng * sizeof *E->rng);
	}
	E->rng[E->nrng] = (uint32_t)eval_dtoi(s);
	return (double)E->nrng++;
}

static double trunc_int(double c)
{
	return fabs(c) < 2147483648.0 ? (double)(int)c : -2147483648.0;
}

/* one-argument float functions: the argument is a full expression */
static struct num call1(struct eval_env *E, const struct ast *n, int *terms)
{
	const struct ast *arg = n->a->list;
	struct src_loc l = n->loc;
	int kw = n->op;
	double a = arg_float(E, arg), r;
	switch (kw) {
	case EV_abs: r = fabs(a); break;
	case EV_ceil: r = ceil(a); break;
	case EV_floor: r = floor(a); break;
	case EV_cos: r = cos(a); break;
	case EV_sin: r = sin(a); break;
	case EV_tan: r = tan(a); break;
	case EV_atan: r = atan(a); break;
	case EV_cosh: r = cosh(a); break;
	case EV_sinh: r = sinh(a); break;
	case EV_tanh: r = tanh(a); break;
	case EV_asinh: r = asinh(a); break;
	case EV_acosh: r = acosh(a); break;
	case EV_atanh: r = atanh(a); break;
	case EV_exp: r = exp(a); break;
	case EV_acos: case EV_asin:
		if (a < -1 || a > 1) {
			eval_warn(E, l, "domain error in %s(%g): argument clamped to [-1, 1]", kw == EV_acos ? "acos" : "asin", a);
			a = dclampd(a, -1, 1);
		}
		r = kw == EV_acos ? acos(a) : asin(a);
		break;
	case EV_degrees: r = a * (180.0 / M_PI); break;
	case EV_radians: r = a * (M_PI / 180.0); break;
	case EV_int: r = trunc_int(a); break;
	case EV_sqrt:
		if (a < 0)
			eval_fail(E, l, "sqrt of negative number %g", a);
		r = sqrt(a);
		break;
	case EV_ln: case EV_log:
		if (a <= 0)
			eval_fail(E, l, "%s of non-positive number %g", kw == EV_ln ? "ln" : "log", a);
		r = kw == EV_ln ? log(a) : log10(a);
		break;
	case EV_seed: r = rng_seed(E, a); break;
	case EV_rand: r = rng_next(E, a, l); break;
	default:
		eval_fail(E, l, "'%s' is not supported by strahl", fn_name(n));
	}
	if (!isfinite(r))
		eval_fail(E, l, "%s(%g): the result is not a finite number", fn_name(n), a);
	return eval_fill(r, *terms);
}

static struct num calln(struct eval_env *E, const struct ast *n, int *terms)
{
	struct src_loc l = n->loc;
	struct args A;
	double a, b;
	int kw = n->op;
	switch (kw) {
	case EV_atan2: case EV_div: case EV_mod: case EV_pow:
		get_args(E, n, &A, 2, 2, -1);
		a = arg_float(E, A.e[0]);
		b = arg_float(E, A.e[1]);
		if (kw == EV_atan2) {
			if (fabs(a) <= EPS && fabs(b) <= EPS)
				eval_fail(E, l, "domain error in atan2(0, 0)");
			return eval_fill(atan2(a, b), *terms);
		}
		if (kw == EV_div) {
			if (b == 0)
				eval_fail(E, l, "division by zero in div()");
			return eval_fill(trunc_int(a / b), *terms);
		}
		if (kw == EV_mod) {
			if (b == 0)
				eval_fail(E, l, "division by zero in mod()");
			return eval_fill(fmod(a, b), *terms);
		}
		if (a == 0 && b == 0)
			eval_fail(E, l, "domain error in pow(0, 0)");
		if (!isfinite(pow(a, b)))
			eval_fail(E, l, "pow(%g, %g): the result is not a finite number", a, b);
		return eval_fill(pow(a, b), *terms);
	case EV_max: case EV_min: case EV_bitwise_and: case EV_bitwise_or: case EV_bitwise_xor: {
		const struct ast *e = n->a->list;
		double acc = arg_float(E, e);
		int ia = eval_dtoi(acc);
		for (e = e->next; e; e = e->next) {
			if (e->sep != ',')
				eval_fail(E, e->loc, "expected ',' or ')' in the arguments of '%s'", fn_name(n));
			b = arg_float(E, e);
			if (kw == EV_max) acc = fmax(acc, b);
			else if (kw == EV_min) acc = fmin(acc, b);
			else if (kw == EV_bitwise_and) ia &= eval_dtoi(b);
			else if (kw == EV_bitwise_or) ia |= eval_dtoi(b);
			else ia ^= eval_dtoi(b);
		}
		if (kw != EV_max && kw != EV_min)
			acc = ia;
		return eval_fill(acc, *terms);
	}
	case EV_select: {
		int tt = *terms;
		struct num rb, rc, rd;
		get_args(E, n, &A, 3, 4, -1);
		if (A.n == 4 && A.e[3]->sep != ',')
			eval_fail(E, A.e[3]->loc, "expected ',' before the fourth argument of 'select'");
		a = arg_float(E, A.e[0]);
		rb = eval_num(E, A.e[1], &tt);
		rc = eval_num(E, A.e[2], &tt);
		rd = A.n == 4 ? eval_num(E, A.e[3], &tt) : rc;
		if (a < 0)
			return rb;
		if (A.n == 4 && a > 0)
			return rd;
		return rc;
	}
	case EV_vlength: case EV_vnormalize: {
		vec3 v;
		get_args(E, n, &A, 1, 1, -1);
		v = eval_arg_vector(E, A.e[0]);
		if (kw == EV_vlength)
			return eval_fill(v3_len(v), *terms);
		if (v3_len(v) == 0)
			eval_warn(E, l, "normalizing a zero-length vector");
		return eval_vec_result(v3_norm(v), terms);
	}
	case EV_vdot: case EV_vcross: case EV_vrotate: {
		vec3 v, w;
		get_args(E, n, &A, 2, 2, -1);
		v = eval_arg_vector(E, A.e[0]);
		w = eval_arg_vector(E, A.e[1]);
		if (kw == EV_vdot)
			return eval_fill(v3_dot(v, w), *terms);
		if (kw == EV_vcross)
			return eval_vec_result(v3_cross(v, w), terms);
		{
			struct xform x;
			xform_rotate_pov(&x, w);
			return eval_vec_result(xform_point(&x, v), terms);
		}
	}
	case EV_vaxis_rotate: {
		vec3 v, w;
		struct xform x;
		get_args(E, n, &A, 3, 3, -1);
		v = eval_arg_vector(E, A.e[0]);
		w = eval_arg_vector(E, A.e[1]);
		a = arg_float(E, A.e[2]);
		if (v3_len(w) == 0)
			eval_fail(E, l, "vaxis_rotate: zero-length axis");
		xform_axis_rotate(&x, w, a);
		return eval_vec_result(xform_point(&x, v), terms);
	}
	case EV_strlen: case EV_asc: case EV_val: {
		struct lstr *s;
		get_args(E, n, &A, 1, 1, -1);
		s = eval_str(E, A.e[0]);
		if (kw == EV_strlen) return eval_fill((double)s->len, *terms);
		if (kw == EV_asc) return eval_fill(s->len ? (double)(unsigned char)s->s[0] : 0.0, *terms);
		a = atof(s->s);
		if (!isfinite(a))
			eval_fail(E, l, "val(\"%.40s%s\"): the text reads as %s, not a finite number", s->s,
				s->len > 40 ? "..." : "", a != a ? "NaN" : "an infinity");
		return eval_fill(a, *terms);
	}
	case EV_strcmp: {
		struct lstr *s1, *s2;
		get_args(E, n, &A, 2, 2, -1);
		s1 = eval_str(E, A.e[0]);
		s2 = eval_str(E, A.e[1]);
		return eval_fill((double)strcmp(s1->s, s2->s), *terms);
	}
	case EV_dimensions: case EV_dimension_size: {
		const struct array *ar;
		double d = 0;
		if (kw == EV_dimensions)
			get_args(E, n, &A, 1, 1, -1);
		else
			get_args(E, n, &A, 2, 2, -1);
		if (A.e[0]->kind != AST_OTHER || !A.e[0]->val || A.e[0]->val->k != V_ARRAY)
			eval_fail(E, A.e[0]->loc, "expected an array identifier in '%s'", fn_name(n));
		ar = A.e[0]->val->p;
		if (kw == EV_dimensions)
			return eval_fill(ar->ndims, *terms);
		d = arg_float(E, A.e[1]);
		if (eval_dtoi(d) < 1 || eval_dtoi(d) > ar->ndims)
			return eval_fill(0, *terms);
		return eval_fill((double)ar->dims[eval_dtoi(d) - 1], *terms);
	}
	default:
		if (eval_query_op(kw))
			return eval_query(E, n, terms);
		eval_fail(E, l, "'%s' is not supported by strahl", fn_name(n));
	}
}

/* ---- numbers ------------------------------------------------------------------ */

static int component_index(int kw)
{
	switch (kw) {
	case EV_x: case EV_u: case EV_red: return 0;
	case EV_y: case EV_v: case EV_green: return 1;
	case EV_z: case EV_blue: return 2;
	case EV_t: case EV_filter: return 3;
	case EV_transmit: return 4;
	case EV_gray: return 5;
	default: return -1;
	}
}

static struct num eval_const(struct eval_env *E, const struct ast *n, int *terms)
{
	struct num r;
	memset(&r, 0, sizeof r);
	switch (n->op) {
	case EV_x: return eval_vec_result(v3(1, 0, 0), terms);
	case EV_y: return eval_vec_result(v3(0, 1, 0), terms);
	case EV_z: return eval_vec_result(v3(0, 0, 1), terms);
	case EV_t:
		r.n = 4;
		r.v[3] = 1;
		if (*terms < 4)
			*terms = 4;
		return r;
	case EV_u: case EV_v:
		r.n = 2;
		r.v[n->op == EV_u ? 0 : 1] = 1;
		if (*terms < 2)
			*terms = 2;
		return r;
	case EV_pi: return eval_fill(M_PI, *terms);
	case EV_true: case EV_yes: case EV_on: return eval_fill(1, *terms);
	case EV_false: case EV_no: case EV_off: return eval_fill(0, *terms);
	case EV_clock: return eval_fill(E->clock, *terms);
	case EV_clock_on: return eval_fill(E->clock_on ? 1 : 0, *terms);
	case EV_version: return eval_fill(E->version / 100.0, *terms);
	case EV_now: return eval_fill(eval_now(), *terms);
	default:
		eval_fail(E, n->loc, "'%s' is not supported by strahl", eval_op_name(n->op));
	}
}

static struct num eval_vector(struct eval_env *E, const struct ast *n)
{
	struct num r;
	const struct ast *e;
	memset(&r, 0, sizeof r);
	for (e = n->a->list; e; e = e->next) {
		int one = 1;
		struct num c;
		if (e->sep == ',' && r.n == 5)
			eval_fail(E, e->cloc, "expected '>' after the fifth vector component, found ','");
		if (flt_tree(e)) {
			c.n = 1;
			c.v[0] = eval_flt(E, e);
		} else {
			c = eval_num(E, e, &one);
		}
		if (c.n != 1)
			eval_fail(E, e->loc, "vector components must be floats");
		if (r.n == 5)
			r.v[4] = c.v[0];
		else
			r.v[r.n++] = c.v[0];
	}
	if (n->op == ',' && r.n == 5)
		eval_fail(E, n->cloc, "expected '>' after the fifth vector component, found ','");
	if (r.n < 2)
		eval_fail(E, n->loc, "a vector needs at least two components");
	return r;
}

static struct num eval_dot(struct eval_env *E, const struct ast *n, int *terms)
{
	const struct ast *chain[64], *p = n;
	int k = 0, saved;
	struct num r;
	while (p->kind == AST_DOT && k < 64) {
		chain[k++] = p;
		p = p->a;
	}
	saved = *terms;
	r = eval_num(E, p, terms);
	while (k > 0) {
		const struct ast *d = chain[--k];
		int ci = component_index(d->op);
		if (ci < 0)
			eval_fail(E, d->loc, "expected a component (x, y, z, t, u, v, red, green, blue, filter, transmit or gray) after '.'");
		if (ci == 5) {
			if (r.n < 3)
				eval_fail(E, d->loc, "'.gray' needs at least three components");
			*terms = saved;
			r = eval_fill(0.297 * r.v[0] + 0.589 * r.v[1] + 0.114 * r.v[2], *terms);
			check_finite(E, &r, d->loc);
		} else {
			if (ci >= r.n)
				eval_fail(E, d->loc, "'.%s' needs a value with at least %d components, found %d",
					eval_op_name(d->op), ci + 1, r.n);
			*terms = saved;
			r = eval_fill(r.v[ci], *terms);
		}
	}
	return r;
}

static double cmp(int op, double a, double b)
{
	switch (op) {
	case '<': return a < b;
	case '>': return a > b;
	case '=': return fabs(a - b) <= EPS;
	case 'n': return !(fabs(a - b) <= EPS);
	case 'l': return a < b || fabs(a - b) <= EPS;
	case 'g': return a > b || fabs(a - b) <= EPS;
	default: return 0;
	}
}

static struct num eval_chain(struct eval_env *E, const struct ast *n, int *terms)
{
	const struct ast *e = n->list;
	struct num a;
	if (n->op == 'r' && eval_is_str(e)) {
		/* "a" < "b": one comparison of two strings */
		struct lstr *s1 = eval_str(E, e), *s2;
		e = e->next;
		s2 = eval_str(E, e);
		a = eval_fill(cmp(e->sep, (double)strcmp(s1->s, s2->s), 0), *terms);
		e = e->next;
	} else {
		a = eval_num(E, e, terms);
		e = e->next;
	}
	for (; e; e = e->next) {
		struct num b = eval_num(E, e, terms);
		int i;
		balance(&a, &b);
		for (i = 0; i < a.n; i++) {
			double x = a.v[i], y = b.v[i];
			switch (e->sep) {
			case '+': a.v[i] = x + y; break;
			case '-': a.v[i] = x - y; break;
			case '*': a.v[i] = x * y; break;
			case '/':
				if (y == 0)
					eval_fail(E, e->cloc, "division by zero");
				a.v[i] = x / y;
				break;
			case '&': a.v[i] = fabs(x) > EPS && fabs(y) > EPS; break;
			case '|': a.v[i] = fabs(x) > EPS || fabs(y) > EPS; break;
			default: a.v[i] = cmp(e->sep, x, y); break;
			}
		}
		if (n->op == 's' || n->op == 't')
			check_finite(E, &a, e->cloc);
	}
	return a;
}

/* S(t) and S(t, kind) of a spline S */
static struct num eval_apply(struct eval_env *E, const struct ast *n, int *terms)
{
	const struct value *s = n->a->val;
	int one = 1;
	struct num t, r;
	if (!s || s->k != V_SPLINE)
		eval_fail_found(E, n->a, "a spline");
	t = eval_num(E, n->b, &one);
	r.n = vspline_eval(s->p, want_float(E, t, n->b->loc), n->op, r.v);
	check_finite(E, &r, n->loc);
	if (*terms < r.n)
		*terms = r.n;
	return r;
}

/* ---- floats: a tree of float numbers, operators and one-argument calls,
 * in a float context, evaluated to the double eval_num gives, without
 * the five-term numbers (every loop counter, coordinate and colour
 * component of a scene goes through here) */

/* levels flt_tree looks down: a tree deeper than that is not one here
 * (its subtrees may be), so no node is looked at more than this often */
enum { FLT_LEVELS = 32 };

static bool flt_below(const struct ast *n, int levels)
{
	const struct ast *e;
	if (levels == 0)
		return false;
	switch ((enum ast_kind)n->kind) {
	case AST_NUM:
		return n->n == 1;
	case AST_UNARY:
		return flt_below(n->a, levels - 1);
	case AST_CHAIN:
		for (e = n->list; e; e = e->next)
			if (!flt_below(e, levels - 1))
				return false;
		return true;
	case AST_CALL: /* call1 reads its argument as eval_num does */
		return !is_str_kw(n->op) && eval_op_class(n->op) == KC_FN1;
	default:
		return false;
	}
}

static bool flt_tree(const struct ast *n)
{
	return flt_below(n, FLT_LEVELS);
}

/* the value of a flt_tree tree: eval_num's operations in its order, its
 * errors where it has them */
static double eval_flt(struct eval_env *E, const struct ast *n)
{
	const struct ast *e;
	double a, x, y;
	int one = 1;
	switch ((enum ast_kind)n->kind) {
	case AST_NUM:
		return n->v[0];
	case AST_UNARY:
		x = eval_flt(E, n->a);
		if (n->op == '-')
			return -x;
		if (n->op == '!')
			return fabs(x) > EPS ? 0.0 : 1.0;
		return x;
	case AST_CHAIN:
		e = n->list;
		a = eval_flt(E, e);
		for (e = e->next; e; e = e->next) {
			x = a;
			y = eval_flt(E, e);
			switch (e->sep) {
			case '+': a = x + y; break;
			case '-': a = x - y; break;
			case '*': a = x * y; break;
			case '/':
				if (y == 0)
					eval_fail(E, e->cloc, "division by zero");
				a = x / y;
				break;
			case '&': a = fabs(x) > EPS && fabs(y) > EPS; break;
			case '|': a = fabs(x) > EPS || fabs(y) > EPS; break;
			default: a = cmp(e->sep, x, y); break;
			}
			if ((n->op == 's' || n->op == 't') && !isfinite(a))
				eval_fail(E, e->cloc, "the result is not a finite number");
		}
		return a;
	default: /* AST_CALL */
		return call1(E, n, &one).v[0];
	}
}

struct num eval_num(struct eval_env *E, const struct ast *n, int *terms)
{
	struct num r;
	int i;
	if (*terms == 1 && (n->kind == AST_CHAIN || n->kind == AST_UNARY) && flt_tree(n)) {
		r.v[0] = eval_flt(E, n);
		r.n = 1;
		r.v[1] = r.v[2] = r.v[3] = r.v[4] = 0;
		return r;
	}
	switch ((enum ast_kind)n->kind) {
	case AST_NUM:
		if (n->n == 1)
			return eval_fill(n->v[0], *terms);
		r.n = n->n;
		memcpy(r.v, n->v, sizeof r.v);
		if (*terms < r.n)
			*terms = r.n;
		return r;
	case AST_CONST:
		return eval_const(E, n, terms);
	case AST_UNARY:
		r = eval_num(E, n->a, terms);
		for (i = 0; i < r.n; i++) {
			if (n->op == '-')
				r.v[i] = -r.v[i];
			else if (n->op == '!')
				r.v[i] = fabs(r.v[i]) > EPS ? 0.0 : 1.0;
		}
		return r;
	case AST_CHAIN:
		return eval_chain(E, n, terms);
	case AST_COND: {
		/* the condition is a float of its own: a vector context around
		 * the '?:' (<1,2>*(B ? 1 : 2)) must not widen it */
		int one = 1;
		struct num c = eval_num(E, n->a, &one), a, b;
		if (c.n != 1)
			eval_fail(E, n->loc, "the condition of '?:' must be a float");
		a = eval_num(E, n->b, terms);
		b = eval_num(E, n->c, terms);
		return fabs(c.v[0]) > EPS ? a : b;
	}
	case AST_VEC:
		r = eval_vector(E, n);
		*terms = r.n;
		return r;
	case AST_DOT:
		return eval_dot(E, n, terms);
	case AST_CALL:
		if (is_str_kw(n->op))
			eval_fail(E, n->loc, "expected a numeric expression, found the string function '%s'", fn_name(n));
		if (eval_op_class(n->op) == KC_FN1)
			return call1(E, n, terms);
		r = calln(E, n, terms);
		if (!all_finite(&r))
			eval_fail(E, n->loc, "%s(...): the result is not a finite number", fn_name(n));
		return r;
	case AST_APPLY:
		return eval_apply(E, n, terms);
	case AST_UNSUP:
		eval_fail(E, n->loc, "'%s' is not supported by strahl", eval_op_name(n->op));
	case AST_STR: case AST_SVAL: case AST_OTHER:
		eval_fail_found(E, n, "a numeric expression");
	case AST_LIST:
		break;
	}
	eval_fail(E, n->loc, "expected a numeric expression");
}

/* ---- strings ------------------------------------------------------------------- */

static struct lstr *concat2(struct eval_env *E, const struct lstr *a, const struct lstr *b, struct src_loc l)
{
	char *buf = arena_alloc(E->arena, (size_t)a->len + b->len + 1);
	memcpy(buf, a->s, a->len);
	memcpy(buf + a->len, b->s, b->len);
	return check_len(E, eval_lstr(E, buf, (size_t)a->len + b->len), l);
}

struct lstr *eval_str(struct eval_env *E, const struct ast *n)
{
	struct src_loc l = n->loc;
	struct args A;
	if (n->kind == AST_STR)
		return eval_unescape(E, n->str, l);
	if (n->kind == AST_SVAL)
		return n->val->s;
	if (n->kind != AST_CALL || !is_str_kw(n->op)) {
		if (n->kind == AST_NUM && n->lit)
			eval_fail(E, l, "expected a string expression, found a number");
		if (n->kind == AST_NUM || n->kind == AST_OTHER)
			eval_fail_found(E, n, "a string expression");
		eval_fail(E, l, "expected a string expression, found a numeric expression");
	}
	switch (n->op) {
	case EV_str:
		get_args(E, n, &A, 3, 3, -1);
		return fmt_num(E, arg_float(E, A.e[0]), arg_float(E, A.e[1]), arg_float(E, A.e[2]));
	case EV_vstr: {
		int k, i, terms = 1;
		struct num v;
		struct lstr *sep, *acc = eval_lstr(E, "", 0);
		double L, P;
		get_args(E, n, &A, 5, 5, -1);
		k = eval_dtoi(arg_float(E, A.e[0]));
		v = eval_num(E, A.e[1], &terms);
		sep = eval_str(E, A.e[2]);
		L = arg_float(E, A.e[3]);
		P = arg_float(E, A.e[4]);
		k = k < 2 ? 2 : k > 5 ? 5 : k;
		if (v.n == 1)
			v.v[1] = v.v[2] = v.v[3] = v.v[4] = 0;
		for (i = 0; i < k; i++) {
			if (i)
				acc = concat2(E, acc, sep, l);
			acc = concat2(E, acc, fmt_num(E, i < v.n ? v.v[i] : 0.0, L, P), l);
		}
		return acc;
	}
	case EV_concat: {
		/* the parts first, then one copy: pairwise, many parts were
		 * quadratic in time and memory before the length limit struck */
		const struct ast *e;
		size_t np = 0, k = 0, len = 0;
		struct lstr **part, *r;
		for (e = n->a->list; e; e = e->next)
			np++;
		part = arena_alloc(E->arena, np * sizeof *part);
		for (e = n->a->list; e; e = e->next, k++) {
			part[k] = eval_str(E, e);
			len += part[k]->len;
			if (len > E->max_string_length)
				eval_fail(E, l, "string longer than %zu bytes (raise it with --max-string-length)",
					  E->max_string_length);
		}
		r = arena_alloc(E->arena, sizeof *r + len + 1);
		for (k = 0, len = 0; k < np; len += part[k]->len, k++)
			memcpy(r->s + len, part[k]->s, part[k]->len);
		r->s[len] = 0;
		r->len = (uint32_t)len;
		return r;
	}
	case EV_chr: {
		double v;
		char c[4];
		get_args(E, n, &A, 1, 1, -1);
		v = arg_float(E, A.e[0]);
		/* strahl's strings are bytes and never hold NUL: POV-Ray's chr
		 * takes 0..65535 (UCS-2), chr(0) giving "" */
		if (!(v >= 1 && v < 256))
			eval_fail(E, l, "chr(%g): the value must be in 1..255 (a byte; strings hold no NUL)", v);
		c[0] = (char)(int)v;
		return eval_lstr(E, c, 1);
	}
	case EV_substr: {
		struct lstr *s;
		double p, k;
		get_args(E, n, &A, 3, 3, -1);
		s = eval_str(E, A.e[0]);
		p = arg_float(E, A.e[1]);
		k = arg_float(E, A.e[2]);
		if (!(p >= 1 && k >= 0 && p + k - 1 <= (double)s->len))
			eval_fail(E, l, "substr(\"%.40s%s\", %g, %g): position or length out of range (the position "
				"must be 1 or more, the length 0 or more, position + length - 1 at most %u, the "
				"string's length)", s->s,
				s->len > 40 ? "..." : "", p, k, (unsigned)s->len);
		return eval_lstr(E, s->s + (long)p - 1, (size_t)(long)k);
	}
	case EV_strupr: case EV_strlwr: {
		struct lstr *s, *r;
		uint32_t i;
		get_args(E, n, &A, 1, 1, -1);
		s = eval_str(E, A.e[0]);
		r = eval_lstr(E, s->s, s->len);
		for (i = 0; i < r->len; i++) {
			unsigned char c = (unsigned char)r->s[i];
			if (n->op == EV_strupr && c >= 'a' && c <= 'z')
				r->s[i] = (char)(c - 32);
			else if (n->op == EV_strlwr && c >= 'A' && c <= 'Z')
				r->s[i] = (char)(c + 32);
		}
		return r;
	}
	case EV_datetime: {
		char out[256];
		size_t k;
		double d;
		struct lstr *f = NULL;
		get_args(E, n, &A, 1, 2, -1);
		d = arg_float(E, A.e[0]);
		if (A.n > 1)
			f = eval_str(E, A.e[1]);
		k = eval_datetime(out, sizeof out, d, f ? f->s : NULL);
		if (k == 0)
			eval_fail(E, l, "datetime(%g%s): the day must lie in the years 1 to 9999 and the format give "
				  "1 to 255 characters", d, f ? ", format" : "");
		return eval_lstr(E, out, k);
	}
	default:
		eval_fail(E, l, "'%s' is not supported by strahl", fn_name(n));
	}
}
