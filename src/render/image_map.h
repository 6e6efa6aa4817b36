/* image_map.h - an image looked up at a pattern-space point (POV-Ray
 * 3.7's image_map, image_pattern and bump_map). */
#ifndef STRAHL_RENDER_IMAGE_MAP_H
#define STRAHL_RENDER_IMAGE_MAP_H

#include "math/vec.h"
#include "strahl/types.h"

/* image_map: the colour at p (pattern space); off the image (once, or a
 * map type's pole) clear white, rgbt <1,1,1,1>. */
struct colour image_map_colour(const struct image_map *m, vec3 p);
/* image_pattern: the value 0..1 at p (0 off the image). */
double image_map_value(const struct image_map *m, vec3 p);
/* material_map: the palette index at p, else (int)(red * 255); 0 off
 * the image. */
int image_map_index(const struct image_map *m, vec3 p);
/* bump_map: the normal N (pattern space) bent by the image at p. */
vec3 image_map_bump(const struct image_map *m, vec3 p, vec3 N, double amount);

#endif
