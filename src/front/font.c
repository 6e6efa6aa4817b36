/* font.c - text { ttf ... }: the glyph outlines read with FreeType where the
 * scene is compiled (font.h), laid out as POV-Ray 3.7 lays them out, into
 * the scene graph's plain outline data (struct scene_text; the tracer's
 * hit and inside tests are render/text.c's). */
#include "front/font.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_TRUETYPE_TABLES_H
#include FT_TRUETYPE_TAGS_H

#include "util/arena.h"

/* ---- building ---------------------------------------------------------- */

struct segbuf {
	size_t n, cap;
	struct text_seg *s;
};

static void seg_push(struct segbuf *b, double x0, double y0, double x1, double y1, double x2,
		     double y2, bool line)
{
	if (line && x0 == x2 && y0 == y2)
		return;
	if (b->n == b->cap) {
		b->cap = b->cap ? 2 * b->cap : 32;
		b->s = xrealloc(b->s, b->cap * sizeof *b->s);
	}
	struct text_seg *s = &b->s[b->n++];
	s->x0 = x0;
	s->y0 = y0;
	s->x1 = x1;
	s->y1 = y1;
	s->x2 = x2;
	s->y2 = y2;
	s->line = line;
}

/* One contour of cnt points (x, y, on) into segments, walked as POV-Ray
 * walks it: the first point starts the outline whatever its flag, a run of
 * off-curve points has implied on-curve midpoints, and the contour closes
 * back to its first point. */
static void contour_segs(struct segbuf *b, const double *x, const double *y,
			 const unsigned char *on, size_t cnt)
{
	double x0 = x[0], y0 = y[0];
	for (size_t j = 1; j <= cnt; j++) {
		size_t jj = j == cnt ? 0 : j;
		double x1 = x[jj], y1 = y[jj];
		if (on[jj]) {
			seg_push(b, x0, y0, x1, y1, x1, y1, true);
			x0 = x1;
			y0 = y1;
			continue;
		}
		double x2, y2;
		if (j == cnt) {
			x2 = x[0];
			y2 = y[0];
		} else {
			size_t k = j + 1 == cnt ? 0 : j + 1;
			x2 = x[k];
			y2 = y[k];
			if (!on[k]) {
				x2 = 0.5 * (x1 + x2);
				y2 = 0.5 * (y1 + y2);
			}
		}
		seg_push(b, x0, y0, x1, y1, x2, y2, false);
		x0 = x2;
		y0 = y2;
	}
}

static unsigned rd16(const unsigned char *p) { return (unsigned)p[0] << 8 | p[1]; }

struct hmtx {
	unsigned char *buf;
	FT_ULong len;
	unsigned nhm;
};

/* advance width and left side bearing of glyph gi (font units) */
static void hmtx_get(const struct hmtx *h, FT_UInt gi, int *aw, int *lsb)
{
	*aw = 0;
	*lsb = 0;
	if (!h->buf || h->nhm == 0)
		return;
	unsigned i = gi < h->nhm ? gi : h->nhm - 1;
	if (4ul * i + 4 <= h->len)
		*aw = (int)rd16(h->buf + 4 * i);
	if (gi < h->nhm) {
		if (4ul * gi + 4 <= h->len)
			*lsb = (int)(int16_t)rd16(h->buf + 4 * gi + 2);
	} else {
		unsigned long off = 4ul * h->nhm + 2ul * (gi - h->nhm);
		if (off + 2 <= h->len)
			*lsb = (int)(int16_t)rd16(h->buf + off);
	}
}

/* The outline of glyph gi into g (em units); *xmin gets its smallest x in
 * font units (0 when it has no outline).  False on a font error. */
static bool glyph_load(struct scene *s, FT_Face face, FT_UInt gi, unsigned ch,
		       struct text_glyph *g, long *xmin, const char **err)
{
	double fu = 1.0 / face->units_per_EM;
	*xmin = 0;
	g->nseg = 0;
	g->seg = NULL;
	g->lo[0] = g->lo[1] = g->hi[0] = g->hi[1] = 0;
	if (ch == ' ') /* POV-Ray reads no outline for a space */
		return true;
	if (FT_Load_Glyph(face, gi, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING) ||
	    face->glyph->format != FT_GLYPH_FORMAT_OUTLINE) {
		*err = "cannot read a glyph outline from the font";
		return false;
	}
	const FT_Outline *ol = &face->glyph->outline;
	if (ol->n_points <= 0 || ol->n_contours <= 0)
		return true;
	size_t np = (size_t)ol->n_points;
	double *x = xmalloc(np * sizeof *x), *y = xmalloc(np * sizeof *y);
	unsigned char *on = xmalloc(np);
	long mn = ol->points[0].x;
	for (size_t i = 0; i < np; i++) {
		int tag = FT_CURVE_TAG(ol->tags[i]);
		if (tag == FT_CURVE_TAG_CUBIC) {
			free(x);
			free(y);
			free(on);
			*err = "the font has cubic (PostScript) outlines; only TrueType fonts are read";
			return false;
		}
		if (ol->points[i].x < mn)
			mn = ol->points[i].x;
		x[i] = (double)ol->points[i].x * fu;
		y[i] = (double)ol->points[i].y * fu;
		on[i] = tag == FT_CURVE_TAG_ON;
	}
	*xmin = mn;
	struct segbuf b = { 0, 0, NULL };
	size_t first = 0;
	for (int c = 0; c < ol->n_contours; c++) {
		size_t last = (size_t)ol->contours[c];
		if (last >= np || last < first)
			break;
		contour_segs(&b, x + first, y + first, on + first, last - first + 1);
		first = last + 1;
	}
	free(x);
	free(y);
	free(on);
	if (b.n) {
		g->seg = scene_alloc(s, b.n * sizeof *g->seg);
		memcpy(g->seg, b.s, b.n * sizeof *g->seg);
		g->nseg = b.n;
		g->lo[0] = g->hi[0] = b.s[0].x0;
		g->lo[1] = g->hi[1] = b.s[0].y0;
		for (size_t i = 0; i < b.n; i++) {
			const struct text_seg *q = &b.s[i];
			double px[3] = { q->x0, q->x1, q->x2 }, py[3] = { q->y0, q->y1, q->y2 };
			for (int k = 0; k < 3; k++) {
				g->lo[0] = fmin(g->lo[0], px[k]);
				g->hi[0] = fmax(g->hi[0], px[k]);
				g->lo[1] = fmin(g->lo[1], py[k]);
				g->hi[1] = fmax(g->hi[1], py[k]);
			}
		}
	}
	free(b.s);
	return true;
}

/* The glyph of character ch: the Unicode map first (FreeType's default),
 * then a Microsoft symbol map (the character itself, then at U+F000 + ch,
 * where symbol fonts put their 8-bit codes), then any other map. */
static FT_UInt char_glyph(FT_Face face, unsigned ch)
{
	FT_UInt gi = 0;
	if (!FT_Select_Charmap(face, FT_ENCODING_UNICODE))
		gi = FT_Get_Char_Index(face, ch);
	for (int i = 0; gi == 0 && i < face->num_charmaps; i++) {
		FT_CharMap cm = face->charmaps[i];
		if (cm->encoding == FT_ENCODING_UNICODE || FT_Set_Charmap(face, cm))
			continue;
		gi = FT_Get_Char_Index(face, ch);
		if (gi == 0 && cm->encoding == FT_ENCODING_MS_SYMBOL && ch < 0x100)
			gi = FT_Get_Char_Index(face, 0xF000u + ch);
	}
	return gi;
}

static char *sdup(struct scene *s, const char *p, size_t n)
{
	char *d = scene_alloc(s, n + 1);
	memcpy(d, p, n);
	d[n] = 0;
	return d;
}

struct scene_text *font_text_build(struct scene *s, const char *font, const char *path,
				   const char *string, size_t len, double thickness, vec3 offset,
				   const char **err)
{
	FT_Library lib;
	FT_Face face;
	*err = NULL;
	if (FT_Init_FreeType(&lib)) {
		*err = "cannot start the font reader";
		return NULL;
	}
	if (FT_New_Face(lib, path, 0, &face)) {
		FT_Done_FreeType(lib);
		*err = "cannot read the font file (not a TrueType font?)";
		return NULL;
	}
	if (!FT_IS_SFNT(face) || face->units_per_EM == 0) {
		FT_Done_Face(face);
		FT_Done_FreeType(lib);
		*err = "not a TrueType font";
		return NULL;
	}
	struct hmtx hm = { NULL, 0, 0 };
	{
		TT_HoriHeader *hh = FT_Get_Sfnt_Table(face, FT_SFNT_HHEA);
		FT_ULong n = 0;
		if (hh && !FT_Load_Sfnt_Table(face, TTAG_hmtx, 0, NULL, &n) && n > 0) {
			hm.buf = xmalloc(n);
			if (FT_Load_Sfnt_Table(face, TTAG_hmtx, 0, hm.buf, &n)) {
				free(hm.buf);
				hm.buf = NULL;
			} else {
				hm.len = n;
				hm.nhm = hh->number_Of_HMetrics;
			}
		}
	}
	struct scene_text *t = scene_alloc(s, sizeof *t);
	t->font = sdup(s, font, strlen(font));
	t->path = sdup(s, path, strlen(path));
	t->string = sdup(s, string, len);
	t->len = len;
	t->thickness = thickness;
	t->offset = offset;
	t->nglyphs = len;
	t->g = scene_alloc(s, (len ? len : 1) * sizeof *t->g);
	double fu = 1.0 / face->units_per_EM;
	double tx = 0, ty = 0; /* POV-Ray's running offset; its z is never used */
	FT_UInt prev = 0;
	bool ok = true;
	struct gcache {
		FT_UInt gi;
		bool space;
		long xmin;
		struct text_glyph g;
	} *cache = NULL;
	size_t ncache = 0, ccap = 0;
	for (size_t i = 0; i < len && ok; i++) {
		unsigned ch = (unsigned char)string[i];
		FT_UInt gi = char_glyph(face, ch);
		struct text_glyph *g = &t->g[i];
		long xmin;
		int aw, lsb;
		/* one outline per distinct glyph, shared by its characters */
		size_t k;
		bool space = ch == ' ';
		for (k = 0; k < ncache; k++)
			if (cache[k].gi == gi && cache[k].space == space)
				break;
		if (k == ncache) {
			if (ncache == ccap) {
				ccap = ccap ? 2 * ccap : 16;
				cache = xrealloc(cache, ccap * sizeof *cache);
			}
			if (!glyph_load(s, face, gi, ch, &cache[k].g, &cache[k].xmin, err)) {
				ok = false;
				break;
			}
			cache[k].gi = gi;
			cache[k].space = space;
			ncache++;
		}
		*g = cache[k].g;
		xmin = cache[k].xmin;
		hmtx_get(&hm, gi, &aw, &lsb);
		if (i == 0) {
			/* the first glyph's left edge at x = 0 */
			g->dx = -(double)xmin * fu;
			g->dy = 0;
			tx = (double)(aw - lsb) * fu;
			ty = 0;
		} else {
			long kx = 0;
			FT_Vector kv;
			if (FT_HAS_KERNING(face) && !FT_Get_Kerning(face, prev, gi, FT_KERNING_UNSCALED, &kv))
				kx = kv.x;
			if (kx < -(long)face->units_per_EM)
				kx = -(long)face->units_per_EM;
			g->dx = tx + (double)(lsb - xmin + kx) * fu;
			g->dy = ty;
			tx += (double)(aw + kx) * fu;
		}
		tx += offset.x;
		ty += offset.y;
		prev = gi;
	}
	free(cache);
	free(hm.buf);
	FT_Done_Face(face);
	FT_Done_FreeType(lib);
	return ok ? t : NULL;
}
