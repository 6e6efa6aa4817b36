/* parse.c - token stream, directives, and the scene items of the language.
 *
 * The stream sits between the token arrays (one per file, lexed once by
 * grammar/scene.l; the main file's on demand, into a window that drops what
 * the parser has passed) and the parsers: it runs directives between any
 * two tokens, replays loops from the stored tokens and macro bodies from
 * their copies (no re-lexing), and hands identifiers out with a snapshot
 * of their current binding and their type, as POV-Ray's tokenizer does
 * (SDL_SUBSET 0, 4).
 * Names are interned and shallow-bound (name->bind is the innermost visible
 * binding), so a lookup is one pointer load.
 *
 * Values -- every float, vector, colour and string -- are read by the bison
 * grammar (grammar/scene.y, through sdl_lex below) into trees that
 * src/eval evaluates.  The scene items (objects, textures, lights, camera,
 * settings) are read here by keyword-driven item tables, the way POV-Ray's
 * own parser reads them: "the first token decides", items in any order,
 * the last one wins; each item builds its part of the scene graph from the
 * values the evaluator hands back.  Nested parses (#if conditions, #declare
 * values, macro arguments) are plain recursive calls.  Errors longjmp to
 * the statement loop, which skips the rest of the statement by brace
 * balance (no cascades); the compile runs on a thread with a 1 GiB stack
 * so that limits.max_nesting, not the C stack, bounds nesting.
 */
#include <errno.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <fcntl.h>
#include <unistd.h>

#include "front/features.h"
#include <pthread.h>

#include "eval/eval.h"
#include "front/ast.h"
#include "front/front.h"
#include "front/items.h"
#include "front/keywords.h"
#include "render/text.h"
#include "expr.tab.h"
#include "scene.tab.h"
#include "util/arena.h"

#define EPS 1e-10

static void *fa(struct front *F, size_t n) { return arena_alloc(F->arena, n); }
static void *sa(struct front *F, size_t n) { return scene_alloc(F->scene, n); }

static struct src_loc tloc(const struct token *t)
{
	struct src_loc l;
	l.file = t->file;
	l.line = t->line;
	l.col = t->col;
	return l;
}

/* ---- diagnostics ------------------------------------------------------- */

static const struct diag_file *dfile(void *user, unsigned idx)
{
	struct front *F = user;
	return idx < F->nfiles ? &F->dfiles[idx] : NULL;
}

static void context_notes(struct front *F)
{
	int i;
	const struct reader *rd = F->rd;
	int nrd = F->nrd;
	if (F->yy_use_ctx) {
		/* an expression evaluated after its parse read past the end of
		 * the macro or file it came from: the readers of that moment */
		rd = F->yy_ctx;
		nrd = F->yy_nctx;
	}
	for (i = nrd - 1; i > 0; i--) {
		const struct reader *r = &rd[i];
		if (nrd > 12 && i == nrd - 6) {
			struct src_loc none = { 0, 0, 0 };
			diag_msg(&F->diag, DIAG_NOTE, none, "(%d more nested macro calls or includes)", nrd - 11);
			i = 6;
			continue;
		}
		if (r->kind == RD_MACRO)
			diag_msg(&F->diag, DIAG_NOTE, r->from, "in macro '%s' called here", r->macro->name->s);
		else
			diag_msg(&F->diag, DIAG_NOTE, r->from, "in file included from here");
	}
	F->yy_use_ctx = false;
}

static void check_error_limit(struct front *F)
{
	if (F->diag.nerrors >= F->opts->limits.max_errors && !F->stop) {
		struct src_loc none = { 0, 0, 0 };
		F->stop = true;
		diag_msg(&F->diag, DIAG_NOTE, none, "too many errors (%d), stopping", F->diag.nerrors);
		F->diag.nerrors--; /* the note is not an error */
		F->diag.nerrors++;
	}
}

/* A warning: parsing goes on. */
void front_warn(struct front *F, struct src_loc l, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	diag_vmsg(&F->diag, DIAG_WARNING, l, fmt, ap);
	va_end(ap);
}
#define warn_at front_warn

#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static void note_at(struct front *F, struct src_loc l, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	diag_vmsg(&F->diag, DIAG_NOTE, l, fmt, ap);
	va_end(ap);
}

/* An error that abandons the current statement. */
void front_fail(struct front *F, struct src_loc l, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	diag_vmsg(&F->diag, DIAG_ERROR, l, fmt, ap);
	va_end(ap);
	context_notes(F);
	check_error_limit(F);
	longjmp(*F->recover, 1);
}
#define fail_at front_fail

/* An error after which parsing goes on. */
#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static void error_at(struct front *F, struct src_loc l, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	diag_vmsg(&F->diag, DIAG_ERROR, l, fmt, ap);
	va_end(ap);
	context_notes(F);
	check_error_limit(F);
	if (F->stop)
		longjmp(*F->recover, 1);
}

static void stream_settle(struct front *F);

static int lex_err_cb(void *user, unsigned file, unsigned line, unsigned col, const char *msg)
{
	struct front *F = user;
	struct src_loc l;
	stream_settle(F); /* the main file's errors come first */
	if (F->stop)
		return 1;
	l.file = file;
	l.line = line;
	l.col = col;
	diag_msg(&F->diag, DIAG_ERROR, l, "%s", msg);
	check_error_limit(F);
	return F->stop;
}

/* ---- files --------------------------------------------------------------- */

/* files this big are mapped rather than read (no copy, no fresh memory) */
#define MAP_MIN ((size_t)1 << 20)

static bool read_all(const char *path, char **text, size_t *len, bool *mapped)
{
	FILE *f;
	char *buf = NULL;
	size_t n = 0, cap = 0;
	*mapped = false;
	if (strcmp(path, "-") != 0) {
		struct stat st;
		int fd = open(path, O_RDONLY);
		if (fd >= 0 && fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size >= (off_t)MAP_MIN &&
		    (uintmax_t)st.st_size < SIZE_MAX / 2 && (buf = lex_map_text(fd, (size_t)st.st_size)) != NULL) {
			close(fd);
			*text = buf;
			*len = (size_t)st.st_size;
			*mapped = true;
			return true;
		}
		if (fd >= 0)
			close(fd);
	}
	if (strcmp(path, "-") == 0)
		f = stdin;
	else
		f = fopen(path, "rb");
	if (!f)
		return false;
	for (;;) {
		size_t k;
		if (cap - n < 65536) {
			cap = cap ? cap * 2 : 65536 * 2;
			buf = xrealloc(buf, cap + 1);
		}
		k = fread(buf + n, 1, cap - n, f);
		n += k;
		if (k == 0)
			break;
	}
	if (ferror(f)) {
		if (f != stdin)
			fclose(f);
		free(buf);
		return false;
	}
	if (f != stdin)
		fclose(f);
	buf[n] = 0;
	*text = buf;
	*len = n;
	return true;
}

static void src_free(struct srcfile *f)
{
	if (f->mapped)
		lex_unmap_text(f->text, f->len);
	else
		free(f->text);
	free(f->tok);
}

static unsigned add_file(struct front *F, const char *path, char *text, size_t len, bool mapped, bool main_file)
{
	unsigned idx;
	struct lex_out lo;
	if (F->nfiles == F->capfiles) {
		F->capfiles = F->capfiles ? F->capfiles * 2 : 16;
		F->files = xrealloc(F->files, F->capfiles * sizeof *F->files);
		F->dfiles = xrealloc(F->dfiles, F->capfiles * sizeof *F->dfiles);
	}
	idx = (unsigned)F->nfiles++;
	F->files[idx].path = arena_strdup(F->arena, path);
	F->files[idx].text = text;
	F->files[idx].len = len;
	F->files[idx].mapped = mapped;
	F->dfiles[idx].name = F->files[idx].path;
	F->dfiles[idx].text = text;
	F->dfiles[idx].len = len;
	if (main_file) {
		F->sfile = idx;
		F->shi = SIZE_MAX;
		F->lxs = lex_stream_open(text, len, idx, 1, F->arena, F->names);
		if (F->lxs) {
			F->files[idx].tok = lex_stream_tokens(F->lxs);
			F->files[idx].ntok = SIZE_MAX; /* not known yet */
			F->shi = 0;
			return idx;
		}
	}
	lex_text(text, len, idx, main_file, F->arena, F->names, lex_err_cb, F, &lo);
	F->files[idx].tok = lo.tok;
	F->files[idx].ntok = lo.n;
	return idx;
}

/* ---- the main file's tokens, on demand -----------------------------------
 * The main file is lexed in batches as the parser reaches them (lex.h), and
 * its tokens behind the parser are dropped: all but those from the start
 * of the current top-level statement (the statement loop calls stream_mark
 * as each begins: no token of an earlier one is held then but pushed-back
 * ones and the parser's lookahead), and those of every #while and #for
 * still running, which jump back.  A macro keeps a copy of its body
 * (dir_macro); included files are lexed whole, as before.  A stale token
 * pointer faults (tokwin.c) rather than read another token.
 *
 * lex_text reported a file's lexical errors before the parse began, and
 * they still come first: the stream reports none, and the first time the
 * stream meets an error or anything is about to be reported or printed
 * (the diag hook, #debug), a scan of the whole file reports them all
 * (stream_settle).  When they stop the compilation, the parse that ran
 * so far has printed nothing and stops without a word, as it never ran. */

/* the lowest token index the parser may still read */
static size_t stream_keep(const struct front *F)
{
	size_t keep = F->smark;
	int i;
	for (i = 0; i < F->ncond; i++) {
		const struct cond *c = &F->cond[i];
		const struct reader *r = &F->rd[c->reader];
		if ((c->k == C_WHILE || c->k == C_FOR) && r->kind == RD_FILE && r->file == F->sfile &&
		    c->pos < keep)
			keep = c->pos;
	}
	return keep;
}

/* tokens kept before the mark besides: a parser may keep the last few it
 * read (for its messages) */
#define STREAM_SLACK 64

/* A top-level statement begins: the tokens held now are the pushed-back
 * ones and the last one delivered (a parser's lookahead). */
static void stream_mark(struct front *F)
{
	const struct reader *r = &F->rd[0];
	uintptr_t base = (uintptr_t)F->files[F->sfile].tok;
	uintptr_t a;
	size_t m;
	int i;
	if (!F->lxs || r->kind != RD_FILE || r->file != F->sfile)
		return;
	m = r->pos;
	for (i = 0; i <= F->npush; i++) {
		a = (uintptr_t)(i < F->npush ? F->push[i].t : F->tv_last);
		if (a >= base && (a - base) / sizeof(struct token) < m)
			m = (a - base) / sizeof(struct token);
	}
	F->smark = m > STREAM_SLACK ? m - STREAM_SLACK : 0;
}

static void stream_settle(struct front *F)
{
	const struct srcfile *f;
	bool stop = F->stop;
	if (!F->lxs || F->settled)
		return;
	F->settled = true;
	if (lex_stream_done(F->lxs) && lex_stream_errors(F->lxs) == 0)
		return;
	f = &F->files[F->sfile];
	lex_text(f->text, f->len, F->sfile, 1, F->arena, F->names, lex_err_cb, F, NULL);
	if (F->stop && !stop)
		F->lexstop = true;
}

/* the diag hook: the main file's errors first; none of the parse's own
 * messages once they stopped the compilation */
static bool diag_before(void *user)
{
	struct front *F = user;
	stream_settle(F);
	return F->lexstop && F->parsing;
}

/* Lex the main file through token index need - 1 (or its end). */
static void stream_fill(struct front *F, size_t need)
{
	size_t n = lex_stream_more(F->lxs, need, stream_keep(F));
	F->shi = lex_stream_done(F->lxs) ? SIZE_MAX : n;
	if (lex_stream_errors(F->lxs))
		stream_settle(F);
	if (F->lexstop && F->parsing)
		longjmp(*F->recover, 1);
}

/* ---- scopes and bindings ------------------------------------------------- */

static void scope_push(struct front *F)
{
	if (F->nscopes == F->capscopes) {
		F->capscopes = F->capscopes ? F->capscopes * 2 : 16;
		F->scopes = xrealloc(F->scopes, (size_t)F->capscopes * sizeof *F->scopes);
	}
	F->scopes[F->nscopes++].list = NULL;
}

static void scope_pop(struct front *F)
{
	struct scope *s = &F->scopes[--F->nscopes];
	struct binding *b;
	for (b = s->list; b; b = b->snext) {
		/* unlink b from its name's chain (it is normally the top) */
		struct binding **pp = &b->name->bind;
		while (*pp && *pp != b)
			pp = &(*pp)->down;
		if (*pp)
			*pp = b->down;
	}
}

static struct binding *bind_new(struct front *F, struct name *nm, int scope, struct value *v)
{
	struct binding *b = fa(F, sizeof *b);
	b->val = v;
	b->name = nm;
	b->scope = scope;
	b->snext = F->scopes[scope].list;
	F->scopes[scope].list = b;
	if (scope == F->nscopes - 1 || !nm->bind) {
		b->down = nm->bind;
		nm->bind = b;
	} else {
		/* insert below every binding of a newer scope */
		struct binding **pp = &nm->bind;
		while (*pp && (*pp)->scope > scope)
			pp = &(*pp)->down;
		b->down = *pp;
		*pp = b;
	}
	return b;
}

/* #declare: update the visible binding, else create a global one. */
static struct binding *bref(struct binding *b)
{
	while (b && b->ref)
		b = b->ref;
	return b;
}

static void declare_global(struct front *F, struct name *nm, struct value *v)
{
	if (nm->bind)
		bref(nm->bind)->val = v;
	else
		bind_new(F, nm, 0, v);
}

/* #local: the newest scope. */
static void declare_local(struct front *F, struct name *nm, struct value *v)
{
	int top = F->nscopes - 1;
	if (nm->bind && nm->bind->scope == top)
		bref(nm->bind)->val = v;
	else
		bind_new(F, nm, top, v);
}

static struct value *val_new(struct front *F, enum vkind k, struct src_loc l)
{
	struct value *v = fa(F, sizeof *v);
	v->k = k;
	v->loc = l;
	return v;
}

static struct value *val_float(struct front *F, double x, struct src_loc l)
{
	struct value *v = val_new(F, V_NUM, l);
	v->n = 1;
	v->v[0] = x;
	return v;
}

/* ---- readers ------------------------------------------------------------- */

static struct reader *rd_top(struct front *F) { return &F->rd[F->nrd - 1]; }

static void rd_push(struct front *F, enum reader_kind k, unsigned file, size_t pos, size_t end,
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

static struct cond *cond_push(struct front *F, enum cond_kind k, struct src_loc l)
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

static const char *cond_word(enum cond_kind k)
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
static void rd_pop(struct front *F)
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

static const struct token *rd_tokens(struct front *F, const struct reader *r)
{
	return r->kind == RD_MACRO ? r->macro->tok : F->files[r->file].tok;
}

/* The tokens of r through r->pos + k exist (or its TK_EOF does). */
static void rd_need(struct front *F, const struct reader *r, size_t k)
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
static const struct token *raw_here(struct front *F)
{
	struct reader *r = rd_top(F);
	const struct token *t;
	rd_need(F, r, 1);
	t = &rd_tokens(F, r)[r->pos];
	if (t->kind != TK_EOF && !(r->kind == RD_MACRO && r->pos >= r->end))
		r->pos++;
	return t;
}

static const struct token *raw_peek_here(struct front *F)
{
	struct reader *r = rd_top(F);
	rd_need(F, r, 1);
	return &rd_tokens(F, r)[r->pos];
}

static bool is_word(const struct token *t, int kw)
{
	return t->kind == TK_WORD && t->u.name->kw == kw;
}

static bool is_punct(const struct token *t, int ch)
{
	return t->kind == TK_PUNCT && t->ch == ch;
}

/* Skip raw tokens to the directive that ends the current block.  want_else:
 * also stop at #else / #elseif; want_case: at #case / #range / #else.
 * Returns the keyword of the directive found (its word consumed). */
static int skip_block(struct front *F, struct src_loc open, const char *what, bool want_else, bool want_case,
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

/* ---- the token stream ---------------------------------------------------- */

static struct tv next(struct front *F);
static void unget(struct front *F, struct tv t);
static double parse_cond(struct front *F);
static double parse_float(struct front *F);
static struct value *parse_rvalue(struct front *F, struct src_loc at);
static struct lstr *parse_string(struct front *F);
static void parse_default(struct front *F);
static struct value **array_slot(struct front *F, struct array *a, struct src_loc l);

/* double to int without undefined behaviour: saturates, NaN gives 0 */
static int dtoi(double d)
{
	if (!(d > (double)INT_MIN))
		return d != d ? 0 : INT_MIN;
	if (!(d < (double)INT_MAX))
		return INT_MAX;
	return (int)d;
}

/* Lexer errors were reported already: abandon the statement silently. */
STRAHL_NORETURN static void fail_silent(struct front *F)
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

static void unget(struct front *F, struct tv t)
{
	if (F->npush == F->cappush) {
		F->cappush = F->cappush ? F->cappush * 2 : 16;
		F->push = xrealloc(F->push, (size_t)F->cappush * sizeof *F->push);
	}
	F->push[F->npush++] = t;
}

static struct tv peek(struct front *F)
{
	struct tv t = next(F);
	unget(F, t);
	return t;
}

/* Pushed-back tokens of a name that was just (re)bound see the new value. */
static void refresh_push(struct front *F, struct name *nm)
{
	int i;
	for (i = 0; i < F->npush; i++) {
		if (F->push[i].t->kind == TK_WORD && F->push[i].t->u.name == nm) {
			struct binding *b = bref(nm->bind);
			F->push[i].val = b ? b->val : NULL;
		}
	}
}

static struct name *raw_name(struct front *F, const char *after)
{
	const struct token *t = raw_here(F);
	if (t->kind != TK_WORD)
		fail_at(F, tloc(t), "expected an identifier after '%s'", after);
	if (t->u.name->kw >= 0)
		fail_at(F, tloc(t), "expected an identifier after '%s', found keyword '%s'", after,
			t->u.name->s);
	return t->u.name;
}

static void raw_expect(struct front *F, int ch, const char *after)
{
	const struct token *t = raw_here(F);
	if (!is_punct(t, ch))
		fail_at(F, tloc(t), "expected '%c' after '%s'", ch, after);
}

static struct cond *cond_top(struct front *F)
{
	if (F->ncond > rd_top(F)->cond_base)
		return &F->cond[F->ncond - 1];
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
		F->ncond = (int)(c - F->cond);
		fail_at(F, l, "%s loop exceeded %ld iterations (raise it with --max-iterations)",
			cond_word(k), F->opts->limits.max_loop_iterations);
	}
	if (++F->loop_total > total) {
		/* the budget is spent for every loop still to run: stop here
		 * rather than report each remaining loop */
		diag_msg(&F->diag, DIAG_ERROR, c->loc,
			 "%s loop: the loops of this scene exceeded %lld iterations in total "
			 "(raise it with --max-total-iterations)", cond_word(c->k), total);
		context_notes(F);
		F->ncond = (int)(c - F->cond);
		F->stop = true;
		longjmp(*F->recover, 1);
	}
}

/* Run a block directive's header; when it fails, skip the block to its
 * #end so that the #end does not count as a second error. */
#define GUARDED_HEADER(F, at, what, code)                                    \
	do {                                                                  \
		jmp_buf jb_, *outer_ = (F)->recover;                          \
		int rc_;                                                      \
		(F)->recover = &jb_;                                          \
		if ((rc_ = setjmp(jb_)) == 0) {                               \
			code;                                                 \
			(F)->recover = outer_;                                \
		} else {                                                      \
			(F)->recover = outer_;                                \
			if (!(F)->stop) {                                     \
				(F)->npush = 0;                               \
				skip_block((F), (at), (what), false, false, 0); \
			}                                                     \
			longjmp(*outer_, (F)->stop ? 1 : 2);                  \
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
	raw_expect(F, ')', nm->s);
	def = nm->bind != NULL;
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
			F->ncond--;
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
			t = next(F);
			if (!is_punct(t.t, ','))
				unget(F, t);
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
	switch_clauses(F, &F->cond[F->ncond - 1], kw);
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
	nm = raw_name(F, "#for (");
	t = next(F);
	if (!is_punct(t.t, ','))
		unget(F, t);
	a = parse_float(F);
	t = next(F);
	if (!is_punct(t.t, ','))
		unget(F, t);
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
		F->ncond--;
		return;
	case C_WHILE: {
		size_t after = r->pos;
		double v;
		if (c->failed) {
			F->ncond--;
			return;
		}
		loop_limit(F, c);
		r->pos = c->pos;
		v = parse_cond(F);
		if (!(fabs(v) > EPS)) {
			r->pos = after;
			F->ncond--;
		}
		return;
	}
	case C_FOR: {
		struct binding *b = bref(c->var->bind);
		double i;
		if (c->failed) {
			F->ncond--;
			return;
		}
		if (!b || b->val->k != V_NUM || b->val->n != 1)
			fail_at(F, c->loc, "#for loop variable '%s' must remain defined and a float during the loop",
				c->var->s);
		i = b->val->v[0] + c->step;
		b->val->v[0] = i; /* numeric values held by bindings are never shared */
		loop_limit(F, c); /* every pass, as #while counts them */
		if (for_continues(i, c->end, c->step)) {
			r->pos = c->pos;
		} else {
			F->ncond--;
		}
		return;
	}
	case C_MACRO:
		F->ncond--;
		return;
	}
}

static void dir_break(struct front *F, struct src_loc at)
{
	int i, ifs = 0;
	for (i = F->ncond - 1; i >= rd_top(F)->cond_base; i--) {
		struct cond *c = &F->cond[i];
		if (c->k == C_WHILE || c->k == C_FOR || c->k == C_SWITCH) {
			skip_block(F, at, "#break", false, false, ifs);
			F->ncond = i;
			return;
		}
		ifs++;
	}
	if (rd_top(F)->kind == RD_MACRO) {
		F->ncond = rd_top(F)->cond_base;
		rd_pop(F);
		return;
	}
	fail_at(F, at, "'#break' outside of a loop, '#switch' or macro");
}

static void dir_macro(struct front *F, struct src_loc at)
{
	struct macro *m = fa(F, sizeof *m);
	struct name *nm = raw_name(F, "#macro");
	struct name *params[256];
	size_t np = 0;
	struct value *v;
	struct binding *b;
	raw_expect(F, '(', nm->s);
	for (;;) {
		const struct token *t = raw_here(F);
		if (is_punct(t, ')'))
			break;
		if (is_punct(t, ','))
			continue;
		if (t->kind != TK_WORD || t->u.name->kw >= 0)
			fail_at(F, tloc(t), "expected a parameter name or ')' in '#macro %s'", nm->s);
		if (np == 256)
			fail_at(F, tloc(t), "too many macro parameters");
		params[np++] = t->u.name;
	}
	m->name = nm;
	m->file = rd_top(F)->file;
	m->body = rd_top(F)->pos;
	m->loc = at;
	skip_block(F, at, "#macro", false, false, 0);
	m->end = rd_top(F)->pos - 2;
	m->tok = rd_tokens(F, rd_top(F));
	m->copied = SIZE_MAX;
	if (rd_top(F)->kind == RD_FILE && rd_top(F)->file == F->sfile && F->lxs) {
		/* the main file's tokens go once read, and a call replays the
		 * body at any time: its own copy, through the '#' 'end' (the
		 * one a definition made here before, the same tokens, when it
		 * runs again in a loop) */
		size_t n = m->end + 2 - m->body;
		const struct macro *old = NULL;
		for (b = nm->bind; b && b->scope != 0; b = b->down)
			;
		if (b && b->val && b->val->k == V_MACRO)
			old = b->val->p;
		if (old && old->file == m->file && old->copied == m->body && old->end == m->end - m->body) {
			m->tok = old->tok;
		} else {
			struct token *c = fa(F, (n + 1) * sizeof *c);
			memcpy(c, m->tok + m->body, n * sizeof *c);
			c[n] = c[n - 1];
			c[n].kind = TK_EOF;
			memset(&c[n].u, 0, sizeof c[n].u);
			m->tok = c;
		}
		m->copied = m->body;
		m->end -= m->body;
		m->body = 0;
	}
	m->nparams = np;
	m->params = fa(F, (np + 1) * sizeof *m->params);
	memcpy(m->params, params, np * sizeof *params);
	v = val_new(F, V_MACRO, at);
	v->p = m;
	for (b = nm->bind; b && b->scope != 0; b = b->down)
		;
	if (b)
		b->val = v;
	else
		bind_new(F, nm, 0, v);
}

static void invoke_macro(struct front *F, const struct token *call, struct macro *m)
{
	struct value *vals[256];
	struct binding *refs[256];
	F->events++;
	size_t na = 0, i;
	struct tv t = next(F);
	if (!is_punct(t.t, '('))
		fail_at(F, tloc(t.t), "expected '(' after macro name '%s'", m->name->s);
	for (;;) {
		const struct token *a;
		t = next(F);
		if (is_punct(t.t, ')'))
			break;
		if (is_punct(t.t, ',') && na > 0)
			continue;
		unget(F, t);
		if (na == 256 || na >= m->nparams)
			fail_at(F, tloc(t.t), "too many arguments to macro '%s' (it takes %zu)", m->name->s,
				m->nparams);
		/* exactly one identifier: by reference */
		a = t.t;
		if (F->npush == 1 && a->kind == TK_WORD && a->u.name->kw < 0) {
			const struct token *nx = raw_peek_here(F);
			if (is_punct(nx, ',') || is_punct(nx, ')')) {
				struct binding *b = bref(a->u.name->bind);
				F->npush--;
				if (!b)
					fail_at(F, tloc(a), "cannot pass uninitialized identifier '%s' as a macro argument",
						a->u.name->s);
				refs[na] = b;
				vals[na++] = NULL;
				continue;
			}
		}
		refs[na] = NULL;
		vals[na++] = parse_rvalue(F, tloc(a));
	}
	if (na < m->nparams)
		fail_at(F, tloc(call), "macro '%s' expects %zu arguments but %zu were given", m->name->s,
			m->nparams, na);
	if (F->macro_depth >= F->opts->limits.max_macro_depth)
		fail_at(F, tloc(call), "macro calls nested more than %d deep (raise it with --max-macro-depth)",
			F->opts->limits.max_macro_depth);
	F->macro_depth++;
	rd_push(F, RD_MACRO, m->file, m->body, m->end, tloc(call));
	rd_top(F)->macro = m;
	for (i = 0; i < na; i++) {
		struct binding *b = bind_new(F, m->params[i], F->nscopes - 1, NULL);
		if (refs[i]) {
			b->ref = refs[i];
			b->val = refs[i]->val;
		} else {
			b->val = vals[i];
		}
	}
}

static bool file_exists(const char *p)
{
	struct stat st;
	return stat(p, &st) == 0 && S_ISREG(st.st_mode);
}

static char *path_join(const char *dir, const char *name)
{
	size_t a = strlen(dir), b = strlen(name);
	char *p = xmalloc(a + b + 2);
	memcpy(p, dir, a);
	if (a && dir[a - 1] != '/')
		p[a++] = '/';
	memcpy(p + a, name, b + 1);
	return p;
}

static char *try_dir(const char *dir, const char *name)
{
	size_t n = strlen(name);
	char *p = dir ? path_join(dir, name) : xstrdup(name);
	char *q;
	if (file_exists(p))
		return p;
	if (n >= 4 && strcmp(name + n - 4, ".inc") == 0) {
		free(p);
		return NULL;
	}
	q = xmalloc(strlen(p) + 5);
	sprintf(q, "%s.inc", p);
	free(p);
	if (file_exists(q))
		return q;
	free(q);
	return NULL;
}

/* SDL include search (compile.h): the including file's folder (or with
 * include_pov_order the current folder), -I, $STRAHL_PATH, then POV-Ray's
 * include folder. */
static char *find_include(struct front *F, const char *name, unsigned from)
{
	char *p;
	size_t i;
	const char *env;
	if (name[0] == '/')
		return try_dir(NULL, name);
	if (F->opts->include_pov_order) {
		/* POV-Ray's order: the current folder, not the including file's */
		if ((p = try_dir(NULL, name)))
			return p;
	} else {
		const char *fp = F->files[from].path;
		const char *sl = strrchr(fp, '/');
		if (sl) {
			char *dir = xmalloc((size_t)(sl - fp) + 1);
			memcpy(dir, fp, (size_t)(sl - fp));
			dir[sl - fp] = 0;
			p = try_dir(dir, name);
			free(dir);
		} else {
			p = try_dir(NULL, name);
		}
		if (p)
			return p;
	}
	for (i = 0; i < F->opts->ninclude_dirs; i++)
		if ((p = try_dir(F->opts->include_dirs[i], name)))
			return p;
	env = getenv("STRAHL_PATH");
	while (env && *env) {
		const char *c = strchr(env, ':');
		size_t n = c ? (size_t)(c - env) : strlen(env);
		if (n) {
			char *dir = xmalloc(n + 1);
			memcpy(dir, env, n);
			dir[n] = 0;
			p = try_dir(dir, name);
			free(dir);
			if (p)
				return p;
		}
		env = c ? c + 1 : NULL;
	}
	return try_dir("/usr/share/povray-3.7/include", name);
}

static void add_dep(struct front *F, const char *path)
{
	struct compile_result *r = F->res;
	size_t i;
	for (i = 0; i < r->ndeps; i++)
		if (strcmp(r->deps[i], path) == 0)
			return;
	r->deps = xrealloc(r->deps, (r->ndeps + 1) * sizeof *r->deps);
	r->deps[r->ndeps++] = xstrdup(path);
}

static void dir_include(struct front *F, struct src_loc at)
{
	struct lstr *s = parse_string(F);
	char *path;
	size_t i;
	unsigned idx = (unsigned)F->nfiles;
	int k;
	path = find_include(F, s->s, rd_top(F)->file);
	if (!path)
		fail_at(F, at, "cannot find include file '%s'", s->s);
	for (k = 0; k < F->nrd; k++) {
		if (F->rd[k].kind == RD_FILE && strcmp(F->files[F->rd[k].file].path, path) == 0) {
			diag_msg(&F->diag, DIAG_ERROR, at, "'%s' includes itself", path);
			for (k = F->nrd - 1; k > 0; k--)
				if (F->rd[k].kind == RD_FILE)
					note_at(F, F->rd[k].from, "'%s' included from here",
						F->files[F->rd[k].file].path);
			free(path);
			check_error_limit(F);
			longjmp(*F->recover, 2);
		}
	}
	if (F->include_depth >= F->opts->limits.max_include_depth) {
		free(path);
		fail_at(F, at, "include files nested more than %d deep (raise it with --max-include-depth)",
			F->opts->limits.max_include_depth);
	}
	for (i = 0; i < F->nfiles; i++) {
		if (strcmp(F->files[i].path, path) == 0) {
			idx = (unsigned)i;
			break;
		}
	}
	if (idx == F->nfiles) {
		char *text;
		size_t len;
		int before = F->diag.nerrors;
		bool mapped;
		if (!read_all(path, &text, &len, &mapped)) {
			int e = errno;
			free(path);
			fail_at(F, at, "cannot open include file '%s': %s", s->s, strerror(e));
		}
		add_dep(F, path);
		idx = add_file(F, path, text, len, mapped, false);
		if (F->diag.nerrors > before) {
			free(path);
			fail_silent(F);
		}
	}
	free(path);
	F->include_depth++;
	rd_push(F, RD_FILE, idx, 0, F->files[idx].ntok, at);
}

static void dir_version(struct front *F, struct src_loc at)
{
	double v;
	struct tv t = next(F);
	if (t.t->kind != TK_WORD || strcmp(t.t->u.name->s, "unofficial") != 0)
		unget(F, t);
	v = parse_float(F);
	if (dtoi(v * 100 + 0.5) > 371)
		fail_at(F, at, "this scene requires POV-Ray version %g or later; strahl reads 3.7", v);
	F->version = dtoi(v * 100 + 0.5);
	if (F->nrd == 1 && !F->version_given) {
		F->version_given = true;
		F->scene->version_given = true;
	}
	if (F->nrd == 1)
		F->scene->version = F->version;
	t = next(F);
	if (!is_punct(t.t, ';'))
		unget(F, t);
}

static void dir_declare(struct front *F, struct src_loc at, bool local)
{
	struct name *nm;
	const struct token *t = raw_peek_here(F);
	struct value *v;
	struct tv tv;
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
		t = raw_here(F);
		if (!is_punct(t, '='))
			fail_at(F, tloc(t), "expected '=' after the array element");
		v = parse_rvalue(F, tloc(t));
		*slot = v;
		tv = next(F);
		if (!is_punct(tv.t, ';')) {
			if (v->k == V_NUM && F->version >= 350)
				fail_at(F, tloc(tv.t), "expected ';' after the value of '%s[...]'", nm->s);
			unget(F, tv);
		}
		return;
	}
	t = raw_here(F);
	if (!is_punct(t, '='))
		fail_at(F, tloc(t), "expected '=' after '%s %s'", local ? "#local" : "#declare", nm->s);
	F->rv_scratch_ok = true;
	v = parse_rvalue(F, tloc(t));
	F->rv_scratch_ok = false;
	if (v == &F->rv_scratch) {
		/* a number: update the binding's own value in place when it has one
		 * (numeric values held by bindings are never shared), so a loop
		 * counter costs no memory per iteration */
		struct binding *b = bref(nm->bind);
		bool here = b && (!local || nm->bind->scope == F->nscopes - 1);
		if (here && b->val && b->val->k == V_NUM) {
			struct src_loc keep = b->val->loc;
			*b->val = F->rv_scratch;
			b->val->loc = keep;
			v = b->val;
		} else {
			v = val_new(F, V_NUM, F->rv_scratch.loc);
			*v = F->rv_scratch;
			if (local)
				declare_local(F, nm, v);
			else
				declare_global(F, nm, v);
		}
	} else if (local) {
		declare_local(F, nm, v);
	} else {
		declare_global(F, nm, v);
	}
	refresh_push(F, nm);
	tv = next(F);
	if (!is_punct(tv.t, ';')) {
		if (v->k == V_NUM && F->version >= 350)
			fail_at(F, tloc(tv.t), "expected ';' after the value of '%s' (required for floats, vectors and colours)",
				nm->s);
		unget(F, tv);
	}
}

static void dir_undef(struct front *F, struct src_loc at)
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

static void dir_message(struct front *F, struct src_loc at, int kw)
{
	struct lstr *raw = parse_string(F);
	FILE *o = F->opts->debug_out ? F->opts->debug_out : F->opts->diag ? F->opts->diag : stderr;
	if (kw == KW_debug) {
		if (!F->opts->quiet || F->opts->debug_out) {
			stream_settle(F);
			if (F->lexstop)
				longjmp(*F->recover, 1);
			fputs(raw->s, o);
		}
	} else if (kw == KW_warning) {
		warn_at(F, at, "#warning: %s", raw->s);
	} else {
		diag_msg(&F->diag, DIAG_ERROR, at, "#error: %s", raw->s);
		context_notes(F);
		F->stop = true;
		longjmp(*F->recover, 1);
	}
}

static void directive(struct front *F, const struct token *hash)
{
	const struct token *t = raw_peek_here(F);
	F->events++;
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
			F->ncond--;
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
	case KW_fopen: case KW_fclose: case KW_read: case KW_write:
		fail_at(F, at, "'#%s' is not supported by strahl", t->u.name->s);
	default:
		return;
	}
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
static struct tv next(struct front *F)
{
	struct tv r = next_tok(F);
	F->tv_last = r.t;
	return r;
}

/* A look at the next token that leaves a directive for later: the
 * lookahead after a complete declaration value must not run the next
 * #declare before this one is bound (POV-Ray's Ok_To_Declare). */
static struct tv peek_nodir(struct front *F)
{
	struct tv t;
	F->nodir++;
	t = next(F);
	F->nodir--;
	unget(F, t);
	return t;
}

/* ---- token descriptions -------------------------------------------------- */

static int tkw(struct tv t)
{
	return t.t->kind == TK_WORD ? t.t->u.name->kw : KW_NONE;
}

static bool tpunct(struct tv t, int ch)
{
	return t.t->kind == TK_PUNCT && t.t->ch == ch;
}

static const char *kind_name(enum vkind k, int n)
{
	switch (k) {
	case V_NUM:
		return n == 1 ? "float" : n == 5 ? "colour" : "vector";
	case V_STR: return "string";
	case V_OBJ: return "object";
	case V_TEX: return "texture";
	case V_PIG: return "pigment";
	case V_FIN: return "finish";
	case V_INT: return "interior";
	case V_CAM: return "camera";
	case V_XF: return "transform";
	case V_CMAP: return "color_map";
	case V_MACRO: return "macro";
	case V_ARRAY: return "array";
	case V_SKY: return "sky_sphere";
	case V_FOG: return "fog";
	case V_MAT: return "material";
	case V_NRM: return "normal";
	case V_UNSUP: return "unsupported";
	}
	return "value";
}

static const char *describe(struct front *F, struct tv t)
{
	char *b = fa(F, 300);
	switch (t.t->kind) {
	case TK_EOF: return "end of file";
	case TK_NUM: return "a number";
	case TK_STR: return "a string";
	case TK_LE: return "'<='";
	case TK_GE: return "'>='";
	case TK_NE: return "'!='";
	case TK_HASH: return "'#'";
	case TK_ERROR: return "an invalid token";
	case TK_PUNCT:
		snprintf(b, 300, "'%c'", t.t->ch);
		return b;
	case TK_WORD:
		if (t.t->u.name->kw >= 0)
			snprintf(b, 300, "keyword '%s'", t.t->u.name->s);
		else if (!t.val)
			snprintf(b, 300, "undeclared identifier '%s'", t.t->u.name->s);
		else
			snprintf(b, 300, "%s identifier '%s'", kind_name(t.val->k, t.val->n), t.t->u.name->s);
		return b;
	}
	return "?";
}

/* "did you mean" for a misspelt keyword or identifier */
static void suggest(struct front *F, struct tv t)
{
	const char *s, *best = NULL;
	int bd, k, i;
	if (t.t->kind != TK_WORD || t.t->u.name->kw >= 0 || t.val)
		return;
	s = t.t->u.name->s;
	if (strlen(s) < 3)
		return;
	bd = strlen(s) <= 4 ? 1 : 2;
	for (k = 0; k < KW_COUNT; k++) {
		int d = diag_edit_distance(s, kw_name(k), bd);
		if (d <= bd && (d < bd || !best)) {
			bd = d;
			best = kw_name(k);
		}
	}
	for (i = 0; i < F->nscopes; i++) {
		struct binding *b;
		for (b = F->scopes[i].list; b; b = b->snext) {
			int d = diag_edit_distance(s, b->name->s, bd);
			if (d <= bd && (d < bd || !best) && strcmp(s, b->name->s) != 0) {
				bd = d;
				best = b->name->s;
			}
		}
	}
	if (best)
		note_at(F, tloc(t.t), "did you mean '%s'?", best);
}

static bool is_stmt_start(struct tv t);

#if defined(__GNUC__)
__attribute__((noreturn))
#endif
static void fail_expected(struct front *F, struct tv t, const char *what)
{
	struct src_loc l = tloc(t.t);
	if (t.t->kind == TK_ERROR)
		fail_silent(F);
	if (t.val && t.val->k == V_UNSUP && t.val->unsup) {
		diag_msg(&F->diag, DIAG_ERROR, l, "'%s' is not supported by strahl", t.val->unsup->what);
		note_at(F, t.val->unsup->loc, "'%s' was declared here", t.t->u.name->s);
		context_notes(F);
		check_error_limit(F);
		longjmp(*F->recover, 2);
	}
	if (t.t->kind == TK_WORD && t.t->u.name->kw < 0 && !t.val)
		diag_msg(&F->diag, DIAG_ERROR, l, "undeclared identifier '%s' (expected %s)", t.t->u.name->s, what);
	else
		diag_msg(&F->diag, DIAG_ERROR, l, "expected %s, found %s", what, describe(F, t));
	suggest(F, t);
	if ((t.t->kind == TK_EOF || is_stmt_start(t)) && F->nbrace)
		note_at(F, F->brace[F->nbrace - 1], "to match this '{'");
	context_notes(F);
	check_error_limit(F);
	longjmp(*F->recover, 2);
}

static void expect(struct front *F, int ch, const char *ctx)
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

static bool accept(struct front *F, int ch)
{
	struct tv t = next(F);
	if (tpunct(t, ch))
		return true;
	unget(F, t);
	return false;
}

static bool accept_kw(struct front *F, int kw)
{
	struct tv t = next(F);
	if (tkw(t) == kw)
		return true;
	unget(F, t);
	return false;
}

static void optional_comma(struct front *F)
{
	(void)accept(F, ',');
}

/* ---- expressions (SDL_SUBSET 2): grammar/scene.y + src/eval ------------ */

/* defined(Name) and defined(A[i]) look at the name without its value */
static double lex_defined(struct front *F)
{
	const struct token *n;
	F->events++;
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

void front_fail_tok(struct front *F, const struct token *t, struct value *val, const char *what)
{
	struct tv tv;
	tv.t = t;
	tv.val = val;
	fail_expected(F, tv, what);
}

/* The parser's own message: what the grammar expected at the token it
 * could not take (F->yy_last), in the words of the hand-written items. */
void front_syntax_error(struct front *F, struct src_loc l, const char *msg, const int *kinds, int n)
{
	char what[160];
	int i;
	bool expr = false, str = false;
	size_t k = 0;
	if (msg) /* bison's own: its stack is exhausted */
		fail_at(F, l, "expression nested too deeply for the parser (%s)", msg);
	what[0] = 0;
	for (i = 0; i < n; i++)
		if (kinds[i] == 'N')
			expr = true;
		else if (kinds[i] == 'S')
			str = true;
	/* closers first ("')' or a numeric expression"); a ',' where a value
	 * may follow anyway is optional and not worth naming */
	for (i = 0; i < n && k + 24 < sizeof what; i++) {
		int c = kinds[i];
		if (c <= 0 || !strchr(")>]:,", c) || ((expr || str) && c == ','))
			continue;
		k += (size_t)snprintf(what + k, sizeof what - k, "%s'%c'", k ? " or " : "", c);
	}
	if (expr || str || !k)
		snprintf(what + k, sizeof what - k, "%s%s", k ? " or " : "",
			 str && !expr ? "a string expression" : "a numeric expression");
	fail_expected(F, F->yy_last, what);
}

struct src_loc front_tloc(const struct token *t)
{
	return tloc(t);
}

int front_kw(const struct token *t)
{
	return t && t->kind == TK_WORD ? t->u.name->kw : KW_NONE;
}

int front_dtoi(double d)
{
	return dtoi(d);
}

void *front_alloc(struct front *F, size_t n)
{
	return fa(F, n);
}

static bool is_string_start(struct tv t);

/* The lexer of the expression grammar: a token of the stream with its
 * type, as POV-Ray's tokenizer types identifiers.  The start token of the
 * parse comes first. */
static void *stack_double(struct front *F, void *old, size_t bytes)
{
	void *n = front_alloc(F, 2 * bytes);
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
	if (F->yy_start) {
		int s = F->yy_start;
		F->yy_start = 0;
		lval->n = NULL;
		memset(lloc, 0, sizeof *lloc);
		return s;
	}
	t = next(F);
	F->yy_last = t;
	*lloc = tloc(t.t);
	switch (t.t->kind) {
	case TK_EOF: return EOI;
	case TK_NUM:
		n = lval->n = ast_leaf(F, AST_NUM, t.t, NULL);
		n->n = 1;
		n->v[0] = t.t->u.num;
		return NUMBER;
	case TK_STR:
		lval->n = ast_leaf(F, AST_STR, t.t, NULL);
		return STRING;
	case TK_LE: return LE;
	case TK_GE: return GE;
	case TK_NE: return NE;
	case TK_HASH: return HASH;
	case TK_PUNCT:
		switch (t.t->ch) {
		case '(':
			if (F->depth + 5 * ++F->yy_paren > F->opts->limits.max_nesting)
				fail_at(F, tloc(t.t),
					"expression nested too deeply (limit %d, each '(' counting 5; raise it with --max-nesting)",
					F->opts->limits.max_nesting);
			return '(';
		case ')':
			F->yy_paren--;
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
			n = lval->n = ast_leaf(F, AST_NUM, t.t, t.val);
			n->n = t.val->n;
			memcpy(n->v, t.val->v, sizeof n->v);
			return ID_NUM;
		}
		if (t.val->k == V_STR) {
			lval->n = ast_leaf(F, AST_SVAL, t.t, t.val);
			return ID_STR;
		}
		lval->n = ast_leaf(F, AST_OTHER, t.t, t.val);
		return ID_OTHER;
	}
	if (kw == KW_defined) {
		double d = lex_defined(F);
		n = lval->n = ast_leaf(F, AST_NUM, t.t, NULL);
		n->n = 1;
		n->v[0] = d;
		return NUMBER;
	}
	switch (eval_kw_class(kw)) {
	case KC_CONST:
		lval->n = ast_leaf(F, AST_CONST, t.t, NULL);
		return CONST;
	case KC_UNSUP:
		lval->n = ast_leaf(F, AST_UNSUP, t.t, NULL);
		return UNSUPFN;
	case KC_FN1:
		lval->kw = kw;
		return FN1;
	case KC_FN:
		lval->kw = kw;
		return FN;
	default:
		lval->kw = kw;
		return KWORD;
	}
}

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

static int leaf_class(const struct value *v)
{
	if (!v || v->k == V_MACRO)
		return -1;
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
	return (size_t)(h ^ (h >> 17)) & (F->nxc_cap - 1);
}

static struct xcache *xc_find(struct front *F, const struct token *t, int start)
{
	size_t i;
	if (!F->nxc_cap)
		return NULL;
	for (i = xc_slot(F, t, start);; i = (i + 1) & (F->nxc_cap - 1)) {
		struct xcache *x = &F->xc[i];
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
		if ((F->nxc + 1) * 2 > F->nxc_cap) {
			size_t oc = F->nxc_cap, k;
			struct xcache *old = F->xc;
			F->nxc_cap = oc ? oc * 2 : 64;
			F->xc = xmalloc(F->nxc_cap * sizeof *F->xc);
			memset(F->xc, 0, F->nxc_cap * sizeof *F->xc);
			for (k = 0; k < oc; k++)
				if (old[k].tok) {
					for (i = xc_slot(F, old[k].tok, old[k].start); F->xc[i].tok; i = (i + 1) & (F->nxc_cap - 1))
						;
					F->xc[i] = old[k];
				}
			free(old);
		}
		for (i = xc_slot(F, t, start); F->xc[i].tok; i = (i + 1) & (F->nxc_cap - 1))
			;
		x = &F->xc[i];
		F->nxc++;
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

static void xc_free(struct front *F)
{
	size_t i;
	for (i = 0; i < F->nxc_cap; i++)
		if (F->xc[i].tok)
			free(F->xc[i].ids);
	free(F->xc);
	F->xc = NULL;
	F->nxc = F->nxc_cap = 0;
}

/* whether the stream is replaying: a loop or a macro body */
static bool replaying(const struct front *F, const struct reader *r)
{
	int i;
	if (r->kind == RD_MACRO)
		return true;
	for (i = F->ncond - 1; i >= r->cond_base; i--)
		if (F->cond[i].k == C_WHILE || F->cond[i].k == C_FOR)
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
	F->npush = 0;
	r->pos += x->len - 1;
	F->ticks += x->len;
	return x->tree;
}

/* One parse of the expression grammar from the stream; the token that
 * ended it goes back to the stream. */
static struct ast *expr_parse(struct front *F, int start, struct src_loc *first)
{
	int saved_paren = F->yy_paren, saved_start = F->yy_start;
	struct ast *a;
	struct tv p = peek(F);
	struct reader *r = rd_top(F);
	const struct token *base = rd_tokens(F, r);
	unsigned long ev0;
	int nrd0 = F->nrd;
	size_t pos0 = r->pos;
	bool cacheable = F->npush == 1 && r->pos > 0 && p.t == &base[r->pos - 1] && replaying(F, r);
	*first = tloc(p.t);
	if (cacheable) {
		struct xcache *x = xc_find(F, p.t, start);
		if (x && (a = xc_reuse(F, x, r)) != NULL) {
			F->yy_nctx = -1;
			return a;
		}
	}
	F->events++;
	ev0 = F->events;
	F->yy_start = start;
	F->yy_paren = 0;
	F->yy_nctx = -1;
	F->yy_active++;
	if (sdl_parse(F) != 0 || !F->ast_out)
		fail_at(F, *first, "the expression parser ran out of stack (nesting too deep)");
	F->yy_active--;
	a = F->ast_out;
	F->ast_out = NULL;
	if (cacheable && F->events == ev0 && F->nrd == nrd0 && rd_top(F)->file == r->file) {
		/* r is still valid: no reader was pushed or popped */
		size_t end = r->pos - (F->ast_stop ? 1u : 0u);
		if (end >= pos0 && (!F->ast_stop || F->yy_last.t == &base[end]))
			xc_store(F, p.t, start, (uint32_t)(end - pos0 + 1), F->ast_stop, a);
	}
	if (F->ast_stop)
		unget(F, F->yy_last);
	F->yy_paren = saved_paren;
	F->yy_start = saved_start;
	return a;
}

/* evaluation of the tree just parsed, with the notes of its context */
static void eval_begin(struct front *F)
{
	F->yy_use_ctx = F->yy_nctx >= 0;
}

static void eval_end(struct front *F)
{
	F->yy_use_ctx = false;
	F->yy_nctx = -1;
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
	if (F->npush != 1 || pos == 0)
		return false;
	rd_need(F, r, 32); /* the longest literal: '<' and 5 signed terms */
	base = rd_tokens(F, r);
	p = F->push[0].t;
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
	F->ticks += pos - r->pos + 1;
	r->pos = pos;
	F->npush = 0;
	return true;
}

/* SUM or FULL with the caller's term count */
static struct num expr_num(struct front *F, int start, int *terms, struct src_loc *first)
{
	size_t mark = ast_mark(F);
	struct ast *a;
	struct num r;
	(void)peek(F);
	if (expr_literal(F, start, terms, &r, first))
		return r;
	a = expr_parse(F, start, first);
	eval_begin(F);
	r = eval_num(F, a, terms);
	eval_end(F);
	ast_release(F, mark);
	return r;
}

static struct num parse_full(struct front *F, int *terms)
{
	struct src_loc l;
	return expr_num(F, START_FULL, terms, &l);
}

static struct num parse_sum(struct front *F, int *terms)
{
	struct src_loc l;
	return expr_num(F, START_SUM, terms, &l);
}

static double want_float(struct front *F, struct num r, struct src_loc l)
{
	if (r.n != 1)
		fail_at(F, l, "expected a float, found a %s with %d components", r.n == 5 ? "colour" : "vector", r.n);
	return r.v[0];
}

/* "(" FULL ")" of #if, #while, #case ... */
static double parse_cond(struct front *F)
{
	int terms = 1;
	struct src_loc l;
	size_t mark = ast_mark(F);
	struct ast *a = expr_parse(F, START_COND, &l);
	struct num r;
	eval_begin(F);
	r = eval_num(F, a, &terms);
	eval_end(F);
	ast_release(F, mark);
	l = a->loc;
	if (r.n != 1)
		fail_at(F, l, "the condition must be a float, found a %s", r.n == 5 ? "colour" : "vector");
	return r.v[0];
}

static double parse_float(struct front *F)
{
	int terms = 1;
	struct src_loc l;
	struct num r = expr_num(F, START_SUM, &terms, &l);
	return want_float(F, r, l);
}

static vec3 parse_vector(struct front *F)
{
	int terms = 3;
	struct src_loc l;
	struct num r = expr_num(F, START_SUM, &terms, &l);
	if (r.n > 3)
		fail_at(F, l, "expected a vector, found a colour");
	r = eval_promote(r, 3);
	return v3(r.v[0], r.v[1], r.v[2]);
}

static struct lstr *parse_string(struct front *F)
{
	size_t mark = ast_mark(F);
	struct src_loc l;
	struct ast *a = expr_parse(F, START_STR, &l);
	struct lstr *s;
	eval_begin(F);
	s = eval_str(F, a);
	eval_end(F);
	ast_release(F, mark);
	return s;
}

static struct num promote(struct num a, int n)
{
	return eval_promote(a, n);
}

static struct lstr *lstr_make(struct front *F, const char *s, size_t n)
{
	return eval_lstr(F, s, n);
}


static bool is_string_start(struct tv t)
{
	switch (tkw(t)) {
	case KW_str: case KW_concat: case KW_chr: case KW_substr: case KW_strupr: case KW_strlwr:
	case KW_vstr: case KW_datetime:
		return true;
	default:
		break;
	}
	return t.t->kind == TK_STR || (t.val && t.val->k == V_STR);
}

static bool is_colour_kw(int kw)
{
	switch (kw) {
	case KW_rgb: case KW_rgbf: case KW_rgbt: case KW_rgbft: case KW_srgb: case KW_srgbf:
	case KW_srgbt: case KW_srgbft: case KW_red: case KW_green: case KW_blue: case KW_filter:
	case KW_transmit: case KW_alpha: case KW_color: case KW_colour:
		return true;
	default:
		return false;
	}
}

static bool is_num_start(struct tv t)
{
	switch (t.t->kind) {
	case TK_NUM: return true;
	case TK_PUNCT: return t.t->ch == '<' || t.t->ch == '(' || t.t->ch == '+' || t.t->ch == '-' || t.t->ch == '!';
	case TK_WORD: break;
	default: return false;
	}
	if (t.val)
		return t.val->k == V_NUM;
	switch (tkw(t)) {
	case KW_abs: case KW_acos: case KW_acosh: case KW_asc: case KW_asin: case KW_asinh: case KW_atan:
	case KW_atan2: case KW_atanh: case KW_bitwise_and: case KW_bitwise_or: case KW_bitwise_xor:
	case KW_ceil: case KW_clock: case KW_clock_on: case KW_cos: case KW_cosh: case KW_defined:
	case KW_degrees: case KW_div: case KW_exp: case KW_false: case KW_floor: case KW_int: case KW_ln:
	case KW_log: case KW_max: case KW_min: case KW_mod: case KW_no: case KW_off: case KW_on: case KW_pi:
	case KW_pow: case KW_radians: case KW_rand: case KW_seed: case KW_select: case KW_sin: case KW_sinh:
	case KW_sqrt: case KW_strcmp: case KW_strlen: case KW_tan: case KW_tanh: case KW_true: case KW_val:
	case KW_vdot: case KW_version: case KW_vlength: case KW_yes: case KW_vaxis_rotate: case KW_vcross:
	case KW_vnormalize: case KW_vrotate: case KW_x: case KW_y: case KW_z: case KW_t: case KW_u: case KW_v:
	case KW_dimension_size: case KW_dimensions: case KW_file_exists: case KW_inside: case KW_now:
	case KW_vturbulence: case KW_trace: case KW_min_extent: case KW_max_extent: case KW_sqr:
	case KW_sum: case KW_prod:
		return true;
	default:
		return false;
	}
}


/* ---- unsupported features -------------------------------------------------- */

static void mark_unsup(struct front *F, const struct unsup **u, const char *what, struct src_loc l)
{
	if (u && !*u) {
		struct unsup *x = fa(F, sizeof *x);
		x->what = what;
		x->loc = l;
		*u = x;
	}
}

static void inherit_unsup(const struct unsup **u, const struct unsup *from)
{
	if (u && !*u && from)
		*u = from;
}

/* Skip the rest of the current block, through its closing '}'. */
static void skip_rest(struct front *F)
{
	int depth = 0;
	for (;;) {
		struct tv t = next(F);
		if (t.t->kind == TK_EOF)
			fail_expected(F, t, "'}'");
		if (tpunct(t, '{'))
			depth++;
		else if (tpunct(t, '}') && depth-- == 0)
			return;
	}
}

/* Skip one balanced "{ ... }" if it comes next. */
static void skip_braces(struct front *F)
{
	if (accept(F, '{'))
		skip_rest(F);
}

static void error_unsup(struct front *F, const struct unsup *u, struct src_loc use)
{
	if (use.line && (use.line != u->loc.line || use.col != u->loc.col || use.file != u->loc.file)) {
		diag_msg(&F->diag, DIAG_ERROR, use, "'%s' is not supported by strahl", u->what);
		note_at(F, u->loc, "'%s' appears here", u->what);
	} else {
		diag_msg(&F->diag, DIAG_ERROR, u->loc, "'%s' is not supported by strahl", u->what);
	}
	context_notes(F);
	check_error_limit(F);
}

/* ---- transforms ------------------------------------------------------------ */

/* a then x, as a fresh transform (never changes a shared one) */
static bool xf_finite(const struct xform *x)
{
	int i, j;
	for (i = 0; i < 4; i++)
		for (j = 0; j < 3; j++)
			if (!isfinite(x->m[i][j]) || !isfinite(x->inv[i][j]))
				return false;
	return true;
}

static struct xform *xf_then(struct front *F, const struct xform *a, const struct xform *x)
{
	struct xform *r = sa(F, sizeof *r);
	if (a)
		xform_compose(r, a, x);
	else
		*r = *x;
	if (!xf_finite(r))
		fail_at(F, F->xf_loc, "the transformations together overflow: the result is not a finite number");
	return r;
}

static vec3 scale_vector(struct front *F, struct src_loc l)
{
	vec3 v = parse_vector(F);
	if (v.x == 0 || v.y == 0 || v.z == 0) {
		warn_at(F, l, "scale by 0 (in%s%s%s) changed to 1", v.x == 0 ? " x" : "", v.y == 0 ? " y" : "",
			v.z == 0 ? " z" : "");
		if (v.x == 0) v.x = 1;
		if (v.y == 0) v.y = 1;
		if (v.z == 0) v.z = 1;
	}
	return v;
}

static void parse_matrix(struct front *F, struct xform *x, struct src_loc l)
{
	double m[12];
	int i;
	expect(F, '<', "to start the 12 matrix values");
	for (i = 0; i < 12; i++) {
		m[i] = parse_float(F);
		if (i < 11)
			optional_comma(F);
	}
	expect(F, '>', "after the 12th matrix value");
	/* POV-Ray replaces a zero column of the linear part by a unit scale,
	 * testing against an absolute 1e-10, which also hits every column of
	 * a matrix that is simply small (scale 1e-12).  Zero here is relative
	 * to the matrix's largest linear entry: below the rounding of the
	 * other columns, it cannot be told from 0.  The translation row plays
	 * no part in singularity. */
	{
		double big = 0, col[3];
		for (i = 0; i < 3; i++) {
			col[i] = fmax(fabs(m[i]), fmax(fabs(m[3 + i]), fabs(m[6 + i])));
			big = fmax(big, col[i]);
		}
		for (i = 0; i < 3; i++) {
			if (col[i] == 0) {
				warn_at(F, l, "matrix column %d is zero: scale by 0 changed to 1", i);
				m[i * 4] = 1;
			} else if (col[i] <= 8 * DBL_EPSILON * big) {
				warn_at(F, l, "matrix column %d is %.3g times the matrix's largest entry, "
					"zero to rounding: scale changed to 1", i, col[i] / big);
				m[i * 4] = 1;
			}
		}
	}
	if (!xform_matrix(x, m))
		fail_at(F, l, "singular matrix");
}

static bool parse_transform_item(struct front *F, struct tv t, struct xform *out);

/* ---- colours ------------------------------------------------------------- */

static double srgb_decode(double c)
{
	return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

static bool is_colour_start(struct tv t)
{
	if (is_colour_kw(tkw(t)))
		return true;
	return t.val && t.val->k == V_NUM && t.val->n == 5;
}

/* SDL_SUBSET 2.5.  rgb_only: light, finish and ambient colours (3 terms). */
static struct colour parse_colour(struct front *F, bool rgb_only)
{
	struct colour c = { 0, 0, 0, 0, 0 };
	double *ch[5];
	struct tv t = next(F);
	struct src_loc l = tloc(t.t);
	int kw;
	ch[0] = &c.r; ch[1] = &c.g; ch[2] = &c.b; ch[3] = &c.f; ch[4] = &c.t;
	if (tkw(t) == KW_color || tkw(t) == KW_colour) {
		t = next(F);
		if (t.t->kind == TK_WORD && t.t->u.name->kw < 0 && !t.val)
			fail_expected(F, t, "a colour after 'color'");
	}
	kw = tkw(t);
	switch (kw) {
	case KW_rgb: case KW_rgbf: case KW_rgbt: case KW_rgbft:
	case KW_srgb: case KW_srgbf: case KW_srgbt: case KW_srgbft: {
		int n = (kw == KW_rgb || kw == KW_srgb) ? 3 : (kw == KW_rgbft || kw == KW_srgbft) ? 5 : 4;
		int terms = n, i;
		struct num r;
		struct src_loc el = tloc(peek(F).t);
		if ((kw == KW_srgb || kw == KW_srgbf || kw == KW_srgbt || kw == KW_srgbft) && !F->gamma_given)
			fail_at(F, l, "'%s' colours need assumed_gamma to be set first", t.t->u.name->s);
		r = parse_full(F, &terms);
		if (r.n > n)
			warn_at(F, el, "suspicious expression after '%s': %d components for %d", t.t->u.name->s, r.n, n);
		r = promote(r, n);
		for (i = 0; i < r.n && i < 5; i++)
			*ch[i] = r.v[i];
		if ((kw == KW_rgbt || kw == KW_srgbt) && r.n == 4) {
			c.t = c.f;
			c.f = 0;
		}
		if (kw >= KW_srgb && kw <= KW_srgbt) {
			c.r = srgb_decode(c.r);
			c.g = srgb_decode(c.g);
			c.b = srgb_decode(c.b);
		}
		break;
	}
	case KW_red: case KW_green: case KW_blue: case KW_filter: case KW_transmit: case KW_alpha:
		unget(F, t);
		break;
	default:
		if (is_num_start(t)) {
			int n = rgb_only ? 3 : 5, terms = n, i;
			struct num r;
			unget(F, t);
			r = parse_full(F, &terms);
			if (r.n > 5)
				r.n = 5;
			r = promote(r, n);
			for (i = 0; i < r.n; i++)
				*ch[i] = r.v[i];
		} else {
			unget(F, t);
			return c;
		}
	}
	for (;;) {
		t = next(F);
		switch (tkw(t)) {
		case KW_red: c.r = parse_float(F); continue;
		case KW_green: c.g = parse_float(F); continue;
		case KW_blue: c.b = parse_float(F); continue;
		case KW_filter: case KW_alpha: c.f = parse_float(F); continue;
		case KW_transmit: c.t = parse_float(F); continue;
		default: break;
		}
		unget(F, t);
		break;
	}
	if (rgb_only && (c.f != 0 || c.t != 0)) {
		warn_at(F, l, "expected a pure RGB colour: filter and transmit have no effect here");
		c.f = c.t = 0;
	}
	return c;
}

/* ---- pigments, finishes, interiors, textures ------------------------------ */

static struct pigment *pig_copy(struct front *F, const struct pigment *p)
{
	struct pigment *r = sa(F, sizeof *r);
	*r = *p;
	return r;
}

static struct pigment *pig_xform(struct front *F, const struct pigment *p, const struct xform *x)
{
	struct pigment *r = pig_copy(F, p);
	r->trans = xf_then(F, p->trans, x);
	if (p->map) {
		size_t i;
		bool any = false;
		for (i = 0; i < p->map->n; i++)
			any |= p->map->e[i].pigment != NULL;
		if (any) {
			struct blend_map *m = sa(F, sizeof *m);
			m->n = p->map->n;
			m->e = sa(F, m->n * sizeof *m->e);
			for (i = 0; i < m->n; i++) {
				m->e[i] = p->map->e[i];
				if (m->e[i].pigment)
					m->e[i].pigment = pig_xform(F, m->e[i].pigment, x);
			}
			r->map = m;
		}
	}
	return r;
}

static struct texture *tex_new(struct front *F, size_t nlayers, struct src_loc l)
{
	struct texture *t = sa(F, sizeof *t);
	t->loc = l;
	t->nlayers = nlayers;
	t->layers = sa(F, (nlayers ? nlayers : 1) * sizeof *t->layers);
	return t;
}

static struct texture *tex_copy(struct front *F, const struct texture *s)
{
	struct texture *t = tex_new(F, s->nlayers, s->loc);
	memcpy(t->layers, s->layers, s->nlayers * sizeof *t->layers);
	return t;
}

static struct texture *tex_xform(struct front *F, const struct texture *s, const struct xform *x)
{
	struct texture *t;
	size_t i;
	if (!s)
		return NULL;
	t = tex_copy(F, s);
	for (i = 0; i < t->nlayers; i++) {
		if (t->layers[i].pigment)
			t->layers[i].pigment = pig_xform(F, t->layers[i].pigment, x);
		if (t->layers[i].normal) {
			struct normal *nm = sa(F, sizeof *nm);
			*nm = *t->layers[i].normal;
			nm->pat.trans = xf_then(F, nm->pat.trans, x);
			t->layers[i].normal = nm;
		}
	}
	return t;
}

/* top on top of bottom: layers[0] is the top */
static struct texture *tex_stack(struct front *F, const struct texture *top, const struct texture *bottom)
{
	struct texture *t = tex_new(F, top->nlayers + bottom->nlayers, top->loc);
	memcpy(t->layers, top->layers, top->nlayers * sizeof *t->layers);
	memcpy(t->layers + top->nlayers, bottom->layers, bottom->nlayers * sizeof *t->layers);
	return t;
}

static struct texture *tex_default(struct front *F, struct src_loc l)
{
	struct texture *t = tex_new(F, 1, l);
	t->layers[0].pigment = F->def_pig;
	t->layers[0].finish = F->def_fin;
	t->layers[0].normal = F->def_nrm_typed ? F->def_nrm : NULL;
	return t;
}

static struct blend_map *parse_colour_map_body(struct front *F, struct src_loc l)
{
	struct blend_entry e[256];
	size_t n = 0;
	struct blend_map *m;
	struct tv t = next(F);
	if (t.val && t.val->k == V_CMAP) {
		expect(F, '}', "to close 'color_map'");
		return t.val->p;
	}
	unget(F, t);
	for (;;) {
		double v;
		t = next(F);
		if (tpunct(t, '}'))
			break;
		if (!tpunct(t, '['))
			fail_expected(F, t, "'[' or '}' in 'color_map'");
		v = parse_float(F);
		optional_comma(F);
		t = peek(F);
		if (!is_colour_start(t) && is_num_start(t)) {
			/* old form: [v1, v2 colour c1 colour c2] */
			double v2 = parse_float(F);
			struct colour c1, c2;
			c1 = parse_colour(F, false);
			t = next(F);
			if (tkw(t) != KW_color && tkw(t) != KW_colour)
				fail_expected(F, t, "'color' before the second colour of an old-style map entry");
			unget(F, t);
			c2 = parse_colour(F, false);
			if (n + 2 > 256)
				fail_at(F, l, "more than 256 entries in color_map");
			e[n].value = v; e[n].colour = c1; e[n].pigment = NULL; n++;
			e[n].value = v2; e[n].colour = c2; e[n].pigment = NULL; n++;
		} else {
			if (!is_colour_start(t))
				fail_expected(F, t, "a colour in the 'color_map' entry");
			if (n == 256)
				fail_at(F, l, "more than 256 entries in color_map");
			e[n].value = v;
			e[n].colour = parse_colour(F, false);
			e[n].pigment = NULL;
			n++;
		}
		expect(F, ']', "to close the 'color_map' entry");
	}
	if (n == 0)
		fail_at(F, l, "a color_map needs at least one entry");
	{
		size_t i, k = 0;
		m = sa(F, sizeof *m);
		m->e = sa(F, n * sizeof *m->e);
		for (i = 0; i < n; i++) {
			if (k && memcmp(&m->e[k - 1], &e[i], sizeof e[i]) == 0)
				continue;
			m->e[k++] = e[i];
		}
		m->n = k;
	}
	return m;
}

static bool is_wave(int kw)
{
	return kw == KW_ramp_wave || kw == KW_sine_wave || kw == KW_triangle_wave ||
	       kw == KW_scallop_wave || kw == KW_cubic_wave || kw == KW_poly_wave;
}

static bool is_unsup_pattern(int kw)
{
	switch (kw) {
	case KW_bumps: case KW_dents: case KW_ripples:
	case KW_waves:
	case KW_cells: case KW_quilted: case KW_facets: case KW_brick:
	case KW_mandel: case KW_julia: case KW_function:
	case KW_pigment_pattern: case KW_image_map: case KW_tiling: case KW_pavement: case KW_average:
	case KW_object: case KW_slope: case KW_aoi: case KW_cubic: case KW_magnet: case KW_square:
	case KW_triangular: case KW_density_file: case KW_image_pattern:
		return true;
	default:
		return false;
	}
}

static struct pigment *parse_pigment_body(struct front *F, const struct pigment *base,
					  const struct unsup **u, struct src_loc l);

static void set_wave(struct front *F, struct pigment *p, int kw)
{
	switch (kw) {
	case KW_ramp_wave: p->wave = WAVE_RAMP; break;
	case KW_sine_wave: p->wave = WAVE_SINE; break;
	case KW_triangle_wave: p->wave = WAVE_TRIANGLE; break;
	case KW_scallop_wave: p->wave = WAVE_SCALLOP; break;
	case KW_cubic_wave: p->wave = WAVE_CUBIC; break;
	default: {
		struct tv t = peek(F);
		p->wave = WAVE_POLY;
		p->wave_exponent = 1;
		if (is_num_start(t))
			p->wave_exponent = parse_float(F);
	}
	}
}

static bool is_noise_pattern(int kw);
static void pig_turb(struct pigment *p);
static void set_noise_pattern(struct pigment *p, int kw);
static void skip_to(struct front *F, int close);
static bool map_has_pigments(const struct blend_map *m);
static struct blend_map *parse_pigment_map_body(struct front *F, const struct unsup **u, struct src_loc l);

/* pigment { [PIGMENT_ID] [PATTERN] { PATTERN_MOD } } after the '{' */
/* The pigment parsed into *p, shared with the previous one when they are
 * equal (a loop placing a million spheres makes one pigment, not a million). */
static struct pigment *pig_keep(struct front *F, const struct pigment *p)
{
	const struct pigment *q = F->last_pig;
	if (q && q->kind == p->kind && q->loc.file == p->loc.file && q->loc.line == p->loc.line &&
	    q->loc.col == p->loc.col && memcmp(&q->colour, &p->colour, sizeof p->colour) == 0 &&
	    q->map == p->map && q->vector.x == p->vector.x && q->vector.y == p->vector.y &&
	    q->vector.z == p->vector.z && q->frequency == p->frequency && q->phase == p->phase &&
	    q->wave == p->wave && q->wave_exponent == p->wave_exponent && q->trans == p->trans &&
	    q->has_turb == p->has_turb && q->turbulence.x == p->turbulence.x &&
	    q->turbulence.y == p->turbulence.y && q->turbulence.z == p->turbulence.z &&
	    q->octaves == p->octaves && q->omega == p->omega && q->lambda == p->lambda &&
	    q->agate_turb == p->agate_turb && q->noise_generator == p->noise_generator)
		return F->last_pig;
	F->last_pig = pig_copy(F, p);
	return F->last_pig;
}

static bool is_turb_kw(int kw)
{
	return kw == KW_turbulence || kw == KW_octaves || kw == KW_omega || kw == KW_lambda;
}

/* turbulence, octaves, omega or lambda of a pattern (the first one sets
 * the others' defaults) */
static void parse_turb_item(struct front *F, struct pigment *p, int kw)
{
	pig_turb(p);
	if (kw == KW_turbulence) {
		p->turbulence = parse_vector(F);
	} else if (kw == KW_octaves) {
		double o = parse_float(F);
		p->octaves = o < 1 ? 1 : o > 10 ? 10 : (int)o;
	} else if (kw == KW_omega) {
		p->omega = parse_float(F);
	} else {
		p->lambda = parse_float(F);
	}
}

/* The body of a pigment up to and including `close` ('}' for pigment {},
 * ']' for a pigment_map entry). */
static struct pigment *parse_pigment_upto(struct front *F, const struct pigment *base,
					  const struct unsup **u, struct src_loc l, int close)
{
	struct pigment tmp, *p = &tmp;
	struct tv t = next(F);
	int kw;
	tmp = *base;
	p->loc = l;
	if (t.val && t.val->k == V_PIG) {
		tmp = *(const struct pigment *)t.val->p;
		p->loc = l;
		if (t.val->unsup) {
			inherit_unsup(u, t.val->unsup);
			skip_to(F, close);
			return pig_keep(F, p);
		}
		t = next(F);
	}
	kw = tkw(t);
	if (is_colour_start(t)) {
		unget(F, t);
		p->kind = PAT_SOLID;
		p->colour = parse_colour(F, false);
		p->map = NULL;
	} else if (kw == KW_checker || kw == KW_hexagon) {
		/* list patterns: checker (blue, green), hexagon (blue, green, red) */
		int nl = kw == KW_checker ? 2 : 3;
		struct blend_map *m = sa(F, sizeof *m);
		m->n = (size_t)nl;
		m->e = sa(F, (size_t)nl * sizeof *m->e);
		m->e[0].value = 0;
		m->e[0].colour = (struct colour){ 0, 0, 1, 0, 0 };
		m->e[1].value = 1;
		m->e[1].colour = (struct colour){ 0, 1, 0, 0, 0 };
		if (nl == 3) {
			m->e[2].value = 2;
			m->e[2].colour = (struct colour){ 1, 0, 0, 0, 0 };
		}
		p->kind = kw == KW_checker ? PAT_CHECKER : PAT_HEXAGON;
		p->frequency = 0;
		{
			int i;
			for (i = 0; i < nl; i++) {
				struct tv c = peek(F);
				if (is_colour_start(c)) {
					m->e[i].colour = parse_colour(F, false);
				} else if (tkw(c) == KW_pigment) {
					next(F);
					expect(F, '{', "after 'pigment'");
					m->e[i].pigment = parse_pigment_body(F, F->def_pig, u, tloc(c.t));
				} else {
					break;
				}
				optional_comma(F);
			}
		}
		p->map = m;
	} else if (kw == KW_gradient) {
		vec3 v = parse_vector(F);
		if (v3_len(v) == 0)
			fail_at(F, tloc(t.t), "gradient direction has zero length");
		p->kind = PAT_GRADIENT;
		p->vector = v3_norm(v);
		p->frequency = 1;
		p->map = NULL;
	} else if (is_noise_pattern(kw)) {
		set_noise_pattern(p, kw);
		if (kw == KW_spiral1 || kw == KW_spiral2)
			p->arms = (double)(short)parse_float(F);
	} else if (is_unsup_pattern(kw)) {
		mark_unsup(F, u, t.t->u.name->s, tloc(t.t));
		skip_to(F, close);
		return pig_keep(F, p);
	} else {
		unget(F, t);
	}
	for (;;) {
		struct xform x;
		t = next(F);
		kw = tkw(t);
		if (tpunct(t, close))
			break;
		if (kw == KW_color_map || kw == KW_colour_map) {
			if (p->kind == PAT_SOLID || p->kind == PAT_CHECKER || p->kind == PAT_HEXAGON)
				fail_at(F, tloc(t.t), "cannot use color_map with this pattern type");
			expect(F, '{', "after 'color_map'");
			p->map = parse_colour_map_body(F, tloc(t.t));
		} else if (kw == KW_frequency) {
			p->frequency = parse_float(F);
		} else if (kw == KW_phase) {
			p->phase = parse_float(F);
		} else if (is_wave(kw)) {
			set_wave(F, p, kw);
		} else if (kw == KW_quick_color || kw == KW_quick_colour) {
			(void)parse_colour(F, false);
		} else if (kw == KW_noise_generator) {
			double g = parse_float(F);
			p->noise_generator = g < 1 ? 1 : g > 3 ? 3 : (int)g;
		} else if (parse_transform_item(F, t, &x)) {
			if (map_has_pigments(p->map))
				tmp = *pig_xform(F, p, &x); /* the entries move with it */
			else
				p->trans = xf_then(F, p->trans, &x);
		} else if (kw == KW_pigment_map) {
			if (p->kind == PAT_SOLID || p->kind == PAT_CHECKER || p->kind == PAT_HEXAGON)
				fail_at(F, tloc(t.t), "cannot use pigment_map with this pattern type");
			expect(F, '{', "after 'pigment_map'");
			p->map = parse_pigment_map_body(F, u, tloc(t.t));
		} else if (is_turb_kw(kw)) {
			parse_turb_item(F, p, kw);
		} else if (kw == KW_agate_turb) {
			if (p->kind != PAT_AGATE)
				fail_at(F, tloc(t.t), "cannot use agate_turb with a non-agate pattern");
			p->agate_turb = parse_float(F);
		} else if (p->kind == PAT_CRACKLE &&
			   (kw == KW_form || kw == KW_metric || kw == KW_offset || kw == KW_solid)) {
			if (kw == KW_form)
				p->crackle_form = parse_vector(F);
			else if (kw == KW_metric)
				p->crackle_metric = parse_vector(F).x; /* a vector for old scenes: x is used */
			else if (kw == KW_offset)
				p->crackle_offset = parse_float(F);
			else
				p->crackle_solid = true;
		} else if (kw == KW_warp || is_unsup_pattern(kw)) {
			mark_unsup(F, u, t.t->u.name->s, tloc(t.t));
			skip_to(F, close);
			return pig_keep(F, p);
		} else {
			fail_expected(F, t, "a pigment modifier or '}'");
		}
	}
	return pig_keep(F, p);
}

static struct pigment *parse_pigment_body(struct front *F, const struct pigment *base,
					  const struct unsup **u, struct src_loc l)
{
	return parse_pigment_upto(F, base, u, l, '}');
}

/* A finish equal to the last one made is that one: a loop of objects with
 * the same finish block holds one copy (memcmp is exact here: every
 * finish is a memcpy of another one with fields assigned) */
static struct finish *fin_keep(struct front *F, const struct finish *f)
{
	struct finish *k;
	if (F->last_fin && memcmp(F->last_fin, f, sizeof *f) == 0)
		return F->last_fin;
	k = sa(F, sizeof *k);
	memcpy(k, f, sizeof *k);
	F->last_fin = k;
	return k;
}

static void scene_parse(struct front *F, int start);
static struct sky_sphere *parse_sky_sphere_body(struct front *F, struct src_loc l, const struct unsup **u);
static struct fog *parse_fog_body(struct front *F, struct src_loc l);
static struct texture *parse_texture_body(struct front *F, const struct unsup **u, struct src_loc l);
static void parse_material_body(struct front *F, struct material *m, const struct interior *base,
				const struct unsup **u);

/* finish { ... } after its '{', on base (the statement grammar reads it) */
static struct finish *parse_finish_body(struct front *F, const struct finish *base, const struct unsup **u)
{
	struct finish fb, *saved = F->it_fin;
	const struct unsup **su = F->it_u;
	memcpy(&fb, base, sizeof fb);
	F->it_fin = &fb;
	F->it_u = u;
	scene_parse(F, SC_START_FINISH);
	F->it_fin = saved;
	F->it_u = su;
	return fin_keep(F, &fb);
}

/* interior { ... } after its '{', on base (or the default) */
static struct interior *parse_interior_body(struct front *F, const struct interior *base, const struct unsup **u)
{
	struct interior *in = sa(F, sizeof *in), *saved = F->it_in;
	const struct unsup **su = F->it_u;
	*in = base ? *base : interior_default();
	F->it_in = in;
	F->it_u = u;
	scene_parse(F, SC_START_INTERIOR);
	F->it_in = saved;
	F->it_u = su;
	return in;
}

/* Room for one more element in an arena array of n (capacity *cap,
 * doubled when full): the old elements are copied, the old block stays in
 * the arena. */
static void *sa_grow(struct front *F, void *old, size_t n, size_t *cap, size_t size)
{
	void *b;
	if (n < *cap)
		return old;
	*cap = *cap ? *cap * 2 : 8;
	b = sa(F, *cap * size);
	if (n)
		memcpy(b, old, n * size);
	return b;
}

/* slope_map { [value <height, slope>] ... } after the '{' */
static void parse_slope_map_body(struct front *F, struct normal *n, struct src_loc l)
{
	size_t cap = 0;
	struct slope_entry *e = NULL;
	n->nslope = 0;
	for (;;) {
		struct tv t = next(F);
		if (tpunct(t, '}'))
			break;
		if (!tpunct(t, '['))
			fail_expected(F, t, "'[' or '}' in 'slope_map'");
		e = sa_grow(F, e, n->nslope, &cap, sizeof *e);
		struct slope_entry *x = &e[n->nslope++];
		x->value = parse_float(F);
		optional_comma(F);
		vec3 hs = parse_vector(F);
		x->height = hs.x;
		x->slope = hs.y;
		expect(F, ']', "to close a 'slope_map' entry");
	}
	if (n->nslope == 0)
		fail_at(F, l, "slope_map has no entries");
	n->slope = e;
}

/* normal { [NORMAL_ID] [PATTERN [amount]] { modifiers } } after the '{'
 * (POV-Ray's Parse_Tnormal): base is the normal being modified, or NULL for
 * a new one (a copy of the #default normal when there is one).  *typed:
 * whether it names a pattern; NULL: it must. */
static void parse_normal_map_body(struct front *F, struct normal *n, const struct unsup **u,
				  struct src_loc l);
static struct normal *parse_normal_body(struct front *F, const struct normal *base,
					const struct unsup **u, struct src_loc l);

static struct normal *parse_normal_typed(struct front *F, const struct normal *base,
					 const struct unsup **u, struct src_loc l, bool *typed, int close)
{
	struct normal *n = sa(F, sizeof *n);
	struct pigment *p = &n->pat;
	bool have = base != NULL;
	struct tv t;
	int kw;
	if (!base && F->def_nrm) {
		base = F->def_nrm;
		have = F->def_nrm_typed;
	}
	t = next(F);
	if (base) {
		*n = *base;
	} else {
		n->kind = NRM_BUMPS;
		n->amount = 0.5;
		n->accuracy = 0.02;
		p->kind = PAT_BOZO;
		p->frequency = 1;
	}
	n->loc = l;
	if (t.val && t.val->k == V_NRM) {
		*n = *(const struct normal *)t.val->p;
		n->loc = l;
		have = true;
		if (t.val->unsup) {
			inherit_unsup(u, t.val->unsup);
			skip_to(F, close);
			return n;
		}
		t = next(F);
	}
	kw = tkw(t);
	if (kw == KW_bumps || kw == KW_dents || kw == KW_wrinkles || kw == KW_ripples || kw == KW_waves) {
		n->kind = kw == KW_bumps ? NRM_BUMPS : kw == KW_dents ? NRM_DENTS
			: kw == KW_wrinkles ? NRM_WRINKLES : kw == KW_ripples ? NRM_RIPPLES : NRM_WAVES;
		p->kind = PAT_BOZO;
		p->frequency = 1;
		p->phase = 0;
		p->wave = WAVE_RAMP;
		have = true;
	} else if (kw == KW_gradient) {
		vec3 v = parse_vector(F);
		if (v3_len(v) == 0)
			fail_at(F, tloc(t.t), "gradient direction has zero length");
		n->kind = NRM_PATTERN;
		p->kind = PAT_GRADIENT;
		p->vector = v3_norm(v);
		p->frequency = 1;
		p->wave = WAVE_RAMP;
		have = true;
	} else if (is_noise_pattern(kw)) {
		n->kind = NRM_PATTERN;
		p->wave = WAVE_RAMP;
		set_noise_pattern(p, kw);
		if (kw == KW_spiral1 || kw == KW_spiral2)
			p->arms = (double)(short)parse_float(F);
		have = true;
	} else if (kw == KW_quilted) {
		n->kind = NRM_QUILTED;
		p->kind = PAT_BOZO;
		p->frequency = 1;
		p->wave = WAVE_RAMP;
		n->control0 = n->control1 = 1;
		have = true;
	} else if (kw == KW_average) {
		n->kind = NRM_AVERAGE;
		p->kind = PAT_BOZO;
		p->frequency = 1;
		p->wave = WAVE_RAMP;
		n->nmap = 0;
		have = true;
	} else if (kw == KW_checker || kw == KW_hexagon) {
		/* list patterns: checker normal { } normal { } is a normal_map
		 * with entries at 0 and 1 (hexagon: 0, 1, 2) */
		int nl = kw == KW_checker ? 2 : 3, got = 0;
		struct normal *ent[3] = { NULL, NULL, NULL };
		n->kind = NRM_PATTERN;
		p->kind = kw == KW_checker ? PAT_CHECKER : PAT_HEXAGON;
		p->frequency = 0;
		p->wave = WAVE_RAMP;
		p->map = NULL;
		n->nmap = 0;
		n->map = NULL;
		while (got < nl && tkw(peek(F)) == KW_normal) {
			struct tv c = next(F);
			expect(F, '{', "after 'normal'");
			ent[got++] = parse_normal_body(F, NULL, u, tloc(c.t));
			optional_comma(F);
		}
		if (got > 0) {
			n->nmap = (size_t)nl;
			n->map = sa(F, (size_t)nl * sizeof *n->map);
			for (int i = 0; i < nl; i++) {
				n->map[i].value = i;
				n->map[i].normal = ent[i];
				if (!ent[i]) {
					/* not given: a flat entry */
					struct normal *z = sa(F, sizeof *z);
					z->kind = NRM_BUMPS;
					z->accuracy = 0.02;
					z->pat.kind = PAT_BOZO;
					z->pat.frequency = 1;
					n->map[i].normal = z;
				}
			}
		}
		have = true;
	} else if (is_unsup_pattern(kw) || kw == KW_facets || kw == KW_bump_map) {
		mark_unsup(F, u, t.t->u.name->s, tloc(t.t));
		skip_to(F, close);
		return n;
	} else {
		unget(F, t);
	}
	if (typed)
		*typed = have;
	else if (!have)
		fail_at(F, l, "no normal type given");
	/* the amount may follow the pattern, after an optional comma */
	optional_comma(F);
	if (is_num_start(peek(F)))
		n->amount = parse_float(F);
	for (;;) {
		struct xform x;
		t = next(F);
		kw = tkw(t);
		if (tpunct(t, close))
			break;
		if (kw == KW_bump_size) {
			n->amount = parse_float(F);
		} else if (kw == KW_accuracy) {
			n->accuracy = parse_float(F);
			if (!(n->accuracy != 0))
				fail_at(F, tloc(t.t), "accuracy must not be 0");
		} else if (kw == KW_no_bump_scale) {
			n->no_bump_scale = true;
		} else if (n->kind == NRM_QUILTED && (kw == KW_control0 || kw == KW_control1)) {
			if (kw == KW_control0)
				n->control0 = parse_float(F);
			else
				n->control1 = parse_float(F);
		} else if (kw == KW_frequency) {
			p->frequency = parse_float(F);
		} else if (kw == KW_phase) {
			p->phase = parse_float(F);
		} else if (is_wave(kw)) {
			set_wave(F, p, kw);
		} else if (kw == KW_noise_generator) {
			double g = parse_float(F);
			p->noise_generator = g < 1 ? 1 : g > 3 ? 3 : (int)g;
		} else if (parse_transform_item(F, t, &x)) {
			p->trans = xf_then(F, p->trans, &x);
		} else if (is_turb_kw(kw)) {
			parse_turb_item(F, p, kw);
		} else if (kw == KW_agate_turb) {
			if (p->kind != PAT_AGATE || n->kind != NRM_PATTERN)
				fail_at(F, tloc(t.t), "cannot use agate_turb with a non-agate pattern");
			p->agate_turb = parse_float(F);
		} else if (n->kind == NRM_PATTERN && p->kind == PAT_CRACKLE &&
			   (kw == KW_form || kw == KW_metric || kw == KW_offset || kw == KW_solid)) {
			if (kw == KW_form)
				p->crackle_form = parse_vector(F);
			else if (kw == KW_metric)
				p->crackle_metric = parse_vector(F).x;
			else if (kw == KW_offset)
				p->crackle_offset = parse_float(F);
			else
				p->crackle_solid = true;
		} else if (kw == KW_slope_map) {
			if (n->kind != NRM_PATTERN)
				fail_at(F, tloc(t.t), "cannot use slope_map with this normal type");
			expect(F, '{', "after 'slope_map'");
			parse_slope_map_body(F, n, tloc(t.t));
		} else if (kw == KW_normal_map) {
			if (n->kind != NRM_PATTERN && n->kind != NRM_AVERAGE)
				fail_at(F, tloc(t.t), "cannot use normal_map with this normal type");
			expect(F, '{', "after 'normal_map'");
			parse_normal_map_body(F, n, u, tloc(t.t));
		} else if (kw == KW_warp || is_unsup_pattern(kw)) {
			mark_unsup(F, u, t.t->u.name->s, tloc(t.t));
			skip_to(F, close);
			return n;
		} else {
			fail_expected(F, t, "a normal modifier or '}'");
		}
	}
	return n;
}

static struct normal *parse_normal_body(struct front *F, const struct normal *base,
					const struct unsup **u, struct src_loc l)
{
	return parse_normal_typed(F, base, u, l, NULL, '}');
}

/* normal_map { [value NORMAL_BODY] ... } after the '{': each entry starts
 * from the #default normal, as POV-Ray's do */
static void parse_normal_map_body(struct front *F, struct normal *n, const struct unsup **u,
				  struct src_loc l)
{
	size_t cap = 0;
	struct normal_map_entry *e = NULL;
	n->nmap = 0;
	for (;;) {
		struct tv t = next(F);
		if (tpunct(t, '}'))
			break;
		if (!tpunct(t, '['))
			fail_expected(F, t, "'[' or '}' in 'normal_map'");
		e = sa_grow(F, e, n->nmap, &cap, sizeof *e);
		struct normal_map_entry *x = &e[n->nmap++];
		/* average's weights may be left out: 1 */
		x->value = n->kind == NRM_AVERAGE && !is_num_start(peek(F)) ? 1 : parse_float(F);
		optional_comma(F);
		x->normal = parse_normal_typed(F, NULL, u, tloc(t.t), NULL, ']');
	}
	if (n->nmap == 0)
		fail_at(F, l, "normal_map has no entries");
	n->map = e;
}

/* texture { ... } after the '{' */
/* ---- objects ------------------------------------------------------------- */

/* objv records of objects already placed or taken into a CSG are used
 * again (a scene of a million spheres would otherwise keep a million) */
static struct objv *objv_new(struct front *F)
{
	struct objv *v = F->objv_free;
	if (!v)
		return fa(F, sizeof(struct objv));
	F->objv_free = (struct objv *)(void *)v->o;
	memset(v, 0, sizeof *v);
	return v;
}

static void objv_free(struct front *F, struct objv *v)
{
	v->o = (struct scene_object *)(void *)F->objv_free;
	F->objv_free = v;
}

/* An object holds only its own shape's member of the union: a sphere
 * needs 104 of the 216 bytes a smooth triangle does.  Nothing copies or
 * reads an object as a whole struct (obj_copy copies this size). */
static size_t obj_size(enum shape_kind k)
{
	const struct scene_object *o = NULL;
	size_t u = offsetof(struct scene_object, u);
	switch (k) {
	case SHAPE_SPHERE: return u + sizeof o->u.sphere;
	case SHAPE_BOX: return u + sizeof o->u.box;
	case SHAPE_PLANE: return u + sizeof o->u.plane;
	case SHAPE_CYLINDER: return u + sizeof o->u.cylinder;
	case SHAPE_CONE: return u + sizeof o->u.cone;
	case SHAPE_DISC: return u + sizeof o->u.disc;
	case SHAPE_TORUS: return u + sizeof o->u.torus;
	case SHAPE_POLYGON: return u + sizeof o->u.polygon;
	case SHAPE_POLY: return u + sizeof o->u.poly;
	case SHAPE_BLOB: return u + sizeof o->u.blob;
	case SHAPE_TEXT: return u + sizeof o->u.text;
	case SHAPE_SUPERELLIPSOID: return u + sizeof o->u.superell;
	case SHAPE_MESH: return u + sizeof o->u.mesh;
	case SHAPE_UNION: case SHAPE_MERGE: case SHAPE_INTERSECTION: case SHAPE_DIFFERENCE:
		return u + sizeof o->u.csg;
	default: return sizeof *o; /* triangles */
	}
}

static struct scene_object *obj_new(struct front *F, enum shape_kind k, struct src_loc l)
{
	struct scene_object *o = sa(F, obj_size(k));
	if (++F->nobjects > F->opts->limits.max_objects)
		fail_at(F, l, "more than %zu objects (raise it with --max-objects)", F->opts->limits.max_objects);
	o->kind = k;
	o->loc = l;
	return o;
}

static bool is_csg(enum shape_kind k)
{
	return k == SHAPE_UNION || k == SHAPE_MERGE || k == SHAPE_INTERSECTION || k == SHAPE_DIFFERENCE;
}

static struct scene_object *obj_copy(struct front *F, const struct scene_object *s)
{
	struct scene_object *o = sa(F, obj_size(s->kind));
	size_t i;
	memcpy(o, s, obj_size(s->kind));
	if (s->nbound) {
		o->bound = sa(F, s->nbound * sizeof *o->bound);
		for (i = 0; i < s->nbound; i++)
			o->bound[i] = obj_copy(F, s->bound[i]);
	}
	if (is_csg(s->kind)) {
		o->u.csg.children = sa(F, (s->u.csg.n + 1) * sizeof *o->u.csg.children);
		for (i = 0; i < s->u.csg.n; i++)
			o->u.csg.children[i] = obj_copy(F, s->u.csg.children[i]);
	}
	return o;
}

static struct light *light_copy(struct front *F, const struct light *s)
{
	struct light *l = sa(F, sizeof *l);
	*l = *s;
	if (s->looks_like)
		l->looks_like = obj_copy(F, s->looks_like);
	return l;
}

static struct objv *objv_copy(struct front *F, const struct objv *s)
{
	struct objv *v = objv_new(F);
	size_t i;
	*v = *s;
	if (s->o)
		v->o = obj_copy(F, s->o);
	if (s->l)
		v->l = light_copy(F, s->l);
	if (s->nlights) {
		v->lights = fa(F, s->nlights * sizeof *v->lights);
		for (i = 0; i < s->nlights; i++)
			v->lights[i] = light_copy(F, s->lights[i]);
	}
	return v;
}

static void obj_xform(struct front *F, struct scene_object *o, const struct xform *x)
{
	size_t b;
	for (b = 0; b < o->nbound; b++)
		obj_xform(F, o->bound[b], x);
	if (is_csg(o->kind)) {
		size_t i;
		for (i = 0; i < o->u.csg.n; i++)
			obj_xform(F, o->u.csg.children[i], x);
	} else {
		o->trans = xf_then(F, o->trans, x);
	}
	o->texture = tex_xform(F, o->texture, x);
	o->interior_texture = tex_xform(F, o->interior_texture, x);
	if (o->kind == SHAPE_MESH && o->u.mesh->ntextures) {
		struct mesh_data *m = sa(F, sizeof *m);
		size_t i;
		*m = *o->u.mesh;
		m->textures = sa(F, m->ntextures * sizeof *m->textures);
		for (i = 0; i < m->ntextures; i++)
			m->textures[i] = tex_xform(F, o->u.mesh->textures[i], x);
		o->u.mesh = m;
	}
}

static void light_xform(struct front *F, struct light *l, const struct xform *x)
{
	l->location = xform_point(x, l->location);
	l->point_at = xform_point(x, l->point_at);
	l->axis1 = xform_dir(x, l->axis1);
	l->axis2 = xform_dir(x, l->axis2);
	if (l->looks_like)
		obj_xform(F, l->looks_like, x);
}

static void objv_xform(struct front *F, struct objv *v, const struct xform *x)
{
	size_t i;
	if (v->o)
		obj_xform(F, v->o, x);
	if (v->l)
		light_xform(F, v->l, x);
	for (i = 0; i < v->nlights; i++)
		light_xform(F, v->lights[i], x);
}

static struct objv *parse_object(struct front *F, struct tv first);

static bool opt_bool(struct front *F)
{
	if (is_num_start(peek(F)))
		return fabs(parse_float(F)) > EPS;
	return true;
}

static void set_flag(struct scene_object *o, unsigned f, bool on)
{
	if (!o)
		return;
	if (on)
		o->flags |= f;
	else
		o->flags &= ~f;
}

/* The plain texture of o for pigment/finish written straight in the object. */
static struct texture *obj_plain_texture(struct front *F, struct scene_object *o, struct src_loc l)
{
	if (!o->texture)
		o->texture = tex_default(F, l);
	else
		o->texture = tex_copy(F, o->texture);
	return o->texture;
}

/* OBJ_MODS up to and including the closing '}' */
/* A clipped_by B: intersection { A, B } with B a member that only limits
 * (OBJ_NO_SURFACE): hits of A outside B are dropped, B never shows, and a
 * point is inside only when it is inside both (POV-Ray's Point_In_Clip) */
static void clip_object(struct front *F, struct objv *v, struct scene_object **c, size_t nc, struct src_loc l)
{
	struct scene_object *w;
	size_t i;
	if (!v->o)
		return;
	if (!nc) {
		warn_at(F, l, "'clipped_by' without objects has no effect");
		return;
	}
	w = obj_new(F, SHAPE_INTERSECTION, l);
	w->u.csg.n = nc + 1;
	w->u.csg.children = sa(F, (nc + 2) * sizeof *w->u.csg.children);
	w->u.csg.children[0] = v->o;
	for (i = 0; i < nc; i++) {
		struct scene_object *k = obj_copy(F, c[i]);
		k->flags |= OBJ_NO_SURFACE;
		w->u.csg.children[i + 1] = k;
	}
	v->o = w;
}

static void positive(struct front *F, double r, struct src_loc l, const char *what)
{
	if (!(r > 0))
		fail_at(F, l, "%s must be positive, found %g", what, r);
}

static vec3 unit_or_fail(struct front *F, vec3 v, struct src_loc l, const char *what)
{
	if (!(v3_len(v) > EPS))
		fail_at(F, l, "%s has zero length", what);
	return v3_norm(v);
}

static bool degenerate_triangle(vec3 a, vec3 b, vec3 c)
{
	vec3 n = v3_cross(v3_sub(b, a), v3_sub(c, a));
	double s = fmax(v3_len2(v3_sub(b, a)), v3_len2(v3_sub(c, a)));
	return !(v3_len2(n) > 64 * DBL_EPSILON * s * s) || s == 0;
}

static vec3 *sa_realloc_guard(struct front *F, vec3 *old, size_t n, size_t cap)
{
	vec3 *r = sa(F, cap * sizeof *r);
	if (n)
		memcpy(r, old, n * sizeof *r);
	return r;
}

/* mesh { triangle {...} smooth_triangle {...} inside_vector V mods } */
static void parse_mesh(struct front *F, struct scene_object *o, struct src_loc l)
{
	struct mesh_data *m = sa(F, sizeof *m);
	size_t capv = 0, capt = 0, capn = 0;
	struct texture **texs = NULL;
	size_t ntex = 0, captex = 0;
	o->u.mesh = m;
	for (;;) {
		struct tv t = next(F);
		int kw = tkw(t);
		vec3 p[3], n[3];
		int i, tex = -1;
		bool smooth = kw == KW_smooth_triangle;
		if (kw == KW_inside_vector) {
			m->has_inside_vector = true;
			m->inside_vector = parse_vector(F);
			continue;
		}
		if (kw != KW_triangle && kw != KW_smooth_triangle) {
			unget(F, t);
			break;
		}
		expect(F, '{', "after 'triangle'");
		for (i = 0; i < 3; i++) {
			p[i] = parse_vector(F);
			optional_comma(F);
			if (smooth) {
				n[i] = v3_norm(parse_vector(F));
				optional_comma(F);
			}
		}
		for (;;) {
			struct tv x = next(F);
			if (tkw(x) == KW_uv_vectors) {
				(void)parse_vector(F); optional_comma(F);
				(void)parse_vector(F); optional_comma(F);
				(void)parse_vector(F);
				continue;
			}
			if (tkw(x) == KW_texture) {
				struct tv id;
				expect(F, '{', "after 'texture'");
				id = next(F);
				if (!id.val || id.val->k != V_TEX)
					fail_expected(F, id, "a texture identifier in a mesh triangle");
				expect(F, '}', "after the texture identifier");
				if (ntex == captex) {
					struct texture **nt;
					captex = captex ? captex * 2 : 8;
					nt = fa(F, captex * sizeof *nt); /* arena: no leak on an error */
					if (ntex)
						memcpy(nt, texs, ntex * sizeof *nt);
					texs = nt;
				}
				texs[ntex] = id.val->p;
				tex = (int)ntex++;
				continue;
			}
			if (tkw(x) == KW_texture_list) {
				mark_unsup(F, NULL, "texture_list", tloc(x.t));
				fail_at(F, tloc(x.t), "'texture_list' in a mesh triangle is not supported by strahl");
			}
			if (!tpunct(x, '}'))
				fail_expected(F, x, "'}' to close the mesh triangle");
			break;
		}
		if (degenerate_triangle(p[0], p[1], p[2]))
			continue;
		if (m->nvertices + 3 > capv) {
			capv = capv ? capv * 2 : 64;
			m->vertices = sa_realloc_guard(F, m->vertices, m->nvertices, capv);
		}
		for (i = 0; i < 3; i++)
			m->vertices[m->nvertices + (size_t)i] = p[i];
		if (m->ntriangles == capt) {
			struct mesh_tri *nt;
			capt = capt ? capt * 2 : 32;
			nt = sa(F, capt * sizeof *nt);
			if (m->ntriangles)
				memcpy(nt, m->tris, m->ntriangles * sizeof *nt);
			m->tris = nt;
		}
		{
			struct mesh_tri *tr = &m->tris[m->ntriangles++];
			for (i = 0; i < 3; i++) {
				tr->v[i] = (int32_t)(m->nvertices + (size_t)i);
				tr->n[i] = -1;
			}
			tr->tex = tex;
			if (smooth) {
				if (m->nnormals + 3 > capn) {
					capn = capn ? capn * 2 : 64;
					m->normals = sa_realloc_guard(F, m->normals, m->nnormals, capn);
				}
				for (i = 0; i < 3; i++) {
					m->normals[m->nnormals] = n[i];
					tr->n[i] = (int32_t)m->nnormals++;
				}
				o->flags |= OBJ_SMOOTH;
			}
		}
		m->nvertices += 3;
	}
	if (m->ntriangles == 0)
		fail_at(F, l, "no triangles in mesh");
	if (ntex) {
		m->ntextures = ntex;
		m->textures = sa(F, ntex * sizeof *m->textures);
		memcpy(m->textures, texs, ntex * sizeof *texs);
	}
}

static size_t parse_count(struct front *F, const char *what)
{
	struct src_loc l = tloc(peek(F).t);
	double n = parse_float(F);
	if (n < 0 || n > 1e9)
		fail_at(F, l, "bad count %g in '%s'", n, what);
	optional_comma(F);
	return (size_t)n;
}

/* vertex_vectors { N, v1, v2 ... } after the keyword */
static vec3 *parse_vec_list(struct front *F, size_t *n, const char *what)
{
	size_t i, cnt;
	vec3 *v;
	expect(F, '{', what);
	cnt = parse_count(F, what);
	v = sa(F, (cnt + 1) * sizeof *v);
	for (i = 0; i < cnt; i++) {
		v[i] = parse_vector(F);
		optional_comma(F);
	}
	expect(F, '}', what);
	*n = cnt;
	return v;
}

static void parse_mesh2(struct front *F, struct scene_object *o, struct src_loc l)
{
	struct mesh_data *m = sa(F, sizeof *m);
	vec3 *nidx = NULL;
	size_t nn = 0, i;
	o->u.mesh = m;
	for (;;) {
		struct tv t = next(F);
		int kw = tkw(t);
		if (kw == KW_vertex_vectors) {
			m->vertices = parse_vec_list(F, &m->nvertices, "vertex_vectors");
		} else if (kw == KW_normal_vectors) {
			m->normals = parse_vec_list(F, &m->nnormals, "normal_vectors");
			for (i = 0; i < m->nnormals; i++)
				m->normals[i] = v3_norm(m->normals[i]);
		} else if (kw == KW_uv_vectors || kw == KW_uv_indices) {
			size_t k;
			(void)parse_vec_list(F, &k, "uv_vectors");
		} else if (kw == KW_texture_list) {
			size_t cnt;
			expect(F, '{', "after 'texture_list'");
			cnt = parse_count(F, "texture_list");
			m->ntextures = cnt;
			m->textures = sa(F, (cnt + 1) * sizeof *m->textures);
			for (i = 0; i < cnt; i++) {
				struct tv x = next(F);
				if (tkw(x) != KW_texture)
					fail_expected(F, x, "'texture' in 'texture_list'");
				expect(F, '{', "after 'texture'");
				m->textures[i] = parse_texture_body(F, NULL, tloc(x.t));
				optional_comma(F);
			}
			expect(F, '}', "to close 'texture_list'");
		} else if (kw == KW_face_indices) {
			size_t cnt;
			if (!m->vertices)
				fail_at(F, tloc(t.t), "mesh2: vertex_vectors must come before face_indices");
			expect(F, '{', "after 'face_indices'");
			cnt = parse_count(F, "face_indices");
			m->ntriangles = cnt;
			m->tris = sa(F, (cnt + 1) * sizeof *m->tris);
			for (i = 0; i < cnt; i++) {
				struct src_loc fl = tloc(peek(F).t);
				vec3 v = parse_vector(F);
				struct mesh_tri *tr = &m->tris[i];
				int k;
				tr->v[0] = dtoi(v.x); tr->v[1] = dtoi(v.y); tr->v[2] = dtoi(v.z);
				tr->n[0] = tr->n[1] = tr->n[2] = -1;
				tr->tex = -1;
				for (k = 0; k < 3; k++)
					if (tr->v[k] < 0 || (size_t)tr->v[k] >= m->nvertices)
						fail_at(F, fl, "mesh2 face index %d out of range (0..%zu)", tr->v[k],
							m->nvertices - 1);
				optional_comma(F);
				if (m->ntextures && peek(F).t->kind == TK_NUM) {
					double a = parse_float(F);
					tr->tex = dtoi(a);
					optional_comma(F);
					if (peek(F).t->kind == TK_NUM) {
						(void)parse_float(F);
						optional_comma(F);
						(void)parse_float(F);
						optional_comma(F);
					}
					if (tr->tex < 0 || (size_t)tr->tex >= m->ntextures)
						fail_at(F, fl, "mesh2 texture index %d out of range", tr->tex);
				}
			}
			expect(F, '}', "to close 'face_indices'");
		} else if (kw == KW_normal_indices) {
			nidx = parse_vec_list(F, &nn, "normal_indices");
		} else if (kw == KW_inside_vector) {
			m->has_inside_vector = true;
			m->inside_vector = parse_vector(F);
		} else {
			unget(F, t);
			break;
		}
	}
	if (!m->vertices)
		fail_at(F, l, "mesh2 without vertex_vectors");
	if (!m->ntriangles)
		fail_at(F, l, "no triangles in mesh2");
	if (m->nnormals) {
		if (nidx) {
			if (nn != m->ntriangles)
				fail_at(F, l, "mesh2: normal_indices has %zu entries for %zu faces", nn, m->ntriangles);
			for (i = 0; i < nn; i++) {
				int k;
				int32_t ix[3];
				ix[0] = dtoi(nidx[i].x); ix[1] = dtoi(nidx[i].y); ix[2] = dtoi(nidx[i].z);
				for (k = 0; k < 3; k++) {
					if (ix[k] < 0 || (size_t)ix[k] >= m->nnormals)
						fail_at(F, l, "mesh2 normal index %d out of range", ix[k]);
					m->tris[i].n[k] = ix[k];
				}
			}
		} else if (m->nnormals == m->nvertices) {
			for (i = 0; i < m->ntriangles; i++) {
				int k;
				for (k = 0; k < 3; k++)
					m->tris[i].n[k] = m->tris[i].v[k];
			}
		} else {
			fail_at(F, l, "mesh2: normal_indices missing (and not one normal per vertex)");
		}
		o->flags |= OBJ_SMOOTH;
	}
}

/* quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }, cubic { <20> }, quartic { <35> },
 * poly { N, <(N+1)(N+2)(N+3)/6> } with N up to 4, and sturm, which only
 * chooses POV-Ray's root finder (strahl's is always the robust one) */
static void parse_poly(struct front *F, struct scene_object *o, int kw, struct src_loc l, const struct unsup **u)
{
	int order = kw == KW_quadric ? 2 : kw == KW_cubic ? 3 : 4, n, i;
	double *c;
	if (kw == KW_poly) {
		struct src_loc ol = tloc(peek(F).t);
		double d = parse_float(F);
		if (d != floor(d) || d < 2 || d > 7)
			fail_at(F, ol, "poly order must be an integer from 2 to 7, found %g", d);
		order = (int)d;
		if (order > 4) /* an error only where the object is used */
			mark_unsup(F, u, order == 5 ? "poly of order 5" : order == 6 ? "poly of order 6"
						    : "poly of order 7", ol);
		expect(F, ',', "after the order of 'poly'");
	}
	n = (order + 1) * (order + 2) * (order + 3) / 6;
	c = sa(F, (size_t)n * sizeof *c);
	if (kw == KW_quadric) {
		/* A x2 + B y2 + C z2 + D xy + E xz + F yz + G x + H y + I z + J
		 * into the order x2 xy xz x y2 yz y z2 z 1 */
		vec3 a = parse_vector(F), b, g;
		optional_comma(F);
		b = parse_vector(F);
		optional_comma(F);
		g = parse_vector(F);
		optional_comma(F);
		c[9] = parse_float(F);
		c[0] = a.x; c[4] = a.y; c[7] = a.z;
		c[1] = b.x; c[2] = b.y; c[5] = b.z;
		c[3] = g.x; c[6] = g.y; c[8] = g.z;
	} else {
		expect(F, '<', "before the coefficients");
		for (i = 0; i < n; i++) {
			if (i)
				optional_comma(F);
			c[i] = parse_float(F);
		}
		expect(F, '>', kw == KW_poly ? "after the coefficients of 'poly'" : "after the coefficients");
	}
	for (i = 0; i < n && c[i] == 0; i++)
		;
	if (i == n)
		fail_at(F, l, "every coefficient of this %s is zero", kw_name(kw));
	o->u.poly.order = order;
	o->u.poly.coef = c;
	o->u.poly.sturm = accept_kw(F, KW_sturm);
}

/* the modifiers of a blob component: transforms (its own frame), and
 * textures, which POV-Ray blends by field weight and strahl does not */
static void blob_comp_mods(struct front *F, struct scene_blob_comp *c, const struct unsup **u)
{
	for (;;) {
		struct tv t = next(F);
		struct xform x;
		if (tpunct(t, '}'))
			return;
		if (parse_transform_item(F, t, &x)) {
			if (!c->xf) {
				c->xf = sa(F, sizeof *c->xf);
				xform_identity(c->xf);
			}
			xform_compose(c->xf, c->xf, &x);
			continue;
		}
		switch (tkw(t)) {
		case KW_texture: case KW_pigment: case KW_finish: case KW_normal:
			mark_unsup(F, u, "a texture on a blob component", tloc(t.t));
			skip_braces(F);
			continue;
		default:
			fail_expected(F, t, "a transformation, a texture or '}' in a blob component");
		}
	}
}

static void parse_blob(struct front *F, struct scene_object *o, const struct unsup **u)
{
	struct scene_blob *b = sa(F, sizeof *b);
	size_t cap = 8;
	b->threshold = 1.0;
	b->c = sa(F, cap * sizeof *b->c);
	for (;;) {
		struct tv t = next(F);
		struct scene_blob_comp *c;
		int kw = tkw(t);
		if (kw == KW_threshold) {
			b->threshold = parse_float(F);
			continue;
		}
		if (kw == KW_sturm || kw == KW_hierarchy) {
			(void)opt_bool(F);
			continue;
		}
		if (kw != KW_sphere && kw != KW_cylinder && kw != KW_component) {
			unget(F, t);
			break;
		}
		if (b->n == cap) {
			struct scene_blob_comp *nc = sa(F, cap * 2 * sizeof *nc);
			memcpy(nc, b->c, cap * sizeof *nc);
			b->c = nc;
			cap *= 2;
		}
		c = &b->c[b->n++];
		memset(c, 0, sizeof *c);
		if (kw == KW_component) {
			/* component strength, radius, centre */
			c->strength = parse_float(F);
			optional_comma(F);
			c->radius = parse_float(F);
			optional_comma(F);
			c->a = parse_vector(F);
		} else {
			struct src_loc rl;
			expect(F, '{', kw == KW_sphere ? "after 'sphere' in a blob" : "after 'cylinder' in a blob");
			c->cylinder = kw == KW_cylinder;
			c->a = parse_vector(F);
			optional_comma(F);
			if (c->cylinder) {
				c->b = parse_vector(F);
				optional_comma(F);
			}
			rl = tloc(peek(F).t);
			c->radius = parse_float(F);
			positive(F, c->radius, rl, "blob component radius");
			optional_comma(F);
			(void)accept_kw(F, KW_strength);
			c->strength = parse_float(F);
			blob_comp_mods(F, c, u);
		}
	}
	if (!b->n)
		fail_at(F, o->loc, "a blob needs at least one component");
	o->u.blob = b;
}

/* text { ttf FILE [,] STRING [,] THICKNESS [,] OFFSET }: the font is found
 * like an include file and read here (render/text.h); POV-Ray's tiny
 * rotation <0.001, 0.001, 0.001> (against cracks along the axes) becomes
 * the object's first transform. */
static void parse_text(struct front *F, struct scene_object *o, const struct unsup **u)
{
	struct tv t = next(F);
	struct src_loc fl = tloc(t.t);
	struct lstr *font = NULL, *str;
	double thick;
	vec3 off;
	if (tkw(t) == KW_internal) {
		parse_float(F);
		mark_unsup(F, u, "internal", fl); /* built-in fonts */
	} else if (tkw(t) == KW_ttf) {
		fl = tloc(peek(F).t);
		font = parse_string(F);
	} else {
		fail_expected(F, t, "'ttf' or 'internal' in 'text'");
	}
	optional_comma(F);
	str = parse_string(F);
	optional_comma(F);
	thick = parse_float(F);
	optional_comma(F);
	off = parse_vector(F);
	if (font) {
		/* as POV-Ray's file search: the name with ".ttf" added first,
		 * then as written */
		char *path = NULL;
		const char *err = NULL;
		char *p2;
		{
			char *wx = xmalloc(font->len + 5);
			memcpy(wx, font->s, font->len);
			memcpy(wx + font->len, ".ttf", 5);
			path = find_include(F, wx, rd_top(F)->file);
			free(wx);
		}
		if (!path)
			path = find_include(F, font->s, rd_top(F)->file);
		if (!path)
			fail_at(F, fl, "cannot find font file '%s'", font->s);
		p2 = sa(F, strlen(path) + 1);
		memcpy(p2, path, strlen(path) + 1);
		free(path);
		add_dep(F, p2);
		o->u.text = text_build(F->scene, font->s, p2, str->s, str->len, thick, off, &err);
		if (!o->u.text)
			fail_at(F, fl, "font file '%s': %s", font->s, err ? err : "cannot be read");
	}
	{
		struct xform x;
		xform_rotate(&x, v3(0.001, 0.001, 0.001));
		o->trans = xf_then(F, o->trans, &x);
	}
}

static bool is_unsup_shape(int kw)
{
	switch (kw) {
	case KW_isosurface: case KW_lathe: case KW_sor: case KW_prism:
	case KW_height_field: case KW_julia_fractal: case KW_parametric:
	case KW_sphere_sweep: case KW_bicubic_patch:
	case KW_ovus: case KW_polynomial: case KW_fog:
	case KW_sky_sphere: case KW_rainbow: case KW_media:
		return true;
	default:
		return false;
	}
}


/* polygon { N, p1, p2 ... } after its '{' */
static void parse_polygon(struct front *F, struct scene_object *o, struct src_loc l)
{
	struct src_loc cl = tloc(peek(F).t);
	double n = parse_float(F);
	size_t i, cnt;
	if (n < 3)
		fail_at(F, cl, "a polygon needs at least three points");
	if (n > 1e8)
		fail_at(F, cl, "too many polygon points");
	cnt = (size_t)n;
	o->u.polygon.npoints = cnt;
	o->u.polygon.points = sa(F, cnt * sizeof(vec3));
	for (i = 0; i < cnt; i++) {
		optional_comma(F);
		o->u.polygon.points[i] = parse_vector(F);
	}
	{
		vec3 a = o->u.polygon.points[0], b = o->u.polygon.points[cnt - 1];
		if (a.x != b.x || a.y != b.y || a.z != b.z)
			warn_at(F, l, "polygon not closed (the first point does not recur); POV-Ray closes it");
	}
}

/* ---- light_source ---------------------------------------------------------- */

/* ---- camera ------------------------------------------------------------------ */

static struct camera *parse_camera_body(struct front *F, struct src_loc l);

/* ---- noise patterns, sky_sphere, fog ------------------------------------------ */

static bool is_noise_pattern(int kw)
{
	switch (kw) {
	case KW_agate: case KW_bozo: case KW_granite: case KW_leopard: case KW_marble: case KW_onion:
	case KW_spotted: case KW_wood: case KW_wrinkles: case KW_radial: case KW_planar:
	case KW_spherical: case KW_cylindrical: case KW_boxed: case KW_spiral1: case KW_spiral2:
	case KW_crackle:
		return true;
	default:
		return false;
	}
}

/* The pigment's classic turbulence warp, created with POV-Ray's defaults
 * the first time a turbulence item (or agate) asks for it. */
static void pig_turb(struct pigment *p)
{
	if (p->has_turb)
		return;
	p->has_turb = true;
	p->turbulence = v3(0, 0, 0);
	p->octaves = 6;
	p->omega = 0.5;
	p->lambda = 2.0;
}

static void set_noise_pattern(struct pigment *p, int kw)
{
	p->frequency = 1;
	p->map = NULL;
	switch (kw) {
	case KW_agate:
		p->kind = PAT_AGATE;
		p->agate_turb = 1;
		pig_turb(p);
		break;
	case KW_bozo: p->kind = PAT_BOZO; break;
	case KW_granite: p->kind = PAT_GRANITE; break;
	case KW_leopard: p->kind = PAT_LEOPARD; break;
	case KW_marble: p->kind = PAT_MARBLE; p->wave = WAVE_TRIANGLE; break;
	case KW_onion: p->kind = PAT_ONION; break;
	case KW_spotted: p->kind = PAT_SPOTTED; break;
	case KW_wrinkles: p->kind = PAT_WRINKLES; break;
	case KW_radial: p->kind = PAT_RADIAL; break;
	case KW_planar: p->kind = PAT_PLANAR; break;
	case KW_spherical: p->kind = PAT_SPHERICAL; break;
	case KW_cylindrical: p->kind = PAT_CYLINDRICAL; break;
	case KW_boxed: p->kind = PAT_BOXED; break;
	case KW_spiral1: p->kind = PAT_SPIRAL1; p->wave = WAVE_TRIANGLE; break;
	case KW_spiral2: p->kind = PAT_SPIRAL2; p->wave = WAVE_TRIANGLE; break;
	case KW_crackle:
		p->kind = PAT_CRACKLE;
		p->crackle_form = v3(-1, 1, 0);
		p->crackle_metric = 2;
		p->crackle_offset = 0;
		p->crackle_solid = false;
		break;
	default: p->kind = PAT_WOOD; p->wave = WAVE_TRIANGLE; break;
	}
}

/* Skip through the `close` that ends the current block or map entry. */
static void skip_to(struct front *F, int close)
{
	int depth = 0;
	for (;;) {
		struct tv t = next(F);
		if (t.t->kind == TK_EOF)
			fail_expected(F, t, close == ']' ? "']'" : "'}'");
		if (tpunct(t, '{') || tpunct(t, '['))
			depth++;
		else if (depth == 0 && tpunct(t, close))
			return;
		else if (tpunct(t, '}') || tpunct(t, ']'))
			depth--;
	}
}

static bool map_has_pigments(const struct blend_map *m)
{
	size_t i;
	for (i = 0; m && i < m->n; i++)
		if (m->e[i].pigment)
			return true;
	return false;
}

/* pigment_map { [v PIGMENT_BODY] ... } after the '{' */
static struct blend_map *parse_pigment_map_body(struct front *F, const struct unsup **u, struct src_loc l)
{
	struct blend_entry e[256];
	struct pigment base;
	size_t n = 0;
	struct blend_map *m;
	memset(&base, 0, sizeof base);
	base.kind = PAT_SOLID;
	base.frequency = 1;
	for (;;) {
		struct tv t = next(F);
		struct src_loc el;
		if (tpunct(t, '}'))
			break;
		if (!tpunct(t, '['))
			fail_expected(F, t, "'[' or '}' in 'pigment_map'");
		if (n == 256)
			fail_at(F, l, "more than 256 entries in pigment_map");
		el = tloc(t.t);
		e[n].value = parse_float(F);
		optional_comma(F);
		memset(&e[n].colour, 0, sizeof e[n].colour);
		e[n].pigment = parse_pigment_upto(F, &base, u, el, ']');
		n++;
	}
	if (n == 0)
		fail_at(F, l, "a pigment_map needs at least one entry");
	m = sa(F, sizeof *m);
	m->n = n;
	m->e = sa(F, n * sizeof *m->e);
	memcpy(m->e, e, n * sizeof *e);
	return m;
}

/* sky_sphere { [SKY_SPHERE_ID] pigment {..}.. emission C transforms }
 * after the '{' */
static void scene_add_fog(struct front *F, const struct fog *f)
{
	struct scene *sc = F->scene;
	struct fog *nf = sa(F, (sc->nfogs + 1) * sizeof *nf);
	if (sc->nfogs)
		memcpy(nf, sc->fogs, sc->nfogs * sizeof *nf);
	nf[sc->nfogs] = *f;
	sc->fogs = nf;
	sc->nfogs++;
}

/* ---- global_settings, background, #default ---------------------------------- */

/* ---- right-hand sides ---------------------------------------------------------- */

static struct array *parse_array(struct front *F, struct src_loc l);

static bool is_unsup_rvalue(int kw)
{
	switch (kw) {
	case KW_material: case KW_function: case KW_spline:
	case KW_rainbow: case KW_media: case KW_density:
	case KW_pigment_map: case KW_normal_map: case KW_slope_map: case KW_texture_map:
	case KW_density_map: case KW_material_map: case KW_interior_texture:
		return true;
	default:
		return false;
	}
}

/* [i][j]... after an array name: the element's slot */
static struct value **array_slot(struct front *F, struct array *a, struct src_loc l)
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
		if (i + 1 < a->dims[d])
			expect(F, ',', "between array elements");
		else
			optional_comma(F);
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

static struct value *parse_rvalue(struct front *F, struct src_loc at)
{
	struct tv t = next(F);
	if (!is_num_start(t) || is_colour_kw(tkw(t)))
		F->rv_scratch_ok = false;
	struct src_loc l = tloc(t.t);
	int kw = tkw(t);
	struct value *v;
	(void)at;
	if (is_colour_kw(kw)) {
		struct colour c;
		unget(F, t);
		c = parse_colour(F, false);
		v = val_new(F, V_NUM, l);
		v->n = 5;
		v->v[0] = c.r; v->v[1] = c.g; v->v[2] = c.b; v->v[3] = c.f; v->v[4] = c.t;
		return v;
	}
	if (is_num_start(t)) {
		int terms = 1;
		struct num r;
		bool scratch = F->rv_scratch_ok;
		F->rv_scratch_ok = false;
		unget(F, t);
		r = parse_sum(F, &terms);
		if (scratch) {
			v = &F->rv_scratch;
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
	if (is_string_start(t)) {
		unget(F, t);
		v = val_new(F, V_STR, l);
		v->s = parse_string(F);
		return v;
	}
	if (t.t->kind == TK_WORD && kw < 0) {
		if (!t.val) {
			diag_msg(&F->diag, DIAG_ERROR, l, "undeclared identifier '%s'", t.t->u.name->s);
			suggest(F, t);
			context_notes(F);
			check_error_limit(F);
			longjmp(*F->recover, 2);
		}
		if (t.val->k == V_OBJ) {
			v = val_new(F, V_OBJ, l);
			v->p = objv_copy(F, t.val->p);
			v->unsup = t.val->unsup;
			return v;
		}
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
	switch (kw) {
	case KW_texture: {
		const struct unsup *u = NULL;
		struct texture *tx;
		expect(F, '{', "after 'texture'");
		tx = parse_texture_body(F, &u, l);
		for (;;) {
			struct tv n2 = peek_nodir(F);
			struct texture *t2;
			if (tkw(n2) != KW_texture)
				break;
			next(F);
			expect(F, '{', "after 'texture'");
			t2 = parse_texture_body(F, &u, tloc(n2.t));
			tx = tex_stack(F, t2, tx);
		}
		v = val_new(F, V_TEX, l);
		v->p = tx;
		v->unsup = u;
		return v;
	}
	case KW_pigment: {
		const struct unsup *u = NULL;
		expect(F, '{', "after 'pigment'");
		v = val_new(F, V_PIG, l);
		v->p = parse_pigment_body(F, F->def_pig, &u, l);
		v->unsup = u;
		return v;
	}
	case KW_finish: {
		const struct unsup *u = NULL;
		expect(F, '{', "after 'finish'");
		v = val_new(F, V_FIN, l);
		v->p = parse_finish_body(F, F->def_fin, &u);
		v->unsup = u;
		return v;
	}
	case KW_normal: {
		const struct unsup *u = NULL;
		expect(F, '{', "after 'normal'");
		v = val_new(F, V_NRM, l);
		v->p = parse_normal_body(F, NULL, &u, l);
		v->unsup = u;
		return v;
	}
	case KW_interior: {
		const struct unsup *u = NULL;
		expect(F, '{', "after 'interior'");
		v = val_new(F, V_INT, l);
		v->p = parse_interior_body(F, NULL, &u);
		v->unsup = u;
		return v;
	}
	case KW_camera:
		expect(F, '{', "after 'camera'");
		v = val_new(F, V_CAM, l);
		v->p = parse_camera_body(F, l);
		return v;
	case KW_sky_sphere: {
		const struct unsup *u = NULL;
		expect(F, '{', "after 'sky_sphere'");
		v = val_new(F, V_SKY, l);
		v->p = parse_sky_sphere_body(F, l, &u);
		v->unsup = u;
		return v;
	}
	case KW_fog:
		expect(F, '{', "after 'fog'");
		v = val_new(F, V_FOG, l);
		v->p = parse_fog_body(F, l);
		return v;
	case KW_color_map: case KW_colour_map:
		expect(F, '{', "after 'color_map'");
		v = val_new(F, V_CMAP, l);
		v->p = parse_colour_map_body(F, l);
		return v;
	case KW_transform: {
		struct xform *x = fa(F, sizeof *x);
		(void)parse_transform_item(F, t, x);
		v = val_new(F, V_XF, l);
		v->p = x;
		return v;
	}
	case KW_array:
		v = val_new(F, V_ARRAY, l);
		v->p = parse_array(F, l);
		return v;
	case KW_material: {
		const struct unsup *u = NULL;
		struct material *m = fa(F, sizeof *m);
		expect(F, '{', "after 'material'");
		parse_material_body(F, m, NULL, &u);
		v = val_new(F, V_MAT, l);
		v->p = m;
		v->unsup = u;
		return v;
	}
	default:
		break;
	}
	if (is_unsup_rvalue(kw)) {
		struct unsup *u = fa(F, sizeof *u);
		struct tv n2;
		u->what = t.t->u.name->s;
		u->loc = l;
		n2 = next(F);
		if (tpunct(n2, '(')) {
			int d = 1;
			while (d) {
				struct tv x = next(F);
				if (x.t->kind == TK_EOF)
					fail_expected(F, x, "')'");
				if (tpunct(x, '(')) d++;
				else if (tpunct(x, ')')) d--;
			}
			n2 = next(F);
		}
		while (tpunct(n2, '[')) {
			int d = 1;
			while (d) {
				struct tv x = next(F);
				if (x.t->kind == TK_EOF)
					fail_expected(F, x, "']'");
				if (tpunct(x, '[')) d++;
				else if (tpunct(x, ']')) d--;
			}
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
	{
		struct objv *o = parse_object(F, t);
		if (o) {
			v = val_new(F, V_OBJ, l);
			v->p = o;
			v->unsup = o->unsup;
			return v;
		}
	}
	fail_expected(F, t, "a value to declare");
}

/* ---- the scene ------------------------------------------------------------- */

static void add_light(struct front *F, struct light *l)
{
	struct scene *s = F->scene;
	struct light **n = sa(F, (s->nlights + 1) * sizeof *n);
	if (s->nlights)
		memcpy(n, s->lights, s->nlights * sizeof *n);
	n[s->nlights++] = l;
	s->lights = n;
}

struct objlist {
	struct scene_object **v;
	size_t n, cap;
};

/* POV-Ray's Post_Process: CSG children without a texture share their
 * parent's, leaves left without one get the current #default. */
static void post_process(struct front *F, struct scene_object *o, struct texture *tex,
			 struct interior *in, unsigned flags, struct texture **deflt)
{
	const unsigned inherit = OBJ_NO_IMAGE | OBJ_NO_REFLECTION | OBJ_NO_SHADOW;
	if (!o->texture)
		o->texture = tex;
	if (!o->interior)
		o->interior = in;
	o->flags |= flags;
	if (is_csg(o->kind)) {
		size_t i;
		for (i = 0; i < o->u.csg.n; i++)
			post_process(F, o->u.csg.children[i], o->texture, o->interior, o->flags & inherit, deflt);
	} else if (!o->texture) {
		if (!*deflt) {
			/* one copy per #default state, shared by the objects placed with it */
			if (!F->def_cache || F->def_cache->layers[0].pigment != F->def_pig ||
			    F->def_cache->layers[0].finish != F->def_fin ||
			    F->def_cache->layers[0].normal != (F->def_nrm_typed ? F->def_nrm : NULL))
				F->def_cache = tex_default(F, o->loc);
			*deflt = F->def_cache;
		}
		o->texture = *deflt;
	}
}

static bool loc_in(struct src_loc x, struct src_loc a, struct src_loc b)
{
	if (x.file != a.file || x.file != b.file)
		return false;
	if (x.line < a.line || (x.line == a.line && x.col < a.col))
		return false;
	if (x.line > b.line || (x.line == b.line && x.col > b.col))
		return false;
	return true;
}

static void place_object(struct front *F, struct scene_object *o, struct texture **deflt, struct objlist *out)
{
	post_process(F, o, NULL, NULL, 0, deflt);
	if (out->n == out->cap) {
		out->cap = out->cap ? out->cap * 2 : 64;
		out->v = xrealloc(out->v, out->cap * sizeof *out->v);
	}
	out->v[out->n++] = o;
}

static void place(struct front *F, struct objv *v, struct src_loc start, struct objlist *out)
{
	size_t i;
	struct texture *deflt = NULL;
	if (v->unsup) {
		struct tv last = peek(F);
		struct src_loc end = tloc(last.t);
		if (loc_in(v->unsup->loc, start, end)) {
			struct src_loc none = { 0, 0, 0 };
			error_unsup(F, v->unsup, none);
		} else {
			error_unsup(F, v->unsup, start);
		}
		return;
	}
	if (v->l)
		add_light(F, v->l);
	for (i = 0; i < v->nlights; i++)
		add_light(F, v->lights[i]);
	/* looks_like objects are placed as ordinary no_shadow objects too */
	if (v->l && v->l->looks_like)
		place_object(F, v->l->looks_like, &deflt, out);
	for (i = 0; i < v->nlights; i++)
		if (v->lights[i]->looks_like)
			place_object(F, v->lights[i]->looks_like, &deflt, out);
	if (v->o)
		place_object(F, v->o, &deflt, out);
}

/* ---- the statement grammar (grammar/scene.y) and its actions -------------- */

/* the token kinds scn_lex gives keywords (0: a plain KWORD) */
static int scn_keyword(int kw)
{
	switch (kw) {
	case KW_sphere: return SC_SPHERE;
	case KW_box: return SC_BOX;
	case KW_plane: return SC_PLANE;
	case KW_cylinder: return SC_CYLINDER;
	case KW_cone: return SC_CONE;
	case KW_disc: return SC_DISC;
	case KW_torus: return SC_TORUS;
	case KW_triangle: return SC_TRIANGLE;
	case KW_smooth_triangle: return SC_SMOOTH_TRIANGLE;
	case KW_superellipsoid: return SC_SUPERELLIPSOID;
	case KW_mesh: case KW_mesh2: case KW_polygon: case KW_quadric: case KW_cubic: case KW_quartic:
	case KW_poly: case KW_blob: case KW_text:
		return SC_HSHAPE;
	case KW_union: case KW_composite: case KW_merge: case KW_intersection: case KW_difference:
		return SC_CSG;
	case KW_object: return SC_OBJECT;
	case KW_light_source: return SC_LIGHT_SOURCE;
	case KW_translate: return SC_TRANSLATE;
	case KW_rotate: return SC_ROTATE;
	case KW_scale: return SC_SCALE;
	case KW_matrix: return SC_MATRIX;
	case KW_transform: return SC_TRANSFORM;
	case KW_inverse: return SC_INVERSE;
	case KW_texture: case KW_pigment: case KW_finish: case KW_normal: case KW_interior:
	case KW_interior_texture: case KW_material:
		return SC_BODY;
	case KW_no_shadow: case KW_uv_mapping: case KW_cutaway_textures:
		return SC_FLAG;
	case KW_hollow: case KW_no_image: case KW_no_reflection: case KW_double_illuminate:
	case KW_no_radiosity: case KW_sturm: case KW_hierarchy:
		return SC_FLAG_BOOL;
	case KW_split_union: return SC_SPLIT_UNION;
	case KW_bounded_by: return SC_BOUNDED_BY;
	case KW_clipped_by: return SC_CLIPPED_BY;
	case KW_open: return SC_OPEN;
	case KW_photons: case KW_radiosity: return SC_PHOTONS_RAD;
	case KW_camera: return SC_CAMERA;
	case KW_background: return SC_BACKGROUND;
	case KW_global_settings: return SC_GLOBAL_SETTINGS;
	case KW_default: return SC_DEFAULT;
	case KW_declare: case KW_local: case KW_include: case KW_version: return SC_NEEDS_HASH;
	case KW_max_trace_level: return SC_MAX_TRACE_LEVEL;
	case KW_sky_sphere: return SC_SKY_SPHERE;
	case KW_fog: return SC_FOG;
	case KW_rainbow: case KW_media: return SC_UNSUP_ITEM;
	case KW_perspective: case KW_orthographic: case KW_fisheye: case KW_ultra_wide_angle: case KW_omnimax:
	case KW_panoramic: case KW_spherical: case KW_mesh_camera:
		return SC_CAM_TYPE;
	case KW_location: case KW_look_at: case KW_right: case KW_up: case KW_direction: case KW_sky:
	case KW_focal_point:
		return SC_CAM_VEC;
	case KW_confidence: case KW_variance: return SC_CAM_FLT;
	case KW_angle: return SC_ANGLE;
	case KW_blur_samples: return SC_BLUR_SAMPLES;
	case KW_aperture: return SC_APERTURE;
	case KW_spotlight: return SC_SPOTLIGHT;
	case KW_parallel: case KW_shadowless: case KW_jitter: case KW_circular: case KW_orient: return SC_LT_FLAG;
	case KW_point_at: return SC_POINT_AT;
	case KW_radius: case KW_falloff: case KW_tightness: return SC_LT_SPOT;
	case KW_fade_distance: case KW_fade_power: case KW_adaptive: case KW_brilliance: case KW_phong_size:
	case KW_crand: case KW_roughness: case KW_reflection_exponent: case KW_ior: case KW_refraction:
	case KW_caustics: case KW_dispersion: case KW_dispersion_samples:
		return SC_FLT_KW;
	case KW_ambient: case KW_emission: case KW_fade_color: case KW_fade_colour: return SC_COLOUR_KW;
	case KW_diffuse: return SC_DIFFUSE;
	case KW_albedo: return SC_ALBEDO;
	case KW_phong: case KW_specular: return SC_ALBEDO_FLT;
	case KW_metallic: return SC_METALLIC;
	case KW_conserve_energy: return SC_CONSERVE_ENERGY;
	case KW_reflection: return SC_REFLECTION;
	case KW_irid: return SC_IRID;
	case KW_thickness: return SC_THICKNESS;
	case KW_turbulence: return SC_TURBULENCE;
	case KW_fresnel: return SC_FRESNEL;
	case KW_exponent: return SC_EXPONENT;
	case KW_no_bump_scale: return SC_NO_BUMP_SCALE;
	case KW_distance: return SC_DISTANCE;
	case KW_fog_type: case KW_fog_alt: case KW_fog_offset: case KW_turb_depth: case KW_octaves: case KW_omega:
	case KW_lambda:
		return SC_FLT_KW;
	case KW_checker: case KW_gradient: case KW_material_map: return SC_PATTERN_KW;
	case KW_area_light: return SC_AREA_LIGHT;
	case KW_area_illumination: case KW_media_interaction: case KW_media_attenuation: return SC_LT_BOOL;
	case KW_looks_like: return SC_LOOKS_LIKE;
	case KW_projected_through: return SC_PROJECTED_THROUGH;
	case KW_assumed_gamma: return SC_ASSUMED_GAMMA;
	case KW_adc_bailout: case KW_noise_generator: case KW_number_of_waves: case KW_max_intersections:
		return SC_FLT_KW;
	case KW_ambient_light: case KW_irid_wavelength: return SC_COLOUR_KW;
	case KW_charset: return SC_CHARSET;
	case KW_hf_gray_16: return SC_HF_GRAY_16;
	case KW_subsurface: case KW_mm_per_unit: return SC_UNSUP_KW;
	default:
		break;
	}
	if (is_unsup_shape(kw))
		return SC_UNSUP_SHAPE;
	if (is_unsup_pattern(kw))
		return SC_PATTERN_KW;
	if (is_colour_kw(kw))
		return SC_CKW;
	return 0;
}

static int scn_class(struct tv t)
{
	int k;
	switch (t.t->kind) {
	case TK_EOF: return SC_EOI;
	case TK_NUM: return SC_VAL;
	case TK_STR: return SC_STR;
	case TK_PUNCT:
		switch (t.t->ch) {
		case '{': case '}': case ',':
			return t.t->ch;
		case '<': case '(': case '+': case '-': case '!':
			return SC_VAL;
		default:
			return SC_OTHER;
		}
	case TK_WORD:
		break;
	default:
		return SC_OTHER;
	}
	if (t.t->u.name->kw < 0) {
		if (!t.val)
			return SC_UNDECL;
		switch (t.val->k) {
		case V_NUM: return SC_VAL;
		case V_STR: return SC_STR;
		case V_OBJ: return SC_ID_OBJ;
		case V_XF: return SC_ID_XF;
		case V_UNSUP: return SC_ID_UNSUP;
		case V_CAM: return SC_ID_CAM;
		case V_FIN: return SC_ID_FIN;
		case V_TEX: return SC_ID_TEX;
		case V_PIG: return SC_ID_PIG;
		case V_NRM: return SC_ID_NRM;
		case V_MAT: return SC_ID_MAT;
		case V_SKY: return SC_ID_SKY;
		case V_FOG: return SC_ID_FOG;
		case V_INT: return SC_ID_INT;
		default: return SC_ID_OTHER;
		}
	}
	if ((k = scn_keyword(tkw(t))) != 0)
		return k;
	if (is_num_start(t))
		return SC_VAL;
	if (is_string_start(t))
		return SC_STR;
	return SC_KWORD;
}

int scn_lex(SCN_STYPE *lval, SCN_LTYPE *lloc, struct front *F)
{
	struct tv t;
	if (F->it_start) {
		int s = F->it_start;
		F->it_start = 0;
		memset(lval, 0, sizeof *lval);
		memset(lloc, 0, sizeof *lloc);
		return s;
	}
	t = next(F);
	F->it_prev = F->it_last;
	F->it_last = t;
	lval->t = t;
	*lloc = tloc(t.t);
	return scn_class(t);
}

/* Whether t begins what START_OBJ reads (the grammar's "member"). */
static bool is_object_start(struct tv t)
{
	switch (scn_class(t)) {
	case SC_ID_OBJ: case SC_ID_UNSUP: case SC_UNSUP_SHAPE: case SC_OBJECT: case SC_LIGHT_SOURCE:
	case SC_SPHERE: case SC_BOX: case SC_PLANE: case SC_CYLINDER: case SC_CONE: case SC_DISC:
	case SC_TORUS: case SC_TRIANGLE: case SC_SMOOTH_TRIANGLE: case SC_SUPERELLIPSOID: case SC_HSHAPE:
	case SC_CSG: case SC_FOG: case SC_SKY_SPHERE: case SC_UNSUP_ITEM:
		return true;
	default:
		return false;
	}
}

/* One run of the statement grammar from start token start. */
static void scene_parse(struct front *F, int start)
{
	int saved = F->it_start;
	F->it_start = start;
	if (scn_parse(F) != 0)
		fail_at(F, tloc(F->it_last.t), "the scene parser ran out of stack (nesting too deep)");
	F->it_start = saved;
}

/* the objects being read, innermost last */
static struct item_cur *cur(struct front *F)
{
	return &F->it_cur[F->it_ncur - 1];
}

void item_push(struct front *F, struct objv *v, const char *what)
{
	struct item_cur *c;
	if (F->it_ncur == F->it_capcur) {
		int n = F->it_capcur ? 2 * F->it_capcur : 16;
		struct item_cur *a = fa(F, (size_t)n * sizeof *a);
		if (F->it_ncur)
			memcpy(a, F->it_cur, (size_t)F->it_ncur * sizeof *a);
		F->it_cur = a;
		F->it_capcur = n;
	}
	c = &F->it_cur[F->it_ncur++];
	c->v = v;
	c->o = v->o;
	c->what = what;
}

struct objv *item_pop(struct front *F)
{
	return F->it_cur[--F->it_ncur].v;
}

/* An object starting at token first, or NULL (first is pushed back). */
static struct objv *parse_object(struct front *F, struct tv first)
{
	if (!is_object_start(first))
		return NULL;
	unget(F, first);
	scene_parse(F, SC_START_OBJ);
	return F->it_obj;
}

/* a transformation item starting at t (a keyword already read) */
static bool parse_transform_item(struct front *F, struct tv t, struct xform *out)
{
	switch (tkw(t)) {
	case KW_translate: case KW_rotate: case KW_scale: case KW_matrix: case KW_transform:
		break;
	default:
		return false;
	}
	unget(F, t);
	scene_parse(F, SC_START_XF);
	*out = F->it_xf;
	return true;
}

/* ---- syntax errors ---- */

static const char *tok_text(struct tv t)
{
	return t.t->kind == TK_WORD ? t.t->u.name->s : "";
}

void item_syntax_error(struct front *F, unsigned want)
{
	struct tv t = F->it_last, p = F->it_prev;
	char w[160];
	const char *what = F->it_ncur ? cur(F)->what : NULL;
	if (tkw(t) == KW_open && (want & IW_MODIFIER))
		fail_at(F, tloc(t.t), "'open' must follow the last radius of a cylinder or cone");
	if (want & IW_ITEM) {
		snprintf(w, sizeof w, "an object, a directive or a scene item%s",
			 tpunct(t, '}') ? " (unbalanced '}')" : "");
	} else if (want & IW_DEFAULT) {
		snprintf(w, sizeof w, "'texture', 'pigment' or 'finish' in '#default'");
	} else if (want & IW_FOG) {
		snprintf(w, sizeof w, "a fog item or '}'");
	} else if (want & IW_CAMERA) {
		snprintf(w, sizeof w, "a camera item or '}'");
	} else if (want & IW_LIGHT) {
		snprintf(w, sizeof w, "a light_source item or '}'");
	} else if (want & IW_GLOBAL) {
		snprintf(w, sizeof w, "a global_settings item or '}'");
	} else if (want & IW_TEXTURE) {
		snprintf(w, sizeof w, "a texture item or '}'");
	} else if (want & IW_FINISH) {
		snprintf(w, sizeof w, "a finish item or '}'");
	} else if (want & IW_REFLECTION) {
		snprintf(w, sizeof w, "a reflection item or '}'");
	} else if (want & IW_IRID) {
		snprintf(w, sizeof w, "'thickness', 'turbulence' or '}' in 'irid'");
	} else if (want & IW_FLT_KW) {
		snprintf(w, sizeof w, "an interior item or '}'");
	} else if ((want & IW_MODIFIER) && (want & IW_COLOUR_KW)) {
		snprintf(w, sizeof w, "a sky_sphere item or '}'");
	} else if ((want & IW_MODIFIER) && !(want & IW_XF)) {
		snprintf(w, sizeof w, "'texture', 'interior' or '}' in 'material'");
	} else if (want & IW_MODIFIER) { /* INVERSE is one too */
		snprintf(w, sizeof w, "an object modifier or '}' to close '%s'", what ? what : "object");
	} else if (want & IW_XF_BLOCK) {
		snprintf(w, sizeof w, "a transformation or '}' in 'transform'");
	} else if (want & IW_XF) {
		snprintf(w, sizeof w, "a transformation or '}' (only transformations may follow a camera identifier)");
	} else if ((want & IW_XF_ID) && (want & IW_LBRACE)) {
		snprintf(w, sizeof w, "'{' or a transform identifier after 'transform'");
	} else if (want & IW_VALUE) {
		snprintf(w, sizeof w, "a numeric expression");
	} else if ((want & IW_OBJECT) && (want & IW_RBRACE)) {
		snprintf(w, sizeof w, "an object or '}'");
	} else if (want & IW_OBJECT) {
		snprintf(w, sizeof w, "an object");
	} else if (want == IW_LBRACE && p.t && p.t->kind == TK_WORD) {
		snprintf(w, sizeof w, "'{' after '%s'", tok_text(p));
	} else if (want & IW_LBRACE) {
		snprintf(w, sizeof w, "'{'");
	} else if (want & IW_RBRACE) {
		snprintf(w, sizeof w, "'}'");
	} else {
		snprintf(w, sizeof w, "something else");
	}
	fail_expected(F, t, w);
}

/* ---- scene items ---- */

/* a statement begins at the parser's lookahead token: the braces of a
 * failed statement are counted from here (parse_scene) */
void item_stmt_begin(struct front *F)
{
	struct tv t = F->it_last;
	stream_mark(F); /* tokens before this statement may go */
	F->bal = tpunct(t, '{') ? 1 : tpunct(t, '}') ? -1 : 0;
	F->it_stmt = tloc(t.t);
}

void item_place(struct front *F, struct objv *v)
{
	place(F, v, F->it_stmt, F->it_out);
	objv_free(F, v);
}

void item_background(struct front *F)
{
	F->scene->background = parse_colour(F, false);
	F->scene->has_background = true;
}

void item_default(struct front *F, struct tv kw)
{
	warn_at(F, tloc(kw.t), "'default' should be written '#default'");
	parse_default(F);
}

void item_needs_hash(struct front *F, struct tv kw)
{
	if (tkw(kw) == KW_version)
		fail_at(F, tloc(kw.t), "'version' needs a '#' in front (POV-Ray would silently stop reading here)");
	fail_at(F, tloc(kw.t), "'%s' needs a '#' in front", tok_text(kw));
}

void item_max_trace_level(struct front *F, struct tv kw, double v)
{
	warn_at(F, tloc(kw.t), "'max_trace_level' belongs in global_settings");
	F->scene->max_trace_level = (int)dclamp(v, 1, 256);
}

void item_sky_sphere(struct front *F, struct tv kw)
{
	const struct unsup *u = NULL;
	struct src_loc l = tloc(kw.t);
	struct sky_sphere *sk = parse_sky_sphere_body(F, l, &u);
	if (u) {
		error_unsup(F, u, l);
		return;
	}
	if (F->scene->sky_sphere)
		warn_at(F, l, "only one sky_sphere is used: the last one");
	F->scene->sky_sphere = sk;
}

void item_fog(struct front *F, struct tv kw)
{
	scene_add_fog(F, parse_fog_body(F, tloc(kw.t)));
}

void item_unsupported(struct front *F, struct tv kw)
{
	fail_at(F, tloc(kw.t), "'%s' is not supported by strahl", tok_text(kw));
}

/* ---- objects ---- */

struct objv *item_copy(struct front *F, struct tv id)
{
	return objv_copy(F, id.val->p);
}

struct objv *item_unsup_value(struct front *F, struct tv id)
{
	struct objv *v = objv_new(F);
	v->unsup = id.val->unsup;
	return v;
}

struct objv *item_unsup_shape(struct front *F, struct tv kw)
{
	struct objv *v = objv_new(F);
	mark_unsup(F, &v->unsup, kw.t->u.name->s, tloc(kw.t));
	skip_braces(F);
	return v;
}

static enum shape_kind shape_of(int kw)
{
	switch (kw) {
	case KW_sphere: return SHAPE_SPHERE;
	case KW_box: return SHAPE_BOX;
	case KW_plane: return SHAPE_PLANE;
	case KW_cylinder: return SHAPE_CYLINDER;
	case KW_cone: return SHAPE_CONE;
	case KW_disc: return SHAPE_DISC;
	case KW_torus: return SHAPE_TORUS;
	case KW_triangle: return SHAPE_TRIANGLE;
	case KW_smooth_triangle: return SHAPE_SMOOTH_TRIANGLE;
	case KW_mesh: case KW_mesh2: return SHAPE_MESH;
	case KW_polygon: return SHAPE_POLYGON;
	case KW_quadric: case KW_cubic: case KW_quartic: case KW_poly: return SHAPE_POLY;
	case KW_blob: return SHAPE_BLOB;
	case KW_text: return SHAPE_TEXT;
	case KW_superellipsoid: return SHAPE_SUPERELLIPSOID;
	case KW_merge: return SHAPE_MERGE;
	case KW_intersection: return SHAPE_INTERSECTION;
	case KW_difference: return SHAPE_DIFFERENCE;
	default: return SHAPE_UNION;
	}
}

void item_begin(struct front *F, struct tv kw)
{
	struct src_loc l = tloc(kw.t);
	struct objv *v;
	if (++F->depth > F->opts->limits.max_nesting)
		fail_at(F, l, "objects nested more than %d deep (raise it with --max-nesting)",
			F->opts->limits.max_nesting);
	v = objv_new(F);
	v->o = obj_new(F, shape_of(tkw(kw)), l);
	item_push(F, v, kw.t->u.name->s);
	cur(F)->kw = tkw(kw);
	cur(F)->loc = l;
}

struct objv *item_end(struct front *F)
{
	F->depth--;
	return item_pop(F);
}

/* "sphere { S ... }": the object is a copy of S */
void item_like(struct front *F, struct tv id)
{
	struct item_cur *c = cur(F);
	F->nobjects--; /* the object item_begin made is dropped */
	c->v = objv_copy(F, id.val->p);
	c->o = c->v->o;
}

void item_sphere(struct front *F, vec3 c, double r, struct src_loc rl)
{
	struct scene_object *o = cur(F)->o;
	positive(F, r, rl, "sphere radius");
	o->u.sphere.centre = c;
	o->u.sphere.radius = r;
}

void item_box(struct front *F, vec3 a, vec3 b)
{
	struct scene_object *o = cur(F)->o;
	o->u.box.lo = v3_min(a, b);
	o->u.box.hi = v3_max(a, b);
}

void item_plane(struct front *F, vec3 n, struct src_loc nl, double d)
{
	struct scene_object *o = cur(F)->o;
	o->u.plane.normal = unit_or_fail(F, n, nl, "plane normal");
	o->u.plane.d = d;
}

void item_cylinder(struct front *F, vec3 a, vec3 b, double r, struct src_loc rl, bool open)
{
	struct item_cur *c = cur(F);
	struct scene_object *o = c->o;
	o->u.cylinder.base = a;
	o->u.cylinder.cap = b;
	o->u.cylinder.radius = r;
	positive(F, r, rl, "cylinder radius");
	if (!(v3_len(v3_sub(b, a)) > 0))
		fail_at(F, c->loc, "cylinder base and cap are the same point");
	if (open)
		o->flags |= OBJ_OPEN;
}

void item_cone(struct front *F, vec3 a, double ra, struct src_loc rl, vec3 b, double rb, bool open)
{
	struct item_cur *c = cur(F);
	struct scene_object *o = c->o;
	o->u.cone.base = a;
	o->u.cone.base_radius = ra;
	o->u.cone.cap = b;
	o->u.cone.cap_radius = rb;
	if (ra < 0 || rb < 0 || (ra == 0 && rb == 0))
		fail_at(F, rl, "cone radii must not be negative, and not both zero");
	if (!(v3_len(v3_sub(b, a)) > 0))
		fail_at(F, c->loc, "cone base and cap are the same point");
	if (open)
		o->flags |= OBJ_OPEN;
}

void item_disc(struct front *F, vec3 c, vec3 n, struct src_loc nl, double r, struct src_loc rl)
{
	struct scene_object *o = cur(F)->o;
	o->u.disc.centre = c;
	o->u.disc.normal = unit_or_fail(F, n, nl, "disc normal");
	o->u.disc.radius = r;
	positive(F, r, rl, "disc radius");
}

void item_disc_hole(struct front *F, double h)
{
	cur(F)->o->u.disc.hole = h;
}

void item_torus(struct front *F, double major, double minor, struct src_loc rl)
{
	struct scene_object *o = cur(F)->o;
	o->u.torus.major = major;
	o->u.torus.minor = minor;
	positive(F, major, rl, "torus major radius");
	positive(F, minor, rl, "torus minor radius");
}

void item_triangle(struct front *F, vec3 a, vec3 b, vec3 c)
{
	struct item_cur *k = cur(F);
	struct scene_object *o = k->o;
	o->u.triangle.p[0] = a;
	o->u.triangle.p[1] = b;
	o->u.triangle.p[2] = c;
	if (degenerate_triangle(a, b, c))
		warn_at(F, k->loc, "degenerate triangle");
}

void item_smooth_triangle(struct front *F, vec3 a, struct src_loc la, vec3 na, vec3 b, struct src_loc lb, vec3 nb,
			  vec3 c, struct src_loc lc, vec3 nc)
{
	struct scene_object *o = cur(F)->o;
	o->u.triangle.n[0] = unit_or_fail(F, na, la, "smooth_triangle normal");
	o->u.triangle.n[1] = unit_or_fail(F, nb, lb, "smooth_triangle normal");
	o->u.triangle.n[2] = unit_or_fail(F, nc, lc, "smooth_triangle normal");
	item_triangle(F, a, b, c);
}

void item_superellipsoid(struct front *F, vec3 en, struct src_loc l)
{
	struct scene_object *o = cur(F)->o;
	if (!(en.x > 0 && en.y > 0))
		fail_at(F, l, "superellipsoid exponents must be positive, found <%g, %g>", en.x, en.y);
	o->u.superell.e = en.x;
	o->u.superell.n = en.y;
}

/* the heads the item functions read: meshes, polygon, polynomials, blob,
 * text (or an object identifier, as for the other shapes) */
void item_hshape(struct front *F)
{
	struct item_cur *c = cur(F);
	struct scene_object *o = c->o;
	struct tv t = peek(F);
	if (t.val && t.val->k == V_OBJ) {
		next(F);
		item_like(F, t);
		return;
	}
	switch (c->kw) {
	case KW_mesh: parse_mesh(F, o, c->loc); break;
	case KW_mesh2: parse_mesh2(F, o, c->loc); break;
	case KW_blob: parse_blob(F, o, &c->v->unsup); break;
	case KW_text: parse_text(F, o, &c->v->unsup); break;
	case KW_polygon: parse_polygon(F, o, c->loc); break;
	default: parse_poly(F, o, c->kw, c->loc, &c->v->unsup); break;
	}
}

struct olist *item_list(struct front *F)
{
	return fa(F, sizeof(struct olist));
}

void item_list_add(struct front *F, struct olist *l, struct objv *c)
{
	inherit_unsup(&l->unsup, c->unsup);
	if (c->o) {
		if (l->n == l->cap) {
			size_t cap = l->cap ? 2 * l->cap : 8;
			struct scene_object **a = fa(F, cap * sizeof *a);
			if (l->n)
				memcpy(a, l->v, l->n * sizeof *a);
			l->v = a;
			l->cap = cap;
		}
		l->v[l->n++] = c->o;
	}
	if (c->l || c->nlights) {
		size_t add = (c->l ? 1 : 0) + c->nlights, j;
		struct light **nl = fa(F, (l->nlights + add) * sizeof *nl);
		if (l->nlights)
			memcpy(nl, l->lights, l->nlights * sizeof *nl);
		if (c->l)
			nl[l->nlights++] = c->l;
		for (j = 0; j < c->nlights; j++)
			nl[l->nlights++] = c->lights[j];
		l->lights = nl;
	}
	objv_free(F, c);
}

/* the objects of l, as the scene keeps them; the lights go to v */
static struct scene_object **list_take(struct front *F, struct objv *v, const struct olist *l)
{
	struct scene_object **out = sa(F, (l->n + 1) * sizeof *out);
	if (l->n)
		memcpy(out, l->v, l->n * sizeof *out);
	inherit_unsup(&v->unsup, l->unsup);
	if (l->nlights) {
		struct light **nl = fa(F, (v->nlights + l->nlights) * sizeof *nl);
		if (v->nlights)
			memcpy(nl, v->lights, v->nlights * sizeof *nl);
		memcpy(nl + v->nlights, l->lights, l->nlights * sizeof *nl);
		v->nlights += l->nlights;
		v->lights = nl;
	}
	return out;
}

void item_csg(struct front *F, struct olist *kids)
{
	struct item_cur *c = cur(F);
	struct scene_object *o = c->o;
	if (kids->n < 2)
		warn_at(F, c->loc, "'%s' should have at least two objects", c->what);
	o->u.csg.children = list_take(F, c->v, kids);
	o->u.csg.n = kids->n;
}

/* ---- modifiers ---- */

static struct xform *xs_pop(struct front *F, int xi);

void item_xform(struct front *F, int xi)
{
	struct xform x = *xs_pop(F, xi);
	objv_xform(F, cur(F)->v, &x);
}

/* texture pigment finish normal interior interior_texture material, after
 * their '{' */
void item_body(struct front *F, struct tv kw)
{
	struct item_cur *c = cur(F);
	struct objv *v = c->v;
	struct scene_object *o = c->o;
	struct src_loc l = tloc(kw.t);
	switch (tkw(kw)) {
	case KW_texture: {
		struct texture *tx = parse_texture_body(F, &v->unsup, l);
		if (o)
			o->texture = o->texture ? tex_stack(F, tx, o->texture) : tx;
		break;
	}
	case KW_pigment:
		if (o) {
			struct pigment *pg = parse_pigment_body(F, o->texture ? o->texture->layers[0].pigment
								: F->def_pig, &v->unsup, l);
			if (!o->texture && F->last_plain && F->last_plain->layers[0].pigment == pg &&
			    F->last_plain->layers[0].finish == F->def_fin) {
				o->texture = F->last_plain; /* equal plain textures are shared */
			} else {
				struct texture *tx = obj_plain_texture(F, o, l);
				tx->layers[0].pigment = pg;
				if (tx->nlayers == 1)
					F->last_plain = tx;
			}
		} else {
			(void)parse_pigment_body(F, F->def_pig, &v->unsup, l);
		}
		break;
	case KW_finish:
		if (o) {
			struct texture *tx = obj_plain_texture(F, o, l);
			tx->layers[0].finish = parse_finish_body(F, tx->layers[0].finish, &v->unsup);
		} else {
			(void)parse_finish_body(F, F->def_fin, &v->unsup);
		}
		break;
	case KW_interior: {
		struct interior *in = parse_interior_body(F, o ? o->interior : NULL, &v->unsup);
		if (o)
			o->interior = in;
		break;
	}
	case KW_interior_texture: {
		struct texture *tx = parse_texture_body(F, &v->unsup, l);
		if (o)
			o->interior_texture = tx;
		break;
	}
	case KW_material: {
		struct material m;
		parse_material_body(F, &m, o ? o->interior : NULL, &v->unsup);
		if (o && m.tex)
			o->texture = o->texture ? tex_stack(F, m.tex, o->texture) : m.tex;
		if (o && m.in)
			o->interior = m.in;
		break;
	}
	default: /* KW_normal */
		if (o) {
			struct texture *tx = obj_plain_texture(F, o, l);
			tx->layers[0].normal = parse_normal_body(F, tx->layers[0].normal, &v->unsup, l);
		} else {
			(void)parse_normal_body(F, NULL, &v->unsup, l);
		}
		break;
	}
}

/* no_shadow no_image no_reflection belong to the whole, clipped_by
 * included (v->o is the clip wrapper then); the others to the object */
void item_flag(struct front *F, struct tv kw, bool on)
{
	struct item_cur *c = cur(F);
	switch (tkw(kw)) {
	case KW_no_shadow: set_flag(c->v->o, OBJ_NO_SHADOW, true); break;
	case KW_hollow: set_flag(c->o, OBJ_HOLLOW, on); break;
	case KW_no_image: set_flag(c->v->o, OBJ_NO_IMAGE, on); break;
	case KW_no_reflection: set_flag(c->v->o, OBJ_NO_REFLECTION, on); break;
	case KW_double_illuminate: set_flag(c->o, OBJ_DOUBLE_ILLUMINATE, on); break;
	default: break; /* no_radiosity sturm hierarchy uv_mapping cutaway_textures */
	}
}

void item_inverse(struct front *F)
{
	struct item_cur *c = cur(F);
	if (c->o)
		c->o->flags ^= OBJ_INVERSE;
}

bool item_bool(double v)
{
	return fabs(v) > EPS;
}

/* POV-Ray tests the object only for rays that meet these and may replace
 * its bounding box by theirs (which can cut what a shape shows); strahl
 * ignores them (man strahl-scene), but keeps them on the object for
 * export, which writes them back so that POV-Ray renders the export as
 * the original */
void item_bounded_by(struct front *F, struct olist *l)
{
	struct item_cur *c = cur(F);
	struct objv *v = c->v;
	size_t b;
	v->bound = list_take(F, v, l);
	v->nbound = l->n;
	if (c->o && v->nbound) {
		c->o->nbound = v->nbound;
		c->o->bound = sa(F, v->nbound * sizeof *c->o->bound);
		for (b = 0; b < v->nbound; b++)
			c->o->bound[b] = obj_copy(F, v->bound[b]);
	}
}

void item_clipped_by_bound(struct front *F, struct tv kw)
{
	struct objv *v = cur(F)->v;
	clip_object(F, v, v->bound, v->nbound, tloc(kw.t));
}

void item_clipped_by(struct front *F, struct tv kw, struct olist *l)
{
	struct objv *v = cur(F)->v;
	clip_object(F, v, list_take(F, v, l), l->n, tloc(kw.t));
}

void item_skip_block(struct front *F)
{
	skip_rest(F);
}

void item_stray_colour(struct front *F, struct tv t)
{
	char w[96];
	if (is_colour_start(t)) {
		unget(F, t);
		(void)parse_colour(F, false);
		warn_at(F, tloc(t.t), "a colour directly in an object is ignored (put it in a pigment)");
		return;
	}
	snprintf(w, sizeof w, "an object modifier or '}' to close '%s'", cur(F)->what);
	fail_expected(F, t, w);
}

/* ---- transformations ---- */

static void xf_done(struct front *F, const struct xform *x, struct src_loc l)
{
	F->xf_loc = l;
	/* e.g. scale 1e-310: finite, but its inverse is not */
	if (!xf_finite(x))
		fail_at(F, l, "the transformation or its inverse is not a finite number");
}

static int xs_push(struct front *F)
{
	if (F->it_nxs == F->it_capxs) {
		int n = F->it_capxs ? 2 * F->it_capxs : 16;
		struct item_xf *a = fa(F, (size_t)n * sizeof *a);
		if (F->it_nxs)
			memcpy(a, F->it_xs, (size_t)F->it_nxs * sizeof *a);
		F->it_xs = a;
		F->it_capxs = n;
	}
	F->it_xs[F->it_nxs].inverse = false;
	F->it_xs[F->it_nxs].kw = KW_transform;
	return F->it_nxs++;
}

/* the transformation xi, taken off the stack (valid until the next push) */
static struct xform *xs_pop(struct front *F, int xi)
{
	if (xi != F->it_nxs - 1)
		fail_at(F, F->xf_loc, "internal error: transformations taken out of order");
	F->it_nxs--;
	return &F->it_xs[xi].x;
}

static int xs_done(struct front *F, int xi, struct src_loc l)
{
	xf_done(F, &F->it_xs[xi].x, l);
	return xi;
}

int item_translate(struct front *F, vec3 v, struct src_loc l)
{
	int xi = xs_push(F);
	F->it_xs[xi].kw = KW_translate;
	xform_translate(&F->it_xs[xi].x, v);
	return xs_done(F, xi, l);
}

int item_rotate(struct front *F, vec3 v, struct src_loc l)
{
	int xi = xs_push(F);
	F->it_xs[xi].kw = KW_rotate;
	xform_rotate(&F->it_xs[xi].x, v);
	return xs_done(F, xi, l);
}

int item_scale(struct front *F, vec3 v, struct src_loc l)
{
	int xi = xs_push(F);
	F->it_xs[xi].kw = KW_scale;
	xform_scale(&F->it_xs[xi].x, v);
	return xs_done(F, xi, l);
}

int item_matrix(struct front *F, struct src_loc l)
{
	struct xform m;
	int xi;
	parse_matrix(F, &m, l);
	xi = xs_push(F);
	F->it_xs[xi].x = m;
	return xs_done(F, xi, l);
}

int item_xf_id(struct front *F, struct tv id, struct src_loc l)
{
	int xi = xs_push(F);
	F->it_xs[xi].x = *(const struct xform *)id.val->p;
	return xs_done(F, xi, l);
}

int item_xf_list(struct front *F)
{
	int xi = xs_push(F);
	xform_identity(&F->it_xs[xi].x);
	return xi;
}

void item_xf_add(struct front *F, int list, int xi)
{
	struct xform x = *xs_pop(F, xi);
	xform_compose(&F->it_xs[list].x, &F->it_xs[list].x, &x);
}

void item_xf_inverse(struct front *F, int list)
{
	F->it_xs[list].inverse = true;
}

int item_xf_block(struct front *F, int list, struct src_loc l)
{
	struct item_xf *b = &F->it_xs[list];
	if (b->inverse)
		xform_invert(&b->x);
	b->inverse = false;
	return xs_done(F, list, l);
}

void item_xf_result(struct front *F, int xi)
{
	F->it_xf = *xs_pop(F, xi);
}

static void give_back(struct front *F, struct tv t);

/* ---- sky_sphere, fog, #default ---- */

struct item_sky {
	struct sky_sphere *sk;
	struct pigment base;
	struct pigment *pigs[256];
	size_t n;
};

void item_sky_id(struct front *F, struct tv id)
{
	struct item_sky *s = F->it_sky;
	const struct sky_sphere *from = id.val->p;
	struct src_loc l = s->sk->loc;
	inherit_unsup(F->it_u, id.val->unsup);
	*s->sk = *from;
	s->sk->loc = l;
	s->n = from->npigments;
	memcpy(s->pigs, from->pigments, s->n * sizeof *s->pigs);
}

void item_sky_pigment(struct front *F, struct tv kw)
{
	struct item_sky *s = F->it_sky;
	struct src_loc pl = tloc(kw.t);
	if (tkw(kw) != KW_pigment)
		fail_expected(F, kw, "a sky_sphere item or '}'");
	if (s->n == 256)
		fail_at(F, pl, "more than 256 pigments in sky_sphere");
	s->pigs[s->n++] = parse_pigment_body(F, &s->base, F->it_u, pl);
}

void item_sky_emission(struct front *F, struct tv kw)
{
	if (tkw(kw) != KW_emission)
		fail_expected(F, kw, "a sky_sphere item or '}'");
	F->it_sky->sk->emission = F->it_col;
}

void item_sky_xform(struct front *F, int xi)
{
	struct xform x = *xs_pop(F, xi);
	F->it_sky->sk->trans = xf_then(F, F->it_sky->sk->trans, &x);
}

/* sky_sphere { ... } after its '{' */
static struct sky_sphere *parse_sky_sphere_body(struct front *F, struct src_loc l, const struct unsup **u)
{
	struct item_sky *s = fa(F, sizeof *s), *saved = F->it_sky;
	const struct unsup **su = F->it_u;
	struct sky_sphere *sk;
	s->sk = sk = sa(F, sizeof *sk);
	s->base.kind = PAT_SOLID;
	s->base.frequency = 1;
	sk->emission = (struct colour){ 1, 1, 1, 0, 0 };
	sk->loc = l;
	F->it_sky = s;
	F->it_u = u;
	scene_parse(F, SC_START_SKY);
	F->it_sky = saved;
	F->it_u = su;
	if (s->n == 0)
		fail_at(F, l, "empty sky_sphere: it needs a pigment");
	sk->npigments = s->n;
	sk->pigments = sa(F, s->n * sizeof *sk->pigments);
	memcpy(sk->pigments, s->pigs, s->n * sizeof *s->pigs);
	return sk;
}

void item_fog_id(struct front *F, struct tv id)
{
	struct src_loc l = F->it_fog->loc;
	*F->it_fog = *(const struct fog *)id.val->p;
	F->it_fog->loc = l;
}

void item_fog_value(struct front *F, struct tv t)
{
	give_back(F, t);
	if (is_colour_start(t)) {
		F->it_fog->colour = parse_colour(F, false);
		return;
	}
	warn_at(F, tloc(t.t), "the fog distance should follow the 'distance' keyword");
	F->it_fog->distance = parse_float(F);
}

static void fog_turb_defaults(struct fog *f)
{
	if (!f->has_turb) {
		f->has_turb = true;
		f->octaves = 6;
		f->omega = 0.5;
		f->lambda = 2.0;
	}
}

void item_fog_float(struct front *F, struct tv kw, double v)
{
	struct fog *f = F->it_fog;
	switch (tkw(kw)) {
	case KW_fog_type:
		f->type = (int)v;
		if (f->type != FOG_CONSTANT && f->type != FOG_GROUND)
			warn_at(F, tloc(kw.t), "unknown fog_type %g: treated as constant fog", v);
		break;
	case KW_fog_alt: f->alt = v; break;
	case KW_fog_offset: f->offset = v; break;
	case KW_turb_depth: f->turb_depth = v; break;
	case KW_octaves: fog_turb_defaults(f); f->octaves = v < 1 ? 1 : v > 10 ? 10 : (int)v; break;
	case KW_omega: fog_turb_defaults(f); f->omega = v; break;
	case KW_lambda: fog_turb_defaults(f); f->lambda = v; break;
	default: fail_expected(F, kw, "a fog item or '}'");
	}
}

void item_fog_up(struct front *F, struct tv kw, vec3 v)
{
	if (tkw(kw) != KW_up)
		fail_expected(F, kw, "a fog item or '}'");
	F->it_fog->up = v;
}

void item_fog_turbulence(struct front *F, vec3 v)
{
	fog_turb_defaults(F->it_fog);
	F->it_fog->turbulence = v;
}

/* transformations turn the fog's up vector only */
void item_fog_xform(struct front *F, int xi)
{
	int kw = F->it_xs[xi].kw;
	struct xform x = *xs_pop(F, xi);
	if (kw == KW_translate)
		warn_at(F, F->xf_loc, "a fog's up vector cannot be translated");
	F->it_fog->up = xform_dir(&x, F->it_fog->up);
}

/* fog { [FOG_ID] ... } after the '{' */
static struct fog *parse_fog_body(struct front *F, struct src_loc l)
{
	struct fog *f = sa(F, sizeof *f), *saved = F->it_fog;
	f->type = FOG_CONSTANT;
	f->up = v3(0, 1, 0);
	f->turb_depth = 0.5;
	f->loc = l;
	F->it_fog = f;
	scene_parse(F, SC_START_FOG);
	F->it_fog = saved;
	if (f->type == FOG_GROUND && f->alt == 0)
		warn_at(F, l, "ground fog with fog_alt 0 has no height");
	f->up = v3_norm(f->up);
	return f;
}

void item_default_body(struct front *F, struct tv kw)
{
	const struct unsup *u = NULL;
	struct src_loc l = tloc(kw.t);
	switch (tkw(kw)) {
	case KW_texture: {
		struct texture *tx = parse_texture_body(F, &u, l);
		if (u)
			fail_at(F, u->loc, "'%s' is not supported by strahl", u->what);
		F->def_pig = tx->layers[0].pigment;
		F->def_fin = tx->layers[0].finish;
		F->def_nrm = tx->layers[0].normal;
		F->def_nrm_typed = F->def_nrm != NULL;
		break;
	}
	case KW_pigment:
		F->def_pig = parse_pigment_body(F, F->def_pig, &u, l);
		if (u)
			fail_at(F, u->loc, "'%s' is not supported by strahl", u->what);
		break;
	case KW_finish:
		F->def_fin = parse_finish_body(F, F->def_fin, &u);
		break;
	case KW_normal: {
		bool typed;
		F->def_nrm = parse_normal_typed(F, NULL, &u, l, &typed, '}');
		F->def_nrm_typed = typed;
		if (u)
			fail_at(F, u->loc, "'%s' is not supported by strahl", u->what);
		break;
	}
	default:
		fail_expected(F, kw, "'texture', 'pigment' or 'finish' in '#default'");
	}
}

void item_default_radiosity(struct front *F, struct tv kw)
{
	if (tkw(kw) != KW_radiosity)
		fail_expected(F, kw, "'texture', 'pigment' or 'finish' in '#default'");
	skip_rest(F);
}

/* #default { ... } (and 'default' without its '#') */
static void parse_default(struct front *F)
{
	struct tv t = next(F);
	if (!tpunct(t, '{'))
		fail_expected(F, t, "'{' after '#default'");
	unget(F, t);
	scene_parse(F, SC_START_DEFAULT);
}

/* ---- texture and material ---- */

void item_texture_pattern(struct front *F, struct tv kw)
{
	if (tkw(kw) == KW_object || tkw(kw) == KW_cubic || is_unsup_pattern(tkw(kw)) || tkw(kw) == KW_checker ||
	    tkw(kw) == KW_gradient || tkw(kw) == KW_material_map) {
		mark_unsup(F, F->it_u, "patterned texture", tloc(kw.t));
		skip_rest(F);
		return;
	}
	fail_expected(F, kw, "a texture item or '}'");
}

void item_texture_id(struct front *F, struct tv id)
{
	F->it_tex = tex_copy(F, id.val->p);
	inherit_unsup(F->it_u, id.val->unsup);
}

void item_texture_part(struct front *F, struct tv id)
{
	struct texture *tx = F->it_tex;
	switch (id.val->k) {
	case V_PIG: tx->layers[0].pigment = id.val->p; break;
	case V_FIN: tx->layers[0].finish = id.val->p; break;
	case V_NRM: tx->layers[0].normal = id.val->p; break;
	default: break;
	}
	inherit_unsup(F->it_u, id.val->unsup);
}

void item_texture_body(struct front *F, struct tv kw)
{
	struct texture *tx = F->it_tex;
	struct src_loc l = tloc(kw.t);
	switch (tkw(kw)) {
	case KW_pigment: tx->layers[0].pigment = parse_pigment_body(F, tx->layers[0].pigment, F->it_u, l); break;
	case KW_finish: tx->layers[0].finish = parse_finish_body(F, tx->layers[0].finish, F->it_u); break;
	case KW_normal: tx->layers[0].normal = parse_normal_body(F, tx->layers[0].normal, F->it_u, l); break;
	default: fail_expected(F, kw, "a texture item or '}'");
	}
}

void item_texture_xform(struct front *F, int xi)
{
	struct xform x = *xs_pop(F, xi);
	F->it_tex = tex_xform(F, F->it_tex, &x);
}

/* texture { ... } after its '{' (the statement grammar reads it) */
static struct texture *parse_texture_body(struct front *F, const struct unsup **u, struct src_loc l)
{
	struct texture *saved = F->it_tex, *tx;
	const struct unsup **su = F->it_u;
	F->it_tex = tex_default(F, l);
	F->it_u = u;
	scene_parse(F, SC_START_TEXTURE);
	tx = F->it_tex;
	F->it_tex = saved;
	F->it_u = su;
	return tx;
}

void item_material_id(struct front *F, struct tv id)
{
	*F->it_mat = *(const struct material *)id.val->p;
	inherit_unsup(F->it_u, id.val->unsup);
}

/* material { [Name] texture { } ... interior { } }: the textures layer as
 * an object's do; the last interior wins */
void item_material_body(struct front *F, struct tv kw)
{
	struct material *m = F->it_mat;
	switch (tkw(kw)) {
	case KW_texture: {
		struct texture *tx = parse_texture_body(F, F->it_u, tloc(kw.t));
		m->tex = m->tex ? tex_stack(F, tx, m->tex) : tx;
		break;
	}
	case KW_interior:
		m->in = parse_interior_body(F, m->in ? m->in : F->it_mat_base, F->it_u);
		break;
	case KW_interior_texture:
		mark_unsup(F, F->it_u, "interior_texture", tloc(kw.t));
		skip_rest(F);
		break;
	default:
		fail_expected(F, kw, "'texture', 'interior' or '}' in 'material'");
	}
}

static void parse_material_body(struct front *F, struct material *m, const struct interior *base,
				const struct unsup **u)
{
	struct material *saved = F->it_mat;
	const struct interior *sb = F->it_mat_base;
	const struct unsup **su = F->it_u;
	m->tex = NULL;
	m->in = NULL;
	F->it_mat = m;
	F->it_mat_base = base;
	F->it_u = u;
	scene_parse(F, SC_START_MATERIAL);
	F->it_mat = saved;
	F->it_mat_base = sb;
	F->it_u = su;
}

/* ---- finish and interior ---- */

void item_finish_id(struct front *F, struct tv id)
{
	memcpy(F->it_fin, id.val->p, sizeof *F->it_fin);
	inherit_unsup(F->it_u, id.val->unsup);
}

void item_finish_colour(struct front *F, struct tv kw)
{
	switch (tkw(kw)) {
	case KW_ambient: F->it_fin->ambient = F->it_col; break;
	case KW_emission: F->it_fin->emission = F->it_col; break;
	default: fail_expected(F, kw, "a finish item or '}'");
	}
}

void item_finish_diffuse(struct front *F, double d)
{
	F->it_fin->diffuse = d;
}

void item_finish_diffuse_back(struct front *F, double d)
{
	F->it_fin->diffuse_back = d;
}

void item_finish_float(struct front *F, struct tv kw, double v)
{
	struct finish *f = F->it_fin;
	switch (tkw(kw)) {
	case KW_phong: f->phong = v; break;
	case KW_specular: f->specular = v; break;
	case KW_brilliance: f->brilliance = v; break;
	case KW_phong_size: f->phong_size = v; break;
	case KW_crand: f->crand = v; break;
	case KW_roughness:
		if (v == 0)
			warn_at(F, tloc(kw.t), "zero roughness ignored");
		else
			f->roughness_inv = 1.0 / v;
		break;
	case KW_reflection_exponent:
		if (v == 0)
			fail_at(F, tloc(kw.t), "reflection_exponent must not be 0");
		f->reflect_exponent_inv = 1.0 / v;
		break;
	case KW_ior: f->legacy_ior = v; break;
	case KW_refraction: f->legacy_refraction = v; break;
	case KW_caustics: break;
	default: fail_expected(F, kw, "a finish item or '}'");
	}
}

void item_reflection(struct front *F)
{
	F->it_fin->reflect_min = F->it_fin->reflect_max = F->it_col;
}

void item_reflection_max(struct front *F)
{
	F->it_fin->reflect_max = F->it_col;
}

void item_reflection_falloff(struct front *F, struct tv kw, double v)
{
	if (tkw(kw) != KW_falloff)
		fail_expected(F, kw, "a reflection item or '}'");
	F->it_fin->reflect_falloff = v;
}

void item_reflection_exponent(struct front *F, struct tv kw, double e)
{
	if (e == 0)
		fail_at(F, tloc(kw.t), "reflection exponent must not be 0");
	F->it_fin->reflect_exponent_inv = 1.0 / e;
}

void item_finish_unsupported(struct front *F, struct tv kw)
{
	if (tkw(kw) != KW_subsurface)
		fail_expected(F, kw, "a finish item or '}'");
	mark_unsup(F, F->it_u, "subsurface", tloc(kw.t));
	skip_braces(F);
}

void item_interior_id(struct front *F, struct tv id)
{
	*F->it_in = *(const struct interior *)id.val->p;
}

void item_interior_float(struct front *F, struct tv kw, double v)
{
	struct interior *in = F->it_in;
	switch (tkw(kw)) {
	case KW_ior: in->ior = v; break;
	case KW_dispersion: in->dispersion = v; break;
	case KW_caustics: in->caustics = v; break;
	case KW_fade_distance: in->fade_distance = v; break;
	case KW_fade_power: in->fade_power = v; break;
	case KW_dispersion_samples: case KW_refraction: break;
	default: fail_expected(F, kw, "an interior item or '}'");
	}
}

void item_interior_colour(struct front *F, struct tv kw)
{
	if (tkw(kw) != KW_fade_color && tkw(kw) != KW_fade_colour)
		fail_expected(F, kw, "an interior item or '}'");
	F->it_in->fade_colour = F->it_col;
}

void item_interior_media(struct front *F, struct tv kw)
{
	if (tkw(kw) != KW_media)
		fail_expected(F, kw, "an interior item or '}'");
	mark_unsup(F, F->it_u, "media", tloc(kw.t));
	skip_braces(F);
}

/* ---- camera ---- */

void item_camera_begin(struct front *F)
{
	struct camera *c = sa(F, sizeof *c);
	*c = F->cam_default;
	c->loc = F->it_camloc;
	F->it_cam = c;
	F->it_cam_id = false;
}

void item_camera_id(struct front *F, struct tv id)
{
	*F->it_cam = *(const struct camera *)id.val->p;
	F->it_cam_id = true;
}

void item_camera_id_xform(struct front *F, int xi)
{
	struct xform x = *xs_pop(F, xi);
	struct camera *c = F->it_cam;
	c->location = xform_point(&x, c->location);
	c->direction = xform_dir(&x, c->direction);
	c->up = xform_dir(&x, c->up);
	c->right = xform_dir(&x, c->right);
}

void item_camera_type(struct front *F, struct tv kw)
{
	struct camera *c = F->it_cam;
	switch (tkw(kw)) {
	case KW_perspective: c->kind = CAM_PERSPECTIVE; break;
	case KW_orthographic: c->kind = CAM_ORTHOGRAPHIC; break;
	case KW_fisheye: c->kind = CAM_FISHEYE; break;
	case KW_ultra_wide_angle: c->kind = CAM_ULTRA_WIDE_ANGLE; break;
	case KW_omnimax: c->kind = CAM_OMNIMAX; break;
	case KW_panoramic: c->kind = CAM_PANORAMIC; break;
	case KW_spherical:
		c->kind = CAM_SPHERICAL;
		c->angle = 360; /* POV-Ray's defaults: all around, half up and down */
		c->v_angle = 180;
		break;
	default: /* mesh_camera */
		fail_at(F, tloc(kw.t), "'%s' camera is not supported by strahl", tok_text(kw));
	}
}

void item_camera_cylinder(struct front *F, double d, struct src_loc l)
{
	if (!(d >= 1 && d < 5))
		fail_at(F, l, "cylinder camera type must be 1, 2, 3 or 4, found %g", d);
	F->it_cam->kind = (enum camera_kind)(CAM_CYLINDER1 + ((int)d - 1));
}

void item_camera_xform(struct front *F, int xi)
{
	struct xform x = *xs_pop(F, xi);
	xform_compose(&F->it_cam->trans, &F->it_cam->trans, &x);
}

void item_camera_vec(struct front *F, struct tv kw, vec3 v)
{
	struct camera *c = F->it_cam;
	switch (tkw(kw)) {
	case KW_location: c->location = v; break;
	case KW_look_at: c->look_at = v; c->has_look_at = true; break;
	case KW_right: c->right = v; c->has_right = true; break;
	case KW_up: c->up = v; c->has_up = true; break;
	case KW_direction: c->direction = v; break;
	case KW_sky: c->sky = v; break;
	default: break; /* focal_point */
	}
}

/* 'angle' without a value: an orthographic camera's "as perspective" */
void item_camera_no_angle(struct front *F, struct tv kw)
{
	(void)kw;
	if (F->it_cam->kind != CAM_ORTHOGRAPHIC)
		fail_expected(F, F->it_last, "a numeric expression");
	F->it_cam->has_angle = true;
	F->it_cam->angle = 0;
}

void item_camera_angle(struct front *F, struct tv kw, double a)
{
	struct camera *c = F->it_cam;
	if (a < 0)
		fail_at(F, tloc(kw.t), "negative camera angle");
	c->angle = a;
	c->has_angle = true;
	if (c->kind == CAM_SPHERICAL)
		c->v_angle = a * 0.5; /* angle H [, V]: V is half of H unless given */
}

void item_camera_v_angle(struct front *F, struct tv kw, double a, struct src_loc l)
{
	if (F->it_cam->kind != CAM_SPHERICAL)
		fail_at(F, l, "a second 'angle' value is read only for a spherical camera");
	if (a < 0)
		fail_at(F, tloc(kw.t), "negative vertical camera angle");
	F->it_cam->v_angle = a;
}

void item_camera_aperture(struct front *F, struct tv kw, double a)
{
	if (a > 0)
		fail_at(F, tloc(kw.t), "focal blur ('aperture') is not supported by strahl");
}

void item_camera_late_type(struct front *F, struct tv kw)
{
	fail_at(F, tloc(kw.t), "the camera type must be the first item in 'camera'");
}

void item_camera_body(struct front *F, struct tv kw)
{
	if (tkw(kw) == KW_normal)
		fail_at(F, tloc(kw.t), "'normal' in a camera is not supported by strahl");
	fail_expected(F, kw, "a camera item or '}'");
}

static struct camera *camera_end(struct front *F)
{
	const char *why;
	if (!F->it_cam_id && !scene_camera_finish(F->it_cam, &why))
		fail_at(F, F->it_cam->loc, "%s", why);
	return F->it_cam;
}

void item_camera_value(struct front *F)
{
	F->it_camres = camera_end(F);
}

/* camera { ... } after its '{' (the statement grammar reads it) */
static struct camera *parse_camera_body(struct front *F, struct src_loc l)
{
	struct camera *saved = F->it_cam, *c;
	bool saved_id = F->it_cam_id;
	struct src_loc saved_loc = F->it_camloc;
	F->it_camloc = l;
	scene_parse(F, SC_START_CAMERA);
	c = F->it_camres;
	F->it_cam = saved;
	F->it_cam_id = saved_id;
	F->it_camloc = saved_loc;
	return c;
}

void item_camera(struct front *F, struct tv kw)
{
	struct src_loc l = tloc(kw.t);
	struct camera *c = parse_camera_body(F, l);
	if (F->camera_seen)
		warn_at(F, l, "more than one camera in the scene: the last one is used");
	F->camera_seen = true;
	F->scene->camera = *c;
	F->scene->has_camera = true;
}

/* ---- light_source ---- */

void item_light_begin(struct front *F, struct tv kw)
{
	struct objv *v = objv_new(F);
	struct light *L = sa(F, sizeof *L);
	L->loc = tloc(kw.t);
	L->kind = LIGHT_POINT;
	L->point_at = v3(0, 0, 1);
	L->radius_deg = 30;
	L->falloff_deg = 45;
	L->adaptive = 100;
	L->media_interaction = true;
	v->l = L;
	item_push(F, v, "light_source");
	cur(F)->kw = tkw(kw);
	cur(F)->loc = L->loc;
	cur(F)->spot = false;
}

/* light_source { L ... }: a copy of the light L, then object modifiers */
void item_light_like(struct front *F, struct tv id)
{
	struct item_cur *c = cur(F);
	const struct objv *s = id.val->p;
	if (!s->l)
		fail_expected(F, id, "a numeric expression");
	c->v = objv_copy(F, s);
	c->o = c->v->o;
	c->kw = -1;
}

void item_light_head(struct front *F, vec3 at)
{
	struct light *L = cur(F)->v->l;
	L->location = at;
	L->colour = F->it_col;
}

void item_colour(struct front *F, struct tv t)
{
	give_back(F, t);
	F->it_col = parse_colour(F, true);
}

void item_light_kind(struct front *F, struct tv kw)
{
	struct item_cur *c = cur(F);
	struct light *L = c->v->l;
	if (tkw(kw) == KW_spotlight) {
		L->kind = LIGHT_SPOT;
		L->radius_deg = 30;
		L->falloff_deg = 45;
	} else {
		L->kind = LIGHT_CYLINDER;
		L->radius_deg = 0.75;
		L->falloff_deg = 1;
		L->parallel = true;
	}
	L->tightness = 0;
	c->spot = true;
}

void item_light_flag(struct front *F, struct tv kw)
{
	struct light *L = cur(F)->v->l;
	switch (tkw(kw)) {
	case KW_parallel: L->parallel = true; break;
	case KW_shadowless: L->shadowless = true; break;
	case KW_jitter: L->jitter = true; break;
	case KW_circular: L->circular = true; break;
	default: L->orient = true; break;
	}
}

void item_light_needs_direction(struct front *F, struct tv kw)
{
	struct item_cur *c = cur(F);
	if (!c->spot && !c->v->l->parallel)
		fail_at(F, tloc(kw.t), "'point_at' needs 'spotlight', 'cylinder' or 'parallel' first");
}

void item_light_point_at(struct front *F, vec3 v)
{
	cur(F)->v->l->point_at = v;
}

void item_light_needs_spot(struct front *F, struct tv kw)
{
	if (!cur(F)->spot)
		fail_at(F, tloc(kw.t), "'%s' cannot be used with a point light (write 'spotlight' or 'cylinder' first)",
			tok_text(kw));
}

void item_light_float(struct front *F, struct tv kw, double d)
{
	struct light *L = cur(F)->v->l;
	switch (tkw(kw)) {
	case KW_radius: L->radius_deg = d; break;
	case KW_falloff: L->falloff_deg = d; break;
	case KW_tightness: L->tightness = d; break;
	case KW_fade_distance: L->fade_distance = d; break;
	case KW_fade_power: L->fade_power = d; break;
	case KW_adaptive: L->adaptive = dtoi(d); break;
	default: fail_expected(F, kw, "a light_source item or '}'");
	}
}

void item_light_area(struct front *F, vec3 a1, vec3 a2, double n1, struct src_loc l, double n2)
{
	struct light *L = cur(F)->v->l;
	L->area = true;
	L->axis1 = a1;
	L->axis2 = a2;
	if (dtoi(n1) <= 0 || dtoi(n2) <= 0)
		fail_at(F, l, "area_light sizes must be at least 1");
	L->size1 = dtoi(n1);
	L->size2 = dtoi(n2);
}

void item_light_bool(struct front *F, struct tv kw, bool on)
{
	struct light *L = cur(F)->v->l;
	switch (tkw(kw)) {
	case KW_area_illumination: L->area_illumination = on; break;
	case KW_media_interaction: L->media_interaction = on; break;
	default: L->media_attenuation = on; break;
	}
}

/* the object placed at the light's location, casting no shadow */
void item_looks_like(struct front *F, struct objv *c)
{
	struct objv *v = cur(F)->v;
	struct light *L = v->l;
	struct xform x;
	inherit_unsup(&v->unsup, c->unsup);
	if (c->o) {
		xform_translate(&x, L->location);
		obj_xform(F, c->o, &x);
		c->o->flags |= OBJ_NO_SHADOW;
		L->looks_like = c->o;
	}
}

void item_projected_through(struct front *F, struct tv kw)
{
	mark_unsup(F, &cur(F)->v->unsup, "projected_through", tloc(kw.t));
	skip_braces(F);
}

struct objv *item_light_end(struct front *F)
{
	struct item_cur *c = cur(F);
	struct light *L = c->v->l;
	struct src_loc l = c->loc;
	if (c->kw < 0)
		return item_pop(F); /* from an identifier: already checked */
	if (L->circular && !L->area)
		warn_at(F, l, "'circular' only affects area lights");
	if (L->orient && !L->area)
		warn_at(F, l, "'orient' only affects area lights");
	if (L->circular && L->area && (L->size1 < 2 || L->size2 < 2))
		fail_at(F, l, "'circular' needs both area_light sizes above 1");
	if (L->kind == LIGHT_POINT && L->parallel)
		L->kind = LIGHT_PARALLEL_POINT;
	if (!isfinite(v3_maxabs(L->location)) || !isfinite(v3_maxabs(L->point_at)))
		fail_at(F, l, "the light's location or point_at is not a finite number");
	if (c->spot || L->parallel) {
		/* the light's direction is point_at - location: it must exist,
		 * judged against the size of the coordinates it came from */
		double sc = fmax(v3_maxabs(L->point_at), v3_maxabs(L->location));
		double d = v3_len(v3_sub(L->point_at, L->location));
		if (!(d > 64.0 * DBL_EPSILON * sc) || !isfinite(d))
			fail_at(F, l, "light_source point_at equals its location: the %s light has no direction",
				L->kind == LIGHT_SPOT ? "spot" : L->kind == LIGHT_CYLINDER ? "cylinder" : "parallel");
	}
	if (L->area) {
		double l1 = v3_len(L->axis1), l2 = v3_len(L->axis2);
		double sc = fmax(l1, l2);
		if (!(l1 > 0) || !(l2 > 0))
			warn_at(F, l, "area_light axis %d has zero length: the lights of that axis coincide",
				!(l1 > 0) ? 1 : 2);
		else if (!(v3_len(v3_cross(L->axis1, L->axis2)) > 64.0 * DBL_EPSILON * sc * sc))
			warn_at(F, l, "area_light axes are parallel: the area light is a line of lights");
	}
	return item_pop(F);
}

/* ---- global_settings ---- */

void item_gamma_kw(struct front *F, struct tv kw, struct tv value)
{
	if (tkw(value) != KW_srgb)
		fail_expected(F, value, "a numeric expression or 'srgb'");
	item_gamma(F, kw, 2.2);
}

void item_gamma(struct front *F, struct tv kw, double g)
{
	struct scene *s = F->scene;
	struct src_loc l = tloc(kw.t);
	if (F->gamma_given) {
		warn_at(F, l, "a second assumed_gamma is ignored");
		return;
	}
	if (!(g > 0))
		fail_at(F, l, "assumed_gamma must be positive");
	F->gamma_given = true;
	s->gamma_mode = GAMMA_ASSUMED;
	s->assumed_gamma = g;
}

void item_gs_max_trace_level(struct front *F, struct tv kw, double m)
{
	int i = dtoi(m);
	if (i < 1)
		i = 1;
	if (m > 256) {
		warn_at(F, tloc(kw.t), "max_trace_level %g is above the maximum 256; using 256", m);
		i = 256;
	}
	F->scene->max_trace_level = i;
}

void item_gs_float(struct front *F, struct tv kw, double v)
{
	struct scene *s = F->scene;
	switch (tkw(kw)) {
	case KW_adc_bailout: s->adc_bailout = v; break;
	case KW_noise_generator: s->noise_generator = v < 1 ? 1 : v > 3 ? 3 : (int)v; break;
	case KW_number_of_waves: s->number_of_waves = v < 1 ? 1 : v > 1000 ? 1000 : (int)v; break;
	case KW_max_intersections: break;
	default: fail_expected(F, kw, "a global_settings item or '}'");
	}
}

void item_gs_colour(struct front *F, struct tv kw)
{
	struct colour c = F->it_col;
	if (tkw(kw) == KW_ambient_light)
		F->scene->ambient_light = c;
	else if (tkw(kw) == KW_irid_wavelength)
		F->scene->irid_wavelength = v3(c.r, c.g, c.b);
	else
		fail_expected(F, kw, "a global_settings item or '}'");
}

void item_charset(struct front *F)
{
	(void)next(F);
}

void item_gs_radiosity(struct front *F, struct tv kw)
{
	if (tkw(kw) == KW_radiosity)
		fail_at(F, tloc(kw.t), "'radiosity' is not supported by strahl");
}

void item_gs_photons(struct front *F, struct tv kw)
{
	warn_at(F, tloc(kw.t), "photons are not modelled by strahl; settings ignored");
	skip_rest(F);
}

/* ---- values ---- */

static void give_back(struct front *F, struct tv t)
{
	if (t.t != F->it_last.t)
		fail_at(F, tloc(t.t), "internal error: the scene parser read past a value");
	unget(F, t);
}

vec3 item_vector(struct front *F, struct tv t)
{
	give_back(F, t);
	return parse_vector(F);
}

vec3 item_scale_vector(struct front *F, struct tv t, struct tv kw)
{
	give_back(F, t);
	return scale_vector(F, tloc(kw.t));
}

double item_float(struct front *F, struct tv t)
{
	give_back(F, t);
	return parse_float(F);
}

static bool is_stmt_start(struct tv t)
{
	switch (tkw(t)) {
	case KW_sphere: case KW_box: case KW_plane: case KW_cylinder: case KW_cone: case KW_disc:
	case KW_torus: case KW_triangle: case KW_smooth_triangle: case KW_mesh: case KW_mesh2:
	case KW_polygon: case KW_union: case KW_merge: case KW_intersection: case KW_difference:
	case KW_object: case KW_light_source: case KW_camera: case KW_background:
	case KW_global_settings: case KW_fog: case KW_sky_sphere: case KW_rainbow: case KW_media:
	case KW_isosurface: case KW_blob: case KW_lathe: case KW_sor: case KW_prism: case KW_text:
	case KW_superellipsoid: case KW_height_field: case KW_julia_fractal: case KW_parametric:
		return true;
	default:
		return t.val && (t.val->k == V_OBJ || t.val->k == V_UNSUP);
	}
}

static void parse_scene(struct front *F, struct objlist *out)
{
	jmp_buf jb;
	F->recover = &jb;
	if (setjmp(jb)) {
		if (F->stop)
			return;
		/* recover: drop what was read of the statement, through its braces */
		long eb = F->bal;
		int i;
		F->depth = 0;
		F->nodir = 0;
		F->yy_active = 0;
		F->yy_paren = 0;
		F->yy_start = 0;
		ast_release(F, 0);
		for (i = 0; i < F->npush; i++) {
			if (tpunct(F->push[i], '{'))
				eb--;
			else if (tpunct(F->push[i], '}'))
				eb++;
		}
		while (eb > 0) {
			struct tv t = next(F);
			if (t.t->kind == TK_EOF) {
				unget(F, t);
				break;
			}
			if (tpunct(t, '{'))
				eb++;
			else if (tpunct(t, '}'))
				eb--;
		}
		/* the loops around the error end at their #end: each pass would
		 * only repeat it */
		for (i = 0; i < F->ncond; i++)
			if (F->cond[i].k == C_WHILE || F->cond[i].k == C_FOR)
				F->cond[i].failed = true;
		F->bal = 0;
		F->it_ncur = 0;
		F->it_nxs = 0;
		F->it_start = 0;
		F->recovered = true;
	}
	for (;;) {
		struct tv t;
		stream_mark(F);
		t = next(F);
		if (t.t->kind == TK_EOF)
			break;
		F->bal = tpunct(t, '{') ? 1 : tpunct(t, '}') ? -1 : 0;
		if (F->recovered && !is_stmt_start(t))
			continue; /* the rest of a failed statement or directive */
		F->recovered = false;
		F->it_out = out;
		unget(F, t);
		scene_parse(F, SC_START_SCENE);
		break;
	}
	{
		struct reader *r = rd_top(F);
		while (F->ncond > r->cond_base) {
			struct cond *c = &F->cond[--F->ncond];
			error_at(F, c->loc, "end of file reached but #end expected for this '%s'", cond_word(c->k));
		}
	}
}

/* ---- entry points ------------------------------------------------------------ */

void compile_opts_default(struct compile_opts *o)
{
	memset(o, 0, sizeof *o);
	o->image_width = 800;
	o->image_height = 600;
	o->limits.max_loop_iterations = 10000000;
	o->limits.max_include_depth = 64;
	o->limits.max_macro_depth = 1000;
	o->limits.max_nesting = 10000;
	o->limits.max_string_length = 1u << 20;
	o->limits.max_objects = 100000000;
	o->limits.max_errors = 20;
	o->diag = stderr;
}


static void predeclare(struct front *F, const char *name, double v)
{
	struct name *nm = names_intern(F->names, name, strlen(name));
	struct src_loc none = { 0, 0, 0 };
	declare_global(F, nm, val_float(F, v, none));
}

static void apply_defines(struct front *F)
{
	size_t i;
	for (i = 0; i < F->opts->ndefines; i++) {
		const struct compile_define *d = &F->opts->defines[i];
		const char *nmtext = d->name, *val = d->value ? d->value : "1";
		size_t nlen = strlen(nmtext);
		struct name *nm;
		struct src_loc none = { 0, 0, 0 };
		char *end;
		double x;
		/* POV-Ray's INI form Declare=NAME=VALUE */
		if (strcmp(nmtext, "Declare") == 0 && strchr(val, '=')) {
			nmtext = val;
			nlen = (size_t)(strchr(val, '=') - val);
			val = strchr(val, '=') + 1;
		}
		nm = names_intern(F->names, nmtext, nlen);
		errno = 0;
		x = strtod(val, &end);
		if (*val && *end == 0 && errno == 0 && isfinite(x)) {
			declare_global(F, nm, val_float(F, x, none));
		} else {
			struct value *v = val_new(F, V_STR, none);
			v->s = lstr_make(F, val, strlen(val));
			declare_global(F, nm, v);
		}
	}
}

struct job {
	const struct compile_opts *o;
	struct compile_result *r;
	bool ok;
};

static void compile_run(struct job *job)
{
	const struct compile_opts *o = job->o;
	struct compile_result *r = job->r;
	struct front FF, *F = &FF;
	struct objlist out = { NULL, 0, 0 };
	char *text;
	size_t len, i;
	unsigned mainf;
	bool mapped = false;
	memset(F, 0, sizeof *F);
	F->arena = arena_new();
	F->scene = scene_new();
	F->opts = o;
	F->res = r;
	F->names = names_new(F->arena);
	F->diag.out = o->diag ? o->diag : stderr;
	F->diag.colour = o->diag_colour;
	F->diag.file = dfile;
	F->diag.user = F;
	F->diag.before = diag_before;
	F->version = 370;
	scene_camera_default(&F->cam_default);
	{
		struct pigment *p = sa(F, sizeof *p);
		struct finish *f = sa(F, sizeof *f);
		p->kind = PAT_SOLID;
		p->frequency = 1;
		*f = finish_default();
		F->def_pig = p;
		F->def_fin = f;
	}
	if (o->text) {
		len = o->text_len ? o->text_len : strlen(o->text);
		text = xmalloc(len + 1);
		memcpy(text, o->text, len);
		text[len] = 0;
	} else if (!read_all(o->path ? o->path : "-", &text, &len, &mapped)) {
		struct src_loc none = { 0, 0, 0 };
		diag_msg(&F->diag, DIAG_ERROR, none, "cannot open '%s': %s", o->path ? o->path : "-",
			 strerror(errno));
		r->io_error = true;
		r->nerrors = 1;
		scene_free(F->scene);
		arena_free(F->arena);
		job->ok = false;
		return;
	}
	add_dep(F, o->path ? o->path : "-");
	mainf = add_file(F, o->path ? o->path : "-", text, len, mapped, true);
	scope_push(F); /* the global table */
	F->nrd = 0;
	F->caprd = 16;
	F->rd = xmalloc(16 * sizeof *F->rd);
	F->rd[0].kind = RD_FILE;
	F->rd[0].file = mainf;
	F->rd[0].pos = 0;
	F->rd[0].end = F->files[mainf].ntok;
	F->rd[0].scope = 0;
	F->rd[0].cond_base = 0;
	F->nrd = 1;
	predeclare(F, "image_width", o->image_width);
	predeclare(F, "image_height", o->image_height);
	predeclare(F, "clock_delta", o->clock_delta);
	predeclare(F, "final_clock", o->final_clock);
	predeclare(F, "final_frame", o->final_frame);
	predeclare(F, "frame_number", o->frame_number);
	predeclare(F, "initial_clock", o->initial_clock);
	predeclare(F, "initial_frame", o->initial_frame);
	apply_defines(F);
	if (F->diag.nerrors == 0 || !F->stop) {
		F->parsing = true;
		parse_scene(F, &out);
		F->parsing = false;
	}
	stream_settle(F);
	lex_stream_close(F->lxs);
	if (F->lxs)
		F->files[mainf].tok = NULL;
	F->lxs = NULL;
	{
		struct scene *s = F->scene;
		s->nobjects = out.n;
		s->objects = sa(F, (out.n + 1) * sizeof *s->objects);
		if (out.n)
			memcpy(s->objects, out.v, out.n * sizeof *out.v);
		s->default_texture = tex_default(F, F->cam_default.loc);
		if (!F->gamma_given) {
			if (s->version >= 370 && s->version_given) {
				s->gamma_mode = GAMMA_IMPLIED;
				s->assumed_gamma = 1.0;
			} else {
				s->gamma_mode = GAMMA_NONE;
			}
		}
		s->nfiles = F->nfiles;
		s->files = sa(F, (F->nfiles + 1) * sizeof *s->files);
		for (i = 0; i < F->nfiles; i++)
			s->files[i] = arena_strdup(s->arena, F->files[i].path);
		if (F->diag.nerrors == 0 && s->nobjects == 0 && s->nlights == 0) {
			struct src_loc none = { 0, 0, 0 };
			diag_msg(&F->diag, DIAG_WARNING, none, "no objects in the scene");
		}
	}
	free(out.v);
	r->nerrors = F->diag.nerrors;
	r->nwarnings = F->diag.nwarnings;
	if (F->diag.nerrors) {
		scene_free(F->scene);
		r->scene = NULL;
	} else {
		r->scene = F->scene;
	}
	for (i = 0; i < F->nfiles; i++)
		src_free(&F->files[i]);
	free(F->files);
	free(F->dfiles);
	free(F->rd);
	free(F->cond);
	free(F->scopes);
	free(F->push);
	ast_pool_free(F);
	xc_free(F);
	free(F->yy_ctx);
	free(F->rng);
	free(F->brace);
	arena_free(F->arena);
	job->ok = r->nerrors == 0;
}

static void *compile_thread(void *arg)
{
	compile_run(arg);
	return NULL;
}

bool strahl_compile(const struct compile_opts *o, struct compile_result *r)
{
	struct job job;
	pthread_attr_t at;
	pthread_t th;
	memset(r, 0, sizeof *r);
	job.o = o;
	job.r = r;
	job.ok = false;
	/* the recursive-descent parser gets a deep stack of its own, so that
	 * limits.max_nesting, not the C stack, bounds nesting */
	if (pthread_attr_init(&at) == 0) {
		bool done = false;
		if (pthread_attr_setstacksize(&at, (size_t)1 << 30) == 0 &&
		    pthread_create(&th, &at, compile_thread, &job) == 0) {
			pthread_join(th, NULL);
			done = true;
		}
		pthread_attr_destroy(&at);
		if (done)
			return job.ok;
	}
	compile_run(&job);
	return job.ok;
}

void compile_result_release(struct compile_result *r)
{
	size_t i;
	if (!r)
		return;
	scene_free(r->scene);
	for (i = 0; i < r->ndeps; i++)
		free(r->deps[i]);
	free(r->deps);
	compile_features_release(r);
	memset(r, 0, sizeof *r);
}
