/* env.h - what the evaluator needs of the compilation around it (the
 * front end fills it): an arena, limits, the clock, the #version in force,
 * the rand() streams and the hooks its errors go through. */
#ifndef STRAHL_EVAL_ENV_H
#define STRAHL_EVAL_ENV_H

#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "strahl/scene.h"

struct arena;
struct ast;
struct value;

#if defined(__GNUC__)
#define EVAL_NORETURN __attribute__((noreturn))
#define EVAL_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define EVAL_NORETURN
#define EVAL_PRINTF(a, b)
#endif

/* What evaluation needs of the compilation around it. */
struct eval_env {
	struct arena *arena;      /* strings it makes */
	size_t max_string_length; /* limits.max_string_length */
	double clock;             /* the value of clock */
	bool clock_on;            /* the value of clock_on (an animation) */
	int version;              /* *100: the #version in force (the front end sets it) */
	uint32_t *rng;            /* rand() streams, made by seed() */
	size_t nrng, caprng;
	/* error hooks, with user as their first argument: verror reports an
	 * error (and returns), vwarn a warning; abandon leaves the statement
	 * after an error (it does not return); fail_found reports "expected
	 * WHAT, found ..." for a leaf of the wrong type (it does not return) */
	void *user;
	void (*verror)(void *user, struct src_loc l, const char *fmt, va_list ap);
	void (*vwarn)(void *user, struct src_loc l, const char *fmt, va_list ap);
	void (*abandon)(void *user);
	void (*fail_found)(void *user, const struct ast *leaf, const char *what);
	/* the built-ins that need the world around the evaluator (the front
	 * end fills them; NULL: refused by name): file_exists() through the
	 * include search; trace(), inside(), min_extent(), max_extent() of an
	 * object value (they report their own errors at l); vturbulence() */
	bool (*file_exists)(void *user, const char *name, struct src_loc l);
	bool (*obj_trace)(void *user, const struct value *obj, struct src_loc l, vec3 org, vec3 dir, vec3 *hit,
			  vec3 *normal);
	bool (*obj_inside)(void *user, const struct value *obj, struct src_loc l, vec3 p);
	void (*obj_bounds)(void *user, const struct value *obj, struct src_loc l, vec3 *lo, vec3 *hi);
	vec3 (*vturbulence)(void *user, vec3 p, int octaves, double omega, double lambda);
};

/* a located error through E's hooks; it does not return */
EVAL_NORETURN EVAL_PRINTF(3, 4) void eval_fail(const struct eval_env *E, struct src_loc l, const char *fmt, ...);

#endif
