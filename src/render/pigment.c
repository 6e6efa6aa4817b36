/* pigment.c - solid, checker and gradient pigments with colour maps. */
#include "render/pigment.h"

static double wave(const struct rpig *p, double v)
{
	switch (p->wave) {
	case WAVE_SINE: return 0.5 * (1 + sin(2 * M_PI * v));
	case WAVE_TRIANGLE: return v < 0.5 ? 2 * v : 2 * (1 - v);
	case WAVE_SCALLOP: return fabs(sin(M_PI * v));
	case WAVE_CUBIC: return v * v * (3 - 2 * v);
	case WAVE_POLY: return pow(v, p->exponent);
	case WAVE_RAMP:
	default: return v;
	}
}

double pig_value(const struct rpig *p, vec3 P)
{
	vec3 q = p->has_xf ? xf_point(p->inv, P) : P;
	double v = 0;
	switch (p->kind) {
	case PAT_CHECKER: {
		/* the pattern-space offset POV-Ray uses so that integer planes fall
		 * into the cell above them */
		const double eps = 1e-10;
		double s = floor(q.x + eps) + floor(q.y + eps) + floor(q.z + eps);
		v = fabs(fmod(s, 2.0));
		break;
	}
	case PAT_GRADIENT:
		v = v3_dot(q, p->vector);
		if (v > 1)
			v = fmod(v, 1.0);
		break;
	default:
		return 0;
	}
	if (p->frequency != 0) {
		v = fmod(v * p->frequency + p->phase, 1.00001);
	}
	if (v < 0)
		v -= floor(v);
	return wave(p, v);
}

static struct colour entry_colour(const struct rmap_entry *e, vec3 P)
{
	return e->pig ? pig_eval(e->pig, P) : e->colour;
}

struct colour pig_map(const struct rpig *p, double v, vec3 P)
{
	size_t n = p->nmap;
	if (n == 0) {
		struct colour c = { 0, 0, 0, 0, 0 };
		return c;
	}
	if (v >= p->map[n - 1].value)
		return entry_colour(&p->map[n - 1], P);
	size_t i = 0;
	while (i < n && p->map[i].value < v)
		i++;
	if (i == 0)
		return entry_colour(&p->map[0], P);
	const struct rmap_entry *a = &p->map[i - 1], *b = &p->map[i];
	double span = b->value - a->value;
	if (!(span > 0))
		return entry_colour(b, P);
	double f = (v - a->value) / span;
	struct colour ca = entry_colour(a, P), cb = entry_colour(b, P), c;
	c.r = ca.r + f * (cb.r - ca.r);
	c.g = ca.g + f * (cb.g - ca.g);
	c.b = ca.b + f * (cb.b - ca.b);
	c.f = ca.f + f * (cb.f - ca.f);
	c.t = ca.t + f * (cb.t - ca.t);
	return c;
}

struct colour pig_eval(const struct rpig *p, vec3 P)
{
	if (p->kind == PAT_SOLID)
		return p->colour;
	return pig_map(p, pig_value(p, P), P);
}
