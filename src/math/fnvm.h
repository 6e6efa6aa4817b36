/* fnvm.h - user functions of the scene language (function { ... }),
 * compiled once into a flat stack code in doubles and interpreted here.
 *
 * The front end compiles (src/front/function.c), the evaluator calls a
 * function from ordinary expressions, the tracer from isosurfaces and
 * function patterns: all through this header, which needs nothing above
 * src/math.  A code never allocates while it runs: fn_eval works in one
 * buffer on the C stack, whose size the compiler checked (fn_code.need).
 * The internal functions of functions.inc (internal(N)) are fn_internal's.
 */
#ifndef STRAHL_MATH_FNVM_H
#define STRAHL_MATH_FNVM_H

#include <stdint.h>

#define FN_MAX_PARAMS 56   /* POV-Ray's limit of parameters */
#define FN_MEM 2048        /* doubles of one evaluation's buffer */

enum fn_opcode {
	FN_K,     /* push u.k */
	FN_VAR,   /* push vars[a] */
	FN_SET,   /* vars[a] = pop */
	FN_INC,   /* vars[a] += 1 */
	FN_ADD, FN_SUB, FN_MUL, FN_DIV,
	FN_LT, FN_LE, FN_GT, FN_GE, FN_EQ, FN_NE, FN_AND, FN_OR,
	FN_MIN, FN_MAX,
	FN_NEG,
	FN_M1,    /* top = math1 a (enum fn_math1) of top */
	FN_M2,    /* b = pop; top = math2 a (enum fn_math2) of top, b */
	FN_JMP,   /* pc = a */
	FN_JSEL,  /* c = pop: pc = a (c < 0), u.j[0] (c == 0), u.j[1] (c > 0) */
	FN_JGT,   /* if vars[a] > vars[u.j[0]]: pc = u.j[1] (sum/prod loops) */
	FN_CALL,  /* a arguments on the stack: replaced by u.f applied to them */
	FN_INT,   /* a arguments: replaced by internal function u.j[0] */
	FN_PIG,   /* 3 arguments: replaced by component a (0..4 red ... transmit,
	           * 5 gray) of pigment function u.f's colour there (fn_ctx.pigment),
	           * or (a == FN_PIG_PATTERN) by pattern function u.f's value there
	           * (fn_ctx.pattern) */
	FN_SPL,   /* 1 argument t: replaced by component a (0..4; 5 gray) of
	           * spline function u.f's value at t (u.f->spl_eval) */
	FN_RET
};

#define FN_PIG_PATTERN 6

enum fn_math1 {
	FM_SIN, FM_COS, FM_TAN, FM_ASIN, FM_ACOS, FM_ATAN, FM_SINH, FM_COSH, FM_TANH,
	FM_ASINH, FM_ACOSH, FM_ATANH, FM_ABS, FM_INT, FM_FLOOR, FM_CEIL, FM_SQRT,
	FM_EXP, FM_LN, FM_LOG, FM_SQR
};

enum fn_math2 { FM_ATAN2, FM_POW, FM_MOD, FM_IDIV };

struct fn_code;

struct fn_ins {
	int32_t op;
	int32_t a;
	union {
		double k;
		int32_t j[2];
		const struct fn_code *f;
	} u;
};

/* One compiled function: nparams parameters, then its local variables,
 * are vars[0 .. nvars); need is what one call takes of the buffer,
 * its callees' included. */
struct fn_code {
	const struct fn_ins *ins;
	int nins;
	int nparams;
	int nvars;
	int need;
	int noise;          /* it or a callee needs fn_ctx.noise */
	const char *name;   /* for messages ("" when anonymous) */
	const void *pig;    /* a pigment function (function { pigment { } }): its
	                     * pigment, the scene's until lowering puts the render
	                     * form's in (fn_ctx.pigment reads it); else NULL */
	int has_pig;        /* it or a callee has FN_PIG */
	int pat;            /* pig is a pattern function's (function { pattern { } }):
	                     * the value is its pattern's, not a colour */
	/* a spline function (function { spline { } }): its spline and the
	 * evaluator the front end gives it (out[0..4], the spline's terms
	 * returned; kind < 0: the spline's own); else NULL */
	const void *spl;
	int (*spl_eval)(const void *spl, double t, int kind, double out[5]);
	/* a transform function (function { transform { } }): the point
	 * (x, y, z) through the transformation, a vector; else NULL */
	const struct xform *xf;
};

/* What a function may need of the stages above: the noise of the tracer
 * (f_noise3d and the noise-based internals) and its pigments (pigment
 * functions); NULL members make those return 0. */
struct fn_ctx {
	double (*noise)(const double p[3], int generator, const void *user);
	const void *user;
	int generator;      /* global_settings noise_generator (1..3) */
	/* the colour (r, g, b, f, t) of pigment pig at p; NULL: black */
	void (*pigment)(const void *pig, const double p[3], double out[5], const void *user);
	/* the pattern value of pigment pig at p (its warps, turbulence,
	 * frequency and wave applied); NULL: 0 */
	double (*pattern)(const void *pig, const double p[3], const void *user);
};

/* the function's value at args[0 .. nparams) */
double fn_eval(const struct fn_code *c, const double *args, const struct fn_ctx *cx);

/* the interpreter on a buffer: vars (nvars doubles, the parameters
 * filled) followed by room for the code's stack */
double fn_run(const struct fn_code *c, double *vars, const struct fn_ctx *cx);

/* POV-Ray's bounds [lo, hi] of f(u, v) - thr over [u0,u1] x [v0,v1] for a
 * slope bound g, from f at the four corners (its parametric's
 * Evaluate_Function_Interval_UV); f(u, v) is at(user, u, v) (fnuv.c) */
void fn_uv_bounds(double (*at)(const void *user, double u, double v), const void *user, double thr, double u0,
		  double v0, double u1, double v1, double g, double *lo, double *hi);
/* the same from the corner values f (u0 v0, u0 v1, u1 v0, u1 v1) of a
 * rectangle du by dv */
void fn_uv_bounds4(const double f[4], double thr, double du, double dv, double g, double *lo, double *hi);

/* ---- internal functions (fnintern.c) ---------------------------------- */

#define FN_NINTERNAL 79
/* the parameters internal function n takes (x, y, z and its own); 0: no
 * such function or not modelled by strahl */
int fn_internal_params(int n);
/* its name in functions.inc (f_sphere ...) */
const char *fn_internal_name(int n);
/* whether strahl models it, and whether it needs fn_ctx.noise */
int fn_internal_modelled(int n);
int fn_internal_noise(int n);
double fn_internal(int n, const double *p, const struct fn_ctx *cx);

#endif
