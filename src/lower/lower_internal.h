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

/* ---- textures (lower_tex.c) ---- */

/* the pigment (NULL: black); *opaque cleared where it lets light through */
struct rpig *lower_pig(struct lctx *L, const struct pigment *p, bool *opaque);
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

/* ---- photons (lower_photons.c): rf->photons, after the objects and lights ---- */
void lower_photons(struct lctx *L, const struct scene *sc);

#endif
