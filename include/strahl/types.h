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
	PAT_AVERAGE,  /* the weighted mean of its map's entries (values are weights) */
	PAT_COUNT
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
		   NRM_QUILTED };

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

struct texture; /* the scene graph's (strahl/scene.h) */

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
