/* items.h - what the statement grammar (grammar/scene.y) calls in src/front
 * (object.c, xform.c, texture.c, camera.c, light.c, global.c, stmt.c).
 *
 * The grammar reads the structure of scene items and objects; these
 * functions build them (the scene graph of src/scene), check their values
 * with locations, and read the bodies still written as item functions.
 * Every function taking a struct tv takes a token the grammar has just
 * shifted; those that read from the stream are called only where the
 * parser holds no lookahead token (see scene.y).
 */
#ifndef STRAHL_FRONT_ITEMS_H
#define STRAHL_FRONT_ITEMS_H

#include <stdbool.h>

#include "front/front.h"
#include "math/vec.h"
#include "math/xform.h"

/* objects of a CSG, clipped_by or bounded_by, with the lights among them */
struct olist {
	struct scene_object **v;
	size_t n, cap;
	struct light **lights;
	size_t nlights;
	const struct unsup *unsup;
};

/* what the parser expected at a syntax error (item_syntax_error) */
enum {
	IW_VALUE = 1 << 0, IW_MODIFIER = 1 << 1, IW_ITEM = 1 << 2, IW_OBJECT = 1 << 3,
	IW_XF_ID = 1 << 7, IW_XF_BLOCK = 1 << 8, IW_LBRACE = 1 << 9, IW_RBRACE = 1 << 10,
	IW_XF = 1 << 12, IW_CAMERA = 1 << 13, IW_LIGHT = 1 << 14, IW_GLOBAL = 1 << 15,
	IW_FINISH = 1 << 16, IW_FLT_KW = 1 << 17, IW_REFLECTION = 1 << 18, IW_IRID = 1 << 19,
	IW_TEXTURE = 1 << 20, IW_DEFAULT = 1 << 21, IW_COLOUR_KW = 1 << 22, IW_FOG = 1 << 23
};
FRONT_NORETURN void item_syntax_error(struct front *F, unsigned want);

/* scene items */
void item_stmt_begin(struct front *F);
void item_place(struct front *F, struct objv *v);
void item_background(struct front *F);
void item_default(struct front *F, struct tv kw);
void item_needs_hash(struct front *F, struct tv kw);
void item_max_trace_level(struct front *F, struct tv kw, double v);
void item_sky_sphere(struct front *F, struct tv kw);
void item_fog(struct front *F, struct tv kw);
FRONT_NORETURN void item_unsupported(struct front *F, struct tv kw);
void item_atmos_media(struct front *F, struct tv kw); /* media.c */
/* rainbow { ... } after its '{', through '}' (global.c) */
void item_rainbow(struct front *F, struct tv kw);

/* objects: item_begin makes the object of a shape keyword the current
 * one, the head functions fill it, item_end returns it */
struct objv *item_copy(struct front *F, struct tv id);
struct objv *item_unsup_value(struct front *F, struct tv id);
struct objv *item_unsup_shape(struct front *F, struct tv kw);
void item_push(struct front *F, struct objv *v, const char *what);
struct objv *item_pop(struct front *F);
void item_begin(struct front *F, struct tv kw);
/* a pigment, normal or texture body begins / ends (against max_nesting) */
void nest_in(struct front *F, struct src_loc l);
void nest_out(struct front *F);
/* the depth of a pigment, normal or texture from its parts (max_nesting) */
void pig_depth(struct front *F, struct pigment *p);
void nrm_depth(struct front *F, struct normal *n);
void tex_depth(struct front *F, struct texture *t);
struct objv *item_end(struct front *F);
void item_like(struct front *F, struct tv id);
void item_sphere(struct front *F, vec3 c, double r, struct src_loc rl);
void item_box(struct front *F, vec3 a, vec3 b);
void item_plane(struct front *F, vec3 n, struct src_loc nl, double d);
void item_cylinder(struct front *F, vec3 a, vec3 b, double r, struct src_loc rl, bool open);
void item_cone(struct front *F, vec3 a, double ra, struct src_loc rl, vec3 b, double rb, bool open);
void item_disc(struct front *F, vec3 c, vec3 n, struct src_loc nl, double r, struct src_loc rl);
void item_disc_hole(struct front *F, double h);
void item_torus(struct front *F, double major, double minor, struct src_loc rl);
void item_triangle(struct front *F, vec3 a, vec3 b, vec3 c);
void item_smooth_triangle(struct front *F, vec3 a, struct src_loc la, vec3 na, vec3 b, struct src_loc lb, vec3 nb,
			  vec3 c, struct src_loc lc, vec3 nc);
void item_superellipsoid(struct front *F, vec3 en, struct src_loc l);
void item_ovus(struct front *F, double bottom, double top, struct src_loc l);
void item_hshape(struct front *F);
void item_csg(struct front *F, struct olist *kids);
struct olist *item_list(struct front *F);
void item_list_add(struct front *F, struct olist *l, struct objv *v);
/* the objects of l, as the scene keeps them; the lights go to v */
struct scene_object **item_list_take(struct front *F, struct objv *v, const struct olist *l);

/* light_group (front/light_group.c) */
void item_lg_member(struct front *F, struct olist *l, struct objv *v);
void item_light_group(struct front *F, struct olist *kids);
void item_global_lights(struct front *F, double v);
void item_lg_photons(struct front *F, struct tv kw);
struct objv *item_light_group_end(struct front *F);
/* a copy of an object or light group: its light groups numbered anew */
void lg_renumber(struct front *F, struct objv *v);

/* modifiers of the current object */
void item_xform(struct front *F, int xi);
void item_body(struct front *F, struct tv kw);
void item_flag(struct front *F, struct tv kw, bool on);
void item_inverse(struct front *F);
bool item_bool(double v);
void item_bounded_by(struct front *F, struct olist *l);
void item_clipped_by_bound(struct front *F, struct tv kw);
void item_clipped_by(struct front *F, struct tv kw, struct olist *l);
void item_skip_block(struct front *F);
void item_photons_rad(struct front *F, struct tv kw);
void item_stray_colour(struct front *F, struct tv t);

/* transformations: indices into F's transformation stack; each function
 * that takes one takes it off (it must be the top) */
int item_translate(struct front *F, vec3 v, struct src_loc l);
int item_rotate(struct front *F, vec3 v, struct src_loc l);
int item_scale(struct front *F, vec3 v, struct src_loc l);
int item_matrix(struct front *F, struct src_loc l);
int item_xf_id(struct front *F, struct tv id, struct src_loc l);
int item_xf_list(struct front *F);
void item_xf_add(struct front *F, int list, int xi);
void item_xf_inverse(struct front *F, int list);
int item_xf_block(struct front *F, int list, struct src_loc l);
void item_xf_result(struct front *F, int xi);

/* camera: the camera being read is F->it.cam */
void item_camera(struct front *F, struct tv kw);
void item_camera_value(struct front *F);
void item_camera_begin(struct front *F);
void item_camera_id(struct front *F, struct tv id);
void item_camera_id_xform(struct front *F, int xi);
void item_camera_type(struct front *F, struct tv kw);
void item_camera_cylinder(struct front *F, double d, struct src_loc l);
void item_camera_xform(struct front *F, int xi);
void item_camera_vec(struct front *F, struct tv kw, vec3 v);
void item_camera_no_angle(struct front *F, struct tv kw);
void item_camera_angle(struct front *F, struct tv kw, double a);
void item_camera_v_angle(struct front *F, struct tv kw, double a, struct src_loc l);
void item_camera_aperture(struct front *F, struct tv kw, double a);
void item_camera_blur(struct front *F, struct tv kw, double a, double b, bool two);
void item_camera_flt(struct front *F, struct tv kw, double v);
FRONT_NORETURN void item_camera_late_type(struct front *F, struct tv kw);
void item_camera_body(struct front *F, struct tv kw);

/* light_source: the light is the current object's (cur->v->l) */
void item_light_begin(struct front *F, struct tv kw);
struct objv *item_light_end(struct front *F);
void item_light_like(struct front *F, struct tv id);
void item_light_head(struct front *F, vec3 at);
void item_light_kind(struct front *F, struct tv kw);
void item_light_flag(struct front *F, struct tv kw);
void item_light_needs_direction(struct front *F, struct tv kw);
void item_light_point_at(struct front *F, vec3 v);
void item_light_needs_spot(struct front *F, struct tv kw);
void item_light_float(struct front *F, struct tv kw, double v);
void item_light_area(struct front *F, vec3 a1, vec3 a2, double n1, struct src_loc l, double n2);
void item_light_bool(struct front *F, struct tv kw, bool on);
void item_looks_like(struct front *F, struct objv *c);
void item_projected_through(struct front *F, struct tv kw, struct objv *c);
void item_colour(struct front *F, struct tv t);

/* global_settings */
void item_gamma_kw(struct front *F, struct tv kw, struct tv value);
void item_gamma(struct front *F, struct tv kw, double g);
void item_gs_max_trace_level(struct front *F, struct tv kw, double m);
void item_gs_float(struct front *F, struct tv kw, double v);
void item_gs_subsurface(struct front *F, struct tv kw);
void item_gs_colour(struct front *F, struct tv kw);
void item_charset(struct front *F);
void item_gs_radiosity(struct front *F, struct tv kw);
void item_gs_photons(struct front *F, struct tv kw);

/* finish and interior: the one being read is F->it.fin, F->it.in */
void item_finish_id(struct front *F, struct tv id);
void item_finish_colour(struct front *F, struct tv kw);
void item_finish_diffuse(struct front *F, double d);
void item_finish_diffuse_back(struct front *F, double d);
void item_finish_float(struct front *F, struct tv kw, double v);
void item_reflection(struct front *F);
void item_reflection_max(struct front *F);
void item_reflection_fresnel(struct front *F, bool on);
void item_reflection_falloff(struct front *F, struct tv kw, double v);
void item_reflection_exponent(struct front *F, struct tv kw, double e);
void item_finish_subsurface(struct front *F, struct tv kw);
void item_interior_id(struct front *F, struct tv id);
void item_interior_float(struct front *F, struct tv kw, double v);
void item_interior_colour(struct front *F, struct tv kw);
void item_interior_media(struct front *F, struct tv kw);

/* texture and material: the one being read is F->it.tex, F->it.mat */
void item_texture_pattern(struct front *F, struct tv kw);
void item_texture_id(struct front *F, struct tv id);
void item_texture_part(struct front *F, struct tv id);
void item_texture_body(struct front *F, struct tv kw);
void item_texture_xform(struct front *F, int xi);
void item_material_id(struct front *F, struct tv id);
void item_material_body(struct front *F, struct tv kw);

/* sky_sphere and fog: the one being read is F->it.sky, F->it.fog */
void item_sky_id(struct front *F, struct tv id);
void item_sky_pigment(struct front *F, struct tv kw);
void item_sky_emission(struct front *F, struct tv kw);
void item_sky_xform(struct front *F, int xi);
void item_fog_id(struct front *F, struct tv id);
void item_fog_value(struct front *F, struct tv t);
void item_fog_float(struct front *F, struct tv kw, double v);
void item_fog_up(struct front *F, struct tv kw, vec3 v);
void item_fog_turbulence(struct front *F, vec3 v);
void item_fog_xform(struct front *F, int xi);

/* #default */
void item_default_body(struct front *F, struct tv kw);
void item_default_radiosity(struct front *F, struct tv kw);

/* values: t (just shifted) goes back to the stream, the expression
 * parser reads the value */
vec3 item_vector(struct front *F, struct tv t);
vec3 item_scale_vector(struct front *F, struct tv t, struct tv kw);
double item_float(struct front *F, struct tv t);

#endif
