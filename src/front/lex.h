/* lex.h - the scanner: one source text becomes one array of raw tokens.
 *
 * Every file is lexed exactly once (grammar/scene.l, flex, reentrant); loops
 * replay ranges of the stored array, macros copies of their bodies.  An
 * included file is lexed whole; the main file on demand, into a window
 * (lex_stream_*) whose tokens the parser can no longer go back to are
 * dropped.  Identifiers are interned so that the token stream can find
 * their bindings in O(1).
 */
#ifndef STRAHL_FRONT_LEX_H
#define STRAHL_FRONT_LEX_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "eval/value.h"

struct arena;
struct binding;

enum tok_kind {
	TK_EOF,
	TK_NUM,    /* u.num */
	TK_STR,    /* u.str: raw text, \" already reduced, other escapes kept */
	TK_WORD,   /* u.name; keyword when u.name->kw >= 0 */
	TK_PUNCT,  /* ch: one of { } ( ) [ ] < > , ; : ? = + - * / ! & | . and junk */
	TK_LE, TK_GE, TK_NE,
	TK_HASH,
	TK_ERROR   /* the lexer has reported it */
};

/* An interned identifier or keyword.  bind is the innermost visible binding
 * (shallow binding: scopes push and pop entries here). */
struct name {
	const char *s;
	uint32_t len;
	int kw;               /* enum keyword or KW_NONE */
	struct binding *bind; /* newest visible binding, NULL when unbound */
	struct name *next;    /* hash chain */
};

/* 24 bytes: the file index is 32 bits wide (any number of include files
 * gets its own index; add_file refuses the 2^32nd) */
struct token {
	uint8_t kind;
	uint8_t ch;
	uint16_t spare;
	uint32_t line;
	uint32_t col;
	uint32_t file;
	union {
		double num;
		struct name *name;
		struct lstr *str;
	} u;
};

/* Interning table shared by every file of one compilation. */
struct names;
struct names *names_new(struct arena *a);
struct name *names_intern(struct names *t, const char *s, size_t n);

/* Lexical errors go through this callback (located at file/line/col); a
 * nonzero return stops the scan there (too many errors). */
typedef int (*lex_error_fn)(void *user, unsigned file, unsigned line, unsigned col,
			    const char *msg);

struct lex_out {
	struct token *tok; /* ends with one TK_EOF; xmalloc'd, owner frees */
	size_t n;
};

/* Lex text[0..len) of file number file.  skip_bom: skip leading bytes > 127
 * (main file only).  Returns the number of lexical errors.  out == NULL:
 * only report the errors (the tokens are not kept). */
int lex_text(const char *text, size_t len, unsigned file, int skip_bom,
	     struct arena *a, struct names *names, lex_error_fn err, void *user,
	     struct lex_out *out);

/* The same tokens, lexed on demand, without reporting errors (TK_ERROR
 * tokens are made as lex_text makes them; lex_text(..., NULL) reports
 * them).  Token i lies at lex_stream_tokens(s)[i] for the whole
 * compilation, once lexed and until it drops below a keep mark; a token's
 * address is never reused.  NULL when the address space is not there. */
struct lex_stream;
struct lex_stream *lex_stream_open(const char *text, size_t len, unsigned file, int skip_bom,
				   struct arena *a, struct names *names);
/* Lex on until at least need tokens exist or the TK_EOF is made; tokens
 * below keep may be dropped.  Returns the number of tokens made. */
size_t lex_stream_more(struct lex_stream *s, size_t need, size_t keep);
/* Tokens [from, to) will not be read again: their memory may go. */
void lex_stream_drop(struct lex_stream *s, size_t from, size_t to);
struct token *lex_stream_tokens(const struct lex_stream *s);
bool lex_stream_done(const struct lex_stream *s);
int lex_stream_errors(const struct lex_stream *s);
void lex_stream_close(struct lex_stream *s);

/* tokwin.c: the address space of a stream's tokens (maxtok at most) */
struct tokwin;
struct tokwin *tokwin_new(size_t maxtok);
struct token *tokwin_base(const struct tokwin *w);
size_t tokwin_grow(struct tokwin *w, size_t keep);
void tokwin_drop(struct tokwin *w, size_t from, size_t to);
void tokwin_free(struct tokwin *w);
/* the text of the open file fd, len bytes, mapped instead of read, a NUL
 * after it (NULL: it cannot be); lex_unmap_text gives it back */
char *lex_map_text(int fd, size_t len);
void lex_unmap_text(char *text, size_t len);

#endif
