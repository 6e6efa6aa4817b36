/* text.h - POV-Ray's text object: ttf glyph outlines, laid out and extruded.
 *
 * text { ttf "font.ttf" "string" thickness, offset } is, as in POV-Ray 3.7,
 * one extruded glyph per character: the outline (in em units, font units
 * divided by unitsPerEm) swept from z = 0 to z = thickness.  The first
 * glyph starts at x = 0; each next one at the previous pen position plus
 * advance width and kerning; offset is added after every character (its z
 * is ignored for placement, as in POV-Ray).  Outlines are read with
 * FreeType and laid out by the front end (front/font.c); intersection and
 * the inside test are here.
 *
 * A glyph's outline is a list of segments (lines and quadratic Beziers)
 * built from the TrueType contours exactly as POV-Ray walks them.
 */
#ifndef STRAHL_RENDER_TEXT_H
#define STRAHL_RENDER_TEXT_H

#include <stdbool.h>
#include <stddef.h>

#include "lower/rform.h"
#include "math/vec.h"

/* The outlines (struct text_glyph, strahl/types.h) are read by the front end
 * (front/font.c); the render form holds them as a struct rtext
 * (lower/rform.h). */

/* One surface crossing of a ray with the text. */
struct text_hit {
	double t;
	vec3 n;                  /* unit normal, text space, not oriented to the ray */
};

/* Every crossing with tmin < t < tmax of the ray ro + t rd (text space),
 * at most cap written; returns how many. */
int text_hits(const struct rtext *t, vec3 ro, vec3 rd, double tmin, double tmax,
	      struct text_hit *buf, int cap);

/* Is the text-space point p inside the extruded text? */
bool text_inside(const struct rtext *t, vec3 p);

/* Is (x, y) inside glyph g's outline (glyph space; even-odd rule)? */
bool text_glyph_inside(const struct text_glyph *g, double x, double y);

#endif
