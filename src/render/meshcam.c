/* meshcam.c - the rays of the mesh camera (render/meshcam.h). */
#include "render/meshcam.h"
#include "math/xform.h"

#include <math.h>

bool meshcam_ray(const struct rmeshcam *mc, int W, int H, double px, double py, int k, vec3 *ro,
		 vec3 *rd)
{
	/* POV-Ray's pixel coordinates (a pixel's centre at col + 0.5, row -
	 * 0.5, as focal blur has them), clipped to the picture and truncated
	 * to the face numbers: row r takes the faces of row r - 1 (row 0 its
	 * own), as POV-Ray's mesh camera does */
	double x = fmax(0.0, fmin(px, W - 1.0)), y = fmax(0.0, fmin(py - 1.0, H - 1.0));
	size_t ix = (size_t)x, iy = (size_t)y, face, mi = 0;
	switch (mc->dist) {
	case 0:
		if (k < 0 || (size_t)k >= mc->nmesh)
			return false;
		mi = (size_t)k;
		face = iy * (size_t)W + ix;
		break;
	case 1:
		face = iy * (size_t)W + ix + (size_t)k * mc->total;
		if (face >= mc->total)
			return false;
		while (mi < mc->nmesh && mc->end[mi] <= face)
			mi++;
		if (mi == mc->nmesh)
			return false;
		if (mi)
			face -= mc->end[mi - 1];
		break;
	default: /* 2: side by side */
		mi = (size_t)(x / ((double)W / (double)mc->nmesh));
		if (mi >= mc->nmesh)
			return false;
		face = iy * ((size_t)W / mc->nmesh) + ix;
		break;
	}
	const struct rmeshcam_mesh *m = &mc->m[mi];
	if (face >= m->nfaces)
		return false;
	vec3 n = m->n[face];
	*ro = xform_point(&m->xf, v3_madd(m->c[face], n, mc->offset));
	*rd = v3_norm(xform_normal(&m->xf, mc->flip ? v3_neg(n) : n));
	return true;
}
