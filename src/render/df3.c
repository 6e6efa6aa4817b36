/* df3.c - the density_file pattern: a df3 file's voxels over the unit cube,
 * nearest, trilinear or tricubic (POV-Ray 3.7's density_pattern, whose
 * tricubic weights are single precision and whose neighbour indices wrap
 * as unsigned numbers do). */
#include "render/df3.h"

#include <math.h>

static double voxel(const struct df3_data *d, size_t x, size_t y, size_t z)
{
	static const double top[5] = { 1, 255.0, 65535.0, 1, 4294967295.0 };
	return (double)d->v[(z * d->sy + y) * d->sx + x] / top[d->bytes];
}

/* POV-Ray's cubic through fa..fd at t in 0..1, in float */
static float intp3(float t, float fa, float fb, float fc, float fd)
{
	float b = (fc - fa) * 0.5f, d = (fd - fb) * 0.5f;
	float e = 2.0f * (fb - fc) + b + d, f = -3.0f * (fb - fc) - 2.0f * b - d;
	return ((e * t + f) * t + b) * t + fb;
}

/* index i of n wrapped as POV-Ray's zmax wraps an unsigned index */
static size_t wrap(size_t i, size_t n)
{
	return i % n;
}

static double tricubic(const struct df3_data *d, double xx, double yy, double zz)
{
	size_t x1 = (size_t)xx, y1 = (size_t)yy, z1 = (size_t)zz;
	xx -= floor(xx);
	yy -= floor(yy);
	zz -= floor(zz);
	size_t k[4];
	for (int i = 0; i < 4; i++)
		k[i] = wrap(z1 + (size_t)i - 1, d->sz);
	float p[4][4];
	for (size_t i = 0; i < 4; i++) {
		size_t ii = wrap(i + x1 - 1, d->sx);
		for (size_t j = 0; j < 4; j++) {
			size_t jj = wrap(j + y1 - 1, d->sy);
			p[i][j] = intp3((float)zz, (float)voxel(d, ii, jj, k[0]), (float)voxel(d, ii, jj, k[1]),
					(float)voxel(d, ii, jj, k[2]), (float)voxel(d, ii, jj, k[3]));
		}
	}
	for (int i = 0; i < 4; i++)
		p[0][i] = intp3((float)yy, p[i][0], p[i][1], p[i][2], p[i][3]);
	return intp3((float)xx, p[0][0], p[0][1], p[0][2], p[0][3]);
}

double df3_value(const struct pat_params *pp, vec3 q)
{
	const struct df3_data *d = pp ? pp->df3 : NULL;
	double r = 0;
	if (!d || !d->sx || !d->sy || !d->sz)
		return 0;
	if (!(q.x >= 0 && q.x < 1 && q.y >= 0 && q.y < 1 && q.z >= 0 && q.z < 1))
		return 0;
	double xx = q.x * (double)d->sx, yy = q.y * (double)d->sy, zz = q.z * (double)d->sz;
	if (pp->df3_interp == 0) {
		size_t x = (size_t)xx, y = (size_t)yy, z = (size_t)zz;
		r = x < d->sx && y < d->sy && z < d->sz ? voxel(d, x, y, z) : 0;
	} else if (pp->df3_interp == 1) {
		size_t x1 = (size_t)xx, y1 = (size_t)yy, z1 = (size_t)zz;
		size_t x2 = (x1 + 1) % d->sx, y2 = (y1 + 1) % d->sy, z2 = (z1 + 1) % d->sz;
		xx -= floor(xx);
		yy -= floor(yy);
		zz -= floor(zz);
		double xi = 1 - xx, yi = 1 - yy;
		double f111 = voxel(d, x1, y1, z1), f112 = voxel(d, x2, y1, z1);
		double f121 = voxel(d, x1, y2, z1), f122 = voxel(d, x2, y2, z1);
		double f211 = voxel(d, x1, y1, z2), f212 = voxel(d, x2, y1, z2);
		double f221 = voxel(d, x1, y2, z2), f222 = voxel(d, x2, y2, z2);
		r = ((f111 * xi + f112 * xx) * yi + (f121 * xi + f122 * xx) * yy) * (1 - zz) +
		    ((f211 * xi + f212 * xx) * yi + (f221 * xi + f222 * xx) * yy) * zz;
	} else {
		r = tricubic(d, xx, yy, zz);
	}
	return r < 0 ? 0 : r;
}
