/* scene.l - the scanner for strahl scene files (SDL_SUBSET 1).
 * Reentrant; every token is appended to an array (lex_text in lex.h), or,
 * for the main file, to a window that is lexed on demand (lex_stream_*):
 * the scanner then returns after each batch of tokens and resumes. */
%option reentrant noyywrap nounput noinput never-interactive
%option nodefault warn 8bit full
%option prefix="slx"
%option extra-type="struct lexer *"

%top{
#include <stddef.h>
#include <stdint.h>
}

%{
#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "front/keywords.h"
#include "front/lex.h"
#include "util/arena.h"

/* flex's fatal errors are its allocations failing (or an internal fault):
 * either way the program's one out-of-memory path, never flex's exit(2) */
STRAHL_NORETURN static void lex_fatal(const char *msg);
#define YY_FATAL_ERROR(msg) lex_fatal(msg)

struct lexer {
	const char *text;
	size_t len, rd;       /* rd: offset of the next byte unread by flex */
	unsigned file;
	uint32_t line, col;
	int prev;             /* last newline byte seen, for CRLF / LFCR pairs */
	int depth;            /* block comment nesting */
	uint32_t cline, ccol; /* where the open comment started */
	struct arena *arena;
	struct names *names;
	lex_error_fn err;
	void *user;
	int nerr;
	int abort;            /* the error callback asked to stop */
	struct token *tok;
	size_t n, cap;
	size_t lim;           /* the scanner returns once n reaches it */
	struct tokwin *win;   /* stream: the window tok lies in */
	size_t keep;          /* stream: tokens below it may go */
	bool discard;         /* check only: tok is a small buffer, reused */
	uint32_t tline, tcol; /* start of the current token */
};

static void lx_grow(struct lexer *L)
{
	if (L->win) {
		L->cap = tokwin_grow(L->win, L->keep);
	} else if (L->discard) {
		L->n = 0;
	} else {
		L->cap = L->cap ? L->cap * 2 : 1024;
		L->tok = xrealloc(L->tok, L->cap * sizeof *L->tok);
	}
}

static void lx_advance(struct lexer *L, const char *s, size_t n)
{
	size_t i;
	for (i = 0; i < n; i++) {
		int c = (unsigned char)s[i];
		if (c == '\n' || c == '\r') {
			if (L->prev && L->prev != c) {
				L->prev = 0; /* second half of CRLF or LFCR */
				continue;
			}
			L->line++;
			L->col = 1;
			L->prev = c;
		} else {
			L->col++;
			L->prev = 0;
		}
	}
}

static inline struct token *lx_push(struct lexer *L, int kind)
{
	struct token *t;
	if (L->n == L->cap)
		lx_grow(L);
	t = &L->tok[L->n++];
	*t = (struct token){ .kind = (uint8_t)kind, .file = (uint32_t)L->file, .line = L->tline, .col = L->tcol };
	return t;
}

/* The commonest tokens take the blanks after them into their match (one
 * match fewer); their own text is the rest. */
static size_t lx_trim(const char *s, size_t n)
{
	while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t'))
		n--;
	return n;
}

/* A decimal literal with at most 15 significant digits and a power of ten
 * within 1e22 is exactly m * 10^e or m / 10^-e with m and 10^|e| exact
 * doubles, and one IEEE multiplication or division rounds correctly
 * (Clinger's fast path): the same double as strtod, without its cost.
 * Anything else goes to strtod. */
static bool lx_fast_number(const char *s, size_t n, double *out)
{
	static const double p10[] = { 1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
				      1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22 };
	uint64_t m = 0;
	int digits = 0, e = 0;
	size_t i = 0;
	for (; i < n && s[i] >= '0' && s[i] <= '9'; i++) {
		if (m == 0 && s[i] == '0')
			continue;
		if (++digits > 15)
			return false;
		m = m * 10 + (uint64_t)(s[i] - '0');
	}
	if (i < n && s[i] == '.') {
		for (i++; i < n && s[i] >= '0' && s[i] <= '9'; i++) {
			if (m == 0 && s[i] == '0') {
				e--;
				continue;
			}
			if (++digits > 15)
				return false;
			m = m * 10 + (uint64_t)(s[i] - '0');
			e--;
		}
	}
	if (i != n)
		return false; /* an exponent: strtod */
	if (m == 0) {
		*out = 0.0;
		return true;
	}
	if (e < -22)
		return false;
	*out = e < 0 ? (double)m / p10[-e] : (double)m;
	return true;
}

static void lx_error(struct lexer *L, uint32_t line, uint32_t col, const char *msg)
{
	L->nerr++;
	if (L->err && L->err(L->user, L->file, line, col, msg))
		L->abort = 1;
	lx_push(L, TK_ERROR);
}

static void lx_string(struct lexer *L, const char *s, size_t n)
{
	/* s excludes the quotes; reduce \" to " and keep other escapes */
	struct lstr *ls = arena_alloc(L->arena, sizeof *ls + n + 1);
	size_t i, j = 0;
	for (i = 0; i < n; i++) {
		if (s[i] == '\\' && i + 1 < n && s[i + 1] == '"') {
			ls->s[j++] = '"';
			i++;
		} else {
			ls->s[j++] = s[i];
		}
	}
	ls->s[j] = 0;
	ls->len = (uint32_t)j;
	if (j > 255) {
		lx_error(L, L->tline, L->tcol, "string literal too long (more than 255 bytes)");
		return;
	}
	lx_push(L, TK_STR)->u.str = ls;
}

static size_t lx_input(struct lexer *L, char *buf, size_t max)
{
	size_t k = L->len - L->rd;
	char *p, *end;
	if (k > max)
		k = max;
	memcpy(buf, L->text + L->rd, k);
	L->rd += k;
	for (p = buf, end = buf + k; (p = memchr(p, 0, (size_t)(end - p))) != NULL; p++)
		*p = 0x1a;
	return k;
}

#define YY_USER_ACTION { if (yyextra->abort) yyterminate(); \
	yyextra->tline = yyextra->line; yyextra->tcol = yyextra->col; }
/* Each rule moves the position past its text: only blanks, comments and
 * strings can hold a line end (LX_LINES); every other token just moves the
 * column (LX_COLS; most of a scene file's tokens). */
#define LX_LINES lx_advance(yyextra, yytext, (size_t)yyleng)
#define LX_COLS { yyextra->col += (uint32_t)yyleng; yyextra->prev = 0; }
/* the offset in the text of the current match (yytext lies in flex's
 * buffer, which holds the text's bytes [rd - yy_n_chars, rd)) */
#define LX_OFF (yyextra->rd - (size_t)yyg->yy_n_chars + \
		(size_t)(yytext - YY_CURRENT_BUFFER_LVALUE->yy_ch_buf))
/* a batch of the stream is complete: return, to resume after this token */
#define YY_BREAK if (yyextra->n >= yyextra->lim) return 1; break;
/* Linear time (issue 21):
 * - flex reads at most YY_READ_BUF_SIZE bytes per refill and rescans the
 *   token matched so far after each; a token longer than the buffer (a
 *   long comment line) then costs its length at every refill.  Reads that
 *   fill the whole buffer let it double instead: O(log n) refills.
 * - NUL is flex's end-of-buffer mark: each NUL inside a match sends it back
 *   to rescan the match from its start.  The scanner's copy of the text has
 *   every NUL turned into 0x1a, which every rule treats as NUL (blanks,
 *   comments, strings; lx_string takes a literal's bytes from the text
 *   itself, so a string keeps its NULs). */
#define YY_READ_BUF_SIZE (1 << 30)
#define YY_INPUT(buf, result, max) { result = (int)lx_input(yyextra, buf, (size_t)(max)); }
%}

DIG   [0-9]
EXP   [eE][+-]?{DIG}*
NUM   {DIG}+(\.{DIG}*)?{EXP}?|\.{DIG}+{EXP}?
WORD  [A-Za-z_][A-Za-z0-9_]*
BL    [ \t]*

%x COMMENT

%%

[ \t\f\v\x1a\0]+          { LX_COLS; }
[ \t\r\n\f\v\x1a\0]+     { LX_LINES; }
"//"[^\r\n]*            { LX_COLS; }
"/*"                    { LX_COLS; yyextra->depth = 1; yyextra->cline = yyextra->tline;
			  yyextra->ccol = yyextra->tcol; BEGIN(COMMENT); }
<COMMENT>"/*"           { LX_LINES; yyextra->depth++; }
<COMMENT>"*/"           { LX_LINES; if (--yyextra->depth == 0) BEGIN(INITIAL); }
<COMMENT>[^/*]+         { LX_LINES; }
<COMMENT>[/*]           { LX_LINES; }
<COMMENT><<EOF>>        { lx_error(yyextra, yyextra->cline, yyextra->ccol,
				   "unterminated comment: no '*/' closing this '/*'");
			  BEGIN(INITIAL); yyterminate(); }

{DIG}+\.{DIG}*{EXP}?\.  |
\.{DIG}+{EXP}?\.        |
{DIG}+[eE][+-]?{DIG}*\. { LX_COLS; lx_error(yyextra, yyextra->tline, yyextra->tcol,
				   "unexpected additional '.' in number"); }
{NUM}{BL}               { double v = 0;
			  bool ok = true;
			  LX_COLS;
			  if (!lx_fast_number(yytext, lx_trim(yytext, (size_t)yyleng), &v)) {
				errno = 0;
				v = strtod(yytext, NULL);
				ok = isfinite(v) && !(errno == ERANGE && fabs(v) > 1.0);
			  }
			  if (ok)
				lx_push(yyextra, TK_NUM)->u.num = v;
			  else
				lx_error(yyextra, yyextra->tline, yyextra->tcol,
					 "number literal out of range"); }
{WORD}{BL}              { size_t n = lx_trim(yytext, (size_t)yyleng);
			  LX_COLS;
			  if (n > 255)
				lx_error(yyextra, yyextra->tline, yyextra->tcol,
					 "identifier too long (more than 255 characters)");
			  else if (yyextra->discard)
				lx_push(yyextra, TK_WORD);
			  else
				lx_push(yyextra, TK_WORD)->u.name =
					names_intern(yyextra->names, yytext, n); }
\"([^"\\]|\\[^\r\n])*\"  { LX_LINES; lx_string(yyextra, yyextra->text + LX_OFF + 1, (size_t)yyleng - 2); }
\"([^"\\]|\\[^\r\n])*\\[\r\n] { LX_LINES; lx_error(yyextra, yyextra->tline, yyextra->tcol,
				   "unterminated string literal (backslash before the end of the line)"); }
\"([^"\\]|\\[^\r\n])*\\?  { LX_LINES; lx_error(yyextra, yyextra->tline, yyextra->tcol,
				   "unterminated string literal: no closing '\"'"); }
"<="                    { LX_COLS; lx_push(yyextra, TK_LE); }
">="                    { LX_COLS; lx_push(yyextra, TK_GE); }
"!="                    { LX_COLS; lx_push(yyextra, TK_NE); }
"#"                     { LX_COLS; lx_push(yyextra, TK_HASH); }
[{}()\[\]<>,;:?=+\-*/!&|.@$^%'~\\`]{BL} { LX_COLS; lx_push(yyextra, TK_PUNCT)->ch = (uint8_t)yytext[0]; }
.                       { char m[64];
			  LX_LINES;
			  snprintf(m, sizeof m, "illegal character in input (byte 0x%02x)",
				   (unsigned)(unsigned char)yytext[0]);
			  lx_error(yyextra, yyextra->tline, yyextra->tcol, m); }

%%

/* ---- interning ---------------------------------------------------------- */

struct names {
	struct arena *arena;
	struct name **tab;
	size_t cap, n;
};

static unsigned nm_hash(const char *s, size_t n)
{
	unsigned h = 2166136261u;
	size_t i;
	for (i = 0; i < n; i++)
		h = (h ^ (unsigned char)s[i]) * 16777619u;
	return h;
}

struct names *names_new(struct arena *a)
{
	struct names *t = arena_alloc(a, sizeof *t);
	t->arena = a;
	t->cap = 256; /* doubles as it fills: a small scene clears no 32 KiB table */
	t->tab = arena_alloc(a, t->cap * sizeof *t->tab);
	return t;
}

struct name *names_intern(struct names *t, const char *s, size_t n)
{
	unsigned h = nm_hash(s, n);
	struct name *e;
	char *c;
	for (e = t->tab[h & (t->cap - 1)]; e; e = e->next)
		if (e->len == n && memcmp(e->s, s, n) == 0)
			return e;
	if (t->n * 2 > t->cap) {
		size_t nc = t->cap * 2, i;
		struct name **nt = arena_alloc(t->arena, nc * sizeof *nt);
		for (i = 0; i < t->cap; i++) {
			struct name *x = t->tab[i], *nx;
			for (; x; x = nx) {
				unsigned hh = nm_hash(x->s, x->len) & (nc - 1);
				nx = x->next;
				x->next = nt[hh];
				nt[hh] = x;
			}
		}
		t->tab = nt;
		t->cap = nc;
	}
	e = arena_alloc(t->arena, sizeof *e);
	c = arena_alloc(t->arena, n + 1);
	memcpy(c, s, n);
	e->s = c;
	e->len = (uint32_t)n;
	e->kw = kw_lookup(s, n);
	e->next = t->tab[h & (t->cap - 1)];
	t->tab[h & (t->cap - 1)] = e;
	t->n++;
	return e;
}

/* ---- driver ------------------------------------------------------------- */

static void lx_init(struct lexer *L, const char *text, size_t len, unsigned file, int skip_bom,
		    struct arena *a, struct names *names, lex_error_fn err, void *user)
{
	size_t start = 0;
	memset(L, 0, sizeof *L);
	if (skip_bom)
		while (start < len && (unsigned char)text[start] > 127)
			start++;
	L->text = text;
	L->len = len;
	L->rd = start;
	L->file = file;
	L->line = 1;
	L->col = 1;
	L->arena = a;
	L->names = names;
	L->err = err;
	L->user = user;
	L->lim = SIZE_MAX;
}

/* the end of the text: the closing TK_EOF */
static void lx_finish(struct lexer *L)
{
	L->tline = L->line;
	L->tcol = L->col;
	L->lim = SIZE_MAX;
	lx_push(L, TK_EOF);
}

int lex_text(const char *text, size_t len, unsigned file, int skip_bom,
	     struct arena *a, struct names *names, lex_error_fn err, void *user,
	     struct lex_out *out)
{
	struct lexer L;
	yyscan_t sc;
	lx_init(&L, text, len, file, skip_bom, a, names, err, user);
	if (out) {
		L.cap = len / 6 + 64; /* about one token per 6 bytes: avoids most regrowth */
	} else {
		L.discard = true;
		L.cap = 256;
	}
	L.tok = xmalloc(L.cap * sizeof *L.tok);
	if (slxlex_init_extra(&L, &sc) != 0)
		oom_fail();
	slxlex(sc);
	slxlex_destroy(sc);
	lx_finish(&L);
	if (out) {
		out->tok = L.tok;
		out->n = L.n;
	} else {
		free(L.tok);
	}
	return L.nerr;
}

/* ---- the main file, on demand ------------------------------------------- */

#define LX_BATCH 16384 /* tokens lexed per call at least */

struct lex_stream {
	struct lexer L;
	yyscan_t sc;
	bool done;
};

struct lex_stream *lex_stream_open(const char *text, size_t len, unsigned file, int skip_bom,
				   struct arena *a, struct names *names)
{
	struct lex_stream *s;
	/* every token but the last TK_EOF and an unterminated comment's error
	 * consumes at least one byte */
	struct tokwin *w = tokwin_new(len + 2);
	if (!w)
		return NULL;
	s = xmalloc(sizeof *s);
	lx_init(&s->L, text, len, file, skip_bom, a, names, NULL, NULL);
	s->L.win = w;
	s->L.tok = tokwin_base(w);
	s->done = false;
	if (slxlex_init_extra(&s->L, &s->sc) != 0)
		oom_fail();
	return s;
}

size_t lex_stream_more(struct lex_stream *s, size_t need, size_t keep)
{
	struct lexer *L = &s->L;
	if (s->done)
		return L->n;
	L->keep = keep;
	L->lim = need > L->n + LX_BATCH ? need : L->n + LX_BATCH;
	if (slxlex(s->sc) == 0) {
		slxlex_destroy(s->sc);
		lx_finish(L);
		s->done = true;
	}
	return L->n;
}

void lex_stream_drop(struct lex_stream *s, size_t from, size_t to)
{
	tokwin_drop(s->L.win, from, to);
}

struct token *lex_stream_tokens(const struct lex_stream *s)
{
	return s->L.tok;
}

bool lex_stream_done(const struct lex_stream *s)
{
	return s->done;
}

int lex_stream_errors(const struct lex_stream *s)
{
	return s->L.nerr;
}

void lex_stream_close(struct lex_stream *s)
{
	if (!s)
		return;
	if (!s->done)
		slxlex_destroy(s->sc);
	tokwin_free(s->L.win);
	free(s);
}

static void lex_fatal(const char *msg)
{
	if (!strstr(msg, "memory"))
		fprintf(stderr, "strahl: error: scanner failure: %s\n", msg);
	oom_fail();
}
