/* trace_shade.c - shading a hit: the lights as seen from it (spots,
 * cylinders, fading, area lights, shadows) and the layers of its texture
 * (ambient, diffuse, highlights, iridescence, reflection, transmission and
 * refraction) (POVRAY_FACTS 4.1-4.13, 5.x). */
#include "render/trace.h"

#include <string.h>

#include "render/media.h"
#include "render/noise.h"
#include "render/dispersion.h"
#include "render/normal.h"
#include "render/photons.h"
#include "render/pigment.h"
#include "render/radiosity.h"
#include "render/subsurface.h"
#include "render/texture.h"

/* ---- lights ------------------------------------------------------------------ */

static double smooth01(double s) { return s * s * (3 - 2 * s); }

static uint32_t hash32(uint64_t x)
{
	x ^= x >> 33;
	x *= 0xff51afd7ed558ccdull;
	x ^= x >> 33;
	x *= 0xc4ceb9fe1a85ec53ull;
	x ^= x >> 33;
	return (uint32_t)x;
}

static uint64_t dbits(double d)
{
	uint64_t u;
	memcpy(&u, &d, sizeof u);
	return u;
}

/* The seed of an area light's jitter at P: P's place relative to the
 * light in units of the light's size, on a grid of 2^-24 of it, so that the
 * same point of a scaled or moved scene draws the same jitter (a hash of
 * P's own bits would change with every scale that is not a power of two). */
static uint64_t jitter_seed(vec3 P, const struct rlight *l)
{
	double size = v3_len(l->axis1) + v3_len(l->axis2);
	vec3 q = v3_sub(P, l->pos);
	double c[3] = { q.x, q.y, q.z };
	uint64_t s = 0;
	for (int i = 0; i < 3; i++) {
		double u = size > 0 ? c[i] / size * 16777216.0 : c[i];
		/* far out of the grid's range: the bits themselves */
		uint64_t k = fabs(u) < 9.0e15 ? (uint64_t)(int64_t)floor(u) : dbits(u);
		s = s * 0x9E3779B97F4A7C15ull + k;
	}
	return s;
}

/* optics: projected_through (POV-Ray's TracePointLightShadowRay): the ray
 * from P along L must meet the light's object before the light (at dist);
 * only what lies nearer than that hit, less POV-Ray's 0.001, then shadows
 * it.  False: no light.  *sdist: how far the shadow ray runs (<= 0: no
 * shadow ray) */
static bool projected(const struct rlight *l, vec3 P, vec3 L, double dist, double *sdist)
{
	struct hit h;
	if (!shape_nearest(l->proj, P, L, 0, dist, &h))
		return false;
	*sdist = h.t - 0.001;
	return true;
}

/* the shadow of one ray towards l (its projected_through first) */
static struct col5 shadow_ray(struct tctx *c, const struct rlight *l, vec3 P, vec3 L, double dist)
{
	struct col5 s = { 1, 1, 1, 0, 0 };
	double sdist = dist;
	if (l->proj && !projected(l, P, L, dist, &sdist))
		return (struct col5){ 0, 0, 0, 0, 0 };
	if (!l->shadowless && sdist > 0)
		s = trace_shadow(c, P, L, sdist);
	return s;
}

struct area_ctx {
	struct tctx *c;
	const struct rlight *l;
	vec3 P, a1, a2;
	int n1, n2;
	uint64_t seed;
	double cl[3]; /* |attenuated light colour| */
};

static void area_sample(struct area_ctx *A, int u, int v, double out[3])
{
	size_t idx = (size_t)v * (size_t)A->n1 + (size_t)u;
	double *cc = &A->c->area_col[3 * idx];
	if (A->c->area_done[idx]) {
		out[0] = cc[0];
		out[1] = cc[1];
		out[2] = cc[2];
		return;
	}
	const struct rlight *sl = A->l;
	double fu = u, fv = v;
	if (sl->jitter) {
		uint32_t h1 = hash32(A->seed ^ ((uint64_t)idx * 0x9E3779B97F4A7C15ull));
		uint32_t h2 = hash32((uint64_t)h1 * 0x632BE59BD9B4E019ull + idx);
		fu += (h1 / 4294967296.0) - 0.5;
		fv += (h2 / 4294967296.0) - 0.5;
	}
	double su = A->n1 > 1 ? fu / (A->n1 - 1) - 0.5 : 0;
	double sv = A->n2 > 1 ? fv / (A->n2 - 1) - 0.5 : 0;
	if (sl->circular && A->n1 > 1 && A->n2 > 1) {
		/* square shells onto circles: scale by max(|u|,|v|) / |(u,v)|,
		 * with POV-Ray's small shift so the centre is never 0/0 */
		su = fu / (A->n1 - 1) - 0.5 + 0.001;
		sv = fv / (A->n2 - 1) - 0.5 + 0.001;
		double k = fmax(fabs(su), fabs(sv)) / sqrt(su * su + sv * sv);
		su *= k;
		sv *= k;
	}
	vec3 lp = v3_madd(v3_madd(A->l->pos, A->a1, su), A->a2, sv);
	vec3 d = v3_sub(lp, A->P);
	double dist = v3_len(d);
	struct col5 s = { 1, 1, 1, 0, 0 };
	if (dist > 0)
		s = shadow_ray(A->c, sl, A->P, v3_scale(d, 1.0 / dist), dist);
	cc[0] = out[0] = s.r;
	cc[1] = out[1] = s.g;
	cc[2] = out[2] = s.b;
	A->c->area_done[idx] = 1;
}

/* corners differ: compared as light colour x shadow, like POV-Ray */
static bool differ(const struct area_ctx *A, const double a[3], const double b[3])
{
	return fabs(a[0] - b[0]) * A->cl[0] + fabs(a[1] - b[1]) * A->cl[1] +
		       fabs(a[2] - b[2]) * A->cl[2] >
	       0.1;
}

static void area_rec(struct area_ctx *A, int u1, int v1, int u2, int v2, int level, double out[3])
{
	double c00[3], c10[3], c01[3], c11[3];
	area_sample(A, u1, v1, c00);
	area_sample(A, u2, v1, c10);
	area_sample(A, u1, v2, c01);
	area_sample(A, u2, v2, c11);
	bool small = (u2 - u1 <= 1) && (v2 - v1 <= 1);
	bool split = !small && (level < A->l->adaptive || differ(A, c00, c10) ||
				differ(A, c00, c01) || differ(A, c10, c11) || differ(A, c01, c11));
	if (!split) {
		for (int i = 0; i < 3; i++)
			out[i] = 0.25 * (c00[i] + c10[i] + c01[i] + c11[i]);
		return;
	}
	int um0 = (u1 + u2) / 2, um1 = (u1 + u2 + 1) / 2;
	int vm0 = (v1 + v2) / 2, vm1 = (v1 + v2 + 1) / 2;
	double q[4][3];
	area_rec(A, u1, v1, um0, vm0, level + 1, q[0]);
	area_rec(A, um1, v1, u2, vm0, level + 1, q[1]);
	area_rec(A, u1, vm1, um0, v2, level + 1, q[2]);
	area_rec(A, um1, vm1, u2, v2, level + 1, q[3]);
	for (int i = 0; i < 3; i++)
		out[i] = 0.25 * (q[0][i] + q[1][i] + q[2][i] + q[3][i]);
}

static struct col5 area_shadow(struct tctx *c, const struct rlight *l, vec3 P, vec3 L,
			       const double cl[3])
{
	const struct rlight *sl = l;
	struct area_ctx A;
	A.c = c;
	A.l = l;
	A.P = P;
	A.n1 = sl->size1 > 1 ? sl->size1 : 1;
	A.n2 = sl->size2 > 1 ? sl->size2 : 1;
	A.a1 = l->axis1;
	A.a2 = l->axis2;
	A.seed = jitter_seed(P, l);
	for (int k = 0; k < 3; k++)
		A.cl[k] = fabs(cl[k]);
	if (sl->orient) {
		/* axes perpendicular to L, both as long as axis1 */
		double len = v3_len(l->axis1);
		vec3 ref = fabs(fabs(L.z) - 1) < 0.01 ? v3(0, 1, 0) : v3(0, 0, 1);
		vec3 t1 = v3_norm(v3_cross(L, ref));
		vec3 t2 = v3_norm(v3_cross(L, t1));
		A.a1 = v3_scale(t1, len);
		A.a2 = v3_scale(t2, len);
	}
	memset(c->area_done, 0, (size_t)A.n1 * (size_t)A.n2);
	double out[3];
	area_rec(&A, 0, 0, A.n1 - 1, A.n2 - 1, 0, out);
	struct col5 s = { out[0], out[1], out[2], 0, 0 };
	return s;
}

/* The light l as seen from the hit point P (facing normals Nl, Ng; ofs:
 * the hit's offset_size for the shadow ray's origin).  allow_back: keep
 * lights behind the surface (diffuse_back, double_illuminate). */
static void light_at(struct tctx *c, const struct rlight *l, vec3 P, vec3 Nl, vec3 Ng,
		     double ofs, bool allow_back, struct light_at *out)
{
	const struct rlight *sl = l;
	out->on = false;
	out->shadowless = sl->shadowless;
	bool parallel = sl->parallel || sl->kind == LIGHT_PARALLEL_POINT || sl->kind == LIGHT_CYLINDER;
	vec3 L;
	double dist;
	if (parallel) {
		L = v3_neg(l->dir);
		dist = v3_dot(v3_sub(l->pos, P), L);
	} else {
		vec3 d = v3_sub(l->pos, P);
		dist = v3_len(d);
		if (!(dist > 0))
			return;
		L = v3_scale(d, 1.0 / dist);
	}
	double f = 1;
	if (sl->kind == LIGHT_SPOT) {
		double ct = v3_dot(v3_neg(L), l->dir);
		if (parallel)
			ct = v3_dot(v3_norm(v3_sub(P, l->pos)), l->dir);
		if (ct <= 0)
			return;
		f = sl->tightness != 0 ? pow(ct, sl->tightness) : 1;
		if (ct < l->cos_radius) {
			if (ct <= l->cos_falloff)
				return;
			f *= smooth01((ct - l->cos_falloff) / (l->cos_radius - l->cos_falloff));
		}
	} else if (sl->kind == LIGHT_CYLINDER) {
		vec3 w = v3_sub(P, l->pos);
		double k = v3_dot(w, l->dir);
		if (k <= 0)
			return;
		double dp = v3_len(v3_madd(w, l->dir, -k));
		double rad = l->cos_radius, fall = l->cos_falloff;
		if (dp > fall)
			return;
		f = sl->tightness != 0 ? pow(1 - dp / fall, sl->tightness) : 1;
		if (dp > rad && fall > rad)
			f *= smooth01((fall - dp) / (fall - rad));
	}
	if (sl->fade_power > 0 && sl->fade_distance != 0)
		f *= 2.0 / (1.0 + pow(fabs(dist / sl->fade_distance), sl->fade_power));
	double r = l->colour.r * f, g = l->colour.g * f, b = l->colour.b * f;
	if (fabs(r) < 1e-10 && fabs(g) < 1e-10 && fabs(b) < 1e-10)
		return;
	out->back = v3_dot(Nl, L) < 1e-10;
	if (out->back && !allow_back)
		return;
	vec3 Pofs = offset_by(P, Ng, L, ofs);
	/* shadows, and a projected_through light even without them */
	if ((!sl->shadowless || l->proj) && c->quality >= 4 && (c->rf->features & FEAT_SHADOWS)) {
		struct col5 S;
		double cl[3] = { r, g, b };
		c->occ_slot = &c->occ[l - c->rf->lights];
		if (l->area && c->quality >= 5 && !c->rad_depth && !c->sss_point) /* radiosity's rays: point lights */
			S = area_shadow(c, l, Pofs, L, cl);
		else if (dist > 0)
			S = shadow_ray(c, l, Pofs, L, dist);
		else
			S = (struct col5){ 1, 1, 1, 0, 0 };
		c->occ_slot = NULL;
		if (fabs(S.r) < 1e-10 && fabs(S.g) < 1e-10 && fabs(S.b) < 1e-10)
			return;
		r *= S.r;
		g *= S.g;
		b *= S.b;
		if (c->rf->nfogs && !sl->shadowless && sl->media_interaction && sl->media_attenuation && dist > 0) {
			/* fog on the way to the light (POV-Ray's ComputeShadowMedia) */
			double a[3];
			trace_fog_light_path(c, Pofs, L, dist, a);
			r *= a[0];
			g *= a[1];
			b *= a[2];
		}
		if (c->rf->has_media && dist > 0) {
			double a[3]; /* media on the way (render/media.h) */
			media_light_path(c, Pofs, L, dist, sl->media_interaction && sl->media_attenuation, a);
			r *= a[0];
			g *= a[1];
			b *= a[2];
		}
	}
	out->on = true;
	out->L = L;
	out->r = r;
	out->g = g;
	out->b = b;
}

void trace_light_at(struct tctx *c, const struct rlight *l, vec3 P, struct light_at *out)
{
	vec3 N = v3(0, 1, 0);
	light_at(c, l, P, N, N, 0, true, out);
}

void trace_light_sss(struct tctx *c, const struct rlight *l, vec3 P, vec3 N, double ofs, struct light_at *out)
{
	c->sss_point = true;
	light_at(c, l, P, N, N, ofs, true, out);
	c->sss_point = false;
}

/* the empirical metallic curve of POVRAY_FACTS 4.5 */
static double metal_f(double cosang)
{
	double x = acos(dclamp(cosang, -1, 1)) / (M_PI / 2);
	double F = 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903;
	return dclamp(F, 0, 1);
}

/* ---- surface shading -------------------------------------------------------- */

#define MAX_LAYERS 16

static double fresnel(double n, double ci)
{
	double rad = n * n + ci * ci - 1;
	if (!(rad > 0))
		return 1;
	double g = sqrt(rad);
	double a = (g - ci) / (g + ci);
	double b = (ci * (g + ci) - 1) / (ci * (g - ci) + 1);
	return dclamp(0.5 * a * a * (1 + b * b), 0, 1);
}

/* The mirror direction of D about the shading normal N, kept on the side of
 * the raw facing normal Nr (POV-Ray's ComputeReflection fix for perturbed
 * normals). */
static vec3 reflect_dir(vec3 D, vec3 N, vec3 Nr)
{
	vec3 R = v3_madd(D, N, -2 * v3_dot(D, N));
	double n = v3_dot(R, Nr);
	if (n < 0) {
		if (v3_dot(R, N) < 0)
			R = v3_madd(D, Nr, -2 * v3_dot(D, Nr));
		else
			R = v3_madd(R, Nr, -2 * n);
	}
	return v3_norm(R);
}

/* quality < 2: flat pigment colours; layers are walked as usual and the
 * last one reached wins (checked against POV-Ray +Q1) */
static struct col5 shade_flat(const struct rform *rf, const struct rtex *tx, vec3 P, const struct pat_isect *x)
{
	struct col5 res = { 0, 0, 0, 0, 0 };
	double fl[3] = { 1, 1, 1 };
	for (size_t l = 0; l < tx->n; l++) {
		struct colour pc = pig_eval_x(tx->layers[l].pig, P, x);
		res.r = pc.r;
		res.g = pc.g;
		res.b = pc.b;
		fl[0] *= pc.r * pc.f + pc.t;
		fl[1] *= pc.g * pc.f + pc.t;
		fl[2] *= pc.b * pc.f + pc.t;
		if (!(fmin(1.0, fabs(grey(fl[0], fl[1], fl[2]))) > rf->adc_bailout))
			break;
	}
	return res;
}

/* What the steps of shading one hit share. */
struct shading {
	struct tctx *c;
	const struct shade_in *si;
	const struct robj *o;
	const struct rtex *tx;
	vec3 P, D, Nl, Ng;
	vec3 Q;         /* where the pigments and normals are evaluated (P, or
	                 * moved by a patterned texture's turbulence) */
	vec3 Ntop;      /* the top layer's normal, for refraction */
	struct pat_isect hx; /* the hit as the patterns of the hit see it */
	double ofs;     /* the size of every secondary ray's origin offset from P */
	bool dbl;       /* double_illuminate */
	bool bump;      /* the layers perturb their normals */
	double nrel;    /* relative IOR for fresnel */
	struct col5 res;
	/* the layers' filter and what passes them */
	double fil[3], trans;
	size_t nused;   /* layers reached */
	double refl[MAX_LAYERS][3];
	double rexp[MAX_LAYERS];
	double rwt[MAX_LAYERS];
	bool has_refl[MAX_LAYERS];
	vec3 Nref[MAX_LAYERS]; /* each layer's shading normal */
	/* radiosity: wanted here, and the ambient light found (front, back) */
	bool rad, rad_done, rad_back_done;
	double amb[3], amb_back[3];
	/* photons: gathered at this hit (once, by the first layer), radius */
	bool ph_done;
	double ph_r;
	/* subsurface light transport is on (render/subsurface.h): a layer
	 * whose finish has it has no diffuse term of its own */
	bool sss;
};

/* the lights as seen from the hit (shared by the layers) */
static void shade_lights(struct shading *S)
{
	struct tctx *c = S->c;
	const struct rform *rf = c->rf;
	const struct rtex *tx = S->tx;
	/* per-thread scratch: dead before shading recurses */
	struct light_at *la = c->lights;
	bool allow_back = S->dbl;
	for (size_t i = 0; i < tx->n; i++)
		if (tx->layers[i].fin->diffuse_back != 0)
			allow_back = true;
	/* a perturbed normal may face a light the surface turns away from:
	 * each layer decides with its own normal (POV-Ray; normals are on
	 * from quality 8) */
	if (S->bump)
		allow_back = true;
	c->ph_collect = c->ph && !(S->o->flags & OBJ_PH_NO_COLLECT);
	const struct containers *sc = c->shadow_cont;
	c->shadow_cont = S->si->cont;
	const struct robj *o = S->o;
	for (size_t i = 0; i < rf->nlights; i++) {
		const struct rlight *l = &rf->lights[i];
		/* light_group: a group's lights light its objects only; the
		 * global lights all but groups' objects without global_lights */
		if (l->lgroup ? l->lgroup != o->lgroup : o->lg_noglobal) {
			la[i].on = false;
			continue;
		}
		c->ph_light = l->ph_flags;
		light_at(c, l, S->P, S->Nl, S->Ng, S->ofs, allow_back, &la[i]);
	}
	c->shadow_cont = sc;
	c->ph_collect = false;
}

/* relative IOR for fresnel: entering n_obj / n_outside */
static double shade_nrel(const struct shade_in *si, const struct robj *o)
{
	int idx = cont_find(si->cont, o->ikey);
	double outside = 1;
	if (idx < 0) {
		if (si->cont->n > 0)
			outside = si->cont->ior[si->cont->n - 1];
		return o->interior->ior / outside;
	}
	/* leaving: into the atmosphere, 1 / n_obj; else POV-Ray's quirk (its
	 * ComputeRelativeIOR): the innermost interior's ior over n_obj, which
	 * is 1 when this object is the innermost */
	if (si->cont->n == 1)
		return 1 / o->interior->ior;
	return si->cont->ior[si->cont->n - 1] / o->interior->ior;
}

/* one light's diffuse, highlights and iridescence on layer fin at the
 * normal Nb, added to E */
static void layer_light(const struct shading *S, const struct finish *fin, const struct light_at *li,
			size_t i, vec3 Nb, double att, const double pcol[3], double E[3])
{
	const struct rform *rf = S->c->rf;
	vec3 P = S->P, D = S->D;
	vec3 L = li->L;
	double Cl[3] = { li->r, li->g, li->b };
	double nd = v3_dot(Nb, L);
	double acc[3] = { 0, 0, 0 };
	/* behind the surface: diffuse_back only, unless double_illuminate */
	bool backside = (S->bump ? nd < 1e-10 : li->back) && !S->dbl;
	if (backside && fin->diffuse_back == 0)
		return;
	double dif = backside ? fin->diffuse_back : fin->diffuse;
	if (fin->sss && S->sss)
		dif = 0;
	if (dif != 0) {
		double I = (fin->brilliance != 1 ? pow(fabs(nd), fin->brilliance) : fabs(nd)) * dif * att;
		if (fin->crand > 0) {
			/* deterministic "random" graininess from the hit point */
			uint32_t hh = hash32(dbits(P.x) * 3 + dbits(P.y) * 5 + dbits(P.z) * 7 + i);
			I -= fin->crand * (hh / 4294967296.0);
		}
		for (int k = 0; k < 3; k++)
			acc[k] += I * pcol[k] * Cl[k];
	}
	if (!li->shadowless && !backside && (fin->phong > 0 || fin->specular > 0) &&
	    S->si->type != RT_RADIOSITY) {
		double mf = 1;
		if (fin->metallic != 0)
			mf = metal_f(nd);
		double hc[3];
		for (int k = 0; k < 3; k++)
			hc[k] = fin->metallic != 0 ? Cl[k] * (1 + fin->metallic * (1 - mf) * (pcol[k] - 1))
						   : Cl[k];
		if (fin->phong > 0) {
			vec3 R = v3_madd(D, Nb, -2 * v3_dot(D, Nb));
			double cp = v3_dot(R, L);
			if (cp > 0 && !(fin->phong_size >= 60 && cp <= 0.0008)) {
				double I = fin->phong * pow(cp, fin->phong_size);
				for (int k = 0; k < 3; k++)
					acc[k] += I * hc[k];
			}
		}
		if (fin->specular > 0) {
			vec3 H = v3_scale(v3_sub(L, D), 0.5);
			double hl = v3_len(H);
			double ct = hl > 0 ? v3_dot(H, Nb) / hl : 0;
			if (ct > 0) {
				double I = fin->specular * pow(ct, fin->roughness_inv);
				for (int k = 0; k < 3; k++)
					acc[k] += I * hc[k];
			}
		}
	}
	if (fin->irid != 0) {
		double lam[3] = { rf->irid_wavelength.x, rf->irid_wavelength.y, rf->irid_wavelength.z };
		double path = fabs(nd) + fabs(v3_dot(Nb, D)), thick = fin->irid_thickness;
		if (fin->irid_turbulence != 0) {
			/* POV-Ray's film: its thickness varied by turbulence at the
			 * world point (5 octaves, omega 0.5, lambda 2) */
			struct noise_turb t = { 5, 0.5, 2.0 };
			double n = noise_turbulence(v3_add(S->P, rf->origin), &t, rf->noise_gen);
			thick *= 1.0 + (2.0 * n - 1.0) * fin->irid_turbulence;
		}
		for (int k = 0; k < 3; k++)
			acc[k] *= 1 + fin->irid * cos(2 * M_PI * thick * path / lam[k]);
	}
	E[0] += acc[0];
	E[1] += acc[1];
	E[2] += acc[2];
}

/* the photons around the hit lighting layer fin as so many small lights
 * (POV-Ray's ComputePhotonDiffuseLight), added to E */
static TEX_COLD void shade_photons(struct shading *S, const struct finish *fin, vec3 Nb, double att,
				   const double pcol[3], double E[3])
{
	struct tctx *c = S->c;
	if (fin->diffuse == 0 && fin->diffuse_back == 0 && fin->specular == 0 && fin->phong == 0)
		return;
	if (!S->ph_done) {
		S->ph_r = photons_gather_adaptive(c->ph, c->phg, S->P, Nb);
		S->ph_done = true;
	}
	const struct ph_gather *g = c->phg;
	double acc[3] = { 0, 0, 0 };
	for (int j = 0; j < g->n; j++) {
		const struct photon *p = g->p[j];
		struct light_at la;
		la.on = true;
		la.shadowless = false;
		la.L = photon_dir(p);
		/* POV-Ray's lambertian compensation, at most tenfold */
		double a = 1 / dclamp(v3_dot(S->Nl, la.L), 0.1, 1);
		la.r = p->col[0] * a;
		la.g = p->col[1] * a;
		la.b = p->col[2] * a;
		la.back = v3_dot(Nb, la.L) < 1e-10;
		layer_light(S, fin, &la, (size_t)j, Nb, att, pcol, acc);
	}
	/* the radius in the map's unit, as the colours are (exact scaling) */
	double ru = S->ph_r / c->ph->unit;
	double k = 1 / (M_PI * ru * ru);
	for (int i = 0; i < 3; i++)
		E[i] += acc[i] * k;
}

/* layer l's reflectivity (rgb) for the cosine cos_b, and its weight */
static void layer_reflectivity(struct shading *S, size_t l, const struct finish *fin, double cos_b,
			       const double pcol[3])
{
	const struct colour *mn = &fin->reflect_min, *mx = &fin->reflect_max;
	S->has_refl[l] = !(mn->r == 0 && mn->g == 0 && mn->b == 0 && mx->r == 0 && mx->g == 0 &&
			   mx->b == 0);
	double *rv = S->refl[l];
	rv[0] = rv[1] = rv[2] = 0;
	S->rexp[l] = fin->reflect_exponent_inv;
	S->rwt[l] = 0;
	if (!S->has_refl[l])
		return;
	if (fin->reflect_fresnel) {
		double F = fresnel(S->nrel, cos_b);
		rv[0] = F * mx->r + (1 - F) * mn->r;
		rv[1] = F * mx->g + (1 - F) * mn->g;
		rv[2] = F * mx->b + (1 - F) * mn->b;
		S->rwt[l] = max3(rv[0], rv[1], rv[2]);
	} else {
		double fr = fin->reflect_falloff == 1 ? 1 - cos_b : pow(1 - cos_b, fin->reflect_falloff);
		if (fabs(fr) < 1e-10) {
			rv[0] = mn->r;
			rv[1] = mn->g;
			rv[2] = mn->b;
		} else if (fabs(fr - 1) < 1e-10) {
			rv[0] = mx->r;
			rv[1] = mx->g;
			rv[2] = mx->b;
		} else {
			rv[0] = fr * mx->r + (1 - fr) * mn->r;
			rv[1] = fr * mx->g + (1 - fr) * mn->g;
			rv[2] = fr * mx->b + (1 - fr) * mn->b;
		}
		S->rwt[l] = fmax(max3(mx->r, mx->g, mx->b), max3(mn->r, mn->g, mn->b));
	}
	if (fin->reflect_metallic != 0) {
		double F = metal_f(cos_b);
		for (int k = 0; k < 3; k++)
			rv[k] *= 1 + fin->reflect_metallic * (1 - F) * (pcol[k] - 1);
	}
}

/* radiosity's ambient light on a layer (once per hit, at the first layer
 * it matters to; the back for diffuse_back), and the emission, into E */
static TEX_COLD void shade_radiosity(struct shading *S, const struct finish *fin, const double pc[3], double att,
			    vec3 Nb, double E[3])
{
	struct tctx *c = S->c;
	const struct rform *rf = c->rf;
	double keep = rf->version >= 370 ? 0 : 1;
	for (int k = 0; k < 3; k++) {
		double a = k == 0 ? fin->ambient.r * rf->ambient_light.r
			 : k == 1 ? fin->ambient.g * rf->ambient_light.g : fin->ambient.b * rf->ambient_light.b;
		double e = k == 0 ? fin->emission.r : k == 1 ? fin->emission.g : fin->emission.b;
		E[k] = pc[k] * (keep * a + e) * att;
	}
	if (!S->rad)
		return;
	double g = grey(S->fil[0] * pc[0], S->fil[1] * pc[1], S->fil[2] * pc[2]) * att;
	struct rad_query q = { S->P, S->Ng, S->ofs, S->Nl, Nb, 0, S->si->cont };
	if (!S->rad_done && g * fin->diffuse > c->adc) {
		q.weight = S->si->weight * g * fin->diffuse;
		rad_ambient(c, &q, S->amb);
		S->rad_done = true;
	}
	for (int k = 0; k < 3; k++)
		E[k] += pc[k] * S->amb[k] * att * fin->diffuse;
	if (fin->diffuse_back == 0)
		return;
	if (!S->rad_back_done && g * fin->diffuse_back > c->adc) {
		q.Nraw = v3_neg(S->Nl);
		q.Nlayer = v3_neg(Nb);
		q.weight = S->si->weight * g * fin->diffuse_back;
		rad_ambient(c, &q, S->amb_back);
		S->rad_back_done = true;
	}
	for (int k = 0; k < 3; k++)
		E[k] += pc[k] * S->amb_back[k] * att * fin->diffuse_back;
}

/* subsurface light transport on layer fin (render/subsurface.h), added
 * to E (POV-Ray: not weighted by the layer's opacity) */
static TEX_COLD void shade_sss(const struct shading *S, const struct finish *fin, const double pc[3], double E[3])
{
	const struct shade_in *si = S->si;
	struct sss_hit h = { S->P, S->D, S->Nl, S->Ng, S->ofs, S->nrel, S->o, si->level, si->weight, si->cont };
	sss_shade(S->c, &h, fin, pc, E);
}

/* layer l: its pigment lit by ambient, emission and the lights; its
 * reflectivity; what it lets through to the layers below */
static void shade_layer(struct shading *S, size_t l)
{
	const struct rform *rf = S->c->rf;
	const struct rtex *tx = S->tx;
	const struct finish *fin = tx->layers[l].fin;
	struct colour pc = pig_eval_x(tx->layers[l].pig, S->Q, &S->hx);
	vec3 Nb = l == 0 ? S->Ntop
			 : S->bump && tx->layers[l].nrm ? normal_perturb(tx->layers[l].nrm, S->Nl, S->Q)
							: S->Nl;
	double cos_b = -v3_dot(S->D, Nb);
	S->Nref[l] = Nb;
	double att = rf->version >= 370 ? 1 - pc.f - pc.t : 1 - (pc.f * max3(pc.r, pc.g, pc.b) + pc.t);
	double E[3];
	E[0] = pc.r * (fin->ambient.r * rf->ambient_light.r + fin->emission.r) * att;
	E[1] = pc.g * (fin->ambient.g * rf->ambient_light.g + fin->emission.g) * att;
	E[2] = pc.b * (fin->ambient.b * rf->ambient_light.b + fin->emission.b) * att;
	double pcol[3] = { pc.r, pc.g, pc.b };
	if (S->c->rad) /* E anew: 3.7 ignores ambient under radiosity */
		shade_radiosity(S, fin, pcol, att, Nb, E);
	for (size_t i = 0; i < rf->nlights; i++)
		if (S->c->lights[i].on)
			layer_light(S, fin, &S->c->lights[i], i, Nb, att, pcol, E);
	if (S->c->ph && !(S->o->flags & OBJ_PH_NO_COLLECT))
		shade_photons(S, fin, Nb, att, pcol, E);
	if (fin->sss && S->sss && !S->c->rad_depth)
		shade_sss(S, fin, pcol, E);
	S->res.r += S->fil[0] * E[0];
	S->res.g += S->fil[1] * E[1];
	S->res.b += S->fil[2] * E[2];
	layer_reflectivity(S, l, fin, cos_b, pcol);
	S->fil[0] *= pc.r * pc.f + pc.t;
	S->fil[1] *= pc.g * pc.f + pc.t;
	S->fil[2] *= pc.b * pc.f + pc.t;
	if (fin->conserve_energy && S->has_refl[l])
		for (int k = 0; k < 3; k++)
			S->fil[k] = fmin(1.0, S->fil[k] * (1 - S->refl[l][k]));
	S->trans = fmin(1.0, fabs(grey(S->fil[0], S->fil[1], S->fil[2])));
}

/* The containers past the surface, the ratio eta of the IORs, and for
 * dispersion (render/dispersion.h) the ratio of the dispersions and the
 * spectral samples; false when the ray leaves. */
static bool shade_cross(const struct shading *S, struct containers *nc, double *eta,
			double *disp, int *nel)
{
	const struct shade_in *si = S->si;
	const struct robj *o = S->o;
	const struct interior *in = o->interior;
	*nc = *si->cont;
	*nel = in->dispersion_samples;
	int idx = cont_find(si->cont, o->ikey);
	if (idx < 0) {
		int top = si->cont->n - 1;
		double outside = top >= 0 ? si->cont->ior[top] : 1;
		*eta = outside / in->ior;
		*disp = (top >= 0 ? si->cont->disp[top] : 1) / in->dispersion;
		if (nc->n < TRACE_MAX_CONT) {
			nc->key[nc->n] = o->ikey;
			nc->ior[nc->n] = in->ior;
			nc->hollow[nc->n] = (o->flags & OBJ_HOLLOW) != 0;
			nc->in[nc->n] = o->interior;
			nc->disp[nc->n] = in->dispersion;
			nc->dsamp[nc->n] = in->dispersion_samples;
			nc->n++;
		}
		return true;
	}
	if (idx == si->cont->n - 1) {
		double inner = idx > 0 ? si->cont->ior[idx - 1] : 1;
		*eta = in->ior / inner;
		*disp = in->dispersion / (idx > 0 ? si->cont->disp[idx - 1] : 1);
		if (idx > 0 && si->cont->dsamp[idx - 1] > *nel)
			*nel = si->cont->dsamp[idx - 1];
	} else {
		*eta = 1;
		*disp = 1;
	}
	for (int i = idx; i + 1 < nc->n; i++) {
		nc->key[i] = nc->key[i + 1];
		nc->ior[i] = nc->ior[i + 1];
		nc->hollow[i] = nc->hollow[i + 1];
		nc->in[i] = nc->in[i + 1];
		nc->disp[i] = nc->disp[i + 1];
		nc->dsamp[i] = nc->dsamp[i + 1];
	}
	nc->n--;
	return false;
}

bool trace_refract_one(struct tctx *c, const struct refr_in *r, double eta,
		       const struct disp_band *band, struct col5 *out)
{
	double depth;
	vec3 D = r->D;
	/* a perturbed top normal may face away from the ray (POV-Ray) */
	double n = -v3_dot(D, r->Ntop);
	vec3 Nloc = n >= 0 ? r->Ntop : v3_neg(r->Ntop);
	n = fabs(n);
	double tau = 1 + eta * eta * (n * n - 1);
	if (tau < 0) {
		/* the mirror ray is the arriving ray's: its band, if any */
		vec3 R = reflect_dir(D, r->Ntop, r->Nl);
		vec3 org = offset_by(r->P, r->Ng, R, r->ofs);
		c->rays_reflected++;
		*out = trace_level(c, org, R, r->level + 1, r->weight, RT_REFLECT, r->cont, &depth);
		return true;
	}
	vec3 Tdir = v3_norm(v3_add(v3_scale(D, eta), v3_scale(Nloc, eta * n - sqrt(tau))));
	vec3 org = offset_by(r->P, r->Ng, Tdir, r->ofs);
	c->rays_refracted++;
	if (!band) {
		*out = trace_level(c, org, Tdir, r->level + 1, r->weight, RT_REFRACT, r->past, &depth);
		return false;
	}
	bool mono = c->mono;
	float wl = c->mono_wl, bw = c->mono_bw;
	c->mono = true;
	c->mono_wl = band->wl;
	c->mono_bw = band->bw;
	*out = trace_level(c, org, Tdir, r->level + 1, r->weight, RT_REFRACT, r->past, &depth);
	c->mono = mono;
	c->mono_wl = wl;
	c->mono_bw = bw;
	return false;
}

/* The transmitted part: straight on, refracted (split into spectral bands
 * by dispersion) or totally reflected.  True on total internal
 * reflection. */
static bool shade_transmit(struct shading *S)
{
	struct tctx *c = S->c;
	const struct shade_in *si = S->si;
	const struct robj *o = S->o;
	vec3 P = S->P, D = S->D, Ng = S->Ng;
	const struct finish *top = S->tx->layers[0].fin;
	struct containers nc;
	double eta, disp;
	int nel;
	bool entering = shade_cross(S, &nc, &eta, &disp, &nel);
	double tw = si->weight * max3(fabs(S->fil[0]), fabs(S->fil[1]), fabs(S->fil[2]));
	/* attCol: legacy refraction x the fade over the segment that
	 * arrived here from inside this object (POVRAY_FACTS 4.12, 5.3) */
	double ac[3] = { top->legacy_refraction, top->legacy_refraction, top->legacy_refraction };
	if (!entering && o->interior->fade_distance != 0) {
		double fr[3];
		trace_fade_rgb(o->interior, si->t, fr);
		for (int k = 0; k < 3; k++)
			ac[k] *= fr[k];
	}
	struct col5 T = { 0, 0, 0, 0, 0 };
	double depth = INFINITY;
	bool same_disp = fabs(disp - 1) < 1e-10;
	if (fabs(eta - 1) < 1e-10 && same_disp) {
		/* a ray that goes straight on keeps its level (POV-Ray's
		 * continued ray), but stops at max_trace_level all the same:
		 * with max_trace_level 1 nothing is seen through a surface */
		vec3 org = offset_by(P, Ng, D, S->ofs);
		if (si->level < c->max_level)
			T = trace_level(c, org, D, si->level, tw, si->type, &nc, &depth);
	} else {
		struct refr_in r = { P, D, S->Ntop, S->Nl, Ng, S->ofs, si->level, tw, si->cont, &nc };
		bool tir = false;
		if (same_disp) {
			tir = trace_refract_one(c, &r, eta, NULL, &T);
		} else if (c->mono) {
			struct disp_band b = { c->mono_wl, c->mono_bw };
			tir = trace_refract_one(c, &r, disp_band_ior(b, eta, disp), NULL, &T);
		} else {
			T = disp_refract(c, &r, eta, disp, nel);
		}
		if (tir) {
			S->res.r += ac[0] * T.r;
			S->res.g += ac[1] * T.g;
			S->res.b += ac[2] * T.b;
			return true;
		}
	}
	S->res.r += ac[0] * T.r * S->fil[0];
	S->res.g += ac[1] * T.g * S->fil[1];
	S->res.b += ac[2] * T.b * S->fil[2];
	S->res.t = grey(ac[0], ac[1], ac[2]) * T.t * S->trans;
	return false;
}

/* the reflected part: one ray per reflecting layer reached */
static void shade_reflect(struct shading *S)
{
	struct tctx *c = S->c;
	const struct shade_in *si = S->si;
	for (size_t i = 0; i < S->nused; i++) {
		if (!S->has_refl[i])
			continue;
		double w = si->weight * S->rwt[i];
		vec3 R = reflect_dir(S->D, S->Nref[i], S->Nl);
		vec3 org = offset_by(S->P, S->Ng, R, S->ofs);
		double depth;
		c->rays_reflected++;
		struct col5 Rc = trace_level(c, org, R, si->level + 1, w, RT_REFLECT, si->cont, &depth);
		double rc[3] = { Rc.r, Rc.g, Rc.b };
		if (S->rexp[i] != 1)
			for (int k = 0; k < 3; k++)
				rc[k] = rc[k] > 0 ? pow(rc[k], S->rexp[i]) : 0;
		S->res.r += S->refl[i][0] * rc[0];
		S->res.g += S->refl[i][1] * rc[1];
		S->res.b += S->refl[i][2] * rc[2];
	}
}

/* one plain texture at the hit: its layers, what passes them, what they
 * reflect */
static TEX_PLAIN_INLINE struct col5 shade_plain(struct tctx *c, const struct shade_in *si, const struct rtex *tx,
						vec3 Q, vec3 ns, vec3 ng, bool back)
{
	const struct rform *rf = c->rf;
	const struct hit *h = si->h;
	struct pat_isect hx = { si->P, back ? v3_neg(ns) : ns, si->rd, h, rf->origin };
	if (c->quality < 2)
		return shade_flat(rf, tx, Q, &hx);
	struct shading S;
	S.hx = hx;
	S.c = c;
	S.si = si;
	S.o = h->obj;
	S.tx = tx;
	S.P = si->P;
	S.Q = Q;
	S.D = si->rd;
	S.Nl = hx.N;
	S.Ng = v3_dot(ng, si->rd) > 0 ? v3_neg(ng) : ng;
	S.ofs = offset_size(S.P, S.o->mag, si->ro, si->t, si->rd);
	S.dbl = (S.o->flags & OBJ_DOUBLE_ILLUMINATE) != 0;
	S.bump = tx->has_normal && c->quality >= 8;
	S.res = (struct col5){ 0, 0, 0, 0, 0 };
	S.ph_done = false;
	S.sss = rf->sss.on && c->quality >= 9;
	shade_lights(&S);
	S.fil[0] = S.fil[1] = S.fil[2] = 1;
	S.trans = 1;
	S.nrel = shade_nrel(si, S.o);
	S.Ntop = S.bump && tx->layers[0].nrm ? normal_perturb(tx->layers[0].nrm, S.Nl, S.Q) : S.Nl;
	size_t nlay = tx->n < MAX_LAYERS ? tx->n : MAX_LAYERS;
	double adc = c->adc;
	S.rad = false;
	if (c->rad) {
		S.rad = c->rad->depth < c->rad->sh->set.recursion_limit;
		S.rad_done = S.rad_back_done = false;
		memset(S.amb, 0, sizeof S.amb);
		memset(S.amb_back, 0, sizeof S.amb_back);
	}
	size_t l;
	for (l = 0; l < nlay && S.trans > adc; l++)
		shade_layer(&S, l);
	S.nused = l;
	bool tir = false;
	if (S.trans > adc && c->quality >= 6)
		tir = shade_transmit(&S);
	if (c->quality >= 8 && !tir)
		shade_reflect(&S);
	return S.res;
}

/* a patterned texture: its plain textures, each shaded on its own, weighted
 * (render/texture.h) */
static TEX_COLD struct col5 shade_patterned(struct tctx *c, const struct shade_in *si, const struct rtex *tx, vec3 ns,
				   vec3 ng, bool back)
{
	struct tex_leaf lv[TEX_MAX_LEAVES];
	struct pat_isect hx = { si->P, back ? v3_neg(ns) : ns, si->rd, si->h, c->rf->origin };
	size_t n = tex_leaves(tx, si->P, &hx, lv);
	struct col5 res = { 0, 0, 0, 0, 0 };
	for (size_t i = 0; i < n; i++) {
		struct col5 r = shade_plain(c, si, lv[i].tx, lv[i].Q, ns, ng, back);
		res.r += lv[i].w * r.r;
		res.g += lv[i].w * r.g;
		res.b += lv[i].w * r.b;
		res.f += lv[i].w * r.f;
		res.t += lv[i].w * r.t;
	}
	return res;
}

struct col5 trace_shade(struct tctx *c, const struct shade_in *si)
{
	vec3 ns, ng;
	shape_normals(si->h, si->P, &ns, &ng);
	bool back = v3_dot(ns, si->rd) > 0;
	const struct rtex *tx = hit_texture(si->h, back);
	if (tx->pat)
		return shade_patterned(c, si, tx, ns, ng, back);
	return shade_plain(c, si, tx, si->P, ns, ng, back);
}
