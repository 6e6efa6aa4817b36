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
	PAT_COUNT
};

/* the fractal of PAT_MANDEL */
enum fractal_kind { FRAC_MANDEL, FRAC_JULIA, FRAC_MAGNET1M, FRAC_MAGNET1J, FRAC_MAGNET2M, FRAC_MAGNET2J };

struct pigment; /* the scene graph's (strahl/scene.h) */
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
};

/* global_settings { radiosity { } }: POV-Ray 3.7's settings and defaults */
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
};

/* height_field: POV-Ray's grid of heights, 0..65535, row z = 0 the
 * image's bottom row, in the object space <0,0,0>..<1,1,1> scaled from
 * the grid space <0..w-1, 0..65536, 0..h-1> (render/hfield.c). */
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
	CAM_CYLINDER1, CAM_CYLINDER2, CAM_CYLINDER3, CAM_CYLINDER4
};

enum fog_type { FOG_CONSTANT = 1, FOG_GROUND = 2 };

enum gamma_mode {
	GAMMA_NONE,     /* no #version 3.7 and no assumed_gamma: linear output */
	GAMMA_ASSUMED,  /* assumed_gamma given: output encoded */
	GAMMA_IMPLIED   /* #version 3.7 without assumed_gamma: working gamma 1 */
};

#endif
