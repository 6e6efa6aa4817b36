/* eval.h - evaluating expression trees (src/eval/ast.h) into values.
 *
 * Numbers are POV-Ray's "terms": 1 to 5 doubles (float, vector, colour).
 * *terms is the count the context expects; a float fills that many
 * components, a vector literal sets it, operators promote (SDL_SUBSET 2.3).
 * Evaluation visits the operands left to right, as POV-Ray's parser does,
 * so rand() streams and term counts come out exactly as there.  Errors are
 * located diagnostics through the environment's hooks (they do not return).
 */
#ifndef STRAHL_EVAL_EVAL_H
#define STRAHL_EVAL_EVAL_H

#include <limits.h>
#include <stdbool.h>

#include "eval/ast.h"
#include "eval/env.h"
#include "eval/value.h"

struct num eval_num(struct eval_env *E, const struct ast *n, int *terms);
/* e as a 3-term vector (a float promoted); a colour of 4 or 5 terms is an error */
vec3 eval_arg_vector(struct eval_env *E, const struct ast *e);
/* v as a 3-term result (terms raised to 3) */
struct num eval_vec_result(vec3 v, int *terms);
struct lstr *eval_str(struct eval_env *E, const struct ast *n);
/* whether the tree's value is a string */
bool eval_is_str(const struct ast *n);

/* a float as an int, as POV-Ray converts: saturating at the int range,
 * NaN to 0 */
static inline int eval_dtoi(double d)
{
	if (!(d > (double)INT_MIN))
		return d != d ? 0 : INT_MIN;
	if (!(d < (double)INT_MAX))
		return INT_MAX;
	return (int)d;
}

/* The built-ins answered through the environment's hooks (query.c):
 * file_exists, trace, inside, min_extent, max_extent, vturbulence. */
bool eval_query_op(int op);
struct num eval_query(struct eval_env *E, const struct ast *n, int *terms);

struct num eval_fill(double x, int terms);
struct num eval_promote(struct num a, int n);

/* strings of the environment's arena */
struct lstr *eval_lstr(struct eval_env *E, const char *s, size_t n);
/* a string literal's escapes (SDL_SUBSET 1.6) */
struct lstr *eval_unescape(struct eval_env *E, const struct lstr *raw, struct src_loc l);

#endif
