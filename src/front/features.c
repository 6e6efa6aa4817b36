/* features.c - the POV-Ray features a scene uses (strahl check --features).
 *
 * A feature is an item keyword: a shape, a pattern, a finish, interior or
 * light item, an atmospheric statement, a global setting, an object
 * modifier.  The token stream calls feature_seen() for every token it
 * reads from a file or a macro body, so keywords inside false #if branches
 * and macros never invoked are never seen.  "not modelled" means strahl
 * refuses the feature (an error when it is used) or reads and ignores it
 * (the picture lacks it).  The tables duplicate what the parser does
 * (is_unsup_shape, is_unsup_pattern, is_unsup_rvalue, the items it skips);
 * tests/unit/test_features.c compiles a use of every entry and fails when
 * a table and the compiler disagree, so whoever models a new feature
 * flips its entry here.  A pattern inside a normal { } block is looked up
 * in normal_table instead (bumps is a modelled normal but not a modelled
 * pigment). */
#include "front/features.h"

#include <stdlib.h>
#include <string.h>

#include "front/front.h"
#include "front/keywords.h"
#include "util/arena.h"

struct feature_def {
	int kw;
	const char *kind;
	bool modelled;
};

/* Keywords with several meanings are listed under the one a scene most
 * often means: 'object' the statement (not the pattern), 'cylinder' the
 * shape (not the light or camera), 'cubic' the shape (not the pattern). */
static const struct feature_def table[] = {
	/* shapes */
	{ KW_sphere, "shape", true },
	{ KW_box, "shape", true },
	{ KW_plane, "shape", true },
	{ KW_cylinder, "shape", true },
	{ KW_cone, "shape", true },
	{ KW_disc, "shape", true },
	{ KW_torus, "shape", true },
	{ KW_triangle, "shape", true },
	{ KW_smooth_triangle, "shape", true },
	{ KW_mesh, "shape", true },
	{ KW_mesh2, "shape", true },
	{ KW_polygon, "shape", true },
	{ KW_isosurface, "shape", false },
	{ KW_blob, "shape", true },
	{ KW_lathe, "shape", false },
	{ KW_sor, "shape", false },
	{ KW_prism, "shape", false },
	{ KW_superellipsoid, "shape", true },
	{ KW_height_field, "shape", false },
	{ KW_julia_fractal, "shape", false },
	{ KW_parametric, "shape", false },
	{ KW_text, "shape", true },
	{ KW_sphere_sweep, "shape", false },
	{ KW_bicubic_patch, "shape", false },
	{ KW_quadric, "shape", true },
	{ KW_poly, "shape", true },
	{ KW_cubic, "shape", true },
	{ KW_quartic, "shape", true },
	{ KW_ovus, "shape", false },
	{ KW_polynomial, "shape", false },
	/* CSG and objects */
	{ KW_union, "csg", true },
	{ KW_merge, "csg", true },
	{ KW_intersection, "csg", true },
	{ KW_difference, "csg", true },
	{ KW_composite, "csg", true },
	{ KW_object, "object", true },
	/* lights */
	{ KW_light_source, "light", true },
	{ KW_spotlight, "light", true },
	{ KW_parallel, "light", true },
	{ KW_shadowless, "light", true },
	{ KW_area_light, "light", true },
	{ KW_looks_like, "light", true },
	{ KW_projected_through, "light", false },
	/* camera */
	{ KW_camera, "camera", true },
	{ KW_perspective, "camera", true },
	{ KW_orthographic, "camera", true },
	{ KW_fisheye, "camera", true },
	{ KW_ultra_wide_angle, "camera", true },
	{ KW_omnimax, "camera", true },
	{ KW_panoramic, "camera", true },
	{ KW_mesh_camera, "camera", false },
	{ KW_aperture, "camera", false },
	/* atmosphere and other scene statements */
	{ KW_background, "atmosphere", true },
	{ KW_fog, "atmosphere", true },
	{ KW_sky_sphere, "atmosphere", true },
	{ KW_rainbow, "atmosphere", false },
	{ KW_media, "atmosphere", false },
	{ KW_global_settings, "global setting", true },
	/* textures */
	{ KW_texture, "texture", true },
	{ KW_pigment, "texture", true },
	{ KW_finish, "texture", true },
	{ KW_normal, "texture", true },
	{ KW_material, "texture", true },
	{ KW_interior_texture, "texture", true },
	{ KW_texture_map, "texture", false },
	{ KW_material_map, "texture", false },
	{ KW_normal_map, "texture", true },
	{ KW_slope_map, "texture", true },
	/* patterns */
	{ KW_checker, "pattern", true },
	{ KW_gradient, "pattern", true },
	{ KW_agate, "pattern", true },
	{ KW_bozo, "pattern", true },
	{ KW_granite, "pattern", true },
	{ KW_leopard, "pattern", true },
	{ KW_marble, "pattern", true },
	{ KW_onion, "pattern", true },
	{ KW_spotted, "pattern", true },
	{ KW_wood, "pattern", true },
	{ KW_radial, "pattern", true },
	{ KW_bumps, "pattern", false },
	{ KW_dents, "pattern", false },
	{ KW_ripples, "pattern", false },
	{ KW_waves, "pattern", false },
	{ KW_wrinkles, "pattern", true },
	{ KW_crackle, "pattern", true },
	{ KW_boxed, "pattern", true },
	{ KW_planar, "pattern", true },
	{ KW_spherical, "pattern", true },
	{ KW_cylindrical, "pattern", true },
	{ KW_cells, "pattern", false },
	{ KW_quilted, "pattern", false },
	{ KW_facets, "pattern", false },
	{ KW_brick, "pattern", false },
	{ KW_hexagon, "pattern", true },
	{ KW_spiral1, "pattern", true },
	{ KW_spiral2, "pattern", true },
	{ KW_mandel, "pattern", false },
	{ KW_julia, "pattern", false },
	{ KW_pigment_pattern, "pattern", false },
	{ KW_image_map, "pattern", false },
	{ KW_image_pattern, "pattern", false },
	{ KW_tiling, "pattern", false },
	{ KW_pavement, "pattern", false },
	{ KW_average, "pattern", false },
	{ KW_slope, "pattern", false },
	{ KW_aoi, "pattern", false },
	{ KW_magnet, "pattern", false },
	{ KW_square, "pattern", false },
	{ KW_triangular, "pattern", false },
	{ KW_density_file, "pattern", false },
	{ KW_function, "pattern", false },
	{ KW_color_map, "pattern modifier", true },
	{ KW_colour_map, "pattern modifier", true },
	{ KW_turbulence, "pattern modifier", true },
	{ KW_ramp_wave, "pattern modifier", true },
	{ KW_sine_wave, "pattern modifier", true },
	{ KW_triangle_wave, "pattern modifier", true },
	{ KW_scallop_wave, "pattern modifier", true },
	{ KW_cubic_wave, "pattern modifier", true },
	{ KW_poly_wave, "pattern modifier", true },
	{ KW_pigment_map, "pattern modifier", true },
	{ KW_warp, "pattern modifier", false },
	/* finish */
	{ KW_ambient, "finish", true },
	{ KW_emission, "finish", true },
	{ KW_diffuse, "finish", true },
	{ KW_brilliance, "finish", true },
	{ KW_phong, "finish", true },
	{ KW_specular, "finish", true },
	{ KW_metallic, "finish", true },
	{ KW_reflection, "finish", true },
	{ KW_fresnel, "finish", true },
	{ KW_conserve_energy, "finish", true },
	{ KW_irid, "finish", true },
	{ KW_crand, "finish", true },
	{ KW_subsurface, "finish", false },
	/* interior */
	{ KW_interior, "interior", true },
	{ KW_ior, "interior", true },
	{ KW_fade_distance, "interior", true },
	{ KW_fade_power, "interior", true },
	{ KW_fade_color, "interior", true },
	{ KW_fade_colour, "interior", true },
	{ KW_dispersion, "interior", false },
	{ KW_caustics, "interior", false },
	{ KW_density, "interior", false },
	/* global settings */
	{ KW_assumed_gamma, "global setting", true },
	{ KW_max_trace_level, "global setting", true },
	{ KW_adc_bailout, "global setting", true },
	{ KW_ambient_light, "global setting", true },
	{ KW_irid_wavelength, "global setting", true },
	{ KW_photons, "global setting", false },
	{ KW_radiosity, "global setting", false },
	{ KW_mm_per_unit, "global setting", false },
	/* object modifiers */
	{ KW_no_shadow, "object modifier", true },
	{ KW_no_image, "object modifier", true },
	{ KW_no_reflection, "object modifier", true },
	{ KW_double_illuminate, "object modifier", true },
	{ KW_hollow, "object modifier", true },
	{ KW_inverse, "object modifier", true },
	{ KW_open, "object modifier", true },
	{ KW_bounded_by, "object modifier", true },
	{ KW_clipped_by, "object modifier", true },
	{ KW_uv_mapping, "object modifier", false },
	{ KW_cutaway_textures, "object modifier", false },
};

/* Inside a normal { } block a pattern keyword is a normal pattern, which
 * strahl may model where it does not model the pigment pattern (bumps) or
 * the other way round (checker). */
static const struct feature_def normal_table[] = {
	{ KW_bumps, "normal pattern", true },
	{ KW_dents, "normal pattern", true },
	{ KW_wrinkles, "normal pattern", true },
	{ KW_ripples, "normal pattern", true },
	{ KW_waves, "normal pattern", true },
	{ KW_gradient, "normal pattern", true },
	{ KW_agate, "normal pattern", true },
	{ KW_bozo, "normal pattern", true },
	{ KW_granite, "normal pattern", true },
	{ KW_leopard, "normal pattern", true },
	{ KW_marble, "normal pattern", true },
	{ KW_onion, "normal pattern", true },
	{ KW_spotted, "normal pattern", true },
	{ KW_wood, "normal pattern", true },
	{ KW_checker, "normal pattern", true },
	{ KW_hexagon, "normal pattern", true },
	{ KW_brick, "normal pattern", false },
	{ KW_crackle, "normal pattern", true },
	{ KW_cells, "normal pattern", false },
	{ KW_quilted, "normal pattern", true },
	{ KW_facets, "normal pattern", false },
	{ KW_radial, "normal pattern", true },
	{ KW_boxed, "normal pattern", true },
	{ KW_planar, "normal pattern", true },
	{ KW_spherical, "normal pattern", true },
	{ KW_cylindrical, "normal pattern", true },
	{ KW_spiral1, "normal pattern", true },
	{ KW_spiral2, "normal pattern", true },
	{ KW_bump_map, "normal pattern", false },
	{ KW_function, "normal pattern", false },
};

#define NTABLE (sizeof table / sizeof table[0])
#define NNORMAL (sizeof normal_table / sizeof normal_table[0])
#define MAXDEPTH 256

/* Per compilation, in the compiler's arena: for each keyword, its entry
 * in table and normal_table (-1: none) and its place in the result (-1:
 * not seen yet); and the open braces, to tell a normal block. */
struct feature_state {
	short entry[KW_COUNT], nentry[KW_COUNT];
	int slot[KW_COUNT], nslot[KW_COUNT];
	size_t cap;
	int pending;             /* the keyword just read, for the next '{' */
	long depth;              /* open braces */
	long normal_depth;       /* of them, normal blocks */
	bool is_normal[MAXDEPTH]; /* for the innermost MAXDEPTH braces */
};

static bool lookup(const struct feature_def *t, size_t n, int kw, const char **kind, bool *modelled)
{
	size_t i;
	for (i = 0; i < n; i++) {
		if (t[i].kw == kw) {
			if (kind)
				*kind = t[i].kind;
			if (modelled)
				*modelled = t[i].modelled;
			return true;
		}
	}
	return false;
}

bool feature_info(int kw, const char **kind, bool *modelled)
{
	return lookup(table, NTABLE, kw, kind, modelled);
}

bool feature_info_in_normal(int kw, const char **kind, bool *modelled)
{
	return lookup(normal_table, NNORMAL, kw, kind, modelled);
}

static struct feature_state *state(struct front *F)
{
	struct feature_state *s = F->features;
	size_t i;
	if (s)
		return s;
	s = arena_alloc(F->arena, sizeof *s);
	memset(s, 0, sizeof *s);
	for (i = 0; i < KW_COUNT; i++) {
		s->entry[i] = s->nentry[i] = -1;
		s->slot[i] = s->nslot[i] = -1;
	}
	for (i = 0; i < NTABLE; i++)
		s->entry[table[i].kw] = (short)i;
	for (i = 0; i < NNORMAL; i++)
		s->nentry[normal_table[i].kw] = (short)i;
	s->pending = -1;
	F->features = s;
	return s;
}

/* Follow the braces: a '{' right after 'normal' opens a normal block. */
static void track_braces(struct feature_state *s, const struct token *t)
{
	if (t->ch == '{') {
		bool nb = s->pending == KW_normal;
		if (s->depth < MAXDEPTH)
			s->is_normal[s->depth] = nb;
		s->depth++;
		s->normal_depth += nb;
	} else if (t->ch == '}' && s->depth > 0) {
		s->depth--;
		if (s->depth < MAXDEPTH && s->is_normal[s->depth])
			s->normal_depth--;
	}
}

static void record(struct front *F, struct feature_state *s, const struct feature_def *d, int *slot,
		   const struct token *t)
{
	struct compile_result *r = F->res;
	struct compile_feature *cf;
	const struct diag_file *df;
	if (r->nfeatures == s->cap) {
		s->cap = s->cap ? s->cap * 2 : 32;
		r->features = xrealloc(r->features, s->cap * sizeof *r->features);
	}
	*slot = (int)r->nfeatures;
	cf = &r->features[r->nfeatures++];
	cf->name = kw_name(d->kw);
	cf->kind = d->kind;
	cf->modelled = d->modelled;
	df = t->file < F->src.nfiles ? &F->src.dfiles[t->file] : NULL;
	cf->file = xstrdup(df && df->name ? df->name : "?");
	cf->line = t->line;
	cf->col = t->col;
}

void feature_seen(struct front *F, const struct token *t)
{
	struct feature_state *s;
	int kw;
	if (!F->opts->features)
		return;
	s = state(F);
	if (t->kind == TK_PUNCT) {
		track_braces(s, t);
		s->pending = -1;
		return;
	}
	kw = t->kind == TK_WORD ? t->u.name->kw : -1;
	s->pending = kw;
	if (kw < 0)
		return;
	if (s->normal_depth > 0 && s->nentry[kw] >= 0) {
		if (s->nslot[kw] < 0)
			record(F, s, &normal_table[s->nentry[kw]], &s->nslot[kw], t);
	} else if (s->entry[kw] >= 0 && s->slot[kw] < 0) {
		record(F, s, &table[s->entry[kw]], &s->slot[kw], t);
	}
}

void feature_print(FILE *out, const struct compile_result *r)
{
	size_t i;
	for (i = 0; i < r->nfeatures; i++) {
		const struct compile_feature *f = &r->features[i];
		fprintf(out, "%s\t%s\t%s\t%s:%u:%u\n", f->name, f->kind, f->modelled ? "modelled" : "not modelled",
			f->file, f->line, f->col);
	}
}

void compile_features_release(struct compile_result *r)
{
	size_t i;
	if (!r)
		return;
	for (i = 0; i < r->nfeatures; i++)
		free(r->features[i].file);
	free(r->features);
	r->features = NULL;
	r->nfeatures = 0;
}
