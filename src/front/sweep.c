/* sweep.c - sphere_sweep's head, read as POV-Ray 3.7 reads it: the kind of
 * spline, the number of modelling spheres (at least 2 for linear_spline,
 * 4 for cubic_spline and b_spline), each sphere's centre and radius (a
 * comma allowed between them), then tolerance (strahl/scene.h struct
 * scene_sweep; the segments are lowering's, the geometry the renderer's). */
#include <string.h>

#include "front/parse_int.h"

void parse_sphere_sweep(struct front *F, struct scene_object *o)
{
	struct scene_sweep *s = sa(F, sizeof *s);
	memset(s, 0, sizeof *s);
	o->u.sweep = s;
	struct src_loc kl = tloc(peek(F).t);
	if (accept_kw(F, KW_linear_spline))
		s->kind = SWEEP_LINEAR;
	else if (accept_kw(F, KW_cubic_spline))
		s->kind = SWEEP_CUBIC;
	else if (accept_kw(F, KW_b_spline))
		s->kind = SWEEP_BSPLINE;
	else
		fail_at(F, kl, "sphere_sweep needs its kind of spline first: linear_spline, cubic_spline "
			"or b_spline");
	optional_comma(F);
	struct src_loc nl = tloc(peek(F).t);
	double n = parse_float(F);
	size_t least = s->kind == SWEEP_LINEAR ? 2 : 4;
	if (!(n >= (double)least) || n > 1e7)
		fail_at(F, nl, "a sphere_sweep with %s needs from %zu to 10000000 spheres, found %g",
			s->kind == SWEEP_LINEAR ? "linear_spline" : s->kind == SWEEP_CUBIC ? "cubic_spline" : "b_spline",
			least, n);
	s->n = (size_t)n;
	s->c = sa(F, s->n * sizeof *s->c);
	s->r = sa(F, s->n * sizeof *s->r);
	for (size_t i = 0; i < s->n; i++) {
		optional_comma(F);
		s->c[i] = parse_vector(F);
		optional_comma(F);
		s->r[i] = parse_float(F);
	}
	if (accept_kw(F, KW_tolerance))
		s->tolerance = parse_float(F);
}
