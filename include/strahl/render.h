/* render.h - tracing a render form (src/lower/rform.h, made by
 * strahl/lower.h's lower_scene) into a pixel buffer. */
#ifndef STRAHL_RENDER_H
#define STRAHL_RENDER_H

#include <signal.h>
#include <stdbool.h>
#include <stdint.h>

#include "lower/rform.h"
#include "util/pixels.h"

struct render_opts {
	int width, height;    /* default 800x600 */
	int threads;          /* 0 = OpenMP default */
	int quality;          /* POV-Ray +Q, 0..9, default 9 */
	/* anti-aliasing: method 0 = off (one ray through each pixel centre) */
	int aa_method;        /* 0, 1 or 2 */
	double aa_threshold;  /* 0.3 */
	int aa_depth;         /* 3 (POV-Ray +R) */
	bool jitter;          /* on by default when AA is on */
	double jitter_amount; /* 1.0 */
	int block_size;       /* 32 (POV-Ray +BS); AA method 1 depends on it */
	int spp;              /* > 0: strahl's stratified supersampling, n*n grid with n = ceil(sqrt(spp)) */
	bool alpha;           /* POV-Ray +UA */
	/* a partial render (POV-Ray +SC +EC +SR +ER): only the blocks that meet
	 * columns [x0, x1) and rows [y0, y1) are traced, the other pixels stay 0;
	 * x1 == 0: the whole picture.  A pixel's value does not depend on the
	 * region. */
	int region_x0, region_y0, region_x1, region_y1;
	volatile sig_atomic_t *cancel; /* set non-zero to stop early (SIGINT) */
	/* progress: called after each block, one call at a time (from any
	 * thread), and once more with frac 1 when the picture is complete;
	 * frac in 0..1, rays: all threads' rays of every kind so far */
	void (*progress)(void *ud, double frac, uint64_t rays);
	void *progress_ud;
};

struct render_stats {
	double seconds_lower;  /* the caller's: render_frame leaves it as it is */
	double seconds_render;
	uint64_t rays_camera, rays_shadow, rays_reflected, rays_refracted;
	uint64_t tests_bvh_node, tests_primitive;
	/* rays cut short because a render thread's stack ran out (black, as
	 * at max_trace_level); the stacks are sized so that this stays 0 */
	uint64_t stack_cuts;
	size_t bytes_render_form;
	unsigned features; /* what the lowered scene uses (enum render_feature) */
};

void render_opts_default(struct render_opts *o);

/* Trace rf into out (allocated by the caller at o->width x o->height);
 * builds the tracer's tables on the first call (thread-safe).  Returns
 * false only when cancelled (err set). */
bool render_frame(const struct rform *rf, const struct render_opts *o, struct image *out,
		  struct render_stats *stats, char *err, size_t errlen);

#endif
