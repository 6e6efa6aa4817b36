/* trace.c - ray tracing and shading (POVRAY_FACTS 4.1-4.13, 5.x, 7.x). */
#include "render/trace.h"

#include <stdlib.h>
#include <string.h>

#include "render/pigment.h"
#include "strahl/render.h"
#include "util/arena.h"

#define MAX_SHADOW_CROSSINGS 64

static double grey(double r, double g, double b) { return 0.297 * r + 0.589 * g + 0.114 * b; }
static double max3(double a, double b, double c) { return v3_fmax(a, v3_fmax(b, c)); }

void trace_ctx_init(struct tctx *c, const struct rform *rf, int quality, bool alpha)
{
	memset(c, 0, sizeof *c);
	c->rf = rf;
	c->sc = rf->sc;
	c->quality = quality;
	c->alpha = alpha;
	size_t cap = 1;
	for (size_t i = 0; i < rf->nlights; i++) {
		const struct light *l = rf->lights[i].src;
		if (rf->lights[i].area) {
			size_t n = (size_t)(l->size1 > 1 ? l->size1 : 1) * (size_t)(l->size2 > 1 ? l->size2 : 1);
			if (n > cap)
				cap = n;
		}
	}
	c->area_cap = cap;
	c->area_col = xmalloc(cap * 3 * sizeof(double));
	c->area_done = xmalloc(cap);
	c->lights = xmalloc((rf->nlights ? rf->nlights : 1) * sizeof *c->lights);
}

void trace_ctx_release(struct tctx *c)
{
	free(c->area_col);
	free(c->area_done);
	free(c->lights);
	c->lights = NULL;
	c->area_col = NULL;
	c->area_done = NULL;
}

/* ---- intersection -------------------------------------------------------- */

static bool skip_obj(const struct robj *o, enum ray_type type)
{
	switch (type) {
	case RT_CAMERA: return (o->flags & OBJ_NO_IMAGE) != 0;
	case RT_REFLECT: return (o->flags & OBJ_NO_REFLECTION) != 0;
	case RT_SHADOW: return (o->flags & OBJ_NO_SHADOW) != 0;
	default: return false;
	}
}

static bool test_obj(struct tctx *c, const struct robj *o, vec3 ro, vec3 rd, double tmin,
		     double *tmax, enum ray_type type, struct hit *h)
{
	if (skip_obj(o, type))
		return false;
	c->tests_prim++;
	struct hit hh;
	if (shape_nearest(o, ro, rd, tmin, *tmax, &hh)) {
		if (o->kind >= SHAPE_UNION && (o->flags & OBJ_INVERSE))
			hh.flip = !hh.flip;
		*h = hh;
		*tmax = hh.t;
		return true;
	}
	return false;
}

/* any: stop at the first hit found (shadow rays through opaque scenes) */
static bool intersect(struct tctx *c, vec3 ro, vec3 rd, double tmin, double tmax,
		      enum ray_type type, struct hit *h, bool any)
{
	const struct rform *rf = c->rf;
	bool found = false;
	for (size_t i = 0; i < rf->nunbounded; i++) {
		if (test_obj(c, rf->obj[rf->unbounded[i]], ro, rd, tmin, &tmax, type, h)) {
			found = true;
			if (any)
				return true;
		}
	}
	const struct bvh *b = &rf->bvh;
	if (b->nnodes == 0)
		return found;
	vec3 id = shape_inv_dir(rd);
	uint32_t stack[128];
	int sp = 0;
	stack[sp++] = 0;
	uint64_t ntests = 0; /* in a register, not through c */
	while (sp > 0) {
		const struct bvh_node *nd = &b->nodes[stack[--sp]];
		double te;
		ntests++;
		if (!shape_slab(nd->lo, nd->hi, ro, id, tmin, tmax, &te))
			continue;
		if (nd->count > 0) {
			for (int32_t k = 0; k < nd->count; k++) {
				const struct robj *o = rf->obj[b->items[nd->off + k]];
				if (test_obj(c, o, ro, rd, tmin, &tmax, type, h)) {
					found = true;
					if (any) {
						c->tests_node += ntests;
						return true;
					}
				}
			}
		} else if (sp + 2 <= 128) {
			uint32_t self = (uint32_t)(nd - b->nodes);
			int axis = -nd->count;
			uint32_t l = self + 1, r = (uint32_t)nd->off;
			if (v3_comp(rd, axis) < 0) {
				stack[sp++] = l;
				stack[sp++] = r;
			} else {
				stack[sp++] = r;
				stack[sp++] = l;
			}
		}
	}
	c->tests_node += ntests;
	return found;
}

bool trace_intersect(struct tctx *c, vec3 ro, vec3 rd, double tmin, double tmax,
		     enum ray_type type, struct hit *h)
{
	return intersect(c, ro, rd, tmin, tmax, type, h, false);
}

vec3 trace_offset(vec3 P, vec3 ng, vec3 dir, double mag, vec3 ro, double t, vec3 rd)
{
	double m = v3_fmax(v3_maxabs(P), v3_fmax(v3_maxabs(ro) + fabs(t) * v3_maxabs(rd), mag));
	double delta = 64.0 * DBL_EPSILON * m;
	if (v3_dot(dir, ng) < 0)
		delta = -delta;
	return v3_madd(P, ng, delta);
}

/* ---- containers ------------------------------------------------------------ */

void trace_containers_at(const struct rform *rf, vec3 P, struct containers *out)
{
	out->n = 0;
	for (size_t i = 0; i < rf->nobj && out->n < TRACE_MAX_CONT; i++) {
		const struct robj *o = rf->obj[i];
		if (o->kind == SHAPE_TRIANGLE ||
		    o->kind == SHAPE_SMOOTH_TRIANGLE || o->kind == SHAPE_POLYGON || o->kind == SHAPE_DISC)
			continue;
		if (shape_inside(o, P)) {
			/* the interior of a CSG: its first leaf's */
			const struct robj *l = o;
			while (l->kind >= SHAPE_UNION && l->g.csg.n > 0)
				l = l->g.csg.child[0];
			out->key[out->n] = l->ikey;
			out->ior[out->n] = l->interior->ior;
			out->n++;
		}
	}
}

static int cont_find(const struct containers *c, const void *key)
{
	for (int i = c->n - 1; i >= 0; i--)
		if (c->key[i] == key)
			return i;
	return -1;
}

/* ---- background ------------------------------------------------------------ */

static struct col5 sky(const struct tctx *c, enum ray_type type)
{
	const struct scene *sc = c->sc;
	struct colour bg = sc->background;
	struct col5 r = { 0, 0, 0, 0, 0 };
	if (sc->version >= 370) {
		if (!c->alpha) {
			r.r = bg.r * (1 - bg.t);
			r.g = bg.g * (1 - bg.t);
			r.b = bg.b * (1 - bg.t);
		} else if (type == RT_REFLECT) {
			r.r = bg.r;
			r.g = bg.g;
			r.b = bg.b;
		} else {
			double op = 1 - bg.f - bg.t;
			r.r = bg.r * op;
			r.g = bg.g * op;
			r.b = bg.b * op;
			r.t = fmin(1.0, fabs(grey(bg.r * bg.f + bg.t, bg.g * bg.f + bg.t, bg.b * bg.f + bg.t)));
		}
	} else {
		if (c->alpha && type != RT_REFLECT) {
			r.t = 1;
		} else {
			r.r = bg.r;
			r.g = bg.g;
			r.b = bg.b;
		}
	}
	return r;
}

/* ---- shadows ---------------------------------------------------------------- */

static const struct rtex *hit_texture(const struct hit *h, bool back)
{
	const struct robj *o = h->obj;
	if (back && o->itex)
		return o->itex;
	if (o->kind == SHAPE_MESH)
		return o->g.mesh.tex[h->part];
	return o->tex;
}

static double fade_factor(const struct interior *in, double depth)
{
	return 1.0 / (1.0 + pow(depth / in->fade_distance, in->fade_power));
}

/* per-channel fade: fc + (1 - fc) * f, or the exponential form */
static void fade_rgb(const struct interior *in, double depth, double out[3])
{
	double fd = in->fade_distance, fp = in->fade_power;
	double fc[3] = { in->fade_colour.r, in->fade_colour.g, in->fade_colour.b };
	for (int i = 0; i < 3; i++) {
		if (fp >= 1000)
			out[i] = exp(-(1 - fc[i]) * depth / fd);
		else
			out[i] = fc[i] + (1 - fc[i]) * fade_factor(in, depth);
	}
}

struct col5 trace_shadow(struct tctx *c, vec3 P, vec3 L, double dist)
{
	struct col5 S = { 1, 1, 1, 0, 0 };
	c->rays_shadow++;
	bool any = !(c->rf->features & FEAT_TRANSPARENCY);
	vec3 target = v3_madd(P, L, dist);
	double tmax = dist * (1 - 1e-9);
	vec3 o = P;
	/* entries into interiors with fade on this shadow ray */
	const void *ekey[8];
	double epos[8];
	int ne = 0;
	double travelled = 0;
	for (int k = 0; k < MAX_SHADOW_CROSSINGS; k++) {
		struct hit h;
		if (!intersect(c, o, L, 0, tmax, RT_SHADOW, &h, any))
			return S;
		if (any) {
			S.r = S.g = S.b = 0;
			return S;
		}
		vec3 Q = v3_madd(o, L, h.t);
		vec3 ns, ng;
		shape_normals(&h, Q, &ns, &ng);
		bool back = v3_dot(ns, L) > 0;
		const struct rtex *tx = hit_texture(&h, back);
		if (tx->opaque) {
			S.r = S.g = S.b = 0;
			return S;
		}
		for (size_t i = 0; i < tx->n; i++) {
			struct colour pc = pig_eval(tx->layers[i].pig, Q);
			S.r *= pc.r * pc.f + pc.t;
			S.g *= pc.g * pc.f + pc.t;
			S.b *= pc.b * pc.f + pc.t;
		}
		travelled += h.t;
		const struct interior *in = h.obj->interior;
		if (in->fade_power > 0 && in->fade_distance != 0) {
			if (back) {
				/* leaving: fade over the distance travelled inside */
				double start = 0;
				for (int i = ne - 1; i >= 0; i--)
					if (ekey[i] == h.obj->ikey) {
						start = epos[i];
						ekey[i] = NULL;
						break;
					}
				double f[3];
				fade_rgb(in, travelled - start, f);
				S.r *= f[0];
				S.g *= f[1];
				S.b *= f[2];
			} else if (ne < 8) {
				ekey[ne] = h.obj->ikey;
				epos[ne] = travelled;
				ne++;
			}
		}
		if (max3(fabs(S.r), fabs(S.g), fabs(S.b)) < 1e-10) {
			S.r = S.g = S.b = 0;
			return S;
		}
		o = trace_offset(Q, ng, L, h.obj->mag, o, h.t, L);
		tmax = v3_dot(v3_sub(target, o), L) * (1 - 1e-9);
		if (!(tmax > 0))
			return S;
	}
	return S;
}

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
	const struct light *sl = A->l->src;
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
		s = trace_shadow(A->c, A->P, v3_scale(d, 1.0 / dist), dist);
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
	bool split = !small && (level < A->l->src->adaptive || differ(A, c00, c10) ||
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
	const struct light *sl = l->src;
	struct area_ctx A;
	A.c = c;
	A.l = l;
	A.P = P;
	A.n1 = sl->size1 > 1 ? sl->size1 : 1;
	A.n2 = sl->size2 > 1 ? sl->size2 : 1;
	A.a1 = l->axis1;
	A.a2 = l->axis2;
	A.seed = dbits(P.x) * 31 + dbits(P.y) * 17 + dbits(P.z);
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


/* The light l as seen from the hit point P (facing normals Nl, Ng; the hit
 * came from ro + t rd).  allow_back: keep lights behind the surface
 * (diffuse_back, double_illuminate). */
static void light_at(struct tctx *c, const struct rlight *l, vec3 P, vec3 Nl, vec3 Ng, double mag,
		     vec3 ro, double t, vec3 rd, bool allow_back, struct light_at *out)
{
	const struct light *sl = l->src;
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
	double r = sl->colour.r * f, g = sl->colour.g * f, b = sl->colour.b * f;
	if (fabs(r) < 1e-10 && fabs(g) < 1e-10 && fabs(b) < 1e-10)
		return;
	out->back = v3_dot(Nl, L) < 1e-10;
	if (out->back && !allow_back)
		return;
	vec3 Pofs = trace_offset(P, Ng, L, mag, ro, t, rd);
	if (!sl->shadowless && c->quality >= 4 && (c->rf->features & FEAT_SHADOWS)) {
		struct col5 S;
		double cl[3] = { r, g, b };
		if (l->area && c->quality >= 5)
			S = area_shadow(c, l, Pofs, L, cl);
		else if (dist > 0)
			S = trace_shadow(c, Pofs, L, dist);
		else
			S = (struct col5){ 1, 1, 1, 0, 0 };
		if (fabs(S.r) < 1e-10 && fabs(S.g) < 1e-10 && fabs(S.b) < 1e-10)
			return;
		r *= S.r;
		g *= S.g;
		b *= S.b;
	}
	out->on = true;
	out->L = L;
	out->r = r;
	out->g = g;
	out->b = b;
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

struct shade_in {
	vec3 P, ro, rd, Nl, Ng;
	double t;
	const struct hit *h;
	int level;
	double weight;
	enum ray_type type;
	const struct containers *cont;
};

static struct col5 trace_level(struct tctx *c, vec3 ro, vec3 rd, int level, double weight,
			       enum ray_type type, const struct containers *cont, double *depth);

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

static struct col5 shade(struct tctx *c, const struct shade_in *si)
{
	const struct rform *rf = c->rf;
	const struct scene *sc = c->sc;
	const struct hit *h = si->h;
	const struct robj *o = h->obj;
	vec3 ns, ng;
	shape_normals(h, si->P, &ns, &ng);
	bool back = v3_dot(ns, si->rd) > 0;
	vec3 Nl = back ? v3_neg(ns) : ns;
	vec3 Ng = v3_dot(ng, si->rd) > 0 ? v3_neg(ng) : ng;
	const struct rtex *tx = hit_texture(h, back);
	vec3 P = si->P, D = si->rd;
	struct col5 res = { 0, 0, 0, 0, 0 };
	if (c->quality < 2) {
		/* flat pigment colours; layers are walked as usual and the last
		 * one reached wins (checked against POV-Ray +Q1) */
		double fl[3] = { 1, 1, 1 };
		for (size_t l = 0; l < tx->n; l++) {
			struct colour pc = pig_eval(tx->layers[l].pig, P);
			res.r = pc.r;
			res.g = pc.g;
			res.b = pc.b;
			fl[0] *= pc.r * pc.f + pc.t;
			fl[1] *= pc.g * pc.f + pc.t;
			fl[2] *= pc.b * pc.f + pc.t;
			if (!(fmin(1.0, fabs(grey(fl[0], fl[1], fl[2]))) > sc->adc_bailout))
				break;
		}
		return res;
	}
	/* lights (shared by the layers) */
	/* per-thread scratch: dead before this function recurses */
	struct light_at *la = c->lights;
	size_t nl = rf->nlights;
	bool dbl = (o->flags & OBJ_DOUBLE_ILLUMINATE) != 0;
	bool allow_back = dbl;
	for (size_t i = 0; i < tx->n; i++)
		if (tx->layers[i].fin->diffuse_back != 0)
			allow_back = true;
	for (size_t i = 0; i < nl; i++)
		light_at(c, &rf->lights[i], P, Nl, Ng, o->mag, si->ro, si->t, si->rd, allow_back, &la[i]);

	double fil[3] = { 1, 1, 1 }, trans = 1;
	double refl[MAX_LAYERS][3];
	double rexp[MAX_LAYERS];
	double rwt[MAX_LAYERS];
	bool has_refl[MAX_LAYERS];
	size_t nlay = tx->n < MAX_LAYERS ? tx->n : MAX_LAYERS;
	double adc = sc->adc_bailout;
	double cos_i = -v3_dot(D, Nl);
	/* relative IOR for fresnel: entering n_obj / n_outside */
	double nrel = 1;
	{
		int idx = cont_find(si->cont, o->ikey);
		double outside = 1;
		if (idx < 0) {
			if (si->cont->n > 0)
				outside = si->cont->ior[si->cont->n - 1];
			nrel = o->interior->ior / outside;
		} else {
			double inner = idx > 0 ? si->cont->ior[idx - 1] : 1;
			nrel = inner / o->interior->ior;
		}
	}
	size_t l;
	for (l = 0; l < nlay && trans > adc; l++) {
		const struct finish *fin = tx->layers[l].fin;
		struct colour pc = pig_eval(tx->layers[l].pig, P);
		double att = sc->version >= 370 ? 1 - pc.f - pc.t
						: 1 - (pc.f * max3(pc.r, pc.g, pc.b) + pc.t);
		double E[3];
		E[0] = pc.r * (fin->ambient.r * sc->ambient_light.r + fin->emission.r) * att;
		E[1] = pc.g * (fin->ambient.g * sc->ambient_light.g + fin->emission.g) * att;
		E[2] = pc.b * (fin->ambient.b * sc->ambient_light.b + fin->emission.b) * att;
		double pcol[3] = { pc.r, pc.g, pc.b };
		for (size_t i = 0; i < nl; i++) {
			if (!la[i].on)
				continue;
			vec3 L = la[i].L;
			double Cl[3] = { la[i].r, la[i].g, la[i].b };
			double nd = v3_dot(Nl, L);
			double acc[3] = { 0, 0, 0 };
			/* behind the surface: diffuse_back only, unless double_illuminate */
			bool backside = la[i].back && !dbl;
			if (backside && fin->diffuse_back == 0)
				continue;
			double dif = backside ? fin->diffuse_back : fin->diffuse;
			if (dif != 0) {
				double I = (fin->brilliance != 1 ? pow(fabs(nd), fin->brilliance) : fabs(nd)) *
					   dif * att;
				if (fin->crand > 0) {
					/* deterministic "random" graininess from the hit point */
					uint32_t hh = hash32(dbits(P.x) * 3 + dbits(P.y) * 5 + dbits(P.z) * 7 + i);
					I -= fin->crand * (hh / 4294967296.0);
				}
				for (int k = 0; k < 3; k++)
					acc[k] += I * pcol[k] * Cl[k];
			}
			if (!la[i].shadowless && !backside && (fin->phong > 0 || fin->specular > 0)) {
				double mf = 1;
				if (fin->metallic != 0)
					mf = metal_f(nd);
				double hc[3];
				for (int k = 0; k < 3; k++)
					hc[k] = fin->metallic != 0 ? Cl[k] * (1 + fin->metallic * (1 - mf) * (pcol[k] - 1))
								   : Cl[k];
				if (fin->phong > 0) {
					vec3 R = v3_madd(D, Nl, -2 * v3_dot(D, Nl));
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
					double ct = hl > 0 ? v3_dot(H, Nl) / hl : 0;
					if (ct > 0) {
						double I = fin->specular * pow(ct, fin->roughness_inv);
						for (int k = 0; k < 3; k++)
							acc[k] += I * hc[k];
					}
				}
			}
			if (fin->irid != 0) {
				double lam[3] = { sc->irid_wavelength.x, sc->irid_wavelength.y,
						  sc->irid_wavelength.z };
				double path = fabs(nd) + fabs(v3_dot(Nl, D));
				for (int k = 0; k < 3; k++)
					acc[k] *= 1 + fin->irid * cos(2 * M_PI * fin->irid_thickness * path / lam[k]);
			}
			E[0] += acc[0];
			E[1] += acc[1];
			E[2] += acc[2];
		}
		res.r += fil[0] * E[0];
		res.g += fil[1] * E[1];
		res.b += fil[2] * E[2];
		/* reflectivity */
		const struct colour *mn = &fin->reflect_min, *mx = &fin->reflect_max;
		has_refl[l] = !(mn->r == 0 && mn->g == 0 && mn->b == 0 && mx->r == 0 && mx->g == 0 &&
				mx->b == 0);
		double *rv = refl[l];
		rv[0] = rv[1] = rv[2] = 0;
		rexp[l] = fin->reflect_exponent_inv;
		rwt[l] = 0;
		if (has_refl[l]) {
			if (fin->reflect_fresnel) {
				double F = fresnel(nrel, cos_i);
				rv[0] = F * mx->r + (1 - F) * mn->r;
				rv[1] = F * mx->g + (1 - F) * mn->g;
				rv[2] = F * mx->b + (1 - F) * mn->b;
				rwt[l] = max3(rv[0], rv[1], rv[2]);
			} else {
				double fr = fin->reflect_falloff == 1 ? 1 - cos_i
								       : pow(1 - cos_i, fin->reflect_falloff);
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
				rwt[l] = fmax(max3(mx->r, mx->g, mx->b), max3(mn->r, mn->g, mn->b));
			}
			if (fin->reflect_metallic != 0) {
				double F = metal_f(cos_i);
				for (int k = 0; k < 3; k++)
					rv[k] *= 1 + fin->reflect_metallic * (1 - F) * (pcol[k] - 1);
			}
		}
		fil[0] *= pc.r * pc.f + pc.t;
		fil[1] *= pc.g * pc.f + pc.t;
		fil[2] *= pc.b * pc.f + pc.t;
		if (fin->conserve_energy && has_refl[l])
			for (int k = 0; k < 3; k++)
				fil[k] = fmin(1.0, fil[k] * (1 - rv[k]));
		trans = fmin(1.0, fabs(grey(fil[0], fil[1], fil[2])));
	}
	size_t nused = l;

	/* transmitted part */
	bool tir = false;
	if (trans > adc && c->quality >= 6) {
		const struct finish *top = tx->layers[0].fin;
		struct containers nc = *si->cont;
		int idx = cont_find(si->cont, o->ikey);
		double eta;
		bool entering = idx < 0;
		if (entering) {
			double outside = si->cont->n > 0 ? si->cont->ior[si->cont->n - 1] : 1;
			eta = outside / o->interior->ior;
			if (nc.n < TRACE_MAX_CONT) {
				nc.key[nc.n] = o->ikey;
				nc.ior[nc.n] = o->interior->ior;
				nc.n++;
			}
		} else {
			if (idx == si->cont->n - 1) {
				double inner = idx > 0 ? si->cont->ior[idx - 1] : 1;
				eta = o->interior->ior / inner;
			} else {
				eta = 1;
			}
			for (int i = idx; i + 1 < nc.n; i++) {
				nc.key[i] = nc.key[i + 1];
				nc.ior[i] = nc.ior[i + 1];
			}
			nc.n--;
		}
		double tw = si->weight * max3(fabs(fil[0]), fabs(fil[1]), fabs(fil[2]));
		/* attCol: legacy refraction x the fade over the segment that
		 * arrived here from inside this object (POVRAY_FACTS 4.12, 5.3) */
		double ac[3] = { top->legacy_refraction, top->legacy_refraction,
				 top->legacy_refraction };
		if (!entering && o->interior->fade_distance != 0) {
			double fr[3];
			fade_rgb(o->interior, si->t, fr);
			for (int k = 0; k < 3; k++)
				ac[k] *= fr[k];
		}
		struct col5 T = { 0, 0, 0, 0, 0 };
		double depth = INFINITY;
		bool traced = false;
		if (fabs(eta - 1) < 1e-10) {
			vec3 org = trace_offset(P, Ng, D, o->mag, si->ro, si->t, si->rd);
			T = trace_level(c, org, D, si->level, tw, si->type, &nc, &depth);
			traced = true;
		} else {
			double n = cos_i;
			double tau = 1 + eta * eta * (n * n - 1);
			if (tau < 0) {
				vec3 R = v3_norm(v3_madd(D, Nl, 2 * n));
				vec3 org = trace_offset(P, Ng, R, o->mag, si->ro, si->t, si->rd);
				c->rays_reflected++;
				struct col5 Rc = trace_level(c, org, R, si->level + 1, tw, RT_REFLECT,
							     si->cont, &depth);
				res.r += ac[0] * Rc.r;
				res.g += ac[1] * Rc.g;
				res.b += ac[2] * Rc.b;
				tir = true;
			} else {
				vec3 Tdir = v3_norm(v3_add(v3_scale(D, eta), v3_scale(Nl, eta * n - sqrt(tau))));
				vec3 org = trace_offset(P, Ng, Tdir, o->mag, si->ro, si->t, si->rd);
				c->rays_refracted++;
				T = trace_level(c, org, Tdir, si->level + 1, tw, RT_REFRACT, &nc, &depth);
				traced = true;
			}
		}
		if (traced) {
			res.r += ac[0] * T.r * fil[0];
			res.g += ac[1] * T.g * fil[1];
			res.b += ac[2] * T.b * fil[2];
			res.t = grey(ac[0], ac[1], ac[2]) * T.t * trans;
		}
	}

	/* reflected part */
	if (c->quality >= 8 && !tir) {
		for (size_t i = 0; i < nused; i++) {
			if (!has_refl[i])
				continue;
			double w = si->weight * rwt[i];
			vec3 R = v3_norm(v3_madd(D, Nl, 2 * cos_i));
			vec3 org = trace_offset(P, Ng, R, o->mag, si->ro, si->t, si->rd);
			double depth;
			c->rays_reflected++;
			struct col5 Rc = trace_level(c, org, R, si->level + 1, w, RT_REFLECT, si->cont, &depth);
			double rc[3] = { Rc.r, Rc.g, Rc.b };
			if (rexp[i] != 1)
				for (int k = 0; k < 3; k++)
					rc[k] = rc[k] > 0 ? pow(rc[k], rexp[i]) : 0;
			res.r += refl[i][0] * rc[0];
			res.g += refl[i][1] * rc[1];
			res.b += refl[i][2] * rc[2];
		}
	}
	return res;
}

static struct col5 trace_level(struct tctx *c, vec3 ro, vec3 rd, int level, double weight,
			       enum ray_type type, const struct containers *cont, double *depth)
{
	struct col5 black = { 0, 0, 0, 0, 0 };
	*depth = INFINITY;
	if (level > c->sc->max_trace_level || weight < c->sc->adc_bailout)
		return black;
	struct hit h;
	if (!intersect(c, ro, rd, 0, INFINITY, type, &h, false))
		return sky(c, type);
	*depth = h.t;
	struct shade_in si;
	si.P = v3_madd(ro, rd, h.t);
	si.ro = ro;
	si.rd = rd;
	si.t = h.t;
	si.h = &h;
	si.level = level;
	si.weight = weight;
	si.type = type;
	si.cont = cont;
	return shade(c, &si);
}

struct col5 trace_ray(struct tctx *c, vec3 ro, vec3 rd, int level, double weight,
		      enum ray_type type, const struct containers *cont, double *depth)
{
	double d;
	return trace_level(c, ro, rd, level, weight, type, cont, depth ? depth : &d);
}
