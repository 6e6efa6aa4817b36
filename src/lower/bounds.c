/* bounds.c - bounds of blobs and text (bounds.h). */
#include "lower/bounds.h"

#include <math.h>

bool blob_bounds(const struct blob_data *b, vec3 *lo, vec3 *hi)
{
	bool any = false;
	size_t i;
	*lo = v3(INFINITY, INFINITY, INFINITY);
	*hi = v3(-INFINITY, -INFINITY, -INFINITY);
	for (i = 0; i < b->n; i++) {
		const struct blob_comp *c = &b->c[i];
		vec3 e = v3(c->radius, c->radius, c->radius), l = v3_sub(v3_min(c->a, c->cylinder ? c->b : c->a), e);
		vec3 h = v3_add(v3_max(c->a, c->cylinder ? c->b : c->a), e);
		int k;
		if (!(c->strength > 0))
			continue; /* negative components only take away */
		for (k = 0; k < 8; k++) {
			vec3 p = v3(k & 1 ? h.x : l.x, k & 2 ? h.y : l.y, k & 4 ? h.z : l.z);
			if (c->xf)
				p = xform_point(c->xf, p);
			*lo = v3_min(*lo, p);
			*hi = v3_max(*hi, p);
		}
		any = true;
	}
	return any;
}

void lower_text(const struct scene_text *st, struct rtext *out)
{
	out->thickness = st->thickness;
	out->nglyphs = st->nglyphs;
	out->g = st->g;
}

bool text_bounds(const struct rtext *t, vec3 *lo, vec3 *hi)
{
	bool any = false;
	double z0 = fmin(0, t->thickness), z1 = fmax(0, t->thickness);
	for (size_t i = 0; i < t->nglyphs; i++) {
		const struct text_glyph *g = &t->g[i];
		if (!g->nseg)
			continue;
		vec3 a = v3(g->lo[0] + g->dx, g->lo[1] + g->dy, z0);
		vec3 b = v3(g->hi[0] + g->dx, g->hi[1] + g->dy, z1);
		if (!any) {
			*lo = a;
			*hi = b;
			any = true;
		} else {
			*lo = v3_min(*lo, a);
			*hi = v3_max(*hi, b);
		}
	}
	return any;
}
