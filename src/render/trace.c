/* trace.c - ray tracing and shading (POVRAY_FACTS 4.1-4.13, 5.x, 7.x). */
#include "render/trace.h"

#include <stdlib.h>
#include <string.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "render/noise.h"
#include "render/normal.h"
#include "render/pigment.h"
#include "util/arena.h"

#define MAX_SHADOW_CROSSINGS 64

static double grey(double r, double g, double b) { return 0.297 * r + 0.589 * g + 0.114 * b; }
static double max3(double a, double b, double c) { return v3_fmax(a, v3_fmax(b, c)); }

void trace_ctx_init(struct tctx *c, const struct rform *rf, int quality, bool alpha)
{
	memset(c, 0, sizeof *c);
	c->rf = rf;
	c->quality = quality;
	c->alpha = alpha;
	size_t cap = 1;
	for (size_t i = 0; i < rf->nlights; i++) {
		const struct rlight *l = &rf->lights[i];
		if (l->area) {
			size_t n = (size_t)(l->size1 > 1 ? l->size1 : 1) * (size_t)(l->size2 > 1 ? l->size2 : 1);
			if (n > cap)
				cap = n;
		}
	}
	c->area_cap = cap;
	c->area_col = xmalloc(cap * 3 * sizeof(double));
	c->area_done = xmalloc(cap);
	c->lights = xmalloc((rf->nlights ? rf->nlights : 1) * sizeof *c->lights);
	c->occ = xcalloc(rf->nlights ? rf->nlights : 1, sizeof *c->occ);
	c->occ_slot = NULL;
}

void trace_ctx_release(struct tctx *c)
{
	free(c->area_col);
	free(c->area_done);
	free(c->lights);
	free(c->occ);
	c->occ = NULL;
	c->lights = NULL;
	c->area_col = NULL;
	c->area_done = NULL;
}

/* ---- intersection -------------------------------------------------------- */

static bool skip_flags(unsigned flags, enum ray_type type)
{
	switch (type) {
	case RT_CAMERA: return (flags & OBJ_NO_IMAGE) != 0;
	case RT_REFLECT: return (flags & OBJ_NO_REFLECTION) != 0;
	case RT_SHADOW: return (flags & OBJ_NO_SHADOW) != 0;
	default: return false;
	}
}

static bool test_obj(struct tctx *c, const struct robj *o, vec3 ro, vec3 rd, double tmin,
		     double *tmax, enum ray_type type, struct hit *h)
{
	if (skip_flags(o->flags, type))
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

/* The hit an inline record test found: what shape_nearest reports. */
static inline void prim_hit(struct hit *h, const struct rprim *p, double t)
{
	h->t = t;
	h->obj = p->o;
	h->part = 0;
	h->u = h->v = 0;
	h->flip = (p->flags & OBJ_INVERSE) != 0;
}

/* One primitive record: plain spheres and planes are tested inline from
 * the record (shape.h's tests, the same bits shape_nearest gives), the
 * rest through their object. */
static inline bool test_prim(struct tctx *c, const struct rprim *p, vec3 ro, vec3 rd,
			     double tmin, double *tmax, enum ray_type type, struct hit *h)
{
	double t;
	if (p->kind == RPRIM_OBJ)
		return test_obj(c, p->o, ro, rd, tmin, tmax, type, h);
	if (skip_flags(p->flags, type))
		return false;
	c->tests_prim++;
	if (p->kind == RPRIM_SPHERE) {
		if (!shape_sphere_nearest(p->c, p->r, ro, rd, tmin, *tmax, &t))
			return false;
	} else if (!shape_plane_hit(p->c, p->r, ro, rd, tmin, *tmax, &t)) {
		return false;
	}
	prim_hit(h, p, t);
	*tmax = t;
	return true;
}

/* The ray as the node loop reads it. */
struct node_ray {
#ifdef __SSE2__
	__m128d oxy, idxy; /* x and y in one register each */
#endif
	vec3 o, id;
	unsigned char neg[3]; /* direction component < 0: far child first */
};

/* shape_slab(nd->lo, nd->hi, ...) for one node: with SSE2, x and y in the
 * two lanes of one register.  Lane by lane the same conversions, products
 * and min/max (minpd and maxpd are minsd and maxsd per lane), so the same
 * answer. */
static inline bool node_slab(const struct node_ray *r, const struct bvh_node *nd, double tmin,
			     double tmax, double *tenter)
{
#ifdef __SSE2__
	/* the x and y floats of each corner as one 8-byte load (movq: the
	 * vector types may alias anything) */
	__m128d lo = _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64((const __m128i *)(const void *)nd->lo)));
	__m128d hi = _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64((const __m128i *)(const void *)nd->hi)));
	__m128d a = _mm_mul_pd(_mm_sub_pd(lo, r->oxy), r->idxy);
	__m128d b = _mm_mul_pd(_mm_sub_pd(hi, r->oxy), r->idxy);
	__m128d n = _mm_min_pd(a, b), f = _mm_max_pd(a, b);
	double a2 = ((double)nd->lo[2] - r->o.z) * r->id.z, b2 = ((double)nd->hi[2] - r->o.z) * r->id.z;
	double n2 = dmin(a2, b2), f2 = dmax(a2, b2);
	double n0 = _mm_cvtsd_f64(n), n1 = _mm_cvtsd_f64(_mm_unpackhi_pd(n, n));
	double f0 = _mm_cvtsd_f64(f), f1 = _mm_cvtsd_f64(_mm_unpackhi_pd(f, f));
	double tn = dmax(tmin, dmax(n0, dmax(n1, n2)));
	double tf = dmin(tmax, dmin(f0, dmin(f1, f2)) * (1.0 + 2.0 * shape_gamma(3)));
	*tenter = tn;
	return tn <= tf;
#else
	return shape_slab(nd->lo, nd->hi, r->o, r->id, tmin, tmax, tenter);
#endif
}

/* any: stop at the first hit found (shadow rays through opaque scenes);
 * c->hit_prim is then the record that was hit. */
static bool intersect(struct tctx *c, vec3 ro, vec3 rd, double tmin, double tmax,
		      enum ray_type type, struct hit *h, bool any)
{
	const struct rform *rf = c->rf;
	bool found = false;
	for (size_t i = 0; i < rf->nunbounded; i++) {
		const struct rprim *p = &rf->uprim[i];
		if (p->kind == RPRIM_PLANE) {
			/* the common unbounded object, here rather than in a call */
			double t;
			if (skip_flags(p->flags, type))
				continue;
			c->tests_prim++;
			if (!shape_plane_hit(p->c, p->r, ro, rd, tmin, tmax, &t))
				continue;
			prim_hit(h, p, t);
			tmax = t;
			found = true;
			if (any) {
				c->hit_prim = p;
				return true;
			}
		} else if (test_prim(c, p, ro, rd, tmin, &tmax, type, h)) {
			found = true;
			if (any) {
				c->hit_prim = &rf->uprim[i];
				return true;
			}
		}
	}
	const struct bvh *b = &rf->bvh;
	if (b->nnodes == 0)
		return found;
	struct node_ray nr;
	nr.o = ro;
	nr.id = shape_inv_dir(rd);
#ifdef __SSE2__
	nr.oxy = _mm_set_pd(ro.y, ro.x);
	nr.idxy = _mm_set_pd(nr.id.y, nr.id.x);
#endif
	nr.neg[0] = rd.x < 0;
	nr.neg[1] = rd.y < 0;
	nr.neg[2] = rd.z < 0;
	/* Both children of an inner node are tested there; the traversal goes
	 * on into the first (the far one first when the ray runs down the
	 * split axis) and stacks the second with its entry distance, skipped
	 * when popped if a hit found meanwhile is nearer.  The nodes visited,
	 * and their order, are those of testing each node when it is popped:
	 * a node's entry and exit distances do not depend on tmax, which only
	 * falls. */
	uint32_t stack[128];
	double stn[128];
	int sp = 0;
	uint64_t ntests = 1, nprim = 0; /* in registers, not through c */
	const struct bvh_node *nodes = b->nodes;
	const struct rprim *prim = rf->prim;
	double tn0;
	uint32_t cur = 0;
	if (!node_slab(&nr, &nodes[0], tmin, tmax, &tn0))
		sp = -1;
	while (sp >= 0) {
		const struct bvh_node *nd = &nodes[cur];
		if (nd->count > 0) {
			const struct rprim *p = &prim[nd->off], *pe = p + nd->count;
			for (; p < pe; p++) {
				if (p->kind == RPRIM_SPHERE) {
					/* the common leaf, here rather than in a call */
					double t;
					if (skip_flags(p->flags, type))
						continue;
					nprim++;
					if (!shape_sphere_nearest(p->c, p->r, ro, rd, tmin, tmax, &t))
						continue;
					prim_hit(h, p, t);
					tmax = t;
				} else if (!test_prim(c, p, ro, rd, tmin, &tmax, type, h)) {
					continue;
				}
				found = true;
				if (any) {
					c->hit_prim = p;
					c->tests_node += ntests;
					c->tests_prim += nprim;
					return true;
				}
			}
		} else {
			uint32_t l = cur + 1, r = (uint32_t)nd->off;
			uint32_t n1 = nr.neg[-nd->count] ? r : l, n2 = n1 == l ? r : l;
			double t1, t2;
			bool h1 = node_slab(&nr, &nodes[n1], tmin, tmax, &t1);
			bool h2 = node_slab(&nr, &nodes[n2], tmin, tmax, &t2);
			ntests += 2;
			if (h1) {
				if (h2 && sp < 128) {
					stack[sp] = n2;
					stn[sp] = t2;
					sp++;
				}
				cur = n1;
				continue;
			}
			if (h2) {
				cur = n2;
				continue;
			}
		}
		/* the next stacked node still in front of the nearest hit */
		for (;;) {
			if (sp == 0) {
				sp = -1;
				break;
			}
			sp--;
			if (stn[sp] <= tmax) {
				cur = stack[sp];
				break;
			}
		}
	}
	c->tests_node += ntests;
	c->tests_prim += nprim;
	return found;
}

bool trace_intersect(struct tctx *c, vec3 ro, vec3 rd, double tmin, double tmax,
		     enum ray_type type, struct hit *h)
{
	return intersect(c, ro, rd, tmin, tmax, type, h, false);
}

/* trace_offset in two halves: the offset's size depends on the hit only,
 * so shade() works it out once for all its lights and secondary rays. */
static inline double offset_size(vec3 P, double mag, vec3 ro, double t, vec3 rd)
{
	double m = v3_fmax(v3_maxabs(P), v3_fmax(v3_maxabs(ro) + fabs(t) * v3_maxabs(rd), mag));
	return 64.0 * DBL_EPSILON * m;
}

static inline vec3 offset_by(vec3 P, vec3 ng, vec3 dir, double delta)
{
	if (v3_dot(dir, ng) < 0)
		delta = -delta;
	return v3_madd(P, ng, delta);
}

vec3 trace_offset(vec3 P, vec3 ng, vec3 dir, double mag, vec3 ro, double t, vec3 rd)
{
	return offset_by(P, ng, dir, offset_size(P, mag, ro, t, rd));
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
			out->hollow[out->n] = ((o->flags | l->flags) & OBJ_HOLLOW) != 0;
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

/* The sky_sphere's layers at direction rd (POVRAY_FACTS 7.1), the last
 * pigment first: col accumulates emitted light, fil the filter that the
 * layers above leave for what lies behind them. */
static void sky_layers(const struct tctx *c, vec3 rd, double col[3], double fil[3])
{
	const struct rform *rf = c->rf;
	vec3 p = rf->sky_has_xf ? xf_point(rf->sky_inv, rd) : rd;
	const struct colour em = rf->sky_emission;
	for (size_t i = rf->nsky; i-- > 0;) {
		struct colour k = pig_eval(rf->sky[i], p);
		double op = 1 - k.f - k.t;
		col[0] += k.r * op * fil[0] * em.r;
		col[1] += k.g * op * fil[1] * em.g;
		col[2] += k.b * op * fil[2] * em.b;
		fil[0] *= k.r * k.f + k.t;
		fil[1] *= k.g * k.f + k.t;
		fil[2] *= k.b * k.f + k.t;
	}
}

/* The colour of a ray that hits nothing: sky_sphere, then background. */
static struct col5 sky(const struct tctx *c, vec3 rd, enum ray_type type)
{
	const struct rform *rf = c->rf;
	struct colour bg = rf->background;
	struct col5 r = { 0, 0, 0, 0, 0 };
	if (rf->version >= 370) {
		double col[3] = { 0, 0, 0 }, fil[3] = { 1, 1, 1 };
		if (rf->nsky)
			sky_layers(c, rd, col, fil);
		if (!c->alpha) {
			/* the parser premultiplied nothing: the background's rgb is
			 * scaled by (1 - t) and it is opaque */
			r.r = col[0] + bg.r * (1 - bg.t) * fil[0];
			r.g = col[1] + bg.g * (1 - bg.t) * fil[1];
			r.b = col[2] + bg.b * (1 - bg.t) * fil[2];
		} else if (type == RT_REFLECT && !rf->nsky) {
			r.r = bg.r;
			r.g = bg.g;
			r.b = bg.b;
		} else {
			double op = 1 - bg.f - bg.t;
			r.r = col[0] + bg.r * op * fil[0];
			r.g = col[1] + bg.g * op * fil[1];
			r.b = col[2] + bg.b * op * fil[2];
			fil[0] *= bg.r * bg.f + bg.t;
			fil[1] *= bg.g * bg.f + bg.t;
			fil[2] *= bg.b * bg.f + bg.t;
			r.t = fmin(1.0, fabs(grey(fil[0], fil[1], fil[2])));
		}
	} else {
		if (c->alpha && type != RT_REFLECT) {
			r.t = 1;
			return r;
		}
		r.r = bg.r;
		r.g = bg.g;
		r.b = bg.b;
		if (rf->nsky) {
			/* POV-Ray 3.6's compositing */
			const struct colour em = rf->sky_emission;
			vec3 p = rf->sky_has_xf ? xf_point(rf->sky_inv, rd) : rd;
			double col[3] = { 0, 0, 0 }, fc[5] = { 1, 1, 1, 1, 1 }, trans = 1;
			for (size_t i = rf->nsky; i-- > 0;) {
				struct colour k = pig_eval(rf->sky[i], p);
				double att = trans * (1 - k.f - k.t);
				col[0] += k.r * att;
				col[1] += k.g * att;
				col[2] += k.b * att;
				fc[0] *= k.r;
				fc[1] *= k.g;
				fc[2] *= k.b;
				fc[3] *= k.f;
				fc[4] *= k.t;
				trans = fabs(fc[3]) + fabs(fc[4]);
			}
			r.r = col[0] * em.r + r.r * (fc[0] * fc[3] + fc[4]);
			r.g = col[1] * em.g + r.g * (fc[1] * fc[3] + fc[4]);
			r.b = col[2] * em.b + r.b * (fc[2] * fc[3] + fc[4]);
		}
	}
	return r;
}

/* ---- fog --------------------------------------------------------------------- */

/* POV-Ray's depth of a ray that hits nothing (BOUND_HUGE) */
#define FOG_MISS_DEPTH 2.0e10

/* POV-Ray's fog turbulence: the fog's width shrinks by the turbulence
 * at the segment's middle pm (world), less so the longer the segment. */
static double fog_turb_width(const struct rfog *f, vec3 pm, double width)
{
	struct noise_turb nt;
	nt.octaves = f->octaves;
	nt.omega = f->omega;
	nt.lambda = f->lambda;
	vec3 p = v3_mul(pm, f->turbulence);
	double k = exp(-width / f->distance);
	double tv = noise_turbulence(p, &nt, f->noise_gen) * f->turb_depth;
	return width * (1.0 - k * fmin(1.0, tv));
}

/* Transmittance of one fog along the segment (origin ro centred, unit
 * rd, length width) (POV-Ray 3.7 constant and ground fog). */
static double fog_att(const struct tctx *c, const struct rfog *f, vec3 ro, vec3 rd, double width)
{
	vec3 p1 = v3_add(ro, c->rf->origin);
	if (f->type == FOG_GROUND) {
		vec3 p2 = v3_madd(p1, rd, width);
		double y1 = v3_dot(p1, f->up), y2 = v3_dot(p2, f->up);
		double s = (y1 - f->offset) / f->alt, e = (y2 - f->offset) / f->alt, dens;
		/* the density 1/(1+h^2) above the offset, 1 below, averaged over
		 * the segment through its integral atan(h) */
		if (s <= 0) {
			dens = e <= 0 ? 1.0 : (atan(e) - s) / (e - s);
		} else if (e <= 0) {
			dens = (atan(s) - e) / (s - e);
		} else {
			double d = s - e;
			/* relative: the difference quotient loses all digits when the
			 * heights agree to the last few bits */
			if (fabs(d) > 1e-8 * fmax(1.0, fmax(fabs(s), fabs(e))))
				dens = (atan(s) - atan(e)) / d;
			else
				dens = 1.0 / (s * s + 1.0);
		}
		if (f->has_turb)
			width = fog_turb_width(f, v3_scale(v3_add(p1, p2), 0.5), width);
		return exp(-width * dens / f->distance);
	}
	if (f->has_turb)
		width = fog_turb_width(f, v3_madd(p1, rd, width / 2), width);
	return exp(-width / f->distance);
}

/* The fogs between the ray's origin and depth: their transmittance sa
 * (rgb) and, when sc_ is given, the colour they add (POV-Ray's
 * ComputeFog). */
static void fog_sum(const struct tctx *c, vec3 ro, vec3 rd, double depth, double sa[3], double *sc_)
{
	const struct rform *rf = c->rf;
	sa[0] = sa[1] = sa[2] = 1;
	if (sc_)
		sc_[0] = sc_[1] = sc_[2] = 0;
	for (size_t i = 0; i < rf->nfogs; i++) {
		const struct rfog *f = &rf->fogs[i];
		if (!(fabs(f->distance) > 1e-10))
			continue;
		double att = fog_att(c, f, ro, rd, depth);
		const struct colour k = f->colour;
		if (att < k.t)
			att = k.t;
		sa[0] *= att * ((1 - k.f) + k.f * k.r);
		sa[1] *= att * ((1 - k.f) + k.f * k.g);
		sa[2] *= att * ((1 - k.f) + k.f * k.b);
		if (sc_) {
			sc_[0] += (1 - att) * k.r;
			sc_[1] += (1 - att) * k.g;
			sc_[2] += (1 - att) * k.b;
		}
	}
}

/* The fogs' transmittance (rgb) between the ray's origin and depth. */
static void fog_transmit(const struct tctx *c, vec3 ro, vec3 rd, double depth, double sa[3])
{
	fog_sum(c, ro, rd, depth, sa, NULL);
}

/* The fogs' transmittance on the way from P to a light at distance dist
 * along L: only the stretches outside non-hollow objects count (POV-Ray
 * applies fog to hollow light rays only).  The crossings are walked with
 * shadow-ray intersections; an opaque crossing has already blacked the
 * light out, so only transparent objects are walked through. */
static void fog_light_path(struct tctx *c, vec3 P, vec3 L, double dist, double a[3])
{
	struct containers ct;
	vec3 o = P;
	double left = dist;
	trace_containers_at(c->rf, P, &ct);
	a[0] = a[1] = a[2] = 1;
	for (int k = 0; k < MAX_SHADOW_CROSSINGS && left > 0; k++) {
		struct hit h;
		bool hit = trace_intersect(c, o, L, 0, left, RT_SHADOW, &h);
		double seg = hit ? h.t : left, s[3];
		bool hollow = true;
		for (int i = 0; i < ct.n; i++)
			hollow = hollow && ct.hollow[i];
		if (hollow) {
			fog_transmit(c, o, L, seg, s);
			a[0] *= s[0];
			a[1] *= s[1];
			a[2] *= s[2];
		}
		if (!hit)
			return;
		int idx = cont_find(&ct, h.obj->ikey);
		if (idx >= 0) {
			for (int i = idx; i + 1 < ct.n; i++) {
				ct.key[i] = ct.key[i + 1];
				ct.ior[i] = ct.ior[i + 1];
				ct.hollow[i] = ct.hollow[i + 1];
			}
			ct.n--;
		} else if (ct.n < TRACE_MAX_CONT) {
			ct.key[ct.n] = h.obj->ikey;
			ct.ior[ct.n] = h.obj->interior->ior;
			ct.hollow[ct.n] = (h.obj->flags & OBJ_HOLLOW) != 0;
			ct.n++;
		}
		vec3 Q = v3_madd(o, L, h.t), ns, ng;
		shape_normals(&h, Q, &ns, &ng);
		vec3 target = v3_madd(P, L, dist);
		o = trace_offset(Q, ng, L, h.obj->mag, o, h.t, L);
		left = v3_dot(v3_sub(target, o), L);
	}
}

/* Fog between the ray's origin and depth (POV-Ray's ComputeFog). */
static void apply_fog(const struct tctx *c, vec3 ro, vec3 rd, double depth, struct col5 *col)
{
	double sa[3], sc_[3];
	fog_sum(c, ro, rd, depth, sa, sc_);
	col->r = sc_[0] + sa[0] * col->r;
	col->g = sc_[1] + sa[1] * col->g;
	col->b = sc_[2] + sa[2] * col->b;
	col->t *= grey(sa[0], sa[1], sa[2]);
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
		if (any) {
			/* opaque scene: any hit shadows, so first try the record
			 * that shadowed this light's last ray (the answer is the
			 * same, only found sooner) */
			const struct rprim **slot = c->occ_slot;
			double tm = tmax;
			if (slot && *slot && test_prim(c, *slot, o, L, 0, &tm, RT_SHADOW, &h)) {
				S.r = S.g = S.b = 0;
				return S;
			}
			if (!intersect(c, o, L, 0, tmax, RT_SHADOW, &h, true)) {
				return S;
			}
			if (slot)
				*slot = c->hit_prim;
			S.r = S.g = S.b = 0;
			return S;
		}
		if (!intersect(c, o, L, 0, tmax, RT_SHADOW, &h, false))
			return S;
		vec3 Q = v3_madd(o, L, h.t);
		vec3 ns, ng;
		shape_normals(&h, Q, &ns, &ng);
		bool back = v3_dot(ns, L) > 0;
		const struct rtex *tx = hit_texture(&h, back);
		if (tx->opaque) {
			S.r = S.g = S.b = 0;
			return S;
		}
		const struct interior *in = h.obj->interior;
		for (size_t i = 0; i < tx->n; i++) {
			struct colour pc = pig_eval(tx->layers[i].pig, Q);
			S.r *= pc.r * pc.f + pc.t;
			S.g *= pc.g * pc.f + pc.t;
			S.b *= pc.b * pc.f + pc.t;
			if (in->caustics != 0) {
				/* POV-Ray's fake caustics: the light through the
				 * surface grows with the (perturbed) normal's
				 * alignment with the shadow ray; POV-Ray stores
				 * interior caustics times 45 */
				vec3 Nc = back ? v3_neg(ns) : ns;
				if (tx->layers[i].nrm && c->quality >= 8)
					Nc = normal_perturb(tx->layers[i].nrm, Nc, Q);
				double kc = 1 + pow(fabs(v3_dot(Nc, L)), 45 * in->caustics);
				S.r *= kc;
				S.g *= kc;
				S.b *= kc;
			}
		}
		travelled += h.t;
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
	if (!sl->shadowless && c->quality >= 4 && (c->rf->features & FEAT_SHADOWS)) {
		struct col5 S;
		double cl[3] = { r, g, b };
		c->occ_slot = &c->occ[l - c->rf->lights];
		if (l->area && c->quality >= 5)
			S = area_shadow(c, l, Pofs, L, cl);
		else if (dist > 0)
			S = trace_shadow(c, Pofs, L, dist);
		else
			S = (struct col5){ 1, 1, 1, 0, 0 };
		c->occ_slot = NULL;
		if (fabs(S.r) < 1e-10 && fabs(S.g) < 1e-10 && fabs(S.b) < 1e-10)
			return;
		r *= S.r;
		g *= S.g;
		b *= S.b;
		if (c->rf->nfogs && sl->media_interaction && sl->media_attenuation && dist > 0) {
			/* fog on the way to the light (POV-Ray's ComputeShadowMedia) */
			double a[3];
			fog_light_path(c, Pofs, L, dist, a);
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

static struct col5 shade(struct tctx *c, const struct shade_in *si)
{
	const struct rform *rf = c->rf;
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
			if (!(fmin(1.0, fabs(grey(fl[0], fl[1], fl[2]))) > rf->adc_bailout))
				break;
		}
		return res;
	}
	/* the size of every secondary ray's origin offset from P */
	double ofs = offset_size(P, o->mag, si->ro, si->t, si->rd);
	/* lights (shared by the layers) */
	/* per-thread scratch: dead before this function recurses */
	struct light_at *la = c->lights;
	size_t nl = rf->nlights;
	bool dbl = (o->flags & OBJ_DOUBLE_ILLUMINATE) != 0;
	bool allow_back = dbl;
	for (size_t i = 0; i < tx->n; i++)
		if (tx->layers[i].fin->diffuse_back != 0)
			allow_back = true;
	/* a perturbed normal may face a light the surface turns away from:
	 * each layer decides with its own normal (POV-Ray; normals are on
	 * from quality 8) */
	bool bump = tx->has_normal && c->quality >= 8;
	if (bump)
		allow_back = true;
	for (size_t i = 0; i < nl; i++)
		light_at(c, &rf->lights[i], P, Nl, Ng, ofs, allow_back, &la[i]);

	double fil[3] = { 1, 1, 1 }, trans = 1;
	double refl[MAX_LAYERS][3];
	double rexp[MAX_LAYERS];
	double rwt[MAX_LAYERS];
	bool has_refl[MAX_LAYERS];
	size_t nlay = tx->n < MAX_LAYERS ? tx->n : MAX_LAYERS;
	double adc = rf->adc_bailout;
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
	/* each layer's shading normal (normal { }), the top one for refraction */
	vec3 Nref[MAX_LAYERS];
	vec3 Ntop = bump && tx->layers[0].nrm ? normal_perturb(tx->layers[0].nrm, Nl, P) : Nl;
	size_t l;
	for (l = 0; l < nlay && trans > adc; l++) {
		const struct finish *fin = tx->layers[l].fin;
		struct colour pc = pig_eval(tx->layers[l].pig, P);
		vec3 Nb = l == 0 ? Ntop : bump && tx->layers[l].nrm ? normal_perturb(tx->layers[l].nrm, Nl, P) : Nl;
		double cos_b = -v3_dot(D, Nb);
		Nref[l] = Nb;
		double att = rf->version >= 370 ? 1 - pc.f - pc.t
						: 1 - (pc.f * max3(pc.r, pc.g, pc.b) + pc.t);
		double E[3];
		E[0] = pc.r * (fin->ambient.r * rf->ambient_light.r + fin->emission.r) * att;
		E[1] = pc.g * (fin->ambient.g * rf->ambient_light.g + fin->emission.g) * att;
		E[2] = pc.b * (fin->ambient.b * rf->ambient_light.b + fin->emission.b) * att;
		double pcol[3] = { pc.r, pc.g, pc.b };
		for (size_t i = 0; i < nl; i++) {
			if (!la[i].on)
				continue;
			vec3 L = la[i].L;
			double Cl[3] = { la[i].r, la[i].g, la[i].b };
			double nd = v3_dot(Nb, L);
			double acc[3] = { 0, 0, 0 };
			/* behind the surface: diffuse_back only, unless double_illuminate */
			bool backside = (bump ? nd < 1e-10 : la[i].back) && !dbl;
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
				double lam[3] = { rf->irid_wavelength.x, rf->irid_wavelength.y,
						  rf->irid_wavelength.z };
				double path = fabs(nd) + fabs(v3_dot(Nb, D));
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
				double F = fresnel(nrel, cos_b);
				rv[0] = F * mx->r + (1 - F) * mn->r;
				rv[1] = F * mx->g + (1 - F) * mn->g;
				rv[2] = F * mx->b + (1 - F) * mn->b;
				rwt[l] = max3(rv[0], rv[1], rv[2]);
			} else {
				double fr = fin->reflect_falloff == 1 ? 1 - cos_b
								       : pow(1 - cos_b, fin->reflect_falloff);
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
				double F = metal_f(cos_b);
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
				nc.hollow[nc.n] = (o->flags & OBJ_HOLLOW) != 0;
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
				nc.hollow[i] = nc.hollow[i + 1];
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
			vec3 org = offset_by(P, Ng, D, ofs);
			T = trace_level(c, org, D, si->level, tw, si->type, &nc, &depth);
			traced = true;
		} else {
			/* a perturbed top normal may face away from the ray (POV-Ray) */
			double n = -v3_dot(D, Ntop);
			vec3 Nloc = n >= 0 ? Ntop : v3_neg(Ntop);
			n = fabs(n);
			double tau = 1 + eta * eta * (n * n - 1);
			if (tau < 0) {
				vec3 R = reflect_dir(D, Ntop, Nl);
				vec3 org = offset_by(P, Ng, R, ofs);
				c->rays_reflected++;
				struct col5 Rc = trace_level(c, org, R, si->level + 1, tw, RT_REFLECT,
							     si->cont, &depth);
				res.r += ac[0] * Rc.r;
				res.g += ac[1] * Rc.g;
				res.b += ac[2] * Rc.b;
				tir = true;
			} else {
				vec3 Tdir = v3_norm(v3_add(v3_scale(D, eta), v3_scale(Nloc, eta * n - sqrt(tau))));
				vec3 org = offset_by(P, Ng, Tdir, ofs);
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
			vec3 R = reflect_dir(D, Nref[i], Nl);
			vec3 org = offset_by(P, Ng, R, ofs);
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
	if (level > c->rf->max_trace_level || weight < c->rf->adc_bailout)
		return black;
	struct hit h;
	/* fog acts on rays travelling through the atmosphere: inside hollow
	 * objects only (POV-Ray's hollow ray) */
	bool fog = c->rf->nfogs > 0;
	for (int i = 0; fog && cont && i < cont->n; i++)
		fog = cont->hollow[i];
	if (!intersect(c, ro, rd, 0, INFINITY, type, &h, false)) {
		struct col5 r = sky(c, rd, type);
		if (fog)
			apply_fog(c, ro, rd, FOG_MISS_DEPTH, &r);
		return r;
	}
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
	struct col5 r = shade(c, &si);
	if (fog)
		apply_fog(c, ro, rd, h.t, &r);
	return r;
}

struct col5 trace_ray(struct tctx *c, vec3 ro, vec3 rd, int level, double weight,
		      enum ray_type type, const struct containers *cont, double *depth)
{
	double d;
	return trace_level(c, ro, rd, level, weight, type, cont, depth ? depth : &d);
}
