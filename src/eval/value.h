/* value.h - the values of the scene language, as the evaluator and the
 * front end share them: numbers of 1 to 5 terms, strings, and the tagged
 * value a name is bound to (its object, texture ... kinds are pointers the
 * front end fills; the evaluator reads numbers, strings and arrays). */
#ifndef STRAHL_EVAL_VALUE_H
#define STRAHL_EVAL_VALUE_H

#include <stddef.h>
#include <stdint.h>

#include "strahl/scene.h"

/* a string: length and bytes, NUL-terminated */
struct lstr {
	uint32_t len;
	char s[];             /* NUL-terminated */
};

/* ---- values ------------------------------------------------------------- */

enum vkind {
	V_NUM,    /* float (n == 1), vector (2..4) or colour (5) */
	V_STR,
	V_OBJ,
	V_TEX,
	V_PIG,
	V_FIN,
	V_INT,
	V_CAM,
	V_XF,
	V_CMAP,
	V_MACRO,
	V_ARRAY,  /* p: struct array */
	V_SKY,    /* p: struct sky_sphere */
	V_FOG,    /* p: struct fog */
	V_RAINBOW, /* p: struct rainbow */
	V_MAT,    /* p: struct material */
	V_NRM,    /* p: struct normal */
	V_SPLINE, /* p: struct vspline (eval/spline.h), sealed */
	V_FN,     /* p: struct fn_code (src/math/fnvm.h), a float function */
	V_UNSUP,  /* a declared feature strahl does not model (function, spline ...) */
	V_FILE,   /* p: an open file of #fopen (the front end's, src/front/fileio.c) */
	V_MEDIA   /* p: struct scene_media (front/media.c) */
};

/* A feature that is not modelled, carried by values that contain it, so that
 * it only costs an error where it is really used. */
struct unsup {
	const char *what;
	struct src_loc loc;
};

/* array[d1][d2]...: elements in row-major order, NULL = not yet assigned */
struct array {
	int ndims;
	size_t dims[5];
	size_t n;
	struct value **e;
};

struct value {
	enum vkind k;
	int n;              /* V_NUM terms */
	double v[5];
	struct lstr *s;     /* V_STR */
	void *p;            /* objv, texture, pigment, finish, interior, camera, xform, blend_map, macro */
	const struct unsup *unsup;
	struct src_loc loc; /* where it was made */
};

/* a number of 1 to 5 terms (SDL_SUBSET 2.3) */
struct num {
	int n;
	double v[5];
};

#endif
