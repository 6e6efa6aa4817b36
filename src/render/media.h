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

#endif
