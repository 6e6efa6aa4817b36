/* directive.c - directives: #if #ifdef #switch #while #for #end #break,
 * #version, #debug/#warning/#error, the directive dispatcher. */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "front/fileio.h"
#include "front/parse_int.h"

static struct cond *cond_top(struct front *F)
{
	if (F->dir.ncond > rd_top(F)->cond_base)
		return &F->dir.cond[F->dir.ncond - 1];
	return NULL;
}

/* The budget for all loops of one compilation together: nested loops each
 * under the per-loop limit would otherwise multiply (1e5 x 1e5).  Zero means
 * ten times the per-loop limit, saturating. */
static long long loop_total_limit(const struct compile_limits *lim)
{
	long long per = lim->max_loop_iterations;
	if (lim->max_total_iterations > 0)
		return lim->max_total_iterations;
	if (per <= 0)
		return 0;
	return per > LLONG_MAX / 10 ? LLONG_MAX : per * 10;
}

static void loop_limit(struct front *F, struct cond *c)
{
	long long total = loop_total_limit(&F->opts->limits);
	if (++c->iterations > F->opts->limits.max_loop_iterations) {
		struct src_loc l = c->loc;
		enum cond_kind k = c->k;
		F->dir.ncond = (int)(c - F->dir.cond);
		fail_at(F, l, "%s loop exceeded %ld iterations (raise it with --max-iterations)",
			cond_word(k), F->opts->limits.max_loop_iterations);
	}
	if (++F->dir.loop_total > total) {
		/* the budget is spent for every loop still to run: stop here
		 * rather than report each remaining loop */
		diag_msg(&F->err.diag, DIAG_ERROR, c->loc,
			 "%s loop: the loops of this scene exceeded %lld iterations in total "
			 "(raise it with --max-total-iterations)", cond_word(c->k), total);
		context_notes(F);
		F->dir.ncond = (int)(c - F->dir.cond);
		F->err.stop = true;
		longjmp(*F->err.recover, 1);
	}
}

/* Run a block directive's header; when it fails, skip the block to its
 * #end so that the #end does not count as a second error. */
#define GUARDED_HEADER(F, at, what, code)                                    \
	do {                                                                  \
		jmp_buf jb_, *outer_ = (F)->err.recover;                          \
		int rc_;                                                      \
		(F)->err.recover = &jb_;                                          \
		if ((rc_ = setjmp(jb_)) == 0) {                               \
			code;                                                 \
			(F)->err.recover = outer_;                                \
		} else {                                                      \
			(F)->err.recover = outer_;                                \
			if (!(F)->err.stop) {                                     \
				(F)->st.npush = 0;                               \
				skip_block((F), (at), (what), false, false, 0); \
			}                                                     \
			longjmp(*outer_, (F)->err.stop ? 1 : 2);                  \
		}                                                             \
	} while (0)

static void dir_if(struct front *F, struct src_loc at)
{
	double v = 0;
	GUARDED_HEADER(F, at, "#if", v = parse_cond(F));
	for (;;) {
		int kw;
		if (fabs(v) > EPS) {
			cond_push(F, C_IF, at);
			return;
		}
		kw = skip_block(F, at, "#if", true, false, 0);
		if (kw == KW_end)
			return;
		if (kw == KW_else) {
			cond_push(F, C_ELSE, at);
			return;
		}
		v = parse_cond(F); /* #elseif */
	}
}

static void dir_ifdef(struct front *F, struct src_loc at, bool want)
{
	struct name *nm;
	const struct token *t;
	bool def;
	raw_expect(F, '(', want ? "#ifdef" : "#ifndef");
	t = raw_here(F);
	if (t->kind != TK_WORD)
		fail_at(F, tloc(t), "expected an identifier in '%s'", want ? "#ifdef" : "#ifndef");
	nm = t->u.name;
	def = nm->bind != NULL;
	if (def && is_punct(raw_peek_here(F), '[')) {
		/* #ifdef (A[i]): whether the element is assigned */
		struct binding *b = bref(nm->bind);
		struct value **slot;
		if (!b->val || b->val->k != V_ARRAY)
			fail_at(F, tloc(raw_peek_here(F)), "'%s' is not an array", nm->s);
		slot = array_slot(F, b->val->p, tloc(t));
		while (*slot && (*slot)->k == V_ARRAY && is_punct(raw_peek_here(F), '['))
			slot = array_slot(F, (*slot)->p, tloc(t)); /* M[i][j] of an array of arrays */
		def = *slot != NULL;
	}
	raw_expect(F, ')', nm->s);
	if (def == want) {
		cond_push(F, C_IF, at);
		return;
	}
	if (skip_block(F, at, want ? "#ifdef" : "#ifndef", false, true, 0) == KW_else)
		cond_push(F, C_ELSE, at);
}

/* Look for the next matching clause of the switch on top. */
static void switch_clauses(struct front *F, struct cond *c, int kw)
{
	for (;;) {
		bool match = false;
		if (kw == KW_end) {
			F->dir.ncond--;
			return;
		}
		if (kw == KW_case) {
			double v = parse_cond(F);
			match = fabs(v - c->sval) < EPS;
		} else if (kw == KW_range) {
			double lo, hi;
			struct tv t = next(F);
			if (!is_punct(t.t, '('))
				fail_at(F, tloc(t.t), "expected '(' after '#range'");
			lo = parse_float(F);
			optional_comma(F);
			hi = parse_float(F);
			t = next(F);
			if (!is_punct(t.t, ')'))
				fail_at(F, tloc(t.t), "expected ')' to close '#range'");
			match = lo <= c->sval && c->sval <= hi;
		} else {
			match = true; /* #else */
		}
		if (match) {
			c->matched = true;
			return;
		}
		kw = skip_block(F, c->loc, "#switch", false, true, 0);
	}
}

static void dir_switch(struct front *F, struct src_loc at)
{
	double v = 0;
	GUARDED_HEADER(F, at, "#switch", v = parse_cond(F));
	struct cond *c = cond_push(F, C_SWITCH, at);
	int kw;
	c->sval = v;
	kw = skip_block(F, at, "#switch", false, true, 0);
	if (kw == KW_else)
		fail_at(F, at, "'#else' before the first '#case' or '#range' of this '#switch'");
	switch_clauses(F, &F->dir.cond[F->dir.ncond - 1], kw);
}

/* Skip a balanced ( ... ) of raw tokens. */
static void skip_parens(struct front *F)
{
	int depth = 0;
	for (;;) {
		const struct token *t = raw_here(F);
		if (t->kind == TK_EOF)
			return;
		if (is_punct(t, '('))
			depth++;
		else if (is_punct(t, ')') && --depth <= 0)
			return;
	}
}

static void dir_while(struct front *F, struct src_loc at)
{
	size_t pos = rd_top(F)->pos;
	double v = 0;
	GUARDED_HEADER(F, at, "#while", v = parse_cond(F));
	if (fabs(v) > EPS) {
		struct cond *c = cond_push(F, C_WHILE, at);
		c->pos = pos;
	} else {
		skip_block(F, at, "#while", false, false, 0);
	}
}

static bool for_continues(double i, double end, double step)
{
	return step > 0 ? i <= end + EPS : i >= end - EPS;
}

static void for_header(struct front *F, struct src_loc at, struct name **nmp, double *ap, double *bp,
		       double *sp)
{
	struct name *nm;
	double a, b, step = 1;
	struct tv t;
	raw_expect(F, '(', "#for");
	{
		const struct token *t0 = raw_peek_here(F);
		struct binding *b0 = t0->kind == TK_WORD && t0->u.name->kw < 0 ? bref(t0->u.name->bind) : NULL;
		if (b0 && b0->val && b0->val->k == V_MACRO)
			fail_at(F, tloc(t0), "cannot use macro '%s' as the '#for' loop variable", t0->u.name->s);
	}
	nm = raw_name(F, "#for (");
	optional_comma(F);
	a = parse_float(F);
	optional_comma(F);
	b = parse_float(F);
	t = next(F);
	if (is_punct(t.t, ','))
		t = next(F);
	if (!is_punct(t.t, ')')) {
		unget(F, t);
		step = parse_float(F);
		t = next(F);
		if (!is_punct(t.t, ')'))
			fail_at(F, tloc(t.t), "expected ')' to close '#for ('");
	}
	if (step == 0)
		fail_at(F, at, "#for loop increment must be non-zero");
	*nmp = nm;
	*ap = a;
	*bp = b;
	*sp = step;
}

static void dir_for(struct front *F, struct src_loc at)
{
	struct name *nm = NULL;
	double a = 0, b = 0, step = 1;
	GUARDED_HEADER(F, at, "#for", for_header(F, at, &nm, &a, &b, &step));
	declare_local(F, nm, val_float(F, a, at));
	if (for_continues(a, b, step)) {
		struct cond *c = cond_push(F, C_FOR, at);
		c->var = nm;
		c->end = b;
		c->step = step;
		c->pos = rd_top(F)->pos;
	} else {
		skip_block(F, at, "#for", false, false, 0);
	}
}

static void dir_end(struct front *F, struct src_loc at)
{
	struct cond *c = cond_top(F);
	struct reader *r = rd_top(F);
	if (!c) {
		if (r->kind == RD_MACRO) {
			rd_pop(F);
			return;
		}
		fail_at(F, at, "'#end' without an open '#if', '#while', '#for', '#switch' or '#macro'");
	}
	switch (c->k) {
	case C_IF: case C_ELSE: case C_SWITCH:
		F->dir.ncond--;
		return;
	case C_WHILE: {
		size_t after = r->pos;
		double v;
		if (c->failed) {
			F->dir.ncond--;
			return;
		}
		loop_limit(F, c);
		r->pos = c->pos;
		v = parse_cond(F);
		if (!(fabs(v) > EPS)) {
			r->pos = after;
			F->dir.ncond--;
		}
		return;
	}
	case C_FOR: {
		struct binding *b = bref(c->var->bind);
		double i;
		if (c->failed) {
			F->dir.ncond--;
			return;
		}
		if (!b || b->val->k != V_NUM || b->val->n != 1)
			fail_at(F, c->loc, "#for loop variable '%s' must remain defined and a float during the loop",
				c->var->s);
		i = b->val->v[0] + c->step;
		if (!isfinite(i)) {
			struct src_loc at0 = c->loc;
			double v0 = b->val->v[0], s0 = c->step;
			F->dir.ncond--; /* the loop ends here */
			fail_at(F, at0, "#for loop variable '%s' overflows: %g + %g is not a finite number", c->var->s,
				v0, s0);
		}
		b->val->v[0] = i; /* numeric values held by bindings are never shared */
		loop_limit(F, c); /* every pass, as #while counts them */
		if (for_continues(i, c->end, c->step)) {
			r->pos = c->pos;
		} else {
			F->dir.ncond--;
		}
		return;
	}
	case C_MACRO:
		F->dir.ncond--;
		return;
	}
}

static void dir_break(struct front *F, struct src_loc at)
{
	int i, ifs = 0;
	for (i = F->dir.ncond - 1; i >= rd_top(F)->cond_base; i--) {
		struct cond *c = &F->dir.cond[i];
		if (c->k == C_WHILE || c->k == C_FOR || c->k == C_SWITCH) {
			skip_block(F, at, "#break", false, false, ifs);
			F->dir.ncond = i;
			return;
		}
		ifs++;
	}
	if (rd_top(F)->kind == RD_MACRO) {
		F->dir.ncond = rd_top(F)->cond_base;
		rd_pop(F);
		return;
	}
	fail_at(F, at, "'#break' outside of a loop, '#switch' or macro");
}

static void dir_version(struct front *F, struct src_loc at)
{
	double v;
	struct tv t = next(F);
	if (t.t->kind != TK_WORD || strcmp(t.t->u.name->s, "unofficial") != 0)
		unget(F, t);
	v = parse_float(F);
	if (eval_dtoi(v * 100 + 0.5) > 371)
		fail_at(F, at, "this scene requires POV-Ray version %g or later; strahl reads 3.7", v);
	/* POV-Ray counts every #version that runs, in the main file, an
	 * include file (colors.inc sets 3.5 and restores the version before)
	 * or a macro: the last one decides the scene's version (gamma, the
	 * 3.7 defaults); with none at all the scene is a 3.6.2 one, while
	 * 'version' still reads 3.7. */
	F->ev.version = eval_dtoi(v * 100 + 0.5);
	F->lang.version_given = true;
	F->scene->version_given = true;
	F->scene->version = F->ev.version;
	t = next(F);
	if (!is_punct(t.t, ';'))
		unget(F, t);
}

static void dir_message(struct front *F, struct src_loc at, int kw)
{
	struct lstr *raw = parse_string(F);
	FILE *o = F->opts->debug_out ? F->opts->debug_out : F->opts->diag ? F->opts->diag : stderr;
	if (kw == KW_debug) {
		if (!F->opts->quiet || F->opts->debug_out) {
			stream_settle(F);
			if (F->src.lexstop)
				longjmp(*F->err.recover, 1);
			fputs(raw->s, o);
		}
	} else if (kw == KW_warning) {
		warn_at(F, at, "#warning: %s", raw->s);
	} else {
		diag_msg(&F->err.diag, DIAG_ERROR, at, "#error: %s", raw->s);
		context_notes(F);
		F->err.stop = true;
		longjmp(*F->err.recover, 1);
	}
}

void directive(struct front *F, const struct token *hash)
{
	const struct token *t = raw_peek_here(F);
	F->st.events++;
	struct src_loc at = tloc(hash);
	struct cond *c;
	if (t->kind != TK_WORD)
		return; /* '#' before another token is dropped, as in POV-Ray */
	if (t->u.name->kw < 0) {
		struct binding *b = bref(t->u.name->bind);
		if (b && b->val && b->val->k == V_MACRO) {
			raw_here(F);
			invoke_macro(F, t, b->val->p);
		}
		return;
	}
	switch (t->u.name->kw) {
	case KW_declare: raw_here(F); dir_declare(F, at, false); return;
	case KW_local: raw_here(F); dir_declare(F, at, true); return;
	case KW_undef: raw_here(F); dir_undef(F, at); return;
	case KW_if: raw_here(F); dir_if(F, at); return;
	case KW_ifdef: raw_here(F); dir_ifdef(F, at, true); return;
	case KW_ifndef: raw_here(F); dir_ifdef(F, at, false); return;
	case KW_while: raw_here(F); dir_while(F, at); return;
	case KW_for: raw_here(F); dir_for(F, at); return;
	case KW_switch: raw_here(F); dir_switch(F, at); return;
	case KW_macro: raw_here(F); dir_macro(F, at); return;
	case KW_include: raw_here(F); dir_include(F, at); return;
	case KW_version: raw_here(F); dir_version(F, at); return;
	case KW_default: raw_here(F); parse_default(F); return;
	case KW_debug: case KW_warning: case KW_error: {
		int kw = t->u.name->kw;
		raw_here(F);
		dir_message(F, at, kw);
		return;
	}
	case KW_render: case KW_statistics:
		raw_here(F);
		dir_message(F, at, KW_debug);
		return;
	case KW_end: raw_here(F); dir_end(F, at); return;
	case KW_break: raw_here(F); dir_break(F, at); return;
	case KW_else: case KW_elseif:
		raw_here(F);
		c = cond_top(F);
		if (c && c->k == C_IF) {
			skip_block(F, at, "#if", false, false, 0);
			F->dir.ncond--;
			return;
		}
		if (c && c->k == C_SWITCH && t->u.name->kw == KW_else)
			return; /* falls through into the #else body */
		fail_at(F, at, "'#%s' without a matching '#if'", t->u.name->s);
	case KW_case: case KW_range:
		raw_here(F);
		c = cond_top(F);
		if (!c || c->k != C_SWITCH)
			fail_at(F, at, "'#%s' outside of a '#switch'", t->u.name->s);
		skip_parens(F); /* fall-through: the header is ignored */
		return;
	case KW_fopen: raw_here(F); dir_fopen(F, at); return;
	case KW_fclose: raw_here(F); dir_fclose(F, at); return;
	case KW_read: raw_here(F); dir_read(F, at); return;
	case KW_write: raw_here(F); dir_write(F, at); return;
	default:
		return;
	}
}
