/* julia.c - the head of julia_fractal { }: the 4-D julia parameter and the
 * items POV-Ray 3.7 reads before the object modifiers (quaternion,
 * hypercomplex, the function, max_iteration, precision, slice), with its
 * defaults, its corrections and its errors. */
#include <math.h>
#include <string.h>

#include "front/julia.h"

/* a 4-D vector as POV-Ray reads one: a float fills all four, a shorter
 * vector gets zeros */
static void vector4(struct front *F, double v[4])
{
	int terms = 4;
	struct src_loc l;
	struct num r = expr_num(F, START_SUM, &terms, &l);
	if (r.n > 4)
		fail_at(F, l, "expected a 4-D vector, found a colour");
	r = promote(r, 4);
	for (int i = 0; i < 4; i++)
		v[i] = r.v[i];
}

static enum julia_func func_of(int kw)
{
	switch (kw) {
	case KW_sqr: return JF_SQR;
	case KW_cube: return JF_CUBE;
	case KW_reciprocal: return JF_RECIPROCAL;
	case KW_exp: return JF_EXP;
	case KW_ln: return JF_LN;
	case KW_sin: return JF_SIN;
	case KW_asin: return JF_ASIN;
	case KW_cos: return JF_COS;
	case KW_acos: return JF_ACOS;
	case KW_tan: return JF_TAN;
	case KW_atan: return JF_ATAN;
	case KW_sinh: return JF_SINH;
	case KW_asinh: return JF_ASINH;
	case KW_cosh: return JF_COSH;
	case KW_acosh: return JF_ACOSH;
	case KW_tanh: return JF_TANH;
	case KW_atanh: return JF_ATANH;
	case KW_pwr: return JF_PWR;
	default: return (enum julia_func)-1;
	}
}

/* slice <normal>, distance: the normal made unit (POV-Ray's checks) */
static void slice(struct front *F, struct julia_params *p, struct src_loc l)
{
	double s[4], n;
	vector4(F, s);
	optional_comma(F);
	p->slice_d = parse_float(F);
	n = s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + s[3] * s[3];
	if (fabs(n) < 1e-10)
		fail_at(F, l, "julia_fractal slice vector is zero");
	if (fabs(s[3]) < 1e-10)
		fail_at(F, l, "julia_fractal slice t component is zero");
	n = sqrt(n);
	for (int i = 0; i < 4; i++)
		p->slice[i] = s[i] / n;
}

static void max_iteration(struct front *F, struct julia_params *p, struct src_loc l)
{
	double v = floor(parse_float(F));
	if (v > JULIA_MAX_ITERATION)
		fail_at(F, l, "julia_fractal max_iteration %g is more than strahl's limit of %d", v,
			JULIA_MAX_ITERATION);
	p->iter = v < 1 ? 1 : (int)v;
}

void parse_julia(struct front *F, struct scene_object *o, struct src_loc l)
{
	struct julia_params *p = sa(F, sizeof *p);
	struct src_loc fl = l;
	memset(p, 0, sizeof *p);
	p->algebra = JULIA_QUATERNION;
	p->func = JF_SQR;
	p->iter = 20;
	p->step = 1.0 / 20.0;
	p->slice[3] = 1;
	vector4(F, p->c);
	for (;;) {
		struct tv k = next(F);
		int kw = tkw(k);
		double v;
		if ((int)func_of(kw) >= 0) {
			p->func = func_of(kw);
			fl = tloc(k.t);
			if (kw == KW_pwr) {
				expect(F, '(', "after 'pwr'");
				p->pwr[0] = parse_float(F);
				optional_comma(F);
				p->pwr[1] = parse_float(F);
				expect(F, ')', "after the exponent of 'pwr'");
			}
			continue;
		}
		switch (kw) {
		case KW_quaternion: p->algebra = JULIA_QUATERNION; break;
		case KW_hypercomplex: p->algebra = JULIA_HYPERCOMPLEX; break;
		case KW_max_iteration: max_iteration(F, p, tloc(k.t)); break;
		case KW_precision:
			v = parse_float(F);
			p->step = 1.0 / (v < 1.0 ? 1.0 : v);
			break;
		case KW_slice: slice(F, p, tloc(k.t)); break;
		default:
			unget(F, k);
			if (p->algebra == JULIA_QUATERNION && p->func != JF_SQR && p->func != JF_CUBE)
				fail_at(F, fl, "julia_fractal: quaternion supports only sqr and cube "
					"(the other functions need hypercomplex)");
			o->u.julia.p = p;
			return;
		}
	}
}
