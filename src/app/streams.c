/* streams.c - POV-Ray's console streams (+GD +GF +GR +GS +GW, +GA for all):
 * each shown on standard error or not, and each optionally appended to a
 * file.  #debug text is the debug stream, errors the fatal stream,
 * warnings the warning stream, the progress line the render stream and
 * the closing summary the statistics stream. */
#include <stdio.h>
#include <string.h>

#include "app/app.h"

void streams_default(struct stream_set *s)
{
	memset(s, 0, sizeof *s);
	for (int i = 0; i < NSTREAMS; i++)
		s->console[i] = true;
}

void stream_write(const struct stream_set *s, enum stream_id id, const char *text, size_t len)
{
	if (!len)
		return;
	if (s->console[id]) {
		fwrite(text, 1, len, stderr);
		fflush(stderr);
	}
	if (s->file[id]) {
		FILE *f = fopen(s->file[id], "a");
		if (!f) {
			app_warning("cannot append to the stream file '%s'", s->file[id]);
			return;
		}
		fwrite(text, 1, len, f);
		fclose(f);
	}
}

void streams_start(const struct stream_set *s)
{
	for (int i = 0; i < NSTREAMS; i++) {
		bool first = true;
		for (int k = 0; k < i; k++)
			if (s->file[k] && s->file[i] && strcmp(s->file[k], s->file[i]) == 0)
				first = false;
		if (s->file[i] && first) {
			FILE *f = fopen(s->file[i], "w");
			if (f)
				fclose(f);
			else
				app_warning("cannot write the stream file '%s'", s->file[i]);
		}
	}
}

bool streams_capture(const struct stream_set *s)
{
	for (int i = 0; i < NSTREAMS; i++)
		if (s->file[i] || (!s->console[i] && i != STREAM_RENDER && i != STREAM_STATS))
			return true;
	return false;
}

/* A message starts at a line that is not a quoted source line or caret
 * ("  12 | ...", "     | ^") and holds ": error: " or ": warning: " (or
 * ": note: ", which stays with the message before it). */
static int line_kind(const char *p, size_t n)
{
	size_t i = 0;
	while (i < n && p[i] == ' ')
		i++;
	while (i < n && p[i] >= '0' && p[i] <= '9')
		i++;
	if (i < n && (p[i] == '|' || (p[i] == ' ' && i + 1 < n && p[i + 1] == '|')))
		return 0;
	char line[1024];
	snprintf(line, sizeof line, "%.*s", (int)(n < sizeof line ? n : sizeof line - 1), p);
	if (strstr(line, ": error: ") || strstr(line, "error: ") == line)
		return 1;
	if (strstr(line, ": warning: "))
		return 2;
	return 0;
}

void stream_diagnostics(const struct stream_set *s, const char *text, size_t len)
{
	const char *p = text, *end = text + len, *start = text;
	enum stream_id cur = STREAM_FATAL;
	while (p < end) {
		const char *nl = memchr(p, '\n', (size_t)(end - p));
		size_t ll = nl ? (size_t)(nl - p) + 1 : (size_t)(end - p);
		int k = line_kind(p, ll);
		if (k && p > start) {
			stream_write(s, cur, start, (size_t)(p - start));
			start = p;
		}
		if (k)
			cur = k == 1 ? STREAM_FATAL : STREAM_WARNING;
		p += ll;
	}
	stream_write(s, cur, start, (size_t)(end - start));
}
