/* syntax.c - diagnostics: located errors and warnings, the notes of the
 * include and macro context, token descriptions and the wording of syntax
 * errors. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "front/fileio.h"
#include "front/parse_int.h"

/* ---- diagnostics ------------------------------------------------------- */

const struct diag_file *dfile(void *user, unsigned idx)
{
	struct front *F = user;
	return idx < F->src.nfiles ? &F->src.dfiles[idx] : NULL;
}

void context_notes(struct front *F)
{
	int i;
	const struct reader *rd = F->st.rd;
	int nrd = F->st.nrd;
	if (F->ex.yy_use_ctx) {
		/* an expression evaluated after its parse read past the end of
		 * the macro or file it came from: the readers of that moment */
		rd = F->ex.yy_ctx;
		nrd = F->ex.yy_nctx;
	}
	for (i = nrd - 1; i > 0; i--) {
		const struct reader *r = &rd[i];
		if (nrd > 12 && i == nrd - 6) {
			struct src_loc none = { 0, 0, 0 };
			diag_msg(&F->err.diag, DIAG_NOTE, none, "(%d more nested macro calls or includes)", nrd - 11);
			i = 6;
			continue;
		}
		if (r->kind == RD_MACRO)
			diag_msg(&F->err.diag, DIAG_NOTE, r->from, "in macro '%s' called here", r->macro->name->s);
		else
			diag_msg(&F->err.diag, DIAG_NOTE, r->from, "in file included from here");
	}
	F->ex.yy_use_ctx = false;
}

void check_error_limit(struct front *F)
{
	if (F->err.diag.nerrors >= F->opts->limits.max_errors && !F->err.stop) {
		struct src_loc none = { 0, 0, 0 };
		F->err.stop = true;
		diag_msg(&F->err.diag, DIAG_NOTE, none, "too many errors (%d), stopping", F->err.diag.nerrors);
		F->err.diag.nerrors--; /* the note is not an error */
		F->err.diag.nerrors++;
	}
}

/* An error with the notes of where it was reached from, counted against
 * limits.max_errors. */
static void report_error(struct front *F, struct src_loc l, const char *fmt, va_list ap)
{
	diag_vmsg(&F->err.diag, DIAG_ERROR, l, fmt, ap);
	context_notes(F);
	check_error_limit(F);
}

/* A warning: parsing goes on. */
void front_warn(struct front *F, struct src_loc l, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	diag_vmsg(&F->err.diag, DIAG_WARNING, l, fmt, ap);
	va_end(ap);
}

#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
void note_at(struct front *F, struct src_loc l, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	diag_vmsg(&F->err.diag, DIAG_NOTE, l, fmt, ap);
	va_end(ap);
}

/* An error that abandons the current statement. */
void front_fail(struct front *F, struct src_loc l, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	report_error(F, l, fmt, ap);
	va_end(ap);
	longjmp(*F->err.recover, 1);
}

/* An error after which parsing goes on. */
#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
void error_at(struct front *F, struct src_loc l, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	report_error(F, l, fmt, ap);
	va_end(ap);
	if (F->err.stop)
		longjmp(*F->err.recover, 1);
}

static const char *kind_name(enum vkind k, int n)
{
	switch (k) {
	case V_NUM:
		return n == 1 ? "float" : n == 5 ? "colour" : "vector";
	case V_STR: return "string";
	case V_OBJ: return "object";
	case V_TEX: return "texture";
	case V_PIG: return "pigment";
	case V_FIN: return "finish";
	case V_INT: return "interior";
	case V_CAM: return "camera";
	case V_XF: return "transform";
	case V_CMAP: return "color_map";
	case V_MACRO: return "macro";
	case V_ARRAY: return "array";
	case V_SKY: return "sky_sphere";
	case V_FOG: return "fog";
	case V_MEDIA: return "media";
	case V_RAINBOW: return "rainbow";
	case V_MAT: return "material";
	case V_NRM: return "normal";
	case V_SPLINE: return "spline";
	case V_FN: return "function";
	case V_UNSUP: return "unsupported";
	case V_FILE: return "file";
	}
	return "value";
}

static const char *describe(struct front *F, struct tv t)
{
	char *b = fa(F, 300);
	switch (t.t->kind) {
	case TK_EOF: return "end of file";
	case TK_NUM: return "a number";
	case TK_STR: return "a string";
	case TK_LE: return "'<='";
	case TK_GE: return "'>='";
	case TK_NE: return "'!='";
	case TK_HASH: return "'#'";
	case TK_ERROR: return "an invalid token";
	case TK_PUNCT:
		snprintf(b, 300, "'%c'", t.t->ch);
		return b;
	case TK_WORD:
		if (t.t->u.name->kw >= 0)
			snprintf(b, 300, "keyword '%s'", t.t->u.name->s);
		else if (!t.val)
			snprintf(b, 300, "undeclared identifier '%s'", t.t->u.name->s);
		else
			snprintf(b, 300, "%s identifier '%s'", kind_name(t.val->k, t.val->n), t.t->u.name->s);
		return b;
	}
	return "?";
}

/* "did you mean" for a misspelt keyword or identifier */
void suggest(struct front *F, struct tv t)
{
	const char *s, *best = NULL;
	int bd, k, i;
	if (t.t->kind != TK_WORD || t.t->u.name->kw >= 0 || t.val)
		return;
	s = t.t->u.name->s;
	if (strlen(s) < 3)
		return;
	bd = strlen(s) <= 4 ? 1 : 2;
	for (k = 0; k < KW_COUNT; k++) {
		int d = diag_edit_distance(s, kw_name(k), bd);
		if (d <= bd && (d < bd || !best)) {
			bd = d;
			best = kw_name(k);
		}
	}
	for (i = 0; i < F->sc.nscopes; i++) {
		struct binding *b;
		for (b = F->sc.scopes[i].list; b; b = b->snext) {
			int d = diag_edit_distance(s, b->name->s, bd);
			if (d <= bd && (d < bd || !best) && strcmp(s, b->name->s) != 0) {
				bd = d;
				best = b->name->s;
			}
		}
	}
	if (best)
		note_at(F, tloc(t.t), "did you mean '%s'?", best);
}

#if defined(__GNUC__)
__attribute__((noreturn))
#endif
void fail_expected(struct front *F, struct tv t, const char *what)
{
	struct src_loc l = tloc(t.t);
	if (t.t->kind == TK_ERROR)
		fail_silent(F);
	if (t.val && t.val->k == V_UNSUP && t.val->unsup) {
		diag_msg(&F->err.diag, DIAG_ERROR, l, "'%s' is not supported by strahl", t.val->unsup->what);
		note_at(F, t.val->unsup->loc, "'%s' was declared here", t.t->u.name->s);
		context_notes(F);
		check_error_limit(F);
		longjmp(*F->err.recover, 2);
	}
	if (t.t->kind == TK_WORD && t.t->u.name->kw < 0 && !t.val)
		diag_msg(&F->err.diag, DIAG_ERROR, l, "undeclared identifier '%s' (expected %s)", t.t->u.name->s, what);
	else
		diag_msg(&F->err.diag, DIAG_ERROR, l, "expected %s, found %s", what, describe(F, t));
	suggest(F, t);
	if ((t.t->kind == TK_EOF || is_stmt_start(t)) && F->err.nbrace)
		note_at(F, F->err.brace[F->err.nbrace - 1], "to match this '{'");
	context_notes(F);
	check_error_limit(F);
	longjmp(*F->err.recover, 2);
}

/* ---- the evaluator's error hooks (struct eval_env) ---- */

static void ev_verror(void *user, struct src_loc l, const char *fmt, va_list ap)
{
	report_error(user, l, fmt, ap);
}

static void ev_vwarn(void *user, struct src_loc l, const char *fmt, va_list ap)
{
	struct front *F = user;
	diag_vmsg(&F->err.diag, DIAG_WARNING, l, fmt, ap);
}

static void ev_abandon(void *user)
{
	struct front *F = user;
	longjmp(*F->err.recover, 1);
}

static void ev_fail_found(void *user, const struct ast *leaf, const char *what)
{
	front_fail_tok(user, leaf->tok, leaf->val, what);
}

/* The evaluator's environment and the expression trees' pool, from F's
 * options; F->ev.version is then the #version in force. */
void front_eval_env(struct front *F)
{
	struct eval_env *E = &F->ev;
	E->arena = F->arena;
	E->max_string_length = F->opts->limits.max_string_length;
	E->clock = F->opts->clock;
	E->clock_on = F->opts->clock_on;
	E->version = 370;
	E->user = F;
	E->verror = ev_verror;
	E->vwarn = ev_vwarn;
	E->abandon = ev_abandon;
	E->fail_found = ev_fail_found;
	front_query_env(F);
	F->ex.pool.depth = &F->lim.depth;
	F->ex.pool.max_nesting = F->opts->limits.max_nesting;
	F->ex.pool.env = E;
}

void front_fail_tok(struct front *F, const struct token *t, struct value *val, const char *what)
{
	struct tv tv;
	tv.t = t;
	tv.val = val;
	fail_expected(F, tv, what);
}

/* The parser's own message: what the grammar expected at the token it
 * could not take (F->ex.yy_last), in the words of the hand-written items. */
void front_syntax_error(struct front *F, struct src_loc l, const char *msg, const int *kinds, int n)
{
	char what[160];
	int i;
	bool expr = false, str = false;
	size_t k = 0;
	if (msg) /* bison's own: its stack is exhausted */
		fail_at(F, l, "expression nested too deeply for the parser (%s)", msg);
	/* a call of a function strahl lacks, where the grammar cannot stop
	 * before its '(' (#if (inside(O, P))): refused by name */
	if (F->ex.yy_last.t && tpunct(F->ex.yy_last, '(') && expr_unsup_fn(F->ex.yy_prev.t))
		fail_at(F, tloc(F->ex.yy_prev.t), "'%s' is not supported by strahl",
			F->ex.yy_prev.t->u.name->s);
	if (F->ex.yy_prev.t && F->ex.yy_prev.val && F->ex.yy_prev.val->k == V_SPLINE && !tpunct(F->ex.yy_last, '(')) {
		char after[128];
		snprintf(after, sizeof after, "'(' after the spline '%.60s' (its value is S(t))", F->ex.yy_prev.t->u.name->s);
		fail_expected(F, F->ex.yy_last, after);
	}
	what[0] = 0;
	for (i = 0; i < n; i++)
		if (kinds[i] == 'K') /* the kind of S(t, kind) */
			fail_expected(F, F->ex.yy_last, "linear_spline, quadratic_spline, cubic_spline or natural_spline");
	for (i = 0; i < n; i++)
		if (kinds[i] == 'N')
			expr = true;
		else if (kinds[i] == 'S')
			str = true;
	/* closers first ("')' or a numeric expression"); a ',' where a value
	 * may follow anyway is optional and not worth naming */
	for (i = 0; i < n && k + 24 < sizeof what; i++) {
		int c = kinds[i];
		if (c <= 0 || !strchr(")>]:,", c) || ((expr || str) && c == ','))
			continue;
		k += (size_t)snprintf(what + k, sizeof what - k, "%s'%c'", k ? " or " : "", c);
	}
	if (expr || str || !k)
		snprintf(what + k, sizeof what - k, "%s%s", k ? " or " : "",
			 str && !expr ? "a string expression" : "a numeric expression");
	fail_expected(F, F->ex.yy_last, what);
}

/* ---- syntax errors ---- */

const char *tok_text(struct tv t)
{
	return t.t->kind == TK_WORD ? t.t->u.name->s : "";
}

/* What item_syntax_error says was expected, by the grammar's flags: the
 * first row whose flags are all in want (and none of its "none") wins. */
enum { IWT_PLAIN, IWT_UNBALANCED, IWT_WHAT, IWT_AFTER_WORD };
static const struct iw_row {
	unsigned all, none;
	unsigned char how;  /* IWT_UNBALANCED: a stray '}' is named; IWT_WHAT:
	                     * the object's keyword follows; IWT_AFTER_WORD:
	                     * want is exactly all, after a word, which follows */
	const char *text;
} iw_rows[] = {
	{ IW_ITEM, 0, IWT_UNBALANCED, "an object, a directive or a scene item" },
	{ IW_DEFAULT, 0, IWT_PLAIN, "'texture', 'pigment' or 'finish' in '#default'" },
	{ IW_FOG, 0, IWT_PLAIN, "a fog item or '}'" },
	{ IW_CAMERA, 0, IWT_PLAIN, "a camera item or '}'" },
	{ IW_LIGHT, 0, IWT_PLAIN, "a light_source item or '}'" },
	{ IW_GLOBAL, 0, IWT_PLAIN, "a global_settings item or '}'" },
	{ IW_TEXTURE, 0, IWT_PLAIN, "a texture item or '}'" },
	{ IW_FINISH, 0, IWT_PLAIN, "a finish item or '}'" },
	{ IW_REFLECTION, 0, IWT_PLAIN, "a reflection item or '}'" },
	{ IW_IRID, 0, IWT_PLAIN, "'thickness', 'turbulence' or '}' in 'irid'" },
	{ IW_FLT_KW, 0, IWT_PLAIN, "an interior item or '}'" },
	{ IW_MODIFIER | IW_COLOUR_KW, 0, IWT_PLAIN, "a sky_sphere item or '}'" },
	{ IW_MODIFIER, IW_XF, IWT_PLAIN, "'texture', 'interior' or '}' in 'material'" },
	{ IW_MODIFIER, 0, IWT_WHAT, "an object modifier or '}' to close '" }, /* INVERSE is one too */
	{ IW_XF_BLOCK, 0, IWT_PLAIN, "a transformation or '}' in 'transform'" },
	{ IW_XF, 0, IWT_PLAIN, "a transformation or '}' (only transformations may follow a camera identifier)" },
	{ IW_XF_ID | IW_LBRACE, 0, IWT_PLAIN, "'{' or a transform identifier after 'transform'" },
	{ IW_VALUE, 0, IWT_PLAIN, "a numeric expression" },
	{ IW_OBJECT | IW_RBRACE, 0, IWT_PLAIN, "an object or '}'" },
	{ IW_OBJECT, 0, IWT_PLAIN, "an object" },
	{ IW_LBRACE, 0, IWT_AFTER_WORD, "'{' after '" },
	{ IW_LBRACE, 0, IWT_PLAIN, "'{'" },
	{ IW_RBRACE, 0, IWT_PLAIN, "'}'" },
};

void item_syntax_error(struct front *F, unsigned want)
{
	struct tv t = F->it.last, p = F->it.prev;
	char w[160];
	const char *what = F->it.ncur ? cur(F)->what : NULL;
	size_t i;
	if (tkw(t) == KW_bokeh && (want & IW_CAMERA)) /* focal blur's aperture shape */
		fail_at(F, tloc(t.t), "'bokeh' is not supported by strahl");
	if (tkw(t) == KW_open && (want & IW_MODIFIER))
		fail_at(F, tloc(t.t), "'open' must follow the last radius of a cylinder or cone");
	if (what && strcmp(what, "light_group") == 0 && (want & (IW_XF | IW_OBJECT)))
		fail_expected(F, t, "an object, a light_source, a transformation, 'global_lights', 'photons' "
			      "or '}' in 'light_group'");
	snprintf(w, sizeof w, "something else");
	for (i = 0; i < sizeof iw_rows / sizeof iw_rows[0]; i++) {
		const struct iw_row *r = &iw_rows[i];
		if (r->how == IWT_AFTER_WORD ? want != r->all || !p.t || p.t->kind != TK_WORD
		    : (want & r->all) != r->all || (want & r->none))
			continue;
		if (r->how == IWT_UNBALANCED)
			snprintf(w, sizeof w, "%s%s", r->text, tpunct(t, '}') ? " (unbalanced '}')" : "");
		else if (r->how == IWT_WHAT)
			snprintf(w, sizeof w, "%s%s'", r->text, what ? what : "object");
		else if (r->how == IWT_AFTER_WORD)
			snprintf(w, sizeof w, "%s%s'", r->text, tok_text(p));
		else
			snprintf(w, sizeof w, "%s", r->text);
		break;
	}
	fail_expected(F, t, w);
}
