/* diag.h - diagnostics in gcc's form: "file:line:col: error: message", the
 * source line and a caret under the column, then notes. */
#ifndef STRAHL_DIAG_DIAG_H
#define STRAHL_DIAG_DIAG_H

#include <stdbool.h>
#include <stddef.h>
#include <stdarg.h>
#include <stdio.h>

#include "util/srcloc.h"

enum diag_level { DIAG_ERROR, DIAG_WARNING, DIAG_NOTE };

struct diag_file {
	const char *name; /* as printed */
	const char *text; /* may be NULL (no source line shown) */
	size_t len;
};

struct diag {
	FILE *out;
	bool colour;
	int nerrors, nwarnings;
	/* file table, indexed by src_loc.file */
	const struct diag_file *(*file)(void *user, unsigned idx);
	void *user;
	/* run before each message; nonzero: the message is dropped */
	bool (*before)(void *user);
	unsigned last_file, last_line, last_col; /* of the last error or warning */
	/* where each line starts, for the files messages were about (diag.c):
	 * a message costs its line, not the text before it */
	struct diag_lines {
		const char *text;
		size_t len;
		size_t *start; /* start[i]: offset of line i + 1 */
		size_t n;
	} lines[4];
	unsigned lines_next;
};

/* Free the line tables (the diag itself is the caller's). */
void diag_release(struct diag *d);

/* Print one diagnostic.  loc.line == 0 means "no location" (no prefix
 * beyond "strahl:"). */
void diag_vmsg(struct diag *d, enum diag_level lv, struct src_loc loc, const char *fmt, va_list ap);
#if defined(__GNUC__)
__attribute__((format(printf, 4, 5)))
#endif
void diag_msg(struct diag *d, enum diag_level lv, struct src_loc loc, const char *fmt, ...);

/* Levenshtein distance, capped: returns cap+1 when it is larger. */
int diag_edit_distance(const char *a, const char *b, int cap);

#endif
