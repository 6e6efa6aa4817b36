/* ini.c - POV-Ray 3.7's INI files: "Key=Value" lines (spaces around '='
 * and a quoted value allowed), switches ("+W160 -GA", several on a line),
 * comments from ';' (and lines starting with "//"), "[Section]" headers:
 * the lines before the first header always apply, a section's only when
 * it is selected (scene.ini[Low], case-insensitive); a line naming another
 * INI file reads it there.  Later settings override earlier ones; an
 * unknown key is a warning with file:line. */
#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "app/app.h"
#include "util/arena.h"

bool ini_is_arg(const char *a)
{
	const char *br = strchr(a, '[');
	size_t n = br ? (size_t)(br - a) : strlen(a);
	if (br && a[strlen(a) - 1] != ']')
		return false;
	return n > 4 && strncasecmp(a + n - 4, ".ini", 4) == 0;
}

static char *trim(char *s)
{
	while (isspace((unsigned char)*s))
		s++;
	char *e = s + strlen(s);
	while (e > s && isspace((unsigned char)e[-1]))
		*--e = 0;
	return s;
}

/* Drop a comment: ';' outside quotes. */
static void strip_comment(char *s)
{
	bool q = false;
	for (char *p = s; *p; p++) {
		if (*p == '"')
			q = !q;
		else if (*p == ';' && !q) {
			*p = 0;
			return;
		}
	}
}

static char *unquote(char *v)
{
	size_t n = strlen(v);
	if (n >= 2 && v[0] == '"' && v[n - 1] == '"') {
		v[n - 1] = 0;
		return v + 1;
	}
	return v;
}

static int ini_line(struct job *j, char *s, const struct origin *w)
{
	if (s[0] == '+' || s[0] == '-') {
		/* switches, blank-separated */
		char *save = NULL;
		for (char *t = strtok_r(s, " \t", &save); t; t = strtok_r(NULL, " \t", &save)) {
			struct origin ws = *w;
			ws.text = t;
			int rc = args_pov_switch(j, t, &ws);
			if (rc)
				return rc;
		}
		return 0;
	}
	char *eq = strchr(s, '=');
	if (eq) {
		*eq = 0;
		char *key = trim(s), *val = unquote(trim(eq + 1));
		return args_pov_key(j, key, val, w);
	}
	s = unquote(s);
	if (ini_is_arg(s))
		return ini_read(j, s, w);
	/* a bare name: the scene file, as on the command line */
	j->input = s;
	return 0;
}

static char *slurp(const char *path, size_t *len)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	size_t cap = 4096, n = 0;
	char *buf = xmalloc(cap);
	size_t got;
	while ((got = fread(buf + n, 1, cap - n - 1, f)) > 0) {
		n += got;
		if (n + 1 == cap)
			buf = xrealloc(buf, cap *= 2);
	}
	fclose(f);
	buf[n] = 0;
	*len = n;
	return buf;
}

int ini_read(struct job *j, const char *arg, const struct origin *from)
{
	char *path = own(NULL, xstrdup(arg)), *section = NULL;
	char *br = strchr(path, '[');
	if (br && ini_is_arg(arg)) {
		*br = 0;
		section = br + 1;
		section[strlen(section) - 1] = 0;
	}
	if (j->ini_depth >= 10) {
		fprintf(stderr, "%s: error: INI files nested more than 10 deep at '%s'\n", progname, path);
		return EXIT_USAGE;
	}
	size_t len;
	char *text = slurp(path, &len);
	if (!text) {
		if (from && from->file)
			fprintf(stderr, "%s:%u: error: cannot read the INI file '%s': %s\n", from->file, from->line,
				path, strerror(errno));
		else
			fprintf(stderr, "%s: error: cannot read the INI file '%s': %s\n", progname, path, strerror(errno));
		return EXIT_IO;
	}
	own(NULL, text);
	j->ini_depth++;
	bool active = true, found = section == NULL;
	unsigned line = 0;
	int rc = 0;
	for (char *p = text; p && *p && !rc;) {
		char *nl = strchr(p, '\n');
		if (nl)
			*nl = 0;
		line++;
		char *raw = p;
		p = nl ? nl + 1 : NULL;
		size_t rl = strlen(raw);
		if (rl && raw[rl - 1] == '\r')
			raw[rl - 1] = 0;
		char *orig = own(NULL, xstrdup(trim(raw)));
		strip_comment(raw);
		char *s = trim(raw);
		if (!*s || strncmp(s, "//", 2) == 0)
			continue;
		if (s[0] == '[') {
			char *e = strchr(s, ']');
			if (e)
				*e = 0;
			active = section && strcasecmp(trim(s + 1), section) == 0;
			found = found || active;
			continue;
		}
		if (!active)
			continue;
		struct origin w = { path, line, orig };
		rc = ini_line(j, s, &w);
	}
	j->ini_depth--;
	if (!rc && !found) {
		fprintf(stderr, "%s: error: the INI file '%s' has no section [%s]\n", progname, path, section);
		rc = EXIT_USAGE;
	}
	return rc;
}

static bool exists(const char *p)
{
	struct stat st;
	return stat(p, &st) == 0;
}

int ini_read_default(struct job *j)
{
	const char *env = getenv("POVINI");
	if (env && *env) {
		if (!exists(env)) {
			app_warning("POVINI names '%s', which cannot be read; no default INI file read", env);
			return 0;
		}
		return ini_read(j, env, NULL);
	}
	if (exists("povray.ini"))
		return ini_read(j, "povray.ini", NULL);
	const char *home = getenv("HOME");
	if (home && *home) {
		char *p = own(NULL, xmalloc(strlen(home) + 32));
		sprintf(p, "%s/.povray/3.7/povray.ini", home);
		if (exists(p))
			return ini_read(j, p, NULL);
	}
	return 0;
}
