/* trace.h - tracing rays through the render form and shading hits
 * (POVRAY_FACTS 4.x, 5.x, 7.x). */
#ifndef STRAHL_RENDER_TRACE_H
#define STRAHL_RENDER_TRACE_H

#include <stdint.h>

#include "lower/rform.h"
#include "render/shape.h"

/* A five-channel colour in double. */
struct col5 {
	double r, g, b, f, t;
};

enum ray_type { RT_CAMERA, RT_REFLECT, RT_REFRACT, RT_SHADOW };

#define TRACE_MAX_CONT 16

/* The interiors a ray is inside, innermost last. */
struct containers {
	int n;
	const void *key[TRACE_MAX_CONT];
	double ior[TRACE_MAX_CONT];
	bool hollow[TRACE_MAX_CONT]; /* the object is hollow: fog still acts */
};

/* One light as seen from a shading point. */
struct light_at {
	bool on;
	vec3 L;
	double r, g, b; /* light colour x attenuation x shadow */
	bool shadowless;
	bool back; /* behind the surface */
};

/* Per-thread tracing state: counters and scratch memory. */
struct tctx {
	const struct rform *rf;
	int quality;
	bool alpha;
	uint64_t rays_camera, rays_shadow, rays_reflected, rays_refracted;
	uint64_t tests_node, tests_prim;
	/* area-light corner cache */
	size_t area_cap;
	double *area_col;  /* 3 per sample */
	unsigned char *area_done;
	struct light_at *lights; /* one per light, for shade() */
	/* shadow rays: per light, the record that shadowed its last ray
	 * (tested first); occ_slot is the light's entry while its shadow
	 * rays are traced, else NULL */
	const struct rprim **occ;
	const struct rprim **occ_slot;
	const struct rprim *hit_prim; /* set by an any-hit intersection */
};

void trace_ctx_init(struct tctx *c, const struct rform *rf, int quality, bool alpha);
void trace_ctx_release(struct tctx *c);

/* The interiors containing the centred-world point P. */
void trace_containers_at(const struct rform *rf, vec3 P, struct containers *out);

/* Trace one ray (rd unit) at trace level `level` with weight `weight`. */
struct col5 trace_ray(struct tctx *c, vec3 ro, vec3 rd, int level, double weight,
		      enum ray_type type, const struct containers *cont, double *depth);

/* Nearest hit in (tmin, tmax) for a ray of the given type (flags honoured). */
bool trace_intersect(struct tctx *c, vec3 ro, vec3 rd, double tmin, double tmax,
		     enum ray_type type, struct hit *h);

/* Origin for a secondary ray leaving the hit point P (from ray ro + t rd)
 * towards dir: offset along the geometric normal ng by a bound on P's
 * rounding error. */
vec3 trace_offset(vec3 P, vec3 ng, vec3 dir, double mag, vec3 ro, double t, vec3 rd);

/* Shadow factor (rgb) from P (already offset) towards a point at distance
 * dist along unit L. */
struct col5 trace_shadow(struct tctx *c, vec3 P, vec3 L, double dist);

#endif
