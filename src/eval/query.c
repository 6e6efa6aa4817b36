/* query.c - the built-ins that ask the world around the evaluator:
 * file_exists() (the include search), trace(), inside(), min_extent() and
 * max_extent() (intersection and bounds of an object at parse time) and
 * vturbulence() (the turbulence warp's noise).  The evaluator includes
 * neither the front end nor lowering nor the renderer: the answers come
 * through the hooks of its environment (env.h), which the front end fills
 * from the app layer's callbacks (strahl/compile.h struct compile_query). */
#include <math.h>
#include <string.h>

#include "eval/eval.h"
#include "math/vec.h"

bool eval_query_op(int op)
{
	switch (op) {
	case EV_file_exists: case EV_inside: case EV_vturbulence: case EV_trace:
	case EV_min_extent: case EV_max_extent:
		return true;
	default:
		return false;
	}
}

/* the arguments of call n: between lo and hi of them (commas optional, as
 * POV-Ray's Parse_Comma takes them) */
static int query_args(struct eval_env *E, const struct ast *n, const struct ast **e, int lo, int hi)
{
	const struct ast *a;
	int k = 0;
	const char *name = eval_op_name(n->op);
	for (a = n->a->list; a; a = a->next) {
		if (k == hi)
			eval_fail(E, a->sep == ',' ? a->cloc : a->loc, "too many arguments to '%s' (it takes %s%d)",
				  name, lo == hi ? "" : "at most ", hi);
		e[k++] = a;
	}
	if (k < lo)
		eval_fail(E, n->loc, "'%s' needs %s%d arguments, found %d", name, lo == hi ? "" : "at least ", lo, k);
	return k;
}

static double q_float(struct eval_env *E, const struct ast *e)
{
	int terms = 1;
	struct num r = eval_num(E, e, &terms);
	if (r.n != 1)
		eval_fail(E, e->loc, "expected a float, found a %s", r.n == 5 ? "colour" : "vector");
	return r.v[0];
}

/* the object identifier argument (POV-Ray takes no other) */
static const struct value *q_object(struct eval_env *E, const struct ast *call, const struct ast *e)
{
	if (e->kind == AST_OTHER && e->val && e->val->k == V_OBJ)
		return e->val;
	if (e->kind == AST_OTHER && e->val && e->val->k == V_PIG && call->op == EV_max_extent)
		eval_fail(E, e->loc, "'max_extent' of an image_map pigment (its size in pixels) is not supported by strahl");
	eval_fail(E, e->loc, "expected an object identifier as the first argument of '%s'", eval_op_name(call->op));
}

static void q_unsup(struct eval_env *E, const struct ast *n, bool have)
{
	if (!have)
		eval_fail(E, n->loc, "'%s' is not supported by strahl here (no parse-time %s)", eval_op_name(n->op),
			  n->op == EV_file_exists ? "file search" : n->op == EV_vturbulence ? "noise" : "geometry");
}

/* trace(OBJ, A, B [, N]): the first hit of the ray from A along B (or
 * <0,0,0> for none), and N set to the normal there (<0,0,0> for none) */
static struct num q_trace(struct eval_env *E, const struct ast *n, int *terms)
{
	const struct ast *e[4];
	int k = query_args(E, n, e, 3, 4);
	const struct value *obj = q_object(E, n, e[0]);
	vec3 org = eval_arg_vector(E, e[1]), dir = eval_arg_vector(E, e[2]), hit = v3(0, 0, 0), nrm = v3(0, 0, 0);
	double len = v3_len(dir);
	if (!(len > 0) || !isfinite(len))
		eval_fail(E, e[2]->loc, "the direction of 'trace' must be a non-zero vector");
	if (k == 4 && !(e[3]->kind == AST_NUM && !e[3]->lit && e[3]->val && e[3]->val->k == V_NUM &&
			e[3]->val->n == 3))
		eval_fail(E, e[3]->loc, "the fourth argument of 'trace' must be a vector identifier (it receives the normal)");
	dir = v3_scale(dir, 1 / len);
	if (!E->obj_trace(E->user, obj, n->loc, org, dir, &hit, &nrm)) {
		hit = v3(0, 0, 0);
		nrm = v3(0, 0, 0);
	}
	if (k == 4) {
		struct value *nv = e[3]->val;
		nv->v[0] = nrm.x;
		nv->v[1] = nrm.y;
		nv->v[2] = nrm.z;
	}
	return eval_vec_result(hit, terms);
}

struct num eval_query(struct eval_env *E, const struct ast *n, int *terms)
{
	const struct ast *e[4];
	switch (n->op) {
	case EV_file_exists: {
		struct lstr *s;
		query_args(E, n, e, 1, 1);
		q_unsup(E, n, E->file_exists != NULL);
		s = eval_str(E, e[0]);
		return eval_fill(E->file_exists(E->user, s->s, e[0]->loc) ? 1.0 : 0.0, *terms);
	}
	case EV_inside: {
		const struct value *obj;
		vec3 p;
		q_unsup(E, n, E->obj_inside != NULL);
		query_args(E, n, e, 2, 2);
		obj = q_object(E, n, e[0]);
		p = eval_arg_vector(E, e[1]);
		return eval_fill(E->obj_inside(E->user, obj, n->loc, p) ? 1.0 : 0.0, *terms);
	}
	case EV_trace:
		q_unsup(E, n, E->obj_trace != NULL);
		return q_trace(E, n, terms);
	case EV_min_extent: case EV_max_extent: {
		const struct value *obj;
		vec3 lo, hi;
		q_unsup(E, n, E->obj_bounds != NULL);
		query_args(E, n, e, 1, 1);
		obj = q_object(E, n, e[0]);
		E->obj_bounds(E->user, obj, n->loc, &lo, &hi);
		return eval_vec_result(n->op == EV_min_extent ? lo : hi, terms);
	}
	case EV_vturbulence: {
		double lambda, omega, oct;
		int o;
		vec3 p;
		q_unsup(E, n, E->vturbulence != NULL);
		query_args(E, n, e, 4, 4);
		lambda = q_float(E, e[0]);
		omega = q_float(E, e[1]);
		oct = q_float(E, e[2]);
		p = eval_arg_vector(E, e[3]);
		o = eval_dtoi(oct); /* POV-Ray: (int), clamped to 1..10 */
		o = o < 1 ? 1 : o > 10 ? 10 : o;
		return eval_vec_result(E->vturbulence(E->user, p, o, omega, lambda), terms);
	}
	default:
		eval_fail(E, n->loc, "'%s' is not supported by strahl", eval_op_name(n->op));
	}
}
