/* blkmemo.c - the block memo: what a constant block of a loop or macro
 * body made the first time, kept, so that the next passes take it without
 * parsing the block again.
 *
 * A block (the items of a finish { } after its '{', through its '}') is
 * constant when its tokens are numbers, punctuation other than '#' and
 * keywords whose value cannot change while the scene is read (not
 * version, now): no identifier (so no macro call and no binding), no
 * string, no directive.  Read from one reader's token array, such a block
 * gives the same item from the same base item on every pass: its
 * tokens are the same (a token's address is never reused, lex.h), and so
 * are what they mean.  A pass that warned, marked a feature strahl does not
 * model, met an error or ran while features are being collected keeps
 * nothing, so every message and mark still comes on every pass.
 *
 * Taking a memo moves the stream past the block as reading it would: the
 * reader's position, the brace balance and the open-brace stack, the
 * token count (and its cancel poll), the last tokens the statement grammar
 * saw. */
#include <stdlib.h>
#include <string.h>

#include "front/parse_int.h"

struct blkmemo {
	const struct token *tok; /* the block's first token; NULL: empty slot */
	int kind;                /* what the block is (BM_FINISH ...) */
	uint32_t len;            /* tokens through its '}' */
	int depth, map_depth;    /* F->lim's when it was read */
	size_t size;             /* bytes of base and res */
	void *base, *res;        /* the base item and the item it made (compiler arena) */
};

static size_t bm_slot(const struct front *F, const struct token *t, int kind)
{
	uintptr_t h = ((uintptr_t)t >> 3) * 2654435761u + (uintptr_t)kind;
	return (size_t)(h ^ (h >> 15)) & (F->bm.cap - 1);
}

static struct blkmemo *bm_find(struct front *F, const struct token *t, int kind)
{
	size_t i;
	if (!F->bm.cap)
		return NULL;
	for (i = bm_slot(F, t, kind);; i = (i + 1) & (F->bm.cap - 1)) {
		struct blkmemo *m = &F->bm.v[i];
		if (!m->tok || (m->tok == t && m->kind == kind))
			return m;
	}
}

void bm_free(struct front *F)
{
	free(F->bm.v);
	F->bm.v = NULL;
	F->bm.n = F->bm.cap = 0;
}

/* a word whose meaning cannot change while the scene is read */
static bool steady_word(const struct token *t)
{
	int kw = t->u.name->kw;
	return kw >= 0 && kw != KW_version && kw != KW_now;
}

/* Whether the stream stands at a block's first token, straight in the top
 * reader's token array, in a loop or macro body; *mark: that state, for
 * bm_take and bm_keep. */
bool bm_begin(struct front *F, struct bm_mark *mark)
{
	struct reader *r = rd_top(F);
	if (F->st.npush || F->opts->features || F->err.stop || !replaying(F, r))
		return false;
	if (r->kind == RD_MACRO && r->pos >= r->end)
		return false;
	mark->nrd = F->st.nrd;
	mark->kind = r->kind;
	mark->file = r->file;
	mark->macro = r->kind == RD_MACRO ? r->macro : NULL; /* (a file's reader has none set) */
	mark->pos = r->pos;
	mark->tok = &rd_tokens(F, r)[r->pos];
	mark->msgs = F->err.diag.nerrors + F->err.diag.nwarnings;
	return true;
}

/* The memo of the block at mark (begun with bm_begin) made from base, or
 * NULL.  When there is one, the stream has moved past the block. */
const void *bm_take(struct front *F, int kind, const struct bm_mark *mark, const void *base, size_t size)
{
	struct blkmemo *m = bm_find(F, mark->tok, kind);
	struct reader *r = rd_top(F);
	const struct token *last;
	unsigned long t0;
	if (!m || !m->tok || m->size != size || memcmp(m->base, base, size) != 0 ||
	    F->lim.depth > m->depth || F->lim.map_depth > m->map_depth)
		return NULL;
	rd_need(F, r, m->len);
	last = &rd_tokens(F, r)[r->pos + m->len - 1];
	r->pos += m->len;
	t0 = F->st.ticks;
	F->st.ticks += m->len;
	if ((t0 >> 12) != (F->st.ticks >> 12) && F->opts->cancel && *F->opts->cancel) {
		struct src_loc none = { 0, 0, 0 };
		diag_msg(&F->err.diag, DIAG_ERROR, none, "interrupted");
		F->err.stop = true;
		longjmp(*F->err.recover, 1);
	}
	/* the block's braces pair up but for its '}' */
	F->err.bal--;
	if (F->err.nbrace)
		F->err.nbrace--;
	F->st.tv_last = last;
	F->it.prev.t = m->len > 1 ? last - 1 : mark->tok - 1;
	F->it.prev.val = NULL;
	F->it.last.t = last;
	F->it.last.val = NULL;
	return m->res;
}

/* After the block at mark was read: whether it was constant, read whole
 * from the reader bm_begin saw, with no message; then base and res are
 * kept for the next passes. */
void bm_keep(struct front *F, int kind, const struct bm_mark *mark, const void *base, const void *res,
	     size_t size)
{
	struct reader *r = rd_top(F);
	const struct token *tok;
	struct blkmemo *m;
	size_t i, len;
	if (F->st.nrd != mark->nrd || r->kind != mark->kind || r->file != mark->file ||
	    (r->kind == RD_MACRO && r->macro != mark->macro) ||
	    F->st.npush || r->pos <= mark->pos || F->err.diag.nerrors + F->err.diag.nwarnings != mark->msgs)
		return;
	tok = rd_tokens(F, r);
	len = r->pos - mark->pos;
	if (&tok[mark->pos] != mark->tok || len > UINT32_MAX || F->it.last.t != &tok[r->pos - 1] ||
	    !is_punct(&tok[r->pos - 1], '}'))
		return;
	for (i = mark->pos; i < r->pos; i++) {
		const struct token *t = &tok[i];
		if (t->kind != TK_NUM && t->kind != TK_PUNCT && !(t->kind == TK_WORD && steady_word(t)))
			return;
	}
	if ((F->bm.n + 1) * 2 > F->bm.cap) {
		size_t oc = F->bm.cap, k;
		struct blkmemo *old = F->bm.v;
		F->bm.cap = oc ? oc * 2 : 64;
		F->bm.v = xmalloc(F->bm.cap * sizeof *F->bm.v);
		memset(F->bm.v, 0, F->bm.cap * sizeof *F->bm.v);
		for (k = 0; k < oc; k++)
			if (old[k].tok)
				*bm_find(F, old[k].tok, old[k].kind) = old[k];
		free(old);
	}
	m = bm_find(F, mark->tok, kind);
	if (!m->tok)
		F->bm.n++;
	if (!m->tok || m->size != size) { /* a slot's memory serves every pass */
		m->base = fa(F, size);
		m->res = fa(F, size);
	}
	m->tok = mark->tok;
	m->kind = kind;
	m->len = (uint32_t)len;
	m->depth = F->lim.depth;
	m->map_depth = F->lim.map_depth;
	m->size = size;
	memcpy(m->base, base, size);
	memcpy(m->res, res, size);
}
