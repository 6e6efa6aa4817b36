/* fileio.h - the scene's own files (#fopen, #read, #write, #fclose,
 * file_exists: fileio.c) and the evaluator's hooks into the world around
 * it (file_exists, trace, inside, min_extent, max_extent, vturbulence:
 * query.c). */
#ifndef STRAHL_FRONT_FILEIO_H
#define STRAHL_FRONT_FILEIO_H

#include <stdbool.h>

#include "strahl/scene.h"

struct front;

void dir_fopen(struct front *F, struct src_loc at);
void dir_fclose(struct front *F, struct src_loc at);
void dir_read(struct front *F, struct src_loc at);
void dir_write(struct front *F, struct src_loc at);
/* the end of the compilation: every file still open is closed (a failed
 * write is an error at its #fopen) */
void fio_close_all(struct front *F);
/* file_exists(name): the file is found as #fopen ... read finds it */
bool fio_file_exists(struct front *F, const char *name);

/* the evaluator's hooks of query.c into F->ev */
void front_query_env(struct front *F);

#endif
