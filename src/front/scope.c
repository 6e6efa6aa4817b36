/* scope.c - scopes and bindings: #declare and #local names, their values. */

#include "front/parse_int.h"

void scope_push(struct front *F)
{
	if (F->sc.nscopes == F->sc.capscopes) {
		F->sc.capscopes = F->sc.capscopes ? F->sc.capscopes * 2 : 16;
		F->sc.scopes = xrealloc(F->sc.scopes, (size_t)F->sc.capscopes * sizeof *F->sc.scopes);
	}
	F->sc.scopes[F->sc.nscopes++].list = NULL;
}

void scope_pop(struct front *F)
{
	struct scope *s = &F->sc.scopes[--F->sc.nscopes];
	struct binding *b;
	for (b = s->list; b; b = b->snext) {
		/* unlink b from its name's chain (it is normally the top) */
		struct binding **pp = &b->name->bind;
		if (b->ref && b->ref->elem)
			*b->ref->elem = b->ref->val; /* M(A[i]) assigned its parameter */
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
	b->snext = F->sc.scopes[scope].list;
	F->sc.scopes[scope].list = b;
	if (scope == F->sc.nscopes - 1 || !nm->bind) {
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
	declare_local_in(F, nm, v, F->sc.nscopes - 1);
}

/* #local into scope top (the newest when the declaration began) */
void declare_local_in(struct front *F, struct name *nm, struct value *v, int top)
{
	if (top > F->sc.nscopes - 1)
		top = F->sc.nscopes - 1;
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
