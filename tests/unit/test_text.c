/* test_text.c - the text object: layout, glyph inside test, intersection,
 * parsing and export. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "front/font.h"
#include "lower/bounds.h"
#include "lower/rform.h"
#include "strahl/lower.h"
#include "render/shape.h"
#include "render/text.h"
#include "render_fixtures.h"
#include "strahl/compile.h"

#define TIMROM "/usr/share/povray-3.7/include/timrom.ttf"
#define CYRVETIC "/usr/share/povray-3.7/include/cyrvetic.ttf"

/* the outlines as the front end reads them, in the render form's view */
static struct rtext *build(struct scene *s, const char *path, const char *str, double thick,
			   vec3 off)
{
	const char *err = NULL;
	struct scene_text *st = font_text_build(s, "font.ttf", path, str, strlen(str), thick, off, &err);
	if (!st) {
		print_error("font_text_build: %s\n", err ? err : "?");
		return NULL;
	}
	struct rtext *t = scene_alloc(s, sizeof *t);
	lower_text(st, t);
	return t;
}

/* A hand-made glyph: the square [0,1]^2 with the hole [0.25,0.75]^2, the
 * hole's right side a quadratic arc bulging to x = 0.875 at y = 0.5. */
static struct text_glyph square_glyph(struct text_seg *seg)
{
	struct text_seg s[] = {
		{ 0, 0, 0, 0, 0, 1, true },
		{ 0, 1, 0, 0, 1, 1, true },
		{ 1, 1, 0, 0, 1, 0, true },
		{ 1, 0, 0, 0, 0, 0, true },
		{ 0.25, 0.25, 0, 0, 0.75, 0.25, true },
		{ 0.75, 0.25, 1.0, 0.5, 0.75, 0.75, false },
		{ 0.75, 0.75, 0, 0, 0.25, 0.75, true },
		{ 0.25, 0.75, 0, 0, 0.25, 0.25, true },
	};
	memcpy(seg, s, sizeof s);
	struct text_glyph g;
	memset(&g, 0, sizeof g);
	g.nseg = sizeof s / sizeof s[0];
	g.seg = seg;
	g.hi[0] = g.hi[1] = 1;
	return g;
}

static int sort_hits(struct text_hit *h, int n)
{
	for (int i = 0; i < n; i++)
		for (int j = i + 1; j < n; j++)
			if (h[j].t < h[i].t) {
				struct text_hit x = h[i];
				h[i] = h[j];
				h[j] = x;
			}
	return n;
}

static void glyph_inside__square_with_curved_hole__follows_even_odd_rule(void **st)
{
	(void)st;
	struct text_seg seg[8];
	struct text_glyph g = square_glyph(seg);
	assert_true(text_glyph_inside(&g, 0.1, 0.5));
	assert_true(text_glyph_inside(&g, 0.5, 0.1));
	assert_false(text_glyph_inside(&g, 0.5, 0.5));  /* in the hole */
	assert_false(text_glyph_inside(&g, 0.8, 0.5));  /* in the arc's bulge: hole */
	assert_true(text_glyph_inside(&g, 0.9, 0.5));   /* beyond the bulge (0.875) */
	assert_true(text_glyph_inside(&g, 0.8, 0.3));   /* the arc is narrower there */
	assert_false(text_glyph_inside(&g, 1.1, 0.5));
	assert_false(text_glyph_inside(&g, -0.1, 0.5));
	/* a horizontal through a vertex: counted once */
	assert_true(text_glyph_inside(&g, 0.1, 0.25));
	assert_false(text_glyph_inside(&g, 0.5, 0.75 - 1e-9));
}

static void text_hits__extruded_square__hits_caps_and_walls_with_outward_normals(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct text_seg seg[8];
	struct rtext t;
	memset(&t, 0, sizeof t);
	struct text_glyph g = square_glyph(seg);
	g.dx = 2;
	g.dy = 1;
	t.thickness = 0.5;
	t.nglyphs = 1;
	t.g = &g;
	struct text_hit h[16];
	/* through the solid frame along +z: front cap at z = 0, back at 0.5 */
	int n = sort_hits(h, text_hits(&t, v3(2.1, 1.5, -2), v3(0, 0, 1), 0, INFINITY, h, 16));
	assert_int_equal(n, 2);
	assert_near(h[0].t, 2, 1e-15);
	assert_near(h[0].n.z, -1, 0);
	assert_near(h[1].t, 2.5, 1e-15);
	assert_near(h[1].n.z, 1, 0);
	/* through the hole: nothing */
	assert_int_equal(text_hits(&t, v3(2.5, 1.5, -2), v3(0, 0, 1), 0, INFINITY, h, 16), 0);
	/* across at y = 1.5, z = 0.25: outer wall, hole wall, curved hole wall, outer wall */
	n = sort_hits(h, text_hits(&t, v3(0, 1.5, 0.25), v3(1, 0, 0), 0, INFINITY, h, 16));
	assert_int_equal(n, 4);
	assert_near(h[0].t, 2, 1e-15);
	assert_near(h[1].t, 2.25, 1e-15);
	assert_near(h[2].t, 2.875, 1e-15);
	assert_near(h[3].t, 3, 1e-15);
	assert_near(h[0].n.x, -1, 1e-15); /* the outer contour runs clockwise */
	assert_near(h[3].n.x, 1, 1e-15);
	assert_near(fabs(h[2].n.x), 1, 1e-12); /* the arc's tip is vertical */
	assert_near(h[2].n.z, 0, 0);
	/* above the extrusion: the walls are not hit */
	assert_int_equal(text_hits(&t, v3(0, 1.5, 0.6), v3(1, 0, 0), 0, INFINITY, h, 16), 0);
	/* tmax cuts */
	assert_int_equal(text_hits(&t, v3(0, 1.5, 0.25), v3(1, 0, 0), 0, 2.5, h, 16), 2);
	scene_free(s);
}

static void font_text_build__timrom_word__starts_at_x_zero_and_extrudes_to_thickness(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct rtext *t = build(s, TIMROM, "Hello", 0.3, v3(0, 0, 0));
	assert_non_null(t);
	assert_int_equal(t->nglyphs, 5);
	vec3 lo, hi;
	assert_true(text_bounds(t, &lo, &hi));
	assert_near(lo.x, 0, 1e-12);
	assert_near(lo.z, 0, 0);
	assert_near(hi.z, 0.3, 0);
	/* a cap height about 0.66 em in Times, a word a few em wide */
	assert_true(hi.y > 0.6 && hi.y < 0.75);
	assert_true(hi.x > 2 && hi.x < 3);
	/* glyphs advance left to right */
	for (size_t i = 1; i < t->nglyphs; i++)
		assert_true(t->g[i].dx + t->g[i].lo[0] > t->g[i - 1].dx + t->g[i - 1].lo[0]);
	scene_free(s);
}

static void font_text_build__offset_vector__moves_each_later_glyph_but_not_in_z(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct rtext *a = build(s, TIMROM, "lll", 0.1, v3(0, 0, 0));
	struct rtext *b = build(s, TIMROM, "lll", 0.1, v3(0.5, 0.25, 3));
	assert_non_null(a);
	assert_non_null(b);
	assert_near(b->g[0].dx, a->g[0].dx, 0);
	assert_near(b->g[1].dx - a->g[1].dx, 0.5, 1e-12);
	assert_near(b->g[1].dy - a->g[1].dy, 0.25, 1e-12);
	assert_near(b->g[2].dx - a->g[2].dx, 1.0, 1e-12);
	assert_near(b->g[2].dy - a->g[2].dy, 0.5, 1e-12);
	vec3 lo, hi;
	assert_true(text_bounds(b, &lo, &hi));
	assert_near(lo.z, 0, 0);
	assert_near(hi.z, 0.1, 0);
	scene_free(s);
}

static void font_text_build__space__has_no_outline_but_advances(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct rtext *a = build(s, CYRVETIC, "ii", 0.1, v3(0, 0, 0));
	struct rtext *b = build(s, CYRVETIC, "i i", 0.1, v3(0, 0, 0));
	assert_non_null(a);
	assert_non_null(b);
	assert_int_equal(b->g[1].nseg, 0);
	assert_true(b->g[2].dx > a->g[1].dx + 0.1);
	scene_free(s);
}

static void font_text_build__not_a_font__fails_with_a_message(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	const char *err = NULL;
	assert_null(font_text_build(s, "x.ttf", "/usr/share/povray-3.7/include/colors.inc", "A", 1, 1,
			       v3(0, 0, 0), &err));
	assert_non_null(err);
	assert_null(font_text_build(s, "x.ttf", "/nonexistent/font.ttf", "A", 1, 1, v3(0, 0, 0), &err));
	assert_non_null(err);
	scene_free(s);
}

static void text_inside__letter_o__stroke_inside_counter_outside(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct rtext *t = build(s, TIMROM, "O", 0.5, v3(0, 0, 0));
	assert_non_null(t);
	const struct text_glyph *g = &t->g[0];
	double ym = 0.5 * (g->lo[1] + g->hi[1]);
	double xl = g->dx + g->lo[0] + 0.02, xm = g->dx + 0.5 * (g->lo[0] + g->hi[0]);
	assert_true(text_inside(t, v3(xl, ym, 0.25)));
	assert_false(text_inside(t, v3(xm, ym, 0.25)));
	assert_false(text_inside(t, v3(xl, ym, 0.6)));
	assert_false(text_inside(t, v3(xl, ym, -0.01)));
	/* across the O at mid height: four walls, all vertical */
	struct text_hit h[16];
	int n = text_hits(t, v3(-1, ym, 0.25), v3(1, 0, 0), 0, INFINITY, h, 16);
	assert_int_equal(n, 4);
	sort_hits(h, n);
	assert_near(h[0].t, 1 + g->dx + g->lo[0], 2e-3); /* the O's extreme is near its box */
	for (int i = 0; i < n; i++)
		assert_near(h[i].n.z, 0, 0);
	assert_true(h[0].n.x < 0 && h[3].n.x > 0);
	scene_free(s);
}

/* A scaled text object sees its ray direction scaled by 1/S: the hits are
 * the unit ones times S, bit for bit, out to the ends of the double range
 * (the walls' quadratics square the direction; issue #17). */
static void text_hits__direction_scaled_by_1e_pm_290__same_hits_scaled(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct rtext *t = build(s, CYRVETIC, "Qo", 0.25, v3(0, 0, 0));
	assert_non_null(t);
	vec3 ro = v3(-0.5, 0.3125, -1), rd = v3_norm(v3(1.25, 0.0625, 0.8));
	struct text_hit h0[16], h1[16];
	int n0 = sort_hits(h0, text_hits(t, ro, rd, 0, INFINITY, h0, 16));
	assert_true(n0 >= 2);
	const double k[] = { 0x1p-963, 0x1p963, 1e-290, 1e290, 3 };
	for (size_t j = 0; j < sizeof k / sizeof k[0]; j++) {
		int n1 = sort_hits(h1, text_hits(t, ro, v3_scale(rd, k[j]), 0, INFINITY, h1, 16));
		assert_int_equal(n1, n0);
		for (int i = 0; i < n0; i++) {
			if (k[j] == 0x1p-963 || k[j] == 0x1p963) {
				assert_true(h1[i].t == h0[i].t / k[j]);
				assert_true(h1[i].n.x == h0[i].n.x && h1[i].n.y == h0[i].n.y);
			} else {
				assert_near(h1[i].t * k[j], h0[i].t, 1e-14 * h0[i].t);
				assert_near(h1[i].n.x, h0[i].n.x, 1e-12);
				assert_near(h1[i].n.y, h0[i].n.y, 1e-12);
			}
		}
	}
	scene_free(s);
}

static void text_hits__ray_along_a_long_line__keeps_the_nearest_when_the_buffer_fills(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	char str[101];
	memset(str, 'l', 100);
	str[100] = 0;
	struct rtext *t = build(s, TIMROM, str, 0.2, v3(0, 0, 0));
	assert_non_null(t);
	/* one outline shared by the hundred characters */
	assert_ptr_equal(t->g[0].seg, t->g[99].seg);
	vec3 lo, hi;
	assert_true(text_bounds(t, &lo, &hi));
	const struct text_glyph *g = &t->g[99];
	double y = 0.3, x0 = hi.x + 1;
	/* from the right, looking back along the line: over 200 walls */
	struct text_hit h[8];
	int n = text_hits(t, v3(x0, y, 0.1), v3(-1, 0, 0), 0, INFINITY, h, 8);
	assert_int_equal(n, 8);
	double best = INFINITY;
	for (int i = 0; i < n; i++)
		best = fmin(best, h[i].t);
	/* the last l's right wall, near its box */
	assert_true(best >= x0 - (g->dx + g->hi[0]) - 1e-12);
	assert_true(best < x0 - (g->dx + g->lo[0]));
	scene_free(s);
}

/* ---- through the front end and the renderer ---------------------------- */

static struct scene *compile(struct compile_result *r, const char *text, bool *ok)
{
	struct compile_opts o;
	compile_opts_default(&o);
	o.text = text;
	o.text_len = strlen(text);
	o.path = "t.scene";
	o.diag = fopen("/dev/null", "w");
	*ok = strahl_compile(&o, r);
	fclose(o.diag);
	return r->scene;
}

static void parse_text__ttf_string_thickness_offset__builds_a_text_object(void **st)
{
	(void)st;
	struct compile_result r;
	bool ok;
	struct scene *s = compile(&r,
				  "text { ttf \"timrom.ttf\", concat(\"H\", \"i\"), 0.5, <0.1, 0, 0>\n"
				  "  pigment { rgb 1 } translate x*2 }\n",
				  &ok);
	assert_true(ok);
	assert_int_equal(s->nobjects, 1);
	const struct scene_object *o = s->objects[0];
	assert_int_equal(o->kind, SHAPE_TEXT);
	assert_non_null(o->u.text);
	assert_int_equal(o->u.text->nglyphs, 2);
	assert_string_equal(o->u.text->font, "timrom.ttf");
	assert_near(o->u.text->thickness, 0.5, 0);
	assert_near(o->u.text->offset.x, 0.1, 0);
	/* POV-Ray's tiny rotate <0.001, 0.001, 0.001>, then the translate */
	assert_non_null(o->trans);
	assert_near(o->trans->m[3][0], 2, 1e-15);
	assert_true(o->trans->m[0][1] != 0);
	assert_near(o->trans->m[0][1], 0.001 * M_PI / 180, 1e-9);
	compile_result_release(&r);
}

static void parse_text__missing_font__is_an_error(void **st)
{
	(void)st;
	struct compile_result r;
	bool ok;
	compile(&r, "text { ttf \"no_such_font.ttf\" \"Hi\" 1, 0 }\n", &ok);
	assert_false(ok);
	assert_true(r.nerrors > 0);
	compile_result_release(&r);
}

static void export_text__round_trip__same_font_string_and_transform(void **st)
{
	(void)st;
	struct compile_result r, r2;
	bool ok;
	struct scene *s = compile(&r,
				  "text { ttf \"cyrvetic.ttf\" \"A\\\"b\\t\" 0.25, <0.1, 0.2, 0>\n"
				  "  pigment { rgb 1 } rotate y*30 }\n",
				  &ok);
	assert_true(ok);
	char *buf = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&buf, &len);
	assert_true(scene_export_sdl(m, s));
	fclose(m);
	struct scene *s2 = compile(&r2, buf, &ok);
	assert_true(ok);
	assert_int_equal(s2->nobjects, 1);
	const struct scene_object *a = s->objects[0], *b = s2->objects[0];
	assert_int_equal(b->kind, SHAPE_TEXT);
	assert_string_equal(b->u.text->font, "cyrvetic.ttf");
	assert_int_equal(b->u.text->len, 4);
	assert_memory_equal(b->u.text->string, "A\"b\t", 4);
	assert_near(b->u.text->thickness, 0.25, 0);
	assert_near(b->u.text->offset.y, 0.2, 0);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 3; j++)
			assert_near(b->trans->m[i][j], a->trans->m[i][j], 1e-12);
	free(buf);
	compile_result_release(&r2);
	compile_result_release(&r);
}

static void shape_text__in_a_difference__inside_test_cuts_the_box(void **st)
{
	(void)st;
	struct compile_result r;
	bool ok;
	/* the camera at the origin so the centred world is the world */
	struct scene *s = compile(&r,
				  "camera { location 0 look_at z }\n"
				  "difference { box { <-1, -1, 1>, <4, 2, 3> }\n"
				  "  text { ttf \"timrom.ttf\" \"l\" 5, 0 translate <0, 0, -1> } }\n",
				  &ok);
	assert_true(ok);
	struct rform *rf = lower_scene(s, 1);
	assert_int_equal(rf->nobj, 1);
	const struct robj *o = rf->obj[0];
	const struct scene_text *t = s->objects[0]->u.csg.children[1]->u.text;
	const struct text_glyph *g = &t->g[0];
	double xs = g->dx + 0.5 * (g->lo[0] + g->hi[0]), ys = 0.3;
	/* in the stroke of the l the box is cut away: the ray passes through */
	struct hit h;
	assert_false(shape_nearest(o, v3(xs, ys, 0), v3(0, 0, 1), 0, INFINITY, &h) && h.t < 3);
	assert_false(shape_inside(o, v3(xs, ys, 2)));
	/* beside it the box is whole */
	assert_true(shape_nearest(o, v3(3, ys, 0), v3(0, 0, 1), 0, INFINITY, &h));
	assert_near(h.t, 1, 1e-12);
	assert_true(shape_inside(o, v3(3, ys, 2)));
	/* a ray along x at z = 2 meets the stroke's walls: normals face the ray's side */
	assert_true(shape_nearest(o, v3(-0.5, ys, 2), v3(1, 0, 0), 0, INFINITY, &h));
	assert_true(h.t > 0.5 && h.t < 0.5 + xs);
	vec3 ns, ng;
	shape_normals(&h, v3_madd(v3(-0.5, ys, 2), v3(1, 0, 0), h.t), &ns, &ng);
	assert_near(fabs(ng.x), 1, 1e-3);
	lower_free(rf);
	compile_result_release(&r);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(glyph_inside__square_with_curved_hole__follows_even_odd_rule),
		cmocka_unit_test(text_hits__extruded_square__hits_caps_and_walls_with_outward_normals),
		cmocka_unit_test(font_text_build__timrom_word__starts_at_x_zero_and_extrudes_to_thickness),
		cmocka_unit_test(font_text_build__offset_vector__moves_each_later_glyph_but_not_in_z),
		cmocka_unit_test(font_text_build__space__has_no_outline_but_advances),
		cmocka_unit_test(font_text_build__not_a_font__fails_with_a_message),
		cmocka_unit_test(text_inside__letter_o__stroke_inside_counter_outside),
		cmocka_unit_test(text_hits__direction_scaled_by_1e_pm_290__same_hits_scaled),
		cmocka_unit_test(text_hits__ray_along_a_long_line__keeps_the_nearest_when_the_buffer_fills),
		cmocka_unit_test(parse_text__ttf_string_thickness_offset__builds_a_text_object),
		cmocka_unit_test(parse_text__missing_font__is_an_error),
		cmocka_unit_test(export_text__round_trip__same_font_string_and_transform),
		cmocka_unit_test(shape_text__in_a_difference__inside_test_cuts_the_box),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
