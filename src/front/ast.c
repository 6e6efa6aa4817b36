/* ast.c - building expression trees for grammar/expr.y (see ast.h). */
#include <stdlib.h>
#include <string.h>

#include "front/ast.h"
#include "front/front.h"
#include "util/arena.h"

#define AST_CHUNK 1024u

static struct ast *ast_alloc(struct front *F)
{
	size_t c = F->ex.ast_used / AST_CHUNK, i = F->ex.ast_used % AST_CHUNK;
	struct ast *n;
	if (c == F->ex.ast_nchunk) {
		F->ex.ast_chunk = xrealloc(F->ex.ast_chunk, (c + 1) * sizeof *F->ex.ast_chunk);
		F->ex.ast_chunk[c] = xmalloc(AST_CHUNK * sizeof **F->ex.ast_chunk);
		F->ex.ast_nchunk = c + 1;
	}
	F->ex.ast_used++;
	n = &F->ex.ast_chunk[c][i];
	/* every field but the number, which only numeric leaves use */
	n->sep = 0;
	n->nlist = 0;
	n->op = 0;
	n->a = n->b = n->c = n->list = n->tail = n->next = NULL;
	n->tok = NULL;
	n->val = NULL;
	n->n = 0;
	return n;
}

size_t ast_mark(struct front *F)
{
	return F->ex.ast_used;
}

void ast_release(struct front *F, size_t mark)
{
	if (mark < F->ex.ast_used)
		F->ex.ast_used = mark;
}

void ast_pool_free(struct front *F)
{
	size_t i;
	for (i = 0; i < F->ex.ast_nchunk; i++)
		free(F->ex.ast_chunk[i]);
	free(F->ex.ast_chunk);
	F->ex.ast_chunk = NULL;
	F->ex.ast_nchunk = F->ex.ast_used = 0;
}

static void depth_check(struct front *F, struct ast *n)
{
	if (F->lim.depth + n->depth > F->opts->limits.max_nesting)
		front_fail(F, n->loc,
			"expression nested too deeply (limit %d, each '(' counting 5; raise it with --max-nesting)",
			F->opts->limits.max_nesting);
}

struct ast *ast_leaf(struct front *F, enum ast_kind k, const struct token *t, struct value *val)
{
	struct ast *n = ast_alloc(F);
	n->kind = (uint8_t)k;
	n->tok = t;
	n->val = val;
	n->loc = tloc(t);
	n->op = front_kw(t);
	n->depth = 1;
	return n;
}

static int ast_dmax(const struct ast *a, int d)
{
	return a && a->depth > d ? a->depth : d;
}

struct ast *ast_node(struct front *F, enum ast_kind k, int op, struct src_loc l,
	struct ast *a, struct ast *b, struct ast *c)
{
	struct ast *n = ast_alloc(F);
	n->kind = (uint8_t)k;
	n->op = op;
	n->loc = l;
	n->a = a;
	n->b = b;
	n->c = c;
	n->depth = ast_dmax(c, ast_dmax(b, ast_dmax(a, 0))) + 1;
	depth_check(F, n);
	return n;
}

struct ast *ast_list1(struct front *F, struct ast *e)
{
	struct ast *n = ast_alloc(F);
	n->kind = AST_LIST;
	n->loc = e->loc;
	n->list = n->tail = e;
	n->nlist = 1;
	n->depth = e->depth;
	return n;
}

struct ast *ast_append(struct front *F, struct ast *list, struct ast *e, int sep, struct src_loc cl)
{
	(void)F;
	e->sep = (uint8_t)sep;
	e->cloc = cl;
	list->tail->next = e;
	list->tail = e;
	if (list->nlist < UINT16_MAX)
		list->nlist++;
	if (e->depth > list->depth)
		list->depth = e->depth;
	return list;
}

struct ast *ast_chain(struct front *F, int level, struct ast *left, int op, struct src_loc ol, struct ast *right)
{
	struct ast *n = left;
	if (left->kind != AST_CHAIN || left->op != level) {
		n = ast_alloc(F);
		n->kind = AST_CHAIN;
		n->op = level;
		n->loc = left->loc;
		n->list = n->tail = left;
		n->depth = left->depth;
	}
	right->sep = (uint8_t)op;
	right->cloc = ol;
	n->tail->next = right;
	n->tail = right;
	if (right->depth + 1 > n->depth) {
		n->depth = right->depth + 1;
		depth_check(F, n);
	}
	return n;
}

struct ast *ast_paren(struct front *F, struct ast *e)
{
	e->depth += 5;
	depth_check(F, e);
	return e;
}
