/* noise.c - POV-Ray 3.7's lattice noise (generators 1 and 2), its vector
 * form and turbulence.  The algorithm follows POV-Ray's description
 * (POVRAY_FACTS 6.7): a 4096-entry permutation shuffled by POV-Ray's
 * linear congruential generator hashes the integer lattice; each of the
 * eight corners around a point contributes a linear function a + b dx +
 * c dy + d dz whose coefficients come from the table in noise_tables.c,
 * weighted by the smoothstep of the fractional coordinates. */
#include "render/noise.h"

#include <stdint.h>

/* the lattice offset POV-Ray applies before masking (MINX = -10000) */
#define LATTICE_OFFSET 10000

/* the tables (noise.h), built by render_tables_init (render/tables.c) */
unsigned short noise_hash[2 * NOISE_HASH_N];
int noise_solid_perm[2 * (NOISE_SOLID_N + 1)];
vec3 noise_solid_grad[2 * (NOISE_SOLID_N + 1)];
double noise_prand[NOISE_PRAND_N];
vec3 normal_waves_src[NOISE_MAX_WAVES];
double normal_waves_freq[NOISE_MAX_WAVES];

double noise_pattern_rand(size_t i) { return noise_prand[i % NOISE_PRAND_N]; }

int noise_hash3(int x, int y, int z)
{
	return noise_hash[noise_hash[noise_hash[x & 0xfff] ^ (y & 0xfff)] ^ (z & 0xfff)];
}

/* POV-Ray's offset that keeps the lattice coordinate positive */
#define SOLID_ROLLOVER 10000000.023157213

static void solid_axis(double p, int *b0, int *b1, double *r0, double *r1)
{
	double t = p + SOLID_ROLLOVER;
	double ft = floor(t);
	long long it = fabs(ft) < 4.0e18 ? (long long)ft : 0;
	*b0 = (int)(it & (NOISE_SOLID_N - 1));
	*b1 = (*b0 + 1) & (NOISE_SOLID_N - 1);
	*r0 = t - (double)it;
	*r1 = *r0 - 1.0;
}

static double lerp(double t, double a, double b) { return a + t * (b - a); }

static double gdot(int k, double x, double y, double z)
{
	return x * noise_solid_grad[k].x + y * noise_solid_grad[k].y + z * noise_solid_grad[k].z;
}

static double solid_noise(vec3 p)
{
	int bx0, bx1, by0, by1, bz0, bz1;
	double rx0, rx1, ry0, ry1, rz0, rz1;
	solid_axis(p.x, &bx0, &bx1, &rx0, &rx1);
	solid_axis(p.y, &by0, &by1, &ry0, &ry1);
	solid_axis(p.z, &bz0, &bz1, &rz0, &rz1);
	int i = noise_solid_perm[bx0], j = noise_solid_perm[bx1];
	int b00 = noise_solid_perm[i + by0], b10 = noise_solid_perm[j + by0];
	int b01 = noise_solid_perm[i + by1], b11 = noise_solid_perm[j + by1];
	double sx = rx0 * rx0 * (3.0 - 2.0 * rx0);
	double sy = ry0 * ry0 * (3.0 - 2.0 * ry0);
	double sz = rz0 * rz0 * (3.0 - 2.0 * rz0);
	double a, b, c, d;
	a = lerp(sx, gdot(b00 + bz0, rx0, ry0, rz0), gdot(b10 + bz0, rx1, ry0, rz0));
	b = lerp(sx, gdot(b01 + bz0, rx0, ry1, rz0), gdot(b11 + bz0, rx1, ry1, rz0));
	c = lerp(sy, a, b);
	a = lerp(sx, gdot(b00 + bz1, rx0, ry0, rz1), gdot(b10 + bz1, rx1, ry0, rz1));
	b = lerp(sx, gdot(b01 + bz1, rx0, ry1, rz1), gdot(b11 + bz1, rx1, ry1, rz1));
	d = lerp(sy, a, b);
	return lerp(sz, c, d);
}

/* The lattice cell below v as POV-Ray computes it (truncation, with a
 * 1e-10 nudge for negative values), as a 12-bit index, and the offset of
 * v inside it. */
static int lattice(double v, double *frac)
{
	long long cell;
	if (!(fabs(v) < 4.0e18)) {
		/* beyond any meaningful lattice: POV-Ray's int conversion is
		 * undefined there; use cell 0 */
		*frac = 0;
		return LATTICE_OFFSET & 0xFFF;
	}
	cell = v >= 0 ? (long long)v : (long long)(v - (1 - 1.0e-10));
	*frac = v - (double)cell;
	return (int)((unsigned long long)(cell + LATTICE_OFFSET) & 0xFFFu);
}

static double scurve(double a) { return a * a * (3.0 - 2.0 * a); }

static int hash2(int a, int b) { return noise_hash[noise_hash[a] ^ b]; }

/* index of the corner's coefficients in noise_rtable */
static int coef_index(int h2, int iz) { return noise_hash[h2 ^ iz] & 0xFF; }

/* the corner's linear term: 0.5 R[k] + R[k+1] x + R[k+2] y + R[k+3] z,
 * the first coefficient being the halved slot POV-Ray fills at start-up */
static double corner(int k, double s, double x, double y, double z)
{
	const double *r = &noise_rtable[k];
	return s * (r[0] * 0.5 + r[1] * x + r[2] * y + r[3] * z);
}

struct cell {
	int ix, iy, iz;
	double x0, y0, z0, x1, y1, z1;
	double sx, sy, sz, tx, ty, tz;
	int h00, h10, h01, h11; /* hashes of (ix|jx, iy|jy) */
};

static void cell_at(vec3 p, struct cell *c)
{
	c->ix = lattice(p.x, &c->x0);
	c->iy = lattice(p.y, &c->y0);
	c->iz = lattice(p.z, &c->z0);
	c->x1 = c->x0 - 1;
	c->y1 = c->y0 - 1;
	c->z1 = c->z0 - 1;
	c->sx = scurve(c->x0);
	c->sy = scurve(c->y0);
	c->sz = scurve(c->z0);
	c->tx = 1 - c->sx;
	c->ty = 1 - c->sy;
	c->tz = 1 - c->sz;
	c->h00 = hash2(c->ix, c->iy);
	c->h10 = hash2(c->ix + 1, c->iy);
	c->h01 = hash2(c->ix, c->iy + 1);
	c->h11 = hash2(c->ix + 1, c->iy + 1);
}

double noise_value(vec3 p, int gen)
{
	struct cell c;
	if (gen == 3) {
		/* POV-Ray's bias correction of the gradient noise, clipped */
		double s = 0.5 * (1.59 * solid_noise(p) + 0.985);
		return s < 0.0 ? 0.0 : s > 1.0 ? 1.0 : s;
	}
	cell_at(p, &c);
	double txty = c.tx * c.ty, sxty = c.sx * c.ty, txsy = c.tx * c.sy, sxsy = c.sx * c.sy;
	int iz = c.iz, jz = c.iz + 1;
	double sum;
	sum = corner(coef_index(c.h00, iz), txty * c.tz, c.x0, c.y0, c.z0);
	sum += corner(coef_index(c.h10, iz), sxty * c.tz, c.x1, c.y0, c.z0);
	sum += corner(coef_index(c.h01, iz), txsy * c.tz, c.x0, c.y1, c.z0);
	sum += corner(coef_index(c.h11, iz), sxsy * c.tz, c.x1, c.y1, c.z0);
	sum += corner(coef_index(c.h00, jz), txty * c.sz, c.x0, c.y0, c.z1);
	sum += corner(coef_index(c.h10, jz), sxty * c.sz, c.x1, c.y0, c.z1);
	sum += corner(coef_index(c.h01, jz), txsy * c.sz, c.x0, c.y1, c.z1);
	sum += corner(coef_index(c.h11, jz), sxsy * c.sz, c.x1, c.y1, c.z1);
	if (gen == 1) {
		sum = sum + 0.5;
	} else {
		/* POV-Ray's measured range of the raw sum, mapped onto [0,1] */
		sum += 1.05242;
		sum *= 0.48985582;
	}
	if (sum < 0.0)
		sum = 0.0;
	if (sum > 1.0)
		sum = 1.0;
	return sum;
}

/* one corner's three components: coefficient groups k, k+4, k+8 */
static void dcorner(double r[3], int k, double s, double x, double y, double z, int first)
{
	for (int i = 0; i < 3; i++) {
		double v = corner(k + 4 * i, s, x, y, z);
		r[i] = first ? v : r[i] + v;
	}
}

vec3 noise_dvec(vec3 p)
{
	struct cell c;
	double r[3];
	cell_at(p, &c);
	double txty = c.tx * c.ty, sxty = c.sx * c.ty, txsy = c.tx * c.sy, sxsy = c.sx * c.sy;
	int iz = c.iz, jz = c.iz + 1;
	/* POV-Ray's corner order for the vector form */
	dcorner(r, coef_index(c.h00, iz), txty * c.tz, c.x0, c.y0, c.z0, 1);
	dcorner(r, coef_index(c.h10, iz), sxty * c.tz, c.x1, c.y0, c.z0, 0);
	dcorner(r, coef_index(c.h11, iz), sxsy * c.tz, c.x1, c.y1, c.z0, 0);
	dcorner(r, coef_index(c.h01, iz), txsy * c.tz, c.x0, c.y1, c.z0, 0);
	dcorner(r, coef_index(c.h01, jz), txsy * c.sz, c.x0, c.y1, c.z1, 0);
	dcorner(r, coef_index(c.h11, jz), sxsy * c.sz, c.x1, c.y1, c.z1, 0);
	dcorner(r, coef_index(c.h10, jz), sxty * c.sz, c.x1, c.y0, c.z1, 0);
	dcorner(r, coef_index(c.h00, jz), txty * c.sz, c.x0, c.y0, c.z1, 0);
	return v3(r[0], r[1], r[2]);
}

double noise_turbulence(vec3 p, const struct noise_turb *t, int gen)
{
	double value, l, o;
	if (gen > 1) {
		value = 2.0 * noise_value(p, gen) - 0.5;
		value = value < 0 ? 0 : value > 1 ? 1 : value;
	} else {
		value = noise_value(p, gen);
	}
	l = t->lambda;
	o = t->omega;
	for (int i = 2; i <= t->octaves; i++) {
		vec3 q = v3_scale(p, l);
		if (gen > 1)
			value += o * (2.0 * noise_value(q, gen) - 0.5);
		else
			value += o * noise_value(q, gen);
		if (i < t->octaves) {
			l *= t->lambda;
			o *= t->omega;
		}
	}
	return value;
}

vec3 noise_dturbulence(vec3 p, const struct noise_turb *t)
{
	vec3 r = noise_dvec(p);
	double l = t->lambda, o = t->omega;
	for (int i = 2; i <= t->octaves; i++) {
		vec3 v = noise_dvec(v3_scale(p, l));
		r.x += o * v.x;
		r.y += o * v.y;
		r.z += o * v.z;
		if (i < t->octaves) {
			l *= t->lambda;
			o *= t->omega;
		}
	}
	return r;
}
