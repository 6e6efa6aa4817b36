/* lower_internal.h - what the parts of lowering share: the context, the
 * transform helpers (lower_obj.c), textures (lower_tex.c) and objects
 * (lower_obj.c); lower.c lowers the scene around them. */
#ifndef STRAHL_LOWER_LOWER_INTERNAL_H
#define STRAHL_LOWER_LOWER_INTERNAL_H

#include <signal.h>
#include <stdbool.h>
#include <stddef.h>

#include "lower/rform.h"
#include "strahl/scene.h"
#include "util/arena.h"

/* const view of a matrix (C99 does not convert double[4][3] implicitly) */
#define CM(m) ((const double(*)[3])(m))

struct lslot {
	const void *key;
	void *val;
};

/* what makes a compact sphere's class (lower_compact.c) */
struct cs_key {
	const struct finish *fin; /* its contents are the key */
	unsigned flags;
	float importance;
	uint32_t lgroup;
	bool lg_noglobal;
};

struct lctx {
	struct rform *rf;
	const struct scene *sc;
	struct arena *a;
	/* pointer -> lowered texture, open addressing; key and value side by
	 * side, one cache line per probe */
	size_t cap, used;
	struct lslot *slots;
	struct rtex *black; /* for objects with no texture at all */
	int threads;        /* for the BVH builds */
	int noise_gen;      /* the scene's noise generator */
	int depth, max_depth; /* pigments, normals and textures being lowered inside each other */
	volatile sig_atomic_t *cancel; /* polled (lower_scene_cancel); NULL: never */
	unsigned polls;     /* objects lowered since the last look at *cancel */
	bool cancelled;     /* *cancel was seen set: the rest is skipped */
	/* compact spheres (lower_compact.c): on when the scene is big enough;
	 * seq counts the top-level objects lowered so far (their places) */
	bool compact;
	bool obj_heap;      /* rf->obj is xmalloc'd (obj_cap entries) */
	size_t obj_cap;
	uint32_t seq;
	struct lcs *cs;     /* ncs spheres, in scene order (xmalloc'd) */
	size_t ncs, cs_cap;
	struct rcs_class *cls; /* ncls classes (xmalloc'd) */
	size_t ncls, cls_cap;
	uint32_t *cls_map;  /* class index + 1 by hash, cls_mcap slots; 0: empty */
	size_t cls_mcap;
	double cs_size;     /* the compact spheres' largest coordinate (fog_miss_depth) */
	struct finish cs_deffin; /* the default finish, the key of spheres with none */
	bool cs_def_set;
	struct cs_key cs_last;   /* the last sphere's class key and class */
	uint32_t cs_last_cls;
};


/* A compact sphere while the scene is lowered: its record's fields and its
 * place among the top-level objects. */
struct lcs {
	vec3 c;
	double r;
	double rgb[3];
	uint32_t seq, cls;
};

/* every 1024 objects: has *L->cancel been set? */
static inline bool lower_cancelled(struct lctx *L)
{
	if (!L->cancelled && L->cancel && (++L->polls & 1023) == 0 && *L->cancel)
		L->cancelled = true;
	return L->cancelled;
}

static inline void *lalloc(struct lctx *L, size_t n) { return arena_alloc(L->a, n); }

/* ---- transforms (lower_obj.c) ---- */

/* obj -> centred world matrix (t NULL: the identity) */
void lower_centred(const struct xform *t, vec3 origin, double m[4][3]);
/* the inverse of an affine m, exact in scale for huge and tiny scenes */
bool lower_inverse(double out[4][3], double m[4][3]);
/* the linear part of m is s times a rotation (to rounding)?  sets *s */
bool lower_similarity(double m[4][3], double *s);

/* ---- textures (lower_tex.c) ---- */

/* the pigment (NULL: black); *opaque cleared where it lets light through */
struct rpig *lower_pig(struct lctx *L, const struct pigment *p, bool *opaque);
/* the render features a layer's finish asks for (rform.features) */
void lower_finish_features(struct lctx *L, const struct finish *f);
/* the texture (NULL: black with the default finish), once per texture */
const struct rtex *lower_tex(struct lctx *L, const struct texture *t);
/* a camera's normal: its pattern space is the camera's screen, not the world */
const struct rnormal *lower_camera_normal(struct lctx *L, const struct normal *n);

/* ---- mesh_camera (lower_meshcam.c) ---- */

/* the camera's meshes as the render form's, in the world centred on origin */
const struct rmeshcam *lower_meshcam(struct lctx *L, const struct camera *c, vec3 origin);

/* ---- objects (lower_obj.c) ---- */

/* what an object inherits from its CSG ancestors */
struct inherit {
	const struct texture *tex;
	const struct interior *interior;
	const void *ikey;
	unsigned flags;
	float importance; /* radiosity { importance }: 0 = the default */
	bool shared; /* a member: interior as its parent's (finish { ior }) */
};

/* the interior after finish { ior } moved into it (in.interior when none) */
const struct interior *lower_legacy_ior(struct lctx *L, const struct scene_object *so,
					struct inherit in);

/* so lowered into a new robj; NULL: the object is dropped */
struct robj *lower_obj(struct lctx *L, const struct scene_object *so, struct inherit in);

/* ---- compact spheres (lower_compact.c) ---- */

/* Scenes with at least this many top-level objects lower their plain
 * spheres compactly (rform.h RPRIM_CSPHERE); smaller ones keep a struct
 * robj for every object. */
#ifndef LOWER_COMPACT_MIN
#define LOWER_COMPACT_MIN 1024
#endif

/* so (a top-level leaf inheriting in) as a compact sphere when it is one:
 * true when it was taken (no robj is made for it) */
bool lower_compact_sphere(struct lctx *L, const struct scene_object *so, struct inherit in);
/* the classes into the arena (rf->cs_cls); the work memory freed */
void lower_compact_classes(struct lctx *L);
/* the record of compact sphere s (of rank rank) */
void lower_compact_prim(struct rprim *p, const struct lcs *s, uint32_t rank);
/* L's work memory of the compact spheres, freed (again: a no-op) */
void lower_compact_free(struct lctx *L);

/* ---- photons (lower_photons.c): rf->photons, after the objects and lights ---- */
void lower_photons(struct lctx *L, const struct scene *sc);

#endif
