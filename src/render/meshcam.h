/* meshcam.h - the rays of POV-Ray 3.7's mesh_camera (struct rmeshcam,
 * lower/rform.h): ray k of the pixel (col, row) starts at a face's
 * centroid, moved along its normal by the offset, and runs along the
 * normal (turned back when flip), both through the mesh's transform.
 * Which face: distribution 0, face row*W + col of mesh k; 1, face
 * row*W + col + k*total of all the meshes' faces in a row; 2, mesh
 * col / (W / nmesh) and its face row*(W / nmesh) + col, as POV-Ray
 * numbers them.  A face number past the faces shoots no ray. */
#ifndef STRAHL_RENDER_MESHCAM_H
#define STRAHL_RENDER_MESHCAM_H

#include <stdbool.h>

#include "lower/rform.h"
#include "math/vec.h"

/* ray k of the sample at pixel coordinates (px, py) (the pixel's centre
 * at col + 0.5); false when no ray is shot */
bool meshcam_ray(const struct rmeshcam *mc, int W, int H, double px, double py, int k, vec3 *ro,
		 vec3 *rd);

#endif
