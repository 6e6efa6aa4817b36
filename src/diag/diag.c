/* diag.c - gcc-style diagnostics with source line and caret. */
#include "diag/diag.h"

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

/* The line table of text: LF, CR, CRLF and LFCR each end one line (the
 * scanner's rules).  Built once per file (at most 4 kept). */
static const struct diag_lines *line_table(struct diag *d, const char *t, size_t len)
{
	struct diag_lines *e;
	size_t i, cap = 64, n = 0;
	unsigned k;
	for (k = 0; k < sizeof d->lines / sizeof *d->lines; k++)
		if (d->lines[k].start && d->lines[k].text == t && d->lines[k].len == len)
			return &d->lines[k];
	e = &d->lines[d->lines_next++ % (sizeof d->lines / sizeof *d->lines)];
	free(e->start);
	e->start = NULL;
	{
		size_t *st = malloc(cap * sizeof *st);
		if (!st)
			return NULL;
		st[n++] = 0;
		for (i = 0; i < len;) {
			char c = t[i++];
			if (c != '\n' && c != '\r')
				continue;
			if (i < len && (t[i] == '\n' || t[i] == '\r') && t[i] != c)
				i++;
			if (n == cap) {
				size_t *ns = realloc(st, cap * 2 * sizeof *st);
				if (!ns) {
					free(st);
					return NULL;
				}
				st = ns;
				cap *= 2;
			}
			st[n++] = i;
		}
		e->start = st;
	}
	e->text = t;
	e->len = len;
	e->n = n;
	return e;
}

/* Find line `line` (1-based) of t; *n: its length. */
static const char *find_line(struct diag *d, const char *t, size_t len, unsigned line, size_t *n)
{
	const struct diag_lines *e = line_table(d, t, len);
	size_t s, end;
	if (!e || line == 0 || line > e->n)
		return NULL;
	s = e->start[line - 1];
	end = line < e->n ? e->start[line] : len;
	while (end > s && (t[end - 1] == '\n' || t[end - 1] == '\r'))
		end--;
	*n = end - s;
	return t + s;
}

void diag_release(struct diag *d)
{
	unsigned k;
	for (k = 0; k < sizeof d->lines / sizeof *d->lines; k++) {
		free(d->lines[k].start);
		d->lines[k].start = NULL;
	}
}

void diag_vmsg(struct diag *d, enum diag_level lv, struct src_loc loc, const char *fmt, va_list ap)
{
	static const char *const word[] = { "error", "warning", "note" };
	static const char *const col[] = { "\033[1;31m", "\033[1;35m", "\033[1;36m" };
	const struct diag_file *f = NULL;
	FILE *out = d->out ? d->out : stderr, *o;
	char *buf = NULL;
	size_t nbuf = 0;
	if (d->before && d->before(d->user))
		return;
	/* the message is made whole, then written at once: stderr is
	 * unbuffered, and a caret line was a write per column */
	o = open_memstream(&buf, &nbuf);
	if (!o)
		o = out;
	if (lv == DIAG_ERROR)
		d->nerrors++;
	else if (lv == DIAG_WARNING)
		d->nwarnings++;
	if (lv != DIAG_NOTE) {
		d->last_file = loc.file;
		d->last_line = loc.line;
		d->last_col = loc.col;
	}
	if (loc.line && d->file)
		f = d->file(d->user, loc.file);
	if (d->colour)
		fputs("\033[1m", o);
	if (f)
		fprintf(o, "%s:%u:%u: ", f->name, loc.line, loc.col);
	else
		fputs("strahl: ", o);
	if (d->colour)
		fprintf(o, "%s%s:\033[0m ", col[lv], word[lv]);
	else
		fprintf(o, "%s: ", word[lv]);
	vfprintf(o, fmt, ap);
	fputc('\n', o);
	if (f && f->text && !(lv == DIAG_NOTE && d->last_file == loc.file && d->last_line == loc.line &&
			       d->last_col == loc.col)) {
		size_t n = 0, i;
		const char *s = find_line(d, f->text, f->len, loc.line, &n);
		if (s) {
			size_t from = 0, c = loc.col ? loc.col - 1 : 0;
			const char *dots = "";
			if (n > 160) {
				/* a window of a very long line around the column */
				from = c > 80 ? c - 80 : 0;
				if (from > n)
					from = n;
				if (n - from > 160)
					n = from + 160;
				if (from)
					dots = "...";
			}
			fprintf(o, "%5u | %s", loc.line, dots);
			fwrite(s + from, 1, n - from, o);
			fprintf(o, "\n      | %s", from ? "   " : "");
			for (i = from; i < c && i < n; i++)
				fputc(s[i] == '\t' ? '\t' : ' ', o);
			if (d->colour)
				fprintf(o, "%s^\033[0m\n", col[lv]);
			else
				fputs("^\n", o);
		}
	}
	if (o != out) {
		if (fclose(o) == 0)
			fwrite(buf, 1, nbuf, out);
		free(buf);
	}
}

void diag_msg(struct diag *d, enum diag_level lv, struct src_loc loc, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	diag_vmsg(d, lv, loc, fmt, ap);
	va_end(ap);
}

int diag_edit_distance(const char *a, const char *b, int cap)
{
	size_t la = strlen(a), lb = strlen(b), i, j;
	int row[256];
	if (la > 250 || lb > 250)
		return cap + 1;
	if ((la > lb ? la - lb : lb - la) > (size_t)cap)
		return cap + 1;
	for (j = 0; j <= lb; j++)
		row[j] = (int)j;
	for (i = 1; i <= la; i++) {
		int prev = row[0], best;
		row[0] = (int)i;
		best = row[0];
		for (j = 1; j <= lb; j++) {
			int cur = row[j];
			int v = prev + (a[i - 1] != b[j - 1]);
			if (row[j] + 1 < v)
				v = row[j] + 1;
			if (row[j - 1] + 1 < v)
				v = row[j - 1] + 1;
			row[j] = v;
			prev = cur;
			if (v < best)
				best = v;
		}
		if (best > cap)
			return cap + 1;
	}
	return row[lb] > cap ? cap + 1 : row[lb];
}
