/* stmt.c - the statement grammar (grammar/scene.y): its lexer, the item
 * stack, the statement loop. */
#include <string.h>

#include "front/parse_int.h"

/* ---- the statement grammar (grammar/scene.y) and its actions -------------- */

/* the token kinds scn_lex gives keywords (0: a plain KWORD) */
static int scn_keyword(int kw)
{
	switch (kw) {
	case KW_sphere: return SC_SPHERE;
	case KW_box: return SC_BOX;
	case KW_plane: return SC_PLANE;
	case KW_cylinder: return SC_CYLINDER;
	case KW_cone: return SC_CONE;
	case KW_disc: return SC_DISC;
	case KW_torus: return SC_TORUS;
	case KW_triangle: return SC_TRIANGLE;
	case KW_smooth_triangle: return SC_SMOOTH_TRIANGLE;
	case KW_superellipsoid: return SC_SUPERELLIPSOID;
	case KW_ovus: return SC_OVUS;
	case KW_mesh: case KW_mesh2: case KW_polygon: case KW_quadric: case KW_cubic: case KW_quartic:
	case KW_poly: case KW_blob: case KW_text: case KW_prism: case KW_lathe: case KW_sor:
	case KW_bicubic_patch: case KW_isosurface: case KW_height_field: case KW_sphere_sweep:
	case KW_polynomial: case KW_julia_fractal: case KW_parametric:
		return SC_HSHAPE;
	case KW_union: case KW_composite: case KW_merge: case KW_intersection: case KW_difference:
		return SC_CSG;
	case KW_object: return SC_OBJECT;
	case KW_light_source: return SC_LIGHT_SOURCE;
	case KW_translate: return SC_TRANSLATE;
	case KW_rotate: return SC_ROTATE;
	case KW_scale: return SC_SCALE;
	case KW_matrix: return SC_MATRIX;
	case KW_transform: return SC_TRANSFORM;
	case KW_inverse: return SC_INVERSE;
	case KW_texture: case KW_pigment: case KW_finish: case KW_normal: case KW_interior:
	case KW_interior_texture: case KW_material:
		return SC_BODY;
	case KW_no_shadow: case KW_uv_mapping: case KW_cutaway_textures:
		return SC_FLAG;
	case KW_hollow: case KW_no_image: case KW_no_reflection: case KW_double_illuminate:
	case KW_no_radiosity: case KW_sturm: case KW_hierarchy:
		return SC_FLAG_BOOL;
	case KW_split_union: return SC_SPLIT_UNION;
	case KW_bounded_by: return SC_BOUNDED_BY;
	case KW_clipped_by: return SC_CLIPPED_BY;
	case KW_open: return SC_OPEN;
	case KW_photons: case KW_radiosity: return SC_PHOTONS_RAD;
	case KW_camera: return SC_CAMERA;
	case KW_background: return SC_BACKGROUND;
	case KW_global_settings: return SC_GLOBAL_SETTINGS;
	case KW_default: return SC_DEFAULT;
	case KW_declare: case KW_local: case KW_include: case KW_version: return SC_NEEDS_HASH;
	case KW_max_trace_level: return SC_MAX_TRACE_LEVEL;
	case KW_sky_sphere: return SC_SKY_SPHERE;
	case KW_fog: return SC_FOG;
	case KW_rainbow: return SC_RAINBOW;
	case KW_media: return SC_UNSUP_ITEM;
	case KW_perspective: case KW_orthographic: case KW_fisheye: case KW_ultra_wide_angle: case KW_omnimax:
	case KW_panoramic: case KW_spherical: case KW_mesh_camera:
		return SC_CAM_TYPE;
	case KW_location: case KW_look_at: case KW_right: case KW_up: case KW_direction: case KW_sky:
	case KW_focal_point:
		return SC_CAM_VEC;
	case KW_confidence: case KW_variance: return SC_CAM_FLT;
	case KW_angle: return SC_ANGLE;
	case KW_blur_samples: return SC_BLUR_SAMPLES;
	case KW_aperture: return SC_APERTURE;
	case KW_spotlight: return SC_SPOTLIGHT;
	case KW_parallel: case KW_shadowless: case KW_jitter: case KW_circular: case KW_orient: return SC_LT_FLAG;
	case KW_point_at: return SC_POINT_AT;
	case KW_radius: case KW_falloff: case KW_tightness: return SC_LT_SPOT;
	case KW_fade_distance: case KW_fade_power: case KW_adaptive: case KW_brilliance: case KW_phong_size:
	case KW_crand: case KW_roughness: case KW_reflection_exponent: case KW_ior: case KW_refraction:
	case KW_caustics: case KW_dispersion: case KW_dispersion_samples:
		return SC_FLT_KW;
	case KW_ambient: case KW_emission: case KW_fade_color: case KW_fade_colour: return SC_COLOUR_KW;
	case KW_diffuse: return SC_DIFFUSE;
	case KW_albedo: return SC_ALBEDO;
	case KW_phong: case KW_specular: return SC_ALBEDO_FLT;
	case KW_metallic: return SC_METALLIC;
	case KW_conserve_energy: return SC_CONSERVE_ENERGY;
	case KW_reflection: return SC_REFLECTION;
	case KW_irid: return SC_IRID;
	case KW_thickness: return SC_THICKNESS;
	case KW_turbulence: return SC_TURBULENCE;
	case KW_fresnel: return SC_FRESNEL;
	case KW_exponent: return SC_EXPONENT;
	case KW_no_bump_scale: return SC_NO_BUMP_SCALE;
	case KW_distance: return SC_DISTANCE;
	case KW_fog_type: case KW_fog_alt: case KW_fog_offset: case KW_turb_depth: case KW_octaves: case KW_omega:
	case KW_lambda:
		return SC_FLT_KW;
	case KW_checker: case KW_gradient: case KW_material_map: case KW_tiles: return SC_PATTERN_KW;
	case KW_light_group: return SC_LIGHT_GROUP;
	case KW_global_lights: return SC_GLOBAL_LIGHTS;
	case KW_area_light: return SC_AREA_LIGHT;
	case KW_area_illumination: case KW_media_interaction: case KW_media_attenuation: return SC_LT_BOOL;
	case KW_looks_like: return SC_LOOKS_LIKE;
	case KW_projected_through: return SC_PROJECTED_THROUGH;
	case KW_assumed_gamma: return SC_ASSUMED_GAMMA;
	case KW_adc_bailout: case KW_noise_generator: case KW_number_of_waves: case KW_max_intersections:
		return SC_FLT_KW;
	case KW_ambient_light: case KW_irid_wavelength: return SC_COLOUR_KW;
	case KW_charset: return SC_CHARSET;
	case KW_hf_gray_16: return SC_HF_GRAY_16;
	case KW_subsurface: case KW_mm_per_unit: return SC_UNSUP_KW;
	default:
		break;
	}
	if (is_unsup_shape(kw))
		return SC_UNSUP_SHAPE;
	if (is_unsup_pattern(kw) || is_pattern_kw(kw))
		return SC_PATTERN_KW;
	if (is_colour_kw(kw))
		return SC_CKW;
	return 0;
}

/* a word's class (out of line: the punctuation path stays lean) */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static int scn_class_word(struct tv t)
{
	int k;
	if (t.t->u.name->kw < 0) {
		if (!t.val)
			return SC_UNDECL;
		switch (t.val->k) {
		case V_NUM: case V_SPLINE: case V_FN: return SC_VAL; /* a spline: S(t); a function: F(...) */
		case V_STR: return SC_STR;
		case V_OBJ: return SC_ID_OBJ;
		case V_XF: return SC_ID_XF;
		case V_UNSUP: return SC_ID_UNSUP;
		case V_CAM: return SC_ID_CAM;
		case V_FIN: return SC_ID_FIN;
		case V_TEX: return SC_ID_TEX;
		case V_PIG: return SC_ID_PIG;
		case V_NRM: return SC_ID_NRM;
		case V_MAT: return SC_ID_MAT;
		case V_SKY: return SC_ID_SKY;
		case V_FOG: return SC_ID_FOG;
		case V_INT: return SC_ID_INT;
		default: return SC_ID_OTHER;
		}
	}
	if ((k = scn_keyword(tkw(t))) != 0)
		return k;
	if (is_num_start(t))
		return SC_VAL;
	if (is_string_start(t))
		return SC_STR;
	return SC_KWORD;
}

static int scn_class(struct tv t)
{
	switch (t.t->kind) {
	case TK_EOF: return SC_EOI;
	case TK_NUM: return SC_VAL;
	case TK_STR: return SC_STR;
	case TK_PUNCT:
		switch (t.t->ch) {
		case '{': case '}': case ',':
			return t.t->ch;
		case '<': case '(': case '+': case '-': case '!':
			return SC_VAL;
		default:
			return SC_OTHER;
		}
	case TK_WORD:
		return scn_class_word(t);
	default:
		return SC_OTHER;
	}
}

int scn_lex(SCN_STYPE *lval, SCN_LTYPE *lloc, struct front *F)
{
	struct tv t;
	if (F->it.start) {
		int s = F->it.start;
		F->it.start = 0;
		memset(lval, 0, sizeof *lval);
		memset(lloc, 0, sizeof *lloc);
		return s;
	}
	t = next(F);
	F->it.prev = F->it.last;
	F->it.last = t;
	lval->t = t;
	*lloc = tloc(t.t);
	return scn_class(t);
}

/* Whether t begins what START_OBJ reads (the grammar's "member"). */
static bool is_object_start(struct tv t)
{
	switch (scn_class(t)) {
	case SC_ID_OBJ: case SC_ID_UNSUP: case SC_UNSUP_SHAPE: case SC_OBJECT: case SC_LIGHT_SOURCE:
	case SC_SPHERE: case SC_BOX: case SC_PLANE: case SC_CYLINDER: case SC_CONE: case SC_DISC:
	case SC_TORUS: case SC_TRIANGLE: case SC_SMOOTH_TRIANGLE: case SC_SUPERELLIPSOID: case SC_OVUS: case SC_HSHAPE:
	case SC_CSG: case SC_FOG: case SC_RAINBOW: case SC_SKY_SPHERE: case SC_UNSUP_ITEM:
	case SC_LIGHT_GROUP:
		return true;
	default:
		return false;
	}
}

/* One run of the statement grammar from start token start. */
void scene_parse(struct front *F, int start)
{
	int saved = F->it.start;
	F->it.start = start;
	if (scn_parse(F) != 0)
		fail_at(F, tloc(F->it.last.t), "the scene parser ran out of stack (nesting too deep)");
	F->it.start = saved;
}

/* An object starting at token first, or NULL (first is pushed back). */
struct objv *parse_object(struct front *F, struct tv first)
{
	if (!is_object_start(first))
		return NULL;
	unget(F, first);
	scene_parse(F, SC_START_OBJ);
	return F->it.obj;
}

/* ---- scene items ---- */

/* a statement begins at the parser's lookahead token: the braces of a
 * failed statement are counted from here (parse_scene) */
void item_stmt_begin(struct front *F)
{
	struct tv t = F->it.last;
	stream_mark(F); /* tokens before this statement may go */
	F->err.bal = tpunct(t, '{') ? 1 : tpunct(t, '}') ? -1 : 0;
	F->it.stmt = tloc(t.t);
}

/* ---- values ---- */

void give_back(struct front *F, struct tv t)
{
	if (t.t != F->it.last.t)
		fail_at(F, tloc(t.t), "internal error: the scene parser read past a value");
	unget(F, t);
}

vec3 item_vector(struct front *F, struct tv t)
{
	give_back(F, t);
	return parse_vector(F);
}

vec3 item_scale_vector(struct front *F, struct tv t, struct tv kw)
{
	give_back(F, t);
	return scale_vector(F, tloc(kw.t));
}

double item_float(struct front *F, struct tv t)
{
	give_back(F, t);
	return parse_float(F);
}

bool is_stmt_start(struct tv t)
{
	switch (tkw(t)) {
	case KW_sphere: case KW_box: case KW_plane: case KW_cylinder: case KW_cone: case KW_disc:
	case KW_torus: case KW_triangle: case KW_smooth_triangle: case KW_mesh: case KW_mesh2:
	case KW_polygon: case KW_union: case KW_merge: case KW_intersection: case KW_difference:
	case KW_object: case KW_light_source: case KW_camera: case KW_background:
	case KW_global_settings: case KW_fog: case KW_sky_sphere: case KW_rainbow: case KW_media:
	case KW_isosurface: case KW_blob: case KW_lathe: case KW_sor: case KW_prism: case KW_text:
	case KW_superellipsoid: case KW_height_field: case KW_julia_fractal: case KW_parametric:
	case KW_quadric: case KW_poly: case KW_cubic: case KW_quartic: case KW_sphere_sweep:
	case KW_bicubic_patch: case KW_ovus: case KW_polynomial: case KW_light_group:
		return true;
	default:
		return t.val && (t.val->k == V_OBJ || t.val->k == V_UNSUP);
	}
}

void parse_scene(struct front *F, struct objlist *out)
{
	jmp_buf jb;
	F->err.recover = &jb;
	if (setjmp(jb)) {
		if (F->err.stop)
			return;
		/* recover: drop what was read of the statement, through its braces */
		long eb = F->err.bal;
		int i;
		F->lim.depth = 0;
		F->lim.map_depth = 0;
		F->st.nodir = 0;
		F->ex.yy_active = 0;
		F->ex.yy_paren = 0;
		F->ex.yy_start = 0;
		ast_release(&F->ex.pool, 0);
		for (i = 0; i < F->st.npush; i++) {
			if (tpunct(F->st.push[i], '{'))
				eb--;
			else if (tpunct(F->st.push[i], '}'))
				eb++;
		}
		while (eb > 0) {
			struct tv t = next(F);
			if (t.t->kind == TK_EOF) {
				unget(F, t);
				break;
			}
			if (tpunct(t, '{'))
				eb++;
			else if (tpunct(t, '}'))
				eb--;
		}
		/* the loops around the error end at their #end: each pass would
		 * only repeat it */
		for (i = 0; i < F->dir.ncond; i++)
			if (F->dir.cond[i].k == C_WHILE || F->dir.cond[i].k == C_FOR)
				F->dir.cond[i].failed = true;
		F->err.bal = 0;
		F->it.ncur = 0;
		F->it.nxs = 0;
		F->it.start = 0;
		F->err.recovered = true;
	}
	for (;;) {
		struct tv t;
		stream_mark(F);
		t = next(F);
		if (t.t->kind == TK_EOF)
			break;
		F->err.bal = tpunct(t, '{') ? 1 : tpunct(t, '}') ? -1 : 0;
		if (F->err.recovered && !is_stmt_start(t))
			continue; /* the rest of a failed statement or directive */
		F->err.recovered = false;
		F->it.out = out;
		unget(F, t);
		scene_parse(F, SC_START_SCENE);
		break;
	}
	{
		struct reader *r = rd_top(F);
		while (F->dir.ncond > r->cond_base) {
			struct cond *c = &F->dir.cond[--F->dir.ncond];
			error_at(F, c->loc, "end of file reached but #end expected for this '%s'", cond_word(c->k));
		}
	}
}
