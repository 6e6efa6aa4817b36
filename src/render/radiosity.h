/* radiosity.h - POV-Ray 3.7's radiosity: the sample cache, the ambient
 * light of a shading point from it or from a new sample, and the pretrace
 * passes that fill it (POV-Ray's radiosity.cpp and radiositytask.cpp,
 * reimplemented).
 *
 * Determinism: strahl computes what POV-Ray computes with
 * High_Reproducibility on, for any thread count.  Pretrace pass k (k = 1,
 * 2, ...) splits the render blocks into 2^(k-1) groups by block number;
 * one thread renders a group's blocks in block order, and a sample taken in
 * pass k is seen only by its own group until the pass ends, when the groups'
 * samples join the cache in group order.  In the final pass a block sees
 * the pretrace's samples and the ones it takes itself, never another
 * block's.  Sample directions run through a fixed sequence whose start is
 * set by the group or block.  So no result depends on which thread ran
 * what, or when. */
#ifndef STRAHL_RENDER_RADIOSITY_H
#define STRAHL_RENDER_RADIOSITY_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>

#include "lower/rform.h"

#define RAD_TABLE_N 1600
#define RAD_DEPTH_MAX 20

/* POV-Ray's table of cosine-weighted directions (radiosity_table.c) */
extern const unsigned char rad_table[RAD_TABLE_N][3];

/* one cached sample */
struct rad_sample {
	vec3 P, N, near_dir;
	double illum[3];
	double hm;       /* harmonic mean distance, clamped */
	double nearest;  /* the nearest surface seen */
	double quality;
	int depth;       /* bounce depth (0: seen from the camera's hit) */
};

/* a cell of the cache's grid: the samples filed at one size and place,
 * in 4 x 4 x 4 parts (each a list, the newest first) */
struct rad_cell {
	int64_t ix, iy, iz;
	int16_t depth, level;
	int head;     /* the parts' 64 list heads: sub + 64 head; -1: empty slot */
	uint64_t occ; /* bit x + 4y + 16z: part x, y, z holds samples */
};

/* what a look-up reads of every sample it passes: its point and hm, and
 * the next sample of its cell (-1: none) */
struct rad_key {
	double x, y, z, hm;
	int next;
};

/* samples with a grid over them (a loose octree kept in a hash table: a
 * sample of influence radius r is filed in the cell of size 2^level >= 2r
 * that holds its point) */
struct rad_cache {
	struct rad_sample *s;
	struct rad_key *key; /* per sample */
	size_t n, cap;
	struct rad_cell *cell;
	size_t ncell, cellcap; /* cellcap a power of two */
	int *sub;              /* 64 list heads per cell */
	uint64_t levels[RAD_DEPTH_MAX]; /* per depth: bit level-base when used */
	double hm_max[RAD_DEPTH_MAX][64]; /* per depth and bit: the largest hm filed */
	/* the lowest of the 64 levels the masks hold: 32 below the first
	 * sample's, so that the grid follows the scene's scale (a radius past
	 * the top level would be filed in a cell too small to find it) */
	int base;
	bool based;
};

/* the settings of one bounce depth (POV-Ray's RadiosityRecursionSettings) */
struct rad_depth {
	int rays;          /* rays per sample */
	int reuse;         /* samples wanted for reuse */
	double eb_factor;  /* error bound factor */
	double min_reuse, max_reuse;
	int trace_level;   /* of the sample rays */
	double weight;     /* of the sample rays */
	double radius;     /* influence radius / harmonic mean, for the grid */
};

/* what a render shares */
struct rad_shared {
	const struct rform *rf;
	struct rad_settings set;
	struct rad_depth d[RAD_DEPTH_MAX];
	vec3 *dirs;       /* the direction pool */
	int pool;
	bool importance;  /* some importance is below 1 */
	struct rad_cache cache; /* the pretrace's samples */
};

/* one thread's radiosity state */
struct rad_thread {
	struct rad_shared *sh;
	struct rad_cache local; /* this group's (pretrace) or block's (final) samples */
	bool final;
	double error_bound;
	int depth;        /* bounce depth of the ray being shaded */
	double quality;   /* POV-Ray's radiosityQuality of the ticket */
	size_t dir_at[RAD_DEPTH_MAX];
};

/* a shading point asking for its ambient light */
struct rad_query {
	vec3 P, Ng;          /* the hit, its geometric normal facing the ray */
	double ofs;          /* origin offset of rays leaving it */
	vec3 Nraw, Nlayer;   /* shading normal, and the layer's (normal on) */
	double weight;       /* the point's share of the picture */
	const void *cont;    /* struct containers of the hit */
};

struct tctx;

/* radiosity.c */
struct rad_shared *rad_new(const struct rform *rf);
void rad_free(struct rad_shared *sh);
void rad_thread_init(struct rad_thread *t, struct rad_shared *sh);
void rad_thread_release(struct rad_thread *t);
/* before a group (pretrace) or a block (final) */
void rad_begin(struct rad_thread *t, long serial, bool final);
/* the ambient light at q into out (brightness and gray_threshold applied) */
void rad_ambient(struct tctx *c, const struct rad_query *q, double out[3]);

/* radiosity_cache.c */
void rad_cache_clear(struct rad_cache *k);
void rad_cache_free(struct rad_cache *k);
void rad_cache_add(struct rad_cache *k, const struct rad_sample *s, double radius);
/* the weighted sum of the samples of depth `depth` reusable at P, N under
 * the error bound eb; adds to sum[3], returns the weight added */
double rad_cache_find(const struct rad_cache *k, vec3 P, vec3 N, int depth, double eb, bool smooth,
		      double sum[3]);

/* radiosity_pass.c: the pretrace, before the final pass.  trace_px traces
 * the camera sample at continuous pixel coordinates (px, py) with c. */
struct rad_pretrace {
	struct rad_shared *sh;
	int W, H, bs, threads;
	int quality;
	bool alpha;
	size_t stack, reserve;
	void (*trace_px)(void *ud, struct tctx *c, double px, double py);
	void *ud;
	volatile sig_atomic_t *cancel;
};
void rad_pretrace(const struct rad_pretrace *p);

#endif
