/* text.c - POV-Ray's text object (text.h): font reading with FreeType,
 * layout as POV-Ray 3.7 does it, and ray intersection with the extruded
 * glyphs.
 *
 * Intersection: the caps are the planes z = 0 and z = thickness, hit where
 * the glyph's outline contains the point; the side walls are the outline
 * segments swept along z.  Along a segment the ray's projection onto the
 * xy plane is a line a x + b y + c = 0; a line segment meets it at one
 * parameter, a quadratic Bezier at the roots of one quadratic (taken in its
 * cancellation-free form).  Segment parameters are accepted with a margin
 * of a few ulps (they are relative to the segment), so that a ray through
 * a shared end point does not slip between two segments.
 */
#include "render/text.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_TRUETYPE_TABLES_H
#include FT_TRUETYPE_TAGS_H

#include "strahl/scene.h"
#include "util/arena.h"

/* margin on a segment parameter in [0, 1] */
#define SEG_SLACK (64 * DBL_EPSILON)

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

struct text_data *text_build(struct scene *s, const char *font, const char *path,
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
	struct text_data *t = scene_alloc(s, sizeof *t);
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

static void zrange(const struct text_data *t, double *z0, double *z1)
{
	*z0 = fmin(0, t->thickness);
	*z1 = fmax(0, t->thickness);
}

bool text_bounds(const struct text_data *t, vec3 *lo, vec3 *hi)
{
	bool any = false;
	double z0, z1;
	zrange(t, &z0, &z1);
	for (size_t i = 0; i < t->nglyphs; i++) {
		const struct text_glyph *g = &t->g[i];
		if (!g->nseg)
			continue;
		vec3 a = v3(g->lo[0] + g->dx, g->lo[1] + g->dy, z0);
		vec3 b = v3(g->hi[0] + g->dx, g->hi[1] + g->dy, z1);
		if (!any) {
			*lo = a;
			*hi = b;
			any = true;
		} else {
			*lo = v3_min(*lo, a);
			*hi = v3_max(*hi, b);
		}
	}
	return any;
}

/* ---- inside ------------------------------------------------------------ */

static double bez(double p0, double p1, double p2, double s)
{
	double r = 1 - s;
	return r * r * p0 + 2 * s * r * p1 + s * s * p2;
}

/* The parameter in [sa, sb] where the quadratic A s^2 + B s + C is zero,
 * given that it changes sign (or reaches zero) on that monotonic piece. */
static double piece_root(double A, double B, double C, double sa, double sb)
{
	double r1, r2;
	if (A == 0) {
		r1 = r2 = B != 0 ? -C / B : sa;
	} else {
		double disc = fmax(0, B * B - 4 * A * C);
		double q = -0.5 * (B + copysign(sqrt(disc), B));
		if (q == 0) {
			r1 = r2 = 0;
		} else {
			r1 = q / A;
			r2 = C / q;
		}
	}
	/* the one nearer the piece, clamped into it */
	double d1 = r1 < sa ? sa - r1 : (r1 > sb ? r1 - sb : 0);
	double d2 = r2 < sa ? sa - r2 : (r2 > sb ? r2 - sb : 0);
	double r = d1 <= d2 ? r1 : r2;
	if (!(r >= sa))
		r = sa;
	if (r > sb)
		r = sb;
	return r;
}

/* Crossings of the ray from (px, py) towards +x with segment q: a point
 * counts as above when y >= py (the half-open rule, so shared end points
 * count once). */
static int seg_crossings(const struct text_seg *q, double px, double py)
{
	if (q->line) {
		if ((q->y0 >= py) == (q->y2 >= py))
			return 0;
		double xc = q->x0 + (py - q->y0) * (q->x2 - q->x0) / (q->y2 - q->y0);
		return xc > px;
	}
	double y0 = q->y0, y1 = q->y1, y2 = q->y2;
	if ((y0 < py && y1 < py && y2 < py) || (y0 >= py && y1 >= py && y2 >= py))
		return 0;
	double A = y0 - 2 * y1 + y2, B = 2 * (y1 - y0), C = y0 - py;
	/* split at the y extremum into monotonic pieces */
	double sp[3], yp[3];
	int np = 0;
	sp[np] = 0;
	yp[np++] = y0;
	if (A != 0) {
		double se = (y0 - y1) / A;
		if (se > 0 && se < 1) {
			sp[np] = se;
			yp[np++] = bez(y0, y1, y2, se);
		}
	}
	sp[np] = 1;
	yp[np++] = y2;
	int n = 0;
	for (int i = 0; i + 1 < np; i++) {
		if ((yp[i] >= py) == (yp[i + 1] >= py))
			continue;
		double s = piece_root(A, B, C, sp[i], sp[i + 1]);
		if (bez(q->x0, q->x1, q->x2, s) > px)
			n++;
	}
	return n;
}

bool text_glyph_inside(const struct text_glyph *g, double x, double y)
{
	if (!g->nseg || x < g->lo[0] || x > g->hi[0] || y < g->lo[1] || y > g->hi[1])
		return false;
	int n = 0;
	for (size_t i = 0; i < g->nseg; i++)
		n += seg_crossings(&g->seg[i], x, y);
	return (n & 1) != 0;
}

bool text_inside(const struct text_data *t, vec3 p)
{
	double z0, z1;
	zrange(t, &z0, &z1);
	if (!(p.z >= z0 && p.z <= z1))
		return false;
	for (size_t i = 0; i < t->nglyphs; i++) {
		const struct text_glyph *g = &t->g[i];
		if (text_glyph_inside(g, p.x - g->dx, p.y - g->dy))
			return true;
	}
	return false;
}

/* ---- intersection ------------------------------------------------------ */

/* Add a hit; with the buffer full, the farthest one gives way to a nearer
 * one, so the nearest hits survive however many glyphs a ray crosses. */
static int push(struct text_hit *buf, int n, int cap, double t, double tmin, double tmax, vec3 nn)
{
	if (!(t > tmin && t < tmax) || cap <= 0)
		return n;
	if (n >= cap) {
		int far = 0;
		for (int i = 1; i < n; i++)
			if (buf[i].t > buf[far].t)
				far = i;
		if (!(t < buf[far].t))
			return n;
		buf[far].t = t;
		buf[far].n = nn;
		return n;
	}
	buf[n].t = t;
	buf[n].n = nn;
	return n + 1;
}

/* Slab test of the ray against a glyph's box, widened by a relative
 * margin. */
static bool box_maybe(const struct text_glyph *g, double z0, double z1, vec3 o, vec3 d,
		      double tmin, double tmax)
{
	double lo[3] = { g->lo[0], g->lo[1], z0 }, hi[3] = { g->hi[0], g->hi[1], z1 };
	double ov[3] = { o.x, o.y, o.z }, dv[3] = { d.x, d.y, d.z };
	double tn = tmin, tf = tmax;
	for (int i = 0; i < 3; i++) {
		double m = 1e-9 * (fabs(lo[i]) + fabs(hi[i]) + (hi[i] - lo[i]));
		double a = lo[i] - m, b = hi[i] + m;
		if (dv[i] == 0) {
			if (ov[i] < a || ov[i] > b)
				return false;
			continue;
		}
		double t0 = (a - ov[i]) / dv[i], t1 = (b - ov[i]) / dv[i];
		if (t0 > t1) {
			double tt = t0;
			t0 = t1;
			t1 = tt;
		}
		if (t0 > tn)
			tn = t0;
		if (t1 < tf)
			tf = t1;
	}
	return tn <= tf;
}

static int glyph_hits(const struct text_glyph *g, double z0, double z1, vec3 P, vec3 D,
		      double tmin, double tmax, struct text_hit *buf, int n, int cap)
{
	/* caps */
	if (D.z != 0) {
		double t0 = (z0 - P.z) / D.z, t1 = (z1 - P.z) / D.z;
		if (t0 > tmin && t0 < tmax &&
		    text_glyph_inside(g, P.x + t0 * D.x, P.y + t0 * D.y))
			n = push(buf, n, cap, t0, tmin, tmax, v3(0, 0, -1));
		if (t1 > tmin && t1 < tmax &&
		    text_glyph_inside(g, P.x + t1 * D.x, P.y + t1 * D.y))
			n = push(buf, n, cap, t1, tmin, tmax, v3(0, 0, 1));
	}
	if (D.x == 0 && D.y == 0)
		return n;
	bool usex = fabs(D.x) >= fabs(D.y);
	double a = D.y, b = -D.x, c = P.y * D.x - P.x * D.y;
	for (size_t i = 0; i < g->nseg; i++) {
		const struct text_seg *q = &g->seg[i];
		double ss[2];
		int ns = 0;
		if (q->line) {
			double ex = q->x2 - q->x0, ey = q->y2 - q->y0;
			double den = ex * D.y - ey * D.x;
			if (den == 0)
				continue;
			double wx = P.x - q->x0, wy = P.y - q->y0;
			double s = (wx * D.y - wy * D.x) / den;
			if (!(s >= -SEG_SLACK && s <= 1 + SEG_SLACK))
				continue;
			double t = (wx * ey - wy * ex) / den;
			double z = P.z + t * D.z;
			if (z >= z0 && z <= z1)
				n = push(buf, n, cap, t, tmin, tmax, v3_norm(v3(-ey, ex, 0)));
			continue;
		}
		double xt2 = q->x0 - 2 * q->x1 + q->x2, xt1 = 2 * (q->x1 - q->x0);
		double yt2 = q->y0 - 2 * q->y1 + q->y2, yt1 = 2 * (q->y1 - q->y0);
		double C2 = a * xt2 + b * yt2, C1 = a * xt1 + b * yt1, C0 = a * q->x0 + b * q->y0 + c;
		if (C2 == 0) {
			if (C1 != 0)
				ss[ns++] = -C0 / C1;
		} else {
			double disc = C1 * C1 - 4 * C2 * C0;
			if (disc < 0)
				continue;
			double qq = -0.5 * (C1 + copysign(sqrt(disc), C1));
			if (qq != 0) {
				ss[ns++] = qq / C2;
				ss[ns++] = C0 / qq;
			} else if (-C0 / C2 >= 0) {
				ss[ns++] = sqrt(-C0 / C2);
				ss[ns++] = -ss[0];
			}
		}
		for (int k = 0; k < ns; k++) {
			double s = ss[k];
			if (!(s >= -SEG_SLACK && s <= 1 + SEG_SLACK))
				continue;
			double X = bez(q->x0, q->x1, q->x2, s), Y = bez(q->y0, q->y1, q->y2, s);
			double t = usex ? (X - P.x) / D.x : (Y - P.y) / D.y;
			double z = P.z + t * D.z;
			if (!(z >= z0 && z <= z1))
				continue;
			vec3 nn = v3(-(2 * yt2 * s + yt1), 2 * xt2 * s + xt1, 0);
			if (!(v3_dot(nn, nn) > 0))
				continue;
			n = push(buf, n, cap, t, tmin, tmax, v3_norm(nn));
		}
	}
	return n;
}

int text_hits(const struct text_data *t, vec3 ro, vec3 rd, double tmin, double tmax,
	      struct text_hit *buf, int cap)
{
	double z0, z1;
	zrange(t, &z0, &z1);
	int n = 0;
	for (size_t i = 0; i < t->nglyphs; i++) {
		const struct text_glyph *g = &t->g[i];
		if (!g->nseg)
			continue;
		vec3 P = v3(ro.x - g->dx, ro.y - g->dy, ro.z);
		if (!box_maybe(g, z0, z1, P, rd, tmin, tmax))
			continue;
		n = glyph_hits(g, z0, z1, P, rd, tmin, tmax, buf, n, cap);
	}
	return n;
}
