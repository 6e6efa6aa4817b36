/* pigment.c - patterns (checker, gradient and POV-Ray's noise-based
 * solid patterns) with turbulence, waves and colour maps
 * (POVRAY_FACTS 6.1-6.7). */
#include "render/pigment.h"

#include <stdlib.h>
#include <string.h>

#include "render/df3.h"
#include "render/fnctx.h"
#include "render/image_map.h"
#include "render/noise.h"
#include "render/pattern.h"
#include "render/warp.h"

static const struct colour C_BLACK_PIG = { 0, 0, 0, 0, 0 };

/* sin(2 pi frac(v)), computed the way POV-Ray's cycloidal() does */
static double cycloidal(double v)
{
	if (v >= 0.0)
		return sin((v - floor(v)) * 50000.0 / 50000.0 * (2 * M_PI));
	return -sin((-(v + floor(-v))) * 50000.0 / 50000.0 * (2 * M_PI));
}

static double triangle_wave(double v)
{
	double off = v >= 0.0 ? v - floor(v) : v + 1.0 + floor(fabs(v));
	return off >= 0.5 ? 2.0 * (1.0 - off) : 2.0 * off;
}

static double wave(const struct rpig *p, double v)
{
	switch (p->wave) {
	case WAVE_SINE: return 0.5 * (1 + cycloidal(v));
	case WAVE_TRIANGLE: return triangle_wave(v);
	case WAVE_SCALLOP: return fabs(cycloidal(v * 0.5));
	case WAVE_CUBIC: return v * v * (3 - 2 * v);
	case WAVE_POLY: return pow(v, p->exponent);
	case WAVE_RAMP:
	default: return v;
	}
}

static struct noise_turb turb_of(const struct rpig *p)
{
	struct noise_turb t;
	t.octaves = p->octaves;
	t.omega = p->omega;
	t.lambda = p->lambda;
	return t;
}

static double granite(vec3 q, int gen)
{
	double sum = 0.0, freq = 1.0;
	vec3 base = v3_scale(q, 4.0);
	for (int i = 0; i < 6; freq *= 2.0, i++) {
		double n = noise_value(v3_scale(base, freq), gen), t;
		if (gen == 1) {
			t = fabs(0.5 - n);
		} else {
			t = fabs(1.0 - 2.0 * n);
			if (t > 0.5)
				t = 0.5;
		}
		sum += t / freq;
	}
	return sum;
}

static double wood(const struct rpig *p, vec3 q)
{
	double px = 0, py = 0;
	if (p->has_turb) {
		struct noise_turb t = turb_of(p);
		vec3 w = noise_dturbulence(q, &t);
		px = cycloidal((q.x + w.x) * p->turbulence.x);
		py = cycloidal((q.y + w.y) * p->turbulence.y);
	}
	px += q.x;
	py += q.y;
	return sqrt(px * px + py * py);
}

static double agate(const struct rpig *p, vec3 q)
{
	struct noise_turb t = turb_of(p);
	double tv = p->agate_turb * noise_turbulence(q, &t, p->noise_gen);
	double v = 0.5 * (cycloidal(1.3 * tv + 1.1 * q.z) + 1.0);
	if (v < 0.0)
		return 0.0;
	if (v > 1.0)
		v = 1.0;
	return pow(v, 0.77);
}

/* ten octaves of (clipped) noise, halved */
static double wrinkles(vec3 q, int gen)
{
	double lambda = 2.0, omega = 0.5, v, n;
	if (gen > 1) {
		n = noise_value(q, gen) * 2.0 - 0.5;
		v = n < 0 ? 0 : n > 1 ? 1 : n;
	} else {
		v = noise_value(q, gen);
	}
	for (int i = 1; i < 10; i++) {
		vec3 t = v3_scale(q, lambda);
		if (gen > 1) {
			n = noise_value(t, gen) * 2.0 - 0.5;
			v += omega * (n < 0 ? 0 : n > 1 ? 1 : n);
		} else {
			v += omega * noise_value(t, gen);
		}
		lambda *= 2.0;
		omega *= 0.5;
	}
	return v / 2.0;
}

/* 1 at the centre falling to 0 at distance 1, 0 beyond */
static double clip_density(double r)
{
	return r < 0.0 ? 1.0 : r > 1.0 ? 0.0 : 1.0 - r;
}

static double spiral(const struct rpig *p, vec3 q)
{
	double t = 0, phi = 0;
	if (p->has_turb) {
		struct noise_turb nt = turb_of(p);
		t = p->turbulence.x * noise_turbulence(q, &nt, p->noise_gen);
	}
	double rad = sqrt(q.x * q.x + q.y * q.y);
	if (rad != 0.0)
		phi = q.x < 0.0 ? 3.0 * M_PI_2 - asin(q.y / rad) : M_PI_2 + asin(q.y / rad);
	double v = q.z + rad + p->arms * phi / (2 * M_PI) + t;
	if (p->kind == PAT_SPIRAL1)
		return v;
	return triangle_wave(rad) + triangle_wave(v);
}

/* POV-Ray's hexagon tiling: 0, 1 or 2 */
static double hexagon(vec3 q)
{
	static const signed char plain[2][6] = {
		/* xm 0 and 5 */ { 0, 1, 1, 2, 2, 0 },
		/* xm 2 and 3 */ { 2, 2, 0, 0, 1, 1 },
	};
	static const signed char below[6] = { 0, 2, 1, 0, 2, 1 }, above[6] = { 2, 1, 0, 2, 1, 0 };
	double x = fabs(q.x), z = q.z < 0.0 ? 5.196152424 - fabs(q.z) : q.z;
	double xs = x / 0.5, zs = z / 0.866025404;
	xs -= floor(xs / 6.0) * 6.0;
	zs -= floor(zs / 6.0) * 6.0;
	int xm = (int)floor(xs) % 6, zm = (int)floor(zs) % 6;
	if (xm < 0 || zm < 0)
		return 0;
	switch (xm) {
	case 0: case 5: return plain[0][zm];
	case 2: case 3: return plain[1][zm];
	default: {
		/* blocks split diagonally by the hexagons' slanted edges */
		double xl = xs - xm, zl = zs - zm;
		if ((xm + zm) % 2 == 1)
			xl = 1.0 - xl;
		if (xl == 0.0)
			xl = 0.0001;
		return zl / xl < 1.0 ? below[zm] : above[zm];
	}
	}
}

/* the distance measure of crackle's metric: squared for 2 */
static double crackle_dist(vec3 d, double metric)
{
	if (metric == 2)
		return d.x * d.x + d.y * d.y + d.z * d.z;
	if (metric == 1)
		return fabs(d.x) + fabs(d.y) + fabs(d.z);
	return pow(fabs(d.x), metric) + pow(fabs(d.y), metric) + pow(fabs(d.z), metric);
}

/* POV-Ray's crackle: one random point per unit cell; the form weights the
 * distances to the nearest three points among the cell's 81 neighbours
 * (the 5x5x5 block less the cells two away on more than one axis). */
static double crackle(const struct rpig *p, vec3 q)
{
	double metric = p->crackle_metric, d[3], best = 0;
	int fx = (int)floor(q.x - 1e-10), fy = (int)floor(q.y - 1e-10), fz = (int)floor(q.z - 1e-10);
	vec3 near = v3(0, 0, 0);
	int n = 0;
	for (int ax = -2; ax <= 2; ax++)
		for (int ay = -2; ay <= 2; ay++)
			for (int az = -2; az <= 2; az++) {
				if ((abs(ax) == 2) + (abs(ay) == 2) + (abs(az) == 2) > 1)
					continue;
				int cx = fx + ax, cy = fy + ay, cz = fz + az;
				size_t seed = (size_t)noise_hash3(cx & 0xFFF, cy & 0xFFF, cz & 0xFFF);
				vec3 c = v3(cx + noise_pattern_rand(seed), cy + noise_pattern_rand(seed + 1),
					    cz + noise_pattern_rand(seed + 2));
				double s = crackle_dist(v3_sub(c, q), metric);
				if (n < 3) {
					/* the first three, kept sorted */
					d[n] = s;
					if (n == 0 || s < best) {
						best = s;
						near = c;
					}
					for (int k = n; k > 0 && d[k] < d[k - 1]; k--) {
						double t = d[k];
						d[k] = d[k - 1];
						d[k - 1] = t;
					}
					n++;
				} else if (s < d[0]) {
					d[2] = d[1];
					d[1] = d[0];
					d[0] = s;
					near = c;
				} else if (s < d[1]) {
					d[2] = d[1];
					d[1] = s;
				} else if (s < d[2]) {
					d[2] = s;
				}
			}
	double off = p->crackle_offset;
	if (off != 0) {
		double a = metric == 2 ? off * off : metric == 1 ? off : pow(off, metric);
		d[0] += a;
		d[1] += a;
		d[2] += a;
	}
	double tf;
	vec3 f = p->crackle_form;
	if (p->crackle_solid)
		tf = noise_value(near, p->noise_gen);
	else if (metric == 2)
		tf = f.x * sqrt(d[0]) + f.y * sqrt(d[1]) + f.z * sqrt(d[2]);
	else if (metric == 1)
		tf = f.x * d[0] + f.y * d[1] + f.z * d[2];
	else
		tf = f.x * pow(d[0], 1 / metric) + f.y * pow(d[1], 1 / metric) + f.z * pow(d[2], 1 / metric);
	return tf < 0 ? 0 : tf > 1 ? 1 : tf;
}

/* the raw pattern value before frequency, phase and wave */
static double raw_value(const struct rpig *p, vec3 q, const struct pat_isect *x)
{
	switch (p->kind) {
	case PAT_CHECKER: {
		/* the pattern-space offset POV-Ray uses so that integer planes fall
		 * into the cell above them */
		const double eps = 1e-10;
		double s = floor(q.x + eps) + floor(q.y + eps) + floor(q.z + eps);
		return fabs(fmod(s, 2.0));
	}
	case PAT_GRADIENT: {
		double v = v3_dot(q, p->vector);
		return v > 1 ? fmod(v, 1.0) : v;
	}
	case PAT_BOZO:
	case PAT_SPOTTED:
		return noise_value(q, p->noise_gen);
	case PAT_GRANITE:
		return granite(q, p->noise_gen);
	case PAT_MARBLE: {
		double t = 0;
		if (p->has_turb) {
			struct noise_turb nt = turb_of(p);
			t = p->turbulence.x * noise_turbulence(q, &nt, p->noise_gen);
		}
		return q.x + t;
	}
	case PAT_WOOD:
		return wood(p, q);
	case PAT_AGATE:
		return agate(p, q);
	case PAT_LEOPARD: {
		double s = (sin(q.x) + sin(q.y) + sin(q.z)) / 3.0;
		return s * s;
	}
	case PAT_ONION:
		return fmod(sqrt(q.x * q.x + q.y * q.y + q.z * q.z), 1.0);
	case PAT_WRINKLES:
		return wrinkles(q, p->noise_gen);
	case PAT_RADIAL:
		if (fabs(q.x) < 0.001 && fabs(q.z) < 0.001)
			return 0.25;
		return 0.25 + (atan2(q.x, q.z) + M_PI) / (2 * M_PI);
	case PAT_PLANAR:
		return clip_density(fabs(q.y));
	case PAT_SPHERICAL:
		return clip_density(sqrt(q.x * q.x + q.y * q.y + q.z * q.z));
	case PAT_CYLINDRICAL:
		return clip_density(sqrt(q.x * q.x + q.z * q.z));
	case PAT_BOXED:
		return clip_density(fmax(fabs(q.x), fmax(fabs(q.y), fabs(q.z))));
	case PAT_SPIRAL1:
	case PAT_SPIRAL2:
		return spiral(p, q);
	case PAT_HEXAGON:
		return hexagon(q);
	case PAT_CRACKLE:
		return crackle(p, q);
	case PAT_FUNCTION: {
		static const struct fn_pig_hook hook = { pig_eval, pig_value };
		return fn_pattern_value(p, q, &hook);
	}
	case PAT_IMAGE_PATTERN:
		return image_map_value(p->pp->image, q);
	case PAT_DENSITY_FILE:
		return df3_value(p->pp, q); /* render/df3.h */
	case PAT_PIGMENT: {
		/* pigment_pattern: the grey of its pigment */
		if (!p->sub)
			return 0;
		struct colour c = pig_eval_x(p->sub, q, x);
		return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b;
	}
	case PAT_OBJECT:
		return pattern_object(p, q);
	case PAT_SLOPE:
		return x ? pattern_slope(p->pp->slope, q, x) : 0.0;
	case PAT_AOI:
		return x ? pattern_aoi(x) : 0.0;
	default:
		return pattern_value(p, q);
	}
}

/* the centred-world point P in p's pattern space, warped (POV-Ray's
 * Warp_EPoint) */
static vec3 pattern_point(const struct rpig *p, vec3 P)
{
	vec3 q = p->has_xf ? xf_point(p->inv, P) : P;
	if (p->nwarps)
		q = warp_point_list(p->nwarps, p->warps, q);
	/* the classic turbulence warp displaces the point, except for marble
	 * and wood, which use turbulence in their own formula (POV-Ray's
	 * Warp_EPoint; the spirals and agate use it both ways) */
	if (p->has_turb && p->kind != PAT_MARBLE && p->kind != PAT_WOOD &&
	    (p->turbulence.x != 0 || p->turbulence.y != 0 || p->turbulence.z != 0)) {
		struct noise_turb t = turb_of(p);
		vec3 d = noise_dturbulence(q, &t);
		q.x += d.x * p->turbulence.x;
		q.y += d.y * p->turbulence.y;
		q.z += d.z * p->turbulence.z;
	}
	if (p->nwarps)
		q = warp_clamp(q);
	return q;
}

/* the pattern's value at the warped pattern-space point q */
static double value_at(const struct rpig *p, vec3 q, const struct pat_isect *x)
{
	double v = raw_value(p, q, x);
	if (p->frequency != 0) {
		v = fmod(v * p->frequency + p->phase, 1.00001);
	}
	if (v < 0)
		v -= floor(v);
	return wave(p, v);
}

vec3 pig_point(const struct rpig *p, vec3 P)
{
	return pattern_point(p, P);
}

int pig_material(const struct rpig *p, vec3 P)
{
	return image_map_index(p->pp->image, pattern_point(p, P));
}

double pig_value_x(const struct rpig *p, vec3 P, const struct pat_isect *x)
{
	return value_at(p, pattern_point(p, P), x);
}

double pig_value(const struct rpig *p, vec3 P)
{
	return value_at(p, pattern_point(p, P), NULL);
}

static struct colour entry_colour(const struct rmap_entry *e, vec3 P, const struct pat_isect *x)
{
	return e->pig ? pig_eval_x(e->pig, P, x) : e->colour;
}

static struct colour map_at(const struct rpig *p, double v, vec3 P, const struct pat_isect *x)
{
	size_t n = p->nmap;
	if (n == 0) {
		struct colour c = { 0, 0, 0, 0, 0 };
		return c;
	}
	if (v >= p->map[n - 1].value)
		return entry_colour(&p->map[n - 1], P, x);
	size_t i = 0;
	while (i < n && p->map[i].value < v)
		i++;
	if (i == 0)
		return entry_colour(&p->map[0], P, x);
	const struct rmap_entry *a = &p->map[i - 1], *b = &p->map[i];
	double span = b->value - a->value;
	if (!(span > 0))
		return entry_colour(b, P, x);
	double f = (v - a->value) / span;
	struct colour ca = entry_colour(a, P, x), cb = entry_colour(b, P, x), c;
	c.r = ca.r + f * (cb.r - ca.r);
	c.g = ca.g + f * (cb.g - ca.g);
	c.b = ca.b + f * (cb.b - ca.b);
	c.f = ca.f + f * (cb.f - ca.f);
	c.t = ca.t + f * (cb.t - ca.t);
	return c;
}

/* average: the entries' weighted mean (POV-Ray sums the weights in single
 * precision) */
struct colour pig_map(const struct rpig *p, double v, vec3 P)
{
	return map_at(p, v, P, NULL);
}

static struct colour pig_average(const struct rpig *p, vec3 P, const struct pat_isect *x)
{
	struct colour c = { 0, 0, 0, 0, 0 };
	float total = 0;
	for (size_t i = 0; i < p->nmap; i++) {
		struct colour e = entry_colour(&p->map[i], P, x);
		double w = (float)p->map[i].value;
		c.r += w * e.r;
		c.g += w * e.g;
		c.b += w * e.b;
		c.f += w * e.f;
		c.t += w * e.t;
		total += (float)p->map[i].value;
	}
	if (total != 0) {
		c.r /= total;
		c.g /= total;
		c.b /= total;
		c.f /= total;
		c.t /= total;
	}
	return c;
}

/* POV-Ray evaluates a pigment map's entries at the warped (and turbulent)
 * point q: back in the centred world it is the pattern's transform of it
 * (the entries carry the pattern's transform as well) */
static vec3 warped_world(const struct rpig *p, vec3 q)
{
	vec3 W = q;
	if (p->has_xf) {
		double inv[4][3], fwd[4][3];
		memcpy(inv, p->inv, sizeof inv);
		if (affine_inverse(fwd, inv))
			W = xf_point((const double (*)[3])fwd, q);
	}
	return W;
}

struct colour pig_eval(const struct rpig *p, vec3 P)
{
	return pig_eval_x(p, P, NULL);
}

struct colour pig_eval_x(const struct rpig *p, vec3 P, const struct pat_isect *x)
{
	if (p->kind == PAT_SOLID)
		return p->colour;
	if (p->kind == PAT_UV) {
		/* uv_mapping: its pigment at the hit's <u, v, 0> */
		vec3 uv = x && x->h ? shape_uv(x) : v3(0, 0, 0);
		return p->sub ? pig_eval_x(p->sub, uv, x) : C_BLACK_PIG;
	}
	if (p->kind == PAT_IMAGE)
		return image_map_colour(p->pp->image, pattern_point(p, P));
	bool turb = p->has_turb && p->kind != PAT_MARBLE && p->kind != PAT_WOOD &&
		    (p->turbulence.x != 0 || p->turbulence.y != 0 || p->turbulence.z != 0);
	if (p->kind == PAT_AVERAGE)
		/* the entries at the warped point, as a map's below */
		return pig_average(p, p->nwarps || turb ? warped_world(p, pattern_point(p, P)) : P, x);
	if ((p->nwarps || turb) && p->map_pigs) {
		vec3 q = pattern_point(p, P);
		return map_at(p, value_at(p, q, x), warped_world(p, q), x);
	}
	return map_at(p, pig_value_x(p, P, x), P, x);
}
