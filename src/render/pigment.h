/* pigment.h - pattern and colour-map evaluation (POVRAY_FACTS 6.1-6.4). */
#ifndef STRAHL_RENDER_PIGMENT_H
#define STRAHL_RENDER_PIGMENT_H

#include "lower/rform.h"

/* The pigment's colour at the centred-world point P. */
struct colour pig_eval(const struct rpig *p, vec3 P);
/* The wave-shaped, wrapped pattern value fed to the colour map. */
double pig_value(const struct rpig *p, vec3 P);
/* material_map (PAT_MATERIAL): the image index at P (render/image_map.h) */
int pig_material(const struct rpig *p, vec3 P);
/* Colour-map lookup with POV-Ray's search rules (5-channel lerp). */
struct colour pig_map(const struct rpig *p, double v, vec3 P);

#endif
