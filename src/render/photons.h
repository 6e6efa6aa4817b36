/* photons.h - POV-Ray 3.7's surface photon map: photons shot from the
 * point, spot, cylinder and parallel lights at the photon targets,
 * traced through their reflection and refraction and stored where they
 * land (photons_shoot.c), a kd-tree over them and the adaptive gather of
 * the shading (photons_map.c).
 *
 * Deterministic for any thread count: every (light, target) pair is cut
 * into its rows of shooting directions (POV-Ray's theta steps), each row
 * draws its jitter from a generator seeded by the pair and the row, the
 * rows are shot in parallel into buffers of their own and the buffers
 * are joined in row order (autostop applied to the rows in order, as
 * POV-Ray stops), so the map, its tree and the picture are the same with
 * 1 or N threads. */
#ifndef STRAHL_RENDER_PHOTONS_H
#define STRAHL_RENDER_PHOTONS_H

#include <signal.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "lower/rform.h"

/* One stored photon: where it landed, its colour after POV-Ray's 4-byte
 * RGBE rounding, and the direction back to where it came from, rounded
 * to POV-Ray's two signed bytes. */
struct photon {
	vec3 pos;
	float col[3];
	signed char theta, phi;
	unsigned char axis; /* the kd-tree's split axis at this node */
};

struct photon_map {
	size_t n;
	struct photon *p;    /* a balanced kd-tree: the median of [a, b] at (a + b) / 2 */
	const struct rphotons *set;
	double min_rad;      /* the first gather's radius */
	double rad_step;     /* what each further step adds */
	int nsteps;          /* POV-Ray's gatherNumSteps: 2 */
	uint64_t shot;       /* photons shot (stats) */
	/* scale: a power of two near the photon spacing.  A photon's colour is
	 * stored divided by unit^2 (its footprint is a length squared) and a
	 * gather's radius is taken in units of it, so the same scene at any
	 * scale stores the same bits (floats would underflow at 1e-100) */
	double unit;
	double extent;       /* the largest side of the photons' bounding box */
	/* photons in media (photons { media N }): the map of the photons left
	 * along the photons' paths through media, gathered in a sphere by the
	 * media's sampling (render/media.c); NULL: none */
	bool volume;         /* this map is a media map */
	struct photon_map *media;
};

/* The photons found around a point, nearest last out of a max-heap. */
struct ph_gather {
	int cap, n;
	const struct photon **p;
	double *d;           /* squared (flattened) distances */
	const struct photon **p2; /* the adaptive gather's second buffer */
	double *d2;
	/* the query */
	vec3 pt, nrm;
	bool flatten;
	double dmax, rmax;
};

struct tctx;

/* the most photon directions one render shoots (each a photon, stored
 * on every surface it reaches): about 20 million */
#define PHOTONS_MAX_SHOT 20000000
/* the most photons one render leaves in media: about 20 million */
#define PHOTONS_MAX_MEDIA 20000000

/* Shoot and store the scene's photons (rf->photons non-NULL) with up to
 * `threads` threads of `stack` bytes, stopping early once *cancel is set
 * (the render then reports the cancel); NULL (and the reason in err) when
 * the spacing asks for more than PHOTONS_MAX_SHOT. */
struct photon_map *photons_build(const struct rform *rf, int threads, size_t stack, int quality,
				 volatile sig_atomic_t *cancel, char *err, size_t errlen);
void photons_free(struct photon_map *m);

/* the map's tree over m->p[0 .. n-1] (photons_build calls it) */
void photons_tree(struct photon *p, size_t n);
/* gather at most g->cap photons within radius r of pt (flatten: squash
 * the sphere to a disc around nrm, POV-Ray's way); the count; *rused: the
 * radius of the farthest kept (r when fewer than cap were found) */
int photons_gather(const struct photon_map *m, struct ph_gather *g, vec3 pt, double r, vec3 nrm,
		   bool flatten, double *rused);
/* POV-Ray's adaptive gather (gather min, expand_thresholds): the radius */
double photons_gather_adaptive(const struct photon_map *m, struct ph_gather *g, vec3 pt, vec3 nrm);
/* m->extent from the photons' positions */
void photons_extent(struct photon_map *m);
/* the same in a sphere, for a media map (no normal, no disc) */
double photons_gather_adaptive_vol(const struct photon_map *m, struct ph_gather *g, vec3 pt);
/* POV-Ray's estimate of the first gather radius (setGatherOptions; a
 * media map's from the photons per volume, doubled) */
void photons_gather_options(struct photon_map *m);

void ph_gather_init(struct ph_gather *g, int cap);
void ph_gather_release(struct ph_gather *g);

/* the unit vector towards the photon's source */
vec3 photon_dir(const struct photon *p);
/* POV-Ray's RGBE rounding of a photon's colour, in place */
void photon_rgbe(float col[3]);
void photon_set_dir(struct photon *p, vec3 d);

/* the shading's per-thread state (render.c) */
void photons_thread_init(struct tctx *c, const struct photon_map *m);
void photons_thread_release(struct tctx *c);

/* a shadow ray from a surface that collects photons, towards a light with
 * photon flags lf, is stopped by a photon target that refracts that
 * light's photons (POV-Ray's ComputeShadowColour: the light that came
 * through it is in the photons) */
static inline bool photons_block_shadow(unsigned of, unsigned lf)
{
	return (of & OBJ_PH_TARGET) && !(of & OBJ_PH_RFR_OFF) && !(lf & OBJ_PH_RFR_OFF) &&
	       ((of & OBJ_PH_RFR_ON) || (lf & OBJ_PH_RFR_ON));
}

#endif
