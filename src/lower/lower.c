/* lower.c - scene graph -> render form (strahl/lower.h, lower/rform.h). */
#include "strahl/lower.h"

#include <omp.h>

#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "lower/bounds.h"
#include "lower/rform.h"
#include "util/arena.h"

/* const view of a matrix (C99 does not convert double[4][3] implicitly) */
#define CM(m) ((const double(*)[3])(m))

struct lslot {
	const void *key;
	void *val;
};

struct lctx {
	struct rform *rf;
	const struct scene *sc;
	struct arena *a;
	/* pointer -> lowered texture, open addressing; key and value side by
	 * side, one cache line per probe */
	size_t cap, used;
	struct lslot *slots;
	struct rtex *black; /* for objects with no texture at all */
	int threads;        /* for the BVH builds */
	int noise_gen;      /* the scene's noise generator */
};

/* The scene's noise generator: global_settings noise_generator, else
 * POV-Ray's default (2; 1 for language versions before 3.5). */
static int noise_scene_generator(const struct scene *sc)
{
	if (sc->noise_generator >= 1 && sc->noise_generator <= 3)
		return sc->noise_generator;
	return sc->version < 350 ? 1 : 2;
}

static void *lalloc(struct lctx *L, size_t n) { return arena_alloc(L->a, n); }

static size_t hptr(const void *p, size_t cap)
{
	uintptr_t x = (uintptr_t)p;
	/* the high half of the product: every key bit reaches it (the low
	 * bits, used before, clustered arena pointers) */
	x = (x >> 4) * 0x9E3779B97F4A7C15ull;
	return (size_t)(x >> 32 ^ x >> 48) & (cap - 1);
}

static void *map_get(struct lctx *L, const void *k)
{
	if (L->cap == 0)
		return NULL;
	for (size_t i = hptr(k, L->cap);; i = (i + 1) & (L->cap - 1)) {
		if (L->slots[i].key == NULL)
			return NULL;
		if (L->slots[i].key == k)
			return L->slots[i].val;
	}
}

static void map_put(struct lctx *L, const void *k, void *v)
{
	if (2 * (L->used + 1) > L->cap) {
		size_t oc = L->cap, nc = oc ? oc * 2 : 64;
		struct lslot *os = L->slots;
		L->slots = xcalloc(nc, sizeof *L->slots);
		L->cap = nc;
		L->used = 0;
		for (size_t i = 0; i < oc; i++)
			if (os[i].key)
				map_put(L, os[i].key, os[i].val);
		free(os);
	}
	size_t i = hptr(k, L->cap);
	while (L->slots[i].key != NULL && L->slots[i].key != k)
		i = (i + 1) & (L->cap - 1);
	if (L->slots[i].key == NULL)
		L->used++;
	L->slots[i].key = k;
	L->slots[i].val = v;
}

/* ---- transforms -------------------------------------------------------- */

/* obj -> centred world matrix */
static void centred(const struct xform *t, vec3 origin, double m[4][3])
{
	if (t)
		memcpy(m, t->m, sizeof(double[4][3]));
	else {
		memset(m, 0, sizeof(double[4][3]));
		m[0][0] = m[1][1] = m[2][2] = 1;
	}
	m[3][0] -= origin.x;
	m[3][1] -= origin.y;
	m[3][2] -= origin.z;
}

static bool lin_identity(double m[4][3])
{
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			if (m[i][j] != (i == j ? 1.0 : 0.0))
				return false;
	return true;
}

static bool lin_diagonal(double m[4][3])
{
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			if (i != j && m[i][j] != 0.0)
				return false;
	return true;
}

/* Linear part = s * orthonormal (to rounding)?  Sets *s. */
static bool lin_similarity(double m[4][3], double *s)
{
	double n[3], tol = 64 * DBL_EPSILON;
	for (int i = 0; i < 3; i++)
		n[i] = m[i][0] * m[i][0] + m[i][1] * m[i][1] + m[i][2] * m[i][2];
	double s2 = (n[0] + n[1] + n[2]) / 3;
	if (!(s2 > 0))
		return false;
	for (int i = 0; i < 3; i++)
		if (fabs(n[i] - s2) > tol * s2)
			return false;
	for (int i = 0; i < 3; i++)
		for (int j = i + 1; j < 3; j++) {
			double d = m[i][0] * m[j][0] + m[i][1] * m[j][1] + m[i][2] * m[j][2];
			if (fabs(d) > tol * s2)
				return false;
		}
	*s = sqrt(s2);
	return true;
}

/* affine_inverse on the linear part scaled by a power of two near its
 * largest entry (exact), so that the determinant neither overflows nor
 * underflows for scenes scaled by 1e+-100 and beyond (det ~ scale^3). */
static bool lower_inverse(double out[4][3], double m[4][3])
{
	double mx = 0;
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			mx = fmax(mx, fabs(m[i][j]));
	if (!(mx > 0) || !isfinite(mx))
		return affine_inverse(out, m);
	int e;
	frexp(mx, &e);
	double a[4][3], r[4][3];
	memset(a, 0, sizeof a);
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			a[i][j] = ldexp(m[i][j], -e);
	if (!affine_inverse(r, a))
		return false;
	/* (2^e A)^-1 = 2^-e A^-1 */
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			out[i][j] = ldexp(r[i][j], -e);
	for (int j = 0; j < 3; j++)
		out[3][j] = -(m[3][0] * out[0][j] + m[3][1] * out[1][j] + m[3][2] * out[2][j]);
	return true;
}

/* Set the matrix and inverse of o (XK_MATRIX): fast inverse when rigid. */
static void set_matrix(struct robj *o, double m[4][3])
{
	double s;
	o->xk = XK_MATRIX;
	memcpy(o->xf.m, m, sizeof(double[4][3]));
	if (lin_similarity(m, &s) && fabs(s - 1) <= 64 * DBL_EPSILON) {
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 3; j++)
				o->xf.inv[i][j] = m[j][i];
		for (int j = 0; j < 3; j++)
			o->xf.inv[3][j] = -(m[3][0] * m[j][0] + m[3][1] * m[j][1] + m[3][2] * m[j][2]);
	} else if (!lower_inverse(o->xf.inv, m)) {
		memset(o->xf.inv, 0, sizeof o->xf.inv);
		o->xf.inv[0][0] = o->xf.inv[1][1] = o->xf.inv[2][2] = 1;
	}
}

/* ---- pigments and textures ---------------------------------------------- */

static const struct colour C_BLACK = { 0, 0, 0, 0, 0 };

static bool colour_opaque(struct colour c) { return c.f == 0 && c.t == 0; }

/* ---- default colour maps (POV-Ray's pigment.cpp defaults) ------------------ */

#define E(v, r, g, b) { v, { r, g, b, 0, 0 }, NULL }
static const struct rmap_entry MAP_GREY[] = { E(0, 0, 0, 0), E(1, 1, 1, 1) };
static const struct rmap_entry MAP_RADIAL[] = {
	E(0.0, 0, 1, 1), E(0.333, 1, 1, 0), E(0.666, 1, 0, 1), E(1.0, 0, 1, 1),
};
static const struct rmap_entry MAP_BOZO[] = {
	E(0.4, 1, 1, 1), E(0.4, 0, 1, 0), E(0.6, 0, 1, 0),
	E(0.6, 0, 0, 1), E(0.8, 0, 0, 1), E(0.8, 1, 0, 0),
};
static const struct rmap_entry MAP_WOOD[] = { E(0.6, 0.666, 0.312, 0.2), E(0.6, 0.4, 0.1333, 0.066) };
static const struct rmap_entry MAP_MARBLE[] = {
	E(0.0, 0.9, 0.8, 0.8), E(0.9, 0.9, 0.08, 0.08), E(0.9, 0, 0, 0),
};
static const struct rmap_entry MAP_AGATE[] = {
	E(0.0, 1.0, 1.0, 1.0), E(0.5, 0.95, 0.75, 0.5), E(0.5, 0.9, 0.7, 0.5),
	E(0.6, 0.9, 0.7, 0.4), E(0.6, 1.0, 0.7, 0.4), E(1.0, 0.6, 0.3, 0.0),
};
#undef E

/* POV-Ray's colour map for a pattern written without one; *n receives the
 * number of entries.  checker and hexagon: the scene's list colours
 * (scene_list_colours), values 0, 1 (, 2). */
static struct rmap_entry *default_map(struct lctx *L, enum pattern_kind kind, size_t *n)
{
	if (kind == PAT_CHECKER || kind == PAT_HEXAGON) {
		*n = kind == PAT_CHECKER ? 2 : 3;
		struct rmap_entry *m = lalloc(L, *n * sizeof *m);
		for (size_t i = 0; i < *n; i++) {
			m[i].value = (double)i;
			m[i].colour = scene_list_colours[i];
		}
		return m;
	}
#define RET(m) do { *n = sizeof m / sizeof m[0]; return (struct rmap_entry *)m; } while (0)
	switch (kind) {
	case PAT_RADIAL: RET(MAP_RADIAL);
	case PAT_BOZO: RET(MAP_BOZO);
	case PAT_WOOD: RET(MAP_WOOD);
	case PAT_MARBLE: RET(MAP_MARBLE);
	case PAT_AGATE: RET(MAP_AGATE);
	default: RET(MAP_GREY);
	}
#undef RET
}

static struct rpig *lower_pig(struct lctx *L, const struct pigment *p, bool *opaque);

static struct rpig *lower_pig(struct lctx *L, const struct pigment *p, bool *opaque)
{
	if (!p || p->kind == PAT_SOLID) {
		/* kind and colour are all pig_eval reads of a solid pigment */
		struct rpig *r = lalloc(L, RPIG_SIZE_SOLID);
		r->kind = PAT_SOLID;
		r->colour = p ? p->colour : C_BLACK;
		if (p && !colour_opaque(p->colour))
			*opaque = false;
		return r;
	}
	struct rpig *r = lalloc(L, sizeof *r);
	r->kind = p->kind;
	r->colour = p->colour;
	r->vector = p->vector;
	r->frequency = p->frequency;
	r->phase = p->phase;
	r->wave = p->wave;
	r->exponent = p->wave_exponent;
	r->has_turb = p->has_turb;
	r->turbulence = p->turbulence;
	r->octaves = p->octaves;
	r->omega = p->omega;
	r->lambda = p->lambda;
	r->agate_turb = p->agate_turb;
	r->arms = p->arms;
	r->crackle_form = p->crackle_form;
	r->crackle_metric = p->crackle_metric;
	r->crackle_offset = p->crackle_offset;
	r->crackle_solid = p->crackle_solid;
	r->noise_gen = p->noise_generator ? p->noise_generator : L->noise_gen;
	vec3 org = L->rf->origin;
	if (p->trans || org.x != 0 || org.y != 0 || org.z != 0) {
		double m[4][3];
		/* pattern -> centred world, inverted */
		centred(p->trans, org, m);
		r->has_xf = true;
		if (!lower_inverse(r->inv, m)) {
			memset(r->inv, 0, sizeof r->inv);
			r->inv[0][0] = r->inv[1][1] = r->inv[2][2] = 1;
		}
	}
	if (p->kind == PAT_SOLID) {
		if (!colour_opaque(p->colour))
			*opaque = false;
		return r;
	}
	if (p->map && p->map->n > 0) {
		r->nmap = p->map->n;
		r->map = lalloc(L, r->nmap * sizeof *r->map);
		for (size_t i = 0; i < r->nmap; i++) {
			r->map[i].value = p->map->e[i].value;
			r->map[i].colour = p->map->e[i].colour;
			if (p->map->e[i].pigment)
				r->map[i].pig = lower_pig(L, p->map->e[i].pigment, opaque);
			else if (!colour_opaque(p->map->e[i].colour))
				*opaque = false;
		}
	} else {
		/* POV-Ray's default map for the pattern (static entries) */
		r->map = default_map(L, p->kind, &r->nmap);
	}
	L->rf->features |= FEAT_PATTERNS;
	return r;
}

static const struct rnormal *lower_normal(struct lctx *L, const struct normal *n);

static const struct rnormal *lower_normal(struct lctx *L, const struct normal *n)
{
	struct rnormal *r = lalloc(L, sizeof *r);
	bool dummy = true;
	r->kind = n->kind;
	r->amount = n->amount;
	r->delta = n->accuracy;
	r->no_bump_scale = n->no_bump_scale;
	r->nslope = n->nslope;
	r->control0 = n->control0;
	r->control1 = n->control1;
	r->nwaves = L->sc->number_of_waves > 0 ? L->sc->number_of_waves : NORMAL_NWAVES;
	if (r->nwaves > NORMAL_MAX_WAVES)
		r->nwaves = NORMAL_MAX_WAVES;
	r->slope = n->slope;
	struct rpig *pat = lower_pig(L, &n->pat, &dummy);
	r->pat = pat;
	if (n->kind == NRM_PATTERN) {
		struct rpig *raw = lalloc(L, sizeof *raw);
		*raw = *pat;
		raw->has_xf = false;
		/* the warp happens once, at the centre point; marble and wood
		 * keep turbulence inside their own formula */
		if (raw->kind != PAT_MARBLE && raw->kind != PAT_WOOD)
			raw->turbulence = v3(0, 0, 0);
		r->raw = raw;
	}
	if (n->pat.trans) {
		r->has_lin = true;
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 3; j++)
				r->lin[i][j] = n->pat.trans->m[i][j];
	}
	if (n->nmap) {
		/* the entries live in this normal's space, not the centred
		 * world: lower them without the camera shift */
		vec3 org = L->rf->origin;
		L->rf->origin = v3(0, 0, 0);
		r->nmap = n->nmap;
		r->map = lalloc(L, n->nmap * sizeof *r->map);
		for (size_t i = 0; i < n->nmap; i++) {
			r->map[i].value = n->map[i].value;
			r->map[i].n = lower_normal(L, n->map[i].normal);
		}
		L->rf->origin = org;
	}
	return r;
}

static const struct rtex *lower_tex(struct lctx *L, const struct texture *t)
{
	struct rtex *r = t ? map_get(L, t) : L->black;
	if (r)
		return r;
	r = lalloc(L, sizeof *r);
	r->opaque = true;
	if (!t || t->nlayers == 0) {
		struct finish *f = lalloc(L, sizeof *f);
		*f = finish_default();
		r->n = 1;
		r->layers = &r->one;
		r->layers[0].pig = lower_pig(L, NULL, &r->opaque);
		r->layers[0].fin = f;
	} else {
		r->n = t->nlayers;
		r->layers = r->n == 1 ? &r->one : lalloc(L, r->n * sizeof *r->layers);
		for (size_t i = 0; i < r->n; i++) {
			r->layers[i].pig = lower_pig(L, t->layers[i].pigment, &r->opaque);
			if (t->layers[i].normal) {
				r->layers[i].nrm = lower_normal(L, t->layers[i].normal);
				r->has_normal = true;
			}
			if (t->layers[i].finish) {
				r->layers[i].fin = t->layers[i].finish;
			} else {
				struct finish *f = lalloc(L, sizeof *f);
				*f = finish_default();
				r->layers[i].fin = f;
			}
			const struct finish *f = r->layers[i].fin;
			if (f->phong > 0 || f->specular > 0)
				L->rf->features |= FEAT_HIGHLIGHTS;
			if (f->reflect_max.r != 0 || f->reflect_max.g != 0 || f->reflect_max.b != 0 ||
			    f->reflect_min.r != 0 || f->reflect_min.g != 0 || f->reflect_min.b != 0)
				L->rf->features |= FEAT_REFLECTION;
		}
	}
	if (!r->opaque)
		L->rf->features |= FEAT_TRANSPARENCY;
	if (t)
		map_put(L, t, r);
	else
		L->black = r;
	return r;
}

/* ---- objects ------------------------------------------------------------ */

static void bounds_from_obj_box(struct robj *o, vec3 lo, vec3 hi)
{
	if (o->xk == XK_NONE) {
		o->lo = lo;
		o->hi = hi;
	} else if (o->xk == XK_TRANSLATE) {
		o->lo = v3_add(lo, o->off);
		o->hi = v3_add(hi, o->off);
	} else {
		vec3 mn = v3(INFINITY, INFINITY, INFINITY), mx = v3(-INFINITY, -INFINITY, -INFINITY);
		for (int k = 0; k < 8; k++) {
			vec3 c = v3(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z);
			vec3 p = xf_point(CM(o->xf.m), c);
			mn = v3_min(mn, p);
			mx = v3_max(mx, p);
		}
		o->lo = mn;
		o->hi = mx;
	}
	o->bounded = true;
}

static void pts_bounds(const vec3 *p, size_t n, vec3 *lo, vec3 *hi)
{
	*lo = v3(INFINITY, INFINITY, INFINITY);
	*hi = v3(-INFINITY, -INFINITY, -INFINITY);
	for (size_t i = 0; i < n; i++) {
		*lo = v3_min(*lo, p[i]);
		*hi = v3_max(*hi, p[i]);
	}
}

/* false for a degenerate axis (the object is dropped, as POV-Ray does) */
static bool cyl_params(struct robj *o, vec3 base, vec3 cap, double r0, double r1)
{
	vec3 ax = v3_sub(cap, base);
	double len = v3_len(ax);
	if (!(len > 0) || !isfinite(len))
		return false;
	o->g.cyl.base = base;
	o->g.cyl.axis = v3_scale(ax, 1.0 / len);
	o->g.cyl.len = len;
	o->g.cyl.r0 = r0;
	o->g.cyl.r1 = r1;
	return true;
}

static void cyl_bounds(struct robj *o)
{
	vec3 a = o->g.cyl.axis, b = o->g.cyl.base, c = v3_madd(b, a, o->g.cyl.len);
	double r = fmax(fabs(o->g.cyl.r0), fabs(o->g.cyl.r1));
	vec3 e = v3(r * sqrt(fmax(0, 1 - a.x * a.x)), r * sqrt(fmax(0, 1 - a.y * a.y)),
		    r * sqrt(fmax(0, 1 - a.z * a.z)));
	/* rounding of sqrt: widen slightly */
	e = v3_scale(e, 1 + 1e-12);
	bounds_from_obj_box(o, v3_sub(v3_min(b, c), e), v3_add(v3_max(b, c), e));
}

/* Build the polygon edge list per POVRAY_FACTS 3.8. */
static void poly_build(struct lctx *L, struct robj *o, const vec3 *pts, size_t n)
{
	/* Newell normal */
	vec3 nn = v3(0, 0, 0);
	for (size_t i = 0; i < n; i++) {
		vec3 a = pts[i], b = pts[(i + 1) % n];
		nn.x += (a.y - b.y) * (a.z + b.z);
		nn.y += (a.z - b.z) * (a.x + b.x);
		nn.z += (a.x - b.x) * (a.y + b.y);
	}
	nn = v3_norm(nn);
	o->g.poly.n = nn;
	o->g.poly.d = n ? v3_dot(nn, pts[0]) : 0;
	int drop = 0;
	if (fabs(nn.y) > fabs(v3_comp(nn, drop)))
		drop = 1;
	if (fabs(nn.z) > fabs(v3_comp(nn, drop)))
		drop = 2;
	o->g.poly.ax0 = (drop + 1) % 3;
	o->g.poly.ax1 = (drop + 2) % 3;
	double *e = lalloc(L, (n + 1) * 4 * sizeof(double));
	size_t ne = 0, start = 0;
	for (size_t i = start; i < n;) {
		size_t j = i + 1;
		while (j < n && !(pts[j].x == pts[i].x && pts[j].y == pts[i].y && pts[j].z == pts[i].z))
			j++;
		/* sub-polygon pts[i..j] (j == n: close automatically) */
		size_t last = j < n ? j : n;
		for (size_t k = i; k < last; k++) {
			vec3 a = pts[k], b = (k + 1 < last) ? pts[k + 1] : pts[i];
			if (k + 1 == last && j < n)
				b = pts[j];
			e[4 * ne + 0] = v3_comp(a, o->g.poly.ax0);
			e[4 * ne + 1] = v3_comp(a, o->g.poly.ax1);
			e[4 * ne + 2] = v3_comp(b, o->g.poly.ax0);
			e[4 * ne + 3] = v3_comp(b, o->g.poly.ax1);
			ne++;
		}
		i = j + 1;
	}
	o->g.poly.np = ne;
	o->g.poly.xy = e;
}

static void mesh_bvh(struct lctx *L, struct robj *o)
{
	const struct mesh_data *m = o->g.mesh.m;
	size_t n = m->ntriangles;
	vec3 *lo = xmalloc((n ? n : 1) * sizeof *lo), *hi = xmalloc((n ? n : 1) * sizeof *hi);
	vec3 mlo = v3(INFINITY, INFINITY, INFINITY), mhi = v3(-INFINITY, -INFINITY, -INFINITY);
	for (size_t i = 0; i < n; i++) {
		vec3 p[3];
		for (int k = 0; k < 3; k++)
			p[k] = m->vertices[m->tris[i].v[k]];
		pts_bounds(p, 3, &lo[i], &hi[i]);
		mlo = v3_min(mlo, lo[i]);
		mhi = v3_max(mhi, hi[i]);
	}
	bvh_build_mt(&o->g.mesh.bvh, L->a, n, lo, hi, L->threads);
	free(lo);
	free(hi);
	if (n)
		bounds_from_obj_box(o, mlo, mhi);
}

struct inherit {
	const struct texture *tex;
	const struct interior *interior;
	const void *ikey;
	unsigned flags;
};

static double bounds_mag(const struct robj *o)
{
	return fmax(v3_maxabs(o->lo), v3_maxabs(o->hi));
}

static struct robj *lower_obj(struct lctx *L, const struct scene_object *so, struct inherit in);

/* Lower so into *o (zeroed by the caller); false: the object is dropped. */
static bool lower_obj_into(struct lctx *L, const struct scene_object *so, struct inherit in,
			   struct robj *o)
{
	struct rform *rf = L->rf;
	const unsigned pass = OBJ_NO_IMAGE | OBJ_NO_REFLECTION | OBJ_NO_SHADOW;
	o->kind = so->kind;
	o->flags = so->flags | (in.flags & pass);
	if (so->texture)
		in.tex = so->texture;
	if (so->interior) {
		in.interior = so->interior;
		in.ikey = so->interior;
	}
	in.flags = o->flags;
	o->interior = in.interior ? in.interior : &rf->default_interior;
	o->ikey = in.ikey;
	if (so->trans && !xform_is_identity(so->trans))
		rf->features |= FEAT_TRANSFORMS;
	double m[4][3], s;
	centred(so->trans, rf->origin, m);
	bool ident = lin_identity(m), sim = lin_similarity(m, &s);
	if (so->kind >= SHAPE_UNION) {
		rf->features |= FEAT_CSG;
		o->kind = so->kind == SHAPE_DIFFERENCE ? SHAPE_INTERSECTION : so->kind;
		o->g.csg.n = so->u.csg.n;
		o->g.csg.child = lalloc(L, (so->u.csg.n ? so->u.csg.n : 1) * sizeof(struct robj *));
		size_t k = 0;
		for (size_t i = 0; i < so->u.csg.n; i++) {
			struct robj *c = lower_obj(L, so->u.csg.children[i], in);
			if (!c)
				continue;
			if (so->kind == SHAPE_DIFFERENCE && i > 0)
				c->flags ^= OBJ_INVERSE;
			o->g.csg.child[k++] = c;
		}
		o->g.csg.n = k;
		if (k == 0)
			return false;
		/* bounds: region holding every hit */
		bool all = true;
		vec3 lo = v3(INFINITY, INFINITY, INFINITY), hi = v3(-INFINITY, -INFINITY, -INFINITY);
		for (size_t i = 0; i < k; i++) {
			struct robj *c = o->g.csg.child[i];
			if (!c->bounded)
				all = false;
			else {
				lo = v3_min(lo, c->lo);
				hi = v3_max(hi, c->hi);
			}
			o->mag = fmax(o->mag, c->mag);
		}
		bool have = all;
		if (o->kind == SHAPE_INTERSECTION) {
			for (size_t i = 0; i < k; i++) {
				struct robj *c = o->g.csg.child[i];
				if (c->bounded && !(c->flags & OBJ_INVERSE) && c->kind != SHAPE_DISC &&
				    c->kind != SHAPE_TRIANGLE && c->kind != SHAPE_SMOOTH_TRIANGLE &&
				    c->kind != SHAPE_POLYGON && c->kind != SHAPE_MESH) {
					if (!have) {
						lo = c->lo;
						hi = c->hi;
						have = true;
					} else {
						lo = v3_max(lo, c->lo);
						hi = v3_min(hi, c->hi);
					}
				}
			}
		}
		if (have) {
			o->bounded = true;
			o->lo = lo;
			o->hi = hi;
		}
		return true;
	}
	o->tex = lower_tex(L, in.tex ? in.tex : L->sc->default_texture);
	o->itex = so->interior_texture ? lower_tex(L, so->interior_texture) : NULL;
	if (o->interior->ior != 1.0 && !(o->tex->opaque && (!o->itex || o->itex->opaque)))
		rf->features |= FEAT_REFRACTION;
	if (o->interior->fade_distance != 0)
		rf->features |= FEAT_FADE;
	switch (so->kind) {
	case SHAPE_SPHERE:
		if (sim) {
			o->g.sphere.c = xf_point(CM(m), so->u.sphere.centre);
			o->g.sphere.r = fabs(so->u.sphere.radius) * s;
		} else {
			set_matrix(o, m);
			o->g.sphere.c = so->u.sphere.centre;
			o->g.sphere.r = fabs(so->u.sphere.radius);
		}
		{
			vec3 e = v3(o->g.sphere.r, o->g.sphere.r, o->g.sphere.r);
			bounds_from_obj_box(o, v3_sub(o->g.sphere.c, e), v3_add(o->g.sphere.c, e));
		}
		break;
	case SHAPE_BOX:
		if (lin_diagonal(m)) {
			vec3 a = xf_point(CM(m), so->u.box.lo), b = xf_point(CM(m), so->u.box.hi);
			o->g.box.lo = v3_min(a, b);
			o->g.box.hi = v3_max(a, b);
		} else {
			set_matrix(o, m);
			o->g.box.lo = v3_min(so->u.box.lo, so->u.box.hi);
			o->g.box.hi = v3_max(so->u.box.lo, so->u.box.hi);
		}
		bounds_from_obj_box(o, o->g.box.lo, o->g.box.hi);
		break;
	case SHAPE_PLANE: {
		struct robj tmp;
		memset(&tmp, 0, sizeof tmp);
		set_matrix(&tmp, m);
		vec3 n = v3_norm(so->u.plane.normal);
		vec3 p0 = xf_point(CM(m), v3_scale(n, so->u.plane.d));
		vec3 n2 = v3_norm(xf_normal(CM(tmp.xf.inv), n));
		o->g.plane.n = n2;
		o->g.plane.d = v3_dot(n2, p0);
		o->mag = fabs(o->g.plane.d);
		break;
	}
	case SHAPE_CYLINDER:
	case SHAPE_CONE: {
		vec3 b = so->kind == SHAPE_CYLINDER ? so->u.cylinder.base : so->u.cone.base;
		vec3 c = so->kind == SHAPE_CYLINDER ? so->u.cylinder.cap : so->u.cone.cap;
		double r0 = so->kind == SHAPE_CYLINDER ? so->u.cylinder.radius : so->u.cone.base_radius;
		double r1 = so->kind == SHAPE_CYLINDER ? so->u.cylinder.radius : so->u.cone.cap_radius;
		bool ok;
		if (sim) {
			ok = cyl_params(o, xf_point(CM(m), b), xf_point(CM(m), c), r0 * s, r1 * s);
		} else {
			set_matrix(o, m);
			ok = cyl_params(o, b, c, r0, r1);
		}
		if (!ok)
			return false;
		if (so->kind == SHAPE_CONE && o->g.cyl.r0 == o->g.cyl.r1)
			o->kind = SHAPE_CYLINDER;
		cyl_bounds(o);
		break;
	}
	case SHAPE_DISC: {
		double r = so->u.disc.radius, h = so->u.disc.hole;
		vec3 n = v3_norm(so->u.disc.normal);
		if (sim) {
			struct robj tmp;
			memset(&tmp, 0, sizeof tmp);
			set_matrix(&tmp, m);
			o->g.disc.c = xf_point(CM(m), so->u.disc.centre);
			o->g.disc.n = v3_norm(xf_normal(CM(tmp.xf.inv), n));
			r *= s;
			h *= s;
		} else {
			set_matrix(o, m);
			o->g.disc.c = so->u.disc.centre;
			o->g.disc.n = n;
		}
		o->g.disc.r2 = r * r;
		o->g.disc.h2 = h * h;
		vec3 e = v3(r, r, r);
		bounds_from_obj_box(o, v3_sub(o->g.disc.c, e), v3_add(o->g.disc.c, e));
		break;
	}
	case SHAPE_TORUS: {
		if (ident) {
			o->xk = XK_TRANSLATE;
			o->off = v3(m[3][0], m[3][1], m[3][2]);
		} else {
			set_matrix(o, m);
		}
		double R = fabs(so->u.torus.major), r = fabs(so->u.torus.minor);
		if (!(R > 0))
			return false;
		o->g.torus.R = R;
		o->g.torus.r = r;
		bounds_from_obj_box(o, v3(-R - r, -r, -R - r), v3(R + r, r, R + r));
		break;
	}
	case SHAPE_SUPERELLIPSOID:
		if (ident) {
			o->xk = XK_TRANSLATE;
			o->off = v3(m[3][0], m[3][1], m[3][2]);
		} else {
			set_matrix(o, m);
		}
		o->g.superell.e = so->u.superell.e;
		o->g.superell.n = so->u.superell.n;
		bounds_from_obj_box(o, v3(-1, -1, -1), v3(1, 1, 1));
		break;
	case SHAPE_BLOB: {
		const struct scene_blob *sb = so->u.blob;
		struct blob_data *bd = lalloc(L, sizeof *bd);
		vec3 lo, hi;
		bd->threshold = sb->threshold;
		bd->n = sb->n;
		bd->c = sb->c;
		if (ident) {
			o->xk = XK_TRANSLATE;
			o->off = v3(m[3][0], m[3][1], m[3][2]);
		} else {
			set_matrix(o, m);
		}
		o->g.blob = bd;
		if (!blob_bounds(bd, &lo, &hi))
			return false; /* no positive component: nothing to see */
		bounds_from_obj_box(o, lo, hi);
		break;
	}
	case SHAPE_TEXT: {
		vec3 lo, hi;
		if (!so->u.text)
			return false;
		lower_text(so->u.text, &o->g.text);
		if (!text_bounds(&o->g.text, &lo, &hi))
			return false; /* no outline: nothing to see */
		if (ident) {
			o->xk = XK_TRANSLATE;
			o->off = v3(m[3][0], m[3][1], m[3][2]);
		} else {
			set_matrix(o, m);
		}
		bounds_from_obj_box(o, lo, hi);
		break;
	}
	case SHAPE_POLY:
		/* unbounded, like a plane: tested by every ray */
		if (ident) {
			o->xk = XK_TRANSLATE;
			o->off = v3(m[3][0], m[3][1], m[3][2]);
		} else {
			set_matrix(o, m);
		}
		o->g.psurf.order = so->u.poly.order;
		o->g.psurf.coef = so->u.poly.coef;
		break;
	case SHAPE_TRIANGLE:
	case SHAPE_SMOOTH_TRIANGLE: {
		struct robj tmp;
		memset(&tmp, 0, sizeof tmp);
		set_matrix(&tmp, m);
		vec3 *tn = NULL;
		if (so->kind == SHAPE_SMOOTH_TRIANGLE) {
			tn = lalloc(L, 3 * sizeof *tn);
			o->g.tri.n = tn;
		}
		for (int k = 0; k < 3; k++) {
			o->g.tri.p[k] = xf_point(CM(m), so->u.triangle.p[k]);
			if (tn)
				tn[k] = v3_norm(xf_normal(CM(tmp.xf.inv), v3_norm(so->u.triangle.n[k])));
		}
		vec3 ng = v3_cross(v3_sub(o->g.tri.p[0], o->g.tri.p[1]),
				   v3_sub(o->g.tri.p[2], o->g.tri.p[1]));
		if (!(v3_maxabs(ng) > 0))
			return false;
		o->g.tri.ng = v3_norm(ng);
		vec3 lo, hi;
		pts_bounds(o->g.tri.p, 3, &lo, &hi);
		bounds_from_obj_box(o, lo, hi);
		break;
	}
	case SHAPE_POLYGON: {
		size_t n = so->u.polygon.npoints;
		if (n < 3)
			return false;
		vec3 *p = xmalloc(n * sizeof *p);
		for (size_t i = 0; i < n; i++)
			p[i] = xf_point(CM(m), so->u.polygon.points[i]);
		poly_build(L, o, p, n);
		vec3 lo, hi;
		pts_bounds(p, n, &lo, &hi);
		free(p);
		bounds_from_obj_box(o, lo, hi);
		break;
	}
	case SHAPE_MESH: {
		const struct mesh_data *md = so->u.mesh;
		if (!md || md->ntriangles == 0)
			return false;
		if (ident) {
			o->xk = XK_TRANSLATE;
			o->off = v3(m[3][0], m[3][1], m[3][2]);
		} else {
			set_matrix(o, m);
		}
		o->g.mesh.m = md;
		o->g.mesh.tex = lalloc(L, md->ntriangles * sizeof *o->g.mesh.tex);
		for (size_t i = 0; i < md->ntriangles; i++) {
			int32_t ti = md->tris[i].tex;
			o->g.mesh.tex[i] = (ti >= 0 && (size_t)ti < md->ntextures && md->textures[ti])
						   ? lower_tex(L, md->textures[ti])
						   : o->tex;
		}
		mesh_bvh(L, o);
		break;
	}
	default:
		return false;
	}
	if (o->bounded)
		o->mag = fmax(o->mag, bounds_mag(o));
	return true;
}

/* The bytes o needs: the matrix only where it is used (XK_MATRIX), and of
 * the geometry only its own kind's member for the common shapes, so a
 * sphere takes 176 bytes rather than 432 (lower.h: never copy a robj by
 * value). */
static size_t robj_size(const struct robj *o)
{
	if (o->xk == XK_MATRIX)
		return sizeof *o;
	size_t g = offsetof(struct robj, g);
	switch (o->kind) {
	case SHAPE_SPHERE: return g + sizeof o->g.sphere;
	case SHAPE_BOX: return g + sizeof o->g.box;
	case SHAPE_PLANE: return g + sizeof o->g.plane;
	default: return ROBJ_SIZE_NO_XF;
	}
}

static struct robj *lower_obj(struct lctx *L, const struct scene_object *so, struct inherit in)
{
	struct robj tmp;
	memset(&tmp, 0, sizeof tmp);
	if (!lower_obj_into(L, so, in, &tmp))
		return NULL;
	size_t n = robj_size(&tmp);
	struct robj *o = lalloc(L, n);
	memcpy(o, &tmp, n);
	return o;
}

/* ---- the scene ------------------------------------------------------------ */

static void prim_of(struct rprim *p, const struct robj *o)
{
	memset(p, 0, sizeof *p);
	p->o = o;
	p->flags = o->flags;
	p->kind = RPRIM_OBJ;
	if (o->kind == SHAPE_SPHERE && o->xk == XK_NONE) {
		p->kind = RPRIM_SPHERE;
		p->c = o->g.sphere.c;
		p->r = o->g.sphere.r;
	} else if (o->kind == SHAPE_PLANE && o->xk == XK_NONE) {
		p->kind = RPRIM_PLANE;
		p->c = o->g.plane.n;
		p->r = o->g.plane.d;
	}
}

/* The sky_sphere's pigments act on directions, not centred positions:
 * they are lowered with the origin shift switched off. */
static void lower_sky(struct lctx *L, const struct scene *sc)
{
	const struct sky_sphere *sk = sc->sky_sphere;
	struct rform *rf = L->rf;
	if (!sk || sk->npigments == 0)
		return;
	vec3 org = rf->origin;
	bool opaque = true;
	rf->origin = v3(0, 0, 0);
	rf->nsky = sk->npigments;
	rf->sky = lalloc(L, sk->npigments * sizeof *rf->sky);
	for (size_t i = 0; i < sk->npigments; i++)
		rf->sky[i] = lower_pig(L, sk->pigments[i], &opaque);
	rf->origin = org;
	rf->sky_emission = sk->emission;
	if (sk->trans && !xform_is_identity(sk->trans)) {
		rf->sky_has_xf = true;
		memcpy(rf->sky_inv, sk->trans->inv, sizeof rf->sky_inv);
	}
}

/* POV-Ray links the members of a top-level union (not a merge, not an
 * inverted one) to the scene one by one (LinkToFrame), so each keeps its
 * own no_shadow, interior and bounds; so does strahl (and the union costs
 * no CSG code) */
static bool splits(const struct scene_object *so)
{
	return so->kind == SHAPE_UNION && !(so->flags & OBJ_INVERSE);
}

static size_t count_top(const struct scene_object *so)
{
	size_t n = 0;
	if (!splits(so))
		return 1;
	for (size_t i = 0; i < so->u.csg.n; i++)
		n += count_top(so->u.csg.children[i]);
	return n;
}

static void lower_top(struct lctx *L, const struct scene_object *so, struct inherit in)
{
	struct rform *rf = L->rf;
	if (splits(so)) {
		/* what lower_obj_into hands a CSG's members */
		const unsigned pass = OBJ_NO_IMAGE | OBJ_NO_REFLECTION | OBJ_NO_SHADOW;
		struct inherit ci = in;
		if (so->texture)
			ci.tex = so->texture;
		if (so->interior)
			ci.interior = so->interior;
		ci.flags = so->flags | (in.flags & pass);
		for (size_t i = 0; i < so->u.csg.n; i++) {
			struct inherit cc = ci;
			cc.ikey = so->u.csg.children[i]; /* each its own object */
			lower_top(L, so->u.csg.children[i], cc);
		}
		return;
	}
	struct robj *o = lower_obj(L, so, in);
	if (o)
		rf->obj[rf->nobj++] = o;
}

/* The scene-wide settings the tracer reads, and the fogs. */
static void lower_settings(struct lctx *L, const struct scene *sc)
{
	struct rform *rf = L->rf;
	rf->version = sc->version;
	rf->gamma_mode = sc->gamma_mode;
	rf->assumed_gamma = sc->assumed_gamma;
	rf->background = sc->background;
	rf->ambient_light = sc->ambient_light;
	rf->max_trace_level = sc->max_trace_level;
	rf->adc_bailout = sc->adc_bailout;
	rf->irid_wavelength = sc->irid_wavelength;
	rf->nfogs = sc->nfogs;
	rf->fogs = lalloc(L, (sc->nfogs ? sc->nfogs : 1) * sizeof *rf->fogs);
	for (size_t i = 0; i < sc->nfogs; i++) {
		const struct fog *f = &sc->fogs[i];
		struct rfog *r = &rf->fogs[i];
		r->type = f->type;
		r->distance = f->distance;
		r->colour = f->colour;
		r->offset = f->offset;
		r->alt = f->alt;
		r->up = f->up;
		r->has_turb = f->has_turb;
		r->turbulence = f->turbulence;
		r->octaves = f->octaves;
		r->omega = f->omega;
		r->lambda = f->lambda;
		r->turb_depth = f->turb_depth;
		r->noise_gen = L->noise_gen;
	}
}

/* A light: its centred position and axis, spot cosines, and the rest as
 * written. */
static void lower_light(struct rform *rf, const struct light *l, struct rlight *r)
{
	r->pos = v3_sub(l->location, rf->origin);
	r->dir = v3_norm(v3_sub(l->point_at, l->location));
	r->colour = l->colour;
	if (l->kind == LIGHT_SPOT) {
		r->cos_radius = cos(l->radius_deg * (M_PI / 180));
		r->cos_falloff = cos(l->falloff_deg * (M_PI / 180));
		rf->features |= FEAT_SPOTLIGHTS;
	} else if (l->kind == LIGHT_CYLINDER) {
		r->cos_radius = l->radius_deg;
		r->cos_falloff = l->falloff_deg;
		rf->features |= FEAT_SPOTLIGHTS;
	}
	r->area = l->area && (l->size1 > 1 || l->size2 > 1);
	if (r->area)
		rf->features |= FEAT_AREA_LIGHTS;
	r->axis1 = l->axis1;
	r->axis2 = l->axis2;
	if (!l->shadowless)
		rf->features |= FEAT_SHADOWS;
	if (l->fade_power > 0 && l->fade_distance != 0)
		rf->features |= FEAT_FADE;
	r->kind = l->kind;
	r->parallel = l->parallel;
	r->shadowless = l->shadowless;
	r->tightness = l->tightness;
	r->fade_distance = l->fade_distance;
	r->fade_power = l->fade_power;
	r->size1 = l->size1;
	r->size2 = l->size2;
	r->adaptive = l->adaptive;
	r->jitter = l->jitter;
	r->circular = l->circular;
	r->orient = l->orient;
	r->media_interaction = l->media_interaction;
	r->media_attenuation = l->media_attenuation;
}

struct rform *lower_scene(const struct scene *sc, int threads)
{
	if (threads <= 0)
		threads = omp_get_max_threads();
	struct arena *a = arena_new();
	struct rform *rf = arena_alloc(a, sizeof *rf);
	struct lctx L;
	memset(&L, 0, sizeof L);
	L.rf = rf;
	L.sc = sc;
	L.noise_gen = noise_scene_generator(sc);
	L.threads = threads;
	L.a = a;
	rf->arena = a;
	rf->default_interior = interior_default();
	rf->origin = sc->camera.location;
	rf->cam_dir = sc->camera.direction;
	rf->cam_up = sc->camera.up;
	rf->cam_right = sc->camera.right;
	rf->cam_kind = sc->camera.kind;
	rf->cam_angle = sc->camera.angle;
	rf->cam_vangle = sc->camera.v_angle;
	size_t ntop = 0;
	for (size_t i = 0; i < sc->nobjects; i++)
		ntop += count_top(sc->objects[i]);
	rf->obj = arena_alloc(a, (ntop ? ntop : 1) * sizeof *rf->obj);
	for (size_t i = 0; i < sc->nobjects; i++) {
		struct inherit in = { NULL, NULL, sc->objects[i], 0 };
		lower_top(&L, sc->objects[i], in);
	}
	/* BVH over bounded objects */
	size_t nb = 0;
	for (size_t i = 0; i < rf->nobj; i++)
		if (rf->obj[i]->bounded)
			nb++;
	rf->unbounded = arena_alloc(a, (rf->nobj - nb + 1) * sizeof *rf->unbounded);
	uint32_t *map = xmalloc((nb + 1) * sizeof *map);
	vec3 *lo = xmalloc((nb + 1) * sizeof *lo), *hi = xmalloc((nb + 1) * sizeof *hi);
	size_t k = 0;
	for (size_t i = 0; i < rf->nobj; i++) {
		if (rf->obj[i]->bounded) {
			map[k] = (uint32_t)i;
			lo[k] = rf->obj[i]->lo;
			hi[k] = rf->obj[i]->hi;
			k++;
		} else {
			rf->unbounded[rf->nunbounded++] = (uint32_t)i;
		}
	}
	bvh_build_mt(&rf->bvh, a, nb, lo, hi, threads);
	for (size_t i = 0; i < rf->bvh.nitems; i++)
		rf->bvh.items[i] = map[rf->bvh.items[i]];
	free(map);
	free(lo);
	free(hi);
	rf->prim = arena_alloc(a, (rf->bvh.nitems + 1) * sizeof *rf->prim);
	for (size_t i = 0; i < rf->bvh.nitems; i++)
		prim_of(&rf->prim[i], rf->obj[rf->bvh.items[i]]);
	rf->uprim = arena_alloc(a, (rf->nunbounded + 1) * sizeof *rf->uprim);
	for (size_t i = 0; i < rf->nunbounded; i++)
		prim_of(&rf->uprim[i], rf->obj[rf->unbounded[i]]);
	/* lights */
	rf->lights = arena_alloc(a, (sc->nlights ? sc->nlights : 1) * sizeof *rf->lights);
	for (size_t i = 0; i < sc->nlights; i++)
		lower_light(rf, sc->lights[i], &rf->lights[rf->nlights++]);
	lower_sky(&L, sc);
	lower_settings(&L, sc);
	free(L.slots);
	rf->bytes = arena_bytes(a);
	return rf;
}

void lower_free(struct rform *rf)
{
	if (rf)
		arena_free(rf->arena);
}
