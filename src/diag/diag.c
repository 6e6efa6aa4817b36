/* diag.c - gcc-style diagnostics with source line and caret. */
#include "diag/diag.h"

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

/* Find line `line` (1-based) with the scanner's rules: LF, CR, CRLF and LFCR
 * each end one line. */
static const char *find_line(const char *t, size_t len, unsigned line, size_t *n)
{
	size_t i = 0;
	unsigned l = 1;
	while (l < line && i < len) {
		char c = t[i++];
		if (c == '\n' || c == '\r') {
			if (i < len && (t[i] == '\n' || t[i] == '\r') && t[i] != c)
				i++;
			l++;
		}
	}
	if (l != line)
		return NULL;
	{
		size_t j = i;
		while (j < len && t[j] != '\n' && t[j] != '\r')
			j++;
		*n = j - i;
	}
	return t + i;
}

void diag_vmsg(struct diag *d, enum diag_level lv, struct src_loc loc, const char *fmt, va_list ap)
{
	static const char *const word[] = { "error", "warning", "note" };
	static const char *const col[] = { "\033[1;31m", "\033[1;35m", "\033[1;36m" };
	const struct diag_file *f = NULL;
	FILE *o = d->out ? d->out : stderr;
	if (d->before && d->before(d->user))
		return;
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
		const char *s = find_line(f->text, f->len, loc.line, &n);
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
