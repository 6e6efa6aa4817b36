/* lower_obj.c - objects into the render form (lower_internal.h): the
 * transform composed with the camera shift and folded into the shape where
 * that is exact, else kept as a translation or a matrix with its inverse;
 * bounds in the centred world; CSG pushed down. */
#include "lower/lower_fn.h"
#include "lower/lower_internal.h"
#include "lower/lower_media.h"

#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "lower/bounds.h"
#include "lower/lower_patch.h"
#include "lower/mesh.h"
#include "lower/lower_spline.h"
#include "lower/lower_sweep.h"

/* ---- transforms -------------------------------------------------------- */

/* obj -> centred world matrix */
void lower_centred(const struct xform *t, vec3 origin, double m[4][3])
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
bool lower_similarity(double m[4][3], double *s)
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
bool lower_inverse(double out[4][3], double m[4][3])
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
	if (lower_similarity(m, &s) && fabs(s - 1) <= 64 * DBL_EPSILON) {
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
	vec3 mlo, mhi;
	o->g.mesh.m4 = mesh4_build(L->a, o->g.mesh.m, L->threads, &mlo, &mhi);
	if (o->g.mesh.m4)
		bounds_from_obj_box(o, mlo, mhi);
}

static double bounds_mag(const struct robj *o)
{
	return fmax(v3_maxabs(o->lo), v3_maxabs(o->hi));
}

/* the object's frame: object -> centred world, and what its linear part is */
struct frame {
	double m[4][3];
	bool ident; /* the identity */
	bool sim;   /* s times a rotation */
	double s;
};

/* An object that keeps its own coordinates: a translation where the linear
 * part is the identity, else the full matrix. */
static void own_frame(struct robj *o, struct frame *f)
{
	if (f->ident) {
		o->xk = XK_TRANSLATE;
		o->off = v3(f->m[3][0], f->m[3][1], f->m[3][2]);
	} else {
		set_matrix(o, f->m);
	}
}

/* the normal n (object space, unit) in the centred world */
static vec3 world_normal(double m[4][3], vec3 n)
{
	struct robj tmp;
	memset(&tmp, 0, sizeof tmp);
	set_matrix(&tmp, m);
	return v3_norm(xf_normal(CM(tmp.xf.inv), n));
}

/* A CSG whose members are lowered (o->g.csg: the k kept): bounded by the
 * region that holds every hit; false when no member is left. */
static bool csg_close(struct robj *o)
{
	size_t k = o->g.csg.n;
	if (k == 0)
		return false;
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

/* ---- the shapes: each false when the object is dropped ------------------ */

static bool lower_sphere(const struct scene_object *so, struct robj *o, struct frame *f)
{
	if (f->sim) {
		o->g.sphere.c = xf_point(CM(f->m), so->u.sphere.centre);
		o->g.sphere.r = fabs(so->u.sphere.radius) * f->s;
	} else {
		set_matrix(o, f->m);
		o->g.sphere.c = so->u.sphere.centre;
		o->g.sphere.r = fabs(so->u.sphere.radius);
	}
	vec3 e = v3(o->g.sphere.r, o->g.sphere.r, o->g.sphere.r);
	bounds_from_obj_box(o, v3_sub(o->g.sphere.c, e), v3_add(o->g.sphere.c, e));
	return true;
}

static bool lower_box(const struct scene_object *so, struct robj *o, struct frame *f)
{
	if (lin_diagonal(f->m)) {
		vec3 a = xf_point(CM(f->m), so->u.box.lo), b = xf_point(CM(f->m), so->u.box.hi);
		o->g.box.lo = v3_min(a, b);
		o->g.box.hi = v3_max(a, b);
	} else {
		set_matrix(o, f->m);
		o->g.box.lo = v3_min(so->u.box.lo, so->u.box.hi);
		o->g.box.hi = v3_max(so->u.box.lo, so->u.box.hi);
	}
	bounds_from_obj_box(o, o->g.box.lo, o->g.box.hi);
	return true;
}

static bool lower_plane(const struct scene_object *so, struct robj *o, struct frame *f)
{
	vec3 n = v3_norm(so->u.plane.normal);
	vec3 p0 = xf_point(CM(f->m), v3_scale(n, so->u.plane.d));
	vec3 n2 = world_normal(f->m, n);
	o->g.plane.n = n2;
	o->g.plane.d = v3_dot(n2, p0);
	o->mag = fabs(o->g.plane.d);
	return true;
}

static bool lower_cyl(const struct scene_object *so, struct robj *o, struct frame *f)
{
	bool cyl = so->kind == SHAPE_CYLINDER;
	vec3 b = cyl ? so->u.cylinder.base : so->u.cone.base;
	vec3 c = cyl ? so->u.cylinder.cap : so->u.cone.cap;
	double r0 = cyl ? so->u.cylinder.radius : so->u.cone.base_radius;
	double r1 = cyl ? so->u.cylinder.radius : so->u.cone.cap_radius;
	bool ok;
	if (f->sim) {
		ok = cyl_params(o, xf_point(CM(f->m), b), xf_point(CM(f->m), c), r0 * f->s, r1 * f->s);
	} else {
		set_matrix(o, f->m);
		ok = cyl_params(o, b, c, r0, r1);
	}
	if (!ok)
		return false;
	if (!cyl && o->g.cyl.r0 == o->g.cyl.r1)
		o->kind = SHAPE_CYLINDER;
	cyl_bounds(o);
	return true;
}

static bool lower_disc(const struct scene_object *so, struct robj *o, struct frame *f)
{
	double r = so->u.disc.radius, h = so->u.disc.hole;
	vec3 n = v3_norm(so->u.disc.normal);
	if (f->sim) {
		o->g.disc.c = xf_point(CM(f->m), so->u.disc.centre);
		o->g.disc.n = world_normal(f->m, n);
		r *= f->s;
		h *= f->s;
	} else {
		set_matrix(o, f->m);
		o->g.disc.c = so->u.disc.centre;
		o->g.disc.n = n;
	}
	o->g.disc.r2 = r * r;
	o->g.disc.h2 = h * h;
	vec3 e = v3(r, r, r);
	bounds_from_obj_box(o, v3_sub(o->g.disc.c, e), v3_add(o->g.disc.c, e));
	return true;
}

static bool lower_torus(const struct scene_object *so, struct robj *o, struct frame *f)
{
	own_frame(o, f);
	double R = fabs(so->u.torus.major), r = fabs(so->u.torus.minor);
	if (!(R > 0))
		return false;
	o->g.torus.R = R;
	o->g.torus.r = r;
	bounds_from_obj_box(o, v3(-R - r, -r, -R - r), v3(R + r, r, R + r));
	return true;
}

/* ovus: the spindle as POV-Ray's parser derives it (scene_ovus_spindle);
 * top >= 2 bottom is POV-Ray's sphere of the top radius at <0, B, 0> */
static bool lower_ovus(const struct scene_object *so, struct robj *o, struct frame *f)
{
	double B = so->u.ovus.bottom, T = so->u.ovus.top;
	if (!(T < 2 * B)) {
		struct scene_object sp; /* lower_sphere reads only u.sphere (so is
		                         * allocated to the size of its own shape) */
		memset(&sp, 0, sizeof sp);
		sp.kind = SHAPE_SPHERE;
		sp.u.sphere.centre = v3(0, B, 0);
		sp.u.sphere.radius = T;
		o->kind = SHAPE_SPHERE;
		return lower_sphere(&sp, o, f);
	}
	own_frame(o, f);
	struct ovus_spindle sp = scene_ovus_spindle(B, T);
	o->g.ovus = (struct rovus){ B, T, sp.c, sp.v, sp.h, sp.bv, sp.tv };
	double w = sp.w;
	bounds_from_obj_box(o, v3(-w, -B, -w), v3(w, B + T, w));
	return true;
}

static bool lower_superell(const struct scene_object *so, struct robj *o, struct frame *f)
{
	own_frame(o, f);
	o->g.superell.e = so->u.superell.e;
	o->g.superell.n = so->u.superell.n;
	bounds_from_obj_box(o, v3(-1, -1, -1), v3(1, 1, 1));
	return true;
}

/* isosurface: the parameters shared, the noise generator and open resolved */
static bool lower_iso(struct lctx *L, const struct scene_object *so, struct robj *o, struct frame *f)
{
	struct iso_params *p = lalloc(L, sizeof *p);
	*p = *so->u.iso;
	if (!p->noise_gen)
		p->noise_gen = L->noise_gen;
	if (so->flags & OBJ_OPEN)
		p->closed = false;
	p->fn = lower_fn(L, p->fn);
	own_frame(o, f);
	o->g.iso = p;
	if (p->sphere) {
		vec3 e = v3(p->radius, p->radius, p->radius);
		bounds_from_obj_box(o, v3_sub(p->centre, e), v3_add(p->centre, e));
	} else {
		bounds_from_obj_box(o, p->lo, p->hi);
	}
	return true;
}

/* julia_fractal: POV-Ray's bounding sphere (radius 1 + |c| up to 2 for
 * the quaternions, 4 for the hypercomplex numbers; its tolerance keeps a
 * zero parameter's sphere above 1) and escape bound, in the set's space;
 * an inversion POV-Ray lost to a later transform undone here */
static bool lower_julia(struct lctx *L, const struct scene_object *so, struct robj *o, struct frame *f)
{
	struct julia_params *p = lalloc(L, sizeof *p);
	*p = *so->u.julia.p;
	if (p->algebra == JULIA_QUATERNION) {
		double R = 1.0 + sqrt(p->c[0] * p->c[0] + p->c[1] * p->c[1] + p->c[2] * p->c[2] + p->c[3] * p->c[3]);
		R += 1e-7;
		p->radius = R > 2.0 ? 2.0 : R;
		p->exit2 = p->radius * p->radius + 1e-7;
	} else {
		p->radius = 4.0;
		p->exit2 = 16.0;
	}
	if ((so->u.julia.inv ^ so->u.julia.all) & 1)
		o->flags ^= OBJ_INVERSE;
	own_frame(o, f);
	o->g.julia = p;
	bounds_from_obj_box(o, v3(-p->radius, -p->radius, -p->radius), v3(p->radius, p->radius, p->radius));
	return true;
}

static bool lower_blob(struct lctx *L, const struct scene_object *so, struct robj *o,
		       struct frame *f)
{
	const struct scene_blob *sb = so->u.blob;
	struct blob_data *bd = lalloc(L, sizeof *bd);
	vec3 lo, hi;
	bd->threshold = sb->threshold;
	bd->n = sb->n;
	bd->c = sb->c;
	own_frame(o, f);
	o->g.blob = bd;
	if (!blob_bounds(bd, &lo, &hi))
		return false; /* no positive component: nothing to see */
	bounds_from_obj_box(o, lo, hi);
	return true;
}

static bool lower_textobj(const struct scene_object *so, struct robj *o, struct frame *f)
{
	vec3 lo, hi;
	if (!so->u.text)
		return false;
	lower_text(so->u.text, &o->g.text);
	if (!text_bounds(&o->g.text, &lo, &hi))
		return false; /* no outline: nothing to see */
	own_frame(o, f);
	bounds_from_obj_box(o, lo, hi);
	return true;
}

static bool lower_sweepobj(struct lctx *L, const struct scene_object *so, struct robj *o,
			   struct frame *f)
{
	vec3 lo, hi;
	if (!(o->g.sweep = lower_sweep(L, so, &lo, &hi)))
		return false;
	own_frame(o, f);
	bounds_from_obj_box(o, lo, hi);
	return true;
}

static bool lower_splineobj(struct lctx *L, const struct scene_object *so, struct robj *o,
			    struct frame *f)
{
	vec3 lo, hi;
	if (!(o->g.spline = lower_spline(L, so, &lo, &hi)))
		return false;
	own_frame(o, f);
	bounds_from_obj_box(o, lo, hi);
	return true;
}

/* height_field: the grid's box, from the water level (or the lowest
 * height) to the highest, in its unit object space */
static bool lower_hfield(const struct scene_object *so, struct robj *o, struct frame *f)
{
	const struct hfield_data *h = so->u.hfield;
	if (!h)
		return false;
	double base = h->water > h->min_y ? h->water : h->min_y;
	own_frame(o, f);
	o->g.hfield = h;
	bounds_from_obj_box(o, v3(0, (base - 0.001) / 65536.0, 0), v3(1, (h->max_y + 0.001) / 65536.0, 1));
	return true;
}

/* unbounded, like a plane: tested by every ray */
static bool lower_psurf(const struct scene_object *so, struct robj *o, struct frame *f)
{
	own_frame(o, f);
	o->g.psurf.order = so->u.poly.order;
	o->g.psurf.coef = so->u.poly.coef;
	return true;
}

static bool lower_triangle(struct lctx *L, const struct scene_object *so, struct robj *o,
			   struct frame *f)
{
	struct robj tmp;
	memset(&tmp, 0, sizeof tmp);
	set_matrix(&tmp, f->m);
	vec3 *tn = NULL;
	if (so->kind == SHAPE_SMOOTH_TRIANGLE) {
		tn = lalloc(L, 3 * sizeof *tn);
		o->g.tri.n = tn;
	}
	for (int k = 0; k < 3; k++) {
		o->g.tri.p[k] = xf_point(CM(f->m), so->u.triangle.p[k]);
		if (tn)
			tn[k] = v3_norm(xf_normal(CM(tmp.xf.inv), v3_norm(so->u.triangle.n[k])));
	}
	vec3 ng = v3_cross(v3_sub(o->g.tri.p[0], o->g.tri.p[1]), v3_sub(o->g.tri.p[2], o->g.tri.p[1]));
	if (!(v3_maxabs(ng) > 0))
		return false;
	o->g.tri.ng = v3_norm(ng);
	vec3 lo, hi;
	pts_bounds(o->g.tri.p, 3, &lo, &hi);
	bounds_from_obj_box(o, lo, hi);
	return true;
}

static bool lower_polygon(struct lctx *L, const struct scene_object *so, struct robj *o,
			  struct frame *f)
{
	size_t n = so->u.polygon.npoints;
	if (n < 3)
		return false;
	vec3 *p = xmalloc(n * sizeof *p);
	for (size_t i = 0; i < n; i++)
		p[i] = xf_point(CM(f->m), so->u.polygon.points[i]);
	poly_build(L, o, p, n);
	vec3 lo, hi;
	pts_bounds(p, n, &lo, &hi);
	free(p);
	bounds_from_obj_box(o, lo, hi);
	return true;
}

static bool lower_mesh(struct lctx *L, const struct scene_object *so, struct robj *o,
		       struct frame *f)
{
	const struct mesh_data *md = so->u.mesh;
	if (!md || md->ntriangles == 0)
		return false;
	own_frame(o, f);
	o->g.mesh.m = md;
	o->g.mesh.tex = NULL; /* the triangles all have o->tex */
	if (md->ntextures) {
		o->g.mesh.tex = lalloc(L, md->ntriangles * sizeof *o->g.mesh.tex);
		for (size_t i = 0; i < md->ntriangles; i++) {
			int32_t ti = md->tris[i].tex;
			o->g.mesh.tex[i] = (ti >= 0 && (size_t)ti < md->ntextures && md->textures[ti])
						   ? lower_tex(L, md->textures[ti])
						   : o->tex;
		}
	}
	mesh_bvh(L, o);
	return true;
}

/* bicubic_patch: a mesh in the centred world (lower_patch.c) */
static bool lower_patchobj(struct lctx *L, const struct scene_object *so, struct robj *o,
			   struct frame *f)
{
	const struct mesh_data *md = lower_patch(L, so->u.patch, f->m);
	if (!md)
		return false;
	o->kind = SHAPE_MESH;
	o->g.mesh.m = md;
	o->g.mesh.tex = NULL; /* the triangles all have o->tex */
	mesh_bvh(L, o);
	return true;
}

/* parametric: the parameters shared, the noise generator resolved */
static bool lower_param(struct lctx *L, const struct scene_object *so, struct robj *o, struct frame *f)
{
	struct param_params *p = lalloc(L, sizeof *p);
	*p = *so->u.param;
	if (!p->noise_gen)
		p->noise_gen = L->noise_gen;
	for (int i = 0; i < 3; i++)
		p->fn[i] = lower_fn(L, p->fn[i]);
	own_frame(o, f);
	o->g.param = p;
	if (p->sphere) {
		vec3 e = v3(p->radius, p->radius, p->radius);
		bounds_from_obj_box(o, v3_sub(p->centre, e), v3_add(p->centre, e));
	} else {
		bounds_from_obj_box(o, p->lo, p->hi);
	}
	return true;
}

static bool lower_shape(struct lctx *L, const struct scene_object *so, struct robj *o,
			struct frame *f)
{
	switch (so->kind) {
	case SHAPE_SPHERE: return lower_sphere(so, o, f);
	case SHAPE_BOX: return lower_box(so, o, f);
	case SHAPE_PLANE: return lower_plane(so, o, f);
	case SHAPE_CYLINDER: case SHAPE_CONE: return lower_cyl(so, o, f);
	case SHAPE_DISC: return lower_disc(so, o, f);
	case SHAPE_TORUS: return lower_torus(so, o, f);
	case SHAPE_SUPERELLIPSOID: return lower_superell(so, o, f);
	case SHAPE_OVUS: return lower_ovus(so, o, f);
	case SHAPE_SWEEP: return lower_sweepobj(L, so, o, f);
	case SHAPE_ISOSURFACE: return lower_iso(L, so, o, f);
	case SHAPE_PARAMETRIC: return lower_param(L, so, o, f);
	case SHAPE_BLOB: return lower_blob(L, so, o, f);
	case SHAPE_TEXT: return lower_textobj(so, o, f);
	case SHAPE_PRISM: case SHAPE_LATHE: case SHAPE_SOR: return lower_splineobj(L, so, o, f);
	case SHAPE_BICUBIC: return lower_patchobj(L, so, o, f);
	case SHAPE_HFIELD: return lower_hfield(so, o, f);
	case SHAPE_JULIA: return lower_julia(L, so, o, f);
	case SHAPE_POLY: return lower_psurf(so, o, f);
	case SHAPE_TRIANGLE: case SHAPE_SMOOTH_TRIANGLE: return lower_triangle(L, so, o, f);
	case SHAPE_POLYGON: return lower_polygon(L, so, o, f);
	case SHAPE_MESH: return lower_mesh(L, so, o, f);
	default: return false;
	}
}

/* finish { ior } (the old syntax): POV-Ray moves the ior of an object's top
 * finish (its texture's, else the parent's, else the default texture's)
 * into its interior, parent first, then the members in order; members
 * without an interior of their own share the parent's, so the last ior
 * written holds for the whole group.  0: none written. */
struct gi_item {
	const struct scene_object *so;
	const struct texture *tex;
};

/* the ior the top finish of so (texture tex inherited) writes, else cur */
static double top_ior(const struct lctx *L, const struct scene_object *so,
		      const struct texture **tex, double cur)
{
	if (so->texture)
		*tex = so->texture;
	const struct texture *t = *tex ? *tex : L->sc->default_texture;
	if (t && t->nlayers && t->layers[0].finish && t->layers[0].finish->legacy_ior != 0)
		cur = t->layers[0].finish->legacy_ior;
	return cur;
}

static double group_ior(const struct lctx *L, const struct scene_object *so,
			const struct texture *tex, double cur)
{
	cur = top_ior(L, so, &tex, cur);
	if (so->kind < SHAPE_UNION)
		return cur;
	/* the members' subtrees in the order of a recursive walk, on a heap
	 * stack: the depth is the scene's */
	size_t n = 0, cap = 16;
	struct gi_item *st = xmalloc(cap * sizeof *st);
	st[n++] = (struct gi_item){ so, tex };
	bool root = true;
	while (n) {
		struct gi_item e = st[--n];
		if (!root)
			cur = top_ior(L, e.so, &e.tex, cur);
		root = false;
		if (e.so->kind < SHAPE_UNION)
			continue;
		for (size_t i = e.so->u.csg.n; i-- > 0;) {
			const struct scene_object *c = e.so->u.csg.children[i];
			if (c->interior)
				continue;
			if (n == cap) {
				cap *= 2;
				st = xrealloc(st, cap * sizeof *st);
			}
			st[n++] = (struct gi_item){ c, e.tex };
		}
	}
	free(st);
	return cur;
}

static const struct interior *legacy_ior(struct lctx *L, const struct scene_object *so,
					 struct inherit in)
{
	if (in.shared && !so->interior)
		return in.interior; /* the group's, settled at its head */
	double ior = group_ior(L, so, in.tex, 0);
	const struct interior *b = in.interior ? in.interior : &L->rf->default_interior;
	if (ior == 0 || (b->ior == ior && b->dispersion == 1))
		return in.interior;
	struct interior *n = lalloc(L, sizeof *n);
	*n = *b;
	n->ior = ior;
	n->ior_given = true;
	n->dispersion = 1;
	return n;
}

/* optics: an interior without an ior of its own takes the atmosphere's
 * ior and dispersion (1, 1) in POV-Ray, whatever dispersion it wrote */
const struct interior *lower_legacy_ior(struct lctx *L, const struct scene_object *so,
					struct inherit in)
{
	const struct interior *r = legacy_ior(L, so, in);
	if (!r || r->ior_given || r->dispersion == 1)
		return r;
	struct interior *n = lalloc(L, sizeof *n);
	*n = *r;
	n->dispersion = 1;
	return n;
}

/* What every object takes from its CSG ancestors (in: theirs; becomes what
 * its own members inherit): kind, flags, interior. */
static void obj_head(struct lctx *L, const struct scene_object *so, struct inherit *in,
		     struct robj *o)
{
	struct rform *rf = L->rf;
	const unsigned pass = OBJ_NO_IMAGE | OBJ_NO_REFLECTION | OBJ_NO_SHADOW | OBJ_NO_RADIOSITY;
	o->kind = so->kind;
	o->flags = so->flags | (in->flags & pass);
	o->importance = so->rad_importance > 0 ? so->rad_importance : in->importance;
	in->importance = o->importance;
	o->lgroup = so->lgroup;
	o->lg_noglobal = so->no_global_lights;
	if (so->texture)
		in->tex = so->texture;
	if (so->interior) {
		in->interior = so->interior;
		in->ikey = so->interior;
	}
	in->flags = o->flags;
	in->interior = lower_legacy_ior(L, so, *in);
	in->shared = true; /* for the members */
	o->interior = in->interior ? lower_media_interior(L, in->interior) : &rf->default_interior;
	o->ikey = in->ikey;
	if (so->trans && !xform_is_identity(so->trans))
		rf->features |= FEAT_TRANSFORMS;
}

/* Lower the shape so into *o (its head set by obj_head); false: the
 * object is dropped. */
static bool lower_leaf_into(struct lctx *L, const struct scene_object *so, struct inherit in,
			    struct robj *o)
{
	struct rform *rf = L->rf;
	struct frame f;
	f.s = 0;
	lower_centred(so->trans, rf->origin, f.m);
	f.ident = lin_identity(f.m);
	f.sim = lower_similarity(f.m, &f.s);
	o->tex = lower_tex(L, in.tex ? in.tex : L->sc->default_texture);
	o->itex = so->interior_texture ? lower_tex(L, so->interior_texture) : NULL;
	if (o->interior->ior != 1.0 && !(o->tex->opaque && (!o->itex || o->itex->opaque)))
		rf->features |= FEAT_REFRACTION;
	if (o->interior->fade_distance != 0)
		rf->features |= FEAT_FADE;
	if (!lower_shape(L, so, o, &f))
		return false;
	if (o->bounded)
		o->mag = fmax(o->mag, bounds_mag(o));
	return true;
}

/* The bytes o needs: the matrix only where it is used (XK_MATRIX), and of
 * the geometry only its own kind's member for the common shapes, so a
 * sphere takes 176 bytes rather than 432 (rform.h: never copy a robj by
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

static struct robj *robj_keep(struct lctx *L, const struct robj *tmp)
{
	size_t n = robj_size(tmp);
	struct robj *o = lalloc(L, n);
	memcpy(o, tmp, n);
	return o;
}

/* A CSG being lowered: its members one after the other. */
struct csg_frame {
	const struct scene_object *so;
	struct inherit in; /* what its members inherit */
	struct robj **child;
	size_t next, k;    /* the next member to lower; those kept */
	enum shape_kind kind;
	unsigned flags;
	const struct interior *interior;
	const void *ikey;
};

/* The CSG of f with its kept members, in the arena; NULL: dropped. */
static struct robj *csg_done(struct lctx *L, const struct csg_frame *f)
{
	struct robj tmp;
	memset(&tmp, 0, sizeof tmp);
	tmp.kind = f->kind;
	tmp.flags = f->flags;
	tmp.interior = f->interior;
	tmp.ikey = f->ikey;
	tmp.g.csg.n = f->k;
	tmp.g.csg.child = f->child;
	return csg_close(&tmp) ? robj_keep(L, &tmp) : NULL;
}

/* Depth first on a heap stack, not the C stack: a scene may nest CSG as
 * deep as its limits allow.  The work and its order (textures, arena) are
 * those of the recursive walk: a CSG's members in order, each completely,
 * then the CSG itself (a difference becomes an intersection with its later
 * members inverted). */
struct robj *lower_obj(struct lctx *L, const struct scene_object *so, struct inherit in)
{
	struct csg_frame *st = NULL;
	size_t n = 0, cap = 0;
	struct robj *r = NULL;
	for (;;) {
		/* open so (inheriting in) */
		struct robj tmp;
		memset(&tmp, 0, sizeof tmp);
		obj_head(L, so, &in, &tmp);
		if (so->kind < SHAPE_UNION) {
			r = lower_leaf_into(L, so, in, &tmp) ? robj_keep(L, &tmp) : NULL;
		} else {
			L->rf->features |= FEAT_CSG;
			if (n == cap) {
				cap = cap ? 2 * cap : 16;
				st = xrealloc(st, cap * sizeof *st);
			}
			struct csg_frame *f = &st[n++];
			f->so = so;
			f->in = in;
			f->child = lalloc(L, (so->u.csg.n ? so->u.csg.n : 1) * sizeof(struct robj *));
			f->next = f->k = 0;
			f->kind = so->kind == SHAPE_DIFFERENCE ? SHAPE_INTERSECTION : so->kind;
			f->flags = tmp.flags;
			f->interior = tmp.interior;
			f->ikey = tmp.ikey;
		}
		/* hand r to its CSG; close the CSGs whose members are done */
		bool up = so->kind < SHAPE_UNION; /* r is complete */
		for (;;) {
			if (up && n == 0) {
				free(st);
				return r;
			}
			struct csg_frame *f = &st[n - 1];
			if (up && r) {
				if (f->so->kind == SHAPE_DIFFERENCE && f->next > 1)
					r->flags ^= OBJ_INVERSE;
				f->child[f->k++] = r;
			}
			if (f->next < f->so->u.csg.n)
				break;
			r = csg_done(L, f);
			n--;
			up = true;
		}
		struct csg_frame *f = &st[n - 1];
		so = f->so->u.csg.children[f->next++];
		in = f->in;
	}
}
