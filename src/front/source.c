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

#include "front/inccache.h"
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

/* ---- --max-memory ---------------------------------------------------------- */

size_t mem_default(void)
{
	long pages = sysconf(_SC_PHYS_PAGES), pg = sysconf(_SC_PAGESIZE);
	if (pages <= 0 || pg <= 0 || (uintmax_t)pages > SIZE_MAX / (uintmax_t)pg)
		return SIZE_MAX;
	return (size_t)pages * (size_t)pg / 2;
}

/* a chunk would take the scene's memory past the limit: a located error
 * where the parser is, and the compilation stops */
static void mem_over(void *user, size_t bytes)
{
	struct front *F = user;
	struct src_loc l = { 0, 0, 0 };
	size_t lim = F->src.mem.limit;
	F->src.mem.limit = SIZE_MAX; /* what the stop itself needs */
	if (!F->it.parsing || !F->err.recover)
		return;
	if (F->st.tv_last)
		l = tloc(F->st.tv_last);
	diag_msg(&F->err.diag, DIAG_ERROR, l,
		 "the scene needs more than %zu MiB of memory (%zu MiB in use, %zu MiB more asked for; "
		 "raise it with --max-memory)", lim >> 20, F->src.mem.used >> 20, (bytes + (1u << 20) - 1) >> 20);
	F->err.stop = true;
	longjmp(*F->err.recover, 1);
}

void mem_budget_start(struct front *F)
{
	F->src.mem.used = 0;
	F->src.mem.limit = F->opts->limits.max_memory ? F->opts->limits.max_memory : SIZE_MAX;
	F->src.mem.over = mem_over;
	F->src.mem.user = F;
	arena_set_budget(F->arena, &F->src.mem);
	arena_set_budget(F->scene->arena, &F->src.mem);
}

void mem_budget_stop(struct front *F)
{
	arena_set_budget(F->arena, NULL);
	arena_set_budget(F->scene->arena, NULL);
}

/* ---- paths already seen: files[] and the dependencies, in O(1) ---------- */

struct path_set {
	uint32_t *slot; /* index + 1, 0: empty */
	size_t cap, n;
};

static size_t path_hash(const char *s)
{
	size_t h = 2166136261u;
	for (; *s; s++)
		h = (h ^ (unsigned char)*s) * 16777619u;
	return h;
}

/* the index of path in set (names[i] the path of index i), or SIZE_MAX */
static size_t pset_find(const struct path_set *set, const char *const *names, size_t stride,
			const char *path)
{
	size_t i;
	if (!set || !set->cap)
		return SIZE_MAX;
	for (i = path_hash(path) & (set->cap - 1); set->slot[i]; i = (i + 1) & (set->cap - 1)) {
		size_t k = set->slot[i] - 1;
		if (strcmp(*(const char *const *)(const void *)((const char *)names + k * stride), path) == 0)
			return k;
	}
	return SIZE_MAX;
}

static void pset_add(struct arena *a, struct path_set **setp, const char *const *names, size_t stride,
		     size_t idx)
{
	struct path_set *set = *setp;
	size_t i;
	if (!set)
		set = *setp = arena_alloc(a, sizeof *set);
	if (idx >= UINT32_MAX)
		oom_fail();
	if ((set->n + 1) * 2 > set->cap) {
		size_t nc = set->cap ? set->cap * 2 : 64, k;
		uint32_t *ns = arena_alloc(a, nc * sizeof *ns);
		memset(ns, 0, nc * sizeof *ns);
		for (k = 0; k < set->cap; k++) {
			if (set->slot[k]) {
				const char *p = *(const char *const *)(const void *)((const char *)names +
					(set->slot[k] - 1) * stride);
				for (i = path_hash(p) & (nc - 1); ns[i]; i = (i + 1) & (nc - 1))
					;
				ns[i] = set->slot[k];
			}
		}
		set->slot = ns;
		set->cap = nc;
	}
	{
		const char *p = *(const char *const *)(const void *)((const char *)names + idx * stride);
		for (i = path_hash(p) & (set->cap - 1); set->slot[i]; i = (i + 1) & (set->cap - 1))
			;
	}
	set->slot[i] = (uint32_t)(idx + 1);
	set->n++;
}

/* What a path that is there but no regular file is, for the message; NULL
 * for a regular file or none. */
const char *file_kind(const char *path)
{
	struct stat st;
	if (stat(path, &st) != 0 || S_ISREG(st.st_mode))
		return NULL;
	if (S_ISDIR(st.st_mode))
		return "a directory";
	if (S_ISFIFO(st.st_mode))
		return "a FIFO";
	if (S_ISCHR(st.st_mode))
		return "a character device";
	if (S_ISBLK(st.st_mode))
		return "a block device";
	if (S_ISSOCK(st.st_mode))
		return "a socket";
	return "not a regular file";
}

/* why read_all(path) failed, errno e */
const char *read_error(const char *path, int e)
{
	static const char *const what[] = { "a directory", "a FIFO", "a character device",
					    "a block device", "a socket", "not a regular file" };
	static const char *const msg[] = {
		"it is a directory, not a regular file", "it is a FIFO, not a regular file",
		"it is a character device, not a regular file", "it is a block device, not a regular file",
		"it is a socket, not a regular file", "it is not a regular file" };
	const char *k = strcmp(path, "-") ? file_kind(path) : NULL;
	size_t i;
	for (i = 0; k && i < sizeof what / sizeof *what; i++)
		if (strcmp(k, what[i]) == 0)
			return msg[i];
	return strerror(e);
}

bool read_all(const char *path, char **text, size_t *len, bool *mapped, size_t limit)
{
	FILE *f;
	char *buf = NULL;
	size_t n = 0, cap = 0;
	*mapped = false;
	if (strcmp(path, "-") != 0) {
		struct stat st;
		int fd = open(path, O_RDONLY | O_NONBLOCK); /* a FIFO must not block the open */
		if (fd >= 0 && fstat(fd, &st) == 0 && !S_ISREG(st.st_mode)) {
			/* a directory, FIFO or device (/dev/zero): refused, never read */
			close(fd);
			errno = EINVAL;
			return false;
		}
		if (fd >= 0 && st.st_size >= (off_t)MAP_MIN &&
		    (uintmax_t)st.st_size < SIZE_MAX / 2 && (buf = lex_map_text(fd, (size_t)st.st_size)) != NULL) {
			close(fd);
			*text = buf;
			*len = (size_t)st.st_size;
			*mapped = true;
			return true;
		}
		if (fd >= 0) {
			/* a small file: its size, not a fixed 128 KiB (16k include files) */
			cap = (size_t)st.st_size + 1;
			buf = xmalloc(cap + 1);
			close(fd);
		}
	}
	if (strcmp(path, "-") == 0)
		f = stdin;
	else
		f = fopen(path, "rb");
	if (!f) {
		free(buf);
		return false;
	}
	for (;;) {
		size_t k;
		if (cap - n < 1) {
			cap = cap < 65536 ? 65536 * 2 : cap * 2;
			buf = xrealloc(buf, cap + 1);
		}
		k = fread(buf + n, 1, cap - n, f);
		n += k;
		if (k == 0)
			break;
		if (n > limit) { /* standard input that never ends (/dev/zero) */
			if (f != stdin)
				fclose(f);
			free(buf);
			errno = EFBIG;
			return false;
		}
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
	if (f->cached) {
		inc_cache_recycle(f->text, f->len + 1);
		inc_cache_recycle(f->tok, f->ntok * sizeof *f->tok);
		return;
	}
	if (f->mapped)
		lex_unmap_text(f->text, f->len);
	else
		free(f->text);
	free(f->tok);
}

/* the next file index, for path and its text */
static unsigned file_slot(struct front *F, const char *path, char *text, size_t len, bool mapped)
{
	unsigned idx;
	if (F->src.nfiles == F->src.capfiles) {
		F->src.capfiles = F->src.capfiles ? F->src.capfiles * 2 : 16;
		F->src.files = xrealloc(F->src.files, F->src.capfiles * sizeof *F->src.files);
		F->src.dfiles = xrealloc(F->src.dfiles, F->src.capfiles * sizeof *F->src.dfiles);
	}
	idx = (unsigned)F->src.nfiles++;
	F->src.files[idx].path = arena_strdup(F->arena, path);
	pset_add(F->arena, &F->src.fset, (const char *const *)(const void *)&F->src.files[0].path,
		 sizeof *F->src.files, idx);
	F->src.files[idx].text = text;
	F->src.files[idx].len = len;
	F->src.files[idx].mapped = mapped;
	F->src.files[idx].cached = false;
	F->src.dfiles[idx].name = F->src.files[idx].path;
	F->src.dfiles[idx].text = text;
	F->src.dfiles[idx].len = len;
	return idx;
}

unsigned add_file(struct front *F, const char *path, char *text, size_t len, bool mapped, bool main_file)
{
	unsigned idx = file_slot(F, path, text, len, mapped);
	struct lex_out lo;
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

/* The lowest main-file token index the parser may still read: every
 * reader of the main file, the pushed-back tokens, the lookahead, and
 * where each running #while and #for of it jumps back to; SIZE_MAX when
 * the main file is not streamed. */
static size_t stream_low(const struct front *F)
{
	uintptr_t base = (uintptr_t)F->src.files[F->src.sfile].tok, a;
	size_t m = SIZE_MAX;
	int i;
	if (!F->src.lxs)
		return SIZE_MAX;
	for (i = 0; i < F->st.nrd; i++) {
		const struct reader *r = &F->st.rd[i];
		if (r->kind == RD_FILE && r->file == F->src.sfile && r->pos < m)
			m = r->pos;
	}
	for (i = 0; i <= F->st.npush; i++) {
		a = (uintptr_t)(i < F->st.npush ? F->st.push[i].t : F->st.tv_last);
		if (a >= base && (a - base) / sizeof(struct token) < m)
			m = (a - base) / sizeof(struct token);
	}
	for (i = 0; i < F->dir.ncond; i++) {
		const struct cond *c = &F->dir.cond[i];
		const struct reader *r = &F->st.rd[c->reader];
		if ((c->k == C_WHILE || c->k == C_FOR) && r->kind == RD_FILE && r->file == F->src.sfile &&
		    c->pos < m)
			m = c->pos;
	}
	return m;
}

size_t stream_here(const struct front *F)
{
	return stream_low(F);
}

void stream_release(struct front *F, size_t from)
{
	size_t m = stream_low(F);
	if (m == SIZE_MAX || m < from + 2 * STREAM_SLACK)
		return;
	lex_stream_drop(F->src.lxs, from + STREAM_SLACK, m - STREAM_SLACK);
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

/* a regular file; *kind: what the first path that is there but no regular
 * file is (a folder, a FIFO, a device), for "cannot find" */
static bool file_exists(const char *p, const char **kind)
{
	struct stat st;
	if (stat(p, &st) != 0)
		return false;
	if (S_ISREG(st.st_mode))
		return true;
	if (!*kind)
		*kind = file_kind(p);
	return false;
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

static char *try_dir(const char *dir, const char *name, const char **kind)
{
	size_t n = strlen(name);
	char *p = dir ? path_join(dir, name) : xstrdup(name);
	char *q;
	if (file_exists(p, kind))
		return p;
	if (n >= 4 && strcmp(name + n - 4, ".inc") == 0) {
		free(p);
		return NULL;
	}
	q = xmalloc(strlen(p) + 5);
	sprintf(q, "%s.inc", p);
	free(p);
	if (file_exists(q, kind))
		return q;
	free(q);
	return NULL;
}

static char *find_include_pov(struct front *F, const char *name, const char **kind);

/* name in the folder of source file from */
static char *try_own_dir(struct front *F, const char *name, unsigned from, const char **kind)
{
	const char *fp = F->src.files[from].path;
	const char *sl = strrchr(fp, '/');
	char *dir, *p;
	if (!sl)
		return try_dir(NULL, name, kind);
	dir = xmalloc((size_t)(sl - fp) + 1);
	memcpy(dir, fp, (size_t)(sl - fp));
	dir[sl - fp] = 0;
	p = try_dir(dir, name, kind);
	free(dir);
	return p;
}

/* SDL include search (compile.h): POV-Ray's (the current folder, never the
 * including file's: "dir/b.inc" named in dir/a.inc is ./dir/b.inc), -I,
 * $STRAHL_PATH, POV-Ray's include folder, then, where POV-Ray would fail,
 * the including file's folder; include_own_first looks there first. */
char *find_include_kind(struct front *F, const char *name, unsigned from, const char **kind)
{
	char *p;
	*kind = NULL;
	if (name[0] == '/')
		return try_dir(NULL, name, kind);
	if (F->opts->include_own_first)
		return (p = try_own_dir(F, name, from, kind)) ? p : find_include_pov(F, name, kind);
	if ((p = try_dir(NULL, name, kind)) || (p = find_include_pov(F, name, kind)) ||
	    F->opts->include_pov_order)
		return p;
	return try_own_dir(F, name, from, kind);
}

char *find_include(struct front *F, const char *name, unsigned from)
{
	const char *kind;
	return find_include_kind(F, name, from, &kind);
}

/* -I, $STRAHL_PATH, then POV-Ray's include folder */
static char *find_include_pov(struct front *F, const char *name, const char **kind)
{
	char *p;
	size_t i;
	const char *env;
	for (i = 0; i < F->opts->ninclude_dirs; i++)
		if ((p = try_dir(F->opts->include_dirs[i], name, kind)))
			return p;
	env = getenv("STRAHL_PATH");
	while (env && *env) {
		const char *c = strchr(env, ':');
		size_t n = c ? (size_t)(c - env) : strlen(env);
		if (n) {
			char *dir = xmalloc(n + 1);
			memcpy(dir, env, n);
			dir[n] = 0;
			p = try_dir(dir, name, kind);
			free(dir);
			if (p)
				return p;
		}
		env = c ? c + 1 : NULL;
	}
	return try_dir("/usr/share/povray-3.7/include", name, kind);
}

void add_dep(struct front *F, const char *path)
{
	struct compile_result *r = F->res;
	if (pset_find(F->src.dset, (const char *const *)r->deps, sizeof *r->deps, path) != SIZE_MAX)
		return;
	if ((r->ndeps & (r->ndeps - 1)) == 0) /* a power of two (or 0): double */
		r->deps = xrealloc(r->deps, (r->ndeps ? r->ndeps * 2 : 1) * sizeof *r->deps);
	r->deps[r->ndeps++] = xstrdup(path);
	pset_add(F->arena, &F->src.dset, (const char *const *)r->deps, sizeof *r->deps, r->ndeps - 1);
}

static bool same_stat(const struct stat *a, const struct stat *b)
{
	return a->st_dev == b->st_dev && a->st_ino == b->st_ino && a->st_size == b->st_size &&
	       a->st_mtim.tv_sec == b->st_mtim.tv_sec && a->st_mtim.tv_nsec == b->st_mtim.tv_nsec &&
	       a->st_ctim.tv_sec == b->st_ctim.tv_sec && a->st_ctim.tv_nsec == b->st_ctim.tv_nsec;
}

/* An include file not read yet in this compilation: its tokens from the
 * process's cache (inccache.h) while a stat() of it says it is what the
 * cache read, otherwise read and lexed (and kept when it lexed cleanly and
 * did not change meanwhile).  Its index. */
static unsigned include_file(struct front *F, char *path, const char *named, struct src_loc at)
{
	struct stat st, st2;
	bool have = stat(path, &st) == 0 && S_ISREG(st.st_mode);
	char *text;
	size_t len;
	int before = F->err.diag.nerrors;
	bool mapped;
	unsigned idx;
	struct token *tok;
	size_t ntok;
	if (have && inc_cache_get(path, &st, (unsigned)F->src.nfiles, F->arena, F->names, &text, &len, &tok,
				  &ntok)) {
		add_dep(F, path);
		idx = file_slot(F, path, text, len, false);
		F->src.files[idx].tok = tok;
		F->src.files[idx].ntok = ntok;
		F->src.files[idx].cached = true;
		return idx;
	}
	if (!read_all(path, &text, &len, &mapped, SIZE_MAX)) {
		const char *why = read_error(path, errno);
		free(path);
		fail_at(F, at, "cannot open include file '%s': %s", named, why);
	}
	add_dep(F, path);
	idx = add_file(F, path, text, len, mapped, false);
	if (F->err.diag.nerrors > before) {
		free(path);
		fail_silent(F);
	}
	if (have && stat(path, &st2) == 0 && same_stat(&st, &st2))
		inc_cache_put(path, &st, text, len, F->src.files[idx].tok, F->src.files[idx].ntok);
	return idx;
}

void dir_include(struct front *F, struct src_loc at)
{
	struct lstr *s = parse_string(F);
	char *path;
	size_t i;
	unsigned idx = (unsigned)F->src.nfiles;
	int k;
	const char *kind;
	path = find_include_kind(F, s->s, rd_top(F)->file, &kind);
	if (!path && kind)
		fail_at(F, at, "cannot read include file '%s': it is %s, not a regular file", s->s, kind);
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
	i = pset_find(F->src.fset, (const char *const *)(const void *)&F->src.files[0].path, sizeof *F->src.files,
		      path);
	if (i != SIZE_MAX)
		idx = (unsigned)i;
	if (idx == F->src.nfiles)
		idx = include_file(F, path, s->s, at);
	free(path);
	F->lim.include_depth++;
	rd_push(F, RD_FILE, idx, 0, F->src.files[idx].ntok, at);
}
