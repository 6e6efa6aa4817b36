/* lower.h - lowering: the scene graph into its render form (src/lower/rform.h),
 * the one form the tracer reads. */
#ifndef STRAHL_LOWER_H
#define STRAHL_LOWER_H

#include <signal.h>

#include "strahl/scene.h"

struct rform;

/* Lower sc into a new render form (never NULL; aborts when out of memory),
 * with the BVH over the top-level objects built by up to `threads` threads
 * (the same tree for any count; 0 or less: OpenMP's default).  The form
 * points into sc (finishes, interiors, meshes, blobs, outlines): sc must
 * outlive it. */
struct rform *lower_scene(const struct scene *sc, int threads);
/* The same, looking at *cancel (when not NULL) every few thousand objects
 * and between its steps, as the render does: NULL once it is set non-zero
 * (SIGINT, SIGTERM), with everything lowered so far freed. */
struct rform *lower_scene_cancel(const struct scene *sc, int threads, volatile sig_atomic_t *cancel);
/* The same with every top-level object its own record in rform.obj (no
 * compact spheres, lower/rform.h): for those who read the objects one by
 * one (trace(), inside() at parse time). */
struct rform *lower_scene_records(const struct scene *sc, int threads);
void lower_free(struct rform *rf);

/* User function f alone as the tracer runs it (*out; its pigment and
 * pattern functions' pigments lowered, in their own space, with noise
 * generator noise_gen where they name none), for a call made while sc is
 * read; free the form returned (it holds *out) with lower_free. */
struct fn_code;
struct rform *lower_function(const struct scene *sc, const struct fn_code *f, int noise_gen,
			     const struct fn_code **out);

#endif
