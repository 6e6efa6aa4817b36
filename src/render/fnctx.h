/* fnctx.h - what user functions (src/math/fnvm.h) get of the tracer: its
 * noise and its pigments (pigment functions), as one fn_ctx.  The pigment
 * evaluator comes in as a hook (pigment.c's pig_eval), as pigment.c itself
 * evaluates function patterns through here. */
#ifndef STRAHL_RENDER_FNCTX_H
#define STRAHL_RENDER_FNCTX_H

#include "lower/rform.h"
#include "math/fnvm.h"

struct fn_pig_hook {
	struct colour (*eval)(const struct rpig *p, vec3 P);
	/* the pattern value (pigment.c's pig_value), for pattern functions */
	double (*value)(const struct rpig *p, vec3 P);
};

/* the context for functions evaluated with noise generator gen (1..3);
 * hook lives as long as the context is used */
struct fn_ctx render_fn_ctx(int gen, const struct fn_pig_hook *hook);

/* function { } as a pattern: the function at the pattern-space point q,
 * above 1 wrapped as POV-Ray wraps it */
double fn_pattern_value(const struct rpig *p, vec3 q, const struct fn_pig_hook *hook);

#endif
