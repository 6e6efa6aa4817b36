/* lower_spline.c - prism, lathe and sor into the render form
 * (lower/rform_spline.h): each segment's cubic, as POV-Ray 3.7 interpolates
 * its points, and the exact extents that bound it. */
#include "lower/lower_spline.h"

#include <math.h>

#include "math/roots.h"

/* the cubic of segment k, its first point at p[i] */
static void seg_coef(enum spline_kind kind, double (*p)[2], struct rspline_seg *s)
{
	for (int j = 0; j < 2; j++) {
		double p0 = p[0][j], p1 = p[1][j];
		double p2 = kind >= SPLINE_QUADRATIC ? p[2][j] : 0;
		double p3 = kind >= SPLINE_CUBIC ? p[3][j] : 0;
		switch (kind) {
		case SPLINE_LINEAR:
			s->a[j] = s->b[j] = 0;
			s->c[j] = p1 - p0;
			s->d[j] = p0;
			break;
		case SPLINE_QUADRATIC:
			s->a[j] = 0;
			s->b[j] = 0.5 * p0 - p1 + 0.5 * p2;
			s->c[j] = 0.5 * (p2 - p0);
			s->d[j] = p1;
			break;
		case SPLINE_CUBIC: /* Catmull-Rom from p1 to p2 */
			s->a[j] = -0.5 * p0 + 1.5 * p1 - 1.5 * p2 + 0.5 * p3;
			s->b[j] = p0 - 2.5 * p1 + 2.0 * p2 - 0.5 * p3;
			s->c[j] = 0.5 * (p2 - p0);
			s->d[j] = p1;
			break;
		case SPLINE_BEZIER:
			s->a[j] = p3 - 3.0 * p2 + 3.0 * p1 - p0;
			s->b[j] = 3.0 * p2 - 6.0 * p1 + 3.0 * p0;
			s->c[j] = 3.0 * (p1 - p0);
			s->d[j] = p0;
			break;
		}
	}
}

/* sor: r^2 over the heights p[1].y .. p[2].y by the Hermite cubic whose
 * slopes come from the neighbouring points (POV-Ray's), in w = (h -
 * p[1].y) / (p[2].y - p[1].y) */
static void sor_coef(double (*p)[2], struct rspline_seg *s)
{
	double dy = p[2][1] - p[1][1];
	double k0 = p[1][0] * p[1][0], k1 = p[2][0] * p[2][0];
	double m0 = 2 * p[1][0] * (p[2][0] - p[0][0]) / (p[2][1] - p[0][1]) * dy;
	double m1 = 2 * p[2][0] * (p[3][0] - p[1][0]) / (p[3][1] - p[1][1]) * dy;
	s->a[0] = 2 * k0 + m0 - 2 * k1 + m1;
	s->b[0] = -3 * k0 - 2 * m0 + 3 * k1 - m1;
	s->c[0] = m0;
	s->d[0] = k0;
	s->a[1] = s->b[1] = 0;
	s->c[1] = dy;
	s->d[1] = p[1][1];
}

static double cubic_at(const struct rspline_seg *s, int j, double w)
{
	return ((s->a[j] * w + s->b[j]) * w + s->c[j]) * w + s->d[j];
}

/* the extent of each coordinate over w in [0, 1]: the ends and the
 * turning points between */
static void seg_extent(struct rspline_seg *s)
{
	for (int j = 0; j < 2; j++) {
		double v0 = cubic_at(s, j, 0), v1 = cubic_at(s, j, 1);
		double lo = fmin(v0, v1), hi = fmax(v0, v1), dc[3] = { s->c[j], 2 * s->b[j], 3 * s->a[j] }, r[2];
		int nr = poly_roots_in(dc, 2, 0, 1, r);
		for (int k = 0; k < nr; k++) {
			double v = cubic_at(s, j, r[k]);
			lo = fmin(lo, v);
			hi = fmax(hi, v);
		}
		s->lo[j] = lo;
		s->hi[j] = hi;
	}
}

const struct rspline *lower_spline(struct lctx *L, const struct scene_object *so, vec3 *lo, vec3 *hi)
{
	const struct scene_spline *ss = so->u.spline;
	if (!ss || ss->nseg == 0)
		return NULL; /* an open prism of curves: POV-Ray ignores it */
	struct rspline *r = lalloc(L, sizeof *r);
	struct rspline_seg *sg = lalloc(L, ss->nseg * sizeof *sg);
	bool sor = so->kind == SHAPE_SOR;
	r->deg = sor ? 3 : ss->kind == SPLINE_LINEAR ? 1 : ss->kind == SPLINE_QUADRATIC ? 2 : 3;
	r->conic = ss->conic;
	r->caps = !ss->open;
	r->n = ss->nseg;
	r->s = sg;
	r->lo[0] = r->lo[1] = INFINITY;
	r->hi[0] = r->hi[1] = -INFINITY;
	for (size_t k = 0; k < ss->nseg; k++) {
		if (sor)
			sor_coef(ss->p + ss->seg[k], &sg[k]);
		else
			seg_coef(ss->kind, ss->p + ss->seg[k], &sg[k]);
		seg_extent(&sg[k]);
		for (int j = 0; j < 2; j++) {
			r->lo[j] = fmin(r->lo[j], sg[k].lo[j]);
			r->hi[j] = fmax(r->hi[j], sg[k].hi[j]);
		}
	}
	if (so->kind == SHAPE_PRISM) {
		r->h1 = ss->h1;
		r->h2 = ss->h2;
		if (r->conic) {
			double x[4] = { r->lo[0] * r->h1, r->lo[0] * r->h2, r->hi[0] * r->h1, r->hi[0] * r->h2 };
			double z[4] = { r->lo[1] * r->h1, r->lo[1] * r->h2, r->hi[1] * r->h1, r->hi[1] * r->h2 };
			*lo = v3(fmin(fmin(x[0], x[1]), fmin(x[2], x[3])), r->h1, fmin(fmin(z[0], z[1]), fmin(z[2], z[3])));
			*hi = v3(fmax(fmax(x[0], x[1]), fmax(x[2], x[3])), r->h2, fmax(fmax(z[0], z[1]), fmax(z[2], z[3])));
		} else {
			*lo = v3(r->lo[0], r->h1, r->lo[1]);
			*hi = v3(r->hi[0], r->h2, r->hi[1]);
		}
	} else {
		double R;
		r->h1 = r->lo[1];
		r->h2 = r->hi[1];
		if (sor) {
			r->r1 = 0;
			r->r2 = R = sqrt(fmax(r->hi[0], 0));
			r->base_r2 = ss->p[1][0] * ss->p[1][0];
			r->cap_r2 = ss->p[ss->npoints - 2][0] * ss->p[ss->npoints - 2][0];
		} else {
			r->r1 = r->lo[0];
			r->r2 = r->hi[0];
			R = fmax(fabs(r->r1), fabs(r->r2));
		}
		*lo = v3(-R, r->h1, -R);
		*hi = v3(R, r->h2, R);
	}
	r->blo = *lo;
	r->bhi = *hi;
	r->mag = fmax(v3_maxabs(*lo), v3_maxabs(*hi));
	if (!(r->mag < INFINITY))
		return NULL;
	return r;
}
