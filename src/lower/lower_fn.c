/* lower_fn.c - user functions for the tracer (lower_fn.h).  A function
 * that reaches a pigment function (FN_PIG, directly or through calls) is
 * copied, with its callees, so that each FN_PIG names a copy of the
 * pigment function whose pig is the render form's pigment (lowered in its
 * own space: the point goes in as the function receives it).  The others
 * are shared as the front end made them.  lower_function does it for one
 * function alone, for the calls made while the scene is read. */
#include "lower/lower_fn.h"

#include <stdlib.h>
#include <string.h>

#include "strahl/lower.h"
#include "util/arena.h"

#define MEMO 64

struct memo {
	const struct fn_code *from[MEMO];
	const struct fn_code *to[MEMO];
	int n;
};

static const struct fn_code *reloc(struct lctx *L, const struct fn_code *f, struct memo *m)
{
	struct fn_code *c;
	struct fn_ins *ins;
	int i;
	if (!f || !f->has_pig)
		return f;
	for (i = 0; i < m->n; i++)
		if (m->from[i] == f)
			return m->to[i];
	c = lalloc(L, sizeof *c);
	*c = *f;
	if (m->n < MEMO) {
		m->from[m->n] = f;
		m->to[m->n] = c;
		m->n++;
	}
	if (f->pig) {
		bool opaque = true;
		vec3 o = L->rf->origin;
		L->rf->origin = v3(0, 0, 0);
		c->pig = lower_pig(L, f->pig, &opaque);
		L->rf->origin = o;
	}
	ins = lalloc(L, (size_t)f->nins * sizeof *ins);
	memcpy(ins, f->ins, (size_t)f->nins * sizeof *ins);
	for (i = 0; i < f->nins; i++)
		if (ins[i].op == FN_CALL || ins[i].op == FN_PIG)
			ins[i].u.f = ins[i].u.f == f ? c : reloc(L, ins[i].u.f, m);
	c->ins = ins;
	return c;
}

const struct fn_code *lower_fn(struct lctx *L, const struct fn_code *f)
{
	struct memo m;
	m.n = 0;
	return reloc(L, f, &m);
}

struct rform *lower_function(const struct scene *sc, const struct fn_code *f, int noise_gen,
			     const struct fn_code **out)
{
	struct arena *a = arena_new();
	struct rform *rf = arena_alloc(a, sizeof *rf);
	struct lctx L;
	memset(rf, 0, sizeof *rf);
	memset(&L, 0, sizeof L);
	rf->arena = a;
	L.rf = rf;
	L.sc = sc;
	L.a = a;
	L.threads = 1;
	L.noise_gen = noise_gen;
	*out = lower_fn(&L, f);
	free(L.slots);
	rf->map_depth = L.max_depth;
	rf->bytes = arena_bytes(a);
	return rf;
}
