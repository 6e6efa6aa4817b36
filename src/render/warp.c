/* warp.c - POV-Ray 3.7's warps (its warps.cpp; the code is strahl's):
 * repeat, black_hole, turbulence, cylindrical, spherical, toroidal,
 * planar and cubic, each in the space of the transforms written before it. */
#include "render/warp.h"

#include <math.h>

#include "render/noise.h"

#define WARP_EPSILON 1.0e-10
#define COORDINATE_LIMIT 1.0e17

static vec3 repeat(const struct pat_warp *w, vec3 p)
{
	double c[3] = { p.x, p.y, p.z };
	const double fl[3] = { w->flip.x, w->flip.y, w->flip.z };
	int axis = w->axis;
	float blk = (float)floor(c[axis] / (double)w->width);
	c[axis] = c[axis] - (double)(blk * w->width);
	if (pattern_int(blk) & 1) {
		for (int i = 0; i < 3; i++)
			c[i] *= fl[i];
		if (fl[axis] < 0)
			c[axis] = (double)w->width + c[axis];
	}
	return v3(c[0] + blk * w->v.x, c[1] + blk * w->v.y, c[2] + blk * w->v.z);
}

static vec3 black_hole(const struct pat_warp *w, vec3 p)
{
	vec3 c = w->v;
	if (w->has_repeat) {
		int bx = 0, by = 0, bz = 0;
		vec3 r = w->bh_repeat;
		if (r.x >= WARP_EPSILON)
			bx = pattern_int(floor(p.x / r.x));
		if (r.y >= WARP_EPSILON)
			by = pattern_int(floor(p.y / r.y));
		if (r.z >= WARP_EPSILON)
			bz = pattern_int(floor(p.z / r.z));
		if (w->has_turb) {
			size_t seed = (size_t)noise_hash3(bx, by, bz);
			c.x += noise_pattern_rand(seed) * w->bh_turb.x;
			c.y += noise_pattern_rand(seed + 1) * w->bh_turb.y;
			c.z += noise_pattern_rand(seed + 2) * w->bh_turb.z;
		}
		c.x += r.x * bx;
		c.y += r.y * by;
		c.z += r.z * bz;
	}
	vec3 d = v3_sub(p, c);
	double len = v3_len(d);
	if (len >= w->radius || w->bh_type != 0)
		return p;
	len = (w->radius - len) / w->radius;
	double s = pow(len, w->falloff) * w->strength;
	if (s > 1.0)
		s = 1.0;
	return v3_add(p, v3_scale(d, w->inverse ? -s : s));
}

/* the angle of (x, z) around y from +x, 0..2 pi */
static double angle(double x, double z, double len)
{
	double theta;
	if (z == 0.0) {
		theta = x > 0 ? 0.0 : M_PI;
	} else {
		theta = acos(x / len);
		if (z < 0.0)
			theta = 2 * M_PI - theta;
	}
	return theta;
}

/* (x, y, z) of the mapped point into the warp's orientation */
static vec3 orient(const struct pat_warp *w, double x, double y, double z)
{
	vec3 o = w->orientation;
	if (o.x == 0.0 && o.y == 0.0 && o.z == 1.0)
		return v3(x, y, z);
	return v3(o.x * z + o.y * x + o.z * x, o.x * y + o.y * -z + o.z * y, o.x * -x + o.y * y + o.z * z);
}

static double dist_scale(double de, double len)
{
	return de == 1.0 ? len : de != 0.0 ? pow(len, de) : 1.0;
}

static vec3 cylindrical(const struct pat_warp *w, vec3 p)
{
	double len = sqrt(p.x * p.x + p.z * p.z);
	if (len == 0.0)
		return p;
	double theta = angle(p.x, p.z, len) / (2 * M_PI);
	if (w->dist_exp != 0.0)
		theta *= dist_scale(w->dist_exp, len);
	return orient(w, theta, p.y, len);
}

static vec3 spherical(const struct pat_warp *w, vec3 p)
{
	double dist = sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
	if (dist == 0.0)
		return p;
	double x = p.x / dist, y = p.y / dist, z = p.z / dist;
	double phi = 0.5 + asin(y) / M_PI, len = sqrt(x * x + z * z);
	double theta = len == 0.0 ? 0 : angle(x, z, len) / (2 * M_PI);
	if (w->dist_exp != 0.0) {
		double s = dist_scale(w->dist_exp, dist);
		theta *= s;
		phi *= s;
	}
	return orient(w, theta, phi, dist);
}

static vec3 toroidal(const struct pat_warp *w, vec3 p)
{
	double len = sqrt(p.x * p.x + p.z * p.z);
	if (len == 0.0)
		return p;
	double theta = 0.0 - angle(p.x, p.z, len);
	double x = len - w->major_radius;
	len = sqrt(x * x + p.y * p.y);
	double phi = acos(-x / len);
	if (p.y > 0.0)
		phi = 2 * M_PI - phi;
	theta /= -(2 * M_PI);
	phi /= 2 * M_PI;
	if (w->dist_exp != 0.0) {
		double s = dist_scale(w->dist_exp, len);
		theta *= s;
		phi *= s;
	}
	return orient(w, theta, phi, len);
}

static vec3 cubic(vec3 p)
{
	double x = p.x, y = p.y, z = p.z;
	double ax = fabs(x), ay = fabs(y), az = fabs(z);
	if (x >= 0 && x >= ay && x >= az)
		return v3(0.75 - 0.25 * (z / x + 1.0) / 2.0, 1.0 / 3.0 + (1.0 / 3.0) * (y / x + 1.0) / 2.0, x);
	if (y >= 0 && y >= ax && y >= az)
		return v3(0.25 + 0.25 * (x / y + 1.0) / 2.0, 1.0 - (1.0 / 3.0) * (z / y + 1.0) / 2.0, y);
	if (z >= 0 && z >= ax && z >= ay)
		return v3(0.25 + 0.25 * (x / z + 1.0) / 2.0, 1.0 / 3.0 + (1.0 / 3.0) * (y / z + 1.0) / 2.0, z);
	if (x < 0 && x <= -ay && x <= -az) {
		x = -x;
		return v3(0.25 * (z / x + 1.0) / 2.0, 1.0 / 3.0 + (1.0 / 3.0) * (y / x + 1.0) / 2.0, x);
	}
	if (y < 0 && y <= -ax && y <= -az) {
		y = -y;
		return v3(0.25 + 0.25 * (x / y + 1.0) / 2.0, (1.0 / 3.0) * (z / y + 1.0) / 2.0, y);
	}
	z = -z;
	return v3(1.0 - 0.25 * (x / z + 1.0) / 2.0, 1.0 / 3.0 + (1.0 / 3.0) * (y / z + 1.0) / 2.0, z);
}

static vec3 warp_one(const struct pat_warp *w, vec3 p)
{
	switch (w->kind) {
	case WARP_REPEAT: return repeat(w, p);
	case WARP_BLACK_HOLE: return black_hole(w, p);
	case WARP_TURBULENCE: {
		struct noise_turb t = { w->octaves, w->omega, w->lambda };
		vec3 d = noise_dturbulence(p, &t);
		return v3(p.x + d.x * w->v.x, p.y + d.y * w->v.y, p.z + d.z * w->v.z);
	}
	case WARP_CYLINDRICAL: return cylindrical(w, p);
	case WARP_SPHERICAL: return spherical(w, p);
	case WARP_TOROIDAL: return toroidal(w, p);
	case WARP_PLANAR: return orient(w, p.x, p.y, w->offset);
	case WARP_CUBIC: return cubic(p);
	}
	return p;
}

static double clamp_coord(double v)
{
	return v > COORDINATE_LIMIT ? COORDINATE_LIMIT : v < -COORDINATE_LIMIT ? -COORDINATE_LIMIT : v;
}

vec3 warp_point_list(size_t n, const struct pat_warp *w, vec3 q)
{
	for (size_t i = n; i-- > 0;) {
		const struct pat_warp *x = &w[i];
		if (x->space)
			q = xf_point(x->space->m, q);
		q = warp_one(x, q);
		if (x->space)
			q = xf_point(x->space->inv, q);
	}
	return q;
}

vec3 warp_clamp(vec3 q)
{
	return v3(clamp_coord(q.x), clamp_coord(q.y), clamp_coord(q.z));
}
