/* lower_sweep.c - a sphere_sweep's segments as POV-Ray 3.7 makes them: one
 * linear segment between each two modelling spheres, or one cubic segment
 * for each four consecutive ones (the Catmull-Rom matrix for cubic_spline,
 * the uniform B-spline matrix for b_spline), the centre and the radius
 * interpolated alike; and a box that holds every sphere of the sweep (the
 * Bernstein coefficients of a segment bound it, whatever the spline). */
#include "lower/lower_sweep.h"

#include <math.h>

static const double catmull_rom[4][4] = {
	{ 0, 1, 0, 0 },
	{ -0.5, 0, 0.5, 0 },
	{ 1, -2.5, 2, -0.5 },
	{ -0.5, 1.5, -1.5, 0.5 },
};

static const double b_spline[4][4] = {
	{ 1.0 / 6, 4.0 / 6, 1.0 / 6, 0 },
	{ -3.0 / 6, 0, 3.0 / 6, 0 },
	{ 3.0 / 6, -6.0 / 6, 3.0 / 6, 0 },
	{ -1.0 / 6, 3.0 / 6, -3.0 / 6, 1.0 / 6 },
};

static double sphere_comp(const struct scene_sweep *s, size_t i, int c)
{
	return c == 0 ? s->c[i].x : c == 1 ? s->c[i].y : c == 2 ? s->c[i].z : s->r[i];
}

/* the segment's bounding sphere and its contribution to the box: the
 * Bernstein coefficients of each component hold its values on [0, 1] */
static void seg_bound(struct rsweep_seg *g, int deg, vec3 *lo, vec3 *hi)
{
	double mn[4], mx[4];
	for (int c = 0; c < 4; c++) {
		const double a0 = g->coef[0][c], a1 = g->coef[1][c];
		double b[4];
		int nb;
		if (deg == 1) {
			b[0] = a0;
			b[1] = a0 + a1;
			nb = 2;
		} else {
			const double a2 = g->coef[2][c], a3 = g->coef[3][c];
			b[0] = a0;
			b[1] = a0 + a1 / 3;
			b[2] = a0 + 2 * a1 / 3 + a2 / 3;
			b[3] = a0 + a1 + a2 + a3;
			nb = 4;
		}
		mn[c] = mx[c] = b[0];
		for (int k = 1; k < nb; k++) {
			mn[c] = fmin(mn[c], b[k]);
			mx[c] = fmax(mx[c], b[k]);
		}
	}
	double r = fmax(fabs(mn[3]), fabs(mx[3]));
	vec3 l = v3(mn[0] - r, mn[1] - r, mn[2] - r), h = v3(mx[0] + r, mx[1] + r, mx[2] + r);
	*lo = v3_min(*lo, l);
	*hi = v3_max(*hi, h);
	vec3 c = v3_scale(v3_add(l, h), 0.5);
	g->bound[0] = c.x;
	g->bound[1] = c.y;
	g->bound[2] = c.z;
	g->bound[3] = 0.5 * v3_len(v3_sub(h, l));
}

const struct rsweep *lower_sweep(struct lctx *L, const struct scene_object *so, vec3 *lo, vec3 *hi)
{
	const struct scene_sweep *s = so->u.sweep;
	if (!s)
		return NULL;
	bool lin = s->kind == SWEEP_LINEAR;
	size_t nseg = lin ? s->n - 1 : s->n - 3;
	if (s->n < (lin ? 2u : 4u) || nseg == 0)
		return NULL;
	struct rsweep *w = lalloc(L, sizeof *w);
	struct rsweep_seg *g = lalloc(L, nseg * sizeof *g);
	const double (*m)[4] = s->kind == SWEEP_CUBIC ? catmull_rom : b_spline;
	*lo = v3(INFINITY, INFINITY, INFINITY);
	*hi = v3(-INFINITY, -INFINITY, -INFINITY);
	for (size_t i = 0; i < nseg; i++) {
		for (int k = 0; k < 4; k++)
			for (int c = 0; c < 4; c++) {
				double v = 0;
				if (lin)
					v = k == 0 ? sphere_comp(s, i, c)
					  : k == 1 ? sphere_comp(s, i + 1, c) - sphere_comp(s, i, c) : 0;
				else
					for (int j = 0; j < 4; j++)
						v += m[k][j] * sphere_comp(s, i + (size_t)j, c);
				g[i].coef[k][c] = v;
			}
		seg_bound(&g[i], lin ? 1 : 3, lo, hi);
	}
	w->nseg = nseg;
	w->deg = lin ? 1 : 3;
	w->seg = g;
	return w;
}
