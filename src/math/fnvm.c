/* fnvm.c - the interpreter of compiled user functions (fnvm.h). */
#include "math/fnvm.h"

#include <math.h>
#include <string.h>

static double math1(int f, double x)
{
	switch (f) {
	case FM_SIN: return sin(x);
	case FM_COS: return cos(x);
	case FM_TAN: return tan(x);
	case FM_ASIN: return asin(x);
	case FM_ACOS: return acos(x);
	case FM_ATAN: return atan(x);
	case FM_SINH: return sinh(x);
	case FM_COSH: return cosh(x);
	case FM_TANH: return tanh(x);
	case FM_ASINH: return asinh(x);
	case FM_ACOSH: return acosh(x);
	case FM_ATANH: return atanh(x);
	case FM_ABS: return fabs(x);
	case FM_INT: return trunc(x);
	case FM_FLOOR: return floor(x);
	case FM_CEIL: return ceil(x);
	case FM_SQRT: return sqrt(x);
	case FM_EXP: return exp(x);
	case FM_LN: return log(x);
	case FM_LOG: return log10(x);
	case FM_SQR: return x * x;
	default: return 0.0;
	}
}

static double math2(int f, double a, double b)
{
	switch (f) {
	case FM_ATAN2: return atan2(a, b);
	case FM_POW: return pow(a, b);
	case FM_MOD: return fmod(a, b);
	case FM_IDIV: return trunc(a / b);
	default: return 0.0;
	}
}

double fn_run(const struct fn_code *c, double *vars, const struct fn_ctx *cx)
{
	const struct fn_ins *ins = c->ins;
	double *st = vars + c->nvars;
	int sp = 0, pc = 0;
	for (;;) {
		const struct fn_ins *i = &ins[pc++];
		switch (i->op) {
		case FN_K: st[sp++] = i->u.k; break;
		case FN_VAR: st[sp++] = vars[i->a]; break;
		case FN_SET: vars[i->a] = st[--sp]; break;
		case FN_INC: vars[i->a] += 1.0; break;
		case FN_ADD: sp--; st[sp - 1] += st[sp]; break;
		case FN_SUB: sp--; st[sp - 1] -= st[sp]; break;
		case FN_MUL: sp--; st[sp - 1] *= st[sp]; break;
		case FN_DIV: sp--; st[sp - 1] /= st[sp]; break;
		case FN_LT: sp--; st[sp - 1] = st[sp - 1] < st[sp]; break;
		case FN_LE: sp--; st[sp - 1] = st[sp - 1] <= st[sp]; break;
		case FN_GT: sp--; st[sp - 1] = st[sp - 1] > st[sp]; break;
		case FN_GE: sp--; st[sp - 1] = st[sp - 1] >= st[sp]; break;
		case FN_EQ: sp--; st[sp - 1] = st[sp - 1] == st[sp]; break;
		case FN_NE: sp--; st[sp - 1] = st[sp - 1] != st[sp]; break;
		case FN_AND: sp--; st[sp - 1] = st[sp - 1] != 0.0 && st[sp] != 0.0; break;
		case FN_OR: sp--; st[sp - 1] = st[sp - 1] != 0.0 || st[sp] != 0.0; break;
		case FN_MIN: sp--; if (st[sp] < st[sp - 1]) st[sp - 1] = st[sp]; break;
		case FN_MAX: sp--; if (st[sp] > st[sp - 1]) st[sp - 1] = st[sp]; break;
		case FN_NEG: st[sp - 1] = -st[sp - 1]; break;
		case FN_M1: st[sp - 1] = math1(i->a, st[sp - 1]); break;
		case FN_M2: sp--; st[sp - 1] = math2(i->a, st[sp - 1], st[sp]); break;
		case FN_JMP: pc = i->a; break;
		case FN_JSEL: {
			double v = st[--sp];
			pc = v < 0.0 ? i->a : v == 0.0 ? i->u.j[0] : i->u.j[1];
			break;
		}
		case FN_JGT:
			if (vars[i->a] > vars[i->u.j[0]])
				pc = i->u.j[1];
			break;
		case FN_CALL:
			sp -= i->a;
			st[sp] = fn_run(i->u.f, st + sp, cx);
			sp++;
			break;
		case FN_INT:
			sp -= i->a;
			st[sp] = fn_internal(i->u.j[0], st + sp, cx);
			sp++;
			break;
		case FN_PIG: {
			double col[5] = { 0, 0, 0, 0, 0 };
			sp -= 3;
			if (i->a == FN_PIG_PATTERN) {
				st[sp] = cx && cx->pattern && i->u.f->pig ? cx->pattern(i->u.f->pig, st + sp, cx->user)
									  : 0.0;
				sp++;
				break;
			}
			if (cx && cx->pigment && i->u.f->pig)
				cx->pigment(i->u.f->pig, st + sp, col, cx->user);
			/* POV-Ray's grey weights */
			st[sp] = i->a == 5 ? 0.297 * col[0] + 0.589 * col[1] + 0.114 * col[2] : col[i->a];
			sp++;
			break;
		}
		case FN_SPL: {
			double v[5] = { 0, 0, 0, 0, 0 };
			const struct fn_code *f = i->u.f;
			if (f->spl && f->spl_eval)
				f->spl_eval(f->spl, st[sp - 1], -1, v);
			st[sp - 1] = i->a == 5 ? 0.297 * v[0] + 0.589 * v[1] + 0.114 * v[2] : v[i->a];
			break;
		}
		default: /* FN_RET */
			return st[sp - 1];
		}
	}
}

double fn_eval(const struct fn_code *c, const double *args, const struct fn_ctx *cx)
{
	double mem[FN_MEM];
	memcpy(mem, args, (size_t)c->nparams * sizeof *mem);
	return fn_run(c, mem, cx);
}
