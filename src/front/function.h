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
 * function's value in out[0], or a spline function's in out[0 .. n);
 * returns n (1 for a float function) */
int call_function(struct front *F, struct tv id, double out[5]);

/* the scene's noise generator as read so far (global_settings
 * noise_generator, else POV-Ray's default: 2, 1 before version 3.5) */
int front_noise_gen(const struct front *F);

/* After 'function' in place of an image file (at l): W, H { body }, the
 * function image (fnimage.c); NULL: a refused function, marked in *u */
struct unsup;
const struct image_data *parse_function_image(struct front *F, struct src_loc l, const struct unsup **u);

/* isosurface { function { } contained_by ... }: the head, after '{'
 * (isosurface.c); the modifiers are the grammar's */
void parse_isosurface(struct front *F, struct scene_object *o, struct src_loc l);

/* parametric { function { } function { } function { } <u1, v1>, <u2, v2>
 * ... }: the head, after '{' (parametric.c); precompute's bounds are made
 * when the object's modifiers have been read (parametric_finish) */
void parse_parametric(struct front *F, struct scene_object *o, struct src_loc l);

#endif
