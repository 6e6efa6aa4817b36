/* media.h - participating media along rays (POV-Ray 3.7's media
 * integration): the media of the interiors a ray is in, the atmosphere's,
 * and what media take from the light on the way to a light source. */
#ifndef STRAHL_RENDER_MEDIA_H
#define STRAHL_RENDER_MEDIA_H

#include "render/trace.h"

/* The media of the interiors cont over [0, depth] of the ray ro + t rd,
 * applied to col (what arrives from depth): POV-Ray computes them when the
 * ray is hollow (every interior it is in belongs to a hollow object). */
void media_interior(struct tctx *c, vec3 ro, vec3 rd, double depth, const struct containers *cont,
		    struct col5 *col);

/* The atmosphere's media over [0, depth] (a hollow ray). */
void media_atmos(struct tctx *c, vec3 ro, vec3 rd, double depth, struct col5 *col);

/* What media let through (rgb, into a) on the way from P to a light at
 * distance dist along L: the interiors' media, and the atmosphere's when
 * atmos (the light's media_interaction and media_attenuation). */
void media_light_path(struct tctx *c, vec3 P, vec3 L, double dist, bool atmos, double a[3]);

/* Photons in media (photons { media N, F }): what leaves a photon's light
 * along its way.  The spacing at the stretch's start is spread times depth
 * (spread alone from a parallel light); store gets each point, its
 * distance along the ray and the photon's colour before the spread, and
 * says whether to go on. */
struct media_deposit {
	int steps;           /* the most samples of one interval: N */
	double factor;       /* F */
	double spread, depth, jitter;
	bool parallel;
	bool (*store)(void *ctx, vec3 P, double dist, const double col[3]); /* false: stop */
	void *ctx;
};

/* The media of the interiors cont over [0, depth] of a photon's ray
 * ro + t rd (POV-Ray's photon tracing: a hollow ray, no light scattered
 * into it): col (the photon's light) taken through them, and with dep the
 * photons left along the way. */
void media_photon_ray(struct tctx *c, vec3 ro, vec3 rd, double depth, const struct containers *cont,
		      const struct media_deposit *dep, double col[3]);

#endif
