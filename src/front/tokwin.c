/* tokwin.c - the address space of the main file's token window (lex.h).
 *
 * The tokens of the main file are lexed on demand into one reserved range
 * of address space, each at its own index, so that a token's address never
 * changes and is never reused within a compilation: pointer arithmetic over
 * the tokens and pointer keys (the expression cache) stay valid.  The pages
 * of tokens the parser can no longer go back to (below the keep mark) are
 * moved, with their physical memory, to the end of the window instead of
 * faulting in new pages (mremap), and their old place becomes inaccessible
 * again: a stale token pointer faults instead of reading other tokens.
 */
#define _GNU_SOURCE
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <sys/mman.h>
#include <unistd.h>

#include "front/lex.h"
#include "util/arena.h"

#define TW_STEP ((size_t)1 << 22) /* bytes mapped at a time: whole page tables */

struct tokwin {
	void *map;         /* the reservation, map_size bytes */
	size_t map_size;
	char *base;        /* in it, aligned to TW_STEP */
	size_t size;       /* bytes from base */
	size_t lo, hi;     /* [lo, hi): the mapped, writable bytes */
	unsigned char *gone; /* per TW_STEP: dropped by tokwin_drop, inaccessible */
};

struct tokwin *tokwin_new(size_t maxtok)
{
	struct tokwin *w;
	size_t bytes;
	void *p;
	if (maxtok > (SIZE_MAX - 3 * TW_STEP) / sizeof(struct token))
		return NULL;
	bytes = (maxtok * sizeof(struct token) + TW_STEP - 1) / TW_STEP * TW_STEP + TW_STEP;
	/* a step more, for the alignment: mremap moves whole page tables then */
	p = mmap(NULL, bytes + TW_STEP, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
	if (p == MAP_FAILED)
		return NULL;
	w = xmalloc(sizeof *w);
	w->map = p;
	w->map_size = bytes + TW_STEP;
	w->base = (char *)p + (TW_STEP - (uintptr_t)p % TW_STEP) % TW_STEP;
	w->size = bytes;
	w->lo = w->hi = 0;
	w->gone = xcalloc(bytes / TW_STEP + 1, 1);
	return w;
}

struct token *tokwin_base(const struct tokwin *w)
{
	return (struct token *)(void *)w->base;
}

/* Room for more tokens: the next TW_STEP bytes become writable, made of
 * the pages below keep (a token index) when there are enough of them.
 * Returns the number of tokens that fit now. */
size_t tokwin_grow(struct tokwin *w, size_t keep)
{
	size_t dead = keep * sizeof(struct token) / TW_STEP * TW_STEP;
	if (w->hi + TW_STEP > w->size)
		oom_fail(); /* more tokens than bytes of text: cannot happen */
	/* dropped steps below keep are inaccessible already: past them */
	while (w->lo < w->hi && dead >= w->lo + TW_STEP && w->gone[w->lo / TW_STEP])
		w->lo += TW_STEP;
	if (dead >= w->lo + TW_STEP &&
	    mremap(w->base + w->lo, TW_STEP, TW_STEP, MREMAP_MAYMOVE | MREMAP_FIXED, w->base + w->hi) !=
		    MAP_FAILED) {
		/* the hole it left is reserved again, inaccessible */
		if (mmap(w->base + w->lo, TW_STEP, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE | MAP_FIXED,
			 -1, 0) == MAP_FAILED)
			oom_fail();
		w->lo += TW_STEP;
	} else if (mprotect(w->base + w->hi, TW_STEP, PROT_READ | PROT_WRITE) != 0) {
		oom_fail();
	}
	w->hi += TW_STEP;
	return w->hi / sizeof(struct token);
}

/* The steps wholly inside tokens [from, to) go, with their memory, and
 * become inaccessible: a long data list (a mesh's vectors) has read past
 * them for good, while the tokens of its statement before it stay. */
void tokwin_drop(struct tokwin *w, size_t from, size_t to)
{
	size_t a = (from * sizeof(struct token) + TW_STEP - 1) / TW_STEP * TW_STEP;
	size_t b = to * sizeof(struct token) / TW_STEP * TW_STEP;
	if (a < w->lo)
		a = w->lo;
	if (b > w->hi)
		b = w->hi;
	for (; a + TW_STEP <= b; a += TW_STEP) {
		if (w->gone[a / TW_STEP])
			continue;
		if (mmap(w->base + a, TW_STEP, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE | MAP_FIXED,
			 -1, 0) == MAP_FAILED)
			oom_fail();
		w->gone[a / TW_STEP] = 1;
	}
}

char *lex_map_text(int fd, size_t len)
{
	size_t pg = (size_t)sysconf(_SC_PAGESIZE);
	size_t all;
	char *p;
	if (len == 0 || len > SIZE_MAX - 2 * pg)
		return NULL;
	all = (len / pg + 1) * pg; /* a byte at least after the text */
	p = mmap(NULL, all, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
	if (p == MAP_FAILED)
		return NULL;
	if (mmap(p, len, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_FIXED, fd, 0) == MAP_FAILED) {
		munmap(p, all);
		return NULL;
	}
	return p; /* the rest of the file's last page and the page after are zero */
}

void lex_unmap_text(char *text, size_t len)
{
	size_t pg = (size_t)sysconf(_SC_PAGESIZE);
	munmap(text, (len / pg + 1) * pg);
}

void tokwin_free(struct tokwin *w)
{
	if (!w)
		return;
	munmap(w->map, w->map_size);
	free(w->gone);
	free(w);
}
