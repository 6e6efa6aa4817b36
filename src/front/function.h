/* function.h - user functions (function.c): reading function { } into the
 * compiled code of src/math/fnvm.h, and calling one while the scene is
 * read. */
#ifndef STRAHL_FRONT_FUNCTION_H
#define STRAHL_FRONT_FUNCTION_H

#include <stdbool.h>

#include "front/front.h"
#include "math/fnvm.h"

/* After the keyword 'function' (at l): [( params )] { body }; params:
 * a declaration (a parameter list, internal(N) and the vector functions
 * are allowed); name: the declared name for messages (NULL: anonymous).
 * The code lives as long as the scene.  NULL, with *refused naming it,
 * for a kind of function strahl does not model (the body is skipped: a
 * declaration refuses it only where it is used). */
struct fn_code *parse_function(struct front *F, struct src_loc l, bool params, const char *name,
			       const char **refused);

/* After the name of a function (id, bound to a V_FN): ( args ), the
 * function's value. */
double call_function(struct front *F, struct tv id);

/* isosurface { function { } contained_by ... }: the head, after '{'
 * (isosurface.c); the modifiers are the grammar's */
void parse_isosurface(struct front *F, struct scene_object *o, struct src_loc l);

#endif
