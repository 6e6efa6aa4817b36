/* media.c - participating media along a ray, as POV-Ray 3.7 integrates
 * them (its MediaFunction): the ray is cut into the stretches each light
 * lights (spot and cylinder lights by their cones), those into sampling
 * intervals (ratio shares them between lit and unlit stretches), and each
 * interval is sampled by the method of the media with the most intervals:
 * 1 random points, 2 stratified points, 3 (the 3.7 default) points in order
 * with recursive refinement where neighbours differ by more than
 * aa_threshold, to aa_level.  A sample sums the media's density-weighted
 * absorption, emission and scattering; scattering adds each light's colour
 * at the point (shadows, and media on the way, included) times the phase
 * function.
 *
 * Where POV-Ray draws random numbers (methods 1 and 2, jitter), strahl
 * draws them from a generator seeded by the ray, so that a picture does not
 * depend on threads; method 3 without jitter draws none and is POV-Ray's
 * result.  Below +Q9, and in radiosity's sample rays (radiosity's media
 * off, the only setting strahl has), there are no media, as in POV-Ray. */
#include "render/media.h"

#include <stdlib.h>
#include <string.h>

#include "render/photons.h"
#include "render/pigment.h"
#include "util/arena.h"

/* POV-Ray's MAX_DISTANCE and EPSILON of the light intervals */
#define M_MAX_DISTANCE 1.0e7
#define M_EPSILON 1.0e-10
#define M_SMALL_TOLERANCE 1.0e-3

#define MEDIA_MAX 64

/* one lit stretch, one light's, and one sampling interval */
struct mlit {
	bool lit;
	double s0, s1;
};

struct mlight {
	const struct rlight *l;
	double s0, s1;
};

struct mint {
	bool lit;
	double s0, s1, ds;
	double od[3], te[3], te2[3];
	int samples;
};

/* a ray's media and its state */
struct mray {
	struct tctx *c;
	vec3 ro, rd;
	bool shadow;
	bool photon;             /* a photon's ray (media_photon_ray) */
	size_t nm;
	const struct rmedia *m[MEDIA_MAX];
	const struct rmedia *im; /* the one with the most intervals */
	double aa_threshold;
	bool use_scatter;
	size_t nl;
	struct mlight *lights;
	uint64_t rng;
};

/* ---- random numbers (methods 1 and 2, jitter) ---- */

static uint64_t mix64(uint64_t z)
{
	z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
	z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
	return z ^ (z >> 31);
}

static uint64_t dbits64(double x)
{
	uint64_t b;
	memcpy(&b, &x, sizeof b);
	return b;
}

static void rng_seed(struct mray *R)
{
	uint64_t s = dbits64(R->ro.x) ^ mix64(dbits64(R->ro.y) + 0x9E3779B97F4A7C15ull) ^
		     mix64(dbits64(R->ro.z) * 3 + 1) ^ mix64(dbits64(R->rd.x) + 7) ^
		     mix64(dbits64(R->rd.y) * 5 + 11) ^ mix64(dbits64(R->rd.z) * 9 + 13);
	R->rng = mix64(s);
}

static double rng_next(struct mray *R)
{
	R->rng += 0x9E3779B97F4A7C15ull;
	return (double)(mix64(R->rng) >> 11) * (1.0 / 9007199254740992.0);
}

/* ---- light intervals (POV-Ray's ComputeSpotLightInterval and
 * ComputeCylinderLightInterval) ---- */

static bool spot_interval(const struct mray *R, const struct rlight *l, double *d1, double *d2)
{
	double fall = l->cos_falloff;
	double m = 1 / (fall * fall);
	vec3 V1 = v3_sub(R->ro, l->pos);
	double k1 = v3_dot(R->rd, l->dir), k2 = v3_dot(V1, l->dir), len = v3_len(V1);
	bool in_cone = len > M_EPSILON ? k2 / len >= fall : false;
	if (k1 <= 0 && k2 < 0)
		return false;
	double k3 = v3_dot(V1, R->rd), k4 = v3_dot(V1, V1);
	double a = 1 - k1 * k1 * m, b = k3 - k1 * k2 * m, c = k4 - k2 * k2 * m;
	if (a != 0) {
		double d = b * b - a * c;
		if (d > M_EPSILON) {
			d = sqrt(d);
			double t1 = (-b + d) / a, t2 = (-b - d) / a;
			if (t1 > t2) {
				double t = t1;
				t1 = t2;
				t2 = t;
			}
			double l1 = k2 + t1 * k1, l2 = k2 + t2 * k1;
			if (l1 <= 0 && l2 <= 0)
				return false;
			if (l1 <= 0 || l2 <= 0) {
				if (l1 <= 0) {
					if (in_cone) {
						t1 = 0;
						t2 = t2 > 0 ? t2 : M_MAX_DISTANCE;
					} else {
						t1 = t2;
						t2 = M_MAX_DISTANCE;
					}
				} else if (in_cone) {
					t2 = t1;
					t1 = 0;
				} else {
					t2 = M_MAX_DISTANCE;
				}
			}
			*d1 = t1;
			*d2 = t2;
			return true;
		}
		if (d > -M_EPSILON) {
			if (in_cone) {
				*d1 = 0;
				*d2 = -b / a;
			} else {
				*d1 = -b / a;
				*d2 = M_MAX_DISTANCE;
			}
			return true;
		}
	} else if (in_cone) {
		*d1 = 0;
		*d2 = -c / b;
		return true;
	}
	return false;
}

static bool cylinder_interval(const struct mray *R, const struct rlight *l, double *d1, double *d2)
{
	vec3 V1 = v3_sub(R->ro, l->pos);
	double k1 = v3_dot(R->rd, l->dir), k2 = v3_dot(V1, l->dir);
	if (k1 <= 0 && k2 < 0)
		return false;
	double a = 1 - k1 * k1;
	if (a == 0)
		return false;
	double k3 = v3_dot(V1, R->rd), k4 = v3_dot(V1, V1);
	double b = k3 - k1 * k2, c = k4 - k2 * k2 - l->cos_falloff * l->cos_falloff;
	double d = b * b - a * c;
	if (!(d > M_EPSILON))
		return false;
	d = sqrt(d);
	double t1 = (-b + d) / a, t2 = (-b - d) / a;
	if (t1 > t2) {
		double t = t1;
		t1 = t2;
		t2 = t;
	}
	double l1 = k2 + t1 * k1, l2 = k2 + t2 * k1;
	if (l1 <= 0 && l2 <= 0)
		return false;
	if (l1 <= 0)
		t1 = 0;
	else if (l2 <= 0)
		t2 = (M_MAX_DISTANCE - k2) / k1;
	*d1 = t1;
	*d2 = t2;
	return true;
}

/* the lights that light some of [0, depth], each with its stretch */
static void light_entries(struct mray *R, double depth)
{
	const struct rform *rf = R->c->rf;
	R->nl = 0;
	for (size_t i = 0; i < rf->nlights; i++) {
		const struct rlight *l = &rf->lights[i];
		double t1 = 0, t2 = 0;
		bool ins = false;
		if (!l->media_interaction)
			continue;
		if (l->kind == LIGHT_SPOT)
			ins = spot_interval(R, l, &t1, &t2) && t1 < depth && t2 > M_SMALL_TOLERANCE;
		else if (l->kind == LIGHT_CYLINDER)
			ins = cylinder_interval(R, l, &t1, &t2) && t1 < depth && t2 > M_SMALL_TOLERANCE;
		else {
			t1 = 0;
			t2 = depth;
			ins = true;
		}
		if (ins) {
			R->lights[R->nl].l = l;
			R->lights[R->nl].s0 = fmax(t1, 0.0);
			R->lights[R->nl].s1 = fmin(t2, depth);
			R->nl++;
		}
	}
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

/* the lit and unlit stretches of [0, depth] (POV-Ray sorts the starts and
 * the ends on their own); returns their number, at most 2 nl + 1 */
static size_t lit_stretches(const struct mray *R, double depth, struct mlit *out, double *s0, double *s1)
{
	size_t n = 0, nl = R->nl;
	if (nl == 0) {
		out[0] = (struct mlit){ false, 0, depth };
		return 1;
	}
	for (size_t i = 0; i < nl; i++) {
		s0[i] = R->lights[i].s0;
		s1[i] = R->lights[i].s1;
	}
	qsort(s0, nl, sizeof *s0, cmp_double);
	qsort(s1, nl, sizeof *s1, cmp_double);
	if (s0[0] > 0)
		out[n++] = (struct mlit){ false, 0, s0[0] };
	out[n++] = (struct mlit){ true, s0[0], s1[0] };
	for (size_t i = 1; i < nl; i++) {
		if (s0[i] > out[n - 1].s1) {
			double e = out[n - 1].s1;
			out[n++] = (struct mlit){ false, e, s0[i] };
			out[n++] = (struct mlit){ true, s0[i], s1[i] };
		} else if (s1[i] > out[n - 1].s1) {
			out[n - 1].s1 = s1[i];
		}
	}
	if (out[n - 1].s1 < depth) {
		double e = out[n - 1].s1;
		out[n++] = (struct mlit){ false, e, depth };
	}
	return n;
}

static void int_push(struct mint *iv, size_t *n, bool lit, double s0, double s1, double ds)
{
	struct mint *x = &iv[(*n)++];
	memset(x, 0, sizeof *x);
	x->lit = lit;
	x->s0 = s0;
	x->s1 = s1;
	x->ds = ds;
}

/* the sampling intervals of the stretches (POV-Ray's
 * ComputeMediaSampleInterval); iv holds intervals + nlit + 2 */
static size_t sample_intervals(const struct mray *R, const struct mlit *lit, size_t nlit, struct mint *iv)
{
	const struct rmedia *m = R->im;
	size_t n = 0, intervals = (size_t)m->intervals > nlit ? (size_t)m->intervals : nlit;
	if (nlit == 1) {
		if (!lit[0].lit && m->ndens == 0) {
			int_push(iv, &n, false, lit[0].s0, lit[0].s1, lit[0].s1 - lit[0].s0);
		} else {
			double delta = (lit[0].s1 - lit[0].s0) / (double)intervals;
			for (size_t i = 0; i < intervals; i++)
				int_push(iv, &n, lit[0].lit, lit[0].s0 + delta * (double)i,
					 lit[0].s0 + delta * (double)(i + 1), delta);
		}
		return n;
	}
	double sum = 0;
	for (size_t i = 0; i < nlit; i++)
		sum += lit[i].lit ? m->ratio : 1 - m->ratio;
	size_t remaining = intervals;
	for (size_t i = 0; i < nlit; i++) {
		double w = lit[i].lit ? m->ratio : 1 - m->ratio;
		double q = w / sum * (double)intervals;
		size_t k = (q > 0 && q < 1e9 ? (size_t)q : 0) + 1;
		size_t r = remaining - nlit + i + 1;
		if (k > r)
			k = r;
		double delta = (lit[i].s1 - lit[i].s0) / (double)k;
		for (size_t j = 0; j < k; j++)
			int_push(iv, &n, lit[i].lit, lit[i].s0 + delta * (double)j,
				 lit[i].s0 + delta * (double)(j + 1), delta);
		remaining -= k;
	}
	return n;
}

/* ---- one sample ---- */

/* the media's phase functions for light arriving along -Ll, seen along
 * the ray, averaged (POV-Ray's ComputeMediaScatteringAttenuation) */
static double phase(const struct mray *R, vec3 Ll)
{
	double k = 0, alpha = v3_dot(Ll, R->rd);
	for (size_t i = 0; i < R->nm; i++) {
		const struct rmedia *m = R->m[i];
		switch (m->type) {
		case 4: k += 0.799372013 * (1.0 + alpha * alpha); break;
		case 2: k += 0.576655375 * (1.0 + 9.0 * pow(0.5 * (1.0 + alpha), 8.0)); break;
		case 3: k += 0.495714547 * (1.0 + 50.0 * pow(0.5 * (1.0 + alpha), 32.0)); break;
		case 5: {
			double g = m->ecc, g2 = g * g;
			k += (1.0 - g2) / pow(1.0 + g2 - 2.0 * g * alpha, 1.5);
			break;
		}
		default: k += 1.0; break;
		}
	}
	return k / (double)R->nm;
}

/* the light scattered towards the ray at H (distance d1), added to em */
static void scatter_lights(struct mray *R, const struct mint *iv, vec3 H, double d1, const double sc[3],
			   double em[3])
{
	(void)iv;
	for (size_t i = 0; i < R->nl; i++) {
		const struct mlight *ml = &R->lights[i];
		if (!(d1 >= ml->s0 && d1 <= ml->s1))
			continue;
		struct light_at la;
		/* media take photons: a refracting photon target's shadow is
		 * full (POV-Ray's ComputeShadowColour), its light is in the photons */
		R->c->ph_collect = R->c->ph != NULL;
		R->c->ph_light = ml->l->ph_flags;
		trace_light_at(R->c, ml->l, H, &la);
		R->c->ph_collect = false;
		if (!la.on)
			continue;
		double k = phase(R, la.L);
		em[0] += k * sc[0] * la.r;
		em[1] += k * sc[1] * la.g;
		em[2] += k * sc[2] * la.b;
	}
}

/* the light of the media photons around H scattered towards the ray,
 * added to em (POV-Ray's ComputeMediaPhotons: the photons in a sphere,
 * each through the phase function, over the sphere's volume) */
static void media_photons_light(const struct mray *R, vec3 H, const double sc[3], double em[3])
{
	struct tctx *c = R->c;
	double r = photons_gather_adaptive_vol(c->phm, c->phmg, H);
	const struct ph_gather *g = c->phmg;
	if (g->n == 0 || !(r > 0))
		return;
	double a[3] = { 0, 0, 0 };
	for (int j = 0; j < g->n; j++) {
		const struct photon *p = g->p[j];
		double k = phase(R, photon_dir(p));
		for (int i = 0; i < 3; i++)
			a[i] += k * sc[i] * p->col[i];
	}
	/* the colours are over unit^2 (photons.h): so is the volume, exactly */
	double ru = r / c->phm->unit;
	double f = 3.0 / (M_PI * ru * ru * r * 4.0);
	for (int i = 0; i < 3; i++)
		em[i] += a[i] * f;
}

/* sample() on a shadow ray: only the extinction counts, the emission is 0 */
static void shadow_sample(struct mray *R, struct mint *iv, vec3 H, int method, double col[3], double od[3])
{
	double ext[3] = { 0, 0, 0 };
	for (size_t i = 0; i < R->nm; i++) {
		const struct rmedia *m = R->m[i];
		if (m->ndens == 0) {
			ext[0] += m->ext[0];
			ext[1] += m->ext[1];
			ext[2] += m->ext[2];
			continue;
		}
		double dn[3] = { 1, 1, 1 };
		for (size_t j = 0; j < m->ndens; j++) {
			struct colour k = pig_eval(m->dens[j], H);
			dn[0] *= k.r;
			dn[1] *= k.g;
			dn[2] *= k.b;
		}
		for (int k = 0; k < 3; k++)
			ext[k] += dn[k] * m->ext[k];
	}
	for (int k = 0; k < 3; k++) {
		od[k] = ext[k] * iv->ds;
		col[k] = 0;
		if (method != 3)
			iv->od[k] += od[k];
	}
	iv->samples++;
}

/* one sample at d0 (0..1) of interval iv: its emission (col) and optical
 * depth (od) (POV-Ray's ComputeOneMediaSample) */
static void sample(struct mray *R, struct mint *iv, double d0, int method, double col[3], double od[3])
{
	double ext[3] = { 0, 0, 0 }, em[3] = { 0, 0, 0 }, sc[3] = { 0, 0, 0 };
	d0 *= iv->ds;
	double d1 = iv->s0 + d0;
	vec3 H = v3_madd(R->ro, R->rd, d1);
	if (R->shadow) {
		shadow_sample(R, iv, H, method, col, od);
		return;
	}
	for (size_t i = 0; i < R->nm; i++) {
		const struct rmedia *m = R->m[i];
		double dn[3] = { 1, 1, 1 };
		for (size_t j = 0; j < m->ndens; j++) {
			struct colour k = pig_eval(m->dens[j], H);
			dn[0] *= k.r;
			dn[1] *= k.g;
			dn[2] *= k.b;
		}
		for (int k = 0; k < 3; k++) {
			ext[k] += dn[k] * m->ext[k];
			if (!R->shadow) {
				em[k] += dn[k] * m->emit[k];
				sc[k] += dn[k] * m->scatter[k];
			}
		}
	}
	for (int k = 0; k < 3; k++) {
		od[k] = ext[k] * iv->ds;
		if (method != 3)
			iv->od[k] += od[k];
	}
	if (!R->shadow && !R->photon && R->use_scatter) {
		if (iv->lit)
			scatter_lights(R, iv, H, d1, sc, em);
		if (R->c->phm) /* lit or not */
			media_photons_light(R, H, sc, em);
	}
	for (int k = 0; k < 3; k++) {
		em[k] *= method == 3 ? iv->ds : iv->ds * exp(-ext[k] * d0);
		col[k] = em[k];
		if (method != 3) {
			iv->te[k] += em[k];
			iv->te2[k] += em[k] * em[k];
		}
	}
	iv->samples++;
}

/* out[k] = exp(-x[k] s), once for channels alike (a grey medium's) */
static void exp3(const double x[3], double s, double out[3])
{
	double a = -x[0] * s, b = -x[1] * s, c = -x[2] * s;
	double ea = exp(a);
	double eb = b == a ? ea : exp(b);
	double ec = c == a ? ea : c == b ? eb : exp(c);
	out[0] = ea;
	out[1] = eb;
	out[2] = ec;
}

/* ---- the methods ---- */

static double jit(struct mray *R, double jitter)
{
	return jitter != 0 ? jitter * (rng_next(R) - 0.5) : 0;
}

static double cdist(const double a[3], const double b[3])
{
	return fabs(a[0] - b[0]) + fabs(a[1] - b[1]) + fabs(a[2] - b[2]);
}

/* method 3's refinement of [d1, d3] (POV-Ray's ComputeOneMediaSampleRecursive,
 * weights and all) */
static void sample_rec(struct mray *R, struct mint *iv, double d1, double d3, const double c1[3],
		       const double c3[3], const double o1[3], const double o3[3], int depth,
		       double res[3], double ores[3])
{
	double c2[3], o2[3], r2[3], or2[3];
	double d2 = 0.5 * (d1 + d3);
	sample(R, iv, d2 + (d3 - d1) * jit(R, R->im->jitter), 3, c2, o2);
	if (depth <= 0) {
		for (int k = 0; k < 3; k++) {
			res[k] = (c1[k] + c2[k] + c3[k]) / 3.0;
			ores[k] = (o1[k] + o2[k] + o3[k]) / 3.0;
		}
		return;
	}
	if (cdist(c1, c2) > R->aa_threshold) {
		sample_rec(R, iv, d1, d2, c1, c2, o1, o2, depth - 1, r2, or2);
		for (int k = 0; k < 3; k++) {
			res[k] = r2[k] / 2.0;
			ores[k] = or2[k] / 2.0;
		}
	} else {
		for (int k = 0; k < 3; k++) {
			res[k] = c1[k] / 3.0 + c2[k] / 6.0;
			ores[k] = o1[k] / 3.0 + o2[k] / 6.0;
		}
	}
	if (cdist(c2, c3) > R->aa_threshold) {
		sample_rec(R, iv, d2, d3, c2, c3, o2, o3, depth - 1, r2, or2);
		for (int k = 0; k < 3; k++) {
			res[k] += r2[k] / 2.0;
			ores[k] += or2[k] / 2.0;
		}
	} else {
		for (int k = 0; k < 3; k++) {
			res[k] += c2[k] / 6.0 + c3[k] / 3.0;
			ores[k] += o2[k] / 6.0 + o3[k] / 3.0;
		}
	}
}

static void method3(struct mray *R, struct mint *iv, size_t n)
{
	const struct rmedia *im = R->im;
	for (size_t i = 0; i < n; i++) {
		int count = (int)(im->min_samples / 2.0) + 1;
		if (count < 2)
			count = 2;
		double dd = 1.0 / (double)(count + 1), d0 = 0;
		double c0[3], o0[3], c1[3], o1[3], res[3], ores[3];
		sample(R, &iv[i], d0 + dd * jit(R, im->jitter), 3, c0, o0);
		memset(iv[i].te, 0, sizeof iv[i].te);
		memset(iv[i].od, 0, sizeof iv[i].od);
		d0 += dd;
		for (int j = 1; j <= count; j++, d0 += dd) {
			sample(R, &iv[i], d0 + dd * jit(R, im->jitter), 3, c1, o1);
			sample_rec(R, &iv[i], d0 - dd, d0, c0, c1, o0, o1, im->aa_level - 1, res, ores);
			double nn = 1.0 / (double)count;
			/* a shadow ray's samples emit nothing: te stays 0 */
			if (!R->shadow) {
				double e[3];
				exp3(iv[i].od, nn, e);
				for (int k = 0; k < 3; k++)
					iv[i].te[k] += res[k] * e[k];
			}
			for (int k = 0; k < 3; k++)
				iv[i].od[k] += ores[k];
			memcpy(c0, c1, sizeof c0);
			memcpy(o0, o1, sizeof o0);
		}
		iv[i].samples = count;
	}
}

/* methods 1 and 2 (and shadow rays through constant media) */
static void regular(struct mray *R, struct mint *iv, size_t n, bool const_shadow)
{
	const struct rmedia *im = R->im;
	int mins = im->min_samples;
	double c[3], o[3];
	for (size_t i = 0; i < n; i++) {
		for (int j = 0; j < mins; j++) {
			if (im->method == 2)
				sample(R, &iv[i], (j + 0.5) / mins + rng_next(R) * im->jitter / mins, 2, c, o);
			else
				sample(R, &iv[i], rng_next(R), 1, c, o);
			if (const_shadow)
				break;
		}
	}
	if (R->shadow || im->max_samples <= mins)
		return;
	for (size_t i = 0; i < n; i++) {
		struct mint *v = &iv[i];
		while (v->samples < im->max_samples) {
			double nn = 1.0 / (double)v->samples, va[3];
			for (int k = 0; k < 3; k++)
				va[k] = (v->te2[k] * nn - (v->te[k] * nn) * (v->te[k] * nn)) * nn;
			double th = im->threshold[v->samples - 1];
			if (!(va[0] >= th || va[1] >= th || va[2] >= th))
				break;
			sample(R, v, rng_next(R), 1, c, o);
		}
	}
}

/* ---- a ray's media ---- */

/* the media R->m over [0, depth] applied to col (POV-Ray's ComputeMedia) */
static void media_compute(struct mray *R, double depth, struct col5 *col)
{
	const struct rform *rf = R->c->rf;
	bool use_ext = false, const_shadow = R->shadow;
	R->im = R->m[0];
	R->aa_threshold = HUGE_VAL;
	R->use_scatter = false;
	for (size_t i = 0; i < R->nm; i++) {
		const struct rmedia *m = R->m[i];
		if (m->intervals > R->im->intervals)
			R->im = m;
		R->aa_threshold = fmin(R->aa_threshold, m->aa_threshold);
		use_ext = use_ext || m->use_ext;
		R->use_scatter = R->use_scatter || m->use_scatter;
		const_shadow = const_shadow && m->constant;
	}
	if (R->shadow && !use_ext)
		return;
	rng_seed(R);
	struct mlight lbuf[16];
	struct mlit litbuf[33];
	double sbuf[32];
	size_t nlights = rf->nlights;
	R->lights = nlights <= 16 ? lbuf : xmalloc(nlights * sizeof *R->lights);
	R->nl = 0;
	if (!R->shadow)
		light_entries(R, depth);
	struct mlit *lit = R->nl <= 16 ? litbuf : xmalloc((2 * R->nl + 1) * sizeof *lit);
	double *s01 = R->nl <= 16 ? sbuf : xmalloc(2 * R->nl * sizeof *s01);
	size_t nlit = lit_stretches(R, depth, lit, s01, s01 + R->nl);
	size_t cap = ((size_t)R->im->intervals > nlit ? (size_t)R->im->intervals : nlit) + nlit + 2;
	struct mint ibuf[24];
	struct mint *iv = cap <= 24 ? ibuf : xmalloc(cap * sizeof *iv);
	size_t n = sample_intervals(R, lit, nlit, iv);
	if (iv[0].s0 > 0) {
		memmove(iv + 1, iv, n * sizeof *iv);
		n++;
		int_push(iv, &(size_t){ 0 }, false, 0, iv[1].s0, iv[1].s0);
	}
	if (iv[n - 1].s1 < depth) {
		double e = iv[n - 1].s1;
		int_push(iv, &n, false, e, depth, depth - e);
	}
	if (R->im->method == 3 && !const_shadow)
		method3(R, iv, n);
	else
		regular(R, iv, n, const_shadow);
	double Od[3] = { 0, 0, 0 }, Te[3] = { 0, 0, 0 };
	for (size_t i = 0; i < n; i++) {
		double nn = 1.0 / (double)iv[i].samples;
		if (!R->shadow) {
			double e[3];
			exp3(Od, 1.0, e);
			for (int k = 0; k < 3; k++)
				Te[k] += iv[i].te[k] * nn * e[k];
		}
		for (int k = 0; k < 3; k++)
			Od[k] += iv[i].od[k] * nn;
	}
	exp3(Od, 1.0, Od);
	col->r = col->r * Od[0] + Te[0];
	col->g = col->g * Od[1] + Te[1];
	col->b = col->b * Od[2] + Te[2];
	col->t *= grey(Od[0], Od[1], Od[2]);
	if (iv != ibuf)
		free(iv);
	if (lit != litbuf)
		free(lit);
	if (s01 != sbuf)
		free(s01);
	if (R->lights != lbuf)
		free(R->lights);
}

/* the media of the interiors of cont into R; false: none, or the ray is
 * not hollow */
static bool cont_media(struct mray *R, const struct containers *cont)
{
	R->nm = 0;
	for (int i = 0; i < cont->n; i++)
		if (!cont->hollow[i])
			return false;
	for (int i = 0; i < cont->n; i++) {
		const struct rmedia_list *ml = cont->in[i] ? cont->in[i]->rmedia : NULL;
		for (size_t j = 0; ml && j < ml->n && R->nm < MEDIA_MAX; j++)
			R->m[R->nm++] = &ml->m[j];
	}
	return R->nm > 0;
}

void media_interior(struct tctx *c, vec3 ro, vec3 rd, double depth, const struct containers *cont,
		    struct col5 *col)
{
	struct mray R;
	if (c->quality < 9 || c->rad_depth || !cont || cont->n == 0)
		return;
	R.c = c;
	R.ro = ro;
	R.rd = rd;
	R.shadow = false;
	R.photon = false;
	if (cont_media(&R, cont))
		media_compute(&R, depth, col);
}

static void atmos_into(struct mray *R, const struct rmedia_list *ml)
{
	R->nm = 0;
	for (size_t j = 0; j < ml->n && R->nm < MEDIA_MAX; j++)
		R->m[R->nm++] = &ml->m[j];
}

void media_atmos(struct tctx *c, vec3 ro, vec3 rd, double depth, struct col5 *col)
{
	struct mray R;
	if (c->quality < 9 || c->rad_depth || !c->rf->atmos)
		return;
	R.c = c;
	R.ro = ro;
	R.rd = rd;
	R.shadow = false;
	R.photon = false;
	atmos_into(&R, c->rf->atmos);
	media_compute(&R, depth, col);
}

/* ---- on the way to a light ---- */

static void cont_cross(struct containers *ct, const struct robj *o)
{
	int idx = cont_find(ct, o->ikey);
	if (idx >= 0) {
		for (int i = idx; i + 1 < ct->n; i++) {
			ct->key[i] = ct->key[i + 1];
			ct->ior[i] = ct->ior[i + 1];
			ct->hollow[i] = ct->hollow[i + 1];
			ct->in[i] = ct->in[i + 1];
		}
		ct->n--;
	} else if (ct->n < TRACE_MAX_CONT) {
		ct->key[ct->n] = o->ikey;
		ct->ior[ct->n] = o->interior->ior;
		ct->hollow[ct->n] = (o->flags & OBJ_HOLLOW) != 0;
		ct->in[ct->n] = o->interior;
		ct->n++;
	}
}

/* the media on one stretch of a shadow ray, into a: the interiors' on a
 * stretch that ends at a surface (POV-Ray's ComputeShadowColour; not on the
 * last one, to the light), the atmosphere's when atmos */
static void light_stretch(struct tctx *c, const struct containers *ct, vec3 o, vec3 L, double seg, bool inner,
			  bool atmos, double a[3])
{
	struct mray R;
	struct col5 k = { 1, 1, 1, 0, 0 };
	R.c = c;
	R.ro = o;
	R.rd = L;
	R.shadow = true;
	R.photon = false;
	if (inner && ct->n > 0 && cont_media(&R, ct))
		media_compute(&R, seg, &k);
	bool hollow = true;
	for (int i = 0; i < ct->n; i++)
		hollow = hollow && ct->hollow[i];
	if (atmos && hollow && c->rf->atmos) {
		atmos_into(&R, c->rf->atmos);
		media_compute(&R, seg, &k);
	}
	a[0] *= k.r;
	a[1] *= k.g;
	a[2] *= k.b;
}

void media_light_path(struct tctx *c, vec3 P, vec3 L, double dist, bool atmos, double a[3])
{
	struct containers ct;
	vec3 o = P, target = v3_madd(P, L, dist);
	double left = dist;
	a[0] = a[1] = a[2] = 1;
	if (c->quality < 9 || c->rad_depth)
		return;
	trace_containers_at(c->rf, P, &ct);
	for (int k = 0; k < MAX_SHADOW_CROSSINGS && left > 0; k++) {
		struct hit h;
		bool hit = trace_intersect(c, o, L, 0, left, RT_SHADOW, &h);
		light_stretch(c, &ct, o, L, hit ? h.t : left, hit, atmos, a);
		if (!hit || max3(a[0], a[1], a[2]) < 1e-10)
			return;
		cont_cross(&ct, h.obj);
		vec3 Q = v3_madd(o, L, h.t), ns, ng;
		shape_normals(&h, Q, &ns, &ng);
		o = trace_offset(Q, ng, L, h.obj->mag, o, h.t, L);
		left = v3_dot(v3_sub(target, o), L);
	}
}

/* ---- on a photon's way (photons_shoot.c) ---- */

/* the photons of one sampling interval: POV-Ray's steps of the photon's
 * spacing times the factor, fewer and longer when there would be more
 * than dep->steps; each sample's point gets a photon of the light that
 * entered the media (POV-Ray does not dim it along the way) */
static void deposit_interval(struct mray *R, struct mint *iv, const struct media_deposit *dep, const double col[3])
{
	double spacing = dep->parallel ? dep->spread : dep->spread * dep->depth;
	double fac = dep->factor, q = iv->ds / (spacing * fac);
	int n;
	if (q < dep->steps + 1.0) {
		n = (int)q;
	} else {
		n = dep->steps;
		fac = iv->ds / (spacing * n);
	}
	for (int j = 0; j < n; j++) {
		double c[3], o[3];
		double d0 = (j + 0.5 + rng_next(R) * dep->jitter - 0.5 * dep->jitter) / n;
		sample(R, iv, d0, 2, c, o);
		if (!R->use_scatter)
			continue;
		double d = d0 * iv->ds + iv->s0;
		double k = fac * dep->spread * (dep->parallel ? 1 : dep->depth + d);
		double pc[3] = { col[0] * k, col[1] * k, col[2] * k };
		if (!dep->store(dep->ctx, v3_madd(R->ro, R->rd, d), d, pc))
			return;
	}
}

/* POV-Ray's ComputeMediaAndDepositPhotons: the photon's media sampled at
 * its steps (method 2), a photon left at each, the light dimmed by the
 * optical depth of the samples */
static void media_deposit(struct mray *R, double depth, const struct media_deposit *dep, double col[3])
{
	bool use_ext = false;
	R->im = R->m[0];
	R->use_scatter = false;
	for (size_t i = 0; i < R->nm; i++) {
		const struct rmedia *m = R->m[i];
		if (m->intervals > R->im->intervals)
			R->im = m;
		use_ext = use_ext || m->use_ext;
		R->use_scatter = R->use_scatter || m->use_scatter;
	}
	if (!use_ext) /* POV-Ray: no extinction, no photons either */
		return;
	rng_seed(R);
	size_t nl = R->c->rf->nlights;
	R->lights = xmalloc((nl ? nl : 1) * sizeof *R->lights);
	light_entries(R, depth);
	struct mlit *lit = xmalloc((2 * R->nl + 1) * sizeof *lit);
	double *s01 = xmalloc((2 * R->nl + 1) * sizeof *s01);
	size_t nlit = lit_stretches(R, depth, lit, s01, s01 + R->nl);
	size_t cap = ((size_t)R->im->intervals > nlit ? (size_t)R->im->intervals : nlit) + nlit + 2;
	struct mint *iv = xmalloc(cap * sizeof *iv);
	size_t n = sample_intervals(R, lit, nlit, iv);
	if (iv[0].s0 > 0) {
		memmove(iv + 1, iv, n * sizeof *iv);
		n++;
		int_push(iv, &(size_t){ 0 }, false, 0, iv[1].s0, iv[1].s0);
	}
	if (iv[n - 1].s1 < depth) {
		double e = iv[n - 1].s1;
		int_push(iv, &n, false, e, depth, depth - e);
	}
	double Od[3] = { 0, 0, 0 };
	bool dark = false;
	for (size_t i = 0; i < n; i++) {
		deposit_interval(R, &iv[i], dep, col);
		/* an interval shorter than a step has no sample: POV-Ray's
		 * optical depth is then 0 / 0, and the photon carries no light on */
		if (iv[i].samples == 0)
			dark = true;
		else
			for (int k = 0; k < 3; k++)
				Od[k] += iv[i].od[k] / iv[i].samples;
	}
	for (int k = 0; k < 3; k++)
		col[k] = dark ? 0 : col[k] * exp(-Od[k]);
	free(iv);
	free(s01);
	free(lit);
	free(R->lights);
}

void media_photon_ray(struct tctx *c, vec3 ro, vec3 rd, double depth, const struct containers *cont,
		      const struct media_deposit *dep, double col[3])
{
	struct mray R;
	if (c->quality < 9 || !cont || cont->n == 0)
		return;
	R.c = c;
	R.ro = ro;
	R.rd = rd;
	R.shadow = false;
	R.photon = true;
	if (!cont_media(&R, cont))
		return;
	if (dep) {
		media_deposit(&R, depth, dep, col);
		return;
	}
	struct col5 k = { col[0], col[1], col[2], 0, 0 };
	media_compute(&R, depth, &k);
	col[0] = k.r;
	col[1] = k.g;
	col[2] = k.b;
}
