/* trace.h - tracing rays through the render form and shading hits
 * (POVRAY_FACTS 4.x, 5.x, 7.x). */
#ifndef STRAHL_RENDER_TRACE_H
#define STRAHL_RENDER_TRACE_H

#include <float.h>
#include <stdint.h>

#include "lower/rform.h"
#include "render/shape.h"

/* A five-channel colour in double. */
struct col5 {
	double r, g, b, f, t;
};

enum ray_type { RT_CAMERA, RT_REFLECT, RT_REFRACT, RT_SHADOW,
		RT_RADIOSITY /* a radiosity sample ray (render/radiosity.h) */ };

#define TRACE_MAX_CONT 16

/* The interiors a ray is inside, innermost last. */
struct containers {
	int n;
	const void *key[TRACE_MAX_CONT];
	double ior[TRACE_MAX_CONT];
	bool hollow[TRACE_MAX_CONT]; /* the object is hollow: fog still acts */
	const struct interior *in[TRACE_MAX_CONT]; /* its interior (media: render/media.h) */
	/* optics: each interior's dispersion and dispersion_samples */
	double disp[TRACE_MAX_CONT];
	int dsamp[TRACE_MAX_CONT];
};

/* One light as seen from a shading point. */
struct light_at {
	bool on;
	vec3 L;
	double r, g, b; /* light colour x attenuation x shadow */
	bool shadowless;
	bool back; /* behind the surface */
};

/* The struct robj (and texture) of a compact sphere that was hit (rform.h
 * RPRIM_CSPHERE), built from its record and class. */
struct rcs_mat {
	struct robj o;
	struct rtex t;
	struct rpig p;
};

#define TRACE_CS_CHUNK 32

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
	/* the lowest stack address trace_level may start at, with room below
	 * for one ray's intersection and shading (0: no limit): past it a ray
	 * is cut as at max_trace_level (render.c sizes the stacks so that no
	 * depth the limits allow reaches it) */
	uintptr_t stack_floor;
	/* the limits of the ray being traced: the scene's max_trace_level and
	 * adc_bailout, raised and replaced inside radiosity's sample rays */
	int max_level;
	double adc;
	struct rad_thread *rad; /* radiosity's state (NULL: no radiosity) */
	int rad_depth;          /* radiosity bounce of the ray (0: none) */
	uint64_t stack_cuts; /* rays cut there (render_stats.stack_cuts) */
	/* optics: the ray being traced carries one spectral band of a
	 * dispersion split (render/dispersion.h), and every ray it spawns */
	bool mono;
	float mono_wl, mono_bw;
	/* the interiors the ray that hit the point being lit was inside:
	 * where its shadow rays start (NULL: none) */
	const struct containers *shadow_cont;
	/* photons (render/photons.h): the map (NULL: none) and the gather's
	 * scratch; while a shadow ray is traced, whether the lit surface
	 * collects photons and the light's photon flags */
	const struct photon_map *ph;
	struct ph_gather *phg;
	bool ph_collect;
	unsigned ph_light;
	/* subsurface light transport (render/subsurface.h): how many of its
	 * computations the ray being traced is inside; while sss_point, the
	 * lights are seen as points (an area light by its centre) */
	int sss_depth;
	bool sss_point;
	/* photons in media: the media map (NULL: none) and its gather's scratch */
	const struct photon_map *phm;
	struct ph_gather *phmg;
	/* compact spheres: the record of the nearest hit (NULL: the hit has
	 * its robj), the object trace_intersect builds for it, and a stack of
	 * the objects of hits kept longer (trace_intersect_kept) */
	const struct rprim *hit_cs;
	struct rcs_mat cs_one;
	struct rcs_mat **cs_chunk;
	size_t cs_nchunk, cs_sp;
};

void trace_ctx_init(struct tctx *c, const struct rform *rf, int quality, bool alpha);
void trace_ctx_release(struct tctx *c);

/* The interiors containing the centred-world point P. */
void trace_containers_at(const struct rform *rf, vec3 P, struct containers *out);

/* Trace one ray (rd unit) at trace level `level` with weight `weight`. */
struct col5 trace_ray(struct tctx *c, vec3 ro, vec3 rd, int level, double weight,
		      enum ray_type type, const struct containers *cont, double *depth);

/* Nearest hit in (tmin, tmax) for a ray of the given type (flags honoured).
 * h->obj stays valid until the next trace_intersect on c. */
bool trace_intersect(struct tctx *c, vec3 ro, vec3 rd, double tmin, double tmax,
		     enum ray_type type, struct hit *h);
/* The same, with h->obj valid until c->cs_sp is set back to what it was
 * before the call (a caller that traces more rays while it uses h). */
bool trace_intersect_kept(struct tctx *c, vec3 ro, vec3 rd, double tmin, double tmax,
			  enum ray_type type, struct hit *h);
/* The object of compact sphere record p (rform.h RPRIM_CSPHERE), built in m. */
const struct robj *trace_cs_obj(const struct rform *rf, const struct rprim *p, struct rcs_mat *m);

/* Origin for a secondary ray leaving the hit point P (from ray ro + t rd)
 * towards dir: offset along the geometric normal ng by a bound on P's
 * rounding error. */
vec3 trace_offset(vec3 P, vec3 ng, vec3 dir, double mag, vec3 ro, double t, vec3 rd);

/* Shadow factor (rgb) from P (already offset) towards a point at distance
 * dist along unit L. */
struct col5 trace_shadow(struct tctx *c, vec3 P, vec3 L, double dist);

/* ---- between the tracer's files: trace.c (rays, intersection, shadows),
 * trace_atmos.c (sky and fog), trace_shade.c (lights and surfaces) ---- */

#define MAX_SHADOW_CROSSINGS 64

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
	if (o->kind == SHAPE_MESH && o->g.mesh.tex)
		return o->g.mesh.tex[h->part];
	return o->tex;
}

/* optics: a refraction to trace (trace_shade.c, dispersion.c): at P
 * (offset ofs along the facing geometric normal Ng), the ray D, the top
 * layer's normal Ntop and the raw facing normal Nl; the trace level and
 * weight of the ray arriving; the containers before (cont) and past
 * (past) the surface */
struct refr_in {
	vec3 P, D, Ntop, Nl, Ng;
	double ofs;
	int level;
	double weight;
	const struct containers *cont, *past;
};

struct disp_band;

/* one refracted ray at the ratio of IORs eta, carrying the spectral band
 * band (NULL: the arriving ray's, if any) into *out; true on total
 * internal reflection (*out: the mirror ray's colour) */
bool trace_refract_one(struct tctx *c, const struct refr_in *r, double eta,
		       const struct disp_band *band, struct col5 *out);

/* dispersion.c: the refraction split into n spectral bands, where the
 * dispersions' ratio is d (render/dispersion.h) */
struct col5 disp_refract(struct tctx *c, const struct refr_in *r, double eta, double d, int n);

/* per-channel fade over depth inside the interior in */
void trace_fade_rgb(const struct interior *in, double depth, double out[3]);

/* the colour of a ray that hits nothing: sky_sphere, then background */
struct col5 trace_sky(const struct tctx *c, vec3 rd, enum ray_type type);
/* fog between the ray's origin and depth */
void trace_apply_fog(const struct tctx *c, vec3 ro, vec3 rd, double depth, struct col5 *col);
/* the rainbows over col, brought back by a ray along rd from depth */
void trace_apply_rainbows(const struct tctx *c, vec3 rd, double depth, struct col5 *col);
/* participating media (render/media.h) between the ray's origin and depth:
 * the interiors' of cont, or (cont NULL) the atmosphere's */
void trace_apply_media(struct tctx *c, vec3 ro, vec3 rd, double depth, const struct containers *cont,
		       struct col5 *col);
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
/* the light l as a point P in space sees it (shadows and what lies on the
 * way included; the media's lights) */
void trace_light_at(struct tctx *c, const struct rlight *l, vec3 P, struct light_at *out);
/* subsurface (render/subsurface.h): the light l as the surface point P of
 * unit normal N (either side) sees it, as a point light, with the shadow
 * ray's origin offset by ofs towards the light */
void trace_light_sss(struct tctx *c, const struct rlight *l, vec3 P, vec3 N, double ofs, struct light_at *out);
/* trace one ray at `level` (trace_ray's body); *depth: the hit's distance */
struct col5 trace_level(struct tctx *c, vec3 ro, vec3 rd, int level, double weight,
			enum ray_type type, const struct containers *cont, double *depth);

#endif
