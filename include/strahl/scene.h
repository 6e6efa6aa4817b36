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
#include "strahl/types.h"
#include "util/srcloc.h"

/* ---- pigments ---------------------------------------------------------- */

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
	int depth;             /* 1 + the deepest pigment inside (maps, pigment_pattern); 0 = 1 */
	double parts;          /* itself and its parts, counted as copies (POV-Ray copies); 0 = 1 */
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
	/* brick, the fractals, quilted, pigment_pattern (types.h); NULL for
	 * the others */
	const struct pat_params *pp;
	/* warp { }s in written order (types.h) */
	size_t nwarps;
	const struct pat_warp *warps;
};

/* ---- finish, interior, texture ---------------------------------------- */

struct normal {
	enum normal_kind kind;
	struct src_loc loc;
	int depth;          /* 1 + the deepest pigment or normal inside; 0 = 1 */
	double parts;       /* as struct pigment's */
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
	struct slope_entry *slope;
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

struct texture;

/* one texture_map entry: for PAT_AVERAGE the value is the weight */
struct texture_map_entry {
	double value;
	struct texture *tex;
};

/* A texture: layers[0] is the TOP layer (the last one written).  A
 * patterned texture (texture_map, a texture list of checker or hexagon,
 * tiles, average) has no layers: pattern (never NULL then) is its pattern
 * (kind, transform, wave ...; its map is unused) and map its entries in
 * written order; POV-Ray layers nothing over or under it.  Its transforms
 * are in the pattern and in every entry (the entries move with it). */
struct texture {
	struct src_loc loc;
	int depth;               /* 1 + the deepest texture, pigment or normal inside; 0 = 1 */
	double parts;            /* as struct pigment's */
	size_t nlayers;
	struct texture_layer *layers;
	struct pigment *pattern; /* NULL: a plain (layered) texture */
	size_t nmap;
	struct texture_map_entry *map;
};

/* ---- objects ----------------------------------------------------------- */

struct scene_object {
	enum shape_kind kind;
	unsigned flags;           /* enum object_flag */
	struct src_loc loc;
	struct xform *trans;      /* object -> world; NULL = identity */
	struct texture *texture;  /* NULL: inherited from the CSG parent, else default */
	struct texture *interior_texture; /* NULL unless given */
	struct interior *interior; /* NULL = default interior */
	float rad_importance;     /* radiosity { importance }: 0 = the CSG parent's or the default */
	float ph_density;         /* photons { target D }: D (flags OBJ_PH_TARGET) */
	/* bounded_by, as written: no effect on strahl's picture; export
	 * writes it back */
	struct scene_object **bound;
	size_t nbound;
	/* optics: light_group (front/light_group.c): the innermost group the
	 * object is in (0: none), lit by that group's lights and, unless
	 * no_global_lights, by the global ones */
	unsigned lgroup;
	bool no_global_lights;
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
		struct scene_text *text;
		struct scene_spline *spline;               /* prism, lathe, sor */
		struct scene_patch *patch;                 /* bicubic_patch */
		struct hfield_data *hfield;                /* height_field (strahl/types.h) */
		struct { double e, n; } superell;
		struct { double bottom, top; } ovus;
		struct scene_sweep *sweep;                 /* sphere_sweep */
		struct iso_params *iso;
		/* julia_fractal: inv counts the inversions POV-Ray keeps (a
		 * transform after an inversion undoes it there), all every one */
		struct { const struct julia_params *p; unsigned char inv, all; } julia;
		struct param_params *param;                /* parametric (strahl/types.h) */
		struct mesh_data *mesh;
		struct { size_t n; struct scene_object **children; } csg;
	} u; /* last: an object is allocated up to its own member of u */
};

/* blob: the components are plain data (struct blob_comp, strahl/types.h) */
struct scene_blob {
	double threshold;
	size_t n;
	struct blob_comp *c;
};

/* text { ttf FONT STRING thickness, offset }: one laid-out glyph outline
 * per character (strahl/types.h), read by the front end (front/font.c) */
struct scene_text {
	char *font;              /* the font file as written */
	char *path;              /* the file that was read */
	char *string;            /* the text, bytes as written */
	size_t len;
	double thickness;        /* extrusion along +z from 0 */
	vec3 offset;             /* as written */
	size_t nglyphs;
	struct text_glyph *g;    /* one per character, in order */
};

/* prism, lathe and sor: the 2-D points as written (x, y) and the
 * segments POV-Ray makes of them, each by the index of its first point
 * (the spline kind says how many follow).  A prism's x, y are its x, z; a
 * lathe's and a sor's the radius and the height. */
enum spline_kind { SPLINE_LINEAR, SPLINE_QUADRATIC, SPLINE_CUBIC, SPLINE_BEZIER };

struct scene_spline {
	enum spline_kind kind;   /* sor: always cubic (its own interpolation) */
	bool conic;              /* prism: conic_sweep */
	bool open;               /* prism, sor: no caps */
	bool sturm;              /* as written (strahl's solver always isolates every root) */
	double h1, h2;           /* prism: the heights, h1 <= h2 */
	size_t npoints;
	double (*p)[2];
	size_t nseg;
	size_t *seg;
};

/* sphere_sweep { KIND N, <centre>, radius ... [tolerance T] }: the union of
 * the spheres whose centre and radius follow the spline through the
 * modelling spheres: linear_spline (N >= 2, a segment between each two),
 * cubic_spline (Catmull-Rom, N >= 4: the first and last sphere only steer)
 * and b_spline (uniform cubic B-spline, N >= 4) */
enum sweep_kind { SWEEP_LINEAR, SWEEP_CUBIC, SWEEP_BSPLINE };
struct scene_sweep {
	enum sweep_kind kind;
	size_t n;
	vec3 *c;
	double *r;
	double tolerance;        /* as written (strahl needs no depth tolerance) */
};

/* bicubic_patch: 16 control points, p[i][j] at u = i/3, v = j/3; POV-Ray
 * subdivides it (in the world: after its transforms) until a piece is
 * within flatness of a plane or u_steps / v_steps halvings are done */
struct scene_patch {
	int type;                /* 0 or 1: the same surface */
	double flatness;
	int u_steps, v_steps;
	vec3 p[4][4];
};

/* ---- lights and camera ------------------------------------------------- */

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
	/* optics: the light_group the light belongs to (0: a global light) */
	unsigned lgroup;
	/* optics: projected_through { }: the light reaches only points whose
	 * ray to it meets this object (NULL: none) */
	struct scene_object *projected_through;
	/* photons { } (front/photons.c): OBJ_PH_RFR_ON ... OBJ_PH_RFL_OFF */
	unsigned ph_flags;
	bool ph_area_light;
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
	const struct normal *normal; /* camera { normal { } }: bends the rays; NULL: none */
	/* focal blur (aperture > 0 and blur_samples > 0): POV-Ray's sampling */
	double aperture;
	int blur_samples, blur_min;  /* blur_samples [MIN,] MAX; MIN 0 when one is given */
	double confidence, variance; /* 0.9, 1/10000 */
	vec3 focal_point;
	bool has_focal_point;
	double focal_distance;       /* scene_camera_finish: from location (before the
				      * transforms) to focal_point, else POV-Ray's default */
	/* mesh_camera { RAYS DISTRIBUTION mesh { } ... }: the meshes (their
	 * transforms theirs), the rays per pixel and the distribution */
	int mc_rays, mc_dist;
	size_t mc_n;
	const struct scene_object **mc_meshes;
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

/* A rainbow, with POV-Ray's parser's post-processing done: angle and
 * width in radians, angle at the inner edge, arc_angle and falloff_angle
 * half angles in radians (180 when not written: POV-Ray's raw default),
 * antisolar, up and right unit and orthogonal.  pigment: the colour map as
 * a gradient x pigment; NULL: the rainbow shows nothing. */
struct rainbow {
	struct src_loc loc;
	double angle, width, distance, jitter;
	double arc_angle, falloff_angle, falloff_width;
	vec3 antisolar, up, right;
	struct pigment *pigment;
};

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

/* ---- participating media (front/media.c) --------------------------------- */

/* media { } as POV-Ray 3.7 reads it: its defaults (3.5 and later: method 3,
 * intervals 1, samples 10,10) already applied, scattering's type 1..5
 * (isotropic, Mie hazy, Mie murky, Rayleigh, Henyey-Greenstein).  dens:
 * the density { } patterns (pigments whose colours multiply), each with the
 * media's and its object's transforms; none: density 1 everywhere. */
struct scene_media {
	struct src_loc loc;
	int method, intervals, min_samples, max_samples, aa_level, type;
	double ratio, confidence, variance, aa_threshold, jitter, eccentricity, sc_ext;
	struct colour absorption, emission, scattering;
	size_t ndens;
	struct pigment **dens;
};

struct media_list {
	size_t n;
	struct scene_media *m;   /* in written order */
};

/* ---- the scene --------------------------------------------------------- */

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
	int map_depth;           /* the deepest depth of a pigment, normal or texture */
	double adc_bailout;      /* 1/255 */
	vec3 irid_wavelength;    /* <0.70,0.52,0.48> */
	struct rad_settings radiosity; /* off (rad_settings_default) */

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
	size_t nrainbows;
	struct rainbow *rainbows;      /* in written order */
	struct media_list *media;      /* atmospheric media { }; NULL when none */

	/* file table for src_loc.file */
	size_t nfiles;
	char **files;

	struct photon_settings photons; /* off unless global_settings has photons { } */

	struct sss_settings sss; /* subsurface light transport (strahl/types.h) */
};

/* POV-Ray's colours of checker (the first two) and hexagon (all three)
 * written without their own: blue, green, red. */
extern const struct colour scene_list_colours[3];

/* Defaults used by the front end and by tests that build scenes by hand. */
struct finish finish_default(void);
struct interior interior_default(void);
struct rad_settings rad_settings_default(void);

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

/* An ovus with radii B (bottom) and T (top), 0 <= T < 2 B: the circle its
 * spindle turns around y (radius c, centre h across the axis at height v)
 * and the heights where the spindle meets the bottom (bv) and the top (tv)
 * sphere, as POV-Ray's parser derives them; *w is the half width of its
 * box, which runs from y = -B to B + T. */
struct ovus_spindle { double c, v, h, bv, tv, w; };
struct ovus_spindle scene_ovus_spindle(double B, double T);

#endif
