/* bvh.h - a flattened bounding volume hierarchy over boxes. */
#ifndef STRAHL_LOWER_BVH_H
#define STRAHL_LOWER_BVH_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>

#include "math/vec.h"

/* Flattened BVH node: 32 bytes.  count > 0: leaf with items[off..off+count);
 * count <= 0: inner node, left child is the next node, right child is off,
 * split axis is -count. */
struct bvh_node {
	float lo[3], hi[3];
	int32_t off;
	int32_t count;
};

struct bvh {
	size_t nnodes;
	struct bvh_node *nodes;
	uint32_t *items;
	size_t nitems;
};

/* One box to build over: id is its index (0..n-1), what the leaves hold. */
struct bvh_box {
	vec3 lo, hi;
	uint32_t id;
};

/* The same tree as bvh_build_mt over boxes[i].lo, .hi, built in the
 * caller's boxes (xmalloc'd, n of them, id = i), which it reorders and
 * frees: no second copy of the boxes while the tree is built. */
void bvh_build_boxes(struct bvh *b, void *arena, size_t n, struct bvh_box *boxes, int threads);
/* The same, cut short once *cancel is set (a tree only to be freed); arena
 * NULL: nodes and items xmalloc'd, the caller's to free. */
void bvh_build_boxes_cancel(struct bvh *b, void *arena, size_t n, struct bvh_box *boxes, int threads,
			    volatile sig_atomic_t *cancel);

/* Build a BVH over n boxes (binned SAH) in arena memory; items are
 * indices 0..n-1 into the boxes, reordered for the leaves. */
void bvh_build(struct bvh *b, void *arena, size_t n, const vec3 *lo, const vec3 *hi);
/* The same tree, node for node, built by up to `threads` OpenMP threads. */
void bvh_build_mt(struct bvh *b, void *arena, size_t n, const vec3 *lo, const vec3 *hi,
		  int threads);

#endif
