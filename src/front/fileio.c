/* fileio.c - the scene's own files: #fopen, #read, #write, #fclose and
 * file_exists(), as POV-Ray 3.7 does them (its Parse_Fopen, Parse_Read,
 * Parse_Read_Value and Parse_Write).
 *
 * Reading: a file is looked up as an include file is (compile.h: the
 * current folder, -I, $STRAHL_PATH, POV-Ray's include folder, the
 * including file's folder; without the ".inc" an include may get), and
 * lexed whole as scene text, so its items carry locations for messages.
 * An item is a number literal with its signs, a vector literal of 2 to 5
 * of them, or a string literal; the token after it is taken whatever it
 * is, as POV-Ray does: a comma, or an item that is lost (a warning says
 * so).  At the end of the file the variable keeps its value and the file
 * identifier is undefined (defined(ID) is false).  The file is a
 * dependency (-MD).
 *
 * Writing: only into the current folder and below and the folders given
 * with --write-path (POV-Ray's restricted file I/O); never into the
 * installed folders under /usr/share (POV-Ray's samples and includes)
 * unless such a folder is given with --write-path.  Every refusal is a
 * located error naming the path and the rule.  Written files are outputs,
 * not dependencies.  Numbers are written as POV-Ray writes them: "%g" for
 * a float, "<%g,%g,%g> " (with the space) for vectors of 2 to 5. */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "front/fileio.h"
#include "front/parse_int.h"

/* an open file of the scene: the value of its identifier (V_FILE) */
struct ufile {
	char *name;          /* as written */
	char *path;          /* as opened */
	bool reading;
	FILE *out;           /* writing */
	unsigned file;       /* reading: its source file index */
	size_t pos;          /* and the next token */
	struct src_loc at;   /* the #fopen */
	struct ufile *next;  /* the open files (F->fio.open) */
};

/* ---- paths -------------------------------------------------------------- */

/* the include search for a scene's data file, without the ".inc" it adds */
static char *find_data(struct front *F, const char *name, unsigned from, const char **kind)
{
	char *p = find_include_kind(F, name, from, kind);
	size_t n = strlen(name), m = p ? strlen(p) : 0;
	if (p && m >= 4 && strcmp(p + m - 4, ".inc") == 0 && !(n >= 4 && strcmp(name + n - 4, ".inc") == 0)) {
		free(p);
		return NULL;
	}
	return p;
}

bool fio_file_exists(struct front *F, const char *name)
{
	const char *kind;
	char *p = find_data(F, name, rd_top(F)->file, &kind);
	free(p);
	return p != NULL;
}

/* whether the canonical path p is dir or below it */
static bool path_under(const char *p, const char *dir)
{
	size_t n = strlen(dir);
	if (n == 1 && dir[0] == '/')
		return true;
	return strncmp(p, dir, n) == 0 && (p[n] == '/' || p[n] == 0);
}

static bool under_real(const char *p, const char *dir)
{
	char buf[PATH_MAX];
	return realpath(dir, buf) && path_under(p, buf);
}

/* The file name as an absolute canonical path (its folder resolved, and
 * the file itself when it is a link), checked against the write rule;
 * a located error when it is refused. */
static char *write_path(struct front *F, const char *name, struct src_loc at)
{
	char dir[PATH_MAX], real[PATH_MAX], *full;
	const char *sl = strrchr(name, '/'), *base = sl ? sl + 1 : name;
	size_t i;
	bool ok = false, given = false;
	if (!F->opts->allow_write)
		fail_at(F, at, "#fopen: this compilation writes no files (compile_opts.allow_write is off): '%s' "
			"is not written", name);
	if (!*name)
		fail_at(F, at, "#fopen: the file name is empty");
	if (!*base || strcmp(base, ".") == 0 || strcmp(base, "..") == 0)
		fail_at(F, at, "#fopen: '%s' names a folder, not a file", name);
	if (sl) {
		size_t n = (size_t)(sl - name);
		char *d = xmalloc(n + 2);
		memcpy(d, name, n ? n : 1);
		d[n ? n : 1] = 0;
		if (!realpath(d, dir)) {
			int e = errno;
			free(d);
			fail_at(F, at, "cannot open '%s' for writing: its folder: %s", name, strerror(e));
		}
		free(d);
	} else if (!realpath(".", dir)) {
		fail_at(F, at, "cannot open '%s' for writing: the current folder: %s", name, strerror(errno));
	}
	full = xmalloc(strlen(dir) + strlen(base) + 2);
	sprintf(full, "%s%s%s", dir, strcmp(dir, "/") == 0 ? "" : "/", base);
	if (realpath(full, real)) { /* it exists: where a link leads */
		free(full);
		full = xstrdup(real);
	}
	for (i = 0; i < F->opts->nwrite_dirs; i++)
		if (under_real(full, F->opts->write_dirs[i]))
			ok = given = true;
	if (!ok)
		ok = under_real(full, ".");
	if (ok && !given && path_under(full, "/usr/share")) {
		free(full);
		fail_at(F, at, "#fopen: strahl does not write '%s' into the installed folders under /usr/share "
			"(POV-Ray's samples and include files); run it in another folder or allow this one with --write-path",
			name);
	}
	if (!ok) {
		diag_msg(&F->err.diag, DIAG_ERROR, at, "#fopen: writing '%s' (%s) is refused: a scene writes only in the "
			 "current folder and below and in the folders given with --write-path", name, full);
		free(full);
		context_notes(F);
		check_error_limit(F);
		longjmp(*F->err.recover, 2);
	}
	return full;
}

/* ---- the identifiers ---------------------------------------------------- */

static struct ufile *file_of(const struct token *t)
{
	struct binding *b;
	if (t->kind != TK_WORD || t->u.name->kw >= 0)
		return NULL;
	b = bref(t->u.name->bind);
	return b && b->val && b->val->k == V_FILE ? b->val->p : NULL;
}

static void ufile_close(struct front *F, struct ufile *u)
{
	struct ufile **pp = &F->fio.open;
	while (*pp && *pp != u)
		pp = &(*pp)->next;
	if (*pp)
		*pp = u->next;
	if (u->out) {
		bool bad = ferror(u->out) != 0;
		if (fclose(u->out) != 0)
			bad = true;
		u->out = NULL;
		if (bad)
			error_at(F, u->at, "writing '%s' failed: %s", u->path, strerror(errno));
	}
	free(u->name);
	free(u->path);
	u->name = u->path = NULL;
}

/* the file's identifier is undefined: its binding goes */
static void unbind_file(struct front *F, struct name *nm, const struct ufile *u)
{
	struct binding **pp = &nm->bind;
	while (*pp && !(bref(*pp)->val && bref(*pp)->val->k == V_FILE && bref(*pp)->val->p == u))
		pp = &(*pp)->down;
	if (*pp)
		*pp = (*pp)->down;
	refresh_push(F, nm);
}

void fio_close_all(struct front *F)
{
	while (F->fio.open)
		ufile_close(F, F->fio.open);
}

/* #fopen ID "file" read | write | append */
void dir_fopen(struct front *F, struct src_loc at)
{
	struct name *nm = raw_name(F, "#fopen");
	struct lstr *s = parse_string(F);
	const struct token *m = raw_here(F);
	struct ufile *u;
	struct value *v;
	if (!is_word(m, KW_read) && !is_word(m, KW_write) && !is_word(m, KW_append))
		fail_at(F, tloc(m), "expected 'read', 'write' or 'append' after the file name of '#fopen'");
	u = fa(F, sizeof *u);
	memset(u, 0, sizeof *u);
	u->at = at;
	u->reading = is_word(m, KW_read);
	if (u->reading) {
		const char *kind;
		char *text;
		size_t len;
		bool mapped;
		char *p = find_data(F, s->s, rd_top(F)->file, &kind);
		int before = F->err.diag.nerrors;
		if (!p && kind)
			fail_at(F, at, "cannot open '%s' for reading: it is %s, not a regular file", s->s, kind);
		if (!p)
			fail_at(F, at, "cannot find the file '%s' to read (looked for as an include file is)", s->s);
		if (!read_all(p, &text, &len, &mapped, SIZE_MAX)) {
			const char *why = read_error(p, errno);
			free(p);
			fail_at(F, at, "cannot open '%s' for reading: %s", s->s, why);
		}
		add_dep(F, p);
		u->file = add_file(F, p, text, len, mapped, false);
		u->path = p;
		if (F->err.diag.nerrors > before)
			fail_silent(F);
	} else {
		u->path = write_path(F, s->s, at);
		u->out = fopen(u->path, is_word(m, KW_write) ? "w" : "a");
		if (!u->out) {
			int e = errno;
			free(u->path);
			fail_at(F, at, "cannot open '%s' for %s: %s", s->s, is_word(m, KW_write) ? "writing" : "appending",
				strerror(e));
		}
	}
	u->name = xstrdup(s->s);
	u->next = F->fio.open;
	F->fio.open = u;
	/* a file identifier opened again: the old file is closed */
	if (nm->bind && bref(nm->bind)->val && bref(nm->bind)->val->k == V_FILE) {
		struct ufile *o = bref(nm->bind)->val->p;
		if (o->path)
			ufile_close(F, o);
	}
	v = val_new(F, V_FILE, at);
	v->p = u;
	/* POV-Ray's file identifiers are global */
	if (nm->bind && nm->bind->scope == 0)
		bref(nm->bind)->val = v;
	else
		bind_new(F, nm, 0, v);
	refresh_push(F, nm);
}

/* #fclose ID: nothing when ID is no open file (as POV-Ray) */
void dir_fclose(struct front *F, struct src_loc at)
{
	const struct token *t = raw_peek_here(F);
	struct ufile *u = file_of(t);
	(void)at;
	if (t->kind != TK_WORD || t->u.name->kw >= 0)
		return;
	raw_here(F);
	if (!u)
		return;
	ufile_close(F, u);
	unbind_file(F, t->u.name, u);
}

/* "(" ID "," after #read / #write: the file */
static struct ufile *file_arg(struct front *F, const char *what, const struct token **idt)
{
	const struct token *t;
	struct ufile *u;
	raw_expect(F, '(', what);
	t = raw_here(F);
	u = file_of(t);
	if (!u || !u->path)
		fail_at(F, tloc(t), "expected a file identifier (opened with #fopen) after '%s ('", what);
	*idt = t;
	t = raw_peek_here(F);
	if (is_punct(t, ','))
		raw_here(F);
	return u;
}

/* ---- #read -------------------------------------------------------------- */

static const struct token *dtok(struct front *F, const struct ufile *u)
{
	return &F->src.files[u->file].tok[u->pos];
}

static double data_number(struct front *F, struct ufile *u)
{
	double sign = 1;
	const struct token *t = dtok(F, u);
	while (is_punct(t, '+')) {
		u->pos++;
		t = dtok(F, u);
	}
	if (is_punct(t, '-')) {
		sign = -1;
		u->pos++;
		t = dtok(F, u);
	}
	if (t->kind != TK_NUM)
		fail_at(F, tloc(t), "expected a number in the data file '%s'", u->name);
	u->pos++;
	return sign * t->u.num;
}

static bool data_num_start(const struct token *t)
{
	return t->kind == TK_NUM || is_punct(t, '+') || is_punct(t, '-');
}

/* One item of the data file into a new value; NULL at its end. */
static struct value *data_item(struct front *F, struct ufile *u)
{
	const struct token *t = dtok(F, u);
	struct value *v;
	if (t->kind == TK_EOF)
		return NULL;
	v = val_new(F, V_NUM, tloc(t));
	if (t->kind == TK_STR) {
		v->k = V_STR;
		v->s = eval_unescape(&F->ev, t->u.str, tloc(t));
		u->pos++;
	} else if (is_punct(t, '<')) {
		u->pos++;
		v->n = 0;
		for (;;) {
			t = dtok(F, u);
			if (v->n >= 2 && is_punct(t, '>')) {
				u->pos++;
				break;
			}
			if (v->n >= 2 && !data_num_start(t))
				fail_at(F, tloc(t), "expected a number or '>' in the vector of the data file '%s'", u->name);
			if (v->n == 5)
				fail_at(F, tloc(t), "a vector of more than 5 components in the data file '%s'", u->name);
			v->v[v->n++] = data_number(F, u);
			if (is_punct(dtok(F, u), ','))
				u->pos++;
		}
	} else if (data_num_start(t)) {
		v->n = 1;
		v->v[0] = data_number(F, u);
	} else {
		fail_at(F, tloc(t), "expected a float, a vector or a string literal in the data file '%s'", u->name);
	}
	/* the token after the item goes, a comma or not (POV-Ray's rule) */
	t = dtok(F, u);
	if (t->kind != TK_EOF) {
		if (!is_punct(t, ','))
			warn_at(F, tloc(t), "no comma after the item before this one: POV-Ray's #read skips this item");
		u->pos++;
	}
	return v;
}

/* #read (ID, VAR, ...): each variable gets the next item; at the end of
 * the file the rest keep their values and ID is undefined */
void dir_read(struct front *F, struct src_loc at)
{
	const struct token *idt, *t;
	struct ufile *u = file_arg(F, "#read", &idt);
	bool end = false;
	(void)at;
	if (!u->reading)
		fail_at(F, tloc(idt), "cannot read from '%s': it is open for writing", u->name);
	for (;;) {
		struct value **slot = NULL, *v, *old = NULL;
		struct binding *b;
		struct name *nm;
		t = raw_here(F);
		if (is_punct(t, ')'))
			break;
		if (is_punct(t, ',') && end)
			continue;
		if (t->kind != TK_WORD || t->u.name->kw >= 0)
			fail_at(F, tloc(t), "expected an identifier to read into, or ')'");
		nm = t->u.name;
		b = bref(nm->bind);
		if (b && b->val && b->val->k == V_ARRAY && is_punct(raw_peek_here(F), '[')) {
			const struct array *ar = b->val->p;
			size_t k;
			for (k = 0; k < ar->n && !ar->e[k]; k++)
				;
			if (k == ar->n) /* POV-Ray's "empty array" */
				fail_at(F, tloc(t), "cannot #read into an element of '%s': no element of the array is "
					"assigned yet (POV-Ray refuses it)", nm->s);
			slot = array_slot(F, b->val->p, tloc(t));
			old = *slot;
		} else if (b) {
			old = b->val;
		}
		/* POV-Ray reads into floats, 3-term vectors and strings only */
		if (old && !(old->k == V_STR || (old->k == V_NUM && (old->n == 1 || old->n == 3))))
			fail_at(F, tloc(t), "cannot #read into '%s': it is a %s (a float, 3-term vector or string "
				"identifier, or a new one, is needed)", nm->s,
				old->k != V_NUM ? "value of another type" : old->n == 5 ? "colour" : "2- or 4-term vector");
		if (!end) {
			v = data_item(F, u);
			if (!v) {
				end = true;
			} else if (slot) {
				*slot = v;
			} else {
				if (b)
					b->val = v;
				else
					bind_new(F, nm, 0, v);
				refresh_push(F, nm);
			}
		}
		t = raw_peek_here(F);
		if (is_punct(t, ','))
			raw_here(F);
	}
	if (end) {
		ufile_close(F, u);
		unbind_file(F, idt->u.name, u);
	}
}

/* ---- #write ------------------------------------------------------------- */

static void write_binary(struct front *F, struct ufile *u, int kw)
{
	long lo = 0, hi = 0;
	int nb = 1, i, j, terms = 1;
	bool big = false;
	struct src_loc l;
	struct num r;
	switch (kw) {
	case KW_sint8: lo = -128; hi = 127; break;
	case KW_uint8: hi = 255; break;
	case KW_sint16be: big = true; /* fall through */
	case KW_sint16le: lo = -32768; hi = 32767; nb = 2; break;
	case KW_uint16be: big = true; /* fall through */
	case KW_uint16le: hi = 65535; nb = 2; break;
	case KW_sint32be: big = true; /* fall through */
	default: lo = -2147483647L - 1; hi = 2147483647L; nb = 4; break;
	}
	if (!is_num_start(peek(F)))
		fail_at(F, tloc(peek(F).t), "expected a number or vector after the binary format in '#write'");
	r = expr_num(F, START_SUM, &terms, &l);
	for (i = 0; i < r.n; i++) {
		long val = r.v[i] <= (double)lo ? lo : r.v[i] >= (double)hi ? hi : (long)floor(r.v[i] + 0.5);
		for (j = 0; j < nb; j++) {
			int sh = (big ? nb - 1 - j : j) * 8;
			fputc((int)(((unsigned long)val >> sh) & 0xFF), u->out);
		}
	}
}

/* the scene's files together take at most --max-memory bytes (a loop
 * that writes for ever stops there) */
static void write_budget(struct front *F, struct ufile *u, struct src_loc at)
{
	size_t lim = F->opts->limits.max_memory ? F->opts->limits.max_memory : SIZE_MAX;
	if (F->fio.written > lim)
		fail_at(F, at, "#write: the scene's files take more than %zu bytes (the --max-memory limit): '%s' is cut there",
			lim, u->name);
}

/* #write (ID, ITEM, ...): strings as they are, numbers as POV-Ray prints */
void dir_write(struct front *F, struct src_loc at)
{
	const struct token *idt;
	struct ufile *u = file_arg(F, "#write", &idt);
	long start;
	if (u->reading)
		fail_at(F, tloc(idt), "cannot write to '%s': it is open for reading", u->name);
	start = ftell(u->out);
	for (;;) {
		struct tv t = peek(F);
		int kw = tkw(t);
		if (tpunct(t, ')')) {
			long end = ftell(u->out);
			next(F);
			if (start >= 0 && end > start)
				F->fio.written += (size_t)(end - start);
			write_budget(F, u, at);
			break;
		}
		if (tpunct(t, ',')) {
			next(F);
			continue;
		}
		if (kw == KW_sint8 || kw == KW_uint8 || kw == KW_sint16be || kw == KW_sint16le || kw == KW_uint16be ||
		    kw == KW_uint16le || kw == KW_sint32be || kw == KW_sint32le) {
			next(F);
			write_binary(F, u, kw);
		} else if (is_string_start(t)) {
			struct lstr *s = parse_string(F);
			fwrite(s->s, 1, s->len, u->out);
		} else if (is_num_start(t)) {
			int terms = 1, i;
			struct src_loc l;
			struct num r = expr_num(F, START_SUM, &terms, &l);
			if (r.n == 1) {
				fprintf(u->out, "%g", r.v[0]);
			} else {
				fputc('<', u->out);
				for (i = 0; i < r.n; i++)
					fprintf(u->out, i ? ",%g" : "%g", r.v[i]);
				fputs("> ", u->out);
			}
		} else {
			fail_expected(F, t, "a string or a numeric expression in '#write'");
		}
	}
}
