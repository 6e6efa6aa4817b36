/* trace.c - tracing rays through the render form: intersection with the
 * BVH and the unbounded objects, secondary-ray offsets, the interiors a
 * point is in, shadow rays (POVRAY_FACTS 4.x, 5.x, 7.x). */
#include "render/trace.h"

#include <stdlib.h>
#include <string.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "render/normal.h"
#include "render/photons.h"
#include "render/pigment.h"
#include "render/texture.h"
#include "util/arena.h"

void trace_ctx_init(struct tctx *c, const struct rform *rf, int quality, bool alpha)
{
	memset(c, 0, sizeof *c);
	c->rf = rf;
	c->quality = quality;
	c->alpha = alpha;
	c->max_level = rf->max_trace_level;
	c->adc = rf->adc_bailout;
	c->rad = NULL;
	c->rad_depth = 0;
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
	for (size_t i = 0; i < c->cs_nchunk; i++)
		free(c->cs_chunk[i]);
	free(c->cs_chunk);
	c->cs_chunk = NULL;
	c->cs_nchunk = c->cs_sp = 0;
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
	case RT_RADIOSITY: return (flags & OBJ_NO_RADIOSITY) != 0;
	default: return false;
	}
}

/* The nearest hit so far and the tie window around it.  Two surfaces that
 * coincide give hits whose difference is rounding, and which one rounding
 * puts first changes with the scene's scale: so a hit within the window of
 * the nearest one (its error bound, 16 eps of the magnitudes the two t
 * were computed from) is a tie, which the object first in the scene wins,
 * as at unit scale in POV-Ray (where the two t are equal).  The tests take
 * tlim = t + w as their limit. */
struct nearest {
	bool found;
	double t, w, tlim;
	double tmax;       /* the ray's own limit, which no hit passes */
	uint32_t rank;     /* the nearest hit's object's */
};

static inline void nearest_init(struct nearest *b, double tmax)
{
	b->found = false;
	b->t = b->tlim = b->tmax = tmax;
	b->w = 0;
	b->rank = UINT32_MAX;
}

/* Does a hit at t (t < tlim) on an object of rank rank replace the nearest
 * one?  Before the first hit w is 0 and t < t_max. */
static inline bool nearest_better(const struct nearest *b, double t, uint32_t rank)
{
	return t < b->t - b->w || rank < b->rank;
}

/* w: 16 eps of |t| + |ro|/|rd| + the object's magnitude / |rd| (1-norms) */
static inline void nearest_take(struct nearest *b, double t, double mag, uint32_t rank, vec3 ro,
				vec3 rd)
{
	double l1d = fabs(rd.x) + fabs(rd.y) + fabs(rd.z);
	double l1o = fabs(ro.x) + fabs(ro.y) + fabs(ro.z);
	b->found = true;
	b->t = t;
	b->rank = rank;
	b->w = 16 * DBL_EPSILON * (fabs(t) + (l1o + mag) / l1d);
	b->tlim = t + b->w < b->tmax ? t + b->w : b->tmax;
}

/* a compact sphere's magnitude: its robj's (lower_obj.c bounds_mag; fmax
 * inline, which differs from libm's only in the sign of a zero) */
static inline double cs_mag(const struct rprim *p)
{
	vec3 e = v3(p->r, p->r, p->r);
	return v3_fmax(0.0, v3_fmax(v3_maxabs(v3_sub(p->c, e)), v3_maxabs(v3_add(p->c, e))));
}

/* the magnitude of an inline record's object */
static inline double prim_mag(const struct rprim *p)
{
	return p->kind == RPRIM_CSPHERE ? cs_mag(p) : p->u.x.o->mag;
}

static bool test_obj(struct tctx *c, const struct robj *o, vec3 ro, vec3 rd, double tmin,
		     struct nearest *b, enum ray_type type, struct hit *h)
{
	if (skip_flags(o->flags, type))
		return false;
	c->tests_prim++;
	struct hit hh;
	if (shape_nearest(o, ro, rd, tmin, b->tlim, &hh) && nearest_better(b, hh.t, o->rank)) {
		if (o->kind >= SHAPE_UNION && (o->flags & OBJ_INVERSE))
			hh.flip = !hh.flip;
		*h = hh;
		c->hit_cs = NULL;
		nearest_take(b, hh.t, o->mag, o->rank, ro, rd);
		return true;
	}
	return false;
}

/* The hit an inline record test found: what shape_nearest reports (a
 * compact sphere's object is built once the nearest hit is known). */
static inline void prim_hit(struct tctx *c, struct hit *h, const struct rprim *p, double t)
{
	h->t = t;
	h->part = 0;
	h->u = h->v = 0;
	if (p->kind == RPRIM_CSPHERE) {
		h->obj = NULL;
		h->flip = false;
		c->hit_cs = p;
	} else {
		h->obj = p->u.x.o;
		h->flip = (p->u.x.flags & OBJ_INVERSE) != 0;
		c->hit_cs = NULL;
	}
}

/* One primitive record: plain spheres and planes are tested inline from
 * the record (shape.h's tests, the same bits shape_nearest gives), the
 * rest through their object. */
static inline bool test_prim(struct tctx *c, const struct rprim *p, vec3 ro, vec3 rd,
			     double tmin, struct nearest *b, enum ray_type type, struct hit *h)
{
	double t;
	if (p->kind == RPRIM_OBJ)
		return test_obj(c, p->u.x.o, ro, rd, tmin, b, type, h);
	if (p->kind != RPRIM_CSPHERE && skip_flags(p->u.x.flags, type))
		return false;
	c->tests_prim++;
	if (p->kind != RPRIM_PLANE) {
		if (!shape_sphere_nearest(p->c, p->r, ro, rd, tmin, b->tlim, &t))
			return false;
	} else if (!shape_plane_hit(p->c, p->r, ro, rd, tmin, b->tlim, &t)) {
		return false;
	}
	if (!nearest_better(b, t, p->rank))
		return false;
	prim_hit(c, h, p, t);
	nearest_take(b, t, prim_mag(p), p->rank, ro, rd);
	return true;
}

/* test_prim for a shadow ray through an opaque scene, where only whether
 * there is a hit counts (*h is not written): a mesh stops at the first
 * triangle it finds (render/bvh4.h), the rest as test_prim. */
static inline bool test_prim_any(struct tctx *c, const struct rprim *p, vec3 ro, vec3 rd,
				 double tmin, struct nearest *b, enum ray_type type, struct hit *h)
{
	if (p->kind != RPRIM_OBJ || p->u.x.o->kind != SHAPE_MESH)
		return test_prim(c, p, ro, rd, tmin, b, type, h);
	if (skip_flags(p->u.x.o->flags, type))
		return false;
	c->tests_prim++;
	return shape_mesh_any(p->u.x.o, ro, rd, tmin, b->tlim);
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
	struct nearest nb;
	nearest_init(&nb, tmax);
	c->hit_cs = NULL;
	for (size_t i = 0; i < rf->nunbounded; i++) {
		const struct rprim *p = &rf->uprim[i];
		if (p->kind == RPRIM_PLANE) {
			/* the common unbounded object, here rather than in a call */
			double t;
			if (skip_flags(p->u.x.flags, type))
				continue;
			c->tests_prim++;
			if (!shape_plane_hit(p->c, p->r, ro, rd, tmin, nb.tlim, &t) ||
			    !nearest_better(&nb, t, p->rank))
				continue;
			prim_hit(c, h, p, t);
			if (any) {
				c->hit_prim = p;
				return true;
			}
			nearest_take(&nb, t, p->u.x.o->mag, p->rank, ro, rd);
		} else if (any ? test_prim_any(c, p, ro, rd, tmin, &nb, type, h)
			       : test_prim(c, p, ro, rd, tmin, &nb, type, h)) {
			if (any) {
				c->hit_prim = &rf->uprim[i];
				return true;
			}
		}
	}
	const struct bvh *b = &rf->bvh;
	if (b->nnodes == 0)
		return nb.found;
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
	if (!node_slab(&nr, &nodes[0], tmin, nb.tlim, &tn0))
		sp = -1;
	while (sp >= 0) {
		const struct bvh_node *nd = &nodes[cur];
		if (nd->count > 0) {
			const struct rprim *p = &prim[nd->off], *pe = p + nd->count;
			for (; p < pe; p++) {
				if (p->kind == RPRIM_CSPHERE || p->kind == RPRIM_SPHERE) {
					/* the common leaf, here rather than in a call (a
					 * compact sphere has no flag that skips a ray) */
					double t;
					if (p->kind == RPRIM_SPHERE && skip_flags(p->u.x.flags, type))
						continue;
					nprim++;
					if (!shape_sphere_nearest(p->c, p->r, ro, rd, tmin, nb.tlim, &t) ||
					    !nearest_better(&nb, t, p->rank))
						continue;
					prim_hit(c, h, p, t);
					if (!any) {
						nearest_take(&nb, t, prim_mag(p), p->rank, ro, rd);
						continue;
					}
				} else if (any ? !test_prim_any(c, p, ro, rd, tmin, &nb, type, h)
					       : !test_prim(c, p, ro, rd, tmin, &nb, type, h)) {
					continue;
				}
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
			bool h1 = node_slab(&nr, &nodes[n1], tmin, nb.tlim, &t1);
			bool h2 = node_slab(&nr, &nodes[n2], tmin, nb.tlim, &t2);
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
			if (stn[sp] <= nb.tlim) {
				cur = stack[sp];
				break;
			}
		}
	}
	c->tests_node += ntests;
	c->tests_prim += nprim;
	return nb.found;
}

const struct robj *trace_cs_obj(const struct rform *rf, const struct rprim *p, struct rcs_mat *m)
{
	const struct rcs_class *k = &rf->cs_cls[p->cls];
	struct robj *o = &m->o;
	memcpy(o, &k->o, offsetof(struct robj, g));
	o->g.sphere.c = p->c;
	o->g.sphere.r = p->r;
	vec3 e = v3(p->r, p->r, p->r);
	o->lo = v3_sub(p->c, e);
	o->hi = v3_add(p->c, e);
	o->mag = cs_mag(p);
	o->rank = p->rank;
	o->ikey = p; /* its own object, as lowering's scene object */
	m->t = k->tex;
	m->t.layers = &m->t.one;
	m->t.one.pig = &m->p;
	m->p.kind = PAT_SOLID;
	m->p.colour = (struct colour){ p->u.rgb[0], p->u.rgb[1], p->u.rgb[2], 0, 0 };
	o->tex = &m->t;
	return o;
}

/* a slot of c's stack of compact sphere objects */
static struct rcs_mat *cs_push(struct tctx *c)
{
	size_t k = c->cs_sp / TRACE_CS_CHUNK;
	if (k == c->cs_nchunk) {
		c->cs_chunk = xrealloc(c->cs_chunk, (k + 1) * sizeof *c->cs_chunk);
		c->cs_chunk[k] = xmalloc(TRACE_CS_CHUNK * sizeof **c->cs_chunk);
		c->cs_nchunk++;
	}
	return &c->cs_chunk[k][c->cs_sp++ % TRACE_CS_CHUNK];
}

bool trace_intersect(struct tctx *c, vec3 ro, vec3 rd, double tmin, double tmax,
		     enum ray_type type, struct hit *h)
{
	bool r = intersect(c, ro, rd, tmin, tmax, type, h, false);
	if (r && c->hit_cs)
		h->obj = trace_cs_obj(c->rf, c->hit_cs, &c->cs_one);
	return r;
}

bool trace_intersect_kept(struct tctx *c, vec3 ro, vec3 rd, double tmin, double tmax,
			  enum ray_type type, struct hit *h)
{
	bool r = intersect(c, ro, rd, tmin, tmax, type, h, false);
	if (r && c->hit_cs)
		h->obj = trace_cs_obj(c->rf, c->hit_cs, cs_push(c));
	return r;
}

vec3 trace_offset(vec3 P, vec3 ng, vec3 dir, double mag, vec3 ro, double t, vec3 rd)
{
	return offset_by(P, ng, dir, offset_size(P, mag, ro, t, rd));
}

/* ---- containers ------------------------------------------------------------ */

static void cont_add(struct containers *out, const struct robj *o, const struct robj *l, const void *key)
{
	out->key[out->n] = key;
	out->ior[out->n] = l->interior->ior;
	out->hollow[out->n] = ((o->flags | l->flags) & OBJ_HOLLOW) != 0;
	out->in[out->n] = l->interior;
	out->disp[out->n] = l->interior->dispersion;
	out->dsamp[out->n] = l->interior->dispersion_samples;
	out->n++;
}

/* The compact spheres containing P (shape_inside's test), the first
 * TRACE_MAX_CONT in scene order: how many. */
static int cs_containing(const struct rform *rf, vec3 P, const struct rprim **cs)
{
	int n = 0;
	for (size_t i = 0; rf->ncs && i < rf->bvh.nitems; i++) {
		const struct rprim *p = &rf->prim[i];
		if (p->kind != RPRIM_CSPHERE)
			continue;
		vec3 f = v3_sub(P, p->c);
		if (!(v3_dot(f, f) < p->r * p->r))
			continue;
		int k = n < TRACE_MAX_CONT ? n++ : TRACE_MAX_CONT;
		if (k == TRACE_MAX_CONT && p->rank > cs[TRACE_MAX_CONT - 1]->rank)
			continue;
		if (k == TRACE_MAX_CONT)
			k--;
		for (; k > 0 && cs[k - 1]->rank > p->rank; k--)
			cs[k] = cs[k - 1];
		cs[k] = p;
	}
	return n;
}

void trace_containers_at(const struct rform *rf, vec3 P, struct containers *out)
{
	out->n = 0;
	const struct rprim *cs[TRACE_MAX_CONT];
	int ncs = cs_containing(rf, P, cs), j = 0;
	for (size_t i = 0; i <= rf->nobj && out->n < TRACE_MAX_CONT; i++) {
		const struct robj *o = i < rf->nobj ? rf->obj[i] : NULL;
		/* the compact spheres before it in the scene (a bounded
		 * object's rank is rf->ntop past its place) */
		uint32_t seq = !o ? UINT32_MAX : o->bounded ? (uint32_t)(o->rank - rf->ntop) : o->rank;
		for (; j < ncs && cs[j]->rank - rf->ntop < seq && out->n < TRACE_MAX_CONT; j++) {
			const struct robj *k = &rf->cs_cls[cs[j]->cls].o;
			cont_add(out, k, k, cs[j]);
		}
		if (!o || out->n == TRACE_MAX_CONT)
			break;
		if (o->kind == SHAPE_TRIANGLE ||
		    o->kind == SHAPE_SMOOTH_TRIANGLE || o->kind == SHAPE_POLYGON || o->kind == SHAPE_DISC)
			continue;
		if (shape_inside(o, P)) {
			/* the interior of a CSG: its first leaf's */
			const struct robj *l = o;
			while (l->kind >= SHAPE_UNION && l->g.csg.n > 0)
				l = l->g.csg.child[0];
			cont_add(out, o, l, l->ikey);
		}
	}
}

/* ---- shadows ---------------------------------------------------------------- */

static double fade_factor(const struct interior *in, double depth)
{
	return 1.0 / (1.0 + pow(depth / in->fade_distance, in->fade_power));
}

/* per-channel fade: fc + (1 - fc) * f, or the exponential form */
void trace_fade_rgb(const struct interior *in, double depth, double out[3])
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

/* what the layers of the plain texture tx let through at Q onto S */
static TEX_PLAIN_INLINE void shadow_layers(const struct tctx *c, const struct rtex *tx, const struct interior *in,
					   vec3 Q, vec3 Nf, vec3 L, const struct pat_isect *hx, struct col5 *S)
{
	for (size_t i = 0; i < tx->n; i++) {
		struct colour pc = pig_eval_x(tx->layers[i].pig, Q, hx);
		S->r *= pc.r * pc.f + pc.t;
		S->g *= pc.g * pc.f + pc.t;
		S->b *= pc.b * pc.f + pc.t;
		if (in->caustics != 0) {
			/* POV-Ray's fake caustics: the light through the
			 * surface grows with the (perturbed) normal's
			 * alignment with the shadow ray; POV-Ray stores
			 * interior caustics times 45 */
			vec3 Nc = Nf;
			if (tx->layers[i].nrm && c->quality >= 8)
				Nc = normal_perturb(tx->layers[i].nrm, Nc, Q);
			double kc = 1 + pow(fabs(v3_dot(Nc, L)), 45 * in->caustics);
			S->r *= kc;
			S->g *= kc;
			S->b *= kc;
		}
	}
}

/* a patterned texture: its plain textures' filters, weighted
 * (render/texture.h) */
static TEX_COLD struct col5 shadow_patterned(const struct tctx *c, const struct rtex *tx, const struct interior *in,
					     vec3 Q, vec3 Nf, vec3 L, const struct pat_isect *hx)
{
	struct tex_leaf lv[TEX_MAX_LEAVES];
	size_t nl = tex_leaves(tx, Q, hx, lv);
	struct col5 W = { 0, 0, 0, 0, 0 };
	for (size_t i = 0; i < nl; i++) {
		struct col5 F = { 1, 1, 1, 0, 0 };
		shadow_layers(c, lv[i].tx, in, lv[i].Q, Nf, L, hx, &F);
		W.r += lv[i].w * F.r;
		W.g += lv[i].w * F.g;
		W.b += lv[i].w * F.b;
	}
	return W;
}

/* optics: the interiors a shadow ray is inside, by their keys */
#define SHADOW_IN_MAX (TRACE_MAX_CONT + 16)
struct shadow_in {
	int n;
	const void *key[SHADOW_IN_MAX];
};

static void shadow_in_init(struct shadow_in *l, const struct containers *from)
{
	l->n = 0;
	for (int i = 0; from && i < from->n; i++)
		l->key[l->n++] = from->key[i];
}

/* the ray crosses a surface of the object whose interior is key: true when
 * it was inside (and leaves), else it enters */
static bool shadow_in_cross(struct shadow_in *l, const void *key)
{
	for (int i = l->n - 1; i >= 0; i--)
		if (l->key[i] == key) {
			for (int j = i; j + 1 < l->n; j++)
				l->key[j] = l->key[j + 1];
			l->n--;
			return true;
		}
	if (l->n < SHADOW_IN_MAX)
		l->key[l->n++] = key;
	return false;
}

static struct col5 shadow_ray(struct tctx *c, vec3 P, vec3 L, double dist);

struct col5 trace_shadow(struct tctx *c, vec3 P, vec3 L, double dist)
{
	size_t mark = c->cs_sp;
	struct col5 S = shadow_ray(c, P, L, dist);
	c->cs_sp = mark;
	return S;
}

static struct col5 shadow_ray(struct tctx *c, vec3 P, vec3 L, double dist)
{
	struct col5 S = { 1, 1, 1, 0, 0 };
	c->rays_shadow++;
	bool any = !(c->rf->features & FEAT_TRANSPARENCY);
	vec3 target = v3_madd(P, L, dist);
	double tmax = dist * (1 - 1e-9);
	vec3 o = P;
	/* the interiors this shadow ray is inside (POV-Ray's list: first the
	 * arriving ray's, then each surface crossed adds its object or takes
	 * it away), and where it crossed the last surface */
	struct shadow_in in_list;
	shadow_in_init(&in_list, c->shadow_cont);
	double travelled = 0, last = 0;
	for (int k = 0; k < MAX_SHADOW_CROSSINGS; k++) {
		struct hit h;
		if (any) {
			/* opaque scene: any hit shadows, so first try the record
			 * that shadowed this light's last ray (the answer is the
			 * same, only found sooner) */
			const struct rprim **slot = c->occ_slot;
			struct nearest tm;
			nearest_init(&tm, tmax);
			/* not a mesh: a ray it misses would search it twice */
			if (slot && *slot && !((*slot)->kind == RPRIM_OBJ && (*slot)->u.x.o->kind == SHAPE_MESH) &&
			    test_prim_any(c, *slot, o, L, 0, &tm, RT_SHADOW, &h)) {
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
		if (!trace_intersect_kept(c, o, L, 0, tmax, RT_SHADOW, &h))
			return S;
		vec3 Q = v3_madd(o, L, h.t);
		vec3 ns, ng;
		shape_normals(&h, Q, &ns, &ng);
		bool back = v3_dot(ns, L) > 0;
		const struct rtex *tx = hit_texture(&h, back);
		if (tx->opaque || (c->ph_collect && photons_block_shadow(h.obj->flags, c->ph_light))) {
			S.r = S.g = S.b = 0;
			return S;
		}
		const struct interior *in = h.obj->interior;
		struct pat_isect hx = { Q, back ? v3_neg(ns) : ns, L, &h, c->rf->origin };
		if (tx->pat) {
			struct col5 W = shadow_patterned(c, tx, in, Q, hx.N, L, &hx);
			S.r *= W.r;
			S.g *= W.g;
			S.b *= W.b;
		} else {
			shadow_layers(c, tx, in, Q, hx.N, L, &hx, &S);
		}
		travelled += h.t;
		/* inside the object hit: its fade over the segment since the
		 * last surface crossed (POV-Ray's ComputeShadowTexture) */
		if (shadow_in_cross(&in_list, h.obj->ikey) && in->fade_power > 0 && in->fade_distance != 0) {
			double f[3];
			trace_fade_rgb(in, travelled - last, f);
			S.r *= f[0];
			S.g *= f[1];
			S.b *= f[2];
		}
		last = travelled;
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

/* where the stack is now (it grows down) */
static inline const void *trace_stack_here(void)
{
#if defined(__GNUC__)
	return __builtin_frame_address(0);
#else
	char here;
	const char *volatile p = &here;
	return p;
#endif
}

/* what the atmosphere does to a ray's colour: rainbows, then fog (POV-Ray's
 * order) */
static void atmosphere(struct tctx *c, vec3 ro, vec3 rd, double depth, struct col5 *r)
{
	if (c->rf->nrainbows)
		trace_apply_rainbows(c, rd, depth, r);
	if (c->rf->atmos)
		trace_apply_media(c, ro, rd, depth, NULL, r);
	if (c->rf->nfogs)
		trace_apply_fog(c, ro, rd, depth, r);
}

struct col5 trace_level(struct tctx *c, vec3 ro, vec3 rd, int level, double weight,
			enum ray_type type, const struct containers *cont, double *depth)
{
	struct col5 black = { 0, 0, 0, 0, 0 };
	*depth = INFINITY;
	if (level > c->max_level || weight < c->adc)
		return black;
	if ((uintptr_t)trace_stack_here() < c->stack_floor) {
		c->stack_cuts++; /* reported after the render (render_stats) */
		return black;
	}
	struct hit h;
	/* fog acts on rays travelling through the atmosphere: inside hollow
	 * objects only (POV-Ray's hollow ray) */
	bool fog = c->rf->nfogs > 0 || c->rf->nrainbows > 0 || c->rf->atmos;
	for (int i = 0; fog && cont && i < cont->n; i++)
		fog = cont->hollow[i];
	size_t mark = c->cs_sp;
	if (!trace_intersect_kept(c, ro, rd, 0, INFINITY, type, &h)) {
		struct col5 r = trace_sky(c, rd, type);
		if (fog)
			atmosphere(c, ro, rd, c->rf->fog_miss_depth, &r);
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
	struct col5 r = trace_shade(c, &si);
	if (c->rf->has_media && cont)
		trace_apply_media(c, ro, rd, h.t, cont, &r);
	if (fog)
		atmosphere(c, ro, rd, h.t, &r);
	c->cs_sp = mark;
	return r;
}

struct col5 trace_ray(struct tctx *c, vec3 ro, vec3 rd, int level, double weight,
		      enum ray_type type, const struct containers *cont, double *depth)
{
	double d;
	return trace_level(c, ro, rd, level, weight, type, cont, depth ? depth : &d);
}

