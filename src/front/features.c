/* features.c - the POV-Ray features a scene uses (strahl check --features).
 *
 * A feature is an item keyword: a shape, a pattern, a finish, interior or
 * light item, an atmospheric statement, a global setting, an object
 * modifier.  The token stream calls feature_seen() for every token it
 * reads from a file or a macro body, so keywords inside false #if branches
 * and macros never invoked are never seen.  "not modelled" means strahl
 * refuses the feature (an error when it is used) or reads and ignores it
 * (the picture lacks it).  The table is front/feature_list.h, which the
 * parser's refusals read too (unsup.c).  A pattern inside a normal { }
 * block is looked up in normal_table instead (bumps is a modelled normal
 * but not a modelled pigment). */
#include "front/features.h"

#include <stdlib.h>
#include <string.h>

#include "front/feature_list.h"
#include "front/front.h"
#include "front/keywords.h"
#include "util/arena.h"

struct feature_def {
	int kw;
	enum feature_kind kind;
	bool modelled;
};

static const char *const kind_name[FK_COUNT] = {
#define FEATURE_KIND_(id, name) name,
	FEATURE_KINDS(FEATURE_KIND_)
#undef FEATURE_KIND_
};

#define FEATURE_(kw, kind, modelled) { KW_##kw, FK_##kind, modelled },
static const struct feature_def table[] = { FEATURES(FEATURE_) };
static const struct feature_def normal_table[] = { NORMAL_FEATURES(FEATURE_) };
#undef FEATURE_

#define NTABLE (sizeof table / sizeof table[0])
#define NNORMAL (sizeof normal_table / sizeof normal_table[0])
#define MAXDEPTH 256

/* Per compilation, in the compiler's arena: for each keyword, its entry
 * in table and normal_table (-1: none) and its place in the result (-1:
 * not seen yet); and the open braces, to tell a normal block. */
struct feature_state {
	short entry[KW_COUNT], nentry[KW_COUNT];
	int slot[KW_COUNT], nslot[KW_COUNT];
	size_t cap;
	int pending;             /* the keyword just read, for the next '{' */
	long depth;              /* open braces */
	long normal_depth;       /* of them, normal blocks */
	bool is_normal[MAXDEPTH]; /* for the innermost MAXDEPTH braces */
};

static bool lookup(const struct feature_def *t, size_t n, int kw, const char **kind, bool *modelled)
{
	size_t i;
	for (i = 0; i < n; i++) {
		if (t[i].kw == kw) {
			if (kind)
				*kind = kind_name[t[i].kind];
			if (modelled)
				*modelled = t[i].modelled;
			return true;
		}
	}
	return false;
}

bool feature_info(int kw, const char **kind, bool *modelled)
{
	return lookup(table, NTABLE, kw, kind, modelled);
}

bool feature_info_in_normal(int kw, const char **kind, bool *modelled)
{
	return lookup(normal_table, NNORMAL, kw, kind, modelled);
}

static struct feature_state *state(struct front *F)
{
	struct feature_state *s = F->features;
	size_t i;
	if (s)
		return s;
	s = arena_alloc(F->arena, sizeof *s);
	memset(s, 0, sizeof *s);
	for (i = 0; i < KW_COUNT; i++) {
		s->entry[i] = s->nentry[i] = -1;
		s->slot[i] = s->nslot[i] = -1;
	}
	for (i = 0; i < NTABLE; i++)
		s->entry[table[i].kw] = (short)i;
	for (i = 0; i < NNORMAL; i++)
		s->nentry[normal_table[i].kw] = (short)i;
	s->pending = -1;
	F->features = s;
	return s;
}

/* Follow the braces: a '{' right after 'normal' opens a normal block. */
static void track_braces(struct feature_state *s, const struct token *t)
{
	if (t->ch == '{') {
		bool nb = s->pending == KW_normal;
		if (s->depth < MAXDEPTH)
			s->is_normal[s->depth] = nb;
		s->depth++;
		s->normal_depth += nb;
	} else if (t->ch == '}' && s->depth > 0) {
		s->depth--;
		if (s->depth < MAXDEPTH && s->is_normal[s->depth])
			s->normal_depth--;
	}
}

static void record(struct front *F, struct feature_state *s, const struct feature_def *d, int *slot,
		   const struct token *t)
{
	struct compile_result *r = F->res;
	struct compile_feature *cf;
	const struct diag_file *df;
	if (r->nfeatures == s->cap) {
		s->cap = s->cap ? s->cap * 2 : 32;
		r->features = xrealloc(r->features, s->cap * sizeof *r->features);
	}
	*slot = (int)r->nfeatures;
	cf = &r->features[r->nfeatures++];
	cf->name = kw_name(d->kw);
	cf->kind = kind_name[d->kind];
	cf->modelled = d->modelled;
	df = t->file < F->src.nfiles ? &F->src.dfiles[t->file] : NULL;
	cf->file = xstrdup(df && df->name ? df->name : "?");
	cf->line = t->line;
	cf->col = t->col;
}

void feature_seen(struct front *F, const struct token *t)
{
	struct feature_state *s;
	int kw;
	if (!F->opts->features)
		return;
	s = state(F);
	if (t->kind == TK_PUNCT) {
		track_braces(s, t);
		s->pending = -1;
		return;
	}
	kw = t->kind == TK_WORD ? t->u.name->kw : -1;
	s->pending = kw;
	if (kw < 0)
		return;
	if (s->normal_depth > 0 && s->nentry[kw] >= 0) {
		if (s->nslot[kw] < 0)
			record(F, s, &normal_table[s->nentry[kw]], &s->nslot[kw], t);
	} else if (s->entry[kw] >= 0 && s->slot[kw] < 0) {
		record(F, s, &table[s->entry[kw]], &s->slot[kw], t);
	}
}

void feature_print(FILE *out, const struct compile_result *r)
{
	size_t i;
	for (i = 0; i < r->nfeatures; i++) {
		const struct compile_feature *f = &r->features[i];
		fprintf(out, "%s\t%s\t%s\t%s:%u:%u\n", f->name, f->kind, f->modelled ? "modelled" : "not modelled",
			f->file, f->line, f->col);
	}
}

void compile_features_release(struct compile_result *r)
{
	size_t i;
	if (!r)
		return;
	for (i = 0; i < r->nfeatures; i++)
		free(r->features[i].file);
	free(r->features);
	r->features = NULL;
	r->nfeatures = 0;
}
