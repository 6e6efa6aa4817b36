/* julia.h - julia_fractal { } in the front end (julia.c) */
#ifndef STRAHL_FRONT_JULIA_H
#define STRAHL_FRONT_JULIA_H

#include "front/parse_int.h"

/* julia_fractal { <c> ... }: the head, after '{'; the modifiers are the
 * grammar's */
void parse_julia(struct front *F, struct scene_object *o, struct src_loc l);

#endif
