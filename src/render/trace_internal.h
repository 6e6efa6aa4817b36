/* trace_internal.h - what the parts of the tracer share: trace.c (rays,
 * intersection, shadows), trace_atmos.c (sky and fog), trace_shade.c
 * (lights and surface shading). */
#ifndef STRAHL_RENDER_TRACE_INTERNAL_H
#define STRAHL_RENDER_TRACE_INTERNAL_H

#include <float.h>

#include "render/trace.h"

#define MAX_SHADOW_CROSSINGS 64

/* POV-Ray's depth of a ray that hits nothing (BOUND_HUGE) */
#define FOG_MISS_DEPTH 2.0e10

static inline double grey(double r, double g, double b) { return 0.297 * r + 0.589 * g + 0.114 * b; }
static inline double max3(double a, double b, double c) { return v3_fmax(a, v3_fmax(b, c)); }

/* trace_offset in two halves: the offset's size depends on the hit only,
 * so shade() works it out once for all its lights and secondary rays. */
static inline double offset_size(vec3 P, double mag, vec3 ro, double t, vec3 rd)
{
	double m = v3_fmax(v3_maxabs(P), v3_fmax(v3_maxabs(ro) + fabs(t) * v3_maxabs(rd), mag));
	return 64.0 * DBL_EPSILON * m;
}

static inline vec3 offset_by(vec3 P, vec3 ng, vec3 dir, double delta)
{
	if (v3_dot(dir, ng) < 0)
		delta = -delta;
	return v3_madd(P, ng, delta);
}

static inline int cont_find(const struct containers *c, const void *key)
{
	for (int i = c->n - 1; i >= 0; i--)
		if (c->key[i] == key)
			return i;
	return -1;
}


static inline const struct rtex *hit_texture(const struct hit *h, bool back)
{
	const struct robj *o = h->obj;
	if (back && o->itex)
		return o->itex;
	if (o->kind == SHAPE_MESH)
		return o->g.mesh.tex[h->part];
	return o->tex;
}

/* per-channel fade over depth inside the interior in */
void trace_fade_rgb(const struct interior *in, double depth, double out[3]);

/* the colour of a ray that hits nothing: sky_sphere, then background */
struct col5 trace_sky(const struct tctx *c, vec3 rd, enum ray_type type);
/* fog between the ray's origin and depth */
void trace_apply_fog(const struct tctx *c, vec3 ro, vec3 rd, double depth, struct col5 *col);
/* the fogs' transmittance from P to a light at distance dist along L */
void trace_fog_light_path(struct tctx *c, vec3 P, vec3 L, double dist, double a[3]);

/* a hit to shade */
struct shade_in {
	vec3 P, ro, rd, Nl, Ng;
	double t;
	const struct hit *h;
	int level;
	double weight;
	enum ray_type type;
	const struct containers *cont;
};

struct col5 trace_shade(struct tctx *c, const struct shade_in *si);
/* trace one ray at `level` (trace_ray's body); *depth: the hit's distance */
struct col5 trace_level(struct tctx *c, vec3 ro, vec3 rd, int level, double weight,
			enum ray_type type, const struct containers *cont, double *depth);

#endif
