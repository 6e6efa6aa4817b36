/* ast.h - the expression tree that the front end builds (grammar/expr.y)
 * and src/eval evaluates.
 *
 * The bison parser reads one expression at a time from the token stream
 * (the directive and macro layer of src/front/stream.c, which runs
 * directives between any two tokens, as POV-Ray's tokenizer does) and hands
 * back a tree; the evaluator turns it into a number, vector, colour or
 * string.  Identifier leaves carry a copy of the value their name had when
 * the token was read, which gives POV-Ray's snapshot rule
 * (sphere { R, 1 #declare R=2; scale R }) although evaluation comes after
 * the whole expression has been parsed.
 *
 * Nodes live in a stack-like pool: ast_mark() before a parse, ast_release()
 * after its evaluation, so a million-iteration #while loop reuses the same
 * few nodes.  Nested parses (a directive inside an expression) are strictly
 * inside the outer one, so the discipline holds.
 */
#ifndef STRAHL_EVAL_AST_H
#define STRAHL_EVAL_AST_H

#include <stddef.h>
#include <stdint.h>

#include "eval/value.h"
#include "strahl/scene.h"

struct eval_env;
struct token;   /* the front end's; the evaluator never looks inside */

/* The built-ins the evaluator knows, with how the front end's lexer hands
 * them to the grammar: constants (CONST), functions of one argument (FN1)
 * or several (FN), components after '.' (COMP), and built-ins strahl does
 * not model (UNSUP).  The names are the language's keywords; the front end
 * maps its keyword ids to these codes (EV_name), the evaluator names them
 * in messages (eval_op_name). */
#define EVAL_BUILTINS(X) \
	X(x, CONST) X(y, CONST) X(z, CONST) X(t, CONST) X(u, CONST) X(v, CONST) X(pi, CONST) \
	X(true, CONST) X(yes, CONST) X(on, CONST) X(false, CONST) X(no, CONST) X(off, CONST) \
	X(clock, CONST) X(clock_on, CONST) X(version, CONST) X(now, CONST) \
	X(red, COMP) X(green, COMP) X(blue, COMP) X(filter, COMP) X(transmit, COMP) X(gray, COMP) \
	X(abs, FN1) X(ceil, FN1) X(floor, FN1) X(cos, FN1) X(sin, FN1) X(tan, FN1) X(atan, FN1) \
	X(cosh, FN1) X(sinh, FN1) X(tanh, FN1) X(asinh, FN1) X(acosh, FN1) X(atanh, FN1) \
	X(exp, FN1) X(acos, FN1) X(asin, FN1) X(degrees, FN1) X(radians, FN1) X(int, FN1) \
	X(sqrt, FN1) X(ln, FN1) X(log, FN1) X(seed, FN1) X(rand, FN1) X(chr, FN1) \
	X(atan2, FN) X(div, FN) X(mod, FN) X(pow, FN) X(max, FN) X(min, FN) \
	X(bitwise_and, FN) X(bitwise_or, FN) X(bitwise_xor, FN) X(select, FN) \
	X(vlength, FN) X(vdot, FN) X(vcross, FN) X(vnormalize, FN) X(vrotate, FN) \
	X(vaxis_rotate, FN) X(strlen, FN) X(asc, FN) X(val, FN) X(strcmp, FN) \
	X(dimensions, FN) X(dimension_size, FN) X(str, FN) X(vstr, FN) X(concat, FN) \
	X(substr, FN) X(strupr, FN) X(strlwr, FN) X(datetime, FN) \
	X(file_exists, FN) X(inside, FN) X(vturbulence, FN) X(trace, FN) \
	X(min_extent, FN) X(max_extent, FN) X(sqr, UNSUP) X(sum, UNSUP) X(prod, UNSUP)

enum eval_op {
	EV_NONE,
#define EVAL_OP_(name, cls) EV_##name,
	EVAL_BUILTINS(EVAL_OP_)
#undef EVAL_OP_
	EV_COUNT
};

/* the class of a built-in (KC_OTHER: EV_NONE) */
enum { KC_OTHER, KC_CONST, KC_FN1, KC_FN, KC_UNSUP, KC_COMP };
int eval_op_class(int op);
const char *eval_op_name(int op);

enum ast_kind {
	AST_NUM,    /* literal or numeric identifier: n, v[] */
	AST_STR,    /* string literal (raw text: str) */
	AST_SVAL,   /* string identifier: val */
	AST_OTHER,  /* identifier of another type (array, object ...): val */
	AST_CONST,  /* x y z t u v pi true ... clock version: op */
	AST_UNARY,  /* op '-' '+' '!': a */
	AST_CHAIN,  /* left-associative operators of one level, op = 's' (+ -),
	             * 't' (* /), 'r' (< > = <= >= !=: 'l' 'g' 'n' for the
	             * two-character ones) or 'b' (& |): list of operands,
	             * each but the first with its operator in sep */
	AST_COND,   /* a ? b : c */
	AST_VEC,    /* < list > : list */
	AST_DOT,    /* a . component (op = EV_ code of the component) */
	AST_CALL,   /* op = EV_ code: list of arguments */
	AST_UNSUP,  /* a built-in strahl does not model: op */
	AST_APPLY,  /* a spline's value: a (its identifier leaf) ( b [, kind op] ),
	             * op the vspline_kind asked for or -1 */
	AST_LIST    /* parser only: list, tail, nlist */
};

struct ast {
	uint8_t kind;
	uint8_t sep;          /* list element: the ',' or operator before it */
	uint16_t nlist;
	uint8_t lit;          /* AST_NUM: a number literal (not a name) */
	int op;
	int depth;            /* evaluation depth, against limits.max_nesting */
	struct src_loc loc;   /* the first token */
	struct src_loc cloc;  /* list element: where its sep was */
	struct ast *a, *b, *c;
	struct ast *list;     /* AST_VEC, AST_CALL, AST_CHAIN: first element */
	struct ast *tail;     /* AST_LIST, AST_CHAIN: last element */
	struct ast *next;     /* the next list element */
	const struct token *tok; /* a leaf's token (for the front end's messages) */
	const struct lstr *str;  /* AST_STR: the literal's raw text */
	struct value *val;
	int n;
	double v[5];
};

/* The nodes of one compilation, and what their depth is checked against. */
struct ast_pool {
	struct ast **chunk;
	size_t nchunk, used;
	const int *depth;       /* the nesting the trees sit in (the front end's) */
	int max_nesting;
	const struct eval_env *env; /* for the error of a tree nested too deeply */
};

/* a leaf at l; the caller fills what kind k needs (tok, val, op, n ...) */
struct ast *ast_leaf(struct ast_pool *P, enum ast_kind k, struct src_loc l);
struct ast *ast_node(struct ast_pool *P, enum ast_kind k, int op, struct src_loc l,
	struct ast *a, struct ast *b, struct ast *c);
/* a list holder (AST_LIST) of one element, and appending to it */
struct ast *ast_list1(struct ast_pool *P, struct ast *e);
struct ast *ast_append(struct ast_pool *P, struct ast *list, struct ast *e, int sep, struct src_loc cl);
/* left op right, extending left when it is a chain of the same level, so
 * that 1+1+...+1 is one flat node that the evaluator walks in a loop */
struct ast *ast_chain(struct ast_pool *P, int level, struct ast *left, int op, struct src_loc ol, struct ast *right);
/* A parenthesised expression counts 5 against the nesting limit, as a
 * level of POV-Ray's expression parser costs several C frames there. */
struct ast *ast_paren(struct ast_pool *P, struct ast *e);

size_t ast_mark(struct ast_pool *P);
void ast_release(struct ast_pool *P, size_t mark);
void ast_pool_free(struct ast_pool *P);

#endif
