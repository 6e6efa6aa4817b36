/* scene.h - the scene graph: what the front end produces and lowering reads.
 *
 * Plain data.  Every node keeps the source location it came from.  All
 * memory belongs to the scene's arena and is released by scene_free().
 *
 * Conventions (POV-Ray 3.7, see ../shared/POVRAY_FACTS.md):
 *  - Left-handed world, row-vector transforms (src/math/xform.h).
 *  - Every object carries its complete object-to-world transform; a
 *    transform written on a CSG is pushed down into each child by the front
 *    end, exactly as POV-Ray does, and into every texture already attached.
 *    Shape parameters stay as written (in object space).
 *  - A texture (and so every pigment in it) carries its own complete
 *    pattern-to-world transform: the pattern is evaluated at
 *    inverse(pigment->trans)(P_world).
 *  - Colours are five channels r g b filter transmit in the working space
 *    (linear when assumed_gamma is 1), never decoded or clipped here.
 *
 * Contract of strahl_compile() for the renderer (POVRAY_FACTS 2.9, 3.12):
 *  - Every leaf object (not a CSG node) has a non-NULL texture: its own,
 *    else the nearest CSG ancestor's (the same texture object), else the
 *    #default texture current when its top-level object was placed.
 *  - Interiors are inherited the same way from CSG ancestors, or NULL
 *    (= interior_default()).
 *  - CSG nodes have trans == NULL: their transforms are already pushed into
 *    every child; their own texture field only records what was inherited.
 *  - no_shadow, no_image and no_reflection of a CSG node are copied into its
 *    children's flags.
 *  - A light's looks_like object is also in scene->objects (with
 *    OBJ_NO_SHADOW), already moved to the light: render it from there only.
 */
#ifndef STRAHL_SCENE_H
#define STRAHL_SCENE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "math/vec.h"
#include "math/xform.h"

/* A source position: file index into scene->files (or the compiler's file
 * table), 1-based line and column (in bytes). */
struct src_loc {
	uint32_t file;
	uint32_t line;
	uint32_t col;
};

struct colour {
	double r, g, b, f, t;
};

/* ---- pigments ---------------------------------------------------------- */

enum pattern_kind {
	PAT_SOLID,    /* plain colour: pigment->colour */
	PAT_CHECKER,  /* map has exactly 2 entries, values 0 and 1 */
	PAT_GRADIENT, /* pigment->vector is the normalized gradient axis */
	/* POV-Ray's noise-based and other solid patterns (POVRAY_FACTS 6.6) */
	PAT_BOZO,
	PAT_SPOTTED,
	PAT_GRANITE,
	PAT_MARBLE,
	PAT_WOOD,
	PAT_AGATE,
	PAT_LEOPARD,
	PAT_ONION,
	PAT_WRINKLES,
	PAT_RADIAL,
	PAT_PLANAR,
	PAT_SPHERICAL,
	PAT_CYLINDRICAL,
	PAT_BOXED,
	PAT_SPIRAL1,  /* arms in pigment->arms */
	PAT_SPIRAL2,
	PAT_HEXAGON,  /* map has exactly 3 entries, values 0, 1, 2 */
	PAT_CRACKLE,  /* crackle_* fields */
	PAT_COUNT
};

enum wave_kind { WAVE_RAMP, WAVE_SINE, WAVE_TRIANGLE, WAVE_SCALLOP, WAVE_CUBIC, WAVE_POLY };

struct pigment;

struct blend_entry {
	double value;
	struct colour colour;   /* used when pigment is NULL */
	struct pigment *pigment; /* for pigment lists (checker pigment{..} ..) */
};

struct blend_map {
	size_t n;
	struct blend_entry *e; /* in written order, exact duplicates removed */
};

struct pigment {
	enum pattern_kind kind;
	struct src_loc loc;
	struct colour colour;  /* PAT_SOLID */
	struct blend_map *map; /* patterns; NULL means the pattern's default map */
	vec3 vector;           /* PAT_GRADIENT axis (unit) */
	double frequency;      /* 1 by default; 0 for checker */
	double phase;
	enum wave_kind wave;
	double wave_exponent;  /* poly_wave */
	struct xform *trans;   /* pattern space -> world; NULL = identity */
	/* turbulence (a classic turbulence warp, applied in pattern space after
	 * trans); has_turb is set by turbulence, octaves, omega, lambda and by
	 * agate */
	bool has_turb;
	vec3 turbulence;       /* 0 */
	int octaves;           /* 6, clamped to 1..10 */
	double omega, lambda;  /* 0.5, 2 */
	double agate_turb;     /* agate_turb, 1 */
	int noise_generator;   /* 1..3; 0 = the scene's default */
	double arms;           /* spiral1, spiral2: the number of arms */
	/* crackle: form <-1,1,0>, metric 2, offset 0, solid */
	vec3 crackle_form;
	double crackle_metric, crackle_offset;
	bool crackle_solid;
};

/* ---- finish, interior, texture ---------------------------------------- */

struct finish {
	struct colour ambient;  /* rgb used; default 0.1 */
	struct colour emission; /* rgb used; default 0 */
	double diffuse;         /* 0.6 */
	double diffuse_back;    /* 0 */
	double brilliance;      /* 1 */
	double phong;           /* 0 */
	double phong_size;      /* 40 */
	double specular;        /* 0 */
	double roughness_inv;   /* stored 1/roughness, default 20 */
	double metallic;        /* 0 */
	double crand;           /* 0 */
	struct colour reflect_min, reflect_max; /* rgb used; default 0 */
	bool reflect_fresnel;
	double reflect_falloff;   /* 1 */
	double reflect_exponent_inv; /* stored 1/exponent, default 1 */
	double reflect_metallic;  /* 0 */
	bool conserve_energy;
	double irid, irid_thickness, irid_turbulence;
	double legacy_refraction; /* finish { refraction } (old syntax), default 1 */
	double legacy_ior;        /* finish { ior } moved to interior; 0 = unset */
};

struct interior {
	double ior;           /* 1 (0 written becomes the atmosphere's 1.0) */
	double fade_distance; /* 0 */
	double fade_power;    /* 0 */
	struct colour fade_colour; /* black */
	double caustics;
	double dispersion;    /* 1 */
};

/* normal { ... }: a perturbation of the shading normal (POV-Ray's
 * Perturb_Normal).  bumps, dents, wrinkles, ripples and waves have their own
 * formulas; any other pattern (NRM_PATTERN) bends the normal along the
 * numerical gradient of its value. */
enum normal_kind { NRM_BUMPS, NRM_DENTS, NRM_WRINKLES, NRM_RIPPLES, NRM_WAVES, NRM_PATTERN,
		   NRM_AVERAGE, /* the weighted mean of its normal_map's entries */
		   NRM_QUILTED };

struct normal {
	enum normal_kind kind;
	struct src_loc loc;
	/* the pattern: kind (NRM_PATTERN only), trans (normal space -> world),
	 * turbulence, frequency and phase (also ripples and waves), wave ... */
	struct pigment pat;
	double amount;      /* bump_size or the number after the pattern; 0.5 */
	double accuracy;    /* NRM_PATTERN: the gradient's step; 0.02 */
	double control0, control1; /* NRM_QUILTED: 1, 1 */
	bool no_bump_scale;
	/* NRM_PATTERN: slope_map { [value <height, slope>] ... }, in written
	 * order; nslope == 0: the pattern value is the height */
	size_t nslope;
	struct slope_entry { double value, height, slope; } *slope;
	/* NRM_PATTERN and NRM_AVERAGE: normal_map { [value NORMAL] ... }, in
	 * written order (for average the values are weights); each entry's
	 * transform is relative to this normal's space */
	size_t nmap;
	struct normal_map_entry { double value; struct normal *normal; } *map;
};

struct texture_layer {
	struct pigment *pigment;
	struct finish *finish;
	struct normal *normal; /* NULL: the surface's own normal */
};

/* A texture: layers[0] is the TOP layer (the last one written). */
struct texture {
	struct src_loc loc;
	size_t nlayers;
	struct texture_layer *layers;
};

/* ---- objects ----------------------------------------------------------- */

enum shape_kind {
	SHAPE_SPHERE,
	SHAPE_BOX,
	SHAPE_PLANE,
	SHAPE_CYLINDER,
	SHAPE_CONE,
	SHAPE_DISC,
	SHAPE_TORUS,
	SHAPE_TRIANGLE,
	SHAPE_SMOOTH_TRIANGLE,
	SHAPE_MESH,     /* mesh and mesh2 */
	SHAPE_POLYGON,
	SHAPE_SUPERELLIPSOID, /* <e, n> in the cube [-1,1]^3 */
	SHAPE_POLY,     /* quadric, cubic, quartic, poly: p(x,y,z) = 0, order 2..4 */
	SHAPE_BLOB,     /* summed component fields reaching a threshold */
	SHAPE_TEXT,     /* text { ttf ... }: extruded glyphs (render/text.h) */
	/* CSG: children[] */
	SHAPE_UNION,
	SHAPE_MERGE,
	SHAPE_INTERSECTION,
	SHAPE_DIFFERENCE, /* children[0] minus the others */
	SHAPE_COUNT
};

enum object_flag {
	OBJ_INVERSE = 1u << 0,
	OBJ_HOLLOW = 1u << 1,
	OBJ_NO_SHADOW = 1u << 2,
	OBJ_OPEN = 1u << 3,          /* cylinder, cone */
	OBJ_NO_IMAGE = 1u << 4,
	OBJ_NO_REFLECTION = 1u << 5,
	OBJ_DOUBLE_ILLUMINATE = 1u << 6,
	OBJ_SMOOTH = 1u << 7,        /* mesh: interpolate vertex normals */
	OBJ_NO_SURFACE = 1u << 8,    /* a clipping object: an intersection's member
	                              * that only limits, never shows (clipped_by) */
};

struct text_data;

struct mesh_data {
	size_t nvertices, nnormals, ntriangles, ntextures;
	vec3 *vertices;
	vec3 *normals;     /* may be NULL */
	/* per triangle: 3 vertex indices, 3 normal indices (or -1 each) and a
	 * texture index into textures (or -1 for the mesh's own texture) */
	struct mesh_tri {
		int32_t v[3];
		int32_t n[3];
		int32_t tex;
	} *tris;
	struct texture **textures;
	bool has_inside_vector;
	vec3 inside_vector;
};

struct scene_object {
	enum shape_kind kind;
	unsigned flags;           /* enum object_flag */
	struct src_loc loc;
	struct xform *trans;      /* object -> world; NULL = identity */
	struct texture *texture;  /* NULL: inherited from the CSG parent, else default */
	struct texture *interior_texture; /* NULL unless given */
	struct interior *interior; /* NULL = default interior */
	/* bounded_by, as written: no effect on strahl's picture; export
	 * writes it back */
	struct scene_object **bound;
	size_t nbound;
	union {
		struct { vec3 centre; double radius; } sphere;
		struct { vec3 lo, hi; } box;               /* lo <= hi per axis */
		struct { vec3 normal; double d; } plane;   /* unit normal, N.P = d */
		struct { vec3 base, cap; double radius; } cylinder;
		struct { vec3 base, cap; double base_radius, cap_radius; } cone;
		struct { vec3 centre, normal; double radius, hole; } disc; /* unit normal */
		struct { double major, minor; } torus;
		struct { vec3 p[3]; vec3 n[3]; } triangle; /* n only for smooth, unit */
		struct { size_t npoints; vec3 *points; } polygon; /* as written */
		struct { int order; bool sturm; double *coef; } poly; /* POV-Ray's term order (render/poly.h) */
		struct scene_blob *blob;
		struct text_data *text;  /* render/text.h */
		struct { double e, n; } superell;
		struct mesh_data *mesh;
		struct { size_t n; struct scene_object **children; } csg;
	} u;
};

/* blob { threshold T  sphere { a, r, s }  cylinder { a, b, r, s } ... }: each
 * component adds s (1 - d^2/r^2)^2 within r of its centre or segment,
 * measured in its own frame (xf: component -> blob, NULL = none) */
struct scene_blob_comp {
	bool cylinder;
	vec3 a, b;
	double radius, strength;
	struct xform *xf;
};

struct scene_blob {
	double threshold;
	size_t n;
	struct scene_blob_comp *c;
};

/* ---- lights and camera ------------------------------------------------- */

enum light_kind { LIGHT_POINT, LIGHT_SPOT, LIGHT_CYLINDER, LIGHT_PARALLEL_POINT };

struct light {
	struct src_loc loc;
	enum light_kind kind;
	bool parallel;    /* `parallel` keyword */
	bool shadowless;
	vec3 location;    /* after all transforms */
	vec3 point_at;    /* after all transforms; default <0,0,1> */
	struct colour colour;
	double radius_deg, falloff_deg, tightness; /* spot: 30, 45, 0 */
	double fade_distance, fade_power;
	/* area light */
	bool area;
	vec3 axis1, axis2;  /* after transforms (directions) */
	int size1, size2;
	int adaptive;       /* 100 = full subdivision */
	bool jitter, circular, orient, area_illumination;
	bool media_interaction, media_attenuation;
	struct scene_object *looks_like; /* may be NULL */
};

enum camera_kind {
	CAM_PERSPECTIVE, CAM_ORTHOGRAPHIC,
	/* POV-Ray's other projections (POVRAY_FACTS: tracepixel.cpp
	 * CreateCameraRay); angle is theirs as written, never folded into
	 * the direction */
	CAM_FISHEYE, CAM_ULTRA_WIDE_ANGLE, CAM_OMNIMAX, CAM_PANORAMIC, CAM_SPHERICAL,
	CAM_CYLINDER1, CAM_CYLINDER2, CAM_CYLINDER3, CAM_CYLINDER4
};

/* The camera after POV-Ray's fixed modifier order (scene_camera_finish()):
 * the renderer only needs location, direction, up, right and the type. */
struct camera {
	struct src_loc loc;
	enum camera_kind kind;
	vec3 location, direction, up, right, sky, look_at;
	double angle;       /* degrees, if has_angle; spherical: horizontal */
	double v_angle;     /* spherical: vertical angle, degrees */
	bool has_angle, has_look_at, has_up, has_right;
	struct xform trans; /* accumulated camera transform */
};

/* ---- sky_sphere and fog ------------------------------------------------ */

/* sky_sphere { pigment {..} ... emission C transforms } */
struct sky_sphere {
	struct src_loc loc;
	size_t npigments;
	struct pigment **pigments; /* in written order; the last is evaluated first */
	struct colour emission;    /* rgb used; default 1 */
	struct xform *trans;       /* sky -> world; NULL = identity; applied to the
				    * ray direction as a point (POV-Ray) */
};

enum fog_type { FOG_CONSTANT = 1, FOG_GROUND = 2 };

struct fog {
	struct src_loc loc;
	int type;              /* enum fog_type; 1 by default */
	double distance;       /* 0: the fog has no effect */
	struct colour colour;  /* rgbft, default black */
	double offset, alt;    /* ground fog: fog_offset 0, fog_alt 0 */
	vec3 up;               /* unit, after the fog's transforms; default y */
	bool has_turb;         /* turbulence, octaves, omega or lambda given */
	vec3 turbulence;
	int octaves;
	double omega, lambda;
	double turb_depth;     /* 0.5 */
};

/* ---- the scene --------------------------------------------------------- */

enum gamma_mode {
	GAMMA_NONE,     /* no #version 3.7 and no assumed_gamma: linear output */
	GAMMA_ASSUMED,  /* assumed_gamma given: output encoded */
	GAMMA_IMPLIED   /* #version 3.7 without assumed_gamma: working gamma 1 */
};

struct scene {
	void *arena;        /* owns everything below */
	int version;        /* effective language version * 100: 362 when absent */
	bool version_given;
	enum gamma_mode gamma_mode;
	double assumed_gamma; /* working gamma; 1 when implied */

	struct camera camera;
	bool has_camera;
	struct colour background; /* default rgbft <0,0,0,0,1> */
	bool has_background;
	struct colour ambient_light; /* rgb 1 */
	int max_trace_level;     /* 5 */
	double adc_bailout;      /* 1/255 */
	vec3 irid_wavelength;    /* <0.70,0.52,0.48> */

	size_t nobjects;
	struct scene_object **objects;  /* top-level objects in file order */
	size_t nlights;
	struct light **lights;

	struct texture *default_texture; /* for objects without any texture */

	int number_of_waves;           /* global_settings number_of_waves (the wave
					* sources of ripples and waves); 0: 10 */
	int noise_generator;           /* global_settings noise_generator 1..3;
					* 0: POV-Ray's default (2; 1 before 3.5) */
	struct sky_sphere *sky_sphere; /* NULL when none (the last one written wins) */
	size_t nfogs;
	struct fog *fogs;              /* in written order */

	/* file table for src_loc.file */
	size_t nfiles;
	char **files;
};

/* Defaults used by the front end and by tests that build scenes by hand. */
struct finish finish_default(void);
struct interior interior_default(void);

/* An empty scene with POV-Ray's defaults and its own arena. */
struct scene *scene_new(void);
void scene_free(struct scene *s);
/* Arena allocation, zero-filled; aborts through the out-of-memory path. */
void *scene_alloc(struct scene *s, size_t size);

/* POV-Ray's default camera (POVRAY_FACTS 1.1). */
void scene_camera_default(struct camera *cam);

/* Apply POV-Ray's fixed camera-modifier order (POVRAY_FACTS 1.2) to the raw
 * values the parser stored in cam.  Returns false (with *why set) when the
 * camera is degenerate relative to the scene's scale. */
bool scene_camera_finish(struct camera *cam, const char **why);

#endif
