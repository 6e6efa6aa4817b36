/* rform_mesh.h - the render form of a triangle mesh (mesh, mesh2 and the
 * bicubic_patch's mesh): a 4-wide BVH over the triangles, built by
 * src/lower/mesh.c, traversed by src/render/bvh4.c.
 *
 * The triangles are not copied: the render form holds, in leaf order, each
 * triangle's three indices into the mesh's shared vertex array and its
 * index in the mesh (the hit's part, which the normals and textures read
 * through the mesh's own triangle records).  A node holds the boxes of its
 * up to four children in float, each rounded outward from the double
 * bounds of the triangles below it (so a ray that meets a triangle meets
 * every box above it), as one array per axis and side, for the 2-lane
 * double slab test. */
#ifndef STRAHL_LOWER_RFORM_MESH_H
#define STRAHL_LOWER_RFORM_MESH_H

#include <stddef.h>
#include <stdint.h>

/* 128 bytes.  Child k: box b[2a][k] .. b[2a + 1][k] on axis a; cnt[k] > 0:
 * a leaf of the triangles [ref[k], ref[k] + cnt[k]) of the leaf order;
 * cnt[k] == 0: the node ref[k], or no child at all when ref[k] is
 * MESH4_NONE (its box is empty: lo +inf, hi -inf, which no ray meets). */
struct mesh4_node {
	float b[6][4];
	uint32_t ref[4];
	uint32_t cnt[4];
};

#define MESH4_NONE UINT32_MAX
#define MESH4_LEAF_MAX 8 /* triangles in a leaf at most */

struct mesh4 {
	size_t nnodes;             /* node 0 is the root (always a node) */
	struct mesh4_node *nodes;  /* 64-byte aligned */
	size_t ntris;
	uint32_t (*tv)[3];         /* leaf order: the vertex indices */
	uint32_t *tid;             /* leaf order: the triangle's index in the mesh */
	int depth;                 /* nodes on the longest path (the traversal's stack) */
};

#endif
