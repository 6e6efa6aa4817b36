/* test_features.c - strahl check --features: what the token stream
 * records (src/front/features.c), and the feature table checked against
 * the compiler itself: every entry is compiled in a small scene, and the
 * table's "modelled" must agree with what the compiler says about it. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "app/imgload.h"
#include "front/features.h"
#include "front/keywords.h"
#include "strahl/compile.h"

struct run {
	struct compile_result r;
	bool ok;
	char *diag;
	size_t len;
};

static void compile_features(struct run *x, const char *text)
{
	struct compile_opts co;
	FILE *d;
	compile_opts_default(&co);
	co.path = "t.scene";
	co.text = text;
	co.quiet = true;
	co.features = true;
	co.load_image = app_load_image; /* the uses read tests/scenes/images */
	co.limits.max_errors = 1000;
	x->diag = NULL;
	x->len = 0;
	d = open_memstream(&x->diag, &x->len);
	assert_non_null(d);
	co.diag = d;
	x->ok = strahl_compile(&co, &x->r);
	fclose(d);
}

static void release(struct run *x)
{
	compile_features_release(&x->r);
	compile_result_release(&x->r);
	free(x->diag);
}

/* The feature name of the kind (NULL: any kind) that x recorded. */
static const struct compile_feature *find_kind(const struct run *x, const char *name, const char *kind)
{
	size_t i;
	for (i = 0; i < x->r.nfeatures; i++)
		if (strcmp(x->r.features[i].name, name) == 0 &&
		    (!kind || strcmp(x->r.features[i].kind, kind) == 0))
			return &x->r.features[i];
	return NULL;
}

static const struct compile_feature *find(const struct run *x, const char *name)
{
	return find_kind(x, name, NULL);
}

static void features__scene__lists_each_keyword_once_at_its_first_use(void **state)
{
	struct run x;
	const struct compile_feature *f;
	(void)state;
	compile_features(&x, "camera { location -3*z look_at 0 }\n"
			     "#for (I, 0, 2)\n"
			     "  sphere { <I,0,0>, 0.4 pigment { checker } }\n"
			     "#end\n"
			     "sphere { 0, 1 }\n");
	assert_true(x.ok);
	f = find(&x, "sphere");
	assert_non_null(f);
	assert_string_equal(f->kind, "shape");
	assert_true(f->modelled);
	assert_string_equal(f->file, "t.scene");
	assert_int_equal(f->line, 3);
	assert_int_equal(f->col, 3);
	assert_non_null(find(&x, "camera"));
	assert_non_null(find(&x, "checker"));
	/* in order of first use, each once */
	assert_int_equal(x.r.nfeatures, 4);
	assert_string_equal(x.r.features[0].name, "camera");
	assert_string_equal(x.r.features[1].name, "sphere");
	assert_string_equal(x.r.features[2].name, "pigment");
	assert_string_equal(x.r.features[3].name, "checker");
	/* not a feature: location, look_at, rgb ... */
	assert_null(find(&x, "location"));
	release(&x);
}

static void features__false_if_branch_and_uncalled_macro__are_not_listed(void **state)
{
	struct run x;
	(void)state;
	compile_features(&x, "#if (0) blob { } #else box { -1, 1 } #end\n"
			     "#macro Never() isosurface { } lathe { } #end\n"
			     "#ifdef (Nothing) fog { } #end\n"
			     "sphere { 0, 1 }\n");
	assert_true(x.ok);
	assert_null(find(&x, "blob"));
	assert_null(find(&x, "isosurface"));
	assert_null(find(&x, "lathe"));
	assert_null(find(&x, "fog"));
	assert_non_null(find(&x, "box"));
	assert_non_null(find(&x, "sphere"));
	release(&x);
}

static void features__called_macro__lists_its_body_at_the_definition(void **state)
{
	struct run x;
	const struct compile_feature *f;
	(void)state;
	compile_features(&x, "#macro M()\n  torus { 1, 0.2 }\n#end\nM()\nM()\n");
	assert_true(x.ok);
	f = find(&x, "torus");
	assert_non_null(f);
	assert_int_equal(f->line, 2);
	assert_int_equal(f->col, 3);
	release(&x);
}

static void features__off__records_nothing(void **state)
{
	struct compile_opts co;
	struct compile_result r;
	(void)state;
	compile_opts_default(&co);
	co.path = "t.scene";
	co.text = "sphere { 0, 1 pigment { checker } }";
	assert_true(strahl_compile(&co, &r));
	assert_int_equal(r.nfeatures, 0);
	assert_null(r.features);
	compile_result_release(&r);
}

static void feature_print__list__writes_the_documented_columns(void **state)
{
	struct run x;
	char *out = NULL;
	size_t len = 0;
	FILE *m;
	(void)state;
	compile_features(&x, "sphere { 0, 1 }\n  sphere { 0, 1 pigment { pavement } }\n");
	assert_false(x.ok); /* pavement is refused where it is placed */
	m = open_memstream(&out, &len);
	assert_non_null(m);
	feature_print(m, &x.r);
	fclose(m);
	assert_string_equal(out, "sphere\tshape\tmodelled\tt.scene:1:1\n"
				 "pigment\ttexture\tmodelled\tt.scene:2:17\n"
				 "pavement\tpattern\tnot modelled\tt.scene:2:27\n");
	free(out);
	release(&x);
	compile_features_release(&x.r); /* idempotent */
}

/* A use of every table entry.  ignored: strahl reads it without a word and
 * does not render it (so the compiler cannot tell; the table says "not
 * modelled").  No entry is ignored today: what strahl does not model it
 * refuses or reads with a "not modelled" warning, and the test keeps it so. */
struct use {
	const char *kw;
	const char *scene;
	bool ignored;
};

static void features__pattern_in_a_normal__is_a_normal_pattern(void **state)
{
	struct run x;
	const struct compile_feature *f;
	(void)state;
	compile_features(&x, "#declare N = normal { bumps 0.5 }\n"
			     "sphere { 0, 1 pigment { bumps } }\n"
			     "sphere { 0, 1 normal { gradient x } pigment { gradient y } }\n");
	f = find_kind(&x, "bumps", "normal pattern");
	assert_non_null(f);
	assert_int_equal(f->line, 1);
	f = find_kind(&x, "bumps", "pattern");
	assert_non_null(f);
	assert_int_equal(f->line, 2);
	/* the normal block closed: gradient after it is the pigment's */
	f = find_kind(&x, "gradient", "normal pattern");
	assert_non_null(f);
	assert_int_equal(f->col, 24);
	f = find_kind(&x, "gradient", "pattern");
	assert_non_null(f);
	assert_int_equal(f->col, 47);
	release(&x);
}

#define N(body) "sphere { 0, 1 normal { " body " } }"
static const struct use normal_uses[] = {
	{ "bumps", N("bumps 0.5"), false },
	{ "dents", N("dents 0.5"), false },
	{ "wrinkles", N("wrinkles 0.5"), false },
	{ "ripples", N("ripples 0.5"), false },
	{ "waves", N("waves 0.5"), false },
	{ "gradient", N("gradient x"), false },
	{ "agate", N("agate 0.5"), false },
	{ "bozo", N("bozo 0.5"), false },
	{ "granite", N("granite 0.5"), false },
	{ "leopard", N("leopard 0.5"), false },
	{ "marble", N("marble 0.5"), false },
	{ "onion", N("onion 0.5"), false },
	{ "spotted", N("spotted 0.5"), false },
	{ "wood", N("wood 0.5"), false },
	{ "checker", N("checker 0.5"), false },
	{ "hexagon", N("hexagon 0.5"), false },
	{ "brick", N("brick 0.5"), false },
	{ "crackle", N("crackle 0.5"), false },
	{ "cells", N("cells 0.5"), false },
	{ "quilted", N("quilted 0.5"), false },
	{ "facets", N("facets 0.5"), false },
	{ "radial", N("radial 0.5"), false },
	{ "boxed", N("boxed 0.5"), false },
	{ "planar", N("planar 0.5"), false },
	{ "spherical", N("spherical 0.5"), false },
	{ "cylindrical", N("cylindrical 0.5"), false },
	{ "spiral1", N("spiral1 3"), false },
	{ "spiral2", N("spiral2 3"), false },
	{ "bump_map", N("bump_map { png \"tests/scenes/images/hill8.png\" }"), false },
	{ "function", N("function { x }"), false },
};

#define S(body) "sphere { 0, 1 " body " }"
static const struct use uses[] = {
	{ "sphere", "sphere { 0, 1 }", false },
	{ "box", "box { -1, 1 }", false },
	{ "plane", "plane { y, 0 }", false },
	{ "cylinder", "cylinder { 0, y, 1 }", false },
	{ "cone", "cone { 0, 1, y, 0.5 }", false },
	{ "disc", "disc { 0, y, 1 }", false },
	{ "torus", "torus { 1, 0.2 }", false },
	{ "triangle", "triangle { 0, x, y }", false },
	{ "smooth_triangle", "smooth_triangle { 0, z, x, z, y, z }", false },
	{ "mesh", "mesh { triangle { 0, x, y } }", false },
	{ "mesh2", "mesh2 { vertex_vectors { 3, 0, x, y } face_indices { 1, <0,1,2> } }", false },
	{ "polygon", "polygon { 4, <0,0>, <1,0>, <1,1>, <0,0> }", false },
	{ "isosurface", "isosurface { function { x } }", false },
	{ "blob", "blob { threshold 0.5 sphere { 0, 1, 1 } }", false },
	{ "lathe", "lathe { linear_spline 3, <0, 0>, <1, 1>, <0, 2> }", false },
	{ "sor", "sor { 4, <0, 0>, <1, 0>, <1, 1>, <0, 2> }", false },
	{ "prism", "prism { 0, 1, 4, <0, 0>, <1, 0>, <0, 1>, <0, 0> }", false },
	{ "superellipsoid", "superellipsoid { <0.5, 0.5> }", false },
	{ "height_field", "height_field { png \"tests/scenes/images/hill8.png\" }", false },
	{ "julia_fractal", "julia_fractal { <0.3, 0.2, 0, 0> }", false },
	{ "parametric", "parametric { function { u } function { v } function { 0 } <0, 0>, <1, 1> }", false },
	{ "text", "text { ttf \"timrom.ttf\" \"Hi\" 0.1, 0 }", false },
	{ "sphere_sweep", "sphere_sweep { linear_spline 2, 0, 0.1, x, 0.1 }", false },
	{ "bicubic_patch", "bicubic_patch { type 1 u_steps 1 v_steps 1 0, x, 2*x, 3*x, z, x+z, 2*x+z, 3*x+z, "
	  "2*z, x+2*z, 2*x+2*z, 3*x+2*z, 3*z, x+3*z, 2*x+3*z, 3*x+3*z }", false },
	{ "quadric", "quadric { <1,1,1>, <0,0,0>, <0,0,0>, -1 }", false },
	{ "poly", "poly { 2, <1,0,0,0,1,0,0,1,0,-1> }", false },
	{ "cubic", "cubic { <1,0,0,0,0,0,0,0,0,0,1,0,0,0,0,0,1,0,0,-1> }", false },
	{ "quartic", "quartic { <1,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1,0,0,0,0,0,0,0,0,0,1,0,0,0,-1> }", false },
	{ "ovus", "ovus { 1, 0.5 }", false },
	{ "polynomial", "polynomial { 2, xyz(2,0,0): 1, xyz(0,0,0): -1 }", false },
	{ "union", "union { sphere { 0, 1 } sphere { x, 1 } }", false },
	{ "merge", "merge { sphere { 0, 1 } sphere { x, 1 } }", false },
	{ "intersection", "intersection { sphere { 0, 1 } sphere { x, 1 } }", false },
	{ "difference", "difference { sphere { 0, 1 } sphere { x, 1 } }", false },
	{ "composite", "composite { sphere { 0, 1 } }", false },
	{ "object", "#declare O = sphere { 0, 1 }\nobject { O }", false },
	{ "light_source", "light_source { y, 1 }", false },
	{ "spotlight", "light_source { y, 1 spotlight point_at 0 }", false },
	{ "parallel", "light_source { y, 1 parallel point_at 0 }", false },
	{ "shadowless", "light_source { y, 1 shadowless }", false },
	{ "area_light", "light_source { y, 1 area_light x, z, 2, 2 }", false },
	{ "looks_like", "light_source { y, 1 looks_like { sphere { 0, 0.1 } } }", false },
	{ "projected_through", "light_source { y, 1 projected_through { sphere { 0, 0.1 } } }", false },
	{ "camera", "camera { location -z look_at 0 }", false },
	{ "perspective", "camera { perspective location -z look_at 0 }", false },
	{ "orthographic", "camera { orthographic location -z look_at 0 }", false },
	{ "fisheye", "camera { fisheye location -z look_at 0 }", false },
	{ "ultra_wide_angle", "camera { ultra_wide_angle location -z look_at 0 }", false },
	{ "omnimax", "camera { omnimax location -z look_at 0 }", false },
	{ "panoramic", "camera { panoramic location -z look_at 0 }", false },
	{ "light_group", "light_group { light_source { <1, 1, 1> rgb 1 } sphere { 0, 1 } }", false },
	{ "mesh_camera", "camera { mesh_camera { 1 0 mesh { triangle { 0, x, y } } } }", false },
	{ "aperture", "camera { location -z look_at 0 aperture 0.5 }", false },
	{ "bokeh", "camera { location -z look_at 0 aperture 0.5 bokeh { pigment { rgb 1 } } }", false },
	{ "background", "background { color rgb 1 }", false },
	{ "fog", "fog { distance 5 color rgb 0.5 }", false },
	{ "sky_sphere", "sky_sphere { pigment { rgb 1 } }", false },
	{ "rainbow", "rainbow { angle 42 width 5 distance 1000 direction z "
		     "color_map { [0 rgb 1] [1 rgb 0] } }", false },
	{ "media", "media { }", false },
	{ "global_settings", "global_settings { assumed_gamma 1 }", false },
	{ "texture", S("texture { pigment { rgb 1 } }"), false },
	{ "pigment", S("pigment { rgb 1 }"), false },
	{ "finish", S("finish { ambient 0.1 }"), false },
	{ "normal", S("normal { bumps 0.5 }"), false },
	{ "material", S("material { texture { pigment { rgb 1 } } }"), false },
	{ "interior_texture", S("interior_texture { pigment { rgb 1 } }"), false },
	{ "texture_map", S("texture { gradient x texture_map { [0 pigment { rgb 0 }] [1 pigment { rgb 1 }] } }"), false },
	{ "material_map", S("texture { material_map { png \"tests/scenes/images/rgb4.png\" texture { pigment { rgb 1 } } } }"), false },
	{ "tiles", S("texture { tiles { texture { pigment { rgb 1 } } tile2 texture { pigment { rgb 0 } } } }"), false },
	{ "normal_map", S("normal { gradient x normal_map { [0 bumps 0.5] [1 dents 0.5] } }"), false },
	{ "slope_map", S("normal { gradient x slope_map { [0 <0,1>] [1 <1,0>] } }"), false },
	{ "pigment_map", S("pigment { gradient x pigment_map { [0 rgb 0] [1 rgb 1] } }"), false },
	{ "checker", S("pigment { checker }"), false },
	{ "gradient", S("pigment { gradient x }"), false },
	{ "agate", S("pigment { agate }"), false },
	{ "bozo", S("pigment { bozo }"), false },
	{ "granite", S("pigment { granite }"), false },
	{ "leopard", S("pigment { leopard }"), false },
	{ "marble", S("pigment { marble }"), false },
	{ "onion", S("pigment { onion }"), false },
	{ "spotted", S("pigment { spotted }"), false },
	{ "wood", S("pigment { wood }"), false },
	{ "radial", S("pigment { radial }"), false },
	{ "bumps", S("pigment { bumps }"), false },
	{ "dents", S("pigment { dents }"), false },
	{ "ripples", S("pigment { ripples }"), false },
	{ "waves", S("pigment { waves }"), false },
	{ "wrinkles", S("pigment { wrinkles }"), false },
	{ "crackle", S("pigment { crackle }"), false },
	{ "boxed", S("pigment { boxed }"), false },
	{ "planar", S("pigment { planar }"), false },
	{ "spherical", S("pigment { spherical }"), false },
	{ "cylindrical", S("pigment { cylindrical }"), false },
	{ "cells", S("pigment { cells }"), false },
	{ "quilted", S("pigment { quilted }"), false },
	{ "facets", S("pigment { facets }"), false },
	{ "brick", S("pigment { brick }"), false },
	{ "hexagon", S("pigment { hexagon }"), false },
	{ "spiral1", S("pigment { spiral1 3 }"), false },
	{ "spiral2", S("pigment { spiral2 3 }"), false },
	{ "mandel", S("pigment { mandel 20 }"), false },
	{ "julia", S("pigment { julia <0.3,0.5>, 20 }"), false },
	{ "pigment_pattern", S("pigment { pigment_pattern { checker } }"), false },
	{ "image_map", S("pigment { image_map { png \"tests/scenes/images/rgb4.png\" } }"), false },
	{ "image_pattern", S("pigment { image_pattern { png \"tests/scenes/images/hill8.png\" } }"), false },
	{ "tiling", S("pigment { tiling 1 }"), false },
	{ "pavement", S("pigment { pavement }"), false },
	{ "average", S("pigment { average pigment_map { [1 rgb 1] [2 rgb 0] } }"), false },
	{ "slope", S("pigment { slope y }"), false },
	{ "aoi", S("pigment { aoi }"), false },
	{ "magnet", S("pigment { magnet 1 mandel 20 }"), false },
	{ "square", S("pigment { square }"), false },
	{ "triangular", S("pigment { triangular }"), false },
	{ "density_file", S("pigment { density_file df3 \"tests/scenes/media_df3_8.df3\" }"), false },
	{ "function", S("pigment { function { x } }"), false },
	{ "color_map", S("pigment { gradient x color_map { [0 rgb 0] [1 rgb 1] } }"), false },
	{ "colour_map", S("pigment { gradient x colour_map { [0 rgb 0] [1 rgb 1] } }"), false },
	{ "turbulence", S("pigment { gradient x turbulence 0.5 }"), false },
	{ "ramp_wave", S("pigment { gradient x ramp_wave }"), false },
	{ "sine_wave", S("pigment { gradient x sine_wave }"), false },
	{ "triangle_wave", S("pigment { gradient x triangle_wave }"), false },
	{ "scallop_wave", S("pigment { gradient x scallop_wave }"), false },
	{ "cubic_wave", S("pigment { gradient x cubic_wave }"), false },
	{ "poly_wave", S("pigment { gradient x poly_wave 2 }"), false },
	{ "warp", S("pigment { gradient x warp { turbulence 0.5 } }"), false },
	{ "ambient", S("finish { ambient 0.1 }"), false },
	{ "emission", S("finish { emission 0.1 }"), false },
	{ "diffuse", S("finish { diffuse 0.5 }"), false },
	{ "brilliance", S("finish { brilliance 2 }"), false },
	{ "phong", S("finish { phong 0.5 }"), false },
	{ "specular", S("finish { specular 0.5 }"), false },
	{ "metallic", S("finish { specular 0.5 metallic }"), false },
	{ "reflection", S("finish { reflection 0.5 }"), false },
	{ "fresnel", S("finish { reflection { 0, 1 fresnel on } } interior { ior 1.5 }"), false },
	{ "conserve_energy", S("finish { conserve_energy }"), false },
	{ "irid", S("finish { irid { 0.3 thickness 0.5 } }"), false },
	{ "crand", S("finish { crand 0.1 }"), false },
	{ "subsurface", S("finish { subsurface { translucency 0.5 } }"), false },
	{ "interior", S("interior { ior 1.5 }"), false },
	{ "ior", S("interior { ior 1.5 }"), false },
	{ "fade_distance", S("interior { fade_distance 1 }"), false },
	{ "fade_power", S("interior { fade_power 2 }"), false },
	{ "fade_color", S("interior { fade_color rgb 0.5 }"), false },
	{ "fade_colour", S("interior { fade_colour rgb 0.5 }"), false },
	{ "dispersion", S("interior { ior 1.5 dispersion 1.1 }"), false },
	{ "caustics", S("interior { caustics 1 }"), false },
	{ "density", S("hollow interior { media { density { spherical } } }"), false },
	{ "assumed_gamma", "global_settings { assumed_gamma 1 }", false },
	{ "max_trace_level", "global_settings { max_trace_level 5 }", false },
	{ "adc_bailout", "global_settings { adc_bailout 0.01 }", false },
	{ "ambient_light", "global_settings { ambient_light rgb 1 }", false },
	{ "irid_wavelength", "global_settings { irid_wavelength <0.25,0.18,0.14> }", false },
	{ "photons", "global_settings { photons { spacing 0.1 } }", false },
	{ "radiosity", "global_settings { radiosity { } }", false },
	{ "mm_per_unit", "global_settings { mm_per_unit 10 }", false },
	{ "no_shadow", S("no_shadow"), false },
	{ "no_image", S("no_image"), false },
	{ "no_reflection", S("no_reflection"), false },
	{ "double_illuminate", S("double_illuminate"), false },
	{ "hollow", S("hollow"), false },
	{ "inverse", S("inverse"), false },
	{ "open", "cylinder { 0, y, 1 open }", false },
	{ "bounded_by", S("bounded_by { box { -2, 2 } }"), false },
	{ "clipped_by", S("clipped_by { plane { y, 0 } }"), false },
	{ "uv_mapping", S("uv_mapping"), false },
	{ "cutaway_textures", "difference { sphere { 0, 1 } sphere { x, 1 } cutaway_textures }", false },
};

static bool says_unmodelled(const char *diag)
{
	return strstr(diag, "not supported by strahl") || strstr(diag, "not modelled by strahl");
}

typedef bool (*info_fn)(int kw, const char **kind, bool *modelled);

/* Compiles every use; returns how many disagree with the table. */
static int disagreements(const struct use *uses_, size_t n, info_fn info)
{
	size_t i;
	int wrong = 0;
	for (i = 0; i < n; i++) {
		const struct use *u = &uses_[i];
		int kw = kw_lookup(u->kw, strlen(u->kw));
		const char *kind;
		bool modelled, compiler_models;
		const struct compile_feature *f;
		struct run x;
		assert_true(kw >= 0);
		if (!info(kw, &kind, &modelled)) {
			print_error("'%s' is not in the feature table\n", u->kw);
			wrong++;
			continue;
		}
		compile_features(&x, u->scene);
		f = find_kind(&x, u->kw, kind);
		if (!f || f->modelled != modelled || strcmp(f->kind, kind) != 0) {
			print_error("'%s' not recorded as the table has it\n", u->kw);
			wrong++;
		}
		if (u->ignored) {
			/* read without a word, not rendered */
			if (!x.ok || x.len != 0 || modelled) {
				print_error("'%s' (ignored): ok %d, table modelled %d, diagnostics: %s\n", u->kw,
					    x.ok, modelled, x.diag);
				wrong++;
			}
		} else {
			compiler_models = !says_unmodelled(x.diag);
			if (compiler_models && !x.ok) {
				print_error("the use of '%s' does not compile: %s\n", u->kw, x.diag);
				wrong++;
			} else if (compiler_models != modelled) {
				print_error("'%s': the table says %s, the compiler %s (update src/front/features.c)\n%s",
					    u->kw, modelled ? "modelled" : "not modelled",
					    compiler_models ? "models it" : "does not", x.diag);
				wrong++;
			}
		}
		release(&x);
	}
	return wrong;
}

static void feature_table__every_entry__agrees_with_the_compiler(void **state)
{
	(void)state;
	assert_int_equal(disagreements(uses, sizeof uses / sizeof uses[0], feature_info), 0);
}

static void normal_table__every_entry__agrees_with_the_compiler(void **state)
{
	(void)state;
	assert_int_equal(disagreements(normal_uses, sizeof normal_uses / sizeof normal_uses[0],
				       feature_info_in_normal), 0);
}

static int missing_uses(const struct use *uses_, size_t n, info_fn info)
{
	int kw, missing = 0;
	for (kw = 0; kw < KW_COUNT; kw++) {
		size_t i;
		bool found = false;
		if (!info(kw, NULL, NULL))
			continue;
		for (i = 0; i < n && !found; i++)
			found = strcmp(uses_[i].kw, kw_name(kw)) == 0;
		if (!found) {
			print_error("feature '%s' has no use in tests/unit/test_features.c\n", kw_name(kw));
			missing++;
		}
	}
	return missing;
}

static void feature_tables__every_entry__has_a_use_here(void **state)
{
	(void)state;
	assert_int_equal(missing_uses(uses, sizeof uses / sizeof uses[0], feature_info), 0);
	assert_int_equal(missing_uses(normal_uses, sizeof normal_uses / sizeof normal_uses[0],
				      feature_info_in_normal), 0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(features__scene__lists_each_keyword_once_at_its_first_use),
		cmocka_unit_test(features__false_if_branch_and_uncalled_macro__are_not_listed),
		cmocka_unit_test(features__called_macro__lists_its_body_at_the_definition),
		cmocka_unit_test(features__off__records_nothing),
		cmocka_unit_test(feature_print__list__writes_the_documented_columns),
		cmocka_unit_test(features__pattern_in_a_normal__is_a_normal_pattern),
		cmocka_unit_test(feature_table__every_entry__agrees_with_the_compiler),
		cmocka_unit_test(normal_table__every_entry__agrees_with_the_compiler),
		cmocka_unit_test(feature_tables__every_entry__has_a_use_here),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
