/* stream.c - the token stream: readers (files, macro bodies), delivering
 * tokens with their bindings, running directives between any two tokens. */
#include <limits.h>
#include <stdio.h>
#include <string.h>

#include "front/parse_int.h"

void rd_push(struct front *F, enum reader_kind k, unsigned file, size_t pos, size_t end,
		    struct src_loc from)
{
	struct reader *r;
	if (F->st.nrd == F->st.caprd) {
		F->st.caprd = F->st.caprd ? F->st.caprd * 2 : 16;
		F->st.rd = xrealloc(F->st.rd, (size_t)F->st.caprd * sizeof *F->st.rd);
	}
	F->st.events++;
	r = &F->st.rd[F->st.nrd++];
	memset(r, 0, sizeof *r);
	r->kind = k;
	r->file = file;
	r->pos = pos;
	r->end = end;
	r->from = from;
	r->cond_base = F->dir.ncond;
	scope_push(F);
	r->scope = F->sc.nscopes - 1;
}

struct cond *cond_push(struct front *F, enum cond_kind k, struct src_loc l)
{
	struct cond *c;
	if (F->dir.ncond == F->dir.capcond) {
		F->dir.capcond = F->dir.capcond ? F->dir.capcond * 2 : 16;
		F->dir.cond = xrealloc(F->dir.cond, (size_t)F->dir.capcond * sizeof *F->dir.cond);
	}
	if (F->dir.ncond >= 200 + F->opts->limits.max_macro_depth)
		fail_at(F, l, "conditionals and macro calls nested more than %d deep (raise it with --max-macro-depth)",
			200 + F->opts->limits.max_macro_depth);
	c = &F->dir.cond[F->dir.ncond++];
	memset(c, 0, sizeof *c);
	c->k = k;
	c->reader = F->st.nrd - 1;
	c->loc = l;
	return c;
}

const char *cond_word(enum cond_kind k)
{
	switch (k) {
	case C_IF: case C_ELSE: return "#if";
	case C_WHILE: return "#while";
	case C_FOR: return "#for";
	case C_SWITCH: return "#switch";
	case C_MACRO: return "#macro";
	}
	return "#if";
}

/* Leave the top reader (end of an include file or a macro body). */
void rd_pop(struct front *F)
{
	struct reader *r = rd_top(F);
	F->st.events++;
	if (F->ex.yy_active && F->ex.yy_nctx < 0) {
		if (F->st.nrd > F->ex.yy_capctx) {
			F->ex.yy_capctx = F->st.nrd * 2;
			F->ex.yy_ctx = xrealloc(F->ex.yy_ctx, (size_t)F->ex.yy_capctx * sizeof *F->ex.yy_ctx);
		}
		memcpy(F->ex.yy_ctx, F->st.rd, (size_t)F->st.nrd * sizeof *F->st.rd);
		F->ex.yy_nctx = F->st.nrd;
	}
	while (F->dir.ncond > r->cond_base) {
		struct cond *c = &F->dir.cond[F->dir.ncond - 1];
		if (r->kind == RD_FILE) {
			struct src_loc l = c->loc;
			F->dir.ncond--;
			error_at(F, l, "end of file reached but #end expected for this '%s'", cond_word(c->k));
		} else {
			struct src_loc l = c->loc;
			enum cond_kind k = c->k;
			F->dir.ncond--;
			error_at(F, l, "this '%s' is not closed before the end of macro '%s'", cond_word(k),
				 r->macro->name->s);
		}
	}
	scope_pop(F);
	if (r->kind == RD_MACRO)
		F->lim.macro_depth--;
	else
		F->lim.include_depth--;
	F->st.nrd--;
}

/* The next raw token of the current reader, leaving readers that ended. */
static const struct token *raw_get(struct front *F)
{
	for (;;) {
		struct reader *r = rd_top(F);
		const struct token *t;
		rd_need(F, r, 1);
		t = &rd_tokens(F, r)[r->pos];
		if (r->kind == RD_MACRO && r->pos >= r->end) {
			rd_pop(F);
			continue;
		}
		if (t->kind == TK_EOF) {
			if (F->st.nrd == 1) {
				return t;
			}
			rd_pop(F);
			continue;
		}
		r->pos++;
		return t;
	}
}

/* Raw token of the current reader only (directive words, skipping). */
const struct token *raw_here(struct front *F)
{
	struct reader *r = rd_top(F);
	const struct token *t;
	rd_need(F, r, 1);
	t = &rd_tokens(F, r)[r->pos];
	if (t->kind != TK_EOF && !(r->kind == RD_MACRO && r->pos >= r->end))
		r->pos++;
	return t;
}

const struct token *raw_peek_here(struct front *F)
{
	struct reader *r = rd_top(F);
	rd_need(F, r, 1);
	return &rd_tokens(F, r)[r->pos];
}

/* Skip raw tokens to the directive that ends the current block.  want_else:
 * also stop at #else / #elseif; want_case: at #case / #range / #else.
 * Returns the keyword of the directive found (its word consumed). */
int skip_block(struct front *F, struct src_loc open, const char *what, bool want_else, bool want_case,
		      int depth)
{
	struct reader *r = rd_top(F);
	const struct token *tok = rd_tokens(F, r);
	for (;;) {
		const struct token *t;
		rd_need(F, r, 1);
		t = &tok[r->pos];
		if (t->kind == TK_EOF || (r->kind == RD_MACRO && r->pos >= r->end))
			fail_at(F, open, "end of file reached but #end expected for this '%s'", what);
		r->pos++;
		if (t->kind != TK_HASH)
			continue;
		t = &tok[r->pos];
		if (t->kind != TK_WORD)
			continue;
		switch (t->u.name->kw) {
		case KW_if: case KW_ifdef: case KW_ifndef: case KW_switch:
		case KW_while: case KW_for: case KW_macro:
			depth++;
			break;
		case KW_end:
			if (depth == 0) {
				r->pos++;
				return KW_end;
			}
			depth--;
			break;
		case KW_else:
			if (depth == 0 && (want_else || want_case)) {
				r->pos++;
				return KW_else;
			}
			break;
		case KW_elseif:
			if (depth == 0 && want_else) {
				r->pos++;
				return KW_elseif;
			}
			break;
		case KW_case: case KW_range:
			if (depth == 0 && want_case) {
				r->pos++;
				return t->u.name->kw;
			}
			break;
		default:
			break;
		}
	}
}

/* double to int without undefined behaviour: saturates, NaN gives 0 */
/* Lexer errors were reported already: abandon the statement silently. */
STRAHL_NORETURN void fail_silent(struct front *F)
{
	if (F->err.stop)
		longjmp(*F->err.recover, 1);
	/* a loop or macro body replays its bad token on every pass: abandoning
	 * the same statement without a new message would let the loop run to
	 * its iteration limit, so these count against max_errors too */
	if (++F->err.nsilent >= F->opts->limits.max_errors) {
		struct src_loc none = { 0, 0, 0 };
		F->err.stop = true;
		diag_msg(&F->err.diag, DIAG_ERROR, none,
			 "stopping: input already reported as erroneous was read %d times "
			 "(a loop or macro over it; raise the limit with --max-errors)", F->err.nsilent);
		longjmp(*F->err.recover, 1);
	}
	longjmp(*F->err.recover, 2);
}

struct tv peek(struct front *F)
{
	struct tv t = next(F);
	unget(F, t);
	return t;
}

/* Pushed-back tokens of a name that was just (re)bound see the new value. */
void refresh_push(struct front *F, struct name *nm)
{
	int i;
	for (i = 0; i < F->st.npush; i++) {
		if (F->st.push[i].t->kind == TK_WORD && F->st.push[i].t->u.name == nm) {
			struct binding *b = bref(nm->bind);
			F->st.push[i].val = b ? b->val : NULL;
		}
	}
}

struct name *raw_name(struct front *F, const char *after)
{
	const struct token *t = raw_here(F);
	if (t->kind != TK_WORD)
		fail_at(F, tloc(t), "expected an identifier after '%s'", after);
	if (t->u.name->kw >= 0)
		fail_at(F, tloc(t), "expected an identifier after '%s', found keyword '%s'", after,
			t->u.name->s);
	return t->u.name;
}

void raw_expect(struct front *F, int ch, const char *after)
{
	const struct token *t = raw_here(F);
	if (!is_punct(t, ch))
		fail_at(F, tloc(t), "expected '%c' after '%s'", ch, after);
}

struct tv next_tok(struct front *F)
{
	for (;;) {
		const struct token *t;
		struct tv r;
		if (F->st.npush) {
			r = F->st.push[--F->st.npush];
			if (r.t->kind == TK_HASH && !F->st.nodir) {
				directive(F, r.t);
				continue;
			}
			if (r.val && r.val->k == V_MACRO && !F->st.nodir) {
				/* a macro's name a look-ahead left for later */
				invoke_macro(F, r.t, r.val->p);
				continue;
			}
			return r;
		}
		t = raw_get(F);
		if ((++F->st.ticks & 4095) == 0 && F->opts->cancel && *F->opts->cancel) {
			struct src_loc none = { 0, 0, 0 };
			diag_msg(&F->err.diag, DIAG_ERROR, none, "interrupted");
			F->err.stop = true;
			longjmp(*F->err.recover, 1);
		}
		if (t->kind == TK_PUNCT) {
			if (t->ch == '{') {
				F->err.bal++;
				if (F->err.nbrace == F->err.capbrace) {
					F->err.capbrace = F->err.capbrace ? F->err.capbrace * 2 : 64;
					F->err.brace = xrealloc(F->err.brace, F->err.capbrace * sizeof *F->err.brace);
				}
				F->err.brace[F->err.nbrace++] = tloc(t);
			} else if (t->ch == '}') {
				F->err.bal--;
				if (F->err.nbrace)
					F->err.nbrace--;
			}
		}
		r.t = t;
		r.val = NULL;
		F->st.elem = NULL;
		if (t->kind == TK_HASH) {
			if (F->st.nodir)
				return r;
			directive(F, t);
			continue;
		}
		if (t->kind == TK_ERROR)
			fail_silent(F);
		if (F->opts->features)
			feature_seen(F, t);
		if (t->kind == TK_WORD && t->u.name->kw < 0) {
			struct binding *b = bref(t->u.name->bind);
			if (b && b->val && b->val->k == V_MACRO) {
				if (F->st.nodir) { /* called when it is read for real */
					r.val = b->val;
					return r;
				}
				invoke_macro(F, t, b->val->p);
				continue;
			}
			r.val = b ? b->val : NULL;
			while (r.val && r.val->k == V_ARRAY && is_punct(raw_peek_here(F), '[')) {
				/* A[i][j] is one token carrying the element (SDL_SUBSET 0);
				 * an element that is an array takes subscripts of its own */
				struct value **slot;
				F->st.events++;
				slot = array_slot(F, r.val->p, tloc(t));
				if (!*slot)
					fail_at(F, tloc(t), "array element of '%s' used before it was assigned",
						t->u.name->s);
				r.val = *slot;
				F->st.elem = slot;
			}
		}
		return r;
	}
}

/* A look at the next token that leaves a directive or a macro call for
 * later: the lookahead after a complete declaration value must not run
 * the next #declare, or a macro that uses the name, before this one is
 * bound (POV-Ray's Ok_To_Declare). */
struct tv peek_nodir(struct front *F)
{
	struct tv t;
	F->st.nodir++;
	t = next(F);
	F->st.nodir--;
	unget(F, t);
	return t;
}

void expect(struct front *F, int ch, const char *ctx)
{
	struct tv t = next(F);
	if (!tpunct(t, ch)) {
		char w[128];
		if (ctx)
			snprintf(w, sizeof w, "'%c' %s", ch, ctx);
		else
			snprintf(w, sizeof w, "'%c'", ch);
		fail_expected(F, t, w);
	}
}

bool accept_punct(struct front *F, int ch)
{
	struct tv t = next(F);
	if (tpunct(t, ch))
		return true;
	unget(F, t);
	return false;
}

bool accept_kw(struct front *F, int kw)
{
	struct tv t = next(F);
	if (tkw(t) == kw)
		return true;
	unget(F, t);
	return false;
}

void optional_comma(struct front *F)
{
	(void)accept_punct(F, ',');
}

