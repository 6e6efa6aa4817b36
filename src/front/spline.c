/* spline.c - spline { } as POV-Ray 3.7 reads it, the right side of a
 * declaration:
 *   spline { [S] [linear_spline | quadratic_spline | cubic_spline |
 *            natural_spline]... T, V [,] T, V [,] ... }
 * S a spline identifier: a copy of it that the entries extend (and the
 * kind changes); the last kind word wins.  V is a float or a vector of
 * 2 to 5 terms (a float counts as two terms).  The value is a sealed
 * struct vspline (eval/spline.h), which S(t) and S(t, kind) evaluate. */
#include "front/parse_int.h"

static bool kind_word(struct tv t, enum vspline_kind *k)
{
	switch (tkw(t)) {
	case KW_linear_spline: *k = VSPLINE_LINEAR; return true;
	case KW_quadratic_spline: *k = VSPLINE_QUADRATIC; return true;
	case KW_cubic_spline: *k = VSPLINE_CUBIC; return true;
	case KW_natural_spline: *k = VSPLINE_NATURAL; return true;
	default: return false;
	}
}

/* after "spline {" */
struct vspline *parse_spline_body(struct front *F, struct src_loc l)
{
	struct vspline *s = NULL;
	enum vspline_kind kind = VSPLINE_LINEAR;
	struct tv t = peek(F);
	(void)l;
	if (t.t->kind == TK_WORD && t.val && t.val->k == V_SPLINE) {
		next(F);
		s = vspline_copy(F->arena, t.val->p);
		kind = s->kind;
	}
	while (kind_word(peek(F), &kind))
		next(F);
	if (!s)
		s = vspline_new(F->arena, kind);
	s->kind = kind;
	while (is_num_start(peek(F))) {
		int terms = 2;
		double par = parse_float(F);
		struct num v;
		optional_comma(F);
		v = parse_sum(F, &terms);
		optional_comma(F);
		vspline_insert(F->arena, s, par, v.v, v.n);
	}
	t = peek(F);
	if (!s->n) {
		if (tpunct(t, '}'))
			fail_at(F, tloc(t.t), "a spline needs at least one entry (a float and a value)");
		fail_expected(F, t, "a spline entry (a float and a value)");
	}
	if (!tpunct(t, '}'))
		fail_expected(F, t, "a spline entry or '}'");
	next(F);
	vspline_seal(s);
	return s;
}
