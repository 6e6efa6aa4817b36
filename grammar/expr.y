/* expr.y - the expression language of POV-Ray 3.7's SDL (SDL_SUBSET 2).
 *
 * A pure, reentrant parser with locations, LAC and custom error messages.
 * It does not read files: its tokens come from the directive and macro
 * layer of src/front (sdl_lex in value.c), which runs directives between any
 * two tokens, replays macros, resolves A[i] subscripts and gives every
 * identifier a type (the "lexer hack" SDL_SUBSET 0 asks for).  The scene
 * items call the parser whenever they need a value, once per value, with a
 * start token that picks the level:
 *
 *   START_SUM   a restricted expression (Parse_Float, Parse_Vector: no
 *               comparisons, no ?:), ended by any token that cannot
 *               continue it, which is handed back to the stream;
 *   START_FULL  a full expression (comparisons, & |, ?:), same ending;
 *   START_COND  "(" full ")" of #if, #while, #switch ...;
 *   START_STR   a string (literal, identifier or string function);
 *
 * The ending token is part of the start rule (stop_sum, stop_full), so no
 * state has to reduce on a token it cannot shift, and LAC stays exact.
 * Juxtaposed values inside < > and argument lists need no comma; a '+' or
 * '-' after a complete value always continues it (POV-Ray's "minus
 * gotcha": <1 -1 0> has two components), which the precedence of JUXT
 * states without any unresolved conflict.
 */
%code requires {
#include "eval/ast.h"
struct front;
}

%code provides {
int sdl_lex(SDL_STYPE *lval, SDL_LTYPE *lloc, struct front *F);
struct ast *sdl_result(struct front *F);
}

%code {
#include <stddef.h>
#include <string.h>

#include "front/front.h"

/* The parser's stacks grow in the compiler's arena (yyoverflow): a
 * diagnostic may longjmp out of the parser, and then nothing is left to
 * free.  The nesting limit (limits.max_nesting) bounds their size; LAC's
 * own stack never grows past its first 20 entries, as the grammar has no
 * empty rule. */
#define yyoverflow(msg, ss, sss, vs, vss, ls, lss, size) \
	front_parser_stack(F, (msg), (void **)(ss), (sss), (void **)(vs), (vss), (void **)(ls), (lss), (size))
#define YYLLOC_DEFAULT(Cur, Rhs, N) \
	((Cur) = (N) ? YYRHSLOC(Rhs, 1) : YYRHSLOC(Rhs, 0))

static void sdl_error(SDL_LTYPE *l, struct front *F, const char *msg);
}

%define api.prefix {sdl_}
%define api.pure full
%define api.location.type {struct src_loc}
%define parse.error custom
%define parse.lac full
%locations
%param {struct front *F}
%expect 0

%union {
	struct ast *n;  /* a value token's leaf (made by sdl_lex), or a tree */
	int kw;         /* a keyword token */
}

%token START_SUM START_FULL START_COND START_STR
%token <n> NUMBER STRING ID_NUM ID_STR ID_OTHER CONST UNSUPFN ID_CALL
%token <kw> FN1 FN KWORD SPLKIND
%token UNDECL HASH EOI JUNK LE GE NE

%type <n> full sum vlist args arg string

/* One nonterminal per level and precedence for the operators keeps a
 * number one reduction away from its operator (the evaluator does the
 * rest): sum is POV-Ray's restricted level, full adds comparisons, & |
 * and ?:.  JUXT is the lowest: a value ends only where no operator
 * can continue it. */
%precedence JUXT
%right '?' ':'
%left '&' '|'
%left '<' '>' '=' LE GE NE
%left '+' '-'
%left '*' '/'
%precedence UNARY
%precedence '.'

%%

unit
	: START_SUM sum stop_sum    { F->ex.ast_out = $2; F->ex.ast_stop = true; YYACCEPT; }
	| START_FULL full stop_full { F->ex.ast_out = $2; F->ex.ast_stop = true; YYACCEPT; }
	| START_COND '(' full ')'   { F->ex.ast_out = $3; F->ex.ast_stop = false; YYACCEPT; }
	| START_STR string          { F->ex.ast_out = $2; F->ex.ast_stop = false; YYACCEPT; }
	;

/* what may follow a complete value: everything that cannot continue it */
stop_sum
	: NUMBER | STRING | ID_NUM | ID_STR | ID_OTHER | UNDECL | CONST | FN1 | FN
	| UNSUPFN | KWORD | HASH | EOI | JUNK | ID_CALL | SPLKIND
	| '!' | '(' | ')' | ':' | ',' | '{' | '}' | '[' | ']' | ';'
	| '<' | '>' | '=' | '&' | '|' | '?' | LE | GE | NE
	;
stop_full
	: NUMBER | STRING | ID_NUM | ID_STR | ID_OTHER | UNDECL | CONST | FN1 | FN
	| UNSUPFN | KWORD | HASH | EOI | JUNK | ID_CALL | SPLKIND
	| '!' | '(' | ')' | ':' | ',' | '{' | '}' | '[' | ']' | ';'
	;

/* a string value: strings have no operators, so it ends without a look
 * at the next token (#include "f.inc" must not read into the next line
 * before the file is opened) */
string
	: STRING
	| ID_STR
	| FN1 '(' full ')' { $$ = ast_node(&F->ex.pool, AST_CALL, $1, @1, ast_list1(&F->ex.pool, $3), NULL, NULL); }
	| FN '(' args ')'  { $$ = ast_node(&F->ex.pool, AST_CALL, $1, @1, $3, NULL, NULL); }
	;

full
	: sum %prec JUXT
	| full '?' full ':' full { $$ = ast_node(&F->ex.pool, AST_COND, '?', @1, $1, $3, $5); }
	| full '&' full { $$ = ast_chain(&F->ex.pool, 'b', $1, '&', @2, $3); }
	| full '|' full { $$ = ast_chain(&F->ex.pool, 'b', $1, '|', @2, $3); }
	| full '<' full { $$ = ast_chain(&F->ex.pool, 'r', $1, '<', @2, $3); }
	| full '>' full { $$ = ast_chain(&F->ex.pool, 'r', $1, '>', @2, $3); }
	| full '=' full { $$ = ast_chain(&F->ex.pool, 'r', $1, '=', @2, $3); }
	| full LE full  { $$ = ast_chain(&F->ex.pool, 'r', $1, 'l', @2, $3); }
	| full GE full  { $$ = ast_chain(&F->ex.pool, 'r', $1, 'g', @2, $3); }
	| full NE full  { $$ = ast_chain(&F->ex.pool, 'r', $1, 'n', @2, $3); }
	;

sum
	: NUMBER | ID_NUM | STRING | ID_STR | CONST | UNSUPFN
	| sum '+' sum { $$ = ast_chain(&F->ex.pool, 's', $1, '+', @2, $3); }
	| sum '-' sum { $$ = ast_chain(&F->ex.pool, 's', $1, '-', @2, $3); }
	| sum '*' sum { $$ = ast_chain(&F->ex.pool, 't', $1, '*', @2, $3); }
	| sum '/' sum { $$ = ast_chain(&F->ex.pool, 't', $1, '/', @2, $3); }
	| '-' sum %prec UNARY { $$ = ast_node(&F->ex.pool, AST_UNARY, '-', @1, $2, NULL, NULL); }
	| '+' sum %prec UNARY { $$ = ast_node(&F->ex.pool, AST_UNARY, '+', @1, $2, NULL, NULL); }
	| '!' sum %prec UNARY { $$ = ast_node(&F->ex.pool, AST_UNARY, '!', @1, $2, NULL, NULL); }
	| sum '.' CONST  { $$ = ast_node(&F->ex.pool, AST_DOT, $3->op, @2, $1, NULL, NULL); }
	| sum '.' KWORD  { $$ = ast_node(&F->ex.pool, AST_DOT, $3, @2, $1, NULL, NULL); }
	| '(' full ')'       { $$ = ast_paren(&F->ex.pool, $2); }
	| '<' vlist '>'      { $$ = ast_node(&F->ex.pool, AST_VEC, 0, @1, $2, NULL, NULL); }
	| '<' vlist ',' '>'  { $$ = ast_node(&F->ex.pool, AST_VEC, ',', @1, $2, NULL, NULL); $$->cloc = @3; }
	| FN1 '(' full ')'   { $$ = ast_node(&F->ex.pool, AST_CALL, $1, @1, ast_list1(&F->ex.pool, $3), NULL, NULL); }
	| FN '(' args ')'    { $$ = ast_node(&F->ex.pool, AST_CALL, $1, @1, $3, NULL, NULL); }
	| ID_CALL '(' full ')' { $$ = ast_node(&F->ex.pool, AST_APPLY, -1, @1, $1, $3, NULL); }
	| ID_CALL '(' full ',' SPLKIND ')' { $$ = ast_node(&F->ex.pool, AST_APPLY, $5, @1, $1, $3, NULL); }
	;

/* vector components: restricted expressions, commas optional */
vlist
	: sum %prec JUXT           { $$ = ast_list1(&F->ex.pool, $1); }
	| vlist sum %prec JUXT     { $$ = ast_append(&F->ex.pool, $1, $2, 0, @2); }
	| vlist ',' sum %prec JUXT { $$ = ast_append(&F->ex.pool, $1, $3, ',', @2); }
	;

/* arguments of the built-ins: restricted expressions or identifiers of
 * other types (arrays for dimensions()); the evaluator checks the count,
 * the types and where a comma is required */
args
	: arg %prec JUXT           { $$ = ast_list1(&F->ex.pool, $1); }
	| args arg %prec JUXT      { $$ = ast_append(&F->ex.pool, $1, $2, 0, @2); }
	| args ',' arg %prec JUXT  { $$ = ast_append(&F->ex.pool, $1, $3, ',', @2); }
	;

arg
	: sum %prec JUXT
	| ID_OTHER
	;

%%

struct ast *sdl_result(struct front *F)
{
	return F->ex.ast_out;
}

static void sdl_error(SDL_LTYPE *l, struct front *F, const char *msg)
{
	front_syntax_error(F, *l, msg, NULL, 0);
}

static int yyreport_syntax_error(const yypcontext_t *ctx, struct front *F)
{
	yysymbol_kind_t exp[64];
	int n = yypcontext_expected_tokens(ctx, exp, 64), i;
	int kinds[64];
	if (n < 0)
		n = 0;
	for (i = 0; i < n; i++) {
		switch (exp[i]) {
		case YYSYMBOL_SPLKIND: kinds[i] = 'K'; break; /* S(t, kind) */
		case YYSYMBOL_NUMBER: kinds[i] = 'N'; break;
		case YYSYMBOL_STRING: kinds[i] = 'S'; break;
		case YYSYMBOL_YYEOF: kinds[i] = 0; break;
		default: {
			const char *s = yysymbol_name(exp[i]);
			kinds[i] = s[0] == '\'' ? s[1] : -1;
			break;
		}
		}
	}
	front_syntax_error(F, *yypcontext_location(ctx), NULL, kinds, n);
	return 0;
}
