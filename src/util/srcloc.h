/* srcloc.h - a position in the scene's sources, as every stage names it. */
#ifndef STRAHL_UTIL_SRCLOC_H
#define STRAHL_UTIL_SRCLOC_H

#include <stdint.h>

/* A source position: file index into scene->files (or the compiler's file
 * table), 1-based line and column (in bytes). */
struct src_loc {
	uint32_t file;
	uint32_t line;
	uint32_t col;
};

#endif
