/* unsup.c - features strahl does not model: refused by name, or carried in
 * values until used. */

#include "front/feature_list.h"
#include "front/parse_int.h"

/* ---- unsupported features -------------------------------------------------- */

void mark_unsup(struct front *F, const struct unsup **u, const char *what, struct src_loc l)
{
	if (u && !*u) {
		struct unsup *x = fa(F, sizeof *x);
		x->what = what;
		x->loc = l;
		*u = x;
	}
}

void inherit_unsup(const struct unsup **u, const struct unsup *from)
{
	if (u && !*u && from)
		*u = from;
}

/* Skip the rest of the current block, through its closing '}'. */
void skip_rest(struct front *F)
{
	int depth = 0;
	for (;;) {
		struct tv t = next(F);
		if (t.t->kind == TK_EOF)
			fail_expected(F, t, "'}'");
		if (tpunct(t, '{'))
			depth++;
		else if (tpunct(t, '}') && depth-- == 0)
			return;
	}
}

/* Skip one balanced "{ ... }" if it comes next. */
void skip_braces(struct front *F)
{
	if (accept_punct(F, '{'))
		skip_rest(F);
}

void error_unsup(struct front *F, const struct unsup *u, struct src_loc use)
{
	if (use.line && (use.line != u->loc.line || use.col != u->loc.col || use.file != u->loc.file)) {
		diag_msg(&F->err.diag, DIAG_ERROR, use, "'%s' is not supported by strahl", u->what);
		note_at(F, u->loc, "'%s' appears here", u->what);
	} else {
		diag_msg(&F->err.diag, DIAG_ERROR, u->loc, "'%s' is not supported by strahl", u->what);
	}
	context_notes(F);
	check_error_limit(F);
}

void item_unsupported(struct front *F, struct tv kw)
{
	fail_at(F, tloc(kw.t), "'%s' is not supported by strahl", tok_text(kw));
}

/* ---- what the parser refuses, from the features table (feature_list.h) ---- */

/* a shape strahl does not model */
bool is_unsup_shape(int kw)
{
	switch (kw) {
#define FEATURE_(k, kind, modelled) case KW_##k: return FK_##kind == FK_SHAPE && !(modelled);
	FEATURES(FEATURE_)
#undef FEATURE_
	default:
		return false;
	}
}

/* a pigment pattern strahl does not model: the table's, and the pattern
 * meaning of 'cubic' (the table lists the shape; the object pattern is
 * modelled in pigments and textures) */
bool is_unsup_pattern(int kw)
{
	if (kw == KW_cubic)
		return true;
	switch (kw) {
#define FEATURE_(k, kind, modelled) case KW_##k: return FK_##kind == FK_PATTERN && !(modelled);
	FEATURES(FEATURE_)
#undef FEATURE_
	default:
		return false;
	}
}

/* a normal pattern strahl does not model */
bool is_unsup_normal_pattern(int kw)
{
	switch (kw) {
#define FEATURE_(k, kind, modelled) case KW_##k: return !(modelled) || is_unsup_pattern(kw);
	NORMAL_FEATURES(FEATURE_)
#undef FEATURE_
	default:
		return is_unsup_pattern(kw);
	}
}
