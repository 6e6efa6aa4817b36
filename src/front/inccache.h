/* inccache.h - the tokens of include files, kept for the whole process.
 *
 * A process that compiles many scenes (the fuzz harnesses, an animation's
 * frames, strahl-mpi) reads and lexes colors.inc, textures.inc and the like
 * once: an include file that lexed without an error is kept here with its
 * text and tokens, under its path and the identity of what was read (device,
 * inode, size, modification and change times).  A later compilation that
 * includes the same path finds it there when a stat() of the path still
 * says the same; otherwise the file is read and lexed again and replaces
 * the entry.  A hit gives the compilation its own copy of the text and
 * tokens (names interned in its table, strings in its arena), exactly what
 * lexing it would have made, so nothing downstream can tell: the tokens,
 * their locations, the diagnostics and the dependencies are the same.
 * Files changed within the last 2 seconds are not kept either (file times
 * tick too coarsely to tell two writes of one size in one tick apart).
 * Files with lexical errors are never kept (their errors are reported by
 * lexing them).  Thread-safe; bounded (INC_CACHE_MAX_BYTES in all, files
 * of up to INC_CACHE_MAX_FILE bytes).
 */
#ifndef STRAHL_FRONT_INCCACHE_H
#define STRAHL_FRONT_INCCACHE_H

#include <stdbool.h>
#include <stddef.h>
#include <sys/stat.h>

#include "front/lex.h"

#define INC_CACHE_MAX_BYTES ((size_t)256 << 20)
#define INC_CACHE_MAX_FILE ((size_t)16 << 20)

/* path's entry when st (a stat of path) still matches it: *text (xmalloc'd,
 * NUL after len bytes) and *tok (xmalloc'd, *ntok tokens ending in TK_EOF,
 * file index file, names interned in names, strings in a) are a copy. */
bool inc_cache_get(const char *path, const struct stat *st, unsigned file, struct arena *a,
		   struct names *names, char **text, size_t *len, struct token **tok, size_t *ntok);
/* a hit's text or tokens (n bytes), when its compilation is done with them */
void inc_cache_recycle(void *p, size_t n);
/* keep path's text and tokens (lexed without error from what st describes) */
void inc_cache_put(const char *path, const struct stat *st, const char *text, size_t len,
		   const struct token *tok, size_t ntok);

/* for the tests: hits and misses (lookups that found no valid entry) so far,
 * entries kept; inc_cache_clear empties it (and zeroes the counters) */
struct inc_cache_stats {
	size_t hits, misses, entries, bytes;
};
void inc_cache_stats(struct inc_cache_stats *s);
void inc_cache_clear(void);
/* the tests: keep files changed less than this long ago too (default 2 s) */
void inc_cache_min_age(long seconds);

#endif
