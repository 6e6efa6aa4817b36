/* arena.h - bump allocation in large chunks, freed all at once. */
#ifndef STRAHL_UTIL_ARENA_H
#define STRAHL_UTIL_ARENA_H

#include <stddef.h>

struct arena;

struct arena *arena_new(void);
void arena_free(struct arena *a);
/* Zero-filled, aligned for any type.  Calls oom_fail() when out of memory. */
void *arena_alloc(struct arena *a, size_t size);
char *arena_strdup(struct arena *a, const char *s);
size_t arena_bytes(const struct arena *a);

/* A limit on the memory of one or more arenas (a scene's, --max-memory):
 * before a chunk that takes used past limit is allocated, over(user, bytes)
 * runs; when it returns, the chunk is allocated all the same. */
struct arena_budget {
	size_t used, limit;
	void (*over)(void *user, size_t bytes);
	void *user;
};
/* b NULL: none; the arena's chunks so far count against b */
void arena_set_budget(struct arena *a, struct arena_budget *b);

/* The one out-of-memory path: prints "strahl: out of memory" and exits with
 * status 3 (after removing any temporary output file). */
#if defined(__GNUC__)
#define STRAHL_NORETURN __attribute__((noreturn))
#else
#define STRAHL_NORETURN
#endif
STRAHL_NORETURN void oom_fail(void);
/* malloc/calloc/realloc that never return NULL (they call oom_fail). */
void *xmalloc(size_t n);
void *xcalloc(size_t n, size_t size);
void *xrealloc(void *p, size_t n);
char *xstrdup(const char *s);

/* Hook run by oom_fail() before exiting (the output writer registers one). */
void oom_set_cleanup(void (*fn)(void));

#endif
