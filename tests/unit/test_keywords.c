/* test_keywords.c - the KEYWORDS section of strahl-scene(5) checked against
 * the compiler.  The section sorts every reserved word of POV-Ray 3.7's
 * lexer into supported, supported with differences, ignored with a
 * warning, reserved without a meaning, and refused (grouped under the feature the error names);
 * tests/unit/keywords.tsv holds a small scene that uses each word.  The
 * test fails when a word is missing from either, when the lexer knows a
 * word the list does not, and when the compiler's verdict on a word's scene
 * is not what the man page says:
 *   supported    compiles, with no warning but the harmless ones;
 *   differences  compiles (its warnings are the differences);
 *   ignored      compiles, with a warning that strahl does not model it;
 *   reserved     refused as a name, as POV-Ray refuses it;
 *   refused      fails with "'FEATURE' ... is not supported", FEATURE the
 *                group's name. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "app/objquery.h"
#include "app/imgload.h"
#include "front/feature_list.h"
#include "front/keywords.h"
#include "strahl/compile.h"

enum status { ST_NONE, ST_SUPPORTED, ST_DIFFERS, ST_IGNORED, ST_RESERVED, ST_REFUSED };

struct word {
	char name[40];
	enum status st;
	char group[64]; /* ST_REFUSED: the feature the error names */
	char *scene;    /* from keywords.tsv */
	char want[64];  /* keywords.tsv's third column: the refusal it expects */
};

static struct word words[600];
static int nwords;

static struct word *find(const char *name)
{
	int i;
	for (i = 0; i < nwords; i++)
		if (strcmp(words[i].name, name) == 0)
			return &words[i];
	return NULL;
}

static struct word *add(const char *name)
{
	struct word *w = find(name);
	if (w)
		return w;
	assert_true(nwords < (int)(sizeof words / sizeof words[0]));
	w = &words[nwords++];
	memset(w, 0, sizeof *w);
	assert_true(strlen(name) < sizeof w->name);
	strcpy(w->name, name);
	return w;
}

/* the words of a roff text line: runs of [a-z0-9_#], roff escapes and
 * macro names skipped */
static void line_words(const char *s, void (*fn)(const char *, void *), void *arg)
{
	char buf[64];
	size_t n;
	if (s[0] == '.') { /* a macro: skip its name */
		while (*s && *s != ' ')
			s++;
	}
	while (*s) {
		if (*s == '\\' && s[1]) { /* an escape such as \- or \(dq */
			s += s[1] == '(' && s[2] && s[3] ? 4 : 2;
			continue;
		}
		n = 0;
		while ((*s >= 'a' && *s <= 'z') || (*s >= '0' && *s <= '9') || *s == '_' || *s == '#') {
			if (n + 1 < sizeof buf)
				buf[n++] = *s;
			s++;
		}
		if (n) {
			buf[n] = 0;
			fn(buf, arg);
		} else {
			s++;
		}
	}
}

struct ctx {
	enum status st;
	char group[64];
};

static void put_word(const char *name, void *arg)
{
	const struct ctx *c = arg;
	struct word *w;
	w = add(name);
	if (w->st != ST_NONE)
		fail_msg("strahl-scene(5): '%s' is listed twice", name);
	w->st = c->st;
	strcpy(w->group, c->group);
}

/* the group name of a refused feature: the text of its .B line */
static void group_name(const char *line, char *out, size_t cap)
{
	size_t n = 0;
	line += 2; /* ".B" */
	while (*line == ' ')
		line++;
	for (; *line && *line != '\n' && n + 1 < cap; line++) {
		if (*line == '"')
			continue;
		if (line[0] == '\\' && line[1] == '-') {
			out[n++] = '-';
			line++;
			continue;
		}
		out[n++] = *line;
	}
	out[n] = 0;
}

/* The KEYWORDS section: word lists stand between .na and .ad; under
 * "Supported with differences" each .TP is followed by a .B line of words;
 * under "Refused" each .TP by the .B line of a feature, then (with) a list
 * of the words that belong to it. */
static void read_man(void)
{
	FILE *f = fopen("man/strahl-scene.5", "r");
	char line[1024];
	bool in = false, after_tp = false, list = false;
	struct ctx c = { ST_NONE, "" };
	assert_non_null(f);
	while (fgets(line, sizeof line, f)) {
		line[strcspn(line, "\n")] = 0;
		if (strncmp(line, ".SH", 3) == 0) {
			in = strcmp(line, ".SH KEYWORDS") == 0;
			c.st = ST_NONE;
			continue;
		}
		if (!in)
			continue;
		if (strncmp(line, ".SS", 3) == 0) {
			c.st = strstr(line, "differences") ? ST_DIFFERS
			     : strstr(line, "Ignored")    ? ST_IGNORED
			     : strstr(line, "Reserved")   ? ST_RESERVED
			     : strstr(line, "Refused")    ? ST_REFUSED
			     : strstr(line, "Supported")  ? ST_SUPPORTED : ST_NONE;
			c.group[0] = 0;
			continue;
		}
		if (strncmp(line, ".na", 3) == 0 || strncmp(line, ".ad", 3) == 0) {
			list = line[1] == 'n';
			continue;
		}
		if (strncmp(line, ".TP", 3) == 0) {
			after_tp = true;
			continue;
		}
		if (c.st == ST_NONE)
			continue;
		if (after_tp) {
			after_tp = false;
			if (c.st == ST_DIFFERS) {
				line_words(line, put_word, &c);
			} else if (c.st == ST_REFUSED) {
				assert_true(strncmp(line, ".B ", 3) == 0);
				group_name(line, c.group, sizeof c.group);
				/* the feature's name is a word when it is one keyword */
				if (strspn(c.group, "abcdefghijklmnopqrstuvwxyz0123456789_#") == strlen(c.group))
					put_word(c.group[0] == '#' ? c.group + 1 : c.group, &c);
			}
			continue;
		}
		if (list)
			line_words(line, put_word, &c);
	}
	fclose(f);
}

static char *unescape(const char *s)
{
	char *out = malloc(strlen(s) + 1), *o = out;
	assert_non_null(out);
	for (; *s; s++) {
		if (s[0] == '\\' && s[1] == 'n') {
			*o++ = '\n';
			s++;
		} else {
			*o++ = *s;
		}
	}
	*o = 0;
	return out;
}

static void read_tsv(void)
{
	FILE *f = fopen("tests/unit/keywords.tsv", "r");
	char line[2048];
	assert_non_null(f);
	while (fgets(line, sizeof line, f)) {
		char *tab, *tab2;
		struct word *w;
		line[strcspn(line, "\n")] = 0;
		if (!line[0] || line[0] == '#')
			continue;
		tab = strchr(line, '\t');
		assert_non_null(tab);
		*tab = 0;
		tab2 = strchr(tab + 1, '\t');
		if (tab2)
			*tab2 = 0;
		w = add(line);
		if (w->scene)
			fail_msg("keywords.tsv: '%s' twice", line);
		w->scene = unescape(tab + 1);
		if (tab2)
			snprintf(w->want, sizeof w->want, "%s", tab2 + 1);
	}
	fclose(f);
}

static int setup(void **state)
{
	(void)state;
	nwords = 0;
	read_man();
	read_tsv();
	return 0;
}

static int teardown(void **state)
{
	int i;
	(void)state;
	for (i = 0; i < nwords; i++)
		free(words[i].scene);
	return 0;
}

static void keywords__man_page_and_tsv__list_the_same_words(void **state)
{
	int i, bad = 0;
	(void)state;
	for (i = 0; i < nwords; i++) {
		if (words[i].st == ST_NONE) {
			print_error("'%s' is in keywords.tsv but not in strahl-scene(5)'s KEYWORDS\n", words[i].name);
			bad++;
		}
		if (!words[i].scene) {
			print_error("'%s' is in strahl-scene(5) but has no scene in keywords.tsv\n", words[i].name);
			bad++;
		}
	}
	assert_int_equal(bad, 0);
	assert_true(nwords >= KW_COUNT);
}

static void keywords__lexer__every_keyword_is_listed(void **state)
{
	int k, bad = 0;
	(void)state;
	for (k = 0; k < KW_COUNT; k++)
		if (!find(kw_name(k))) {
			print_error("the lexer's keyword '%s' is not in strahl-scene(5)\n", kw_name(k));
			bad++;
		}
	assert_int_equal(bad, 0);
}

/* modelled as a normal pattern (a word that is also a pigment pattern) */
static int normal_modelled(const char *kw)
{
#define NORMAL_(k, kind, modelled) if (strcmp(kw, #k) == 0) return modelled;
	NORMAL_FEATURES(NORMAL_)
#undef NORMAL_
	return 0;
}

/* the feature table's "modelled" agrees with the man page (a word strahl
 * models in any of its meanings counts as modelled) */
static void keywords__feature_table__agrees_with_the_man_page(void **state)
{
	int bad = 0;
	struct word *w;
	(void)state;
#define CHECK_(kw, kind, modelled)                                                                  \
	w = find(#kw);                                                                               \
	if (!w || ((modelled) || normal_modelled(#kw)) != (w->st == ST_SUPPORTED || w->st == ST_DIFFERS)) { \
		print_error("feature_list.h says '%s' is %smodelled; strahl-scene(5) disagrees\n", #kw, \
			    (modelled) ? "" : "not ");                                               \
		bad++;                                                                               \
	}
	FEATURES(CHECK_)
#undef CHECK_
	assert_int_equal(bad, 0);
}

/* warnings that say nothing about the word itself */
static bool harmless(const char *line)
{
	return strstr(line, "no objects in the scene") || strstr(line, "assumed_gamma not specified") ||
	       strstr(line, "#warning") || strstr(line, "note:");
}

static bool compile_text(const char *text, char **diag)
{
	struct compile_opts co;
	struct compile_result r;
	size_t len = 0;
	FILE *d;
	bool ok;
	struct objquery oq;
	compile_opts_default(&co);
	co.path = "kw.scene";
	co.text = text;
	co.load_image = app_load_image; /* the scenes read tests/scenes/images */
	co.limits.max_errors = 5;
	co.allow_write = true; /* the #write scenes write build/kw_out.txt */
	objquery_install(&oq, &co); /* trace, inside, min_extent ... as strahl has them */
	*diag = NULL;
	d = open_memstream(diag, &len);
	assert_non_null(d);
	co.diag = d;
	ok = strahl_compile(&co, &r);
	objquery_release(&oq, &co);
	fclose(d);
	compile_result_release(&r);
	return ok;
}

static int check_word(const struct word *w)
{
	char *diag, *line, *save = NULL;
	bool ok = compile_text(w->scene, &diag);
	int bad = 0;
	char quoted[80];
	switch (w->st) {
	case ST_SUPPORTED:
		if (!ok)
			bad = 1;
		for (line = strtok_r(diag, "\n", &save); ok && line; line = strtok_r(NULL, "\n", &save))
			if (strstr(line, "warning:") && !harmless(line))
				bad = 1;
		break;
	case ST_DIFFERS:
		bad = !ok;
		break;
	case ST_IGNORED: /* compiles, with a warning that says so */
		bad = !ok || !strstr(diag, "not modelled");
		break;
	case ST_RESERVED:
		snprintf(quoted, sizeof quoted, "keyword '%s'", w->name);
		bad = ok || !strstr(diag, quoted);
		break;
	case ST_REFUSED:
		snprintf(quoted, sizeof quoted, "'%s'", w->group);
		bad = ok || !strstr(diag, "not supported") || !strstr(diag, quoted);
		if (w->want[0] && strcmp(w->want, w->group) != 0 &&
		    !(w->group[0] == '#' && strcmp(w->want, w->group + 1) == 0))
			bad = 1;
		break;
	default:
		bad = 1;
	}
	if (bad) {
		print_error("'%s' (%s%s): the compiler said %s:\n%s\n---\n%s\n", w->name,
			    w->st == ST_SUPPORTED ? "supported" : w->st == ST_DIFFERS ? "differences"
			    : w->st == ST_IGNORED ? "ignored" : w->st == ST_RESERVED ? "reserved" : "refused as ",
			    w->st == ST_REFUSED ? w->group : "", ok ? "ok" : "error",
			    w->scene, diag ? diag : "");
	}
	free(diag);
	return bad;
}

static void keywords__compiler__agrees_with_each_entry(void **state)
{
	int i, bad = 0;
	(void)state;
	for (i = 0; i < nwords; i++)
		if (words[i].scene && words[i].st != ST_NONE)
			bad += check_word(&words[i]);
	assert_int_equal(bad, 0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(keywords__man_page_and_tsv__list_the_same_words),
		cmocka_unit_test(keywords__lexer__every_keyword_is_listed),
		cmocka_unit_test(keywords__feature_table__agrees_with_the_man_page),
		cmocka_unit_test(keywords__compiler__agrees_with_each_entry),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
