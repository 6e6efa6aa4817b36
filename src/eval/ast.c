/* ast.c - building expression trees for grammar/expr.y (see ast.h). */
#include <stdlib.h>
#include <string.h>

#include "eval/ast.h"
#include "eval/env.h"
#include "util/arena.h"

#define AST_CHUNK 1024u

static struct ast *ast_alloc(struct ast_pool *P)
{
	size_t c = P->used / AST_CHUNK, i = P->used % AST_CHUNK;
	struct ast *n;
	if (c == P->nchunk) {
		P->chunk = xrealloc(P->chunk, (c + 1) * sizeof *P->chunk);
		P->chunk[c] = xmalloc(AST_CHUNK * sizeof **P->chunk);
		P->nchunk = c + 1;
	}
	P->used++;
	n = &P->chunk[c][i];
	/* every field but the number, which only numeric leaves use */
	n->sep = 0;
	n->nlist = 0;
	n->op = 0;
	n->a = n->b = n->c = n->list = n->tail = n->next = NULL;
	n->lit = 0;
	n->tok = NULL;
	n->str = NULL;
	n->val = NULL;
	n->n = 0;
	return n;
}

size_t ast_mark(struct ast_pool *P)
{
	return P->used;
}

void ast_release(struct ast_pool *P, size_t mark)
{
	if (mark < P->used)
		P->used = mark;
}

void ast_pool_free(struct ast_pool *P)
{
	size_t i;
	for (i = 0; i < P->nchunk; i++)
		free(P->chunk[i]);
	free(P->chunk);
	P->chunk = NULL;
	P->nchunk = P->used = 0;
}

static void depth_check(struct ast_pool *P, struct ast *n)
{
	if (*P->depth + n->depth > P->max_nesting)
		eval_fail(P->env, n->loc,
			"expression nested too deeply (limit %d, each '(' counting 5; raise it with --max-nesting)",
			P->max_nesting);
}

struct ast *ast_leaf(struct ast_pool *P, enum ast_kind k, struct src_loc l)
{
	struct ast *n = ast_alloc(P);
	n->kind = (uint8_t)k;
	n->loc = l;
	n->depth = 1;
	return n;
}

static int ast_dmax(const struct ast *a, int d)
{
	return a && a->depth > d ? a->depth : d;
}

struct ast *ast_node(struct ast_pool *P, enum ast_kind k, int op, struct src_loc l,
	struct ast *a, struct ast *b, struct ast *c)
{
	struct ast *n = ast_alloc(P);
	n->kind = (uint8_t)k;
	n->op = op;
	n->loc = l;
	n->a = a;
	n->b = b;
	n->c = c;
	n->depth = ast_dmax(c, ast_dmax(b, ast_dmax(a, 0))) + 1;
	depth_check(P, n);
	return n;
}

struct ast *ast_list1(struct ast_pool *P, struct ast *e)
{
	struct ast *n = ast_alloc(P);
	n->kind = AST_LIST;
	n->loc = e->loc;
	n->list = n->tail = e;
	n->nlist = 1;
	n->depth = e->depth;
	return n;
}

struct ast *ast_append(struct ast_pool *P, struct ast *list, struct ast *e, int sep, struct src_loc cl)
{
	(void)P;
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

struct ast *ast_chain(struct ast_pool *P, int level, struct ast *left, int op, struct src_loc ol, struct ast *right)
{
	struct ast *n = left;
	if (left->kind != AST_CHAIN || left->op != level) {
		n = ast_alloc(P);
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
		depth_check(P, n);
	}
	return n;
}

struct ast *ast_paren(struct ast_pool *P, struct ast *e)
{
	e->depth += 5;
	depth_check(P, e);
	return e;
}
