/* image.h - image files in the scene (image.c, hfield.c): image_map,
 * image_pattern, bump_map and height_field, read at compile time through
 * compile_opts.load_image. */
#ifndef STRAHL_FRONT_IMAGE_H
#define STRAHL_FRONT_IMAGE_H

#include <stdbool.h>

#include "strahl/scene.h"

struct front;
struct tv;
struct unsup;

/* After the keyword (the next token is '{'), through the '}': p becomes
 * the image pigment / pattern, n the bump map.  false: a refused form
 * (function images, iff, pot, tiff, premultiplied), marked in *u and its
 * block skipped. */
bool parse_image_map(struct front *F, struct pigment *p, const struct unsup **u);
bool parse_image_pattern(struct front *F, struct pigment *p, const struct unsup **u);
bool parse_bump_map(struct front *F, struct normal *n, const struct unsup **u);

/* material_map { FILE ... texture { } ... } after the keyword: t (a
 * patterned texture with its pattern allocated) becomes the material map;
 * false: a refused form, marked in *u */
bool parse_material_map(struct front *F, struct texture *t, const struct unsup **u);

/* height_field { FILE [water_level W] [smooth] [hierarchy B] ... }: after
 * the '{', up to the object's modifiers. */
void parse_height_field(struct front *F, struct scene_object *o, const struct unsup **u);

/* image.c for hfield.c: the image file spec, the image decoded without
 * gamma correction unless it says `gamma`; NULL: refused (marked) */
const struct image_data *parse_image_file(struct front *F, bool gamma_correct, const struct unsup **u);

#endif
