/* font.h - text { ttf ... } outlines, read where the scene is compiled.
 *
 * text { ttf "font.ttf" "string" thickness, offset } is, as in POV-Ray 3.7,
 * one extruded glyph per character: the outline (in em units, font units
 * divided by unitsPerEm) swept from z = 0 to z = thickness.  The first
 * glyph starts at x = 0; each next one at the previous pen position plus
 * advance width and kerning; offset is added after every character (its z
 * is ignored for placement, as in POV-Ray).  A glyph's outline is a list
 * of segments (lines and quadratic Beziers) built from the TrueType
 * contours exactly as POV-Ray walks them.
 */
#ifndef STRAHL_FRONT_FONT_H
#define STRAHL_FRONT_FONT_H

#include <stddef.h>

#include "strahl/scene.h"

/* Read the font at path and lay out string (len bytes, each a Latin-1 code
 * point).  Everything is allocated in s's arena.  NULL with *err set (a
 * static message) when the font cannot be read. */
struct scene_text *font_text_build(struct scene *s, const char *font, const char *path,
				   const char *string, size_t len, double thickness, vec3 offset,
				   const char **err);

#endif
