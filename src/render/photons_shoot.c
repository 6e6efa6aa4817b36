/* photons_shoot.c - shooting the photon map (photons.h): POV-Ray 3.7's
 * grid of directions from each light at the sphere around each target's
 * box (spacing, or spacing estimated from count), its jitter and autostop,
 * and its photon tracing: the first surface must be the target (or
 * pass_through), every later surface that collects stores the photon, the
 * targets' reflection and refraction carry it on. */
#include "render/photons.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/media.h"
#include "render/normal.h"
#include "render/pigment.h"
#include "render/texture.h"
#include "render/trace.h"
#include "util/arena.h"
#include "util/team.h"

#define PH_EPS 1e-10
#define PH_MAX_LAYERS 16

/* one (light, target) pair: POV-Ray's LightTargetCombo and ShootingDirection */
struct combo {
	const struct rlight *l;
	const struct rph_target *t;
	unsigned merged;      /* light | target flags */
	bool parallel;
	vec3 ctr, toctr, left, up;
	double rad, dist;
	double spread, dtheta, maxtheta;
	int nrows;
	double nshots;        /* the directions its rows shoot (times the area grid) */
	uint64_t seed;
	double unit;          /* photon_map.unit */
};

/* a row's photons, and those it left in media */
struct row_buf {
	struct photon *p;
	size_t n, cap;
	struct photon *mp;
	size_t mn, mcap;
	size_t *mtotal;       /* the media photons of the map and the rows so far */
	bool hit;             /* some photon reached the target first */
	uint64_t shot;
};

/* one photon's path state (POV-Ray's passThruPrev / passThruThis, depth) */
struct ph_path {
	struct tctx *c;
	const struct combo *cb;
	const struct photon_settings *set;
	struct row_buf *out;
	bool prev, this_;
	double depth;
	int level;
};

static bool on_off(unsigned f, unsigned on, unsigned off) { return (f & on) && !(f & off); }

static bool parallel_light(const struct rlight *l)
{
	return l->parallel || l->kind == LIGHT_PARALLEL_POINT || l->kind == LIGHT_CYLINDER;
}

/* ---- random numbers: one generator per row ------------------------------------ */

static double rnd(uint64_t *s)
{
	uint64_t x = (*s += 0x9E3779B97F4A7C15ull);
	x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
	x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
	x ^= x >> 31;
	return (double)(x >> 11) * (1.0 / 9007199254740992.0);
}

/* ---- directions ------------------------------------------------------------------ */

static vec3 rotate_axis(vec3 v, vec3 k, double a)
{
	double c = cos(a), s = sin(a);
	return v3_add(v3_add(v3_scale(v, c), v3_scale(v3_cross(k, v), s)), v3_scale(k, v3_dot(k, v) * (1 - c)));
}

/* toctr, up, left from origin o (POV-Ray's ShootingDirection) */
static void aim(struct combo *cb, vec3 o)
{
	vec3 d = v3_sub(cb->ctr, o);
	cb->dist = v3_len(d);
	cb->toctr = cb->dist > 0 ? v3_scale(d, 1 / cb->dist) : v3(0, 0, 1);
	cb->up = fabs(fabs(cb->toctr.z) - 1) < 0.1 ? v3(0, 1, 0) : v3(0, 0, 1);
	cb->left = v3_norm(v3_cross(cb->parallel ? cb->l->dir : cb->toctr, cb->up));
	if (!(cb->dist > 0)) { /* exactly at the centre: no length is small */
		cb->up = v3(1, 0, 0);
		cb->left = v3(0, 1, 0);
		cb->toctr = v3(0, 0, 1);
	}
}

static void combo_geometry(struct combo *cb)
{
	vec3 lo = cb->t->lo, hi = cb->t->hi;
	cb->ctr = v3_scale(v3_add(lo, hi), 0.5);
	cb->rad = v3_len(v3_sub(cb->ctr, lo));
	aim(cb, cb->l->pos);
}

/* POV-Ray's count estimate for one pair at the given spacing */
static double combo_estimate(const struct combo *cb, double spacing)
{
	unsigned f = cb->merged;
	double x = cb->rad / (cb->t->density * spacing);
	x = x * x * M_PI;
	bool rfr = on_off(f, OBJ_PH_RFR_ON, OBJ_PH_RFR_OFF), rfl = on_off(f, OBJ_PH_RFL_ON, OBJ_PH_RFL_OFF);
	if (rfr && rfl)
		x *= 1.5;
	if (!(cb->t->flags & OBJ_PH_NO_COLLECT) && rfr)
		x *= rfl ? 3 : 2;
	return x * 0.5;
}

static void combo_angles(struct combo *cb, double spacing)
{
	const struct rlight *l = cb->l;
	cb->spread = cb->t->density * spacing;
	if (!cb->parallel)
		cb->spread /= cb->dist;
	if (l->area && l->ph_area && (l->size1 > 1 || l->size2 > 1))
		cb->spread *= sqrt((double)l->size1 * l->size2);
	cb->dtheta = cb->parallel ? cb->spread : atan(cb->spread);
	cb->nrows = 0;
	if (!(cb->spread > 0))
		return;
	if (cb->parallel) {
		cb->maxtheta = cb->rad;
	} else if (cb->dist >= cb->rad) {
		cb->maxtheta = asin(cb->rad / cb->dist);
	} else {
		cb->maxtheta = M_PI;
		cb->dist = cb->rad;
	}
	double n = ceil(cb->maxtheta / cb->dtheta);
	cb->nrows = n > 1e6 ? 1000000 : (int)n;
	/* theta = r dtheta < maxtheta, as POV-Ray's loop counts */
	while (cb->nrows > 0 && (cb->nrows - 1) * cb->dtheta >= cb->maxtheta)
		cb->nrows--;
	const struct rlight *al = cb->l;
	double grid = al->area && al->ph_area && !cb->parallel ? (double)(al->size1 > 1 ? al->size1 : 1) *
								(al->size2 > 1 ? al->size2 : 1) : 1;
	cb->nshots = 0;
	for (int r = 0; r < cb->nrows; r++) {
		double th = r * cb->dtheta;
		double dphi = th < PH_EPS ? 2 * M_PI : cb->parallel ? cb->dtheta / th : cb->dtheta / sin(th);
		cb->nshots += ceil(2 * M_PI / dphi) * grid;
	}
}

/* POV-Ray's computeAttenuation: spot and cylinder light falloff */
static double attenuation(const struct rlight *l, vec3 dir, double from_centre)
{
	double k = v3_dot(dir, l->dir);
	if (l->kind == LIGHT_SPOT) {
		if (!(k > 0))
			return 0;
		double a = l->tightness != 0 ? pow(k, l->tightness) : 1;
		if (l->cos_radius > 0) {
			if (k < l->cos_falloff)
				a = 0;
			else if (k < l->cos_radius) {
				double s = (k - l->cos_falloff) / (l->cos_radius - l->cos_falloff);
				a *= s * s * (3 - 2 * s);
			}
		}
		return a;
	}
	if (l->kind == LIGHT_CYLINDER) {
		double rad = l->cos_radius, fall = l->cos_falloff;
		if (!(k > 0) || !(from_centre < fall))
			return 0;
		double d = 1 - from_centre / fall;
		double a = l->tightness != 0 ? pow(d, l->tightness) : 1;
		if (rad > 0 && from_centre > rad) {
			double hi = 1 - rad / fall;
			if (d < hi) {
				double s = d / hi;
				a *= s * s * (3 - 2 * s);
			}
		}
		return a;
	}
	return 1;
}

/* ---- storing ----------------------------------------------------------------------- */

/* a photon at P, from direction dir, of the light col that has come
 * depth along its path, into p[*n] (POV-Ray's addSurfacePhoton and
 * addMediaPhoton) */
static void store_in(const struct ph_path *s, struct photon **p, size_t *n, size_t *cap, vec3 P, vec3 dir,
		     double depth, const double col[3])
{
	const struct rlight *l = s->cb->l;
	double a = 1;
	if (l->fade_power > 0 && l->fade_distance != 0)
		a = 2.0 / (1.0 + pow(depth / l->fade_distance, l->fade_power));
	/* the footprint, a length squared, in units of unit^2 (exact: a power
	 * of two), so that it neither underflows nor overflows at any scale */
	if (s->cb->parallel) {
		double sp = s->cb->spread / s->cb->unit;
		a *= sp * sp;
	} else {
		double d = depth / s->cb->unit;
		a *= s->cb->spread * s->cb->spread;
		a *= d * d;
	}
	if (*n == *cap) {
		*cap = *cap ? 2 * *cap : 256;
		*p = xrealloc(*p, *cap * sizeof **p);
	}
	struct photon *ph = &(*p)[(*n)++];
	memset(ph, 0, sizeof *ph); /* the padding too: maps compare bytewise */
	ph->pos = P;
	for (int k = 0; k < 3; k++)
		ph->col[k] = (float)(col[k] * a);
	photon_rgbe(ph->col);
	photon_set_dir(ph, dir);
}

static void store(struct ph_path *s, vec3 P, vec3 from, const double col[3])
{
	struct row_buf *b = s->out;
	store_in(s, &b->p, &b->n, &b->cap, P, v3_norm(v3_sub(from, P)), s->depth, col);
}

/* a hit as the photon sees it */
struct ph_hit {
	const struct robj *o;
	vec3 P, D, Nl, Ng, Ntop;
	double ofs, t;
	const struct containers *cont;
};

/* a photon left in media, dist along the ray rd that has come s->depth */
struct media_store {
	struct ph_path *s;
	vec3 rd;
};

/* false once the render has more than PHOTONS_MAX_MEDIA (it then fails) */
static bool store_media(void *ctx, vec3 P, double dist, const double col[3])
{
	struct media_store *m = ctx;
	struct row_buf *b = m->s->out;
	size_t total;
#pragma omp atomic capture
	total = ++*b->mtotal;
	if (total > PHOTONS_MAX_MEDIA)
		return false;
	store_in(m->s, &b->mp, &b->mn, &b->mcap, P, v3_neg(m->rd), m->s->depth + dist, col);
	return true;
}

/* the media inside the interiors the photon is in on its way to the hit
 * (POV-Ray's photon tracing, before the hit's fade): photons left in them
 * past the first surface (not after a pass_through one), col dimmed */
static void ph_media(struct ph_path *s, const struct ph_hit *H, vec3 ro, double col[3])
{
	const struct photon_settings *set = s->set;
	if (H->cont->n == 0)
		return;
	struct media_store ms = { s, H->D };
	struct media_deposit dep = { set->media_steps, set->media_factor, s->cb->spread, s->depth,
				     set->jitter, s->cb->parallel, store_media, &ms };
	bool leave = s->level > 1 && !s->prev && set->media_steps > 0;
	media_photon_ray(s->c, ro, H->D, H->t, H->cont, leave ? &dep : NULL, col);
}

/* ---- tracing ------------------------------------------------------------------------- */

static void ph_trace(struct ph_path *s, vec3 ro, vec3 rd, const double col[3], double w,
		     const struct containers *cont);

/* the interiors past the surface of o and the IOR ratio (shade_cross's) */
static void ph_cross(const struct containers *cont, const struct robj *o, struct containers *nc, double *eta)
{
	*nc = *cont;
	int idx = cont_find(cont, o->ikey);
	if (idx < 0) {
		*eta = (cont->n > 0 ? cont->ior[cont->n - 1] : 1) / o->interior->ior;
		if (nc->n < TRACE_MAX_CONT) {
			nc->key[nc->n] = o->ikey;
			nc->ior[nc->n] = o->interior->ior;
			nc->hollow[nc->n] = (o->flags & OBJ_HOLLOW) != 0;
			nc->in[nc->n] = o->interior; /* its media */
			nc->n++;
		}
		return;
	}
	*eta = idx == cont->n - 1 ? o->interior->ior / (idx > 0 ? cont->ior[idx - 1] : 1) : 1;
	for (int i = idx; i + 1 < nc->n; i++) {
		nc->key[i] = nc->key[i + 1];
		nc->ior[i] = nc->ior[i + 1];
		nc->hollow[i] = nc->hollow[i + 1];
		nc->in[i] = nc->in[i + 1];
	}
	nc->n--;
}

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

static double metal_f(double cosang)
{
	double x = acos(dclamp(cosang, -1, 1)) / (M_PI / 2);
	double F = 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903;
	return dclamp(F, 0, 1);
}

/* a layer's reflectivity (the shading's rule); the factor POV-Ray's
 * ComputeReflectivity puts on the layer's weight */
static double reflectivity(const struct finish *fin, double nrel, double cos_b, const double pc[3], double rv[3])
{
	const struct colour *mn = &fin->reflect_min, *mx = &fin->reflect_max;
	double fr;
	if (fin->reflect_fresnel)
		fr = fresnel(nrel, cos_b);
	else
		fr = fin->reflect_falloff == 1 ? 1 - cos_b : pow(1 - cos_b, fin->reflect_falloff);
	if (!fin->reflect_fresnel && fabs(fr) < 1e-10)
		fr = 0;
	else if (!fin->reflect_fresnel && fabs(fr - 1) < 1e-10)
		fr = 1;
	rv[0] = fr * mx->r + (1 - fr) * mn->r;
	rv[1] = fr * mx->g + (1 - fr) * mn->g;
	rv[2] = fr * mx->b + (1 - fr) * mn->b;
	double wt = fin->reflect_fresnel ? max3(rv[0], rv[1], rv[2])
				       : fmax(max3(mx->r, mx->g, mx->b), max3(mn->r, mn->g, mn->b));
	if (fin->reflect_metallic != 0) {
		double F = metal_f(cos_b);
		for (int k = 0; k < 3; k++)
			rv[k] *= 1 + fin->reflect_metallic * (1 - F) * (pc[k] - 1);
	}
	return wt;
}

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

static void ph_reflect(struct ph_path *s, const struct ph_hit *H, vec3 N, const double col[3], double w)
{
	vec3 R = reflect_dir(H->D, N, H->Nl);
	ph_trace(s, offset_by(H->P, H->Ng, R, H->ofs), R, col, w, H->cont);
}

/* the refracted photon (POV-Ray's ComputeRefractionForPhotons); true on
 * total internal reflection.  Dispersion (interior dispersion) would split
 * the photon into its bands here, each with its own eta. */
static bool ph_refract(struct ph_path *s, const struct ph_hit *H, const double col[3], const double fil[3],
		       double w)
{
	struct containers nc;
	double eta;
	ph_cross(H->cont, H->o, &nc, &eta);
	double lc[3] = { col[0] * fil[0], col[1] * fil[1], col[2] * fil[2] };
	if (fabs(eta - 1) < PH_EPS) {
		ph_trace(s, offset_by(H->P, H->Ng, H->D, H->ofs), H->D, lc, w, &nc);
		return false;
	}
	double n = -v3_dot(H->D, H->Ntop);
	vec3 Nloc = n >= 0 ? H->Ntop : v3_neg(H->Ntop);
	n = fabs(n);
	double tau = 1 + eta * eta * (n * n - 1);
	if (tau < 0) {
		ph_reflect(s, H, H->Ntop, col, w);
		return true;
	}
	vec3 T = v3_norm(v3_add(v3_scale(H->D, eta), v3_scale(Nloc, eta * n - sqrt(tau))));
	ph_trace(s, offset_by(H->P, H->Ng, T, H->ofs), T, lc, w, &nc);
	return false;
}

/* the photon at a surface (POV-Ray's PhotonTrace::ComputeLightedTexture) */
static void ph_surface(struct ph_path *s, const struct ph_hit *H, const struct rtex *tx, vec3 Q, vec3 ro,
		       const double col_in[3], double w)
{
	struct tctx *c = s->c;
	const struct robj *o = H->o;
	const struct finish *top = tx->layers[0].fin;
	double col[3] = { col_in[0], col_in[1], col_in[2] };
	double ac[3] = { top->legacy_refraction, top->legacy_refraction, top->legacy_refraction };
	ph_media(s, H, ro, col);
	if (cont_find(H->cont, o->ikey) >= 0 && o->interior->fade_distance != 0 && o->interior->fade_power > 0) {
		double fr[3];
		trace_fade_rgb(o->interior, H->t, fr);
		for (int k = 0; k < 3; k++)
			ac[k] *= fr[k];
	}
	for (int k = 0; k < 3; k++)
		col[k] *= ac[k];
	s->depth += H->t;
	if (s->level > 1 && !s->prev && !(o->flags & OBJ_PH_NO_COLLECT))
		store(s, H->P, ro, col);
	if (s->this_) {
		struct containers nc;
		double eta;
		ph_cross(H->cont, o, &nc, &eta);
		ph_trace(s, offset_by(H->P, H->Ng, H->D, H->ofs), H->D, col, w, &nc);
		s->depth -= H->t;
		return;
	}
	size_t nlay = tx->n < PH_MAX_LAYERS ? tx->n : PH_MAX_LAYERS, used;
	double fil[3] = { 1, 1, 1 }, trans = 1;
	double refl[PH_MAX_LAYERS][3], lw[PH_MAX_LAYERS];
	vec3 Nlay[PH_MAX_LAYERS];
	bool bump = tx->has_normal && c->quality >= 8;
	double nrel;
	{
		int idx = cont_find(H->cont, o->ikey);
		nrel = idx < 0 ? o->interior->ior / (H->cont->n > 0 ? H->cont->ior[H->cont->n - 1] : 1)
			       : (idx > 0 ? H->cont->ior[idx - 1] : 1) / o->interior->ior;
	}
	double adc = s->set->adc_bailout;
	for (used = 0; used < nlay && trans > adc; used++) {
		const struct rlayer *ly = &tx->layers[used];
		vec3 Nb = used == 0 ? H->Ntop : bump && ly->nrm ? normal_perturb(ly->nrm, H->Nl, Q) : H->Nl;
		Nlay[used] = Nb;
		struct colour pc = pig_eval(ly->pig, Q);
		double pcol[3] = { pc.r, pc.g, pc.b };
		lw[used] = w * trans * reflectivity(ly->fin, nrel, -v3_dot(H->D, Nb), pcol, refl[used]);
		fil[0] *= pc.r * pc.f + pc.t;
		fil[1] *= pc.g * pc.f + pc.t;
		fil[2] *= pc.b * pc.f + pc.t;
		if (ly->fin->conserve_energy)
			for (int k = 0; k < 3; k++)
				fil[k] *= fmin(1.0, 1 - refl[used][k]);
		trans = fmin(1.0, fabs(grey(fil[0], fil[1], fil[2])));
	}
	unsigned of = o->flags, lf = s->cb->l->ph_flags;
	bool tir = false;
	bool rfr = (on_off(of, OBJ_PH_RFR_ON, 0) && !(lf & OBJ_PH_RFR_OFF)) ||
		   (!(of & OBJ_PH_RFR_OFF) && (lf & OBJ_PH_RFR_ON)) || s->this_;
	if (rfr && trans > adc) {
		double nw = w * fmax(max3(fil[0], fil[1], fil[2]), 0);
		tir = ph_refract(s, H, col, fil, nw);
	}
	bool rfl = ((of & OBJ_PH_RFL_ON) && !(lf & OBJ_PH_RFL_OFF)) || (!(of & OBJ_PH_RFL_OFF) && (lf & OBJ_PH_RFL_ON));
	for (size_t i = 0; rfl && i < used; i++) {
		if (tir && v3_maxabs(v3_sub(H->Ntop, Nlay[i])) <= PH_EPS)
			continue;
		if (refl[i][0] == 0 && refl[i][1] == 0 && refl[i][2] == 0)
			continue;
		double ex = tx->layers[i].fin->reflect_exponent_inv, rc[3];
		for (int k = 0; k < 3; k++)
			rc[k] = refl[i][k] * (ex != 1 ? (col[k] > 0 ? pow(col[k], ex) : 0) : col[k]);
		/* POV-Ray reflects every layer about the last layer's normal */
		ph_reflect(s, H, Nlay[used - 1], rc, lw[i] * max3(refl[i][0], refl[i][1], refl[i][2]));
	}
	s->depth -= H->t;
}

static void ph_trace_hit(struct ph_path *s, vec3 ro, vec3 rd, const double col[3], double w,
			 const struct containers *cont);

/* POV-Ray's PhotonTrace::TraceRay (a compact sphere's object kept while
 * the path goes on from it) */
static void ph_trace(struct ph_path *s, vec3 ro, vec3 rd, const double col[3], double w,
		     const struct containers *cont)
{
	size_t mark = s->c->cs_sp;
	ph_trace_hit(s, ro, rd, col, w, cont);
	s->c->cs_sp = mark;
}

static void ph_trace_hit(struct ph_path *s, vec3 ro, vec3 rd, const double col[3], double w,
			 const struct containers *cont)
{
	if (s->level >= s->set->max_trace_level || w < s->set->adc_bailout)
		return;
	struct hit h;
	if (!trace_intersect_kept(s->c, ro, rd, 0, INFINITY, RT_SHADOW, &h))
		return;
	s->level++;
	bool old = s->prev;
	s->prev = s->this_;
	s->this_ = false;
	unsigned f = h.obj->flags;
	if (s->level == 1 || s->prev) {
		bool in_target = (f & OBJ_PH_TARGET) && ((f >> OBJ_PH_ID_SHIFT) & OBJ_PH_ID_MAX) == s->cb->t->id;
		if (in_target) {
			s->out->hit = true;
		} else if (f & OBJ_PH_PASS) {
			s->this_ = true;
		} else {
			s->this_ = s->prev;
			s->prev = old;
			s->level--;
			return;
		}
	}
	struct ph_hit H;
	H.o = h.obj;
	H.t = h.t;
	H.P = v3_madd(ro, rd, h.t);
	H.D = rd;
	H.cont = cont;
	vec3 ns, ng;
	shape_normals(&h, H.P, &ns, &ng);
	bool back = v3_dot(ns, rd) > 0;
	H.Nl = back ? v3_neg(ns) : ns;
	H.Ng = v3_dot(ng, rd) > 0 ? v3_neg(ng) : ng;
	H.ofs = offset_size(H.P, h.obj->mag, ro, h.t, rd);
	const struct rtex *tx = hit_texture(&h, back);
	vec3 Q = H.P;
	if (tx->pat) {
		/* the photon pass takes one texture of a pattern: the heaviest */
		struct tex_leaf lv[TEX_MAX_LEAVES];
		struct pat_isect hx = { H.P, H.Nl, rd, &h, s->c->rf->origin };
		size_t n = tex_leaves(tx, H.P, &hx, lv), best = 0;
		for (size_t i = 1; i < n; i++)
			if (lv[i].w > lv[best].w)
				best = i;
		tx = n ? lv[best].tx : NULL;
		Q = n ? lv[best].Q : H.P;
	}
	if (tx && tx->n > 0) {
		bool bump = tx->has_normal && s->c->quality >= 8;
		H.Ntop = bump && tx->layers[0].nrm ? normal_perturb(tx->layers[0].nrm, H.Nl, Q) : H.Nl;
		ph_surface(s, &H, tx, Q, ro, col, w);
	}
	s->this_ = s->prev;
	s->prev = old;
	s->level--;
}

/* ---- shooting -------------------------------------------------------------------------- */

/* the photons of row r of pair cb into b (POV-Ray's theta loop body) */
static void shoot_row(struct tctx *c, const struct combo *cb0, const struct photon_settings *set, int r,
		      struct row_buf *b)
{
	const struct rlight *l = cb0->l;
	uint64_t seed = cb0->seed * 0x2545F4914F6CDD1Dull + (uint64_t)r * 0x9E3779B97F4A7C15ull;
	double theta = r * cb0->dtheta;
	double dphi = theta < PH_EPS ? 2 * M_PI : cb0->parallel ? cb0->dtheta / theta : cb0->dtheta / sin(theta);
	double minphi = -M_PI + dphi * rnd(&seed) * 0.5;
	double maxphi = M_PI - dphi / 2 + (minphi + M_PI);
	bool area = l->area && l->ph_area && !cb0->parallel;
	int nx = area ? (l->size1 > 1 ? l->size1 : 1) : 1, ny = area ? (l->size2 > 1 ? l->size2 : 1) : 1;
	double col0[3] = { l->colour.r, l->colour.g, l->colour.b };
	for (double phi = minphi; phi < maxphi; phi += dphi) {
		double jphi = phi + dphi * (rnd(&seed) - 0.5) * set->jitter;
		double jth = theta + cb0->dtheta * (rnd(&seed) - 0.5) * set->jitter;
		for (int ax = 0; ax < nx; ax++)
			for (int ay = 0; ay < ny; ay++) {
				struct combo cb = *cb0;
				vec3 o = l->pos, d;
				double from_centre = 0;
				if (area) {
					if (nx > 1)
						o = v3_madd(o, l->axis1, (double)ax / (nx - 1) - 0.5);
					if (ny > 1)
						o = v3_madd(o, l->axis2, (double)ay / (ny - 1) - 0.5);
					aim(&cb, o);
				}
				if (cb.parallel) {
					d = l->dir;
					double a = v3_dot(d, cb.toctr);
					o = v3_madd(cb.ctr, d, -a * cb.dist);
					o = v3_add(o, rotate_axis(v3_scale(cb.left, jth), d, jphi));
					from_centre = v3_len(v3_sub(o, l->pos));
				} else {
					vec3 v = v3_add(v3_scale(cb.left, -sin(jth)), v3_scale(cb.toctr, cos(jth)));
					d = v3_norm(rotate_axis(v, cb.toctr, jphi));
				}
				double a = attenuation(l, d, from_centre) / (nx * ny);
				b->shot++;
				if (a < 0.00001)
					continue;
				double col[3] = { col0[0] * a, col0[1] * a, col0[2] * a };
				struct containers cont;
				trace_containers_at(c->rf, o, &cont);
				struct ph_path s = { c, &cb, set, b, true, false, 0, 0 };
				ph_trace(&s, o, d, col, 1.0, &cont);
			}
	}
}

/* the rows [r0, r1) of one pair, shared by a team */
struct shoot_team {
	const struct rform *rf;
	const struct combo *cb;
	const struct photon_settings *set;
	int quality;
	volatile sig_atomic_t *cancel;
	int r0, r1;
	int next;            /* atomic */
	struct row_buf *rows; /* indexed r - r0 */
};

static void shoot_worker(void *arg, int thread)
{
	struct shoot_team *T = arg;
	(void)thread;
	struct tctx tc;
	trace_ctx_init(&tc, T->rf, T->quality, false);
	for (;;) {
		int r;
#pragma omp atomic capture
		r = T->next++;
		if (r >= T->r1 - T->r0)
			break;
		if (T->cancel && *T->cancel)
			continue;
		shoot_row(&tc, T->cb, T->set, T->r0 + r, &T->rows[r]);
	}
	trace_ctx_release(&tc);
}

static void map_put(struct photon_map *m, size_t *cap, const struct photon *p, size_t n)
{
	if (m->n + n > *cap) {
		*cap = (m->n + n) * 2;
		m->p = xrealloc(m->p, *cap * sizeof *m->p);
	}
	if (n)
		memcpy(m->p + m->n, p, n * sizeof *p);
	m->n += n;
}

/* the maps being filled and their room */
struct maps {
	struct photon_map *m;
	size_t cap, mcap;
};

static void map_add(struct maps *M, const struct row_buf *b)
{
	map_put(M->m, &M->cap, b->p, b->n);
	if (M->m->media)
		map_put(M->m->media, &M->mcap, b->mp, b->mn);
}

/* every row of pair cb, in chunks: autostop looks at the rows in order */
static void shoot_combo(struct maps *M, const struct rform *rf, const struct combo *cb,
			const struct photon_settings *set, int threads, size_t stack, int quality,
			volatile sig_atomic_t *cancel)
{
	struct photon_map *m = M->m;
	bool hit_once = false;
	int chunk = 8 * (threads > 0 ? threads : 1);
	for (int r0 = 0; r0 < cb->nrows; r0 += chunk) {
		int r1 = r0 + chunk < cb->nrows ? r0 + chunk : cb->nrows;
		if (cancel && *cancel)
			return;
		struct shoot_team T = { rf, cb, set, quality, cancel, r0, r1, 0, NULL };
		T.rows = xcalloc((size_t)(r1 - r0), sizeof *T.rows);
		size_t mtotal = m->media ? m->media->n : 0;
		for (int r = r0; r < r1; r++)
			T.rows[r - r0].mtotal = &mtotal;
		int n = threads < r1 - r0 ? threads : r1 - r0;
		team_run(n < 1 ? 1 : n, stack, shoot_worker, &T);
		bool stop = false;
		for (int r = r0; r < r1; r++) {
			struct row_buf *b = &T.rows[r - r0];
			if (!stop) {
				map_add(M, b);
				m->shot += b->shot;
				hit_once = hit_once || b->hit;
				if (hit_once && !b->hit && r * cb->dtheta > set->autostop * cb->maxtheta)
					stop = true;
			}
			free(b->p);
			free(b->mp);
		}
		free(T.rows);
		if (m->media && mtotal > PHOTONS_MAX_MEDIA) {
			m->media->n = mtotal; /* photons_build reports it */
			return;
		}
		if (stop)
			return;
	}
}

struct photon_map *photons_build(const struct rform *rf, int threads, size_t stack, int quality,
				 volatile sig_atomic_t *cancel, char *err, size_t errlen)
{
	const struct rphotons *P = rf->photons;
	struct photon_map *m = xcalloc(1, sizeof *m);
	m->set = P;
	size_t nc = rf->nlights * P->ntargets, k = 0;
	struct combo *cb = xcalloc(nc ? nc : 1, sizeof *cb);
	for (size_t i = 0; i < rf->nlights; i++)
		for (size_t j = 0; j < P->ntargets; j++) {
			struct combo *x = &cb[k];
			x->l = &rf->lights[i];
			x->t = &P->targets[j];
			x->merged = x->l->ph_flags | x->t->flags;
			if (!on_off(x->merged, OBJ_PH_RFR_ON, OBJ_PH_RFR_OFF) &&
			    !on_off(x->merged, OBJ_PH_RFL_ON, OBJ_PH_RFL_OFF))
				continue;
			x->parallel = parallel_light(x->l);
			x->seed = (uint64_t)(i + 1) * 0x100000001B3ull + (uint64_t)(j + 1) * 0xC2B2AE3D27D4EB4Full;
			combo_geometry(x);
			k++;
		}
	struct photon_settings set = P->set;
	if (set.count > 0) {
		double est = 0;
		for (size_t i = 0; i < k; i++)
			est += combo_estimate(&cb[i], set.spacing);
		if (est > 0)
			set.spacing *= sqrt(est / set.count);
	}
	double total = 0;
	m->unit = set.spacing > 0 && isfinite(set.spacing) ? ldexp(1.0, ilogb(set.spacing)) : 1;
	for (size_t i = 0; i < k; i++) {
		cb[i].unit = m->unit;
		combo_angles(&cb[i], set.spacing);
		total += cb[i].nshots;
	}
	if (total > PHOTONS_MAX_SHOT) {
		if (err && errlen)
			snprintf(err, errlen, "photons: spacing %g asks for %.3g photons, at most %.0f are shot "
				 "(a larger spacing, or a smaller count)", set.spacing, total, (double)PHOTONS_MAX_SHOT);
		free(cb);
		free(m);
		return NULL;
	}
	struct maps M = { m, 0, 0 };
	if (set.media_steps > 0) {
		m->media = xcalloc(1, sizeof *m->media);
		m->media->set = P;
		m->media->volume = true;
		m->media->unit = m->unit; /* its photons' colours are in the same unit */
	}
	for (size_t i = 0; i < k && !(m->media && m->media->n > PHOTONS_MAX_MEDIA); i++)
		shoot_combo(&M, rf, &cb[i], &set, threads, stack, quality, cancel);
	free(cb);
	if (m->media && m->media->n > PHOTONS_MAX_MEDIA) {
		if (err && errlen)
			snprintf(err, errlen, "photons: media %d, %g leaves more than %.0f photons in media "
				 "(fewer steps, or a larger spacing factor or spacing)", set.media_steps,
				 set.media_factor, (double)PHOTONS_MAX_MEDIA);
		photons_free(m);
		return NULL;
	}
	photons_tree(m->p, m->n);
	photons_extent(m);
	photons_gather_options(m);
	if (m->media) {
		photons_tree(m->media->p, m->media->n);
		photons_extent(m->media);
		photons_gather_options(m->media);
	}
	return m;
}

void photons_free(struct photon_map *m)
{
	if (!m)
		return;
	photons_free(m->media);
	free(m->p);
	free(m);
}

static struct ph_gather *gather_new(const struct photon_map *m)
{
	struct ph_gather *g = xmalloc(sizeof *g);
	ph_gather_init(g, m->set->set.gather_max);
	return g;
}

static void gather_free(struct ph_gather *g)
{
	if (g) {
		ph_gather_release(g);
		free(g);
	}
}

void photons_thread_init(struct tctx *c, const struct photon_map *m)
{
	c->ph = m && m->n > 0 ? m : NULL;
	c->phg = c->ph ? gather_new(c->ph) : NULL;
	c->phm = m && m->media && m->media->n > 0 ? m->media : NULL;
	c->phmg = c->phm ? gather_new(c->phm) : NULL;
}

void photons_thread_release(struct tctx *c)
{
	gather_free(c->phg);
	gather_free(c->phmg);
	c->phg = c->phmg = NULL;
	c->ph = c->phm = NULL;
}
