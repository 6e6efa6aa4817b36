/* scene.y - the statement level of POV-Ray 3.7's SDL: scene items (camera,
 * light_source, global_settings, background ...), objects, CSG, object
 * modifiers, transformations, textures, materials, finishes, interiors,
 * sky_sphere, fog and #default (SDL_SUBSET 3, 4).
 *
 * A pure, reentrant parser with locations, LAC and custom error messages,
 * like the expression grammar (grammar/expr.y), over the same token stream
 * (scn_lex in src/front/stmt.c: directives already run, macros replayed,
 * identifiers typed).  Values are not parsed here: a token that can only
 * begin a value comes as VAL, and the rule that takes it (vec, flt) hands
 * it back to the stream and calls the expression parser, which reads the
 * whole value with POV-Ray's rules (its term count, the end of a value).
 * That happens in a state whose only action is that reduction, so the
 * parser never holds a lookahead token while another parser reads.  The
 * same holds for the bodies still read by the item functions of src/front
 * (pigments, normals and their maps,
 * the data of meshes, polygons, polynomials, blobs and text): each runs from the action of the rule that ends at its '{' (or
 * at its shape's '{'), and reads through its '}' (or to the first token
 * that is not its data).
 *
 * Start tokens select what one call reads:
 *   START_SCENE the statements through the end of the file (after an
 *               error, stmt.c skips to the next statement and starts
 *               again there);
 *   START_OBJ   one object (#declare's right-hand side, looks_like);
 *   START_CAMERA a camera's items through its '}' (#declare C = camera {);
 *   START_FINISH, START_INTERIOR, START_TEXTURE, START_MATERIAL, START_SKY,
 *   START_FOG   the items of one through its '}', for the item functions
 *               and #declare;
 *   START_DEFAULT  #default { ... } (a directive: it runs from the stream).
 *   START_XF    one transformation item (pigments, cameras, lights).
 * No rule ends on a lookahead token: every call ends on a token it has
 * shifted, so the stream is left exactly after what the call read.
 */
%code requires {
#include "front/items.h"
}

%code provides {
int scn_lex(SCN_STYPE *lval, SCN_LTYPE *lloc, struct front *F);
}

%code {
#include <stddef.h>
#include <string.h>

/* the stacks grow in the compiler's arena, as the expression parser's */
#define yyoverflow(msg, ss, sss, vs, vss, ls, lss, size) \
	front_parser_stack(F, (msg), (void **)(ss), (sss), (void **)(vs), (vss), (void **)(ls), (lss), (size))
#define YYLLOC_DEFAULT(Cur, Rhs, N) \
	((Cur) = (N) ? YYRHSLOC(Rhs, 1) : YYRHSLOC(Rhs, 0))

static void scn_error(SCN_LTYPE *l, struct front *F, const char *msg);
}

%define api.prefix {scn_}
%define api.token.prefix {SC_}
%define api.pure full
%define api.location.type {struct src_loc}
%define parse.error custom
%define parse.lac full
%locations
%param {struct front *F}
%expect 0

%union {
	struct tv t;            /* a token as the stream delivered it */
	struct objv *v;         /* an object or light */
	struct olist *ol;       /* objects of a CSG, clipped_by, bounded_by */
	vec3 p;
	double d;
	bool b;
	int xi;                 /* a transformation on F's transformation stack */
}

%token START_SCENE START_OBJ START_XF START_CAMERA START_FINISH START_INTERIOR START_TEXTURE START_MATERIAL START_SKY START_FOG START_DEFAULT
/* value starts (handed to the expression parser) and the other tokens
 * the stream can deliver */
%token <t> VAL STR CKW ID_OBJ ID_XF ID_UNSUP ID_OTHER UNDECL KWORD OTHER EOI
/* objects: the shapes whose head this grammar reads, those whose head an
 * item function reads (HSHAPE: mesh mesh2 polygon quadric cubic quartic
 * poly blob text), CSG, object, light_source, unsupported shapes */
%token <t> SPHERE BOX PLANE CYLINDER CONE DISC TORUS TRIANGLE SMOOTH_TRIANGLE SUPERELLIPSOID OVUS
%token <t> HSHAPE CSG OBJECT LIGHT_SOURCE UNSUP_SHAPE LIGHT_GROUP GLOBAL_LIGHTS
/* modifiers: BODY is texture pigment finish normal interior
 * interior_texture material; FLAG takes no value, FLAG_BOOL an optional
 * one */
%token <t> TRANSLATE ROTATE SCALE MATRIX TRANSFORM INVERSE
%token <t> BODY FLAG FLAG_BOOL SPLIT_UNION BOUNDED_BY CLIPPED_BY OPEN PHOTONS_RAD
/* scene items */
%token <t> CAMERA BACKGROUND GLOBAL_SETTINGS DEFAULT NEEDS_HASH MAX_TRACE_LEVEL SKY_SPHERE FOG RAINBOW UNSUP_ITEM
/* camera items: CAM_TYPE perspective orthographic fisheye ultra_wide_angle
 * omnimax panoramic spherical mesh_camera; CAM_VEC location look_at right up
 * direction sky focal_point; CAM_FLT confidence variance */
%token <t> ID_CAM CAM_TYPE CAM_VEC CAM_FLT ANGLE BLUR_SAMPLES APERTURE
/* light items: LT_FLAG parallel shadowless jitter circular orient; LT_SPOT
 * radius falloff tightness; LT_BOOL area_illumination media_interaction
 * media_attenuation */
%token <t> SPOTLIGHT LT_FLAG POINT_AT LT_SPOT AREA_LIGHT LT_BOOL LOOKS_LIKE PROJECTED_THROUGH
/* keywords followed by one float (FLT_KW) or one rgb colour (COLOUR_KW) in
 * the items of lights, finishes, interiors and global_settings, each
 * item's action taking its own; UNSUP_KW: subsurface and mm_per_unit, whose
 * actions read their bodies themselves (item_gs_subsurface, item_finish_subsurface) */
%token <t> FLT_KW COLOUR_KW UNSUP_KW
%token <t> ASSUMED_GAMMA CHARSET HF_GRAY_16
/* finish and interior items */
%token <t> ID_FIN ID_INT DIFFUSE ALBEDO ALBEDO_FLT METALLIC CONSERVE_ENERGY REFLECTION IRID
%token <t> THICKNESS TURBULENCE FRESNEL EXPONENT
/* textures and materials: PATTERN_KW the patterns of patterned textures
 * (not modelled) */
%token <t> ID_TEX ID_PIG ID_NRM ID_MAT PATTERN_KW NO_BUMP_SCALE
/* sky_sphere and fog */
%token <t> ID_SKY ID_FOG DISTANCE

/* A value right after a FLAG_BOOL is its value, after a disc's radius its
 * hole radius; anywhere else among the modifiers it is a stray value
 * (obj_mod: VAL).  Shifting it is what POV-Ray does: these two rules
 * reduce only when no value follows.  Likewise a camera type at the
 * start of a camera is its type (cam_type), not the late one cam_item
 * refuses. */
%precedence LOW
%precedence VAL CAM_TYPE

%type <v> object member
%type <ol> children lg_children
%type <p> vec svec
%type <d> flt
%type <b> opt_bool opt_open
%type <xi> xf_item xf_list

%%

unit
	: START_SCENE stmts EOI          { YYACCEPT; }
	| START_OBJ member               { F->it.obj = $2; YYACCEPT; }
	| START_XF xf_item               { item_xf_result(F, $2); YYACCEPT; }
	| START_CAMERA camera '}'        { item_camera_value(F); YYACCEPT; }
	| START_FINISH finish '}'        { YYACCEPT; }
	| START_INTERIOR interior '}'    { YYACCEPT; }
	| START_TEXTURE texture          { YYACCEPT; }
	| START_MATERIAL material '}'    { YYACCEPT; }
	| START_SKY sky '}'              { YYACCEPT; }
	| START_FOG fog '}'              { YYACCEPT; }
	| START_DEFAULT '{' def_items '}' { YYACCEPT; }
	;

/* ---- scene items ---------------------------------------------------------- */

/* After an error the statement loop of stmt.c skips to the next
 * statement and starts the parser again there. */
stmts
	: %empty
	| stmts stmt_begin stmt
	;
stmt_begin
	: %empty                         { item_stmt_begin(F); }
	;

stmt
	: object                         { item_place(F, $1); }
	| CAMERA '{'                     { item_camera(F, $1); }
	| BACKGROUND '{'                 { item_background(F); } '}'
	| GLOBAL_SETTINGS '{' gs_items '}' 
	| DEFAULT                        { item_default(F, $1); }
	| NEEDS_HASH                     { item_needs_hash(F, $1); }
	| MAX_TRACE_LEVEL flt            { item_max_trace_level(F, $1, $2); }
	| SKY_SPHERE '{'                 { item_sky_sphere(F, $1); }
	| FOG '{'                        { item_fog(F, $1); }
	| RAINBOW '{'                    { item_rainbow(F, $1); }
	| UNSUP_ITEM                     { item_atmos_media(F, $1); }
	| PHOTONS_RAD                    { item_unsupported(F, $1); }
	;

/* ---- objects -------------------------------------------------------------- */

object
	: ID_OBJ                         { $$ = item_copy(F, $1); }
	| ID_UNSUP                       { $$ = item_unsup_value(F, $1); }
	| UNSUP_SHAPE                    { $$ = item_unsup_shape(F, $1); }
	| OBJECT '{' member              { item_push(F, $3, "object"); } obj_mods '}' { $$ = item_pop(F); }
	| LIGHT_SOURCE '{'               { item_light_begin(F, $1); } light '}' { $$ = item_light_end(F); }
	| SPHERE open sphere obj_mods '}'               { $$ = item_end(F); }
	| BOX open box obj_mods '}'                     { $$ = item_end(F); }
	| PLANE open plane obj_mods '}'                 { $$ = item_end(F); }
	| CYLINDER open cylinder obj_mods '}'           { $$ = item_end(F); }
	| CONE open cone obj_mods '}'                   { $$ = item_end(F); }
	| DISC open disc obj_mods '}'                   { $$ = item_end(F); }
	| TORUS open torus obj_mods '}'                 { $$ = item_end(F); }
	| OVUS open ovus obj_mods '}'                   { $$ = item_end(F); }
	| TRIANGLE open triangle obj_mods '}'           { $$ = item_end(F); }
	| SMOOTH_TRIANGLE open smooth_triangle obj_mods '}' { $$ = item_end(F); }
	| SUPERELLIPSOID open superellipsoid obj_mods '}'   { $$ = item_end(F); }
	| HSHAPE open hshape obj_mods '}'               { $$ = item_end(F); }
	| CSG open children                { item_csg(F, $3); } obj_mods '}' { $$ = item_end(F); }
	| LIGHT_GROUP open lg_children     { item_light_group(F, $3); } lg_mods '}' { $$ = item_light_group_end(F); }
	;

/* light_group { objects and lights, then transforms, global_lights,
 * photons } (front/light_group.c) */
lg_children
	: %empty                         { $$ = item_list(F); }
	| lg_children member             { $$ = $1; item_lg_member(F, $1, $2); }
	;
lg_mods
	: %empty
	| lg_mods lg_mod
	;
lg_mod
	: xf_item                        { item_xform(F, $1); }
	| GLOBAL_LIGHTS %prec LOW        { item_global_lights(F, 1.0); }
	| GLOBAL_LIGHTS flt              { item_global_lights(F, $2); }
	| PHOTONS_RAD '{'                { item_lg_photons(F, $1); }
	;

/* where an object is expected but no scene item can come: scene items
 * that are no objects are unsupported there (POV-Ray reads them as
 * objects of kinds strahl does not model) */
member
	: object
	| FOG                            { $$ = item_unsup_shape(F, $1); }
	| SKY_SPHERE                     { $$ = item_unsup_shape(F, $1); }
	| UNSUP_ITEM                     { $$ = item_unsup_shape(F, $1); }
	;

/* '{' after a shape keyword: the object begins ($0 is the keyword) */
open
	: '{'                            { item_begin(F, $<t>0); }
	;

/* a shape may start from an identifier of an object ("sphere { S ... }") */
like
	: ID_OBJ                         { item_like(F, $1); }
	;

sphere
	: vec opt_comma flt              { item_sphere(F, $1, $3, @3); }
	| like
	;
box
	: vec opt_comma vec              { item_box(F, $1, $3); }
	| like
	;
plane
	: vec opt_comma flt              { item_plane(F, $1, @1, $3); }
	| like
	;
cylinder
	: vec opt_comma vec opt_comma flt opt_open { item_cylinder(F, $1, $3, $5, @5, $6); }
	| like
	;
cone
	: vec opt_comma flt opt_comma vec opt_comma flt opt_open { item_cone(F, $1, $3, @1, $5, $7, $8); }
	| like
	;
disc
	: vec opt_comma vec opt_comma flt { item_disc(F, $1, $3, @3, $5, @5); } holes %prec LOW
	| like
	;
holes
	: %empty
	| holes flt                      { item_disc_hole(F, $2); }
	| holes ','
	;
torus
	: flt opt_comma flt              { item_torus(F, $1, $3, @1); }
	| like
	;
ovus
	: flt opt_comma flt              { item_ovus(F, $1, $3, @1); }
	| like
	;
triangle
	: vec opt_comma vec opt_comma vec opt_comma { item_triangle(F, $1, $3, $5); }
	| like
	;
smooth_triangle
	: vec opt_comma vec opt_comma vec opt_comma vec opt_comma vec opt_comma vec opt_comma
	                                 { item_smooth_triangle(F, $1, @3, $3, $5, @7, $7, $9, @11, $11); }
	| like
	;
superellipsoid
	: vec                            { item_superellipsoid(F, $1, @1); }
	| like
	;
/* read by the item functions (counts, index lists, coefficient vectors) */
hshape
	: %empty                         { item_hshape(F); }
	;

opt_comma
	: %empty
	| ','
	;
opt_open
	: %empty                         { $$ = false; }
	| OPEN                           { $$ = true; }
	;

/* CSG members: objects up to the first token that starts none */
children
	: %empty                         { $$ = item_list(F); }
	| children member                { $$ = $1; item_list_add(F, $1, $2); }
	;

/* ---- object modifiers ----------------------------------------------------- */

obj_mods
	: %empty
	| obj_mods obj_mod
	;

obj_mod
	: xf_item                        { item_xform(F, $1); }
	| BODY '{'                       { item_body(F, $1); }
	| FLAG                           { item_flag(F, $1, true); }
	| INVERSE                        { item_inverse(F); }
	| FLAG_BOOL opt_bool             { item_flag(F, $1, $2); }
	| SPLIT_UNION flt
	| BOUNDED_BY '{' CLIPPED_BY '}'
	| BOUNDED_BY '{' children '}'    { item_bounded_by(F, $3); }
	| CLIPPED_BY '{' BOUNDED_BY '}'  { item_clipped_by_bound(F, $1); }
	| CLIPPED_BY '{' children '}'    { item_clipped_by(F, $1, $3); }
	| PHOTONS_RAD '{'                { item_photons_rad(F, $1); }
	| CKW                            { item_stray_colour(F, $1); }
	| VAL                            { item_stray_colour(F, $1); }
	;

opt_bool
	: %empty %prec LOW               { $$ = true; }
	| flt                            { $$ = item_bool($1); }
	;

/* ---- transformations ------------------------------------------------------ */

/* Transformations live on a stack in F (item_xf_*), not in the parser's
 * values: those stay small, as bison copies one per reduction.  Each is
 * taken by the rule above it, innermost first. */
xf_item
	: TRANSLATE vec                  { $$ = item_translate(F, $2, @1); }
	| ROTATE vec                     { $$ = item_rotate(F, $2, @1); }
	| SCALE svec                     { $$ = item_scale(F, $2, @1); }
	| MATRIX                         { $$ = item_matrix(F, @1); }
	| TRANSFORM ID_XF                { $$ = item_xf_id(F, $2, @1); }
	| TRANSFORM '{' xf_list '}'      { $$ = item_xf_block(F, $3, @1); }
	;

xf_list
	: %empty                         { $$ = item_xf_list(F); }
	| xf_list xf_item                { $$ = $1; item_xf_add(F, $1, $2); }
	| xf_list ID_XF                  { $$ = $1; item_xf_add(F, $1, item_xf_id(F, $2, @2)); }
	| xf_list INVERSE                { $$ = $1; item_xf_inverse(F, $1); }
	;

/* ---- camera -------------------------------------------------------------- */

camera
	: cam_begin ID_CAM               { item_camera_id(F, $2); } cam_xfs
	| cam_begin cam_type cam_items
	;
cam_begin
	: %empty                         { item_camera_begin(F); }
	;
/* the type comes first; a type later is an error (cam_item) */
cam_type
	: %empty %prec LOW
	| CAM_TYPE                       { item_camera_type(F, $1); }
	| CYLINDER flt                   { item_camera_cylinder(F, $2, @2); }
	;
cam_items
	: %empty
	| cam_items cam_item
	;
cam_item
	: xf_item                        { item_camera_xform(F, $1); }
	| CAM_VEC vec                    { item_camera_vec(F, $1, $2); }
	| ANGLE                          { item_camera_no_angle(F, $1); }
	| ANGLE flt                      { item_camera_angle(F, $1, $2); }
	| ANGLE flt opt_comma flt        { item_camera_angle(F, $1, $2); item_camera_v_angle(F, $1, $4, @4); }
	| BLUR_SAMPLES flt               { item_camera_blur(F, $1, $2, 0, false); }
	| BLUR_SAMPLES flt opt_comma flt { item_camera_blur(F, $1, $2, $4, true); }
	| CAM_FLT flt                    { item_camera_flt(F, $1, $2); }
	| APERTURE flt                   { item_camera_aperture(F, $1, $2); }
	| CAM_TYPE                       { item_camera_late_type(F, $1); }
	| BODY                           { item_camera_body(F, $1); }
	;
/* after a camera identifier only transformations */
cam_xfs
	: %empty
	| cam_xfs xf_item                { item_camera_id_xform(F, $2); }
	;

/* ---- light_source (the light is the current object) ------------------------ */

light
	: like_light obj_mods
	| vec opt_comma colour           { item_light_head(F, $1); } light_items
	;
like_light
	: ID_OBJ                         { item_light_like(F, $1); }
	;
light_items
	: %empty
	| light_items light_item
	;
light_item
	: xf_item                        { item_xform(F, $1); }
	| SPOTLIGHT                      { item_light_kind(F, $1); }
	| CYLINDER                       { item_light_kind(F, $1); }
	| LT_FLAG                        { item_light_flag(F, $1); }
	| POINT_AT                       { item_light_needs_direction(F, $1); } vec { item_light_point_at(F, $3); }
	| LT_SPOT                        { item_light_needs_spot(F, $1); } flt { item_light_float(F, $1, $3); }
	| FLT_KW flt                     { item_light_float(F, $1, $2); }
	| AREA_LIGHT vec opt_comma vec opt_comma flt opt_comma flt
	                                 { item_light_area(F, $2, $4, $6, @6, $8); }
	| LT_BOOL opt_bool               { item_light_bool(F, $1, $2); }
	| PHOTONS_RAD '{'                { item_photons_rad(F, $1); }
	| LOOKS_LIKE '{' member          { item_push(F, $3, "looks_like"); } obj_mods '}' { item_looks_like(F, item_pop(F)); }
	| PROJECTED_THROUGH '{' member   { item_push(F, $3, "projected_through"); } obj_mods '}'
	                                 { item_projected_through(F, $1, item_pop(F)); }
	;
/* an rgb colour read by the item functions (rgb, red ..., an expression),
 * left in F for the rule that takes it */
colour
	: CKW                            { item_colour(F, $1); }
	| VAL                            { item_colour(F, $1); }
	;

/* ---- global_settings ------------------------------------------------------- */

gs_items
	: %empty
	| gs_items gs_item
	;
gs_item
	: ASSUMED_GAMMA CKW              { item_gamma_kw(F, $1, $2); }
	| ASSUMED_GAMMA flt              { item_gamma(F, $1, $2); }
	| MAX_TRACE_LEVEL flt            { item_gs_max_trace_level(F, $1, $2); }
	| FLT_KW flt                     { item_gs_float(F, $1, $2); }
	| COLOUR_KW colour               { item_gs_colour(F, $1); }
	| CHARSET                        { item_charset(F); }
	| HF_GRAY_16 opt_bool
	| PHOTONS_RAD                    { item_gs_radiosity(F, $1); } '{' { item_gs_photons(F, $1); }
	| UNSUP_KW                       { item_gs_subsurface(F, $1); }
	;

/* ---- finish and interior (F->it.fin, F->it.in, begun by the caller) -------- */

finish
	: fin_id fin_items
	;
fin_id
	: %empty
	| ID_FIN                         { item_finish_id(F, $1); }
	;
fin_items
	: %empty
	| fin_items fin_item
	;
fin_item
	: COLOUR_KW colour               { item_finish_colour(F, $1); }
	| DIFFUSE opt_albedo flt         { item_finish_diffuse(F, $3); }
	| DIFFUSE opt_albedo flt opt_comma flt { item_finish_diffuse(F, $3); item_finish_diffuse_back(F, $5); }
	| ALBEDO_FLT opt_albedo flt      { item_finish_float(F, $1, $3); }
	| FLT_KW flt                     { item_finish_float(F, $1, $2); }
	| METALLIC                       { F->it.fin->metallic = 1; }
	| METALLIC flt                   { F->it.fin->metallic = $2; }
	| CONSERVE_ENERGY                { F->it.fin->conserve_energy = true; }
	| REFLECTION colour              { item_reflection(F); }
	| REFLECTION '{' colour          { item_reflection(F); } opt_comma refl_max refl_items '}'
	| IRID '{' flt                   { F->it.fin->irid = $3; } irid_items '}'
	| UNSUP_KW                       { item_finish_subsurface(F, $1); }
	;
opt_albedo
	: %empty
	| ALBEDO
	;
refl_max
	: %empty
	| colour                         { item_reflection_max(F); }
	;
refl_items
	: %empty
	| refl_items refl_item
	;
refl_item
	: FRESNEL                        { item_reflection_fresnel(F, true); }
	| FRESNEL flt                    { item_reflection_fresnel(F, item_bool($2)); }
	| LT_SPOT flt                    { item_reflection_falloff(F, $1, $2); }
	| EXPONENT flt                   { item_reflection_exponent(F, $1, $2); }
	| METALLIC                       { F->it.fin->reflect_metallic = 1; }
	| METALLIC flt                   { F->it.fin->reflect_metallic = $2; }
	;
irid_items
	: %empty
	| irid_items THICKNESS flt       { F->it.fin->irid_thickness = $3; }
	| irid_items TURBULENCE vec      { F->it.fin->irid_turbulence = $3.x; }
	;

interior
	: int_id int_items
	;
int_id
	: %empty
	| ID_INT                         { item_interior_id(F, $1); }
	;
int_items
	: %empty
	| int_items int_item
	;
int_item
	: FLT_KW flt                     { item_interior_float(F, $1, $2); }
	| COLOUR_KW colour               { item_interior_colour(F, $1); }
	| UNSUP_ITEM                     { item_interior_media(F, $1); }
	;

/* ---- texture and material (F->it.tex, F->it.mat, begun by the caller) ------ */

texture
	: tex_head tex_items '}'
	| tex_head PATTERN_KW            { item_texture_pattern(F, $2); }
	| tex_head OBJECT                { item_texture_pattern(F, $2); }
	| tex_head HSHAPE                { item_texture_pattern(F, $2); }
	| tex_head tex_items FLAG        { item_texture_pattern(F, $3); }
	;
tex_head
	: tex_id tex_ids
	;
tex_id
	: %empty
	| ID_TEX                         { item_texture_id(F, $1); }
	;
/* a pigment, finish or normal identifier is a layer's own */
tex_ids
	: %empty
	| tex_ids ID_PIG                 { item_texture_part(F, $2); }
	| tex_ids ID_FIN                 { item_texture_part(F, $2); }
	| tex_ids ID_NRM                 { item_texture_part(F, $2); }
	| tex_ids ID_UNSUP               { item_texture_part(F, $2); }
	;
tex_items
	: %empty
	| tex_items tex_item
	;
tex_item
	: BODY '{'                       { item_texture_body(F, $1); }
	| NO_BUMP_SCALE
	| xf_item                        { item_texture_xform(F, $1); }
	;

material
	: mat_id mat_items
	;
mat_id
	: %empty
	| ID_MAT                         { item_material_id(F, $1); }
	;
mat_items
	: %empty
	| mat_items BODY '{'             { item_material_body(F, $2); }
	;

/* ---- sky_sphere, fog, #default (F->it.sky, F->it.fog begun by the caller) --- */

sky
	: sky_id sky_items
	;
sky_id
	: %empty
	| ID_SKY                         { item_sky_id(F, $1); }
	;
sky_items
	: %empty
	| sky_items sky_item
	;
sky_item
	: BODY '{'                       { item_sky_pigment(F, $1); }
	| COLOUR_KW colour               { item_sky_emission(F, $1); }
	| xf_item                        { item_sky_xform(F, $1); }
	;

fog
	: fog_id fog_items
	;
fog_id
	: %empty
	| ID_FOG                         { item_fog_id(F, $1); }
	;
fog_items
	: %empty
	| fog_items fog_item
	;
/* a value alone is a colour identifier, or the distance without its
 * keyword (POV-Ray's old syntax) */
fog_item
	: CKW                            { item_fog_value(F, $1); }
	| VAL                            { item_fog_value(F, $1); }
	| DISTANCE flt                   { F->it.fog->distance = $2; }
	| FLT_KW flt                     { item_fog_float(F, $1, $2); }
	| CAM_VEC vec                    { item_fog_up(F, $1, $2); }
	| TURBULENCE vec                 { item_fog_turbulence(F, $2); }
	| xf_item                        { item_fog_xform(F, $1); }
	;

def_items
	: %empty
	| def_items def_item
	;
def_item
	: BODY '{'                       { item_default_body(F, $1); }
	| CAMERA '{'                     { item_skip_block(F); }
	| PHOTONS_RAD '{'                { item_default_radiosity(F, $1); }
	;

/* ---- values: the expression parser reads them ------------------------------ */

vec
	: VAL                            { $$ = item_vector(F, $1); }
	;
svec
	: VAL                            { $$ = item_scale_vector(F, $1, $<t>0); }
	;
flt
	: VAL                            { $$ = item_float(F, $1); }
	;

%%

static void scn_error(SCN_LTYPE *l, struct front *F, const char *msg)
{
	front_fail(F, *l, "%s", msg);
}

/* What the parser expected, in the words of the items: the classes of the
 * expected tokens go to item_syntax_error, which names the innermost open
 * item and the token found (with did-you-mean). */
static int yyreport_syntax_error(const yypcontext_t *ctx, struct front *F)
{
	yysymbol_kind_t exp[128];
	int n = yypcontext_expected_tokens(ctx, exp, 128), i;
	unsigned want = 0;
	if (n < 0)
		n = 0;
	for (i = 0; i < n; i++) {
		switch (exp[i]) {
		case YYSYMBOL_VAL: want |= IW_VALUE; break;
		case YYSYMBOL_BODY: want |= IW_MODIFIER; break;
		case YYSYMBOL_GLOBAL_SETTINGS: want |= IW_ITEM; break;
		case YYSYMBOL_CAMERA: want |= IW_DEFAULT; break;
		case YYSYMBOL_COLOUR_KW: want |= IW_COLOUR_KW; break;
		case YYSYMBOL_DISTANCE: want |= IW_FOG; break;
		case YYSYMBOL_TRANSLATE: want |= IW_XF; break;
		case YYSYMBOL_CAM_VEC: want |= IW_CAMERA; break;
		case YYSYMBOL_POINT_AT: want |= IW_LIGHT; break;
		case YYSYMBOL_ASSUMED_GAMMA: want |= IW_GLOBAL; break;
		case YYSYMBOL_CONSERVE_ENERGY: want |= IW_FINISH; break;
		case YYSYMBOL_FLT_KW: want |= IW_FLT_KW; break;
		case YYSYMBOL_FRESNEL: want |= IW_REFLECTION; break;
		case YYSYMBOL_THICKNESS: want |= IW_IRID; break;
		case YYSYMBOL_NO_BUMP_SCALE: want |= IW_TEXTURE; break;
		case YYSYMBOL_SPHERE: want |= IW_OBJECT; break;
		case YYSYMBOL_ID_XF: want |= IW_XF_ID; break;
		case YYSYMBOL_INVERSE: want |= IW_XF_BLOCK; break;
		default: {
			const char *s = yysymbol_name(exp[i]);
			if (s[0] == '\'' && s[1] == '{')
				want |= IW_LBRACE;
			else if (s[0] == '\'' && s[1] == '}')
				want |= IW_RBRACE;
			break;
		}
		}
	}
	item_syntax_error(F, want);
	return 0;
}
