/* ast.h - the expression tree that grammar/expr.y builds and src/eval
 * evaluates.
 *
 * The bison parser reads one expression at a time from the token stream
 * (the directive and macro layer of src/front/stream.c, which runs directives between
 * any two tokens, as POV-Ray's tokenizer does) and hands back a tree; the
 * evaluator turns it into a number, vector, colour or string.  Identifier
 * leaves carry a copy of the value their name had when the token was read,
 * which gives POV-Ray's snapshot rule (sphere { R, 1 #declare R=2; scale R })
 * although evaluation comes after the whole expression has been parsed.
 *
 * Nodes live in a stack-like pool: ast_mark() before a parse, ast_release()
 * after its evaluation, so a million-iteration #while loop reuses the same
 * few nodes.  Nested parses (a directive inside an expression) are strictly
 * inside the outer one, so the discipline holds.
 */
#ifndef STRAHL_FRONT_AST_H
#define STRAHL_FRONT_AST_H

#include <stddef.h>
#include <stdint.h>

#include "strahl/scene.h"

struct front;
struct token;
struct value;

enum ast_kind {
	AST_NUM,    /* literal or numeric identifier: n, v[] */
	AST_STR,    /* string literal (raw text: tok) */
	AST_SVAL,   /* string identifier: val */
	AST_OTHER,  /* identifier of another type (array, object ...): val */
	AST_CONST,  /* x y z t u v pi true ... clock version: op = keyword */
	AST_UNARY,  /* op '-' '+' '!': a */
	AST_CHAIN,  /* left-associative operators of one level, op = 's' (+ -),
	             * 't' (* /), 'r' (< > = <= >= !=: 'l' 'g' 'n' for the
	             * two-character ones) or 'b' (& |): list of operands,
	             * each but the first with its operator in sep */
	AST_COND,   /* a ? b : c */
	AST_VEC,    /* < list > : list */
	AST_DOT,    /* a . component (op = keyword of the component) */
	AST_CALL,   /* op = keyword: list of arguments */
	AST_UNSUP,  /* a built-in strahl does not model: op = keyword */
	AST_LIST    /* parser only: list, tail, nlist */
};

struct ast {
	uint8_t kind;
	uint8_t sep;          /* list element: the ',' or operator before it */
	uint16_t nlist;
	int op;
	int depth;            /* evaluation depth, against limits.max_nesting */
	struct src_loc loc;   /* the first token */
	struct src_loc cloc;  /* list element: where its sep was */
	struct ast *a, *b, *c;
	struct ast *list;     /* AST_VEC, AST_CALL, AST_CHAIN: first element */
	struct ast *tail;     /* AST_LIST, AST_CHAIN: last element */
	struct ast *next;     /* the next list element */
	const struct token *tok;
	struct value *val;
	int n;
	double v[5];
};

/* a leaf for token t; val is its binding (NULL for literals) */
struct ast *ast_leaf(struct front *F, enum ast_kind k, const struct token *t, struct value *val);
struct ast *ast_node(struct front *F, enum ast_kind k, int op, struct src_loc l,
	struct ast *a, struct ast *b, struct ast *c);
/* a list holder (AST_LIST) of one element, and appending to it */
struct ast *ast_list1(struct front *F, struct ast *e);
struct ast *ast_append(struct front *F, struct ast *list, struct ast *e, int sep, struct src_loc cl);
/* left op right, extending left when it is a chain of the same level, so
 * that 1+1+...+1 is one flat node that the evaluator walks in a loop */
struct ast *ast_chain(struct front *F, int level, struct ast *left, int op, struct src_loc ol, struct ast *right);
/* A parenthesised expression counts 5 against the nesting limit, as a
 * level of POV-Ray's expression parser costs several C frames there. */
struct ast *ast_paren(struct front *F, struct ast *e);

size_t ast_mark(struct front *F);
void ast_release(struct front *F, size_t mark);
void ast_pool_free(struct front *F);

#endif
