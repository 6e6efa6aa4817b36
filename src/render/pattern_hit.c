/* pattern_hit.c - the patterns that read the hit as well as the point
 * (slope, aoi) or an object (the object pattern), as POV-Ray 3.7 computes
 * them (its pattern.cpp; the code is strahl's). */
#include "render/pattern.h"

#include <math.h>

#include "render/shape.h"

#define SLOPE_EPSILON 1.0e-10

/* v wrapped into [0, 1) as POV-Ray wraps slope's values */
static double slope_wrap(double v)
{
	return v < 0.0 ? 1.0 + fmod(v, 1.0) : fmod(v, 1.0);
}

double pattern_object(const struct rpig *p, vec3 q)
{
	return p->obj && shape_inside(p->obj, q) ? 1.0 : 0.0;
}

double pattern_aoi(const struct pat_isect *x)
{
	double ln = v3_len(x->N), ld = v3_len(x->D);
	double c = ln > 0 && ld > 0 ? v3_dot(v3_scale(x->N, 1 / ln), v3_scale(x->D, 1 / ld)) : 0;
	c = c < -1.0 ? -1.0 : c > 1.0 ? 1.0 : c;
	return acos(c) / M_PI;
}

double pattern_slope(const struct slope_params *s, vec3 q, const struct pat_isect *x)
{
	double a;
	if (s->point_at) {
		vec3 d = v3_sub(s->dir, x->P);
		double l = v3_len(d);
		a = l > 0 ? v3_dot(x->N, v3_scale(d, 1 / l)) : 0.0;
	} else {
		a = v3_dot(x->N, s->dir);
	}
	if (a > 1.0)
		a = 1.0;
	else if (a < -1.0)
		a = -1.0;
	/* the angle to the plane across dir, taken to [0, 1] */
	a = (asin(a) / M_PI * 2 + 1.0) * 0.5;
	if (s->slope_w != 0.0)
		a = (a - s->slope_lo) / s->slope_w;
	if (s->alt_len == 0.0)
		return a == 1.0 ? a - SLOPE_EPSILON : slope_wrap(a);
	double h = v3_dot(q, s->alt);
	if (s->alt_w != 0.0)
		h = (h - s->alt_lo) / s->alt_w;
	double v = s->slope_len * a + s->alt_len * h;
	/* 1 is common and exact: kept at the top of the map, not wrapped */
	if (v - 1.0 < SLOPE_EPSILON && v >= 1.0)
		return v - SLOPE_EPSILON;
	return slope_wrap(v);
}
