/* output.h - the scene graph written out: as indented text with source
 * locations (dump.c, strahl check --dump) and as flat POV-Ray SDL that
 * POV-Ray renders the same (export.c, strahl export). */
#ifndef STRAHL_SCENE_OUTPUT_H
#define STRAHL_SCENE_OUTPUT_H

#include <stdbool.h>
#include <stdio.h>

#include "strahl/scene.h"

void scene_dump(FILE *out, const struct scene *s);
/* false when writing failed */
bool scene_export_sdl(FILE *out, const struct scene *s);

#endif
