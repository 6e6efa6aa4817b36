/* fnctx.c - the tracer's side of user functions (fnctx.h): noise_value for
 * f_noise3d and its relatives, the pigment hook for pigment functions
 * and pattern functions (their pigments are lowered in their own space,
 * so the point goes in as the function receives it). */
#include "render/fnctx.h"

#include <math.h>

#include "render/noise.h"

static double fn_noise(const double p[3], int gen, const void *user)
{
	(void)user;
	return noise_value(v3(p[0], p[1], p[2]), gen);
}

static void fn_pigment(const void *pig, const double p[3], double out[5], const void *user)
{
	const struct fn_pig_hook *h = user;
	struct colour c = h->eval(pig, v3(p[0], p[1], p[2]));
	out[0] = c.r;
	out[1] = c.g;
	out[2] = c.b;
	out[3] = c.f;
	out[4] = c.t;
}

/* function { pattern { } }: POV-Ray's f_pattern, the warped point's
 * pattern value with frequency, phase and wave */
static double fn_pattern(const void *pig, const double p[3], const void *user)
{
	const struct fn_pig_hook *h = user;
	return h->value(pig, v3(p[0], p[1], p[2]));
}

struct fn_ctx render_fn_ctx(int gen, const struct fn_pig_hook *hook)
{
	struct fn_ctx cx;
	cx.noise = fn_noise;
	cx.user = hook;
	cx.generator = gen;
	cx.pigment = hook ? fn_pigment : NULL;
	cx.pattern = hook && hook->value ? fn_pattern : NULL;
	return cx;
}

double fn_pattern_value(const struct rpig *p, vec3 q, const struct fn_pig_hook *hook)
{
	double a[3] = { q.x, q.y, q.z }, v;
	struct fn_ctx cx = render_fn_ctx(p->noise_gen, hook);
	v = fn_eval(p->pp->fn, a, &cx);
	return v > 1.0 ? fmod(v, 1.0) : v;
}
