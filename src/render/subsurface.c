/* subsurface.c - subsurface light transport (render/subsurface.h). */
#include "render/subsurface.h"

#include <stdlib.h>
#include <string.h>

#include "util/arena.h"

/* POV-Ray's EPSILON, where its model tests against it */
#define SSS_EPS 1e-10
/* the reduced albedo table's steps */
#define SSS_STEPS 100

/* ---- the model's terms ------------------------------------------------------- */

double sss_fdr(double eta)
{
	if (eta < 1)
		return eta * eta - pow(eta, 2.25);
	double k = 1 - 1 / eta;
	return (k + 3 * pow(k, 4.5)) / 4;
}

double sss_fresnel_t(double c, double eta)
{
	double g2 = eta * eta + c * c - 1;
	if (!(g2 >= 0))
		return 1; /* POV-Ray's clamp of its NaN */
	double g = sqrt(g2);
	double a = (g - c) / (g + c);
	double b = (c * (g + c) - 1) / (c * (g - c) + 1);
	double F = 0.5 * a * a * (1 + b * b);
	return 1 - dclamp(F, 0, 1);
}

double sss_rd_total(double A, double alpha)
{
	double s = sqrt(3 * (1 - alpha));
	return alpha / 2 * (1 + exp(-4.0 / 3.0 * A * s)) * exp(-s);
}

/* the table's entry i: the albedo reflecting i / SSS_STEPS, found by
 * bisection (the reflectance grows with the albedo) and kept in single
 * precision as POV-Ray keeps it */
static double albedo_step(double A, int i)
{
	if (i <= 0)
		return 0;
	if (i >= SSS_STEPS)
		return 1;
	double want = (double)i / SSS_STEPS, lo = 0, hi = 1;
	for (int k = 0; k < 60; k++) {
		double mid = 0.5 * (lo + hi);
		if (sss_rd_total(A, mid) < want)
			lo = mid;
		else
			hi = mid;
	}
	return (float)(0.5 * (lo + hi));
}

double sss_reduced_albedo(double ior, double rd)
{
	double F = sss_fdr(ior), A = (1 + F) / (1 - F);
	double x = dclamp(rd, 0, 1) * SSS_STEPS;
	int i0 = (int)floor(x), i1 = (int)ceil(x);
	double p = x - i0;
	double a0 = albedo_step(A, i0);
	return i1 == i0 ? a0 : (1 - p) * a0 + p * albedo_step(A, i1);
}

double sss_dipole(double sps, double sa, double A, double r2)
{
	double spt = sps + sa, alpha = sps / spt;
	double str = sqrt(3 * sa * spt);
	double zr = 1 / spt, zv = zr * (1 + 4.0 / 3.0 * A);
	double dr2 = zr * zr + r2, dv2 = zv * zv + r2;
	double dr = sqrt(dr2), dv = sqrt(dv2);
	double tr = zr * (str + 1 / dr) * exp(-str * dr) / dr2;
	double tv = zv * (str + 1 / dv) * exp(-str * dv) / dv2;
	return alpha / (4 * M_PI) * (tr + tv);
}

bool sss_refract(vec3 v, vec3 n, double eta, vec3 *out)
{
	double cp = v3_dot(v, n);
	if (cp > 0)
		n = v3_neg(n);
	else
		cp = -cp;
	double ct2 = 1 + eta * eta * (cp * cp - 1);
	if (ct2 < 0)
		return false;
	*out = v3_norm(v3_add(v3_scale(v, eta), v3_scale(n, eta * cp - sqrt(ct2))));
	return true;
}

/* ---- random numbers from the hit ------------------------------------------- */

static uint64_t mix64(uint64_t x)
{
	x ^= x >> 30;
	x *= 0xbf58476d1ce4e5b9ull;
	x ^= x >> 27;
	x *= 0x94d049bb133111ebull;
	x ^= x >> 31;
	return x;
}

static uint64_t bits_of(double d)
{
	uint64_t u;
	memcpy(&u, &d, sizeof u);
	return u;
}

/* a uniform number in [0, 1) from the state s */
static double rnd(uint64_t *s)
{
	*s += 0x9e3779b97f4a7c15ull;
	return (double)(mix64(*s) >> 11) * (1.0 / 9007199254740992.0);
}

/* ---- the parts -------------------------------------------------------------- */

/* the coefficients of one layer (per mm, per channel) */
struct sss_coef {
	double sps[3], spt[3], sa[3]; /* reduced scattering, extinction; absorption */
	double A;                     /* the dipole's boundary term */
	double mm;                    /* mm per scene unit */
};

/* a light reaching a surface point: its colour, direction and cosine */
struct lit {
	double col[3];
	vec3 L;
	double cos_in;
};

static bool same_object(const struct robj *a, const struct robj *b)
{
	return a && b && a->ikey == b->ikey;
}

/* light l at the surface point Q of normal n (either side, made to face
 * the light): false when it brings nothing */
static bool light_on(struct tctx *c, const struct rlight *l, vec3 Q, vec3 n, double ofs, struct lit *out)
{
	struct light_at la;
	trace_light_sss(c, l, Q, n, ofs, &la);
	if (!la.on)
		return false;
	double ci = fabs(v3_dot(n, la.L));
	if (ci < SSS_EPS)
		return false;
	out->col[0] = la.r;
	out->col[1] = la.g;
	out->col[2] = la.b;
	out->L = la.L;
	out->cos_in = ci;
	return true;
}

static bool lights_object(const struct rlight *l, const struct robj *o)
{
	return !(l->lgroup ? l->lgroup != o->lgroup : o->lg_noglobal);
}

/* the diffuse part: samples from a base point below the hit */
static void sss_diffuse(struct tctx *c, const struct sss_hit *h, const struct sss_coef *k, int n,
			uint64_t *rs, double E[3])
{
	const struct rform *rf = c->rf;
	double mean_sa = grey(k->sa[0], k->sa[1], k->sa[2]);
	double mean_sps = grey(k->sps[0], k->sps[1], k->sps[2]);
	double afd = 1 / ((mean_sa + mean_sps) * k->mm); /* in scene units */
	vec3 in = v3_neg(h->N);
	/* one mean free path below, but never nearer the back than the front */
	struct hit bh;
	vec3 bo = offset_by(h->P, h->Ng, in, h->ofs);
	vec3 base;
	if (trace_intersect(c, bo, in, 0, 2 * afd, RT_REFRACT, &bh))
		base = v3_madd(h->P, in, same_object(bh.obj, h->o) ? bh.t / 2 : fmin(afd, bh.t - SSS_EPS));
	else
		base = v3_madd(h->P, in, afd);
	double cos_out = v3_dot(v3_neg(h->D), h->N);
	double ft_out = sss_fresnel_t(dclamp(cos_out, -1, 1), h->eta);
	double acc[3] = { 0, 0, 0 };
	int used = 0;
	/* a lattice of directions over the sphere, shifted at random */
	double s1 = rnd(rs), s2 = rnd(rs);
	const double golden = 0.6180339887498949;
	for (int i = 0; i < n; i++) {
		double u = (i + s1) / n, v = fmod(i * golden + s2, 1.0);
		double z = 1 - 2 * u, r = sqrt(fmax(0, 1 - z * z)), ph = 2 * M_PI * v;
		vec3 dir = v3(r * cos(ph), r * sin(ph), z);
		struct hit sh;
		if (!trace_intersect(c, base, dir, 0, HUGE_VAL, RT_REFRACT, &sh))
			continue;
		vec3 Q = v3_madd(base, dir, sh.t);
		vec3 ns, ng;
		shape_normals(&sh, Q, &ns, &ng);
		double cphi = fmax(fabs(v3_dot(dir, ns)), 0.01);
		double area = 4 * M_PI * (sh.t * k->mm) * (sh.t * k->mm) / cphi;
		if (area == 0)
			continue;
		used++;
		if (!same_object(sh.obj, h->o))
			continue;
		double r2 = v3_len2(v3_sub(Q, h->P)) * k->mm * k->mm;
		double qofs = offset_size(Q, sh.obj->mag, base, sh.t, dir);
		double rd[3];
		bool dip = false;
		for (size_t li = 0; li < rf->nlights; li++) {
			const struct rlight *l = &rf->lights[li];
			struct lit lt;
			if (!lights_object(l, h->o) || !light_on(c, l, Q, ns, qofs, &lt))
				continue;
			if (!dip) {
				for (int j = 0; j < 3; j++)
					rd[j] = sss_dipole(k->sps[j], k->sa[j], k->A, r2) * area;
				dip = true;
			}
			double F = sss_fresnel_t(lt.cos_in, h->eta) * ft_out;
			for (int j = 0; j < 3; j++)
				acc[j] += lt.col[j] * lt.cos_in * F * rd[j];
		}
	}
	if (used > 0)
		for (int j = 0; j < 3; j++)
			E[j] += acc[j] / used;
}

/* one light's single scattering at the point B, s_out (mm) along the
 * refracted eye ray, for channel j's coefficients: the factor of its colour */
static void single_one(struct tctx *c, const struct sss_hit *h, const struct sss_coef *k, const struct rlight *l,
		       vec3 B, double s_out, double cos_out, double cos_out_r, int j, double *Lo)
{
	vec3 L;
	if (l->parallel || l->kind == LIGHT_PARALLEL_POINT || l->kind == LIGHT_CYLINDER)
		L = v3_neg(l->dir);
	else {
		vec3 d = v3_sub(l->pos, B);
		double dl = v3_len(d);
		if (!(dl > 0))
			return;
		L = v3_scale(d, 1 / dl);
	}
	struct hit xh;
	if (!trace_intersect(c, B, L, 0, HUGE_VAL, RT_REFRACT, &xh) || !same_object(xh.obj, h->o))
		return;
	vec3 X = v3_madd(B, L, xh.t);
	vec3 ns, ng;
	shape_normals(&xh, X, &ns, &ng);
	struct lit lt;
	if (!light_on(c, l, X, ns, offset_size(X, xh.obj->mag, B, xh.t, L), &lt))
		return;
	double ci = lt.cos_in;
	double si2 = (1 - ci * ci) / (h->eta * h->eta);
	double cr2 = 1 - si2;
	if (cr2 < 0)
		return;
	double cir = sqrt(cr2);
	if (cir <= SSS_EPS)
		return;
	double st = k->spt[j];
	double s_in = xh.t * k->mm * ci / cir;
	double F = sss_fresnel_t(ci, h->eta) * sss_fresnel_t(cos_out, h->eta);
	double stc = st + fabs(cos_out_r / cir) * st;
	double f = k->sps[j] * F * 0.25 / stc * exp(-s_in * st) * exp(-s_out * st);
	if (!(f < DBL_MAX))
		f = DBL_MAX;
	*Lo += lt.col[j] * ci * f;
}

/* the single scattering part along the refracted eye ray T, which meets
 * the object's far side dist mm away */
static void sss_single(struct tctx *c, const struct sss_hit *h, const struct sss_coef *k, int n, vec3 T,
		       double dist, uint64_t *rs, double E[3])
{
	const struct rform *rf = c->rf;
	if (n <= 0)
		return;
	double cos_out = dclamp(v3_dot(v3_neg(h->D), h->N), -1, 1);
	double ie = 1 / h->eta;
	double cos_out_r = sqrt(fmax(0, 1 - ie * ie * (1 - cos_out * cos_out)));
	for (int j = 0; j < 3; j++) {
		double s = rnd(rs), acc = 0;
		for (int i = 0; i < n; i++) {
			double eps = (i + s) / n; /* stratified in (0, 1) */
			double s_out = fabs(log(eps)) / k->spt[j];
			if (!(s_out < dist))
				continue;
			vec3 B = v3_madd(h->P, T, s_out / k->mm);
			for (size_t li = 0; li < rf->nlights; li++)
				if (lights_object(&rf->lights[li], h->o))
					single_one(c, h, k, &rf->lights[li], B, s_out, cos_out, cos_out_r, j, &acc);
		}
		E[j] += acc / n;
	}
}

/* the unscattered part: the eye ray through the object (hit xh at dist mm
 * along T) and out again */
static void sss_through(struct tctx *c, const struct sss_hit *h, const struct sss_coef *k, vec3 T,
			const struct hit *xh, double dist, double E[3])
{
	double att[3];
	for (int j = 0; j < 3; j++)
		att[j] = exp(-k->spt[j] * dist);
	double w = max3(att[0], att[1], att[2]);
	if (!(w > c->adc) || !same_object(xh->obj, h->o))
		return;
	vec3 P2 = v3_madd(h->P, T, xh->t);
	vec3 ns, ng;
	shape_normals(xh, P2, &ns, &ng);
	vec3 T2;
	if (!sss_refract(T, ns, h->eta, &T2))
		return;
	vec3 org = offset_by(P2, ng, T2, offset_size(P2, xh->obj->mag, h->P, xh->t, T));
	/* the lights scratch of the hit being shaded outlives this ray */
	size_t nl = c->rf->nlights;
	struct light_at keep[8], *saved = nl <= 8 ? keep : xmalloc(nl * sizeof *saved);
	memcpy(saved, c->lights, nl * sizeof *saved);
	double depth;
	c->rays_refracted++;
	struct col5 r = trace_level(c, org, T2, h->level + 1, h->weight * w, RT_REFRACT, h->cont, &depth);
	memcpy(c->lights, saved, nl * sizeof *saved);
	if (saved != keep)
		free(saved);
	E[0] += r.r * att[0];
	E[1] += r.g * att[1];
	E[2] += r.b * att[2];
}

void sss_shade(struct tctx *c, const struct sss_hit *h, const struct finish *fin, const double pc[3], double E[3])
{
	const struct rform *rf = c->rf;
	int nd = rf->sss.samples_diffuse, ns = rf->sss.samples_single;
	if (c->sss_depth >= 2)
		return;
	if (c->sss_depth == 1)
		nd = ns = 1;
	c->sss_depth++;
	struct sss_coef k;
	double F = sss_fdr(h->eta);
	k.A = (1 + F) / (1 - F);
	k.mm = rf->sss.mm_per_unit;
	for (int j = 0; j < 3; j++) {
		double a = sss_reduced_albedo(h->o->interior->ior, pc[j] * fin->diffuse);
		a = fmax(a, 1e-9); /* a black channel: nothing scatters back */
		k.sps[j] = 1 / fin->sss_translucency[j];
		k.spt[j] = k.sps[j] / a;
		k.sa[j] = k.spt[j] - k.sps[j];
	}
	uint64_t rs = mix64(bits_of(h->P.x) * 3 + mix64(bits_of(h->P.y) * 5 + mix64(bits_of(h->P.z) * 7 +
										    (uint64_t)c->sss_depth)));
	const struct containers *sc = c->shadow_cont;
	c->shadow_cont = h->cont;
	sss_diffuse(c, h, &k, nd, &rs, E);
	vec3 T;
	if (sss_refract(h->D, h->N, 1 / h->eta, &T)) {
		struct hit xh;
		vec3 org = offset_by(h->P, h->Ng, T, h->ofs);
		bool found = trace_intersect(c, org, T, 0, HUGE_VAL, RT_REFRACT, &xh);
		double dist = found ? xh.t * k.mm : HUGE_VAL;
		sss_single(c, h, &k, ns, T, dist, &rs, E);
		if (found)
			sss_through(c, h, &k, T, &xh, dist, E);
	}
	c->shadow_cont = sc;
	c->sss_depth--;
}
