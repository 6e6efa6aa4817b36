/* shape.c - intersections, normals and inside tests (POVRAY_FACTS 3.x).
 *
 * No absolute tolerances: roots are accepted strictly inside (tmin, tmax);
 * secondary rays get their origin offset by an error bound (trace.c), so
 * tmin is 0 for them.  Quadratics use the perpendicular-distance
 * discriminant and the cancellation-free root pair (NUMERICS.md 1).
 */
#include "render/shape.h"
#include "math/interval.h"
#include "math/roots.h"
#include "render/blob.h"
#include "render/poly.h"
#include "render/shape_spline.h"
#include "render/text.h"
#include "render/isosurface.h"
#include "render/julia.h"
#include "render/parametric.h"
#include "render/superell.h"
#include "render/ovus.h"
#include "render/sweep.h"
#include "render/hfield.h"
#include "render/bvh4.h"

#include <string.h>

#define MAXH 64

static vec3 obj_point(const struct robj *o, vec3 p)
{
	if (o->xk == XK_TRANSLATE)
		return v3_sub(p, o->off);
	if (o->xk == XK_MATRIX)
		return xf_point(o->xf.inv, p);
	return p;
}

static vec3 obj_dir(const struct robj *o, vec3 d)
{
	if (o->xk == XK_MATRIX)
		return xf_dir(o->xf.inv, d);
	return d;
}

static vec3 world_normal(const struct robj *o, vec3 n)
{
	if (o->xk == XK_MATRIX)
		return v3_norm(xf_normal(o->xf.inv, n));
	return n;
}

/* Push a hit when tmin < t < tmax. */
static int push(struct hit *buf, int n, int cap, const struct robj *o, double t, double tmin,
		double tmax, int part, double u, double v)
{
	if (!(t > tmin && t < tmax) || n >= cap)
		return n;
	buf[n].t = t;
	buf[n].obj = o;
	buf[n].part = part;
	buf[n].u = u;
	buf[n].v = v;
	buf[n].flip = false;
	return n + 1;
}

/* ---- leaves ------------------------------------------------------------ */

static int hits_sphere(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
		       struct hit *buf, int cap)
{
	double t0, t1;
	if (!shape_sphere_roots(o->g.sphere.c, o->g.sphere.r, ro, rd, &t0, &t1))
		return 0;
	int n = push(buf, 0, cap, o, t0, tmin, tmax, 0, 0, 0);
	return push(buf, n, cap, o, t1, tmin, tmax, 0, 0, 0);
}

static int hits_box(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
		    struct hit *buf, int cap)
{
	double tn = -INFINITY, tf = INFINITY;
	int pn = 0, pf = 0;
	for (int i = 0; i < 3; i++) {
		double oi = v3_comp(ro, i), di = v3_comp(rd, i);
		double lo = v3_comp(o->g.box.lo, i), hi = v3_comp(o->g.box.hi, i);
		if (di == 0) {
			if (oi < lo || oi > hi)
				return 0;
			continue;
		}
		double t0 = (lo - oi) / di, t1 = (hi - oi) / di;
		int p0 = 2 * i, p1 = 2 * i + 1;
		if (t0 > t1) {
			p0 = 2 * i + 1;
			p1 = 2 * i;
		}
		interval_sort(&t0, &t1);
		if (t0 > tn) {
			tn = t0;
			pn = p0;
		}
		if (t1 < tf) {
			tf = t1;
			pf = p1;
		}
	}
	if (!(tn <= tf))
		return 0;
	int n = push(buf, 0, cap, o, tn, tmin, tmax, pn, 0, 0);
	return push(buf, n, cap, o, tf, tmin, tmax, pf, 0, 0);
}

static int hits_plane(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
		      struct hit *buf, int cap)
{
	double t;
	if (!shape_plane_hit(o->g.plane.n, o->g.plane.d, ro, rd, tmin, tmax, &t))
		return 0;
	return push(buf, 0, cap, o, t, tmin, tmax, 0, 0, 0);
}

/* cylinder and cone: parts 0 side, 1 base cap, 2 top cap */
static int hits_cyl(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
		    struct hit *buf, int cap)
{
	vec3 ax = o->g.cyl.axis;
	double h = o->g.cyl.len, r0 = o->g.cyl.r0, r1 = o->g.cyl.r1;
	vec3 w = v3_sub(ro, o->g.cyl.base);
	double wa = v3_dot(w, ax), da = v3_dot(rd, ax);
	vec3 wp = v3_madd(w, ax, -wa), dp = v3_madd(rd, ax, -da);
	int n = 0;
	double A = v3_dot(dp, dp);
	if (o->kind == SHAPE_CYLINDER) {
		if (A > 0) {
			double b = -v3_dot(wp, dp);
			vec3 fp = v3_madd(wp, dp, b / A);
			double l = sqrt(v3_dot(fp, fp));
			double disc = (r0 - l) * (r0 + l);
			if (disc >= 0) {
				double t0, t1;
				shape_qroots(A, b, shape_sq_minus(wp, r0, b), A * disc, &t0, &t1);
				double s0 = wa + t0 * da, s1 = wa + t1 * da;
				if (s0 >= 0 && s0 <= h)
					n = push(buf, n, cap, o, t0, tmin, tmax, 0, 0, 0);
				if (s1 >= 0 && s1 <= h)
					n = push(buf, n, cap, o, t1, tmin, tmax, 0, 0, 0);
			}
		}
	} else {
		/* Solved from the point of the ray nearest the cone's centre, so
		 * that the coefficients carry the cone's own magnitude, not the
		 * ray origin's: from a far origin qb^2 and qa qc are huge and
		 * nearly equal, and their difference was noise (a thin cone seen
		 * from 7 units lost 1e-12 of t, ten times the secondary-ray
		 * offset, and shadowed itself).  With the coefficients at the
		 * cone's size the plain discriminant's own rounding is no larger
		 * than theirs (NUMERICS.md 1). */
		double k = (r1 - r0) / h;
		vec3 cw = v3_madd(w, ax, -0.5 * h);
		double dd = v3_dot(rd, rd);
		double tc = dd > 0 ? -v3_dot(cw, rd) / dd : 0;
		double wa2 = wa + tc * da;
		vec3 wp2 = v3_madd(v3_madd(w, rd, tc), ax, -wa2);
		double rw = r0 + k * wa2;
		double qa = A - k * k * da * da;
		double qb = v3_dot(wp2, dp) - k * da * rw;
		double qc = shape_sq_minus(wp2, rw, -qb);
		double ts[2];
		int nt = 0;
		if (qa == 0) {
			if (qb != 0)
				ts[nt++] = -qc / (2 * qb);
		} else {
			double disc = qb * qb - qa * qc;
			if (disc >= 0) {
				double q = -(qb + copysign(sqrt(disc), qb));
				if (q != 0) {
					ts[nt++] = q / qa;
					ts[nt++] = qc / q;
				} else {
					ts[nt++] = 0;
				}
			}
		}
		for (int i = 0; i < nt; i++) {
			double s = wa2 + ts[i] * da;
			if (s >= 0 && s <= h && r0 + k * s >= 0)
				n = push(buf, n, cap, o, ts[i] + tc, tmin, tmax, 0, 0, 0);
		}
	}
	if (!(o->flags & OBJ_OPEN) && da != 0) {
		double tb = -wa / da, tt = (h - wa) / da;
		vec3 qb = v3_madd(wp, dp, tb), qt = v3_madd(wp, dp, tt);
		if (v3_dot(qb, qb) <= r0 * r0)
			n = push(buf, n, cap, o, tb, tmin, tmax, 1, 0, 0);
		if (v3_dot(qt, qt) <= r1 * r1)
			n = push(buf, n, cap, o, tt, tmin, tmax, 2, 0, 0);
	}
	return n;
}

static int hits_disc(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
		     struct hit *buf, int cap)
{
	double den = v3_dot(o->g.disc.n, rd);
	if (den == 0)
		return 0;
	vec3 w = v3_sub(o->g.disc.c, ro);
	double t = v3_dot(o->g.disc.n, w) / den;
	vec3 q = v3_madd(v3_neg(w), rd, t);
	double r2 = v3_dot(q, q);
	if (r2 < o->g.disc.h2 || r2 > o->g.disc.r2)
		return 0;
	return push(buf, 0, cap, o, t, tmin, tmax, 0, 0, 0);
}

/* Watertight ray/triangle (Woop, Benthin, Wald 2013). Returns t or NAN. */
static double tri_isect(vec3 p0, vec3 p1, vec3 p2, vec3 ro, vec3 rd, double *b1, double *b2)
{
	return bvh4_tri(p0, p1, p2, ro, rd, b1, b2);
}

static int hits_tri(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
		    struct hit *buf, int cap)
{
	double b1, b2;
	double t = tri_isect(o->g.tri.p[0], o->g.tri.p[1], o->g.tri.p[2], ro, rd, &b1, &b2);
	return push(buf, 0, cap, o, t, tmin, tmax, 0, b1, b2);
}

static int hits_poly(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
		     struct hit *buf, int cap)
{
	double den = v3_dot(o->g.poly.n, rd);
	if (den == 0)
		return 0;
	double t = (o->g.poly.d - v3_dot(o->g.poly.n, ro)) / den;
	if (!(t > tmin && t < tmax))
		return 0;
	vec3 p = v3_madd(ro, rd, t);
	double px = v3_comp(p, o->g.poly.ax0), py = v3_comp(p, o->g.poly.ax1);
	bool in = false;
	const double *e = o->g.poly.xy;
	for (size_t i = 0; i < o->g.poly.np; i++, e += 4) {
		double x0 = e[0], y0 = e[1], x1 = e[2], y1 = e[3];
		if ((y0 > py) != (y1 > py)) {
			double xc = x0 + (py - y0) * (x1 - x0) / (y1 - y0);
			if (px < xc)
				in = !in;
		}
	}
	if (!in)
		return 0;
	return push(buf, 0, cap, o, t, tmin, tmax, 0, 0, 0);
}

/* torus in the XZ plane around Y, solved in a frame with major radius 1,
 * starting at the bounding sphere's entry point. */
static int hits_torus(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
		      struct hit *buf, int cap)
{
	double R = o->g.torus.R, r = o->g.torus.r / R;
	vec3 p = v3_scale(ro, 1.0 / R), d = v3_scale(rd, 1.0 / R);
	double dl = v3_len(d);
	if (!(dl > 0))
		return 0;
	vec3 u = v3_scale(d, 1.0 / dl);
	/* bounding sphere radius 1 + r (in units of tau = t*dl) */
	double br = 1 + r;
	double b = -v3_dot(p, u);
	vec3 fp = v3_madd(p, u, b);
	double l = v3_len(fp);
	double disc = (br - l) * (br + l);
	if (!(disc >= 0))
		return 0;
	double s0, s1;
	shape_qroots(1.0, b, v3_dot(p, p) - br * br, disc, &s0, &s1);
	double lo = fmax(s0, tmin * dl), hi = fmin(s1, tmax * dl);
	if (!(lo <= hi))
		return 0;
	vec3 q = v3_madd(p, u, s0);
	double e = v3_dot(q, q) + 1 - r * r, f = v3_dot(q, u);
	double a2 = u.x * u.x + u.z * u.z, a1 = q.x * u.x + q.z * u.z, a0 = q.x * q.x + q.z * q.z;
	double c[5];
	c[4] = 1;
	c[3] = 4 * f;
	c[2] = 4 * f * f + 2 * e - 4 * a2;
	c[1] = 4 * e * f - 8 * a1;
	c[0] = e * e - 4 * a0;
	double roots[4];
	int nr = poly_roots_in(c, 4, lo - s0, hi - s0, roots);
	int n = 0;
	for (int i = 0; i < nr; i++)
		n = push(buf, n, cap, o, (roots[i] + s0) / dl, tmin, tmax, 0, 0, 0);
	return n;
}

/* polynomial surface: the roots of p(ro + t rd) within the Cauchy bound
 * 1 + max |c_i / c_deg| of its roots, so that the search interval is
 * finite however far the ray runs.  A hit point on such a surface is only
 * as exact as p's rounding allows, far coarser than the offset secondary
 * rays get; so when the origin is on the surface within that error, the
 * root within the same error of t = 0 is the surface the ray leaves. */
static int hits_psurf(const struct robj *o, vec3 ro, vec3 wd, double tmin, double tmax,
		      struct hit *buf, int cap)
{
	/* solved along the unit direction of object space, in its distance
	 * s = t |wd|: the coefficients then do not depend on how the object
	 * is scaled (wd ~ 1/S would give c_i ~ S^-i) */
	double dl = v3_len(wd);
	if (!(dl > 0) || !isfinite(dl))
		return 0;
	vec3 rd = v3_scale(wd, 1 / dl);
	tmin *= dl;
	tmax *= dl;
	double c[POLY_MAX_ORDER + 1], roots[POLY_MAX_ORDER], bound = 0, near = -1;
	int deg = poly_along_ray(o->g.psurf.coef, o->g.psurf.order, ro, rd, c), nr, n = 0;
	if (deg <= 0)
		return 0;
	for (int i = 0; i < deg; i++)
		bound = fmax(bound, fabs(c[i] / c[deg]));
	bound += 1;
	double err0 = 64 * DBL_EPSILON * poly_abs_terms(o->g.psurf.coef, o->g.psurf.order, ro);
	if (fabs(c[0]) <= err0) {
		/* |t| below which p(ro + t rd) stays within err0 of p(ro) */
		near = c[1] != 0 ? 4 * err0 / fabs(c[1]) : deg >= 2 && c[2] != 0 ? sqrt(4 * err0 / fabs(c[2])) : 0;
	}
	nr = poly_roots_in(c, deg, fmax(tmin, -bound), fmin(tmax, bound), roots);
	for (int i = 0; i < nr; i++) {
		double t = roots[i], c2[POLY_MAX_ORDER + 1];
		if (fabs(t) <= near)
			continue;
		/* polish: p expanded again around the root itself is well
		 * conditioned there (no cancellation against the far origin);
		 * two Newton steps on it move t onto the surface to rounding */
		for (int it = 0; it < 2; it++) {
			vec3 q = v3_madd(ro, rd, t);
			int d2 = poly_along_ray(o->g.psurf.coef, o->g.psurf.order, q, rd, c2);
			if (d2 <= 0 || c2[1] == 0)
				break;
			double dt = -c2[0] / c2[1];
			if (!(fabs(dt) <= 1e-3 * (fabs(t) + 1)))
				break; /* not a simple root nearby: keep the bracketed one */
			t += dt;
		}
		if (fabs(t) <= near || !(t > tmin && t < tmax))
			continue;
		n = push(buf, n, cap, o, t / dl, -INFINITY, INFINITY, 0, 0, 0);
	}
	return n;
}

static int hits_superell(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
			 struct hit *buf, int cap)
{
	double t[16];
	int nt = superell_hits(o->g.superell.e, o->g.superell.n, ro, rd, tmin, tmax, t, 16), n = 0;
	for (int i = 0; i < nt; i++)
		n = push(buf, n, cap, o, t[i], tmin, tmax, 0, 0, 0);
	return n;
}

static int hits_ovus(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
		     struct hit *buf, int cap)
{
	double t[6];
	int part[6];
	int nt = ovus_hits(&o->g.ovus, ro, rd, tmin, tmax, t, part, 6), n = 0;
	for (int i = 0; i < nt; i++)
		n = push(buf, n, cap, o, t[i], tmin, tmax, part[i], 0, 0);
	return n;
}

static int hits_sweep(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
		      struct hit *buf, int cap)
{
	struct sweep_hit sh[MAXH];
	int nt = sweep_hits(o->g.sweep, ro, rd, tmin, tmax, sh, cap < MAXH ? cap : MAXH), n = 0;
	for (int i = 0; i < nt; i++)
		n = push(buf, n, cap, o, sh[i].t, tmin, tmax, sh[i].seg, sh[i].u, 0);
	return n;
}

static int hits_blob(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
		     struct hit *buf, int cap)
{
	double t[16];
	int nt = blob_hits(o->g.blob, ro, rd, tmin, tmax, t, 16), n = 0;
	for (int i = 0; i < nt; i++)
		n = push(buf, n, cap, o, t[i], tmin, tmax, 0, 0, 0);
	return n;
}

/* prism, lathe, sor (render/shape_spline.h): part the segment or cap, u
 * the segment's parameter */
static int hits_spline(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
		       struct hit *buf, int cap)
{
	struct spline_hit sh[MAXH];
	int nt = spline_hits(o->kind, o->g.spline, ro, rd, tmin, tmax, sh, cap < MAXH ? cap : MAXH);
	int n = 0;
	for (int i = 0; i < nt; i++)
		n = push(buf, n, cap, o, sh[i].t, tmin, tmax, sh[i].part, sh[i].w, 0);
	return n;
}

/* ---- mesh: its own 4-wide BVH over triangles (render/bvh4.h) ----------- */

struct mesh_push {
	struct hit *buf;
	int n, cap;
	const struct robj *o;
	double tmin, tmax;
};

static void mesh_push_hit(void *user, double t, int tri, double b1, double b2)
{
	struct mesh_push *p = user;
	p->n = push(p->buf, p->n, p->cap, p->o, t, p->tmin, p->tmax, tri, b1, b2);
}

static int hits_mesh(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
		     struct hit *buf, int cap, bool nearest_only)
{
	const struct mesh_data *m = o->g.mesh.m;
	if (nearest_only) {
		double t, b1, b2;
		int tri;
		if (!bvh4_nearest(o->g.mesh.m4, m, ro, rd, tmin, tmax, &t, &tri, &b1, &b2))
			return 0;
		return push(buf, 0, cap < 1 ? cap : 1, o, t, tmin, tmax, tri, b1, b2);
	}
	struct mesh_push p = { buf, 0, cap, o, tmin, tmax };
	bvh4_all(o->g.mesh.m4, m, ro, rd, tmin, tmax, cap, mesh_push_hit, &p);
	return p.n;
}

bool shape_mesh_any(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax)
{
	return bvh4_any(o->g.mesh.m4, o->g.mesh.m, obj_point(o, ro), obj_dir(o, rd), tmin, tmax);
}

/* text (render/text.h): part 0 a side wall with the object-space normal
 * (u, v, 0), part 1 the z = 0 cap, part 2 the z = thickness cap */
static int hits_text(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
		     struct hit *buf, int cap)
{
	struct text_hit th[MAXH];
	int nt = text_hits(&o->g.text, ro, rd, tmin, tmax, th, cap < MAXH ? cap : MAXH);
	int n = 0;
	for (int i = 0; i < nt; i++) {
		int part = th[i].n.z < 0 ? 1 : (th[i].n.z > 0 ? 2 : 0);
		n = push(buf, n, cap, o, th[i].t, tmin, tmax, part, th[i].n.x, th[i].n.y);
	}
	return n;
}

/* isosurface (render/isosurface.h): its depths count world units, so the
 * direction goes in scaled by the world ray's length L; part is the
 * container face (0: the function's surface) */
static int hits_iso(const struct robj *o, vec3 ro, vec3 rd, double L, double tmin, double tmax,
		    struct hit *buf, int cap)
{
	struct iso_hit ih[ISO_MAX_TRACE + 2];
	int nt = iso_hits(o->g.iso, ro, v3_scale(rd, 1.0 / L), ih, ISO_MAX_TRACE + 2), n = 0;
	for (int i = 0; i < nt; i++)
		n = push(buf, n, cap, o, ih[i].s / L, tmin, tmax, ih[i].side, 0, 0);
	return n;
}

/* parametric (render/parametric.h): depths in world units as for the
 * isosurface; (u, v) kept for the normal */
static int hits_param(const struct robj *o, vec3 ro, vec3 rd, double L, double tmin, double tmax,
		      struct hit *buf, int cap)
{
	double s, u, v;
	if (!param_hit(o->g.param, ro, v3_scale(rd, 1.0 / L), &s, &u, &v))
		return 0;
	return push(buf, 0, cap, o, s / L, tmin, tmax, 0, u, v);
}

static int hits_hfield(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
		       struct hit *buf, int cap)
{
	struct hfield_hit hh[MAXH];
	int nt = hfield_hits(o->g.hfield, ro, rd, tmin, tmax, hh, cap < MAXH ? cap : MAXH);
	int n = 0;
	for (int i = 0; i < nt; i++)
		n = push(buf, n, cap, o, hh[i].t, tmin, tmax, hh[i].part, 0, 0);
	return n;
}

/* julia_fractal (render/julia.h): marched along the unit object-space
 * direction; outside CSG (nearest) only its first hit, as in POV-Ray; the
 * normal of the march's orbit rides in u, v */
static int hits_julia(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
		      struct hit *buf, int cap, bool nearest)
{
	struct julia_hit jh[MAXH];
	double L2 = v3_dot(rd, rd), k = 1, u, v;
	if (!(L2 > 0))
		return 0;
	if (L2 != 1.0) /* a unit direction as it is, as POV-Ray takes it */
		k = 1.0 / sqrt(L2);
	int nt = julia_hits(o->g.julia, ro, v3_scale(rd, k), tmax / k, !nearest, jh, cap < MAXH ? cap : MAXH);
	int n = 0;
	for (int i = 0; i < nt; i++) {
		julia_pack_normal(jh[i].n, &u, &v);
		n = push(buf, n, cap, o, jh[i].s * k, tmin, tmax, 0, u, v);
	}
	return n;
}

/* ---- dispatch ---------------------------------------------------------- */

static int leaf_hits2(const struct robj *o, vec3 p, vec3 d, double tmin, double tmax,
		      struct hit *buf, int cap, bool nearest)
{
	switch (o->kind) {
	case SHAPE_SPHERE: return hits_sphere(o, p, d, tmin, tmax, buf, cap);
	case SHAPE_BOX: return hits_box(o, p, d, tmin, tmax, buf, cap);
	case SHAPE_PLANE: return hits_plane(o, p, d, tmin, tmax, buf, cap);
	case SHAPE_CYLINDER:
	case SHAPE_CONE: return hits_cyl(o, p, d, tmin, tmax, buf, cap);
	case SHAPE_DISC: return hits_disc(o, p, d, tmin, tmax, buf, cap);
	case SHAPE_TORUS: return hits_torus(o, p, d, tmin, tmax, buf, cap);
	case SHAPE_TRIANGLE:
	case SHAPE_SMOOTH_TRIANGLE: return hits_tri(o, p, d, tmin, tmax, buf, cap);
	case SHAPE_POLYGON: return hits_poly(o, p, d, tmin, tmax, buf, cap);
	case SHAPE_POLY: return hits_psurf(o, p, d, tmin, tmax, buf, cap);
	case SHAPE_BLOB: return hits_blob(o, p, d, tmin, tmax, buf, cap);
	case SHAPE_TEXT: return hits_text(o, p, d, tmin, tmax, buf, cap);
	case SHAPE_SUPERELLIPSOID: return hits_superell(o, p, d, tmin, tmax, buf, cap);
	case SHAPE_OVUS: return hits_ovus(o, p, d, tmin, tmax, buf, cap);
	case SHAPE_SWEEP: return hits_sweep(o, p, d, tmin, tmax, buf, cap);
	case SHAPE_MESH: return hits_mesh(o, p, d, tmin, tmax, buf, cap, nearest);
	case SHAPE_PRISM: case SHAPE_LATHE: case SHAPE_SOR: return hits_spline(o, p, d, tmin, tmax, buf, cap);
	case SHAPE_HFIELD: return hits_hfield(o, p, d, tmin, tmax, buf, cap);
	case SHAPE_JULIA: return hits_julia(o, p, d, tmin, tmax, buf, cap, nearest);
	default: return 0;
	}
}

static int leaf_hits(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
		     struct hit *buf, int cap, bool nearest)
{
	int n = o->kind == SHAPE_ISOSURFACE
		? hits_iso(o, obj_point(o, ro), obj_dir(o, rd), v3_len(rd), tmin, tmax, buf, cap)
		: o->kind == SHAPE_PARAMETRIC
		? hits_param(o, obj_point(o, ro), obj_dir(o, rd), v3_len(rd), tmin, tmax, buf, cap)
		: leaf_hits2(o, obj_point(o, ro), obj_dir(o, rd), tmin, tmax, buf, cap, nearest);
	if (o->flags & OBJ_INVERSE)
		for (int i = 0; i < n; i++)
			buf[i].flip = true;
	return n;
}

static bool inside_at(const struct robj *o, vec3 P, vec3 d, bool tie);

static bool child_maybe(const struct robj *c, vec3 ro, vec3 id, double tmin, double tmax)
{
	if (!c->bounded)
		return true;
	float lo[3] = { (float)c->lo.x, (float)c->lo.y, (float)c->lo.z };
	float hi[3] = { (float)c->hi.x, (float)c->hi.y, (float)c->hi.z };
	/* float rounding is to nearest: widen by one float step */
	for (int i = 0; i < 3; i++) {
		lo[i] = nextafterf(lo[i], -INFINITY);
		hi[i] = nextafterf(hi[i], INFINITY);
	}
	double te;
	return shape_slab(lo, hi, ro, id, tmin, tmax, &te);
}

int shape_hits(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
	       struct hit *buf, int cap)
{
	if (o->kind < SHAPE_UNION)
		return leaf_hits(o, ro, rd, tmin, tmax, buf, cap, false);
	size_t nc = o->g.csg.n;
	struct robj *const *ch = o->g.csg.child;
	vec3 id = shape_inv_dir(rd);
	int n = 0;
	/* An inverted CSG is its De Morgan dual over inverted children, as in
	 * POV-Ray: inverse(union or merge) = intersection of the inverses,
	 * inverse(intersection) = merge of the inverses.  So a subtracted
	 * union loses the walls that lie inside its other members. */
	bool oinv = (o->flags & OBJ_INVERSE) != 0;
	enum shape_kind kind = o->kind;
	if (oinv)
		kind = kind == SHAPE_INTERSECTION ? SHAPE_MERGE : SHAPE_INTERSECTION;
	for (size_t i = 0; i < nc; i++) {
		if (ch[i]->flags & OBJ_NO_SURFACE)
			continue; /* a clipping object: it only limits the others */
		if (!child_maybe(ch[i], ro, id, tmin, tmax))
			continue;
		int start = n;
		n += shape_hits(ch[i], ro, rd, tmin, tmax, buf + n, cap - n);
		bool inv = ch[i]->kind >= SHAPE_UNION && (ch[i]->flags & OBJ_INVERSE) != 0;
		if (kind == SHAPE_UNION) {
			if (inv)
				for (int k = start; k < n; k++)
					buf[k].flip = !buf[k].flip;
			continue;
		}
		int w = start;
		double rom = v3_maxabs(ro), rdm = v3_maxabs(rd);
		for (int k = start; k < n; k++) {
			vec3 P = v3_madd(ro, rd, buf[k].t);
			/* the hit's error bound along the ray (shape_nearest's
			 * tie window): a face of another child within it is
			 * coincident with this one */
			vec3 d = v3_scale(rd, 16 * DBL_EPSILON * (rom + fabs(buf[k].t) * rdm + o->mag) / rdm);
			bool keep = true;
			for (size_t j = 0; j < nc && keep; j++) {
				if (j == i)
					continue;
				bool in = inside_at(ch[j], P, d, true) != oinv;
				if (kind == SHAPE_MERGE)
					keep = !in;
				else
					keep = in;
			}
			if (keep) {
				buf[w] = buf[k];
				if (inv)
					buf[w].flip = !buf[w].flip;
				w++;
			}
		}
		n = w;
	}
	return n;
}

bool shape_nearest(const struct robj *o, vec3 ro, vec3 rd, double tmin, double tmax,
		   struct hit *h)
{
	if (o->kind == SHAPE_SPHERE && o->xk != XK_MATRIX) {
		/* the common case without the hit buffer: exactly what
		 * hits_sphere and the pick below give (t0 <= t1, first wins) */
		struct hit b2[2];
		int n2 = hits_sphere(o, obj_point(o, ro), rd, tmin, tmax, b2, 2);
		if (n2 == 0)
			return false;
		*h = b2[0];
		if (n2 == 2 && b2[1].t < b2[0].t)
			*h = b2[1];
		h->flip = (o->flags & OBJ_INVERSE) != 0;
		return true;
	}
	struct hit buf[MAXH];
	int n;
	if (o->kind < SHAPE_UNION)
		n = leaf_hits(o, ro, rd, tmin, tmax, buf, MAXH, true);
	else
		n = shape_hits(o, ro, rd, tmin, tmax, buf, MAXH);
	if (n == 0)
		return false;
	/* coincident surfaces: a hit within the error bound of the nearest
	 * one so far is a tie, which the first found (the first child) wins,
	 * whatever rounding did at this scale (trace.c's struct nearest) */
	int best = 0;
	double rom = v3_maxabs(ro), rdm = v3_maxabs(rd);
	for (int i = 1; i < n; i++) {
		double w = 16 * DBL_EPSILON * (rom + fabs(buf[best].t) * rdm + o->mag) / rdm;
		if (buf[i].t < buf[best].t - w)
			best = i;
	}
	*h = buf[best];
	return true;
}

void shape_normals(const struct hit *h, vec3 P, vec3 *ns, vec3 *ng)
{
	const struct robj *o = h->obj;
	vec3 p = obj_point(o, P), n = v3(0, 1, 0), s;
	switch (o->kind) {
	case SHAPE_SPHERE:
		n = v3_norm(v3_sub(p, o->g.sphere.c));
		break;
	case SHAPE_BOX: {
		int ax = h->part / 2;
		double sg = (h->part & 1) ? 1.0 : -1.0;
		n = v3(ax == 0 ? sg : 0, ax == 1 ? sg : 0, ax == 2 ? sg : 0);
		break;
	}
	case SHAPE_PLANE:
		n = o->g.plane.n;
		break;
	case SHAPE_CYLINDER:
	case SHAPE_CONE: {
		vec3 ax = o->g.cyl.axis;
		if (h->part == 1) {
			n = v3_neg(ax);
		} else if (h->part == 2) {
			n = ax;
		} else {
			vec3 w = v3_sub(p, o->g.cyl.base);
			double s_ = v3_dot(w, ax);
			vec3 rad = v3_norm(v3_madd(w, ax, -s_));
			if (o->kind == SHAPE_CONE) {
				double k = (o->g.cyl.r1 - o->g.cyl.r0) / o->g.cyl.len;
				n = v3_norm(v3_madd(rad, ax, -k));
			} else {
				n = rad;
			}
		}
		break;
	}
	case SHAPE_DISC:
		n = o->g.disc.n;
		break;
	case SHAPE_TORUS: {
		double R = o->g.torus.R;
		vec3 c = v3_norm(v3(p.x, 0, p.z));
		n = v3_norm(v3_sub(p, v3_scale(c, R)));
		break;
	}
	case SHAPE_POLY:
		n = v3_norm(poly_gradient(o->g.psurf.coef, o->g.psurf.order, p));
		break;
	case SHAPE_BLOB:
		n = v3_norm(v3_neg(blob_gradient(o->g.blob, p)));
		break;
	case SHAPE_TEXT:
		n = h->part == 1 ? v3(0, 0, -1) : (h->part == 2 ? v3(0, 0, 1) : v3(h->u, h->v, 0));
		break;
	case SHAPE_SUPERELLIPSOID:
		n = v3_norm(superell_gradient(o->g.superell.e, o->g.superell.n, p));
		break;
	case SHAPE_OVUS:
		n = ovus_normal(&o->g.ovus, h->part, p);
		break;
	case SHAPE_SWEEP:
		n = sweep_normal(o->g.sweep, h->part, h->u, p);
		break;
	case SHAPE_ISOSURFACE:
		n = iso_normal(o->g.iso, p, h->part);
		break;
	case SHAPE_JULIA:
		n = julia_unpack_normal(h->u, h->v);
		break;
	case SHAPE_PARAMETRIC:
		n = v3_norm(param_normal(o->g.param, h->u, h->v));
		break;
	case SHAPE_TRIANGLE:
		n = o->g.tri.ng;
		break;
	case SHAPE_PRISM: case SHAPE_LATHE: case SHAPE_SOR:
		n = spline_normal(o->kind, o->g.spline, h->part, h->u, p);
		break;
	case SHAPE_SMOOTH_TRIANGLE: {
		double b1 = h->u, b2 = h->v, b0 = 1 - b1 - b2;
		s = v3_add(v3_add(v3_scale(o->g.tri.n[0], b0), v3_scale(o->g.tri.n[1], b1)),
			   v3_scale(o->g.tri.n[2], b2));
		*ng = world_normal(o, o->g.tri.ng);
		*ns = world_normal(o, v3_norm(s));
		if (h->flip) {
			*ng = v3_neg(*ng);
			*ns = v3_neg(*ns);
		}
		return;
	}
	case SHAPE_POLYGON:
		n = o->g.poly.n;
		break;
	case SHAPE_HFIELD: {
		vec3 cn[4];
		double wt[4];
		if (hfield_normal_parts(o->g.hfield, p, h->part, cn, wt) == 1) {
			n = cn[0];
			break;
		}
		/* smooth: the corners' world normals blended (POV-Ray's order) */
		s = v3(0, 0, 0);
		for (int i = 0; i < 4; i++)
			s = v3_madd(s, world_normal(o, v3_norm(cn[i])), wt[i]);
		n = v3_norm(s);
		*ns = *ng = h->flip ? v3_neg(n) : n;
		return;
	}
	case SHAPE_MESH: {
		const struct mesh_data *m = o->g.mesh.m;
		const struct mesh_tri *t = &m->tris[h->part];
		vec3 a = m->vertices[t->v[0]], b = m->vertices[t->v[1]], c = m->vertices[t->v[2]];
		n = v3_norm(v3_cross(v3_sub(a, b), v3_sub(c, b)));
		*ng = world_normal(o, n);
		*ns = *ng;
		if (m->normals && t->n[0] >= 0 && t->n[1] >= 0 && t->n[2] >= 0) {
			double b1 = h->u, b2 = h->v, b0 = 1 - b1 - b2;
			s = v3_add(v3_add(v3_scale(v3_norm(m->normals[t->n[0]]), b0),
					  v3_scale(v3_norm(m->normals[t->n[1]]), b1)),
				   v3_scale(v3_norm(m->normals[t->n[2]]), b2));
			*ns = world_normal(o, v3_norm(s));
		}
		if (h->flip) {
			*ng = v3_neg(*ng);
			*ns = v3_neg(*ns);
		}
		return;
	}
	default:
		break;
	}
	n = world_normal(o, n);
	if (h->flip)
		n = v3_neg(n);
	*ns = n;
	*ng = n;
}

static bool mesh_inside(const struct robj *o, vec3 p)
{
	const struct mesh_data *m = o->g.mesh.m;
	if (!m->has_inside_vector)
		return false;
	struct hit buf[MAXH];
	/* p is already in object space here */
	struct robj tmp; /* o may lack its matrix (ROBJ_SIZE_NO_XF) */
	memcpy(&tmp, o, ROBJ_SIZE_NO_XF);
	tmp.xk = XK_NONE;
	int n = hits_mesh(&tmp, p, m->inside_vector, 0, INFINITY, buf, MAXH, false);
	return (n & 1) != 0;
}

static bool leaf_inside(const struct robj *o, vec3 P)
{
	bool in = false;
	vec3 p = obj_point(o, P);
	switch (o->kind) {
	case SHAPE_SPHERE: {
		vec3 f = v3_sub(p, o->g.sphere.c);
		in = v3_dot(f, f) < o->g.sphere.r * o->g.sphere.r;
		break;
	}
	case SHAPE_BOX:
		in = p.x >= o->g.box.lo.x && p.x <= o->g.box.hi.x && p.y >= o->g.box.lo.y &&
		     p.y <= o->g.box.hi.y && p.z >= o->g.box.lo.z && p.z <= o->g.box.hi.z;
		break;
	case SHAPE_PLANE:
		in = v3_dot(o->g.plane.n, p) <= o->g.plane.d;
		break;
	case SHAPE_CYLINDER:
	case SHAPE_CONE: {
		vec3 w = v3_sub(p, o->g.cyl.base);
		double s = v3_dot(w, o->g.cyl.axis);
		if (s >= 0 && s <= o->g.cyl.len) {
			vec3 rad = v3_madd(w, o->g.cyl.axis, -s);
			double rr = o->g.cyl.r0 + (o->g.cyl.r1 - o->g.cyl.r0) * (s / o->g.cyl.len);
			in = v3_dot(rad, rad) <= rr * rr;
		}
		break;
	}
	case SHAPE_DISC:
		in = v3_dot(o->g.disc.n, v3_sub(p, o->g.disc.c)) < 0;
		break;
	case SHAPE_TORUS: {
		double R = o->g.torus.R, r = o->g.torus.r;
		double q = sqrt(p.x * p.x + p.z * p.z) - R;
		in = q * q + p.y * p.y < r * r;
		break;
	}
	case SHAPE_MESH:
		in = mesh_inside(o, p);
		break;
	case SHAPE_POLY:
		in = poly_value(o->g.psurf.coef, o->g.psurf.order, p) < 0;
		break;
	case SHAPE_BLOB:
		in = blob_field(o->g.blob, p) > o->g.blob->threshold;
		break;
	case SHAPE_TEXT:
		in = text_inside(&o->g.text, p);
		break;
	case SHAPE_PRISM: case SHAPE_LATHE: case SHAPE_SOR:
		in = spline_inside(o->kind, o->g.spline, p);
		break;
	case SHAPE_ISOSURFACE:
		in = iso_inside(o->g.iso, p);
		break;
	case SHAPE_HFIELD:
		in = hfield_inside(o->g.hfield, p);
		break;
	case SHAPE_OVUS:
		in = ovus_inside(&o->g.ovus, p);
		break;
	case SHAPE_SWEEP:
		in = sweep_inside(o->g.sweep, p);
		break;
	case SHAPE_JULIA:
		in = julia_inside(o->g.julia, p);
		break;
	case SHAPE_SUPERELLIPSOID:
		in = fabs(p.x) <= 1 && fabs(p.y) <= 1 && fabs(p.z) <= 1 &&
		     superell_value(o->g.superell.e, o->g.superell.n, p) < 0;
		break;
	default:
		in = false;
		break;
	}
	return in;
}

/* Inside o at P; with tie, a leaf whose surface P lies on within the
 * displacement d (P - d or P + d inside it) counts as containing P, as
 * the boundary of a box or plane does: coincident faces in CSG are then
 * decided by that rule, not by how P rounded at this scale. */
static bool inside_at(const struct robj *o, vec3 P, vec3 d, bool tie)
{
	bool in = false;
	if (o->kind >= SHAPE_UNION) {
		size_t nc = o->g.csg.n;
		if (o->kind == SHAPE_INTERSECTION) {
			in = true;
			for (size_t i = 0; i < nc && in; i++)
				in = inside_at(o->g.csg.child[i], P, d, tie);
		} else {
			for (size_t i = 0; i < nc && !in; i++)
				in = inside_at(o->g.csg.child[i], P, d, tie);
		}
	} else {
		in = leaf_inside(o, P);
		if (!in && tie)
			in = leaf_inside(o, v3_add(P, d)) || leaf_inside(o, v3_sub(P, d));
	}
	if (o->flags & OBJ_INVERSE)
		in = !in;
	return in;
}

bool shape_inside(const struct robj *o, vec3 P)
{
	return inside_at(o, P, v3(0, 0, 0), false);
}

