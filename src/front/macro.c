/* macro.c - macros: #macro definitions and their calls. */
#include <stdint.h>
#include <string.h>

#include "front/parse_int.h"

void dir_macro(struct front *F, struct src_loc at)
{
	struct macro *m = fa(F, sizeof *m);
	struct name *nm = raw_name(F, "#macro");
	struct name *params[256];
	size_t np = 0;
	struct value *v;
	struct binding *b;
	raw_expect(F, '(', nm->s);
	for (;;) {
		const struct token *t = raw_here(F);
		if (is_punct(t, ')'))
			break;
		if (is_punct(t, ','))
			continue;
		if (t->kind != TK_WORD || t->u.name->kw >= 0)
			fail_at(F, tloc(t), "expected a parameter name or ')' in '#macro %s'", nm->s);
		if (np == 256)
			fail_at(F, tloc(t), "too many parameters in '#macro %s' (at most 256)", nm->s);
		params[np++] = t->u.name;
	}
	m->name = nm;
	m->file = rd_top(F)->file;
	m->body = rd_top(F)->pos;
	m->loc = at;
	skip_block(F, at, "#macro", false, false, 0);
	m->end = rd_top(F)->pos - 2;
	m->tok = rd_tokens(F, rd_top(F));
	m->copied = SIZE_MAX;
	if (rd_top(F)->kind == RD_FILE && rd_top(F)->file == F->src.sfile && F->src.lxs) {
		/* the main file's tokens go once read, and a call replays the
		 * body at any time: its own copy, through the '#' 'end' (the
		 * one a definition made here before, the same tokens, when it
		 * runs again in a loop) */
		size_t n = m->end + 2 - m->body;
		const struct macro *old = NULL;
		for (b = nm->bind; b && b->scope != 0; b = b->down)
			;
		if (b && b->val && b->val->k == V_MACRO)
			old = b->val->p;
		if (old && old->file == m->file && old->copied == m->body && old->end == m->end - m->body) {
			m->tok = old->tok;
		} else {
			struct token *c = fa(F, (n + 1) * sizeof *c);
			memcpy(c, m->tok + m->body, n * sizeof *c);
			c[n] = c[n - 1];
			c[n].kind = TK_EOF;
			memset(&c[n].u, 0, sizeof c[n].u);
			m->tok = c;
		}
		m->copied = m->body;
		m->end -= m->body;
		m->body = 0;
	}
	m->nparams = np;
	m->params = fa(F, (np + 1) * sizeof *m->params);
	memcpy(m->params, params, np * sizeof *params);
	v = val_new(F, V_MACRO, at);
	v->p = m;
	for (b = nm->bind; b && b->scope != 0; b = b->down)
		;
	if (b)
		b->val = v;
	else
		bind_new(F, nm, 0, v);
}

void invoke_macro(struct front *F, const struct token *call, struct macro *m)
{
	struct value *vals[256];
	struct binding *refs[256];
	F->st.events++;
	size_t na = 0, i;
	/* a call on the right of '#declare X =': the arguments are values of
	 * their own, never the declaration's scratch number (which a #local in
	 * the body would overwrite) */
	F->decl.rv_scratch_ok = false;
	struct tv t = next(F);
	if (!is_punct(t.t, '('))
		fail_at(F, tloc(t.t), "expected '(' after macro name '%s'", m->name->s);
	for (;;) {
		const struct token *a;
		t = next(F);
		if (is_punct(t.t, ')'))
			break;
		if (is_punct(t.t, ',') && na > 0)
			continue;
		unget(F, t);
		if (na == 256 || na >= m->nparams)
			fail_at(F, tloc(t.t), "too many arguments to macro '%s' (it takes %zu)", m->name->s,
				m->nparams);
		/* exactly one identifier, or one array element (A[i], its
		 * subscripts already read): by reference */
		a = t.t;
		if (F->st.npush == 1 && a->kind == TK_WORD && a->u.name->kw < 0) {
			const struct token *nx = raw_peek_here(F);
			if (is_punct(nx, ',') || is_punct(nx, ')')) {
				struct binding *b = bref(a->u.name->bind);
				F->st.npush--;
				if (!b)
					fail_at(F, tloc(a), "cannot pass uninitialized identifier '%s' as a macro argument",
						a->u.name->s);
				if (F->st.elem && t.val == *F->st.elem) {
					/* the element: a binding of its own, outside any
					 * scope, whose value goes back to the slot at the end */
					b = fa(F, sizeof *b);
					b->name = a->u.name;
					b->elem = F->st.elem;
					b->val = *b->elem;
				}
				refs[na] = b;
				vals[na++] = NULL;
				continue;
			}
		}
		refs[na] = NULL;
		vals[na++] = parse_rvalue(F, tloc(a));
	}
	if (na < m->nparams)
		fail_at(F, tloc(call), "macro '%s' expects %zu arguments but %zu were given", m->name->s,
			m->nparams, na);
	if (F->lim.macro_depth >= F->opts->limits.max_macro_depth)
		fail_at(F, tloc(call), "macro calls nested more than %d deep (raise it with --max-macro-depth)",
			F->opts->limits.max_macro_depth);
	F->lim.macro_depth++;
	rd_push(F, RD_MACRO, m->file, m->body, m->end, tloc(call));
	rd_top(F)->macro = m;
	for (i = 0; i < na; i++) {
		struct binding *b = bind_new(F, m->params[i], F->sc.nscopes - 1, NULL);
		if (refs[i]) {
			b->ref = refs[i];
			b->val = refs[i]->val;
		} else {
			b->val = vals[i];
		}
	}
}
