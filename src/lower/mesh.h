/* mesh.h - a triangle mesh into its render form (lower/rform_mesh.h). */
#ifndef STRAHL_LOWER_MESH_H
#define STRAHL_LOWER_MESH_H

#include "lower/rform_mesh.h"
#include "math/vec.h"
#include "strahl/types.h"

/* The 4-wide BVH over m's triangles in arena memory (binned SAH, up to
 * `threads` OpenMP threads; the same tree for any number), and the
 * bounds of its vertices as the triangles give them (*lo > *hi when it has
 * none).  NULL when m has no triangles. */
const struct mesh4 *mesh4_build(void *arena, const struct mesh_data *m, int threads, vec3 *lo,
				vec3 *hi);

/* The double-precision bounds of the triangles below node `node`'s child
 * k (the tests check the float boxes against them). */
void mesh4_child_bounds(const struct mesh4 *M, const struct mesh_data *m, uint32_t node, int k,
			vec3 *lo, vec3 *hi);

#endif
