/* value.c - expressions: the expression grammar (grammar/expr.y) fed from
 * the stream, the expression cache, and the float/vector/string drivers the
 * items use. */
#include <errno.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "front/function.h"
#include "front/parse_int.h"

/* ---- the expression cache ----------------------------------------------
 * A loop or macro body replays the same tokens, so the same expression is
 * parsed again on every pass.  An expression that was read straight from
 * one reader's token array, with no directive, macro call, subscript or
 * reader change inside it, parses to the same tree whenever its
 * identifiers still have the same kinds: its tree is kept (keyed by its
 * first token) and reused, with the identifier leaves refreshed from their
 * bindings, which is what reading them again would give. */

struct xcache {
	const struct token *tok;  /* first token; NULL: empty slot */
	int start;
	uint32_t len;             /* tokens it covers */
	bool stop;
	struct ast *tree;         /* in the compiler's arena */
	struct ast **ids;         /* identifier leaves of tree */
	int nid;
};

/* ---- expressions (SDL_SUBSET 2): grammar/expr.y + src/eval ------------- */

/* defined(Name) and defined(A[i]) look at the name without its value */
static double lex_defined(struct front *F)
{
	const struct token *n;
	F->st.events++;
	expect(F, '(', "after 'defined'");
	n = raw_here(F);
	if (n->kind != TK_WORD)
		fail_at(F, tloc(n), "expected an identifier in 'defined()'");
	if (n->u.name->bind && is_punct(raw_peek_here(F), '[')) {
		struct binding *bb = bref(n->u.name->bind);
		if (bb->val && bb->val->k == V_ARRAY) {
			struct value **slot = array_slot(F, bb->val->p, tloc(n));
			expect(F, ')', "to close 'defined('");
			return *slot ? 1.0 : 0.0;
		}
	}
	expect(F, ')', "to close 'defined('");
	return n->u.name->bind ? 1.0 : 0.0;
}

/* the evaluator's code of a keyword (EV_NONE: not a built-in of it) */
static int builtin_of(int kw)
{
	switch (kw) {
#define EVAL_OP_(name, cls) case KW_##name: return EV_##name;
	EVAL_BUILTINS(EVAL_OP_)
#undef EVAL_OP_
	default:
		return EV_NONE;
	}
}

/* t names a built-in function strahl does not model (trace, inside ...) */
bool expr_unsup_fn(const struct token *t)
{
	return t && t->kind == TK_WORD && t->u.name->kw >= 0 &&
	       eval_op_class(builtin_of(t->u.name->kw)) == KC_UNSUP;
}

/* a leaf of the expression tree for token t (val: its binding) */
static struct ast *leaf(struct front *F, enum ast_kind k, const struct token *t, struct value *val)
{
	struct ast *n = ast_leaf(&F->ex.pool, k, tloc(t));
	n->tok = t;
	n->val = val;
	return n;
}

/* F(a, b ...) of a user function: its value (a vector for a spline
 * function), as a number the grammar
 * takes (the arguments are parses of their own, inside this one) */
static int lex_call(struct front *F, struct tv t, SDL_STYPE *lval)
{
	struct tv last = F->ex.yy_last, prev = F->ex.yy_prev;
	int paren = F->ex.yy_paren;
	double v[5];
	int nv = call_function(F, t, v);
	struct ast *n;
	F->ex.yy_last = last;
	F->ex.yy_prev = prev;
	F->ex.yy_paren = paren;
	n = lval->n = leaf(F, AST_NUM, t.t, NULL);
	n->n = nv;
	memcpy(n->v, v, sizeof n->v);
	return NUMBER;
}

/* The lexer of the expression grammar: a token of the stream with its
 * type, as POV-Ray's tokenizer types identifiers.  The start token of the
 * parse comes first. */
static void *stack_double(struct front *F, void *old, size_t bytes)
{
	void *n = fa(F, 2 * bytes);
	memcpy(n, old, bytes);
	return n;
}

void front_parser_stack(struct front *F, const char *msg, void **ss, size_t sss, void **vs, size_t vss,
			void **ls, size_t lss, ptrdiff_t *size)
{
	if (*size > (ptrdiff_t)1 << 25) {
		struct src_loc none = { 0, 0, 0 };
		fail_at(F, none, "nested too deeply for the parser (%s)", msg);
	}
	*ss = stack_double(F, *ss, sss);
	*vs = stack_double(F, *vs, vss);
	*ls = stack_double(F, *ls, lss);
	*size *= 2;
}

int sdl_lex(SDL_STYPE *lval, SDL_LTYPE *lloc, struct front *F)
{
	struct tv t;
	struct ast *n;
	int kw;
	if (F->ex.yy_start) {
		int s = F->ex.yy_start;
		F->ex.yy_start = 0;
		F->ex.yy_last.t = NULL;
		lval->n = NULL;
		memset(lloc, 0, sizeof *lloc);
		return s;
	}
	t = next(F);
	F->ex.yy_prev = F->ex.yy_last;
	F->ex.yy_last = t;
	*lloc = tloc(t.t);
	switch (t.t->kind) {
	case TK_EOF: return EOI;
	case TK_NUM:
		n = lval->n = leaf(F, AST_NUM, t.t, NULL);
		n->lit = 1;
		n->n = 1;
		n->v[0] = t.t->u.num;
		return NUMBER;
	case TK_STR:
		n = lval->n = leaf(F, AST_STR, t.t, NULL);
		n->str = t.t->u.str;
		return STRING;
	case TK_LE: return LE;
	case TK_GE: return GE;
	case TK_NE: return NE;
	case TK_HASH: return HASH;
	case TK_PUNCT:
		switch (t.t->ch) {
		case '(':
			if (F->lim.depth + 5 * ++F->ex.yy_paren > F->opts->limits.max_nesting)
				fail_at(F, tloc(t.t),
					"expression nested too deeply (limit %d, each '(' counting 5; raise it with --max-nesting)",
					F->opts->limits.max_nesting);
			return '(';
		case ')':
			F->ex.yy_paren--;
			return ')';
		case '+': case '-': case '*': case '/': case '!': case '.': case '<': case '>':
		case '=': case '&': case '|': case '?': case ':': case ',': case '{': case '}':
		case '[': case ']': case ';':
			return t.t->ch;
		default:
			return JUNK;
		}
	case TK_WORD:
		break;
	default:
		return JUNK;
	}
	kw = t.t->u.name->kw;
	if (kw < 0) {
		if (!t.val)
			return UNDECL;
		if (t.val->k == V_NUM) {
			/* the number now: a later #declare may change the binding
			 * in place before the tree is evaluated */
			n = lval->n = leaf(F, AST_NUM, t.t, t.val);
			n->n = t.val->n;
			memcpy(n->v, t.val->v, sizeof n->v);
			return ID_NUM;
		}
		if (t.val->k == V_STR) {
			lval->n = leaf(F, AST_SVAL, t.t, t.val);
			return ID_STR;
		}
		if (t.val->k == V_FN)
			return lex_call(F, t, lval);
		lval->n = leaf(F, AST_OTHER, t.t, t.val);
		return t.val->k == V_SPLINE ? ID_CALL : ID_OTHER;
	}
	switch (kw) { /* the second argument of S(t, kind) */
	case KW_linear_spline: lval->kw = VSPLINE_LINEAR; return SPLKIND;
	case KW_quadratic_spline: lval->kw = VSPLINE_QUADRATIC; return SPLKIND;
	case KW_cubic_spline: lval->kw = VSPLINE_CUBIC; return SPLKIND;
	case KW_natural_spline: lval->kw = VSPLINE_NATURAL; return SPLKIND;
	default: break;
	}
	if (kw == KW_defined) {
		double d = lex_defined(F);
		n = lval->n = leaf(F, AST_NUM, t.t, NULL);
		n->n = 1;
		n->v[0] = d;
		return NUMBER;
	}
	kw = builtin_of(kw);
	switch (eval_op_class(kw)) {
	case KC_CONST:
		n = lval->n = leaf(F, AST_CONST, t.t, NULL);
		n->op = kw;
		return CONST;
	case KC_UNSUP:
		n = lval->n = leaf(F, AST_UNSUP, t.t, NULL);
		n->op = kw;
		return UNSUPFN;
	case KC_FN1:
		lval->kw = kw;
		return FN1;
	case KC_FN:
		lval->kw = kw;
		return FN;
	default:
		lval->kw = kw; /* a component after '.': its code, else EV_NONE */
		return KWORD;
	}
}

static int leaf_class(const struct value *v)
{
	if (!v || v->k == V_MACRO)
		return -1;
	/* a spline's leaf is AST_OTHER too (its token ID_CALL): a tree that
	 * meets another kind there fails in evaluation, as its parse would */
	return v->k == V_NUM ? AST_NUM : v->k == V_STR ? AST_SVAL : AST_OTHER;
}

static struct ast *tree_copy(struct front *F, const struct ast *n, struct ast ***ids, int *nid, int *cap)
{
	struct ast *c;
	const struct ast *e;
	struct ast **link;
	if (!n)
		return NULL;
	c = fa(F, sizeof *c);
	*c = *n;
	c->next = NULL;
	c->a = tree_copy(F, n->a, ids, nid, cap);
	c->b = tree_copy(F, n->b, ids, nid, cap);
	c->c = tree_copy(F, n->c, ids, nid, cap);
	c->list = c->tail = NULL;
	link = &c->list;
	for (e = n->list; e; e = e->next) {
		struct ast *x = tree_copy(F, e, ids, nid, cap);
		*link = x;
		link = &x->next;
		c->tail = x;
	}
	if (n->val && n->tok && n->tok->kind == TK_WORD && n->tok->u.name->kw < 0 &&
	    (n->kind == AST_NUM || n->kind == AST_SVAL || n->kind == AST_OTHER)) {
		if (*nid == *cap) {
			*cap = *cap ? *cap * 2 : 8;
			*ids = xrealloc(*ids, (size_t)*cap * sizeof **ids);
		}
		(*ids)[(*nid)++] = c;
	}
	return c;
}

static size_t xc_slot(const struct front *F, const struct token *t, int start)
{
	uintptr_t h = ((uintptr_t)t >> 3) * 2654435761u + (uintptr_t)start;
	return (size_t)(h ^ (h >> 17)) & (F->ex.nxc_cap - 1);
}

static struct xcache *xc_find(struct front *F, const struct token *t, int start)
{
	size_t i;
	if (!F->ex.nxc_cap)
		return NULL;
	for (i = xc_slot(F, t, start);; i = (i + 1) & (F->ex.nxc_cap - 1)) {
		struct xcache *x = &F->ex.xc[i];
		if (!x->tok)
			return NULL;
		if (x->tok == t && x->start == start)
			return x;
	}
}

static void xc_store(struct front *F, const struct token *t, int start, uint32_t len, bool stop, const struct ast *tree)
{
	struct xcache *x = xc_find(F, t, start);
	struct ast **ids = NULL;
	int nid = 0, cap = 0;
	if (!x) {
		size_t i;
		if ((F->ex.nxc + 1) * 2 > F->ex.nxc_cap) {
			size_t oc = F->ex.nxc_cap, k;
			struct xcache *old = F->ex.xc;
			F->ex.nxc_cap = oc ? oc * 2 : 64;
			F->ex.xc = xmalloc(F->ex.nxc_cap * sizeof *F->ex.xc);
			memset(F->ex.xc, 0, F->ex.nxc_cap * sizeof *F->ex.xc);
			for (k = 0; k < oc; k++)
				if (old[k].tok) {
					for (i = xc_slot(F, old[k].tok, old[k].start); F->ex.xc[i].tok; i = (i + 1) & (F->ex.nxc_cap - 1))
						;
					F->ex.xc[i] = old[k];
				}
			free(old);
		}
		for (i = xc_slot(F, t, start); F->ex.xc[i].tok; i = (i + 1) & (F->ex.nxc_cap - 1))
			;
		x = &F->ex.xc[i];
		F->ex.nxc++;
	} else {
		free(x->ids);
	}
	x->tok = t;
	x->start = start;
	x->len = len;
	x->stop = stop;
	x->tree = tree_copy(F, tree, &ids, &nid, &cap);
	x->ids = ids;
	x->nid = nid;
}

void xc_free(struct front *F)
{
	size_t i;
	for (i = 0; i < F->ex.nxc_cap; i++)
		if (F->ex.xc[i].tok)
			free(F->ex.xc[i].ids);
	free(F->ex.xc);
	F->ex.xc = NULL;
	F->ex.nxc = F->ex.nxc_cap = 0;
}

/* whether the stream is replaying: a loop or a macro body */
bool replaying(const struct front *F, const struct reader *r)
{
	int i;
	if (r->kind == RD_MACRO)
		return true;
	for (i = F->dir.ncond - 1; i >= r->cond_base; i--)
		if (F->dir.cond[i].k == C_WHILE || F->dir.cond[i].k == C_FOR)
			return true;
	return false;
}

/* the cached tree for the expression starting at the peeked token, with its
 * leaves refreshed, and the stream moved past it; NULL when there is none */
static struct ast *xc_reuse(struct front *F, struct xcache *x, struct reader *r)
{
	int i;
	for (i = 0; i < x->nid; i++) {
		struct ast *l = x->ids[i];
		struct binding *b = bref(l->tok->u.name->bind);
		struct value *v = b ? b->val : NULL;
		if (leaf_class(v) != l->kind)
			return NULL;
		if (v->k == V_ARRAY && is_punct(l->tok + 1, '['))
			return NULL;
	}
	for (i = 0; i < x->nid; i++) {
		struct ast *l = x->ids[i];
		struct value *v = bref(l->tok->u.name->bind)->val;
		l->val = v;
		if (l->kind == AST_NUM) {
			l->n = v->n;
			memcpy(l->v, v->v, sizeof l->v);
		}
	}
	F->st.npush = 0;
	r->pos += x->len - 1;
	F->st.ticks += x->len;
	return x->tree;
}

/* One parse of the expression grammar from the stream; the token that
 * ended it goes back to the stream. */
static struct ast *expr_parse(struct front *F, int start, struct src_loc *first)
{
	int saved_paren = F->ex.yy_paren, saved_start = F->ex.yy_start;
	struct ast *a;
	struct tv p = peek(F);
	struct reader *r = rd_top(F);
	const struct token *base = rd_tokens(F, r);
	unsigned long ev0;
	int nrd0 = F->st.nrd;
	size_t pos0 = r->pos;
	bool cacheable = F->st.npush == 1 && r->pos > 0 && p.t == &base[r->pos - 1] && replaying(F, r);
	*first = tloc(p.t);
	if (cacheable) {
		struct xcache *x = xc_find(F, p.t, start);
		if (x && (a = xc_reuse(F, x, r)) != NULL) {
			F->ex.yy_nctx = -1;
			return a;
		}
	}
	F->st.events++;
	ev0 = F->st.events;
	F->ex.yy_start = start;
	F->ex.yy_paren = 0;
	F->ex.yy_nctx = -1;
	F->ex.yy_active++;
	if (sdl_parse(F) != 0 || !F->ex.ast_out)
		fail_at(F, *first, "the expression parser ran out of stack (nesting too deep)");
	F->ex.yy_active--;
	a = F->ex.ast_out;
	F->ex.ast_out = NULL;
	if (cacheable && F->st.events == ev0 && F->st.nrd == nrd0 && rd_top(F)->file == r->file) {
		/* r is still valid: no reader was pushed or popped */
		size_t end = r->pos - (F->ex.ast_stop ? 1u : 0u);
		if (end >= pos0 && (!F->ex.ast_stop || F->ex.yy_last.t == &base[end]))
			xc_store(F, p.t, start, (uint32_t)(end - pos0 + 1), F->ex.ast_stop, a);
	}
	if (F->ex.ast_stop)
		unget(F, F->ex.yy_last);
	F->ex.yy_paren = saved_paren;
	F->ex.yy_start = saved_start;
	return a;
}

/* evaluation of the tree just parsed, with the notes of its context */
static void eval_begin(struct front *F)
{
	F->ex.yy_use_ctx = F->ex.yy_nctx >= 0;
}

static void eval_end(struct front *F)
{
	F->ex.yy_use_ctx = false;
	F->ex.yy_nctx = -1;
}

/* Whether raw token t, after a complete value, ends it for certain: it
 * cannot continue the value, and it is no macro call or directive that
 * could expand into something that does. */
static bool ends_value(const struct token *t, int start)
{
	switch (t->kind) {
	case TK_NUM: case TK_STR:
		return true;
	case TK_WORD:
		return t->u.name->kw >= 0;
	case TK_LE: case TK_GE: case TK_NE:
		return start == START_SUM;
	case TK_PUNCT:
		if (strchr(",{}()[];:", t->ch))
			return true;
		return start == START_SUM && strchr("<>=&|?", t->ch);
	default:
		return false;
	}
}

/* The value when it is a plain literal: a number, or < > around 2 to 5
 * numbers (each with an optional leading '-' after '<' or ','), read
 * straight from the current reader and ended for certain (ends_value).
 * The same number the grammar and the evaluator would give, without
 * them: literal files (mesh data) are mostly this. */
static bool expr_literal(struct front *F, int start, int *terms, struct num *out, struct src_loc *first)
{
	struct reader *r = rd_top(F);
	const struct token *base, *t, *p;
	size_t pos = r->pos, end = r->kind == RD_MACRO ? r->end : SIZE_MAX;
	struct num v;
	if (F->st.npush != 1 || pos == 0)
		return false;
	rd_need(F, r, 32); /* the longest literal: '<' and 5 signed terms */
	base = rd_tokens(F, r);
	p = F->st.push[0].t;
	if (p != &base[pos - 1])
		return false;
	if (p->kind == TK_NUM) {
		if (pos >= end || !ends_value(&base[pos], start))
			return false;
		*out = eval_fill(p->u.num, *terms);
	} else if (p->kind == TK_PUNCT && p->ch == '<') {
		bool after_sep = true;
		memset(&v, 0, sizeof v);
		for (;;) {
			double sign = 1;
			if (pos >= end)
				return false;
			t = &base[pos];
			if (t->kind == TK_PUNCT && t->ch == '>' && !after_sep && v.n >= 2) {
				pos++;
				break;
			}
			if (t->kind == TK_PUNCT && t->ch == '-' && after_sep) {
				sign = -1;
				t = &base[++pos];
				if (pos >= end)
					return false;
			}
			if (t->kind != TK_NUM || v.n == 5)
				return false;
			v.v[v.n++] = sign * t->u.num;
			t = &base[++pos];
			if (pos >= end)
				return false;
			after_sep = t->kind == TK_PUNCT && t->ch == ',';
			if (after_sep && ++pos >= end)
				return false;
			if (after_sep && base[pos].kind == TK_PUNCT && base[pos].ch == '>')
				return false; /* a trailing comma: the grammar's rules */
		}
		if (pos >= end || !ends_value(&base[pos], start))
			return false;
		*out = v;
		*terms = v.n;
	} else {
		return false;
	}
	*first = tloc(p);
	F->st.ticks += pos - r->pos + 1;
	r->pos = pos;
	F->st.npush = 0;
	return true;
}

/* SUM or FULL with the caller's term count */
struct num expr_num(struct front *F, int start, int *terms, struct src_loc *first)
{
	size_t mark = ast_mark(&F->ex.pool);
	struct ast *a;
	struct num r;
	(void)peek(F);
	if (expr_literal(F, start, terms, &r, first))
		return r;
	a = expr_parse(F, start, first);
	eval_begin(F);
	r = eval_num(&F->ev, a, terms);
	eval_end(F);
	ast_release(&F->ex.pool, mark);
	return r;
}

struct num parse_full(struct front *F, int *terms)
{
	struct src_loc l;
	return expr_num(F, START_FULL, terms, &l);
}

static double want_float(struct front *F, struct num r, struct src_loc l)
{
	if (r.n != 1)
		fail_at(F, l, "expected a float, found a %s with %d components", r.n == 5 ? "colour" : "vector", r.n);
	return r.v[0];
}

/* "(" FULL ")" of #if, #while, #case ... */
double parse_cond(struct front *F)
{
	int terms = 1;
	struct src_loc l;
	size_t mark = ast_mark(&F->ex.pool);
	struct ast *a = expr_parse(F, START_COND, &l);
	struct num r;
	eval_begin(F);
	r = eval_num(&F->ev, a, &terms);
	eval_end(F);
	ast_release(&F->ex.pool, mark);
	l = a->loc;
	if (r.n != 1)
		fail_at(F, l, "the condition must be a float, found a %s", r.n == 5 ? "colour" : "vector");
	return r.v[0];
}

double parse_float(struct front *F)
{
	int terms = 1;
	struct src_loc l;
	struct num r = expr_num(F, START_SUM, &terms, &l);
	return want_float(F, r, l);
}

vec3 parse_vector(struct front *F)
{
	int terms = 3;
	struct src_loc l;
	struct num r = expr_num(F, START_SUM, &terms, &l);
	if (r.n > 3)
		fail_at(F, l, "expected a vector, found a colour");
	r = eval_promote(r, 3);
	return v3(r.v[0], r.v[1], r.v[2]);
}

struct lstr *parse_string(struct front *F)
{
	size_t mark = ast_mark(&F->ex.pool);
	struct src_loc l;
	struct ast *a = expr_parse(F, START_STR, &l);
	struct lstr *s;
	eval_begin(F);
	s = eval_str(&F->ev, a);
	eval_end(F);
	ast_release(&F->ex.pool, mark);
	return s;
}

struct num promote(struct num a, int n)
{
	return eval_promote(a, n);
}

struct lstr *lstr_make(struct front *F, const char *s, size_t n)
{
	return eval_lstr(&F->ev, s, n);
}
