/* inccache.c - the tokens of include files, kept for the whole process
 * (inccache.h). */
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "front/inccache.h"
#include "util/arena.h"

struct entry {
	char *path;
	size_t hash;
	dev_t dev;
	ino_t ino;
	off_t size;
	struct timespec mtim, ctim;
	char *text; /* len bytes and a NUL */
	size_t len;
	struct token *tok; /* TK_WORD: u.name into names[]; TK_STR: u.str into strs */
	size_t ntok;
	struct name *names; /* s into the same block */
	size_t nnames;
	void *blob; /* the names' bytes, then the strings */
	size_t bytes;
	struct entry *next;
};

static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static struct entry **tab;
static size_t cap, count, total, nhits, nmisses;
/* A file changed less than this many seconds ago is not kept: file times
 * tick coarsely (a few milliseconds), so a file written again within one
 * tick with the same size would look unchanged (a scene's own #write, say) */
static long min_age = 2;

/* The copies a hit hands out come back here when their compilation ends
 * (inc_cache_recycle) and serve the next hit: fresh memory for them would
 * cost a page fault each 4 KiB in every compilation (glibc gives the freed
 * blocks of a finished compilation back to the system), more than the
 * copy itself. */
#define POOL_N 64
#define POOL_BYTES ((size_t)64 << 20)
static struct { void *p; size_t n; } pool[POOL_N];
static size_t npool, pool_bytes;

/* a block of at least n bytes (lock held) */
static void *take(size_t n)
{
	size_t i, best = SIZE_MAX;
	void *p;
	for (i = 0; i < npool; i++)
		if (pool[i].n >= n && pool[i].n / 2 <= n && (best == SIZE_MAX || pool[i].n < pool[best].n))
			best = i;
	if (best == SIZE_MAX)
		return xmalloc(n ? n : 1);
	p = pool[best].p;
	pool_bytes -= pool[best].n;
	pool[best] = pool[--npool];
	return p;
}

/* under ASan a block goes back to the allocator: a stale pointer into a
 * finished compilation's tokens is then found, not read */
#if defined(__SANITIZE_ADDRESS__)
#define POOL_OFF 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define POOL_OFF 1
#endif
#endif
#ifndef POOL_OFF
#define POOL_OFF 0
#endif

void inc_cache_recycle(void *p, size_t n)
{
	if (!p)
		return;
	if (POOL_OFF) {
		free(p);
		return;
	}
	pthread_mutex_lock(&lock);
	if (npool < POOL_N && pool_bytes + n <= POOL_BYTES) {
		pool[npool].p = p;
		pool[npool++].n = n;
		pool_bytes += n;
		p = NULL;
	}
	pthread_mutex_unlock(&lock);
	free(p);
}

static size_t str_hash(const char *s)
{
	size_t h = 2166136261u;
	for (; *s; s++)
		h = (h ^ (unsigned char)*s) * 16777619u;
	return h;
}

static bool same_file(const struct entry *e, const struct stat *st)
{
	return e->dev == st->st_dev && e->ino == st->st_ino && e->size == st->st_size &&
	       e->mtim.tv_sec == st->st_mtim.tv_sec && e->mtim.tv_nsec == st->st_mtim.tv_nsec &&
	       e->ctim.tv_sec == st->st_ctim.tv_sec && e->ctim.tv_nsec == st->st_ctim.tv_nsec;
}

static void entry_free(struct entry *e)
{
	free(e->path);
	free(e->text);
	free(e->tok);
	free(e->names);
	free(e->blob);
	free(e);
}

/* the slot holding path's entry (or the empty end of its chain) */
static struct entry **find(const char *path, size_t h)
{
	struct entry **p;
	if (!cap)
		return NULL;
	for (p = &tab[h & (cap - 1)]; *p; p = &(*p)->next)
		if ((*p)->hash == h && strcmp((*p)->path, path) == 0)
			return p;
	return p;
}

bool inc_cache_get(const char *path, const struct stat *st, unsigned file, struct arena *a,
		   struct names *names, char **text, size_t *len, struct token **tok, size_t *ntok)
{
	size_t h = str_hash(path), i;
	struct entry **p, *e;
	struct name **map;
	struct token *t;
	pthread_mutex_lock(&lock);
	p = find(path, h);
	e = p ? *p : NULL;
	if (!e || !same_file(e, st)) {
		nmisses++;
		pthread_mutex_unlock(&lock);
		return false;
	}
	nhits++;
	*text = take(e->len + 1);
	memcpy(*text, e->text, e->len + 1);
	*len = e->len;
	t = take(e->ntok * sizeof *t);
	memcpy(t, e->tok, e->ntok * sizeof *t);
	map = xmalloc((e->nnames ? e->nnames : 1) * sizeof *map);
	for (i = 0; i < e->nnames; i++)
		map[i] = names_intern(names, e->names[i].s, e->names[i].len);
	for (i = 0; i < e->ntok; i++) {
		t[i].file = file;
		if (t[i].kind == TK_WORD) {
			t[i].u.name = map[e->tok[i].u.name - e->names];
		} else if (t[i].kind == TK_STR) {
			const struct lstr *s = e->tok[i].u.str;
			struct lstr *c = arena_alloc(a, sizeof *c + s->len + 1);
			c->len = s->len;
			memcpy(c->s, s->s, (size_t)s->len + 1);
			t[i].u.str = c;
		}
	}
	free(map);
	*tok = t;
	*ntok = e->ntok;
	pthread_mutex_unlock(&lock);
	return true;
}

/* the names of tok as an index: a small open-addressed table of pointers */
struct ptab {
	const struct name **key;
	uint32_t *id;
	size_t cap;
};

static uint32_t ptab_id(struct ptab *pt, const struct name *nm, size_t *n)
{
	size_t i = ((uintptr_t)nm >> 4) * 0x9E3779B97F4A7C15u % pt->cap;
	for (; pt->key[i]; i = (i + 1) % pt->cap)
		if (pt->key[i] == nm)
			return pt->id[i];
	pt->key[i] = nm;
	pt->id[i] = (uint32_t)*n;
	return (uint32_t)(*n)++;
}

static struct entry *entry_make(const char *path, size_t h, const struct stat *st, const char *text,
				size_t len, const struct token *tok, size_t ntok)
{
	struct entry *e = xmalloc(sizeof *e);
	struct ptab pt;
	size_t i, nwords = 0, nn = 0, blob = 0, at;
	uint32_t *ids;
	memset(e, 0, sizeof *e);
	for (i = 0; i < ntok; i++) {
		if (tok[i].kind == TK_WORD)
			nwords++;
		else if (tok[i].kind == TK_STR)
			blob += (sizeof(struct lstr) + tok[i].u.str->len + 1 + 7) / 8 * 8;
	}
	pt.cap = nwords * 2 + 1;
	pt.key = calloc(pt.cap, sizeof *pt.key);
	pt.id = calloc(pt.cap, sizeof *pt.id);
	ids = calloc(ntok ? ntok : 1, sizeof *ids);
	if (!pt.key || !pt.id || !ids)
		oom_fail();
	for (i = 0; i < ntok; i++)
		if (tok[i].kind == TK_WORD)
			ids[i] = ptab_id(&pt, tok[i].u.name, &nn);
	e->names = xmalloc((nn ? nn : 1) * sizeof *e->names);
	for (i = 0; i < pt.cap; i++)
		if (pt.key[i])
			blob += pt.key[i]->len + 1;
	e->blob = xmalloc(blob ? blob : 1);
	at = 0;
	/* the strings first (8-aligned), then the names' bytes */
	e->tok = xmalloc((ntok ? ntok : 1) * sizeof *e->tok);
	memcpy(e->tok, tok, ntok * sizeof *tok);
	for (i = 0; i < ntok; i++) {
		if (tok[i].kind == TK_STR) {
			struct lstr *c = (struct lstr *)(void *)((char *)e->blob + at);
			c->len = tok[i].u.str->len;
			memcpy(c->s, tok[i].u.str->s, (size_t)c->len + 1);
			e->tok[i].u.str = c;
			at += (sizeof(struct lstr) + c->len + 1 + 7) / 8 * 8;
		}
	}
	for (i = 0; i < pt.cap; i++) {
		if (pt.key[i]) {
			struct name *n = &e->names[pt.id[i]];
			char *s = (char *)e->blob + at;
			memset(n, 0, sizeof *n);
			memcpy(s, pt.key[i]->s, pt.key[i]->len + 1);
			n->s = s;
			n->len = pt.key[i]->len;
			n->kw = pt.key[i]->kw;
			at += pt.key[i]->len + 1;
		}
	}
	for (i = 0; i < ntok; i++)
		if (tok[i].kind == TK_WORD)
			e->tok[i].u.name = &e->names[ids[i]];
	free(pt.key);
	free(pt.id);
	free(ids);
	e->nnames = nn;
	e->ntok = ntok;
	e->text = xmalloc(len + 1);
	memcpy(e->text, text, len);
	e->text[len] = 0;
	e->len = len;
	e->path = xstrdup(path);
	e->hash = h;
	e->dev = st->st_dev;
	e->ino = st->st_ino;
	e->size = st->st_size;
	e->mtim = st->st_mtim;
	e->ctim = st->st_ctim;
	e->bytes = sizeof *e + strlen(path) + len + ntok * sizeof *tok + nn * sizeof *e->names + blob;
	return e;
}

static void grow(void)
{
	size_t nc = cap ? cap * 2 : 64, i;
	struct entry **nt = calloc(nc, sizeof *nt);
	if (!nt)
		oom_fail();
	for (i = 0; i < cap; i++) {
		struct entry *e = tab[i], *nx;
		for (; e; e = nx) {
			nx = e->next;
			e->next = nt[e->hash & (nc - 1)];
			nt[e->hash & (nc - 1)] = e;
		}
	}
	free(tab);
	tab = nt;
	cap = nc;
}

void inc_cache_put(const char *path, const struct stat *st, const char *text, size_t len,
		   const struct token *tok, size_t ntok)
{
	size_t h = str_hash(path), i, est;
	struct entry **p, *e;
	struct timespec now;
	if (len > INC_CACHE_MAX_FILE)
		return;
	if (clock_gettime(CLOCK_REALTIME, &now) != 0 || now.tv_sec - st->st_mtim.tv_sec < min_age ||
	    now.tv_sec - st->st_ctim.tv_sec < min_age)
		return;
	for (i = 0; i < ntok; i++)
		if (tok[i].kind == TK_ERROR)
			return; /* its errors are reported by lexing it */
	est = len + ntok * sizeof *tok;
	pthread_mutex_lock(&lock);
	p = find(path, h);
	if (p && *p) { /* a stale entry: the file changed */
		e = *p;
		*p = e->next;
		total -= e->bytes;
		count--;
		entry_free(e);
	}
	if (total + est > INC_CACHE_MAX_BYTES) {
		pthread_mutex_unlock(&lock);
		return;
	}
	e = entry_make(path, h, st, text, len, tok, ntok);
	if (total + e->bytes > INC_CACHE_MAX_BYTES) {
		entry_free(e);
		pthread_mutex_unlock(&lock);
		return;
	}
	if ((count + 1) * 2 > cap)
		grow();
	p = find(path, h);
	e->next = NULL;
	*p = e;
	count++;
	total += e->bytes;
	pthread_mutex_unlock(&lock);
}

void inc_cache_min_age(long seconds)
{
	pthread_mutex_lock(&lock);
	min_age = seconds;
	pthread_mutex_unlock(&lock);
}

void inc_cache_stats(struct inc_cache_stats *s)
{
	pthread_mutex_lock(&lock);
	s->hits = nhits;
	s->misses = nmisses;
	s->entries = count;
	s->bytes = total;
	pthread_mutex_unlock(&lock);
}

void inc_cache_clear(void)
{
	size_t i;
	pthread_mutex_lock(&lock);
	for (i = 0; i < cap; i++) {
		struct entry *e = tab[i], *nx;
		for (; e; e = nx) {
			nx = e->next;
			entry_free(e);
		}
	}
	free(tab);
	tab = NULL;
	for (i = 0; i < npool; i++)
		free(pool[i].p);
	npool = pool_bytes = 0;
	cap = count = total = nhits = nmisses = 0;
	pthread_mutex_unlock(&lock);
}
