/* query.c - the evaluator's hooks into the world around it (eval/env.h):
 * file_exists() through the include search (fileio.c), and trace(),
 * inside(), min_extent(), max_extent() and vturbulence() through the
 * callbacks the app layer hands the front end (strahl/compile.h struct
 * compile_query): the front end includes neither lowering nor the
 * renderer. */
#include "front/fileio.h"
#include "front/parse_int.h"

/* POV-Ray's box of what has no bounds (BOUND_HUGE / 2) */
#define HUGE_BOX 1e10

static bool q_file_exists(void *user, const char *name, struct src_loc l)
{
	(void)l;
	return fio_file_exists(user, name);
}

/* the scene object of an object value; NULL for a bare light */
static const struct scene_object *q_obj(struct front *F, const struct value *v, struct src_loc l)
{
	const struct objv *ov = v->p;
	if (ov->unsup || v->unsup) {
		error_unsup(F, ov->unsup ? ov->unsup : v->unsup, l);
		longjmp(*F->err.recover, 2);
	}
	return ov->o;
}

static bool q_trace(void *user, const struct value *obj, struct src_loc l, vec3 org, vec3 dir, vec3 *hit,
		    vec3 *normal)
{
	struct front *F = user;
	const struct scene_object *o = q_obj(F, obj, l);
	if (!o)
		return false;
	return F->opts->query.trace(F->opts->query.user, o, org, dir, hit, normal);
}

static bool q_inside(void *user, const struct value *obj, struct src_loc l, vec3 p)
{
	struct front *F = user;
	const struct scene_object *o = q_obj(F, obj, l);
	if (!o)
		return false;
	/* POV-Ray's patch objects have no inside */
	if (o->kind == SHAPE_TRIANGLE || o->kind == SHAPE_SMOOTH_TRIANGLE || o->kind == SHAPE_BICUBIC ||
	    (o->kind == SHAPE_MESH && !o->u.mesh->has_inside_vector))
		fail_at(F, l, "'inside' needs a solid object: a triangle, bicubic_patch or mesh without inside_vector "
			"has no inside");
	return F->opts->query.inside(F->opts->query.user, o, p);
}

static void q_bounds(void *user, const struct value *obj, struct src_loc l, vec3 *lo, vec3 *hi)
{
	struct front *F = user;
	const struct scene_object *o = q_obj(F, obj, l);
	if (!o) {
		*lo = v3(-HUGE_BOX, -HUGE_BOX, -HUGE_BOX);
		*hi = v3(HUGE_BOX, HUGE_BOX, HUGE_BOX);
		return;
	}
	F->opts->query.bounds(F->opts->query.user, o, lo, hi);
}

static vec3 q_vturb(void *user, vec3 p, int octaves, double omega, double lambda)
{
	struct front *F = user;
	return F->opts->query.vturbulence(F->opts->query.user, p, octaves, omega, lambda);
}

void front_query_env(struct front *F)
{
	struct eval_env *E = &F->ev;
	const struct compile_query *q = &F->opts->query;
	E->file_exists = q_file_exists;
	E->obj_trace = q->trace ? q_trace : NULL;
	E->obj_inside = q->inside ? q_inside : NULL;
	E->obj_bounds = q->bounds ? q_bounds : NULL;
	E->vturbulence = q->vturbulence ? q_vturb : NULL;
}
