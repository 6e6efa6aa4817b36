/* text.h - POV-Ray's text object: ttf glyph outlines, laid out and extruded.
 *
 * text { ttf "font.ttf" "string" thickness, offset } is, as in POV-Ray 3.7,
 * one extruded glyph per character: the outline (in em units, font units
 * divided by unitsPerEm) swept from z = 0 to z = thickness.  The first
 * glyph starts at x = 0; each next one at the previous pen position plus
 * advance width and kerning; offset is added after every character (its z
 * is ignored for placement, as in POV-Ray).  Outlines are read with
 * FreeType; layout, segments, intersection and the inside test are here.
 *
 * A glyph's outline is a list of segments (lines and quadratic Beziers)
 * built from the TrueType contours exactly as POV-Ray walks them.
 */
#ifndef STRAHL_RENDER_TEXT_H
#define STRAHL_RENDER_TEXT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "math/vec.h"

struct scene;

/* One outline piece: a line p0-p2 (p1 unused) or a quadratic Bezier with
 * control point p1, in the glyph's own em units. */
struct text_seg {
	double x0, y0, x1, y1, x2, y2;
	bool line;
};

struct text_glyph {
	double dx, dy;           /* placement: text space = glyph space + (dx, dy) */
	size_t nseg;
	struct text_seg *seg;
	double lo[2], hi[2];     /* bounds of the segments' points, glyph space */
};

struct text_data {
	char *font;              /* the font file as written */
	char *path;              /* the file that was read */
	char *string;            /* the text, bytes as written */
	size_t len;
	double thickness;        /* extrusion along +z from 0 */
	vec3 offset;             /* as written */
	size_t nglyphs;
	struct text_glyph *g;    /* one per character, in order */
};

/* Read the font at path and lay out string (len bytes, each a Latin-1 code
 * point).  Everything is allocated in s's arena.  NULL with *err set (a
 * static message) when the font cannot be read. */
struct text_data *text_build(struct scene *s, const char *font, const char *path,
			     const char *string, size_t len, double thickness, vec3 offset,
			     const char **err);

/* Bounds of the whole text in its own space; false when it has no outline. */
bool text_bounds(const struct text_data *t, vec3 *lo, vec3 *hi);

/* One surface crossing of a ray with the text. */
struct text_hit {
	double t;
	vec3 n;                  /* unit normal, text space, not oriented to the ray */
};

/* Every crossing with tmin < t < tmax of the ray ro + t rd (text space),
 * at most cap written; returns how many. */
int text_hits(const struct text_data *t, vec3 ro, vec3 rd, double tmin, double tmax,
	      struct text_hit *buf, int cap);

/* Is the text-space point p inside the extruded text? */
bool text_inside(const struct text_data *t, vec3 p);

/* Is (x, y) inside glyph g's outline (glyph space; even-odd rule)? */
bool text_glyph_inside(const struct text_glyph *g, double x, double y);

#endif
