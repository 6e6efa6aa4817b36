/* arena.c - chunked bump allocator and the out-of-memory path. */
#define _DEFAULT_SOURCE /* MAP_ANONYMOUS, madvise */
#include "util/arena.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

#define ARENA_CHUNK (1u << 20)
#define ARENA_FIRST (1u << 16)
#define ARENA_ALIGN 16u
/* chunks this big are pages of their own, huge pages where the system
 * gives them (a big scene's first touch of its memory was a page fault
 * every 4 KiB), and come zeroed */
#define ARENA_MAPPED ((size_t)4 << 20)

struct chunk {
	struct chunk *next;
	size_t size, used;
	size_t mapped;  /* bytes mmap'd (zero-filled), 0: malloc'd */
	/* data follows, aligned */
};

struct arena {
	struct chunk *head;
	size_t total;
	struct arena_budget *budget;
};

static void (*oom_cleanup)(void);

void oom_set_cleanup(void (*fn)(void)) { oom_cleanup = fn; }

void oom_fail(void)
{
	if (oom_cleanup)
		oom_cleanup();
	fputs("strahl: error: out of memory\n", stderr);
	exit(3);
}

void *xmalloc(size_t n)
{
	void *p = malloc(n ? n : 1);
	if (!p)
		oom_fail();
	return p;
}

void *xcalloc(size_t n, size_t size)
{
	void *p = calloc(n ? n : 1, size ? size : 1);
	if (!p)
		oom_fail();
	return p;
}

void *xrealloc(void *p, size_t n)
{
	void *q = realloc(p, n ? n : 1);
	if (!q)
		oom_fail();
	return q;
}

char *xstrdup(const char *s)
{
	size_t n = strlen(s) + 1;
	return memcpy(xmalloc(n), s, n);
}

static size_t hdr_size(void)
{
	return (sizeof(struct chunk) + ARENA_ALIGN - 1) & ~(size_t)(ARENA_ALIGN - 1);
}

struct arena *arena_new(void)
{
	return xcalloc(1, sizeof(struct arena));
}

void arena_free(struct arena *a)
{
	if (!a)
		return;
	for (struct chunk *c = a->head, *n; c; c = n) {
		n = c->next;
		if (c->mapped)
			munmap(c, c->mapped);
		else
			free(c);
	}
	free(a);
}

static struct chunk *chunk_new(size_t cap)
{
	size_t n = hdr_size() + cap;
	struct chunk *c;
#if defined(MAP_ANONYMOUS)
	if (n >= ARENA_MAPPED) {
		void *p = mmap(NULL, n, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
		if (p != MAP_FAILED) {
#if defined(MADV_HUGEPAGE)
			(void)madvise(p, n, MADV_HUGEPAGE); /* a hint: no harm if refused */
#endif
			c = p;
			c->mapped = n;
			return c;
		}
	}
#endif
	c = malloc(n);
	if (!c)
		oom_fail();
	c->mapped = 0;
	return c;
}

void *arena_alloc(struct arena *a, size_t size)
{
	size = (size + ARENA_ALIGN - 1) & ~(size_t)(ARENA_ALIGN - 1);
	if (size == 0)
		size = ARENA_ALIGN;
	struct chunk *c = a->head;
	if (!c || c->size - c->used < size) {
		/* chunks grow with the arena (a quarter of it, up to 64 MiB), so
		 * a big scene is a few big blocks, not thousands of small ones */
		size_t grow = a->total / 4 > ARENA_CHUNK ? a->total / 4 : ARENA_CHUNK;
		/* the first chunk is small: most arenas of a small scene (and of
		 * every fuzz input) hold a few KiB, and a megabyte is a mapping
		 * of its own under ASan */
		if (!a->head)
			grow = ARENA_FIRST;
		size_t cap;
		if (grow > ((size_t)64 << 20))
			grow = (size_t)64 << 20;
		cap = size > grow / 4 ? size : grow;
		if (cap > SIZE_MAX - hdr_size())
			oom_fail();
		if (a->budget) {
			struct arena_budget *b = a->budget;
			if ((cap > b->limit || b->used > b->limit - cap) && b->over)
				b->over(b->user, cap); /* before the chunk: it may be huge */
			b->used += cap;
		}
		c = chunk_new(cap);
		c->size = cap;
		c->used = 0;
		if (size > grow / 4 && a->head) {
			/* big block: keep the current chunk on top for small ones */
			c->next = a->head->next;
			a->head->next = c;
		} else {
			c->next = a->head;
			a->head = c;
		}
		a->total += cap;
	}
	void *p = (char *)c + hdr_size() + c->used;
	c->used += size;
	return c->mapped ? p : memset(p, 0, size); /* a mapped chunk is zero where unused */
}

char *arena_strdup(struct arena *a, const char *s)
{
	size_t n = strlen(s) + 1;
	return memcpy(arena_alloc(a, n), s, n);
}

size_t arena_bytes(const struct arena *a) { return a->total; }

void arena_set_budget(struct arena *a, struct arena_budget *b)
{
	a->budget = b;
	if (b)
		b->used += a->total;
}
