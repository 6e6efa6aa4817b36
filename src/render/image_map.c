/* image_map.c - looking up an image at a pattern-space point: POV-Ray
 * 3.7's image_map, image_pattern and bump_map (its imageutil rules: the
 * map types, the interpolations, once, filter and transmit, as its
 * documentation and its pictures show them). */
#include <math.h>

#include "render/image_map.h"

#define IMG_EPS 1e-10

static double wrap_to(double v, double m)
{
	double r = fmod(v, m);
	if (r < 0)
		r += m;
	if (r >= m)
		r -= m;
	return r;
}

/* angle of (x, z) around y as a fraction 0..1 (0 along +x, rising to +z) */
static double turn_of(double x, double z, double len)
{
	double a;
	if (z == 0)
		a = x > 0 ? 0 : M_PI;
	else {
		a = acos(x / len);
		if (z < 0)
			a = 2 * M_PI - a;
	}
	return a / (2 * M_PI);
}

/* the map types: p -> (u, v) in pixels; false: p is off the image */
static bool map_planar(const struct image_map *m, vec3 p, double *u, double *v)
{
	/* POV-Ray's orientation <1,-1,0>: x gives u, y gives v */
	if (m->once && (p.x < 0 || p.x > 1 || p.y < 0 || p.y > 1))
		return false;
	*u = fmod(p.x * m->width, m->width);
	*v = fmod(p.y * m->height, m->height);
	return true;
}

static bool map_spherical(const struct image_map *m, vec3 p, double *u, double *v)
{
	double len = sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
	if (len == 0)
		return false;
	double x = p.x / len, y = p.y / len, z = p.z / len;
	double r = sqrt(x * x + z * z);
	*u = (r == 0 ? 0 : turn_of(x, z, r)) * m->width;
	*v = (0.5 + asin(y) / M_PI) * m->height;
	return true;
}

static bool map_cylindrical(const struct image_map *m, vec3 p, double *u, double *v)
{
	if (m->once && (p.y < 0 || p.y > 1))
		return false;
	*v = fmod(p.y * m->height, m->height);
	double len = sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
	if (len == 0)
		return false;
	double x = p.x / len, z = p.z / len, r = sqrt(x * x + z * z);
	if (r == 0)
		return false;
	*u = turn_of(x, z, r) * m->width;
	return true;
}

static bool map_torus(const struct image_map *m, vec3 p, double *u, double *v)
{
	double len = sqrt(p.x * p.x + p.z * p.z);
	if (len == 0)
		return false;
	double theta = -turn_of(p.x, p.z, len);
	double x = len - 1.0; /* the major radius is 1 */
	double l2 = sqrt(x * x + p.y * p.y);
	double phi = acos(-x / l2);
	if (p.y > 0)
		phi = 2 * M_PI - phi;
	*u = -theta * m->width;
	*v = phi / (2 * M_PI) * m->height;
	return true;
}

/* the pixel coordinates of p (x right, y down from the top row); false
 * when p is off the image */
static bool map_pos(const struct image_map *m, vec3 p, double *x, double *y)
{
	double u = 0, v = 0;
	bool on;
	switch (m->map_type) {
	case 1: on = map_spherical(m, p, &u, &v); break;
	case 2: on = map_cylindrical(m, p, &u, &v); break;
	case 5: on = map_torus(m, p, &u, &v); break;
	default: on = map_planar(m, p, &u, &v); break;
	}
	if (!on)
		return false;
	u += m->off_u + IMG_EPS;
	v += m->off_v + IMG_EPS;
	int w = m->img->width, h = m->img->height;
	if (m->once && (u >= w || v >= h || u < 0 || v < 0))
		return false;
	*x = wrap_to(u, w);
	*y = wrap_to(-v, h);
	return true;
}

/* one pixel (r g b filter transmit) and its palette index (-1: none) */
static struct colour texel(const struct image_map *m, double fx, double fy, int *index)
{
	const struct image_data *im = m->img;
	int w = im->width, h = im->height, ix, iy;
	struct colour c;
	if (m->once) {
		ix = fx < 0 ? 0 : fx >= w ? w - 1 : (int)fx;
		iy = fy < 0 ? 0 : fy >= h ? h - 1 : (int)fy;
	} else {
		ix = (int)wrap_to(fx, w);
		iy = (int)wrap_to(fy, h);
	}
	size_t at = (size_t)iy * (size_t)w + (size_t)ix;
	if (im->index && m->pal5) {
		const float *e = m->pal5 + 5 * im->index[at];
		c.r = e[0];
		c.g = e[1];
		c.b = e[2];
		c.f = e[3];
		c.t = e[4];
		*index = im->index[at];
		return c;
	}
	const float *q = im->px + 4 * at;
	c.r = q[0];
	c.g = q[1];
	c.b = q[2];
	c.f = m->all_filter;
	c.t = (im->has_alpha ? 1.0 - (double)q[3] : 0.0) + m->all_transmit;
	*index = -1;
	return c;
}

static void add_scaled(struct colour *a, struct colour c, double k)
{
	a->r += c.r * k;
	a->g += c.g * k;
	a->b += c.b * k;
	a->f += c.f * k;
	a->t += c.t * k;
}

static void cubic_weights(double w[4], double x)
{
	double p = x - (int)x, q = 1 - p;
	w[0] = -0.5 * p * q * q;
	w[1] = 0.5 * q * (q * (3 * p + 1) + 1);
	w[2] = 0.5 * p * (p * (3 * q + 1) + 1);
	w[3] = -0.5 * q * p * p;
}

static struct colour bicubic(const struct image_map *m, double x, double y, int *index)
{
	struct colour acc = { 0, 0, 0, 0, 0 };
	double wx[4], wy[4], idx = 0;
	x += 0.5;
	y += 0.5;
	int ix = (int)x, iy = (int)y;
	cubic_weights(wx, x);
	cubic_weights(wy, y);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			int k;
			struct colour c = texel(m, ix + i - 2, iy + j - 2, &k);
			double f = wx[i] * wy[j];
			add_scaled(&acc, c, f);
			idx += k * f;
		}
	*index = (int)idx;
	return acc;
}

/* bilinear (2) and normalized distance (4) over the four nearest pixels */
static struct colour four_corners(const struct image_map *m, double x, double y, int *index)
{
	struct colour acc = { 0, 0, 0, 0, 0 }, c[4];
	int k[4];
	double f[4], idx = 0;
	x += 0.5;
	y += 0.5;
	int ix = (int)x, iy = (int)y;
	c[0] = texel(m, ix, iy, &k[0]);
	c[1] = texel(m, ix - 1, iy, &k[1]);
	c[2] = texel(m, ix, iy - 1, &k[2]);
	c[3] = texel(m, ix - 1, iy - 1, &k[3]);
	double p = x - ix, q = y - iy;
	if (m->interpolate == 4) {
		double w[4], sum = 0;
		w[0] = 1.0 / ((1 - p) * (1 - p) + (1 - q) * (1 - q));
		w[1] = 1.0 / (p * p + (1 - q) * (1 - q));
		w[2] = 1.0 / ((1 - p) * (1 - p) + q * q);
		w[3] = 1.0 / (p * p + q * q);
		for (int i = 0; i < 4; i++)
			sum += w[i];
		for (int i = 0; i < 4; i++)
			f[i] = w[i] / sum;
	} else {
		f[0] = p * q;
		f[1] = (1 - p) * q;
		f[2] = p * (1 - q);
		f[3] = (1 - p) * (1 - q);
	}
	for (int i = 0; i < 4; i++) {
		add_scaled(&acc, c[i], f[i]);
		idx += k[i] * f[i];
	}
	*index = (int)idx;
	return acc;
}

static struct colour colour_at(const struct image_map *m, double x, double y, int *index)
{
	switch (m->interpolate) {
	case 2:
	case 4:
		return four_corners(m, x, y, index);
	case 3:
		return bicubic(m, x, y, index);
	default:
		return texel(m, x, y, index);
	}
}

struct colour image_map_colour(const struct image_map *m, vec3 p)
{
	double x, y;
	int index;
	if (!map_pos(m, p, &x, &y)) {
		struct colour clear = { 1, 1, 1, 0, 1 };
		return clear;
	}
	return colour_at(m, x, y, &index);
}

int image_map_index(const struct image_map *m, vec3 p)
{
	double x, y;
	int index;
	if (!map_pos(m, p, &x, &y))
		return 0;
	struct colour c = colour_at(m, x, y, &index);
	if (index != -1)
		return index;
	double v = (double)(float)c.r * 255.0; /* POV-Ray's colour is single precision */
	return v < 0 ? 0 : v > 1e6 ? 1000000 : (int)v;
}

static double grey_of(struct colour c)
{
	return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b;
}

double image_map_value(const struct image_map *m, vec3 p)
{
	double x, y, v;
	int index;
	if (!map_pos(m, p, &x, &y))
		return 0;
	struct colour c = colour_at(m, x, y, &index);
	/* POV-Ray 3.7 takes the colour whatever use_index says; use_alpha
	 * takes the transmit (the red channel of an image without alpha) */
	if (m->use == IMG_USE_ALPHA)
		v = m->img->has_alpha ? c.t : c.r;
	else
		v = grey_of(c);
	return v < 0 ? 0 : v > 1 ? 1 : v;
}

static double bump_height(struct colour c, int index, bool use_colour)
{
	return use_colour ? grey_of(c) : (double)index;
}

vec3 image_map_bump(const struct image_map *m, vec3 p, vec3 N, double amount)
{
	double x, y;
	int i1, i2, i3;
	if (!map_pos(m, p, &x, &y))
		return N;
	double w = m->img->width, h = m->img->height;
	struct colour c1 = colour_at(m, x, y, &i1);
	x -= 1;
	y += 1;
	if (x < 0)
		x += w;
	else if (x >= w)
		x -= w;
	if (y < 0)
		y += h;
	else if (y >= h)
		y -= h;
	struct colour c2 = colour_at(m, x, y, &i2);
	x += 2;
	if (x < 0)
		x += w;
	else if (x >= w)
		x -= w;
	struct colour c3 = colour_at(m, x, y, &i3);
	bool col = m->use == IMG_USE_COLOUR || i1 == -1 || i2 == -1 || i3 == -1;
	/* the triangle (0, h1, 0), (-1, h2, 1), (1, h3, 1) and its normal */
	vec3 p1 = v3(0, amount * bump_height(c1, i1, col), 0);
	vec3 p2 = v3(-1, amount * bump_height(c2, i2, col), 1);
	vec3 p3 = v3(1, amount * bump_height(c3, i3, col), 1);
	vec3 xp = v3_sub(p1, p2), yp = v3_sub(p3, p2);
	vec3 b = v3_norm(v3_cross(yp, xp));
	/* a frame around N: N is its y axis */
	vec3 ya = N, xa = v3_cross(ya, v3(0, 1, 0));
	double len = v3_len(xa);
	if (len < IMG_EPS) {
		ya = fabs(N.y - 1.0) < IMG_EPS ? v3(0, 1, 0) : v3(0, -1, 0);
		xa = v3(1, 0, 0);
		len = 1;
	}
	xa = v3_scale(xa, 1.0 / len);
	vec3 za = v3_norm(v3_cross(xa, ya));
	return v3_sub(v3_add(v3_scale(xa, b.x), v3_scale(ya, b.y)), v3_scale(za, b.z));
}
