/* types.h - plain data types shared by the scene graph (strahl/scene.h) and
 * the render form (src/lower/rform.h): enums, colours, finishes, interiors,
 * mesh and blob data.  No functions, nothing of either side's structure:
 * the tracer may include this file, never scene.h. */
#ifndef STRAHL_TYPES_H
#define STRAHL_TYPES_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "math/vec.h"
#include "math/xform.h"

struct colour {
	double r, g, b, f, t;
};

/* ---- patterns ---------------------------------------------------------- */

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
	/* the patterns of struct pat_params (pigment->pp) */
	PAT_BRICK,    /* a list pattern: 0 mortar, 1 brick */
	PAT_CELLS,
	PAT_MANDEL,   /* mandel, julia and magnet: pp->fractal */
	PAT_WAVES,
	PAT_RIPPLES,
	PAT_BUMPS,
	PAT_DENTS,
	PAT_QUILTED,  /* pp->control0, control1 */
	PAT_PIGMENT,  /* pigment_pattern: the sub-pigment's grey */
	PAT_AVERAGE,  /* the weighted mean of its map's entries (values are weights) */
	PAT_FUNCTION, /* function { }: pp->fn at the pattern-space point */
	PAT_IMAGE,    /* image_map: the colour of pp->image (no map) */
	PAT_IMAGE_PATTERN, /* image_pattern: the value of pp->image */
	PAT_MATERIAL, /* material_map: pp->image's palette index (or red * 255)
	               * picks a texture_map entry */
	PAT_DENSITY_FILE, /* density_file df3: pp->df3's voxels (render/df3.h) */
	/* the patterns of the hit (h-patterns): they read the surface normal */
	PAT_SLOPE,    /* slope { }: pp->slope */
	PAT_OBJECT,   /* object { OBJECT A, B }: 1 inside pp->object, 0 outside */
	PAT_UV,       /* uv_mapping BODY: pp->sub (BODY) at the hit's <u, v, 0> */
	PAT_AOI,      /* aoi: the angle between the ray and the surface normal */
	PAT_COUNT
};

/* the fractal of PAT_MANDEL */
enum fractal_kind { FRAC_MANDEL, FRAC_JULIA, FRAC_MAGNET1M, FRAC_MAGNET1J, FRAC_MAGNET2M, FRAC_MAGNET2J };

struct pigment; /* the scene graph's (strahl/scene.h) */
struct scene_object; /* the scene graph's (strahl/scene.h) */
struct fn_code; /* a compiled function (src/math/fnvm.h) */

/* ---- images (image_map, bump_map, image_pattern, height_field) --------- */

/* An image file as read at compile time: colours in the working space (or
 * the file's values where POV-Ray does no gamma correction), top row
 * first.  Shared by every use of the file, never changed. */
struct image_data {
	int width, height;
	bool grey;             /* a grey file (height_field's rule) */
	bool deep;             /* more than 8 bits a channel */
	bool has_alpha;
	float *px;             /* width*height*4: r g b alpha */
	/* a palette image (GIF, paletted PNG): its indices and palette
	 * (r g b alpha); NULL when it has none */
	uint8_t *index;
	int npal;
	float *pal;
};

/* POV-Ray's use_index / use_color / use_alpha */
enum image_use { IMG_USE_INDEX, IMG_USE_COLOUR, IMG_USE_ALPHA };

/* One use of an image: image_map { }, bump_map { }, image_pattern { }
 * (POV-Ray 3.7's defaults in brackets). */
struct image_map {
	const struct image_data *img;
	/* a palette image: its palette as r g b filter transmit, with this
	 * use's filter and transmit (npal entries); NULL otherwise */
	const float *pal5;
	int map_type;          /* 0 planar, 1 spherical, 2 cylindrical, 5 torus [0] */
	int interpolate;       /* 0 none, 2 bilinear, 3 bicubic, 4 normalized distance [0] */
	bool once;
	enum image_use use;
	double width, height;  /* the image's size times repeat */
	double off_u, off_v;   /* offset, in pixels (negated) */
	double all_filter, all_transmit; /* filter all, transmit all [0] */
};

/* density_file df3 "name": the voxels as the file holds them (8, 16 or 32
 * bits, big-endian, x fastest), each over its largest value */
struct df3_data {
	const char *name;      /* as written */
	size_t sx, sy, sz;
	int bytes;             /* 1, 2 or 4 */
	const uint32_t *v;
};

/* The parameters of the patterns that have more than a keyword (POV-Ray
 * 3.7's defaults in brackets); shared, never changed once parsed. */
struct pat_params {
	vec3 brick_size;       /* <8, 3, 4.5> */
	double mortar;         /* 0.5, stored as POV-Ray keeps it: float(m - 2e-10) */
	enum fractal_kind fractal;
	int iterations;        /* >= 1 */
	int exponent;          /* mandel, julia: 2..33 */
	double cu, cv;         /* julia and magnet julia: the complex parameter */
	int ext_type, int_type; /* exterior (1) 0..8, interior (0) 0..6 */
	double ext_factor, int_factor; /* 1, 1 */
	double control0, control1;     /* quilted: 1, 1 (single precision) */
	const struct pigment *sub;     /* pigment_pattern */
	double facets_size, facets_coords, facets_metric; /* facets: 0.1, 0, 2 */
	const struct fn_code *fn;      /* function { } (src/math/fnvm.h) */
	const struct image_map *image; /* image_map, image_pattern, bump_map */
	const struct df3_data *df3;    /* density_file */
	int df3_interp;                /* density_file interpolate: 0 none, 1 trilinear, 2 tricubic [0] */
	const struct slope_params *slope; /* slope (h-patterns) */
	const struct scene_object *object; /* the object pattern's object (h-patterns) */
};

/* slope { [point_at] <dir> [, lo, hi] [altitude <dir> [, lo, hi]] }, as
 * POV-Ray 3.7 keeps it: the directions unit (world space), lengths as
 * weights summing to 1, each range as its low end and its width (0: none) */
struct slope_params {
	vec3 dir, alt;
	double slope_len, alt_len;
	double slope_lo, slope_w, alt_lo, alt_w;
	bool point_at;         /* dir is a point (centred world once lowered) */
};

/* warp { } (POV-Ray 3.7's warps, applied newest first) */
enum warp_kind { WARP_REPEAT, WARP_BLACK_HOLE, WARP_TURBULENCE, WARP_CYLINDRICAL, WARP_SPHERICAL,
		 WARP_TOROIDAL, WARP_PLANAR, WARP_CUBIC };

struct pat_warp {
	enum warp_kind kind;
	/* the pattern's transforms written before the warp: pattern space ->
	 * the warp's space; NULL = identity */
	const struct xform *space;
	vec3 v;          /* repeat: offset; black_hole: centre; turbulence: the amount */
	vec3 flip;       /* repeat: 1 or -1 per axis */
	vec3 bh_repeat, bh_turb; /* black_hole repeat and turbulence (0: none) */
	int axis;        /* repeat: 0..2 */
	float width;     /* repeat */
	double radius, strength, falloff; /* black_hole: 1, 1, 2 */
	bool inverse, has_repeat, has_turb;
	int bh_type;     /* black_hole type: 0 moves points, others do not */
	int octaves;     /* turbulence: 6 */
	float omega, lambda; /* turbulence: 0.5, 2 */
	vec3 orientation; /* cylindrical, spherical, toroidal, planar: <0,0,1> */
	double dist_exp, major_radius, offset; /* 0, 1 (toroidal), planar offset 0 */
};

enum wave_kind { WAVE_RAMP, WAVE_SINE, WAVE_TRIANGLE, WAVE_SCALLOP, WAVE_CUBIC, WAVE_POLY };

/* ---- finish, interior, normals ----------------------------------------- */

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
	/* subsurface { translucency C anisotropy C } (POV-Ray 3.7's subsurface
	 * light transport, render/subsurface.h): sss when written; the
	 * translucency (rgb, in mm: 1 / the reduced scattering coefficient)
	 * and the anisotropy (read, unused, as in POV-Ray 3.7) */
	bool sss;
	double sss_translucency[3];
	double sss_anisotropy[3];
};

struct interior {
	double ior;           /* 1 (0 written becomes the atmosphere's 1.0) */
	double fade_distance; /* 0 */
	double fade_power;    /* 0 */
	struct colour fade_colour; /* black */
	double caustics;
	double dispersion;    /* 1 */
	/* media { } in it (strahl/scene.h struct media_list) and the tracer's
	 * records of them (lower/rform.h, set by lowering): NULL when none */
	const struct media_list *media;
	const struct rmedia_list *rmedia;
	/* optics: dispersion_samples (7); whether an ior was written: POV-Ray
	 * drops the dispersion of an interior without one (lowering does) */
	int dispersion_samples;
	bool ior_given;
};

/* normal { ... }: a perturbation of the shading normal (POV-Ray's
 * Perturb_Normal).  bumps, dents, wrinkles, ripples and waves have their own
 * formulas; any other pattern (NRM_PATTERN) bends the normal along the
 * numerical gradient of its value. */
enum normal_kind { NRM_BUMPS, NRM_DENTS, NRM_WRINKLES, NRM_RIPPLES, NRM_WAVES, NRM_PATTERN,
		   NRM_AVERAGE, /* the weighted mean of its normal_map's entries */
		   NRM_QUILTED,
		   NRM_FACETS, /* pat.pp: facets_size, facets_coords, facets_metric */
		   NRM_BUMP_MAP /* pat.pp->image: POV-Ray's bump_map */ };

/* one slope_map entry of a normal (struct normal) */
struct slope_entry {
	double value, height, slope;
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
	SHAPE_PRISM,    /* prism, lathe, sor: a 2-D spline swept or turned */
	SHAPE_LATHE,    /* (strahl/scene.h struct scene_spline, render/shape_spline.h) */
	SHAPE_SOR,
	SHAPE_BICUBIC,  /* bicubic_patch: lowered to a mesh of its subdivision */
	SHAPE_ISOSURFACE, /* function { } < threshold inside its container (struct iso_params) */
	SHAPE_HFIELD,   /* height_field from an image (struct hfield_data) */
	SHAPE_OVUS,     /* ovus { bottom, top }: two spheres joined by a spindle (render/ovus.h) */
	SHAPE_SWEEP,    /* sphere_sweep: the union of a sphere moved along a spline (struct scene_sweep) */
	SHAPE_JULIA,    /* julia_fractal: a 3-D slice of a 4-D julia set (struct julia_params) */
	SHAPE_PARAMETRIC, /* parametric { }: <x, y, z>(u, v) (struct param_params) */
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
	OBJ_NO_RADIOSITY = 1u << 9,  /* invisible to radiosity's sample rays */
	OBJ_HOLLOW_SET = 1u << 10,   /* hollow written on the object itself */
	OBJ_UV = 1u << 11,           /* h-patterns: uv_mapping: its textures are seen
	                              * at the hit's <u, v, 0> and do not move */
	/* photons { } of an object (front/photons.c), pushed down to a CSG's
	 * members as POV-Ray does; the photon target's number (1 + its index
	 * in struct rphotons, 0: none) in the bits from OBJ_PH_ID_SHIFT */
	OBJ_PH_TARGET = 1u << 13,
	OBJ_PH_RFR_ON = 1u << 14,
	OBJ_PH_RFR_OFF = 1u << 15,
	OBJ_PH_RFL_ON = 1u << 16,
	OBJ_PH_RFL_OFF = 1u << 17,
	OBJ_PH_PASS = 1u << 18,      /* pass_through */
	OBJ_PH_NO_COLLECT = 1u << 19, /* collect off */
};

#define OBJ_PH_ID_SHIFT 20
#define OBJ_PH_ID_MAX 4095u
#define OBJ_PH_ALL (OBJ_PH_TARGET | OBJ_PH_RFR_ON | OBJ_PH_RFR_OFF | OBJ_PH_RFL_ON | OBJ_PH_RFL_OFF | \
		    OBJ_PH_PASS | OBJ_PH_NO_COLLECT | (OBJ_PH_ID_MAX << OBJ_PH_ID_SHIFT))

/* global_settings { photons { } }: POV-Ray 3.7's settings and defaults
 * (front/photons.c), on when the block is there */
struct photon_settings {
	bool on;
	double spacing;          /* 1: surface separation (count: estimated from it) */
	int count;               /* 0: spacing given */
	int gather_min, gather_max; /* 20, 100 */
	double jitter;           /* 0.4 */
	int max_trace_level;     /* -1: the scene's */
	double adc_bailout;      /* -1: the scene's */
	double autostop;         /* 0.5 */
	double expand_tol;       /* expand_thresholds 0.2, 35 */
	int expand_min;
	double radius, radius_mult; /* radius: -1 (estimated), 1 */
	/* photons in media (media N, F; radius's third and fourth values) */
	int media_steps;         /* 0: none in media */
	double media_factor;     /* 1 */
	double media_radius, media_radius_mult; /* -1 (estimated), 1 */
};

/* global_settings { radiosity { } }: POV-Ray 3.7's settings and defaults */
/* subsurface light transport (render/subsurface.h): global_settings
 * mm_per_unit (10) and subsurface { samples D, S } (on when written;
 * 50, 50) */
struct sss_settings {
	bool on;
	double mm_per_unit;
	int samples_diffuse, samples_single;
};

struct rad_settings {
	bool on;
	double brightness;       /* 1 */
	int count;               /* 35 */
	int pool;                /* count's second value: 1600 directions */
	double error_bound;      /* 1.8 */
	double gray_threshold;   /* 0 */
	double low_error_factor; /* 0.5 */
	double minimum_reuse;    /* 0.015 */
	double maximum_reuse;    /* 0.2 */
	int nearest_count;       /* 5 */
	int recursion_limit;     /* 2 */
	double max_sample;       /* -1: none */
	double adc_bailout;      /* 0.01 */
	bool normal;             /* off */
	bool always_sample;      /* off */
	double pretrace_start, pretrace_end; /* 0.08, 0.04 */
	double importance;       /* #default { radiosity { importance } }: 1 */
	bool any_importance;     /* some object's importance is below 1 */
};

struct texture; /* the scene graph's (strahl/scene.h) */

/* isosurface { }: POV-Ray 3.7's parameters, defaults in brackets; the
 * scene graph and the render form share it */
#define ISO_MAX_TRACE 10   /* all_intersections */
struct iso_params {
	const struct fn_code *fn;  /* of x, y, z (src/math/fnvm.h) */
	bool sphere;               /* contained_by sphere [box] */
	vec3 lo, hi;               /* the box [<-1,-1,-1>, <1,1,1>] */
	vec3 centre;               /* the sphere */
	double radius;
	double threshold;          /* [0] */
	double accuracy;           /* [0.001] */
	double max_gradient;       /* [1.1] */
	bool eval;                 /* evaluate p0, p1, p2 */
	double ev[3];
	bool closed;               /* [true]; open: false */
	int max_trace;             /* [1]; all_intersections: ISO_MAX_TRACE */
	int noise_gen;             /* global_settings noise_generator, for the function's noise */
	double *found;             /* the steepest slope the root search met (renders raise it) */
	const void *owner;         /* the scene object it was read for: copies (object { Name })
	                            * share it, and as in POV-Ray only the original warns */
};

/* parametric { }: POV-Ray 3.7's parameters, defaults in brackets; the
 * scene graph and the render form share it.  The precomputed bounds (of
 * x, y, z as pre_flags 1, 2, 4 say) are POV-Ray's binary tree over the
 * (u, v) rectangle: node k's halves are 2k and 2k+1, 1 .. 2^pre_depth - 1. */
struct param_params {
	const struct fn_code *fn[3]; /* x, y, z of (u, v) (src/math/fnvm.h) */
	double umin, vmin, umax, vmax;
	bool sphere;               /* contained_by sphere [box] */
	vec3 lo, hi;               /* the box [<-1,-1,-1>, <1,1,1>] */
	vec3 centre;               /* the sphere */
	double radius;
	double accuracy;           /* [0.001] */
	double max_gradient;       /* [1] */
	int pre_depth, pre_flags;  /* precompute [none] */
	const double *pre_lo[3], *pre_hi[3];
	int noise_gen;             /* global_settings noise_generator, for the functions' noise */
};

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
	/* h-patterns: uv_vectors (u, v in x, y; nuv == 0: every uv is 0, 0)
	 * and per triangle its three uv indices (uvi, 3 a triangle; NULL: the
	 * vertex indices, or index 0 when nuv == 1) */
	size_t nuv;
	vec3 *uv;
	int32_t *uvi;
};

/* height_field: POV-Ray's grid of heights, 0..65535, row z = 0 the
 * image's bottom row, in the object space <0,0,0>..<1,1,1> scaled from
 * the grid space <0..w-1, 0..65536, 0..h-1> (render/hfield.c). */
/* julia_fractal { }: POV-Ray 3.7's parameters, defaults in brackets; the
 * scene graph and the render form share it (render/julia.h) */
enum julia_algebra { JULIA_QUATERNION, JULIA_HYPERCOMPLEX };
enum julia_func {
	JF_SQR, JF_CUBE, JF_RECIPROCAL, /* [sqr] */
	/* hypercomplex only: the complex function on each duplex part */
	JF_EXP, JF_LN, JF_SIN, JF_ASIN, JF_COS, JF_ACOS, JF_TAN, JF_ATAN,
	JF_SINH, JF_ASINH, JF_COSH, JF_ACOSH, JF_TANH, JF_ATANH, JF_PWR
};
#define JULIA_MAX_ITERATION 100000 /* strahl's limit of max_iteration */
struct julia_params {
	double c[4];            /* the julia parameter <x, y, z, t> */
	enum julia_algebra algebra; /* [quaternion] */
	enum julia_func func;   /* [sqr] */
	double pwr[2];          /* pwr(x, y): the complex exponent */
	int iter;               /* max_iteration [20], at least 1 */
	double step;            /* 1 / precision [1/20], precision at least 1 */
	double slice[4];        /* unit, slice[3] != 0 [<0, 0, 0, 1>] */
	double slice_d;         /* the slice's distance [0] */
	/* set by lowering: the bounding sphere's radius and the escape bound */
	double radius, exit2;
};

struct hfield_data {
	int w, h;              /* grid points: the image's width and height */
	uint16_t *y;           /* h rows of w heights */
	double water;          /* water_level times 65536 */
	bool smooth;
	float *normals;        /* smooth: (h)*(w)*3 vertex normals, grid space */
	uint16_t min_y, max_y;
};

/* blob { threshold T  sphere { a, r, s }  cylinder { a, b, r, s } ... }: each
 * component adds s (1 - d^2/r^2)^2 within r of its centre or segment,
 * measured in its own frame (xf: component -> blob, NULL = none).  The scene
 * graph holds them (struct scene_blob) and the render form points at them. */
struct blob_comp {
	bool cylinder;
	vec3 a, b;                /* sphere: centre a; cylinder: a to b */
	double radius, strength;
	struct xform *xf;
};

/* text { ttf ... }: glyph outlines (read by front/font.c). */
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

/* ---- lights, camera, fog, gamma ------------------------------------------ */

enum light_kind { LIGHT_POINT, LIGHT_SPOT, LIGHT_CYLINDER, LIGHT_PARALLEL_POINT };

enum camera_kind {
	CAM_PERSPECTIVE, CAM_ORTHOGRAPHIC,
	/* POV-Ray's other projections (POVRAY_FACTS: tracepixel.cpp
	 * CreateCameraRay); angle is theirs as written, never folded into
	 * the direction */
	CAM_FISHEYE, CAM_ULTRA_WIDE_ANGLE, CAM_OMNIMAX, CAM_PANORAMIC, CAM_SPHERICAL,
	CAM_CYLINDER1, CAM_CYLINDER2, CAM_CYLINDER3, CAM_CYLINDER4,
	CAM_MESH  /* mesh_camera: rays from the faces of meshes (struct camera mc_*) */
};

enum fog_type { FOG_CONSTANT = 1, FOG_GROUND = 2 };

enum gamma_mode {
	GAMMA_NONE,     /* no #version 3.7 and no assumed_gamma: linear output */
	GAMMA_ASSUMED,  /* assumed_gamma given: output encoded */
	GAMMA_IMPLIED   /* #version 3.7 without assumed_gamma: working gamma 1 */
};

#endif
