/* stream.c - the token stream: readers (files, macro bodies), delivering
 * tokens with their bindings, running directives between any two tokens. */
#include <limits.h>
#include <stdio.h>
#include <string.h>

#include "front/parse_int.h"

/* ---- readers ------------------------------------------------------------- */

struct reader *rd_top(struct front *F) { return &F->rd[F->nrd - 1]; }

void rd_push(struct front *F, enum reader_kind k, unsigned file, size_t pos, size_t end,
		    struct src_loc from)
{
	struct reader *r;
	if (F->nrd == F->caprd) {
		F->caprd = F->caprd ? F->caprd * 2 : 16;
		F->rd = xrealloc(F->rd, (size_t)F->caprd * sizeof *F->rd);
	}
	F->events++;
	r = &F->rd[F->nrd++];
	memset(r, 0, sizeof *r);
	r->kind = k;
	r->file = file;
	r->pos = pos;
	r->end = end;
	r->from = from;
	r->cond_base = F->ncond;
	scope_push(F);
	r->scope = F->nscopes - 1;
}

struct cond *cond_push(struct front *F, enum cond_kind k, struct src_loc l)
{
	struct cond *c;
	if (F->ncond == F->capcond) {
		F->capcond = F->capcond ? F->capcond * 2 : 16;
		F->cond = xrealloc(F->cond, (size_t)F->capcond * sizeof *F->cond);
	}
	if (F->ncond >= 200 + F->opts->limits.max_macro_depth)
		fail_at(F, l, "conditionals and macro calls nested more than %d deep (raise it with --max-macro-depth)",
			200 + F->opts->limits.max_macro_depth);
	c = &F->cond[F->ncond++];
	memset(c, 0, sizeof *c);
	c->k = k;
	c->reader = F->nrd - 1;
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
	F->events++;
	if (F->yy_active && F->yy_nctx < 0) {
		if (F->nrd > F->yy_capctx) {
			F->yy_capctx = F->nrd * 2;
			F->yy_ctx = xrealloc(F->yy_ctx, (size_t)F->yy_capctx * sizeof *F->yy_ctx);
		}
		memcpy(F->yy_ctx, F->rd, (size_t)F->nrd * sizeof *F->rd);
		F->yy_nctx = F->nrd;
	}
	while (F->ncond > r->cond_base) {
		struct cond *c = &F->cond[F->ncond - 1];
		if (r->kind == RD_FILE) {
			struct src_loc l = c->loc;
			F->ncond--;
			error_at(F, l, "end of file reached but #end expected for this '%s'", cond_word(c->k));
		} else {
			struct src_loc l = c->loc;
			enum cond_kind k = c->k;
			F->ncond--;
			error_at(F, l, "this '%s' is not closed before the end of macro '%s'", cond_word(k),
				 r->macro->name->s);
		}
	}
	scope_pop(F);
	if (r->kind == RD_MACRO)
		F->macro_depth--;
	else
		F->include_depth--;
	F->nrd--;
}

const struct token *rd_tokens(struct front *F, const struct reader *r)
{
	return r->kind == RD_MACRO ? r->macro->tok : F->files[r->file].tok;
}

/* The tokens of r through r->pos + k exist (or its TK_EOF does). */
void rd_need(struct front *F, const struct reader *r, size_t k)
{
	if (r->pos + k >= F->shi && r->kind == RD_FILE && r->file == F->sfile)
		stream_fill(F, r->pos + k + 1);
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
			if (F->nrd == 1) {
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

bool is_word(const struct token *t, int kw)
{
	return t->kind == TK_WORD && t->u.name->kw == kw;
}

bool is_punct(const struct token *t, int ch)
{
	return t->kind == TK_PUNCT && t->ch == ch;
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
	if (F->stop)
		longjmp(*F->recover, 1);
	/* a loop or macro body replays its bad token on every pass: abandoning
	 * the same statement without a new message would let the loop run to
	 * its iteration limit, so these count against max_errors too */
	if (++F->nsilent >= F->opts->limits.max_errors) {
		struct src_loc none = { 0, 0, 0 };
		F->stop = true;
		diag_msg(&F->diag, DIAG_ERROR, none,
			 "stopping: input already reported as erroneous was read %d times "
			 "(a loop or macro over it; raise the limit with --max-errors)", F->nsilent);
		longjmp(*F->recover, 1);
	}
	longjmp(*F->recover, 2);
}

void unget(struct front *F, struct tv t)
{
	if (F->npush == F->cappush) {
		F->cappush = F->cappush ? F->cappush * 2 : 16;
		F->push = xrealloc(F->push, (size_t)F->cappush * sizeof *F->push);
	}
	F->push[F->npush++] = t;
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
	for (i = 0; i < F->npush; i++) {
		if (F->push[i].t->kind == TK_WORD && F->push[i].t->u.name == nm) {
			struct binding *b = bref(nm->bind);
			F->push[i].val = b ? b->val : NULL;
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

static struct tv next_tok(struct front *F)
{
	for (;;) {
		const struct token *t;
		struct tv r;
		if (F->npush) {
			r = F->push[--F->npush];
			if (r.t->kind == TK_HASH && !F->nodir) {
				directive(F, r.t);
				continue;
			}
			return r;
		}
		t = raw_get(F);
		if ((++F->ticks & 4095) == 0 && F->opts->cancel && *F->opts->cancel) {
			struct src_loc none = { 0, 0, 0 };
			diag_msg(&F->diag, DIAG_ERROR, none, "interrupted");
			F->stop = true;
			longjmp(*F->recover, 1);
		}
		if (t->kind == TK_PUNCT) {
			if (t->ch == '{') {
				F->bal++;
				if (F->nbrace == F->capbrace) {
					F->capbrace = F->capbrace ? F->capbrace * 2 : 64;
					F->brace = xrealloc(F->brace, F->capbrace * sizeof *F->brace);
				}
				F->brace[F->nbrace++] = tloc(t);
			} else if (t->ch == '}') {
				F->bal--;
				if (F->nbrace)
					F->nbrace--;
			}
		}
		r.t = t;
		r.val = NULL;
		if (t->kind == TK_HASH) {
			if (F->nodir)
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
				invoke_macro(F, t, b->val->p);
				continue;
			}
			r.val = b ? b->val : NULL;
			if (r.val && r.val->k == V_ARRAY && is_punct(raw_peek_here(F), '[')) {
				/* A[i][j] is one token carrying the element (SDL_SUBSET 0) */
				struct value **slot;
				F->events++;
				slot = array_slot(F, r.val->p, tloc(t));
				if (!*slot)
					fail_at(F, tloc(t), "array element of '%s' used before it was assigned",
						t->u.name->s);
				r.val = *slot;
			}
		}
		return r;
	}
}

/* The next token (a parser may hold the last one as its lookahead). */
struct tv next(struct front *F)
{
	struct tv r = next_tok(F);
	F->tv_last = r.t;
	return r;
}

/* A look at the next token that leaves a directive for later: the
 * lookahead after a complete declaration value must not run the next
 * #declare before this one is bound (POV-Ray's Ok_To_Declare). */
struct tv peek_nodir(struct front *F)
{
	struct tv t;
	F->nodir++;
	t = next(F);
	F->nodir--;
	unget(F, t);
	return t;
}

/* ---- token descriptions -------------------------------------------------- */

int tkw(struct tv t)
{
	return t.t->kind == TK_WORD ? t.t->u.name->kw : KW_NONE;
}

bool tpunct(struct tv t, int ch)
{
	return t.t->kind == TK_PUNCT && t.t->ch == ch;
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

int front_kw(const struct token *t)
{
	return t && t->kind == TK_WORD ? t->u.name->kw : KW_NONE;
}

void *front_alloc(struct front *F, size_t n)
{
	return fa(F, n);
}
