/* scope.c - scopes and bindings: #declare and #local names, their values. */

#include "front/parse_int.h"

/* ---- scopes and bindings ------------------------------------------------- */

void scope_push(struct front *F)
{
	if (F->nscopes == F->capscopes) {
		F->capscopes = F->capscopes ? F->capscopes * 2 : 16;
		F->scopes = xrealloc(F->scopes, (size_t)F->capscopes * sizeof *F->scopes);
	}
	F->scopes[F->nscopes++].list = NULL;
}

void scope_pop(struct front *F)
{
	struct scope *s = &F->scopes[--F->nscopes];
	struct binding *b;
	for (b = s->list; b; b = b->snext) {
		/* unlink b from its name's chain (it is normally the top) */
		struct binding **pp = &b->name->bind;
		while (*pp && *pp != b)
			pp = &(*pp)->down;
		if (*pp)
			*pp = b->down;
	}
}

struct binding *bind_new(struct front *F, struct name *nm, int scope, struct value *v)
{
	struct binding *b = fa(F, sizeof *b);
	b->val = v;
	b->name = nm;
	b->scope = scope;
	b->snext = F->scopes[scope].list;
	F->scopes[scope].list = b;
	if (scope == F->nscopes - 1 || !nm->bind) {
		b->down = nm->bind;
		nm->bind = b;
	} else {
		/* insert below every binding of a newer scope */
		struct binding **pp = &nm->bind;
		while (*pp && (*pp)->scope > scope)
			pp = &(*pp)->down;
		b->down = *pp;
		*pp = b;
	}
	return b;
}

/* #declare: update the visible binding, else create a global one. */
struct binding *bref(struct binding *b)
{
	while (b && b->ref)
		b = b->ref;
	return b;
}

void declare_global(struct front *F, struct name *nm, struct value *v)
{
	if (nm->bind)
		bref(nm->bind)->val = v;
	else
		bind_new(F, nm, 0, v);
}

/* #local: the newest scope. */
void declare_local(struct front *F, struct name *nm, struct value *v)
{
	int top = F->nscopes - 1;
	if (nm->bind && nm->bind->scope == top)
		bref(nm->bind)->val = v;
	else
		bind_new(F, nm, top, v);
}

struct value *val_new(struct front *F, enum vkind k, struct src_loc l)
{
	struct value *v = fa(F, sizeof *v);
	v->k = k;
	v->loc = l;
	return v;
}

struct value *val_float(struct front *F, double x, struct src_loc l)
{
	struct value *v = val_new(F, V_NUM, l);
	v->n = 1;
	v->v[0] = x;
	return v;
}
