/* front.h - internal state of one compilation: files, token readers, scopes,
 * the items being read.  The front end's own (src/front, grammar/); the
 * evaluator sees only its struct eval_env (src/eval/env.h). */
#ifndef STRAHL_FRONT_FRONT_H
#define STRAHL_FRONT_FRONT_H

#include <setjmp.h>
#include <stdbool.h>
#include <stddef.h>

#include "diag/diag.h"
#include "eval/eval.h"
#include "front/lex.h"
#include "util/arena.h"
#include "strahl/compile.h"
#include "strahl/scene.h"

struct arena;
struct feature_state;
struct ast;
struct xcache;
struct blkmemo;

/* ---- values ------------------------------------------------------------- */

struct macro {
	struct name *name;
	unsigned file;
	size_t body, end;  /* token range: body start .. the '#' of its #end */
	const struct token *tok; /* the tokens body and end index */
	size_t copied;     /* tok is a copy of the main file's from this index (else SIZE_MAX) */
	size_t nparams;
	struct name **params;
	struct src_loc loc;
};

/* material { texture { } interior { } }: either may be NULL */
struct material {
	struct texture *tex;
	struct texture *itex; /* interior_texture; NULL unless given */
	struct interior *in;
};

/* An object value: the scene object plus lights nested in it. */
struct objv {
	struct scene_object *o; /* NULL for a bare light */
	struct light *l;        /* the light, when this is a light_source */
	size_t nlights;
	struct light **lights;  /* lights inside a CSG */
	const struct unsup *unsup;
	size_t nbound;
	struct scene_object **bound; /* bounded_by, for clipped_by { bounded_by } */
};

struct binding {
	struct value *val;
	struct binding *down;   /* the next older binding of the same name */
	struct name *name;
	struct binding *snext;  /* next binding of the same scope */
	struct binding *ref;    /* by-reference macro parameter: the caller's */
	struct value **elem;    /* a caller's array element passed by reference:
				   its slot, written back when the call ends */
	int scope;
};

/* ---- files and readers ------------------------------------------------- */

struct srcfile {
	char *path;      /* as opened */
	char *text;
	size_t len;
	struct token *tok;
	size_t ntok;
	bool mapped;     /* text is mapped (src_free) */
	bool cached;     /* text and tok came from the include cache (inccache.h) */
};

enum reader_kind { RD_FILE, RD_MACRO };

struct reader {
	enum reader_kind kind;
	unsigned file;
	size_t pos, end;
	int scope;              /* the scope it opened */
	int cond_base;          /* cond stack height when it started */
	struct src_loc from;    /* include / call site */
	struct macro *macro;
};

enum cond_kind { C_IF, C_ELSE, C_WHILE, C_FOR, C_SWITCH, C_MACRO };

struct cond {
	enum cond_kind k;
	int reader;             /* index of the reader it belongs to */
	struct src_loc loc;
	size_t pos;             /* while: condition; for: body start */
	long iterations;
	struct name *var;       /* for */
	double end, step;
	double sval;            /* switch value */
	bool matched;           /* switch: a clause has matched */
	bool failed;            /* loop: an error in its body; it ends at its #end */
};

/* A delivered token: the raw token plus the snapshot of its binding. */
struct tv {
	const struct token *t;
	struct value *val;
};

struct scope {
	struct binding *list;
};

/* a transformation the statement grammar is reading (items.h) */
struct item_xf {
	struct xform x;
	bool inverse;           /* transform { ... inverse } */
	int kw;                 /* translate, rotate ... (KW_transform for a block) */
};

/* an object the statement grammar is reading (items.h) */
struct item_cur {
	struct objv *v;
	struct scene_object *o; /* the object its textures go to (v->o before clipped_by) */
	const char *what;       /* its keyword, for messages */
	int kw;
	struct src_loc loc;
	bool spot;              /* a light: spotlight or cylinder given */
};

/* One compilation.  The fields are grouped by the file that owns them:
 * the others may read them, only that file's functions keep them right. */
struct front {
	/* the compilation (compile.c) */
	struct arena *arena;     /* the compiler's own memory */
	struct scene *scene;
	const struct compile_opts *opts;
	struct compile_result *res;
	struct names *names;
	struct feature_state *features; /* opts->features: what was seen (features.c) */

	/* source files (source.c): every file read, the main one lexed on demand */
	struct {
		struct srcfile *files;
		struct diag_file *dfiles;
		size_t nfiles, capfiles;
		struct lex_stream *lxs;  /* the main file, lexed on demand (NULL: whole) */
		unsigned sfile;          /* its file index */
		size_t shi;              /* its tokens lexed so far (SIZE_MAX: all) */
		size_t smark;            /* where the current top-level statement began */
		bool settled;            /* its lexical errors are reported */
		bool lexstop;            /* and they stopped the compilation */
		struct path_set *fset, *dset; /* files[] and res->deps by path (source.c) */
		struct arena_budget mem;      /* --max-memory, while parsing (source.c) */
	} src;

	/* the token stream (stream.c): readers, pushed-back tokens */
	struct {
		struct reader *rd;
		int nrd, caprd;
		struct tv *push;
		int npush, cappush;
		const struct token *tv_last; /* the last token next() delivered */
		int nodir;               /* >0: a '#' is delivered as a token */
		struct value **elem;     /* the array slot the last word read named (A[i]), else NULL */
		unsigned long ticks;     /* tokens read, for polling opts->cancel */
		unsigned long events;    /* directives, macro calls, reader changes */
	} st;

	/* conditionals and loops (directive.c) */
	struct {
		struct cond *cond;
		int ncond, capcond;
		long long loop_total;    /* loop iterations of all loops, against the total budget */
	} dir;

	/* scopes (scope.c) */
	struct {
		struct scope *scopes;
		int nscopes, capscopes;
	} sc;

	/* nesting, against limits.max_nesting (stream.c, macro.c, source.c) */
	struct {
		int depth;
		int map_depth;      /* pigments, normals, textures inside each other */
		int map_depth_max;
		int macro_depth;
		int include_depth;
	} lim;

	/* diagnostics and recovery (syntax.c, the statement loop of stmt.c) */
	struct {
		struct diag diag;
		jmp_buf *recover;
		bool stop;               /* too many errors */
		int nsilent;             /* statements abandoned on already-reported lexer errors */
		bool recovered;          /* the last statement failed */
		struct src_loc *brace;   /* open '{' (for "to match this '{'") */
		size_t nbrace, capbrace;
		long bal;                /* '{' minus '}' read from the readers */
	} err;

	/* scene-wide state of the language (global.c, camera.c, compile.c) */
	struct {
		bool version_given;      /* (the version itself: ev.version) */
		bool gamma_given;
		bool camera_seen;
		struct camera cam_default;
		size_t nobjects;
	} lang;

	/* #default and the sharing of equal items (texture.c, pigment.c, global.c) */
	struct {
		struct texture *tex;     /* current #default texture (one layer) */
		struct finish *fin;
		struct pigment *pig;
		struct normal *nrm;      /* #default normal; NULL: none */
		bool nrm_typed;          /* it names a pattern (else only modifiers) */
		struct texture *cache;   /* the last default texture handed out */
		struct pigment *last_pig;  /* the last pigment made (shared when equal) */
		struct finish *last_fin;   /* the last finish made (shared when equal) */
		struct texture *last_plain; /* the last texture made for an object's pigment */
		struct texture *plain_fresh; /* the last plain texture made for plain_obj alone */
		const struct scene_object *plain_obj;
	} def;

	/* what the evaluator sees of the compilation: arena, limits, clock,
	 * the #version in force, rand() streams, the error hooks (compile.c
	 * fills it; directive.c keeps its version) */
	struct eval_env ev;

	/* the files the scene opened with #fopen (fileio.c) */
	struct {
		struct ufile *open;
		size_t written;          /* bytes #write wrote, against max_memory */
	} fio;

	/* declarations (declare.c) */
	struct {
		struct value rv_scratch; /* a number declared in place (dir_declare) */
		bool rv_scratch_ok;
	} decl;

	/* the expression parser (grammar/expr.y, value.c) and its trees (ast.c) */
	struct {
		struct ast_pool pool;    /* the trees' nodes */
		struct ast *ast_out;     /* the tree of the last parse */
		bool ast_stop;           /* it ended on a token that goes back */
		int yy_start;            /* the start token to hand out first */
		int yy_paren;            /* open '(' of the current parse */
		struct tv yy_last;       /* the last token handed to the parser */
		struct tv yy_prev;       /* the one before it (NULL t: none) */
		int yy_active;           /* parses in progress */
		struct reader *yy_ctx;   /* the readers when a parse left a macro or */
		int yy_nctx, yy_capctx;  /* file (-1: it did not), for the notes of */
		bool yy_use_ctx;         /* an error found while evaluating its tree */
		struct xcache *xc;       /* trees of expressions in loops and macros */
		size_t nxc, nxc_cap;
	} ex;

	/* the block memo (blkmemo.c): constant blocks of loop and macro bodies */
	struct {
		struct blkmemo *v;
		size_t n, cap;
	} bm;

	/* the statement parser (grammar/scene.y, stmt.c) and the items it reads */
	struct {
		int start;               /* the start token to hand out first */
		struct tv last, prev;    /* the last two tokens handed to it */
		struct item_cur *cur;    /* the objects being read, innermost last */
		int ncur, capcur;
		struct objv *obj;        /* START_OBJ's object */
		struct xform xf;         /* START_XF's transformation */
		struct item_xf *xs;      /* the grammar's transformations (a stack) */
		int nxs, capxs;
		struct src_loc xf_loc;   /* where the last transformation item began */
		struct src_loc stmt;     /* where the statement began */
		struct objlist *out;     /* where its objects go */
		struct camera *cam;      /* the camera being read */
		bool cam_id;             /* it began from an identifier */
		struct src_loc camloc;   /* its keyword */
		struct src_loc camblur;  /* its aperture (for the focal blur message) */
		struct camera *camres;   /* START_CAMERA's camera */
		struct colour col;       /* the grammar's last colour */
		struct objv *objv_free;  /* objv records to use again */
		struct finish *fin;      /* the finish being read (START_FINISH) */
		bool refl_two;           /* its reflection { } has a second colour */
		struct interior *in;     /* the interior being read (START_INTERIOR) */
		struct texture *tex;     /* the texture being read (START_TEXTURE) */
		struct material *mat;    /* the material being read (START_MATERIAL) */
		const struct interior *mat_base; /* its interior's base */
		const struct unsup **u;  /* where their unsupported features go */
		struct item_sky *sky;    /* the sky_sphere being read (START_SKY) */
		struct fog *fog;         /* the fog being read (START_FOG) */
		bool parsing;            /* parse_scene is running */
		bool density;            /* a density { } is being read (media.c) */
	} it;
	unsigned lgroup_last;    /* optics: the last light_group number given */
};

/* where token t is */
static inline struct src_loc tloc(const struct token *t)
{
	struct src_loc l;
	l.file = t->file;
	l.line = t->line;
	l.col = t->col;
	return l;
}

/* ---- services of the front end (syntax.c, stream.c) for the grammars and the evaluator */

#if defined(__GNUC__)
#define FRONT_NORETURN __attribute__((noreturn))
#define FRONT_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define FRONT_NORETURN
#define FRONT_PRINTF(a, b)
#endif

/* a located error that abandons the statement (longjmp) */
FRONT_NORETURN FRONT_PRINTF(3, 4) void front_fail(struct front *F, struct src_loc l, const char *fmt, ...);
FRONT_PRINTF(3, 4) void front_warn(struct front *F, struct src_loc l, const char *fmt, ...);
/* "expected WHAT, found <the token>" (with did-you-mean) */
FRONT_NORETURN void front_fail_tok(struct front *F, const struct token *t, struct value *val, const char *what);
/* a syntax error of the expression parser: the expected tokens as
 * characters ('N' an expression, 0 end) */
FRONT_NORETURN void front_syntax_error(struct front *F, struct src_loc l, const char *msg, const int *kinds, int n);
/* yyoverflow of both grammars: the three full stacks (sss, vss, lss bytes
 * for *size entries each) doubled in the compiler's arena, so that a
 * diagnostic can longjmp out of a parse with nothing to free */
void front_parser_stack(struct front *F, const char *msg, void **ss, size_t sss, void **vs, size_t vss,
			void **ls, size_t lss, ptrdiff_t *size);

#endif
