/* pigment.h - pattern and colour-map evaluation (POVRAY_FACTS 6.1-6.4). */
#ifndef STRAHL_RENDER_PIGMENT_H
#define STRAHL_RENDER_PIGMENT_H

#include "lower/rform.h"
#include "render/pattern.h"

/* The pigment's colour at the centred-world point P. */
struct colour pig_eval(const struct rpig *p, vec3 P);
/* The wave-shaped, wrapped pattern value fed to the colour map. */
double pig_value(const struct rpig *p, vec3 P);
/* The same at a hit: x tells the patterns of the hit (slope) the surface
 * there; pig_eval and pig_value give them none (NULL). */
struct colour pig_eval_x(const struct rpig *p, vec3 P, const struct pat_isect *x);
double pig_value_x(const struct rpig *p, vec3 P, const struct pat_isect *x);
/* The centred-world point P in p's pattern space, warped (the point its
 * pattern is evaluated at). */
vec3 pig_point(const struct rpig *p, vec3 P);
/* material_map (PAT_MATERIAL): the image index at P (render/image_map.h) */
int pig_material(const struct rpig *p, vec3 P);
/* Colour-map lookup with POV-Ray's search rules (5-channel lerp). */
struct colour pig_map(const struct rpig *p, double v, vec3 P);

#endif
