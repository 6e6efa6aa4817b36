/* rform.h - the render form: a scene flattened for tracing, all the tracer
 * reads (it includes nothing of the scene graph: only util, math and the
 * plain types of strahl/types.h).
 *
 * Lowering (lower.c, include/strahl/lower.h) turns the scene graph into this form:
 *  - the world is re-centred on the camera: every position is stored
 *    relative to the camera location, so precision does not depend on how
 *    far the scene is from the origin;
 *  - transforms are composed with that shift and folded into the shape
 *    parameters where this is exact (spheres, boxes, planes, discs,
 *    cylinders, cones, triangles, polygons); other objects keep a
 *    translation (xk 1) or a full matrix with its inverse (xk 2);
 *  - textures are resolved per leaf, pigments carry their centred-world to
 *    pattern-space matrix;
 *  - finite top-level objects go into a BVH, unbounded ones into a list.
 */
#ifndef STRAHL_LOWER_RFORM_H
#define STRAHL_LOWER_RFORM_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "lower/bvh.h"
#include "lower/rform_mesh.h"
#include "strahl/types.h"

/* What a lowered scene uses (struct rform's features, the render stats). */
enum render_feature {
	FEAT_TRANSFORMS = 1u << 0,
	FEAT_SHADOWS = 1u << 1,
	FEAT_REFLECTION = 1u << 2,
	FEAT_TRANSPARENCY = 1u << 3,
	FEAT_REFRACTION = 1u << 4,
	FEAT_CSG = 1u << 5,
	FEAT_AREA_LIGHTS = 1u << 6,
	FEAT_SPOTLIGHTS = 1u << 7,
	FEAT_PATTERNS = 1u << 8,
	FEAT_HIGHLIGHTS = 1u << 9,
	FEAT_FADE = 1u << 10,
	FEAT_NOISE = 1u << 11, /* patterns, normal perturbation or fog: POV-Ray's noise tables */
};

struct rpig;

struct rmap_entry {
	double value;
	struct colour colour;
	struct rpig *pig; /* NULL: use colour */
};

/* A PAT_SOLID pigment is allocated RPIG_SIZE_SOLID bytes: kind and colour
 * only. */
struct rpig {
	enum pattern_kind kind;
	struct colour colour;
	bool has_xf;
	double inv[4][3]; /* centred world -> pattern space */
	vec3 vector;
	double frequency, phase, exponent;
	enum wave_kind wave;
	size_t nmap;
	struct rmap_entry *map;
	/* turbulence (scene.h struct pigment) and the noise generator (1..3,
	 * the scene's default already resolved) */
	bool has_turb;
	vec3 turbulence;
	int octaves;
	double omega, lambda, agate_turb;
	int noise_gen;
	double arms; /* spirals */
	vec3 crackle_form;
	double crackle_metric, crackle_offset;
	bool crackle_solid;
	/* the patterns of strahl/types.h struct pat_params, the warps (in
	 * written order), pigment_pattern's pigment (in this pattern's space)
	 * and the wave sources of waves and ripples */
	const struct pat_params *pp;
	size_t nwarps;
	const struct pat_warp *warps;
	const struct rpig *sub;
	int nwaves;
	bool map_pigs; /* some map entry is a pigment */
	/* h-patterns: the object pattern's object, in this pattern's space */
	const struct robj *obj;
};

#define RPIG_SIZE_SOLID offsetof(struct rpig, has_xf)

/* A layer's normal perturbation (scene.h struct normal), see render/normal.h.
 * pat carries the normal's transform and turbulence (and, for NRM_PATTERN,
 * the pattern); raw is the same pattern without them, for the gradient's
 * samples around the warped point. */
/* POV-Ray's number_of_waves default: the wave sources of ripples and waves;
 * global_settings number_of_waves may ask for up to NORMAL_MAX_WAVES. */
#define NORMAL_NWAVES 10
#define NORMAL_MAX_WAVES 1000

struct rnormal {
	enum normal_kind kind;
	const struct rpig *pat;
	const struct rpig *raw;   /* NRM_PATTERN only */
	size_t nslope;            /* slope_map (scene.h struct normal) */
	const struct slope_entry *slope; /* strahl/types.h */
	size_t nmap;              /* normal_map: entries in this normal's space */
	struct rnmap { double value; const struct rnormal *n; } *map;
	double amount, delta;
	int nwaves;               /* ripples, waves: the scene's number_of_waves */
	double control0, control1; /* quilted */
	bool no_bump_scale;
	bool has_lin;
	double lin[3][3];         /* linear part of normal space -> world */
};

struct rlayer {
	struct rpig *pig;
	const struct finish *fin;
	const struct rnormal *nrm; /* NULL: no perturbation */
};

struct rtex;

/* one entry of a patterned texture: value (a weight for PAT_AVERAGE) */
struct rtmap {
	double value;
	const struct rtex *tex;
};

/* A patterned texture (render/texture.h blends its entries: every entry
 * lit on its own and the results weighted, as POV-Ray does). */
struct rtex_pattern {
	const struct rpig *pig; /* the pattern; its map is unused */
	size_t nmap;
	const struct rtmap *map;
	/* the pattern's turbulence moves the point its entries see (POV-Ray
	 * evaluates them at the warped point): fwd is the linear part of
	 * pattern space -> centred world, which takes the shift back */
	bool shift;
	double fwd[4][3];
	/* h-patterns: the pattern has warps: its entries see fwd of the warped
	 * point (fwd then the whole pattern space -> centred world) */
	bool warp;
};

/* A texture: its layers, or (pat != NULL, n == 0) a patterned texture;
 * opaque and has_normal then hold for every entry / some entry. */
struct rtex {
	size_t n;
	struct rlayer *layers; /* &one when n == 1 */
	struct rlayer one;
	bool opaque; /* every layer is a solid colour with f = t = 0 */
	bool has_normal; /* some layer has a normal perturbation */
	const struct rtex_pattern *pat; /* NULL: a plain (layered) texture */
};

/* How an object's own coordinates relate to the centred world. */
enum xf_kind { XK_NONE, XK_TRANSLATE, XK_MATRIX };

/* A blob (render/blob.h): its components are the scene's (strahl/types.h). */
struct blob_data {
	double threshold;
	size_t n;
	const struct blob_comp *c;
};

/* A text object (render/text.h): the glyph outlines are the scene's
 * (strahl/types.h), extruded from z = 0 to thickness. */
struct rtext {
	double thickness;
	size_t nglyphs;
	const struct text_glyph *g;
};

/* An ovus (render/ovus.h): the bottom sphere (radius B at the origin) below
 * y = bv, the top sphere (radius T at <0, B, 0>) above y = tv, and between
 * them the spindle surface (sqrt(x^2 + z^2) + h)^2 + (y - v)^2 = c^2. */
struct rovus {
	double B, T, c, v, h, bv, tv;
};

/* A sphere_sweep (render/sweep.h): nseg segments, each a polynomial of
 * degree deg (1 or 3) in u in [0, 1]: coef[k] = {x, y, z, r} of u^k (the
 * centre and the radius), and the bounding sphere of the segment's
 * spheres (centre, radius) for skipping it. */
struct rsweep_seg {
	double coef[4][4];
	double bound[4];
};
struct rsweep {
	size_t nseg;
	int deg;
	const struct rsweep_seg *seg;
};

/* mesh_camera (render/meshcam.h): each mesh's faces (POV-Ray's: degenerate
 * ones dropped) as object-space centroids and unit normals, and the mesh's
 * transform; the camera's rays per pixel, distribution, the offset along
 * the normal (the location's z) and whether the rays turn back (the
 * direction's z below 0). */
struct rmeshcam_mesh {
	size_t nfaces;
	const vec3 *c, *n;
	struct xform xf;       /* object -> centred world */
};
struct rmeshcam {
	int rays, dist;
	double offset;
	bool flip;
	size_t nmesh, total;   /* total: the faces of all meshes */
	const struct rmeshcam_mesh *m;
	const size_t *end;     /* end[i]: the faces of meshes 0..i */
};

struct robj {
	enum shape_kind kind;
	unsigned flags;       /* enum object_flag, CSG flags already pushed down */
	enum xf_kind xk;
	vec3 off;             /* XK_TRANSLATE: P_obj = P - off */
	const struct rtex *tex, *itex;
	const struct interior *interior;
	const void *ikey;     /* identity of the interior for the IOR stack */
	bool bounded;
	vec3 lo, hi;          /* centred-world bounds */
	double mag;           /* magnitude of the coordinates, for error bounds */
	uint32_t rank;        /* top-level objects: which wins a tie (lower first) */
	float importance;     /* radiosity { importance }: 0 = rform.rad's default */
	/* optics: light_group: lit by the lights of group lgroup and, unless
	 * lg_noglobal, by the global lights (struct rlight's lgroup 0) */
	uint32_t lgroup;
	bool lg_noglobal;
	union {
		struct { vec3 c; double r; } sphere;
		struct { vec3 lo, hi; } box;
		struct { vec3 n; double d; } plane;
		struct { vec3 base, axis; double len, r0, r1; } cyl; /* cylinder and cone; axis unit */
		struct { vec3 c, n; double r2, h2; } disc;
		struct { double R, r; } torus;
		struct { vec3 p[3]; vec3 ng; const vec3 *n; } tri; /* n: 3 vertex normals, smooth only */
		struct { vec3 n; double d; int ax0, ax1; size_t np; double *xy; } poly;
		struct { int order; const double *coef; } psurf; /* SHAPE_POLY (render/poly.h) */
		const struct blob_data *blob;                    /* SHAPE_BLOB (render/blob.h) */
		struct rtext text;                               /* SHAPE_TEXT (render/text.h) */
		const struct rspline *spline;   /* SHAPE_PRISM, _LATHE, _SOR (lower/rform_spline.h) */
		struct { double e, n; } superell;                /* SHAPE_SUPERELLIPSOID */
		struct rovus ovus;                               /* SHAPE_OVUS (render/ovus.h) */
		const struct rsweep *sweep;                      /* SHAPE_SWEEP (render/sweep.h) */
		const struct iso_params *iso;                    /* SHAPE_ISOSURFACE (render/isosurface.h) */
		const struct julia_params *julia;                /* SHAPE_JULIA (render/julia.h) */
		const struct hfield_data *hfield;                /* SHAPE_HFIELD (render/hfield.h) */
		const struct param_params *param;                /* SHAPE_PARAMETRIC (render/parametric.h) */
		/* m4: lower/rform_mesh.h; tex: per triangle, NULL when all are o->tex */
		struct { const struct mesh_data *m; const struct mesh4 *m4; const struct rtex **tex; } mesh;
		struct { size_t n; struct robj **child; } csg;
	} g;
	/* XK_MATRIX: object -> centred world.  Last, and present only for
	 * XK_MATRIX objects: the others are allocated ROBJ_SIZE_NO_XF bytes,
	 * and spheres, boxes and planes only the bytes up to their own member
	 * of g, so never copy a struct robj by value. */
	struct xform xf;
};

#define ROBJ_SIZE_NO_XF offsetof(struct robj, xf)

/* One primitive as the traversal reads it: the BVH's items in leaf order
 * (and the unbounded objects in list order), each with its geometry inline
 * when it is a plain sphere or plane, so that a leaf test reads one
 * contiguous record and no struct robj.
 *
 * RPRIM_CSPHERE, a compact sphere (lower_compact.c): a plain top-level
 * sphere of a big scene has no struct robj of its own.  Its record holds
 * its centre, radius, the colour of its solid pigment (filter and transmit
 * 0), its rank and its class (rform.cs_cls: the object record and texture
 * all such spheres share, with no flag that skips a ray); the tracer
 * builds the struct robj of a hit one (struct rcs_mat, trace.h) from the
 * two, field for field what lowering would have made. */
enum rprim_kind { RPRIM_OBJ, RPRIM_SPHERE, RPRIM_PLANE, RPRIM_CSPHERE };

struct rprim {
	vec3 c;               /* sphere centre; plane normal */
	double r;             /* sphere radius; plane d (n.P = d) */
	union {
		struct {
			const struct robj *o; /* the object (its texture, interior ...) */
			uint32_t flags;       /* o->flags */
		} x;                          /* RPRIM_OBJ, _SPHERE, _PLANE */
		double rgb[3];                /* RPRIM_CSPHERE: its pigment's colour */
	} u;
	uint32_t rank;        /* RPRIM_CSPHERE: its rank (struct robj's) */
	uint32_t kind : 8;    /* enum rprim_kind */
	uint32_t cls : 24;    /* RPRIM_CSPHERE: its class, rform.cs_cls[cls] */
};

/* What the compact spheres of one class share: their object record
 * (g, lo, hi, mag, rank, tex and ikey are each sphere's own) and texture
 * (one layer, a solid pigment: the colour is each sphere's). */
struct rcs_class {
	struct robj o;
	struct rtex tex;
};

/* The most classes (rprim.cls); past them spheres keep their robj. */
#define RCS_MAX_CLASSES ((1u << 24) - 1)

struct rlight {
	vec3 pos;            /* centred */
	vec3 dir;            /* spot/cylinder/parallel axis: unit, from light to point_at */
	struct colour colour;
	double cos_radius, cos_falloff;
	bool area;           /* an area light with more than one sample */
	vec3 axis1, axis2;
	/* the rest as the scene's light (strahl/scene.h struct light) */
	enum light_kind kind;
	bool parallel, shadowless;
	double tightness, fade_distance, fade_power;
	int size1, size2, adaptive;
	bool jitter, circular, orient;
	bool media_interaction, media_attenuation;
	uint32_t lgroup;     /* optics: its light_group (0: a global light) */
	const struct robj *proj; /* optics: projected_through's object (NULL: none) */
	/* photons (struct light's photons { }) */
	unsigned ph_flags;   /* OBJ_PH_RFR_ON ... OBJ_PH_RFL_OFF */
	bool ph_area;        /* photons { area_light } */
};

/* ---- photons (lower/lower_photons.c, render/photons.h) ---- */
/* A photon target: a top-level object (or a member of a CSG that is not
 * one) with photons { target }, its members carrying its number in their
 * flags (OBJ_PH_ID_SHIFT); POV-Ray shoots at the sphere around its box. */
struct rph_target {
	unsigned id;          /* 1 + its index */
	unsigned flags;       /* its own OBJ_PH_* flags */
	double density;       /* target's spacing multiplier */
	vec3 lo, hi;          /* centred-world bounds (huge when unbounded) */
};

struct rphotons {
	struct photon_settings set; /* trace level and bailout resolved */
	size_t ntargets;
	struct rph_target *targets; /* in POV-Ray's search order */
};

/* A fog (strahl/scene.h struct fog) with its noise generator resolved. */
/* POV-Ray's depth of a ray that hits nothing (BOUND_HUGE): the least
 * rform.fog_miss_depth */
#define FOG_MISS_DEPTH 2.0e10

struct rfog {
	int type;              /* enum fog_type */
	double distance;
	struct colour colour;
	double offset, alt;
	vec3 up;
	bool has_turb;
	vec3 turbulence;
	int octaves;
	double omega, lambda;
	double turb_depth;
	int noise_gen;         /* 1..3 */
};

/* A rainbow (strahl/scene.h struct rainbow): its colour map as a pigment
 * read at <index, 0, 0>; none when pig is NULL, distance or width 0. */
struct rrainbow {
	double angle, width, distance, jitter;
	double arc_angle, falloff_angle, falloff_width;
	vec3 antisolar, up, right;
	const struct rpig *pig;
};

/* ---- participating media (lower/lower_media.c, render/media.h) ---- */

/* One media { } (strahl/scene.h struct scene_media) for the tracer:
 * extinction = absorption + scattering's extinction x scattering; dens
 * its densities in the centred world (none: density 1); threshold the
 * variance limits of methods 1 and 2 (max_samples entries). */
struct rmedia {
	int type, method, intervals, min_samples, max_samples, aa_level;
	double ratio, aa_threshold, jitter, ecc;
	double absorb[3], emit[3], scatter[3], ext[3];
	bool use_ext, use_emit, use_scatter;
	bool constant;           /* no density, or only solid ones */
	size_t ndens;
	const struct rpig **dens;
	const double *threshold;
};

/* the media of one interior (struct interior's rmedia), or the atmosphere's */
struct rmedia_list {
	size_t n;
	const struct rmedia *m;
};

struct rform {
	vec3 origin;                 /* world position of the centred origin (camera) */
	size_t nobj;
	struct robj **obj;           /* top-level objects */
	size_t nunbounded;
	uint32_t *unbounded;         /* indices into obj */
	struct bvh bvh;              /* over the bounded top-level objects (nodes
					xmalloc'd, lower_free frees them; items NULL) */
	struct rprim *prim;          /* bvh.nitems records, in leaf order */
	struct rprim *uprim;         /* nunbounded records */
	size_t nlights;
	struct rlight *lights;
	unsigned features;           /* enum render_feature */
	int map_depth;               /* the deepest pigments, normals and textures inside each other */
	size_t bytes;
	/* camera, centred */
	vec3 cam_dir, cam_up, cam_right;
	enum camera_kind cam_kind;
	double cam_angle, cam_vangle; /* degrees, as written (the other projections) */
	const struct rnormal *cam_normal; /* camera { normal }: perturbs the rays; NULL: none */
	const struct rmeshcam *meshcam;   /* CAM_MESH */
	/* focal blur (scene.h struct camera): on when aperture != 0 and blur > 0 */
	double cam_aperture, cam_focal_distance, cam_confidence, cam_variance;
	int cam_blur, cam_blur_min;
	struct interior default_interior;
	void *arena;
	/* sky_sphere: its pigments (nsky == 0 when none), evaluated at
	 * sky_inv(direction) when sky_has_xf */
	size_t nsky;
	struct rpig **sky;
	bool sky_has_xf;
	double sky_inv[4][3];
	struct colour sky_emission;
	/* the scene-wide settings the tracer reads (strahl/scene.h struct scene) */
	int version;                 /* language version * 100 */
	enum gamma_mode gamma_mode;
	double assumed_gamma;
	struct colour background;
	struct colour ambient_light;
	int max_trace_level;
	double adc_bailout;
	vec3 irid_wavelength;
	size_t nfogs;
	struct rfog *fogs;           /* in written order */
	double fog_miss_depth;       /* the depth fog sees on a ray that hits nothing */
	size_t nrainbows;
	struct rrainbow *rainbows;   /* those that show something, in written order */
	/* radiosity (render/radiosity.h): rad.on when the scene has it */
	struct rad_settings rad;
	/* media (render/media.h): has_media when some interior or the
	 * atmosphere has any; atmos NULL when the atmosphere has none;
	 * media_done the interiors lowering has given their records */
	bool has_media;
	const struct rmedia_list *atmos;
	size_t nmedia_done;
	const struct interior **media_from, **media_to;
	/* h-patterns: the scene's noise generator (1..3), for irid turbulence */
	int noise_gen;
	/* photons: NULL when the scene has none (or no target) */
	const struct rphotons *photons;
	/* subsurface light transport (render/subsurface.h): the scene's
	 * global_settings (sss.on when it has subsurface { }) */
	struct sss_settings sss;
	/* compact spheres (struct rprim's RPRIM_CSPHERE): ncs of them among
	 * the BVH's records, not in obj; ntop top-level objects in all (obj's
	 * and these), the ranks' base: a bounded object's rank is ntop plus
	 * its place in the scene, an unbounded one's its place */
	size_t ncs, ntop;
	size_t ncs_cls;
	const struct rcs_class *cs_cls;
};

#endif
