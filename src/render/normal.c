/* normal.c - normal perturbation (POV-Ray 3.7's Perturb_Normal, see
 * normal.h).  Formulas follow POV-Ray's normal.cpp; the code is strahl's. */
#include "render/normal.h"

#include <math.h>
#include <stdlib.h>

#include "render/image_map.h"
#include "render/noise.h"
#include "render/warp.h"
#include "render/pigment.h"

/* the noise module holds as many wave sources as the render form allows */
typedef char normal_waves_fit[NOISE_MAX_WAVES == NORMAL_MAX_WAVES ? 1 : -1];

vec3 normal_wave_source(int i) { return normal_waves_src[i]; }
double normal_wave_frequency(int i) { return normal_waves_freq[i]; }

/* POV-Ray's cycloidal(): one sine period per unit */
static double cycloidal(double v)
{
	if (v >= 0)
		return sin((v - floor(v)) * 2 * M_PI);
	return -sin(-(v + floor(-v)) * 2 * M_PI);
}

/* the tetrahedron of sample directions around the point (POV-Ray's
 * pyramid: four unit vectors summing to zero) */
static const vec3 PYRAMID[4] = {
	{ 0.942809041, -0.333333333, 0.0 },
	{ -0.471404521, -0.333333333, 0.816496581 },
	{ -0.471404521, -0.333333333, -0.816496581 },
	{ 0.0, 1.0, 0.0 },
};

/* the centred-world point in normal space, with the classic turbulence
 * warp (POV-Ray's Warp_EPoint) */
static vec3 warp_point(const struct rnormal *n, vec3 P)
{
	const struct rpig *p = n->pat;
	vec3 q = p->has_xf ? xf_point(p->inv, P) : P;
	if (p->nwarps)
		q = warp_point_list(p->nwarps, p->warps, q);
	bool own_turb = n->kind == NRM_PATTERN && (p->kind == PAT_MARBLE || p->kind == PAT_WOOD);
	if (p->has_turb && !own_turb &&
	    (p->turbulence.x != 0 || p->turbulence.y != 0 || p->turbulence.z != 0)) {
		struct noise_turb t = { p->octaves, p->omega, p->lambda };
		vec3 d = noise_dturbulence(q, &t);
		q.x += d.x * p->turbulence.x;
		q.y += d.y * p->turbulence.y;
		q.z += d.z * p->turbulence.z;
	}
	return p->nwarps ? warp_clamp(q) : q;
}

static vec3 unit_or_same(vec3 v)
{
	double l = v3_len(v);
	return l > 0 ? v3_scale(v, 1.0 / l) : v;
}

static vec3 wave_sum(const struct rnormal *n, vec3 q, bool waves)
{
	vec3 acc = v3(0, 0, 0);
	const struct rpig *p = n->pat;
	int nw = n->nwaves;
	for (int i = 0; i < nw; i++) {
		vec3 d = v3_sub(q, normal_waves_src[i]);
		double len = v3_len(d);
		if (len == 0)
			len = 1;
		double s;
		if (waves) {
			double idx = len * p->frequency * normal_waves_freq[i] + p->phase;
			s = cycloidal(idx) * n->amount / normal_waves_freq[i];
		} else {
			double idx = len * p->frequency + p->phase;
			s = cycloidal(idx) * n->amount;
		}
		acc = v3_madd(acc, d, s / (len * nw));
	}
	return acc;
}

/* POV-Ray's Do_Slope_Map: the map's Hermite cubic through <height, slope>
 * pairs, searched as POV-Ray's blend maps are */
static double slope_value(const struct rnormal *n, double v)
{
	const struct slope_entry *e = n->slope;
	size_t last = n->nslope - 1, i = 0;
	if (v >= e[last].value)
		return e[last].height;
	while (v > e[i].value)
		i++;
	if (v == e[i].value || i == 0)
		return e[i].height;
	const struct slope_entry *a = &e[i - 1], *b = &e[i];
	double t = 1 - (b->value - v) / (b->value - a->value);
	double t2 = t * t, t3 = t2 * t;
	return t3 * (a->slope + b->slope + 2 * (a->height - b->height)) -
	       t2 * (2 * a->slope + b->slope + 3 * (a->height - b->height)) + t * a->slope + a->height;
}

/* the normal vector into n's space (POV-Ray's Warp_Normal): the transpose
 * of its own linear map */
static vec3 warp_normal(const struct rnormal *n, vec3 N)
{
	bool scale = !n->no_bump_scale;
	vec3 m = scale ? unit_or_same(N) : N;
	if (n->has_lin) {
		const double (*a)[3] = n->lin;
		m = v3(a[0][0] * m.x + a[0][1] * m.y + a[0][2] * m.z,
		       a[1][0] * m.x + a[1][1] * m.y + a[1][2] * m.z,
		       a[2][0] * m.x + a[2][1] * m.y + a[2][2] * m.z);
	}
	return scale ? unit_or_same(m) : m;
}

/* back out of n's space (UnWarp_Normal): the inverse transpose */
static vec3 unwarp_normal(const struct rnormal *n, vec3 m)
{
	const struct rpig *p = n->pat;
	bool scale = !n->no_bump_scale;
	if (scale)
		m = unit_or_same(m);
	if (p->has_xf) {
		const double (*b)[3] = p->inv;
		m = v3(b[0][0] * m.x + b[0][1] * m.y + b[0][2] * m.z,
		       b[1][0] * m.x + b[1][1] * m.y + b[1][2] * m.z,
		       b[2][0] * m.x + b[2][1] * m.y + b[2][2] * m.z);
	}
	return scale ? unit_or_same(m) : m;
}

static vec3 perturb_at(const struct rnormal *n, vec3 N, vec3 P);

/* POV-Ray's PickInCube: the random point of the unit cell of v */
static vec3 cell_point(vec3 v)
{
	double fx = floor(v.x - 1e-10), fy = floor(v.y - 1e-10), fz = floor(v.z - 1e-10);
	size_t seed = (size_t)noise_hash3(pattern_int(fx), pattern_int(fy), pattern_int(fz));
	return v3(fx + noise_pattern_rand(seed), fy + noise_pattern_rand(seed + 1), fz + noise_pattern_rand(seed + 2));
}

/* the facets distance of d for the metric (2: squared; 1: the plain sum,
 * signs kept, as POV-Ray computes it) */
static double facets_dist(vec3 d, double metric)
{
	if (metric == 2)
		return d.x * d.x + d.y * d.y + d.z * d.z;
	if (metric == 1)
		return d.x + d.y + d.z;
	return pow(fabs(d.x), metric) + pow(fabs(d.y), metric) + pow(fabs(d.z), metric);
}

/* facets: the normal becomes the nearest random cell point around the
 * (scaled) normal, or with coords, the point's noise across the normal */
static vec3 facets(const struct pat_params *pp, vec3 N, vec3 q)
{
	double l = v3_len(N);
	vec3 nn = l > 0 ? v3_scale(N, 1.0 / l) : N;
	vec3 tv = pp->facets_coords != 0 ? q : nn;
	double scale = pp->facets_size < 1e-6 ? 1e6 : 1.0 / pp->facets_size;
	tv = v3_scale(tv, scale);
	double best = 0;
	vec3 near = v3(0, 0, 0);
	bool first = true;
	for (int ax = -2; ax <= 2; ax++)
		for (int ay = -2; ay <= 2; ay++)
			for (int az = -2; az <= 2; az++) {
				if ((abs(ax) == 2) + (abs(ay) == 2) + (abs(az) == 2) > 1)
					continue;
				vec3 c = cell_point(v3(tv.x + ax, tv.y + ay, tv.z + az));
				double s = facets_dist(v3_sub(c, tv), pp->facets_metric);
				if (first || s < best) {
					best = s;
					near = c;
					first = false;
				}
			}
	if (pp->facets_coords == 0)
		return near;
	vec3 pert = noise_dvec(near);
	double d = v3_dot(pert, nn);
	pert = v3_sub(pert, v3_scale(nn, d));
	return v3_madd(nn, pert, pp->facets_coords);
}

/* normal_map: the entries around the pattern's value, blended in this
 * normal's space (POV-Ray's Perturb_Normal with a normal blend map) */
static vec3 perturb_map(const struct rnormal *n, vec3 N, vec3 P)
{
	double v = pig_value(n->pat, P);
	const struct rnmap *e = n->map;
	size_t last = n->nmap - 1, i = 0;
	const struct rnmap *prev, *cur;
	double wp = 0, wc = 1;
	if (v >= e[last].value) {
		prev = cur = &e[last];
	} else {
		while (v > e[i].value)
			i++;
		cur = &e[i];
		prev = (v == e[i].value || i == 0) ? cur : &e[i - 1];
		if (prev != cur) {
			wp = (cur->value - v) / (cur->value - prev->value);
			wc = 1 - wp;
		}
	}
	vec3 m = warp_normal(n, N);
	vec3 q = warp_point(n, P);
	vec3 r = perturb_at(cur->n, m, q);
	if (prev != cur)
		r = v3_add(v3_scale(perturb_at(prev->n, m, q), wp), v3_scale(r, wc));
	return unit_or_same(unwarp_normal(n, r));
}

/* average: the entries' normals weighted by their values (POV-Ray adds the
 * weights in single precision) */
static vec3 perturb_average(const struct rnormal *n, vec3 N, vec3 P)
{
	vec3 m = warp_normal(n, N);
	vec3 q = warp_point(n, P);
	vec3 acc = v3(0, 0, 0);
	float total = 0;
	for (size_t i = 0; i < n->nmap; i++) {
		float w = (float)n->map[i].value;
		acc = v3_madd(acc, perturb_at(n->map[i].n, m, q), (double)w);
		total += w;
	}
	if (total != 0)
		m = v3_scale(acc, 1.0 / (double)total);
	return unwarp_normal(n, m);
}

static vec3 perturb_at(const struct rnormal *n, vec3 N, vec3 P)
{
	const struct rpig *p = n->pat;
	if (n->kind == NRM_AVERAGE)
		return n->nmap ? perturb_average(n, N, P) : unwarp_normal(n, warp_normal(n, N));
	if (n->nmap)
		return perturb_map(n, N, P);
	vec3 m = warp_normal(n, N);
	vec3 q = warp_point(n, P);
	switch (n->kind) {
	case NRM_BUMPS:
		m = v3_madd(m, noise_dvec(q), n->amount);
		break;
	case NRM_DENTS: {
		double v = noise_value(q, p->noise_gen);
		m = v3_madd(m, noise_dvec(q), v * v * v * n->amount);
		break;
	}
	case NRM_WRINKLES: {
		vec3 r = v3(0, 0, 0);
		double s = 1;
		for (int i = 0; i < 10; i++, s *= 2) {
			vec3 d = noise_dvec(v3_scale(q, s));
			r.x += fabs(d.x / s);
			r.y += fabs(d.y / s);
			r.z += fabs(d.z / s);
		}
		m = v3_madd(m, r, n->amount);
		break;
	}
	case NRM_RIPPLES:
		m = v3_add(m, wave_sum(n, q, false));
		break;
	case NRM_WAVES:
		m = v3_add(m, wave_sum(n, q, true));
		break;
	case NRM_AVERAGE: /* handled above */
		break;
	case NRM_QUILTED: {
		/* the offset from the cell centre, scaled by POV-Ray's quilt
		 * cubic of its length (n1 = 0, n2 = 1 and 1/sqrt(3/4)) */
		vec3 v = v3(q.x - floor(q.x) - 0.5, q.y - floor(q.y) - 0.5, q.z - floor(q.z) - 0.5);
		double t = v3_len(v), it = 1 - t;
		double c = (t * t * t + 3 * t * it * it * n->control0 + 3 * t * t * it * n->control1) *
			   1.154700538;
		m = v3_madd(m, v, c * n->amount);
		break;
	}
	case NRM_FACETS:
		m = facets(p->pp, m, q);
		break;
	case NRM_BUMP_MAP:
		m = image_map_bump(p->pp->image, q, m, n->amount);
		break;
	case NRM_PATTERN: {
		/* the numerical gradient over the pyramid, with POV-Ray's two
		 * fixed factors: -5 and the step relative to its default 0.02 */
		double amt = n->amount * -5.0 * (0.02 / n->delta);
		for (int i = 0; i < 4; i++) {
			double v = pig_value(n->raw, v3_madd(q, PYRAMID[i], n->delta));
			if (n->nslope)
				v = slope_value(n, v);
			m = v3_madd(m, PYRAMID[i], v * amt);
		}
		break;
	}
	}
	return unwarp_normal(n, m);
}

vec3 normal_perturb(const struct rnormal *n, vec3 N, vec3 P)
{
	return unit_or_same(perturb_at(n, N, P));
}
