/* radiosity.c - the ambient light of a shading point under POV-Ray 3.7's
 * radiosity: reused from the cache when enough samples lie near, else
 * gathered by a new sample (rays over the hemisphere, the cache filed with
 * their harmonic mean distance).  After POV-Ray's radiosity.cpp
 * (ComputeAmbient, GatherLight, the direction generator and
 * GetRecursionSettings), reimplemented. */
#include "render/radiosity.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "render/trace.h"
#include "util/arena.h"

#define WEIGHT_ERROR_BOUND_OFFSET 0.25
#define RAD_EPSILON 0.001

/* entry i of the Halton sequence of base b, in [0, 1) (POV-Ray's starts at 1) */
static double halton(size_t i, unsigned b)
{
	size_t n = i + 1;
	double h = 0, q = 1.0 / b;
	while (n > 0) {
		h += (double)(n % b) * q;
		n /= b;
		q /= b;
	}
	return h;
}

/* the direction pool: POV-Ray's table when count's second value is below
 * 1600, else cosine-weighted Halton directions of bases 2 and 3 */
static void make_dirs(struct rad_shared *sh)
{
	int n = sh->pool;
	sh->dirs = xmalloc((size_t)n * sizeof *sh->dirs);
	for (int i = 0; i < n; i++) {
		if (n < RAD_TABLE_N) {
			const unsigned char *p = rad_table[i];
			vec3 v = v3(p[0] * (1.0 / 255.0) * 2.0 - 1.0, p[1] * (1.0 / 255.0),
				    p[2] * (1.0 / 255.0) * 2.0 - 1.0);
			sh->dirs[i] = v3_norm(v);
		} else {
			double r = sqrt(halton((size_t)i, 2)), th = halton((size_t)i, 3) * 2 * M_PI;
			double x = r * cos(th), z = r * sin(th);
			sh->dirs[i] = v3(x, sqrt(fmax(0.0, 1 - x * x - z * z)), z);
		}
	}
}

struct rad_shared *rad_new(const struct rform *rf)
{
	struct rad_shared *sh = xcalloc(1, sizeof *sh);
	const struct rad_settings *s = &rf->rad;
	sh->rf = rf;
	sh->set = *s;
	if (sh->set.recursion_limit > RAD_DEPTH_MAX)
		sh->set.recursion_limit = RAD_DEPTH_MAX;
	sh->pool = s->pool > 0 ? s->pool : RAD_TABLE_N;
	sh->importance = s->any_importance || s->importance < 1;
	double ebmax = s->error_bound * fmax(1.0, s->low_error_factor) + WEIGHT_ERROR_BOUND_OFFSET;
	for (int d = 0; d < sh->set.recursion_limit; d++) {
		struct rad_depth *r = &sh->d[d];
		double f = pow(2.0, d);
		int rays = (int)(s->count * pow(0.5, d));
		r->rays = rays > 5 ? rays : 5;
		r->reuse = d == 0 ? s->nearest_count : d == 1 ? (s->nearest_count < 2 ? s->nearest_count : 2) : 1;
		r->eb_factor = f;
		r->min_reuse = s->minimum_reuse * f;
		r->max_reuse = s->maximum_reuse * f;
		r->trace_level = (int)(1.5 * (d + 1));
		r->weight = pow(0.5 * s->brightness, d + 1);
		r->radius = ebmax * f;
	}
	make_dirs(sh);
	return sh;
}

void rad_free(struct rad_shared *sh)
{
	if (!sh)
		return;
	rad_cache_free(&sh->cache);
	free(sh->dirs);
	free(sh);
}

void rad_thread_init(struct rad_thread *t, struct rad_shared *sh)
{
	memset(t, 0, sizeof *t);
	t->sh = sh;
	t->quality = 1;
}

void rad_thread_release(struct rad_thread *t) { rad_cache_free(&t->local); }

void rad_begin(struct rad_thread *t, long serial, bool final)
{
	rad_cache_clear(&t->local);
	t->final = final;
	t->error_bound = t->sh->set.error_bound * (final ? 1.0 : t->sh->set.low_error_factor);
	t->depth = 0;
	t->quality = 1;
	/* a fixed start per group or block: 663 shares no divisor with 1600 */
	for (int d = 0; d < RAD_DEPTH_MAX; d++)
		t->dir_at[d] = (size_t)serial * 663u % (size_t)t->sh->pool;
}

/* the direction generator of one sample (POV-Ray's SampleDirectionGenerator) */
struct dirgen {
	const struct rad_shared *sh;
	size_t *at;
	size_t left;
	bool raw_mode;
	vec3 raw, fx, fy, fz;
};

static void dir_init(struct dirgen *g, int count, vec3 raw, vec3 layer, bool raw_mode)
{
	g->left = raw_mode ? (size_t)g->sh->pool : (size_t)count * 5 < (size_t)g->sh->pool ? (size_t)count * 5
											      : (size_t)g->sh->pool;
	g->raw_mode = raw_mode;
	g->raw = raw;
	g->fy = raw_mode ? raw : layer;
	vec3 off = fabs(g->fy.z) > 0.9 ? v3(0, 1, 0) : v3(0, 0, 1);
	g->fx = v3_norm(v3_cross(g->fy, off));
	g->fz = v3_norm(v3_cross(g->fx, g->fy));
}

static bool dir_next(struct dirgen *g, vec3 *out)
{
	double ok = -1;
	if (!g->left)
		return false;
	do {
		vec3 v = g->sh->dirs[*g->at];
		*g->at = (*g->at + 1) % (size_t)g->sh->pool;
		if (g->fy.y > 1.0 - RAD_EPSILON)
			*out = v;
		else if (g->fy.y < -1.0 + RAD_EPSILON)
			*out = v3_neg(v);
		else
			*out = v3_add(v3_add(v3_scale(g->fx, v.x), v3_scale(g->fy, v.y)), v3_scale(g->fz, v.z));
		ok = g->raw_mode ? 1.0 : v3_dot(*out, g->raw);
		g->left--;
	} while (ok <= 0 && g->left);
	return ok > 0;
}

static bool similar(vec3 a, vec3 b)
{
	return fabs(a.x - b.x) < 1e-10 && fabs(a.y - b.y) < 1e-10 && fabs(a.z - b.z) < 1e-10;
}

/* whether sample ray i of n counts: the importance of what it hits
 * (POV-Ray's radiosityImportanceQueried), and the quality factor it gets */
static bool ray_important(struct tctx *c, vec3 org, vec3 dir, int i, int n, double *qf)
{
	const struct rad_shared *sh = c->rad->sh;
	*qf = 1;
	if (!sh->importance)
		return true;
	struct hit h;
	double found = sh->set.importance;
	if (trace_intersect(c, org, dir, 0, INFINITY, RT_RADIOSITY, &h) && h.obj->importance > 0)
		found = h.obj->importance;
	double q = n > 1 ? (double)i / (double)(n - 1) : 0;
	if (found < q)
		return false;
	if (found < 1)
		*qf = (double)n / (floor(found * (n - 1)) + 1);
	return true;
}

/* what a sample's rays add up to */
struct gather {
	double col[3];
	double qsum, inv_dist, smallest;
	vec3 near_dir;
	int ok, ok_raw;
};

static void gather_ray(struct tctx *c, const struct rad_query *q, vec3 dir, int i, int n, double w,
		       int level, struct gather *g)
{
	struct rad_thread *t = c->rad;
	const struct rad_settings *s = &t->sh->set;
	vec3 org = offset_by(q->P, q->Ng, dir, q->ofs);
	double depth = INFINITY, qf;
	bool counts = ray_important(c, org, dir, i, n, &qf);
	t->quality = 1;
	struct col5 r = { 0, 0, 0, 0, 0 };
	if (counts) {
		t->depth++;
		c->rad_depth = t->depth;
		r = trace_level(c, org, dir, level, w, RT_RADIOSITY, q->cont, &depth);
		t->depth--;
		c->rad_depth = t->depth;
		double quality = t->quality * qf;
		double col[3] = { r.r, r.g, r.b };
		double mx = max3(col[0], col[1], col[2]);
		if (s->max_sample > 0 && mx > s->max_sample)
			for (int k = 0; k < 3; k++)
				col[k] *= s->max_sample / mx;
		g->qsum += quality;
		for (int k = 0; k < 3; k++)
			g->col[k] += col[k] * quality;
	} else {
		struct hit h;
		if (trace_intersect(c, org, dir, 0, INFINITY, RT_RADIOSITY, &h))
			depth = h.t;
	}
	if (depth < g->smallest) {
		g->smallest = depth;
		g->near_dir = dir;
	}
	g->inv_dist += 1.0 / depth;
}

/* a new sample at q: its illuminance into out, its quality returned; filed
 * in this thread's cache */
static double gather_light(struct tctx *c, const struct rad_query *q, vec3 Neff, double out[3])
{
	struct rad_thread *t = c->rad;
	const struct rad_shared *sh = t->sh;
	const struct rad_depth *rs = &sh->d[t->depth];
	double to_eye = v3_len(q->P); /* the camera is the centred origin */
	double dmin = to_eye * rs->min_reuse, dmax = isinf(rs->max_reuse) ? INFINITY : to_eye * rs->max_reuse;
	int n = rs->rays < sh->pool ? rs->rays : sh->pool;
	/* the rays' own limits: a fresh trace level, radiosity's adc_bailout,
	 * no alpha; and the per-thread light scratch survives them */
	int save_max = c->max_level;
	double save_adc = c->adc, save_q = t->quality;
	bool save_alpha = c->alpha;
	size_t nl = c->rf->nlights;
	struct light_at *save_l = nl ? xmalloc(nl * sizeof *save_l) : NULL;
	if (nl)
		memcpy(save_l, c->lights, nl * sizeof *save_l);
	if (c->max_level < rs->trace_level + 1)
		c->max_level = rs->trace_level + 1;
	c->adc = sh->set.adc_bailout;
	c->alpha = false;
	double w = fmax(c->adc + 1e-10, rs->weight);
	struct gather g;
	memset(&g, 0, sizeof g);
	g.smallest = INFINITY;
	struct dirgen dg = { sh, &t->dir_at[t->depth], 0, false, q->Nraw, q->Nraw, q->Nraw, q->Nraw };
	bool raw = similar(q->Nraw, Neff);
	dir_init(&dg, n, q->Nraw, Neff, raw);
	for (int i = 0; i < n; i++) {
		vec3 dir;
		bool ok = dir_next(&dg, &dir);
		if (!ok && !raw) {
			raw = true;
			dir_init(&dg, n, q->Nraw, Neff, true);
			ok = dir_next(&dg, &dir);
		}
		if (!ok)
			break;
		g.ok++;
		if (raw)
			g.ok_raw++;
		gather_ray(c, q, dir, i, n, w, rs->trace_level + 1, &g);
	}
	c->max_level = save_max;
	c->adc = save_adc;
	c->alpha = save_alpha;
	if (nl)
		memcpy(c->lights, save_l, nl * sizeof *save_l);
	free(save_l);
	for (int k = 0; k < 3; k++)
		out[k] = g.qsum == 0 ? g.col[k] : g.col[k] / g.qsum;
	double quality = g.ok ? g.qsum / g.ok : 0;
	/* the harmonic mean distance; every ray to infinity: unbounded (then
	 * clamped to dmax below), never a division by zero */
	double mean = g.inv_dist > 0 ? g.ok / g.inv_dist : HUGE_VAL;
	if (g.ok && g.smallest > dmax * 0.0001) {
		if (mean < dmin)
			mean = dmin;
		if (mean > dmax)
			mean = dmax;
		struct rad_sample s;
		s.P = q->P;
		s.N = g.ok_raw > g.ok - g.ok_raw ? q->Nraw : Neff;
		s.near_dir = g.near_dir;
		s.illum[0] = out[0];
		s.illum[1] = out[1];
		s.illum[2] = out[2];
		s.hm = mean;
		s.nearest = g.smallest;
		s.quality = quality;
		s.depth = t->depth;
		rad_cache_add(&t->local, &s, mean * rs->radius);
	}
	t->quality = fmax(save_q, quality);
	return quality;
}

void rad_ambient(struct tctx *c, const struct rad_query *q, double out[3])
{
	struct rad_thread *t = c->rad;
	const struct rad_shared *sh = t->sh;
	const struct rad_settings *s = &sh->set;
	const struct rad_depth *rs = &sh->d[t->depth];
	vec3 Neff = s->normal ? q->Nlayer : q->Nraw;
	double eb = t->error_bound;
	if (q->weight < WEIGHT_ERROR_BOUND_OFFSET)
		eb += WEIGHT_ERROR_BOUND_OFFSET - q->weight;
	eb *= rs->eb_factor;
	double sum[3] = { 0, 0, 0 };
	bool smooth = t->final;
	double reuse = rad_cache_find(&sh->cache, q->P, Neff, t->depth, eb, smooth, sum);
	reuse += rad_cache_find(&t->local, q->P, Neff, t->depth, eb, smooth, sum);
	double amb[3] = { 0, 0, 0 };
	if (reuse > 0)
		for (int k = 0; k < 3; k++)
			amb[k] = sum[k] / reuse;
	if (!(reuse * 4 >= rs->reuse || (t->final && !s->always_sample && reuse > 0))) {
		double g[3];
		double quality = gather_light(c, q, Neff, g);
		for (int k = 0; k < 3; k++)
			amb[k] = reuse > 0 ? (amb[k] * reuse + g[k] * quality) / (reuse + quality) : g[k];
		reuse += quality;
	}
	t->quality = fmin(4 * reuse / rs->reuse, t->quality);
	double gr = grey(amb[0], amb[1], amb[2]);
	for (int k = 0; k < 3; k++)
		out[k] = (amb[k] * (1 - s->gray_threshold) + s->gray_threshold * gr) * s->brightness;
}
