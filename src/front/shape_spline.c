/* shape_spline.c - the spline shapes' heads: prism, lathe and sor, read as
 * POV-Ray 3.7 reads them (the spline and sweep keywords, the point list,
 * open, sturm), their counts checked, and the segments POV-Ray makes of
 * the points worked out here, where an error can still name the place
 * (strahl/scene.h struct scene_spline; the geometry is lowering's). */
#include <math.h>
#include <string.h>

#include "front/parse_int.h"

/* points that POV-Ray takes as the same (its EPSILON, 1e-10, made relative
 * to the size of the point set so that a scaled copy decides alike) */
static bool same_pt(const double *a, const double *b, double tol)
{
	return fabs(a[0] - b[0]) <= tol && fabs(a[1] - b[1]) <= tol;
}

static double pts_tol(const struct scene_spline *s)
{
	double m = 0;
	for (size_t i = 0; i < s->npoints; i++)
		m = fmax(m, fmax(fabs(s->p[i][0]), fabs(s->p[i][1])));
	return 1e-10 * (m > 0 ? m : 1);
}

/* N, then N points (2-D vectors), a comma allowed after each */
static void read_points(struct front *F, struct scene_spline *s, const char *what)
{
	struct src_loc cl = tloc(peek(F).t);
	double n = parse_float(F);
	if (!(n >= 0) || n > 1e7)
		fail_at(F, cl, "%s: the number of points must be from 0 to 10000000, found %g", what, n);
	s->npoints = (size_t)n;
	/* one slot more: an open linear prism gets its first point again */
	s->p = sa(F, (s->npoints + 1) * sizeof *s->p);
	optional_comma(F);
	for (size_t i = 0; i < s->npoints; i++) {
		vec3 v = parse_vector(F);
		s->p[i][0] = v.x;
		s->p[i][1] = v.y;
		optional_comma(F);
	}
}

/* open after the points (sturm is an object modifier, item_flag) */
static void read_tail(struct front *F, struct scene_spline *s)
{
	while (accept_kw(F, KW_open))
		s->open = true;
}

static bool spline_kw(struct front *F, struct scene_spline *s)
{
	int kw = tkw(peek(F));
	switch (kw) {
	case KW_linear_spline: s->kind = SPLINE_LINEAR; break;
	case KW_quadratic_spline: s->kind = SPLINE_QUADRATIC; break;
	case KW_cubic_spline: s->kind = SPLINE_CUBIC; break;
	case KW_bezier_spline: s->kind = SPLINE_BEZIER; break;
	case KW_sturm: s->sturm = true; break;
	default: return false;
	}
	next(F);
	return true;
}

static void seg_add(struct front *F, struct scene_spline *s, size_t i)
{
	if ((s->nseg & (s->nseg - 1)) == 0) { /* 0, 1, 2, 4 ...: grow */
		size_t *n = sa(F, (s->nseg ? 2 * s->nseg : 1) * sizeof *n);
		if (s->nseg)
			memcpy(n, s->seg, s->nseg * sizeof *n);
		s->seg = n;
	}
	s->seg[s->nseg++] = i;
}

/* Does every sub-curve end where it began (POV-Ray's test)?  Returns the
 * first point of the last sub-curve through *first (linear only). */
static bool prism_closed(const struct scene_spline *s, double tol, size_t *first)
{
	size_t n = s->npoints, i, f;
	bool closed = false;
	if (s->kind == SPLINE_BEZIER) {
		size_t start = 0;
		for (i = 4; i < n; i += 4)
			if (!same_pt(s->p[i], s->p[i - 1], tol)) {
				if (!same_pt(s->p[i - 1], s->p[start], tol))
					return false;
				start = i;
			}
		return same_pt(s->p[n - 1], s->p[start], tol);
	}
	/* each sub-curve's first point recurs: then the next begins
	 * (quadratic and cubic splines have a control point before it) */
	size_t step = s->kind == SPLINE_LINEAR ? 1 : s->kind == SPLINE_QUADRATIC ? 2 : 3;
	i = s->kind == SPLINE_LINEAR ? 1 : 2;
	f = i - 1;
	for (; i < n; i++) {
		closed = false;
		if (same_pt(s->p[f], s->p[i], tol)) {
			i += step;
			if (i < n)
				f = i;
			closed = true;
		}
	}
	*first = f;
	return closed;
}

/* the segments, as POV-Ray walks the points: a sub-curve ends where its
 * first point recurs, and the next begins after it (and its controls) */
static void prism_segments(struct front *F, struct scene_spline *s, double tol, struct src_loc l)
{
	size_t n = s->npoints, f = s->kind == SPLINE_LINEAR ? 0 : 1;
	size_t need = s->kind == SPLINE_LINEAR ? 1 : s->kind == SPLINE_QUADRATIC ? 2 : 3;
	for (size_t i = 0; i + 1 < n; i++) {
		if (i + need >= n)
			fail_at(F, l, "too few points in this prism (is a sub-curve not closed, or a control point missing?)");
		seg_add(F, s, i);
		switch (s->kind) {
		case SPLINE_LINEAR:
			if (same_pt(s->p[i + 1], s->p[f], tol)) {
				i++;
				if (i + 1 < n)
					f = i + 1;
			}
			break;
		case SPLINE_QUADRATIC:
		case SPLINE_CUBIC:
			if (same_pt(s->p[i + 2], s->p[f], tol)) {
				i += s->kind == SPLINE_QUADRATIC ? 2 : 3;
				if (i + 2 < n)
					f = i + 2;
			}
			break;
		case SPLINE_BEZIER:
			i += 3;
			break;
		}
	}
}

/* prism { [spline] [sweep] H1, H2, N, <points> [open] [sturm] mods } */
void parse_prism(struct front *F, struct scene_object *o, struct src_loc l)
{
	struct scene_spline *s = sa(F, sizeof *s);
	size_t first = 0;
	struct src_loc nl;
	static const char *const need[] = {
		"a prism with a linear spline needs at least three points",
		"a prism with a quadratic spline needs at least five points",
		"a prism with a cubic spline needs at least six points",
		"a prism with a Bezier spline needs four points per segment",
	};
	memset(s, 0, sizeof *s);
	o->u.spline = s;
	for (;;) {
		if (spline_kw(F, s))
			continue;
		if (accept_kw(F, KW_linear_sweep))
			s->conic = false;
		else if (accept_kw(F, KW_conic_sweep))
			s->conic = true;
		else
			break;
	}
	s->h1 = parse_float(F);
	optional_comma(F);
	s->h2 = parse_float(F);
	optional_comma(F);
	if (s->h1 > s->h2) {
		double h = s->h1;
		s->h1 = s->h2;
		s->h2 = h;
	}
	nl = tloc(peek(F).t);
	read_points(F, s, "prism");
	{
		size_t n = s->npoints;
		bool bad = s->kind == SPLINE_LINEAR ? n < 3 : s->kind == SPLINE_QUADRATIC ? n < 5
			 : s->kind == SPLINE_CUBIC ? n < 6 : (n & 3) != 0 || n == 0;
		if (bad)
			fail_at(F, nl, "%s, found %zu", need[s->kind], n);
	}
	read_tail(F, s);
	double tol = pts_tol(s);
	if (!prism_closed(s, tol, &first)) {
		if (s->kind != SPLINE_LINEAR) {
			warn_at(F, l, "prism not closed: POV-Ray ignores it (it is not drawn)");
			return; /* no segments: lowering drops it */
		}
		warn_at(F, l, "linear prism not closed: closed (as POV-Ray does)");
		memcpy(s->p[s->npoints], s->p[first], sizeof s->p[0]);
		s->npoints++;
	}
	prism_segments(F, s, tol, l);
}

/* lathe { [spline] N, <points> [sturm] mods }: x the radius, y the height */
void parse_lathe(struct front *F, struct scene_object *o, struct src_loc l)
{
	struct scene_spline *s = sa(F, sizeof *s);
	struct src_loc nl;
	size_t n, i, nseg;
	static const char *const need[] = {
		"a lathe with a linear spline needs at least two points",
		"a lathe with a quadratic spline needs at least three points",
		"a lathe with a cubic spline needs at least four points",
		"a lathe with a Bezier spline needs four points per segment",
	};
	(void)l;
	memset(s, 0, sizeof *s);
	o->u.spline = s;
	while (spline_kw(F, s))
		;
	nl = tloc(peek(F).t);
	read_points(F, s, "lathe");
	n = s->npoints;
	if (s->kind == SPLINE_LINEAR ? n < 2 : s->kind == SPLINE_QUADRATIC ? n < 3
	    : s->kind == SPLINE_CUBIC ? n < 4 : (n & 3) != 0 || n == 0)
		fail_at(F, nl, "%s, found %zu", need[s->kind], n);
	/* POV-Ray 3.7 takes a negative radius (the surface is turned, so its
	 * sign does not matter); its later versions refuse most of them */
	nseg = s->kind == SPLINE_BEZIER ? n / 4 : n - (size_t)s->kind - 1;
	for (i = 0; i < nseg; i++)
		seg_add(F, s, s->kind == SPLINE_BEZIER ? 4 * i : i);
}

/* sor { N, <points> [open] [sturm] mods }: N >= 4, radii >= 0, heights
 * rising from the second point to the last but one */
void parse_sor(struct front *F, struct scene_object *o, struct src_loc l)
{
	struct scene_spline *s = sa(F, sizeof *s);
	struct src_loc nl = tloc(peek(F).t);
	size_t n, i;
	(void)l;
	memset(s, 0, sizeof *s);
	s->kind = SPLINE_CUBIC;
	o->u.spline = s;
	read_points(F, s, "sor");
	n = s->npoints;
	if (n < 4)
		fail_at(F, nl, "a surface of revolution needs at least four points, found %zu", n);
	for (i = 0; i < n; i++)
		if (s->p[i][0] < 0 || (i > 1 && i < n - 1 && !(s->p[i][1] > s->p[i - 1][1])))
			fail_at(F, nl, "sor: point %zu <%g, %g> is not allowed (a radius below 0, or a height "
				"not above the one before)", i + 1, s->p[i][0], s->p[i][1]);
	for (i = 0; i + 3 < n; i++) {
		if (!(s->p[i + 2][1] != s->p[i][1]) || !(s->p[i + 3][1] != s->p[i + 1][1]))
			fail_at(F, nl, "sor: points %zu and %zu have the same height", i + 1, i + 3);
		seg_add(F, s, i);
	}
	read_tail(F, s);
}

/* the largest u_steps and v_steps: 2^16 pieces of two triangles each */
#define PATCH_MAX_STEPS 8

static int patch_steps(struct front *F, const char *what)
{
	struct src_loc sl = tloc(peek(F).t);
	double d = parse_float(F);
	if (!(d >= 0 && d <= PATCH_MAX_STEPS))
		fail_at(F, sl, "bicubic_patch: %s must be from 0 to %d, found %g", what, PATCH_MAX_STEPS, d);
	return (int)d;
}

/* bicubic_patch { [type T] [flatness F] [u_steps U] [v_steps V] [accuracy A]
 * [uv_vectors 4 x <u, v>] <16 points> mods }, or the old form T [F] U V */
void parse_patch(struct front *F, struct scene_object *o, struct src_loc l)
{
	struct scene_patch *p = sa(F, sizeof *p);
	struct src_loc tl = tloc(peek(F).t);
	double type = -1;
	memset(p, 0, sizeof *p);
	o->u.patch = p;
	for (;;) {
		struct tv t = peek(F);
		int kw = tkw(t);
		if (kw == KW_type) {
			next(F);
			tl = tloc(peek(F).t);
			type = parse_float(F);
		} else if (kw == KW_flatness) {
			next(F);
			p->flatness = parse_float(F);
		} else if (kw == KW_u_steps) {
			next(F);
			p->u_steps = patch_steps(F, "u_steps");
		} else if (kw == KW_v_steps) {
			next(F);
			p->v_steps = patch_steps(F, "v_steps");
		} else if (kw == KW_accuracy) {
			next(F);
			(void)parse_float(F); /* POV-Ray 3.7's types 0 and 1 do not read it */
		} else if (kw == KW_uv_vectors) {
			next(F); /* for uv_mapping, which strahl refuses by name */
			for (int i = 0; i < 4; i++) {
				(void)parse_vector(F);
				optional_comma(F);
			}
			break;
		} else if (type < 0 && t.t->kind == TK_NUM) {
			/* the pre-3.0 form: type, [flatness,] u_steps, v_steps */
			tl = tloc(t.t);
			warn_at(F, tl, "bicubic_patch: the old form without keywords (type, u_steps ...)");
			type = parse_float(F);
			if (type == 2 || type == 3)
				p->flatness = parse_float(F);
			else
				p->flatness = 0.1;
			p->u_steps = patch_steps(F, "u_steps");
			p->v_steps = patch_steps(F, "v_steps");
			break;
		} else {
			break;
		}
	}
	if (type > 1) {
		warn_at(F, tl, "bicubic_patch type %g is no longer supported: type 1 (as POV-Ray)", type);
		type = 1;
	}
	if (!(type >= 0))
		fail_at(F, tl, "bicubic_patch: type 0 or 1 is required");
	p->type = (int)type;
	optional_comma(F);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			p->p[i][j] = parse_vector(F);
			optional_comma(F);
		}
	(void)l;
}
