/* source.c - source files: reading and mapping them, lexing the main file on
 * demand into a token window, #include (search path, dependencies). */
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <fcntl.h>
#include <unistd.h>

#include "front/parse_int.h"

#define MAP_MIN ((size_t)1 << 20)

#define STREAM_SLACK 64

static int lex_err_cb(void *user, unsigned file, unsigned line, unsigned col, const char *msg)
{
	struct front *F = user;
	struct src_loc l;
	stream_settle(F); /* the main file's errors come first */
	if (F->err.stop)
		return 1;
	l.file = file;
	l.line = line;
	l.col = col;
	diag_msg(&F->err.diag, DIAG_ERROR, l, "%s", msg);
	check_error_limit(F);
	return F->err.stop;
}

bool read_all(const char *path, char **text, size_t *len, bool *mapped)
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

void src_free(struct srcfile *f)
{
	if (f->mapped)
		lex_unmap_text(f->text, f->len);
	else
		free(f->text);
	free(f->tok);
}

unsigned add_file(struct front *F, const char *path, char *text, size_t len, bool mapped, bool main_file)
{
	unsigned idx;
	struct lex_out lo;
	if (F->src.nfiles == F->src.capfiles) {
		F->src.capfiles = F->src.capfiles ? F->src.capfiles * 2 : 16;
		F->src.files = xrealloc(F->src.files, F->src.capfiles * sizeof *F->src.files);
		F->src.dfiles = xrealloc(F->src.dfiles, F->src.capfiles * sizeof *F->src.dfiles);
	}
	idx = (unsigned)F->src.nfiles++;
	F->src.files[idx].path = arena_strdup(F->arena, path);
	F->src.files[idx].text = text;
	F->src.files[idx].len = len;
	F->src.files[idx].mapped = mapped;
	F->src.dfiles[idx].name = F->src.files[idx].path;
	F->src.dfiles[idx].text = text;
	F->src.dfiles[idx].len = len;
	if (main_file) {
		F->src.sfile = idx;
		F->src.shi = SIZE_MAX;
		F->src.lxs = lex_stream_open(text, len, idx, 1, F->arena, F->names);
		if (F->src.lxs) {
			F->src.files[idx].tok = lex_stream_tokens(F->src.lxs);
			F->src.files[idx].ntok = SIZE_MAX; /* not known yet */
			F->src.shi = 0;
			return idx;
		}
	}
	lex_text(text, len, idx, main_file, F->arena, F->names, lex_err_cb, F, &lo);
	F->src.files[idx].tok = lo.tok;
	F->src.files[idx].ntok = lo.n;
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
	size_t keep = F->src.smark;
	int i;
	for (i = 0; i < F->dir.ncond; i++) {
		const struct cond *c = &F->dir.cond[i];
		const struct reader *r = &F->st.rd[c->reader];
		if ((c->k == C_WHILE || c->k == C_FOR) && r->kind == RD_FILE && r->file == F->src.sfile &&
		    c->pos < keep)
			keep = c->pos;
	}
	return keep;
}

/* A top-level statement begins: the tokens held now are the pushed-back
 * ones and the last one delivered (a parser's lookahead). */
void stream_mark(struct front *F)
{
	const struct reader *r = &F->st.rd[0];
	uintptr_t base = (uintptr_t)F->src.files[F->src.sfile].tok;
	uintptr_t a;
	size_t m;
	int i;
	if (!F->src.lxs || r->kind != RD_FILE || r->file != F->src.sfile)
		return;
	m = r->pos;
	for (i = 0; i <= F->st.npush; i++) {
		a = (uintptr_t)(i < F->st.npush ? F->st.push[i].t : F->st.tv_last);
		if (a >= base && (a - base) / sizeof(struct token) < m)
			m = (a - base) / sizeof(struct token);
	}
	F->src.smark = m > STREAM_SLACK ? m - STREAM_SLACK : 0;
}

void stream_settle(struct front *F)
{
	const struct srcfile *f;
	bool stop = F->err.stop;
	if (!F->src.lxs || F->src.settled)
		return;
	F->src.settled = true;
	if (lex_stream_done(F->src.lxs) && lex_stream_errors(F->src.lxs) == 0)
		return;
	f = &F->src.files[F->src.sfile];
	lex_text(f->text, f->len, F->src.sfile, 1, F->arena, F->names, lex_err_cb, F, NULL);
	if (F->err.stop && !stop)
		F->src.lexstop = true;
}

/* the diag hook: the main file's errors first; none of the parse's own
 * messages once they stopped the compilation */
bool diag_before(void *user)
{
	struct front *F = user;
	stream_settle(F);
	return F->src.lexstop && F->it.parsing;
}

/* Lex the main file through token index need - 1 (or its end). */
void stream_fill(struct front *F, size_t need)
{
	size_t n = lex_stream_more(F->src.lxs, need, stream_keep(F));
	F->src.shi = lex_stream_done(F->src.lxs) ? SIZE_MAX : n;
	if (lex_stream_errors(F->src.lxs))
		stream_settle(F);
	if (F->src.lexstop && F->it.parsing)
		longjmp(*F->err.recover, 1);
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

static char *find_include_pov(struct front *F, const char *name);

/* name in the folder of source file from */
static char *try_own_dir(struct front *F, const char *name, unsigned from)
{
	const char *fp = F->src.files[from].path;
	const char *sl = strrchr(fp, '/');
	char *dir, *p;
	if (!sl)
		return try_dir(NULL, name);
	dir = xmalloc((size_t)(sl - fp) + 1);
	memcpy(dir, fp, (size_t)(sl - fp));
	dir[sl - fp] = 0;
	p = try_dir(dir, name);
	free(dir);
	return p;
}

/* SDL include search (compile.h): POV-Ray's (the current folder, never the
 * including file's: "dir/b.inc" named in dir/a.inc is ./dir/b.inc), -I,
 * $STRAHL_PATH, POV-Ray's include folder, then, where POV-Ray would fail,
 * the including file's folder; include_own_first looks there first. */
char *find_include(struct front *F, const char *name, unsigned from)
{
	char *p;
	if (name[0] == '/')
		return try_dir(NULL, name);
	if (F->opts->include_own_first)
		return (p = try_own_dir(F, name, from)) ? p : find_include_pov(F, name);
	if ((p = try_dir(NULL, name)) || (p = find_include_pov(F, name)) || F->opts->include_pov_order)
		return p;
	return try_own_dir(F, name, from);
}

/* -I, $STRAHL_PATH, then POV-Ray's include folder */
static char *find_include_pov(struct front *F, const char *name)
{
	char *p;
	size_t i;
	const char *env;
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

void add_dep(struct front *F, const char *path)
{
	struct compile_result *r = F->res;
	size_t i;
	for (i = 0; i < r->ndeps; i++)
		if (strcmp(r->deps[i], path) == 0)
			return;
	r->deps = xrealloc(r->deps, (r->ndeps + 1) * sizeof *r->deps);
	r->deps[r->ndeps++] = xstrdup(path);
}

void dir_include(struct front *F, struct src_loc at)
{
	struct lstr *s = parse_string(F);
	char *path;
	size_t i;
	unsigned idx = (unsigned)F->src.nfiles;
	int k;
	path = find_include(F, s->s, rd_top(F)->file);
	if (!path)
		fail_at(F, at, "cannot find include file '%s'", s->s);
	for (k = 0; k < F->st.nrd; k++) {
		if (F->st.rd[k].kind == RD_FILE && strcmp(F->src.files[F->st.rd[k].file].path, path) == 0) {
			diag_msg(&F->err.diag, DIAG_ERROR, at, "'%s' includes itself", path);
			for (k = F->st.nrd - 1; k > 0; k--)
				if (F->st.rd[k].kind == RD_FILE)
					note_at(F, F->st.rd[k].from, "'%s' included from here",
						F->src.files[F->st.rd[k].file].path);
			free(path);
			check_error_limit(F);
			longjmp(*F->err.recover, 2);
		}
	}
	if (F->lim.include_depth >= F->opts->limits.max_include_depth) {
		free(path);
		fail_at(F, at, "include files nested more than %d deep (raise it with --max-include-depth)",
			F->opts->limits.max_include_depth);
	}
	for (i = 0; i < F->src.nfiles; i++) {
		if (strcmp(F->src.files[i].path, path) == 0) {
			idx = (unsigned)i;
			break;
		}
	}
	if (idx == F->src.nfiles) {
		char *text;
		size_t len;
		int before = F->err.diag.nerrors;
		bool mapped;
		if (!read_all(path, &text, &len, &mapped)) {
			int e = errno;
			free(path);
			fail_at(F, at, "cannot open include file '%s': %s", s->s, strerror(e));
		}
		add_dep(F, path);
		idx = add_file(F, path, text, len, mapped, false);
		if (F->err.diag.nerrors > before) {
			free(path);
			fail_silent(F);
		}
	}
	free(path);
	F->lim.include_depth++;
	rd_push(F, RD_FILE, idx, 0, F->src.files[idx].ntok, at);
}
