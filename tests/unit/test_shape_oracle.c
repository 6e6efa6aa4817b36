/* test_shape_oracle.c - the intersection code against a binary128 oracle at
 * every scale (issue #6 part 4).
 *
 * The oracle is written here in __float128 arithmetic alone (square root
 * by Newton's method), so no extra library is linked.  It is fed the exact
 * double inputs the renderer sees (origin, unit direction, object
 * parameters), so input rounding is not counted against the renderer, and
 * it uses the stable formulations itself (NUMERICS.md 8).
 *
 * Rays: object scale s log-uniform in 1e-12..1e12; the ray origin within s
 * of the (camera-centred) world origin; the object at a distance
 * D = s * 10^U(0.3, 12) from it, so offsets reach 1e12 object sizes; aimed
 * at a random point of the object's silhouette away from the rim.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "lower/rform.h"
#include "strahl/lower.h"
#include "render/blob.h"
#include "render/shape.h"
#include "render/trace.h"
#include "math/xform.h"
#include "util/arena.h"
#include "render_fixtures.h"

__extension__ typedef __float128 q128;

/* ---- deterministic random numbers ----------------------------------- */

static uint64_t rng_state;

static uint64_t rng_next(void)
{
	uint64_t z = (rng_state += 0x9E3779B97F4A7C15ull);
	z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
	z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
	return z ^ (z >> 31);
}

static double urand(void) { return (double)(rng_next() >> 11) * 0x1.0p-53; }
static double srand1(void) { return 2 * urand() - 1; }
static double log_uniform(double lo, double hi) { return lo * pow(hi / lo, urand()); }

static vec3 rand_unit(void)
{
	for (;;) {
		vec3 v = v3(srand1(), srand1(), srand1());
		double l = v3_len(v);
		if (l > 0.1 && l <= 1)
			return v3_scale(v, 1 / l);
	}
}

/* ---- binary128 helpers ------------------------------------------------ */

typedef struct {
	q128 x, y, z;
} qv;

static qv qv_of(vec3 a)
{
	qv r = { (q128)a.x, (q128)a.y, (q128)a.z };
	return r;
}

static qv qv_sub(qv a, qv b)
{
	qv r = { a.x - b.x, a.y - b.y, a.z - b.z };
	return r;
}

static qv qv_madd(qv a, qv b, q128 s)
{
	qv r = { a.x + b.x * s, a.y + b.y * s, a.z + b.z * s };
	return r;
}

static q128 qv_dot(qv a, qv b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static q128 qabs(q128 x) { return x < 0 ? -x : x; }
static q128 qcomp(qv a, int i) { return i == 0 ? a.x : i == 1 ? a.y : a.z; }

/* square root: a double seed, then Newton steps (quadratic convergence
 * from 53 bits: two steps reach binary128's 113) */
static q128 qsqrt(q128 x)
{
	if (!(x > 0))
		return 0;
	q128 y = (q128)sqrt((double)x);
	if (!(y > 0)) /* below double's range: scale */
		y = (q128)sqrt((double)(x * (q128)0x1p200)) / (q128)0x1p100;
	for (int i = 0; i < 3; i++)
		y = (y + x / y) / 2;
	return y;
}

/* error of t in units of the last place of the oracle's t* */
static double ulps(double t, q128 ts)
{
	double td = (double)ts;
	int e;
	frexp(td, &e);
	double ulp = ldexp(1.0, e - 53);
	return (double)qabs((q128)t - ts) / ulp;
}

/* nearest positive root of a t^2 - 2 b t + c = 0 given disc = a * (r^2 -
 * l^2) >= 0, stable pair; returns < 0 when none */
static q128 q_nearest(q128 a, q128 b, q128 c, q128 disc)
{
	q128 sq = qsqrt(disc);
	q128 q = b + (b < 0 ? -sq : sq);
	q128 t0 = q != 0 ? c / q : 0, t1 = q / a;
	if (t0 > t1) {
		q128 x = t0;
		t0 = t1;
		t1 = x;
	}
	return t0 > 0 ? t0 : t1 > 0 ? t1 : -1;
}

/* ---- the objects ------------------------------------------------------- */

static struct robj leaf(enum shape_kind k)
{
	struct robj o;
	memset(&o, 0, sizeof o);
	o.kind = k;
	o.xk = XK_NONE;
	return o;
}

static double nearest(const struct robj *o, vec3 ro, vec3 rd)
{
	struct hit h;
	if (!shape_nearest(o, ro, rd, 0, INFINITY, &h))
		return -1;
	return h.t;
}

struct ray_case {
	double s; /* object scale */
	vec3 ro, rd;
	vec3 c;   /* object centre */
};

/* a ray from near the world origin to a point at distance D, aimed within
 * `aim` object sizes of the centre, perpendicular to the ray */
static struct ray_case make_ray(double aim)
{
	struct ray_case r;
	r.s = log_uniform(1e-12, 1e12);
	double D = r.s * pow(10, 0.3 + 11.7 * urand());
	r.ro = v3_scale(v3(srand1(), srand1(), srand1()), r.s);
	vec3 u = rand_unit();
	r.c = v3_madd(r.ro, u, D);
	/* a random offset perpendicular to u, uniform in area */
	vec3 w = rand_unit();
	w = v3_norm(v3_madd(w, u, -v3_dot(w, u)));
	double rad = aim * r.s * sqrt(urand());
	vec3 target = v3_madd(r.c, w, rad);
	r.rd = v3_norm(v3_sub(target, r.ro));
	return r;
}

#define NRAYS 20000

static void sphere_oracle__random_rays_at_every_scale__within_16_ulps(void **st)
{
	(void)st;
	rng_state = 1;
	double worst = 0;
	for (int i = 0; i < NRAYS; i++) {
		struct ray_case rc = make_ray(0.9);
		struct robj o = leaf(SHAPE_SPHERE);
		o.g.sphere.c = rc.c;
		o.g.sphere.r = rc.s;
		double t = nearest(&o, rc.ro, rc.rd);
		qv f = qv_sub(qv_of(rc.ro), qv_of(rc.c)), d = qv_of(rc.rd);
		q128 a = qv_dot(d, d), b = -qv_dot(f, d);
		qv fp = qv_madd(f, d, b / a);
		q128 l = qsqrt(qv_dot(fp, fp)), r = (q128)rc.s;
		q128 ts = q_nearest(a, b, qv_dot(f, f) - r * r, a * (r - l) * (r + l));
		assert_true(ts > 0);
		assert_true(t > 0);
		worst = fmax(worst, ulps(t, ts));
	}
	print_message("sphere: worst %.2f ulps\n", worst);
	assert_true(worst <= 16);
}

static void box_oracle__random_rays_and_axis_parallel_rays__within_16_ulps(void **st)
{
	(void)st;
	rng_state = 2;
	double worst = 0;
	for (int i = 0; i < NRAYS; i++) {
		struct ray_case rc = make_ray(0.6);
		struct robj o = leaf(SHAPE_BOX);
		vec3 h = v3(rc.s, rc.s * 0.7, rc.s * 1.3);
		o.g.box.lo = v3_sub(rc.c, h);
		o.g.box.hi = v3_add(rc.c, h);
		if (i % 4 == 0) { /* axis-parallel: along the largest component */
			vec3 d = rc.rd;
			int ax = fabs(d.x) >= fabs(d.y) && fabs(d.x) >= fabs(d.z) ? 0 : fabs(d.y) >= fabs(d.z) ? 1 : 2;
			rc.rd = v3(ax == 0 ? copysign(1, d.x) : 0, ax == 1 ? copysign(1, d.y) : 0,
				   ax == 2 ? copysign(1, d.z) : 0);
			/* move the origin into the box's shadow on that axis */
			rc.ro = v3(ax == 0 ? rc.ro.x : rc.c.x + 0.5 * h.x * srand1(),
				   ax == 1 ? rc.ro.y : rc.c.y + 0.5 * h.y * srand1(),
				   ax == 2 ? rc.ro.z : rc.c.z + 0.5 * h.z * srand1());
		}
		double t = nearest(&o, rc.ro, rc.rd);
		qv ro = qv_of(rc.ro), d = qv_of(rc.rd), lo = qv_of(o.g.box.lo), hi = qv_of(o.g.box.hi);
		q128 tn = -1e300, tf = 1e300;
		for (int k = 0; k < 3; k++) {
			q128 dk = qcomp(d, k), ok = qcomp(ro, k);
			if (dk == 0)
				continue;
			q128 t0 = (qcomp(lo, k) - ok) / dk, t1 = (qcomp(hi, k) - ok) / dk;
			if (t0 > t1) {
				q128 x = t0;
				t0 = t1;
				t1 = x;
			}
			if (t0 > tn)
				tn = t0;
			if (t1 < tf)
				tf = t1;
		}
		assert_true(tn <= tf && tn > 0);
		assert_true(t > 0);
		worst = fmax(worst, ulps(t, tn));
	}
	print_message("box: worst %.2f ulps\n", worst);
	assert_true(worst <= 16);
}

static void plane_oracle__random_rays_at_every_scale__within_16_ulps(void **st)
{
	(void)st;
	rng_state = 3;
	double worst = 0;
	for (int i = 0; i < NRAYS; i++) {
		struct ray_case rc = make_ray(0.2);
		struct robj o = leaf(SHAPE_PLANE);
		/* a plane through the centre, facing the ray within 60 degrees */
		vec3 n;
		do
			n = rand_unit();
		while (fabs(v3_dot(n, rc.rd)) < 0.5);
		o.g.plane.n = n;
		o.g.plane.d = v3_dot(n, rc.c);
		double t = nearest(&o, rc.ro, rc.rd);
		qv nn = qv_of(n);
		q128 ts = ((q128)o.g.plane.d - qv_dot(nn, qv_of(rc.ro))) / qv_dot(nn, qv_of(rc.rd));
		assert_true(ts > 0);
		assert_true(t > 0);
		worst = fmax(worst, ulps(t, ts));
	}
	print_message("plane: worst %.2f ulps\n", worst);
	assert_true(worst <= 16);
}

/* cylinder (k = 0) and cone side: |x_perp|^2 = (r0 + k s)^2 */
static q128 q_cyl_side(qv w, qv d, qv ax, q128 r0, q128 k, q128 h)
{
	q128 wa = qv_dot(w, ax), da = qv_dot(d, ax);
	qv wp = qv_madd(w, ax, -wa), dp = qv_madd(d, ax, -da);
	q128 rw = r0 + k * wa;
	q128 A = qv_dot(dp, dp) - k * k * da * da;
	q128 B = qv_dot(wp, dp) - k * da * rw;
	q128 C = qv_dot(wp, wp) - rw * rw;
	q128 disc = B * B - A * C;
	if (disc < 0)
		return -1;
	q128 sq = qsqrt(disc);
	q128 t0 = (-B - sq) / A, t1 = (-B + sq) / A;
	if (t0 > t1) {
		q128 x = t0;
		t0 = t1;
		t1 = x;
	}
	q128 best = -1;
	q128 ts[2] = { t0, t1 };
	for (int i = 1; i >= 0; i--) {
		q128 s = wa + ts[i] * da;
		if (ts[i] > 0 && s >= 0 && s <= h && r0 + k * s >= 0)
			best = ts[i];
	}
	return best;
}

static void cylinder_and_cone_oracle__side_hits_at_every_scale__within_16_ulps(void **st)
{
	(void)st;
	rng_state = 4;
	double worst[2] = { 0, 0 };
	int counted[2] = { 0, 0 };
	for (int i = 0; i < 2 * NRAYS; i++) {
		int cone = i & 1;
		struct ray_case rc = make_ray(0.5);
		struct robj o = leaf(cone ? SHAPE_CONE : SHAPE_CYLINDER);
		o.flags = OBJ_OPEN;
		/* axis roughly perpendicular to the ray, so the side is hit */
		vec3 ax = rand_unit();
		ax = v3_norm(v3_madd(ax, rc.rd, -v3_dot(ax, rc.rd)));
		double h = 2 * rc.s;
		o.g.cyl.axis = ax;
		o.g.cyl.base = v3_madd(rc.c, ax, -0.5 * h);
		o.g.cyl.len = h;
		o.g.cyl.r0 = rc.s;
		o.g.cyl.r1 = cone ? 0.25 * rc.s : rc.s;
		double t = nearest(&o, rc.ro, rc.rd);
		qv w = qv_sub(qv_of(rc.ro), qv_of(o.g.cyl.base));
		q128 k = cone ? ((q128)o.g.cyl.r1 - (q128)o.g.cyl.r0) / (q128)h : 0;
		q128 ts = q_cyl_side(w, qv_of(rc.rd), qv_of(ax), (q128)o.g.cyl.r0, k, (q128)h);
		if (!(ts > 0))
			continue;
		assert_true(t > 0);
		counted[cone]++;
		worst[cone] = fmax(worst[cone], ulps(t, ts));
	}
	print_message("cylinder: worst %.2f ulps (%d rays), cone: %.2f ulps (%d rays)\n", worst[0],
		      counted[0], worst[1], counted[1]);
	assert_true(counted[0] > NRAYS / 2 && counted[1] > NRAYS / 2);
	assert_true(worst[0] <= 16);
	assert_true(worst[1] <= 16);
}

/* the torus quartic at p + t d in binary128 and its derivative */
static void q_torus(qv p, qv d, q128 R, q128 r, q128 t, q128 *f, q128 *df)
{
	qv x = qv_madd(p, d, t);
	q128 e = qv_dot(x, x) + R * R - r * r;
	q128 de = 2 * qv_dot(x, d);
	q128 g = x.x * x.x + x.z * x.z, dg = 2 * (x.x * d.x + x.z * d.z);
	*f = e * e - 4 * R * R * g;
	*df = 2 * e * de - 4 * R * R * dg;
}

static void torus_oracle__roots_polished_in_binary128__within_64_ulps(void **st)
{
	(void)st;
	rng_state = 5;
	double worst = 0;
	int counted = 0;
	for (int i = 0; i < NRAYS; i++) {
		struct ray_case rc = make_ray(1.2);
		struct robj o = leaf(SHAPE_TORUS);
		o.xk = XK_TRANSLATE;
		o.off = rc.c;
		o.g.torus.R = rc.s;
		o.g.torus.r = rc.s * (0.1 + 0.5 * urand());
		struct hit hb[8];
		int n = shape_hits(&o, rc.ro, rc.rd, 0, INFINITY, hb, 8);
		/* object space, as the renderer computes it */
		vec3 p = v3_sub(rc.ro, rc.c);
		qv qp = qv_of(p), qd = qv_of(rc.rd);
		q128 R = (q128)o.g.torus.R, r = (q128)o.g.torus.r;
		for (int k = 0; k < n; k++) {
			q128 t = (q128)hb[k].t, f, df;
			for (int it = 0; it < 60; it++) {
				q_torus(qp, qd, R, r, t, &f, &df);
				if (df == 0)
					break;
				q128 nt = t - f / df;
				if (nt == t)
					break;
				t = nt;
			}
			/* skip near-tangent roots, whose conditioning is the problem's */
			q_torus(qp, qd, R, r, t, &f, &df);
			q128 scale = R * R * R * R * 16;
			if (qabs(df) * qabs(t) < scale * (q128)1e-3)
				continue;
			counted++;
			worst = fmax(worst, ulps(hb[k].t, t));
		}
	}
	print_message("torus: worst %.2f ulps (%d roots)\n", worst, counted);
	assert_true(counted > NRAYS);
	assert_true(worst <= 64);
}

static void torus__tangent_ray_on_the_top__finds_the_double_root(void **st)
{
	(void)st;
	/* y = r touches the tube's top circle at x = +-R: double roots */
	static const double scales[] = { 1e-12, 1e-6, 1, 3, 1e6, 1e12 };
	for (size_t i = 0; i < sizeof scales / sizeof scales[0]; i++) {
		double s = scales[i];
		struct robj o = leaf(SHAPE_TORUS);
		o.g.torus.R = s;
		o.g.torus.r = 0.25 * s;
		struct hit hb[8];
		int n = shape_hits(&o, v3(-5 * s, 0.25 * s, 0), v3(1, 0, 0), 0, INFINITY, hb, 8);
		assert_true(n >= 2);
		double tmin = INFINITY;
		for (int k = 0; k < n; k++)
			tmin = fmin(tmin, hb[k].t);
		assert_near(tmin, 4 * s, 1e-6 * s);
	}
}

/* ---- triangles: watertight at shared edges and vertices --------------- */

static void triangles__rays_through_edges_and_vertices_of_closed_mesh__never_escape(void **st)
{
	(void)st;
	rng_state = 6;
	/* an octahedron: 6 vertices, 8 faces, 12 shared edges */
	int faces[8][3] = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 },
			    { 2, 0, 5 }, { 1, 2, 5 }, { 3, 1, 5 }, { 0, 3, 5 } };
	int edges[12][2] = { { 0, 2 }, { 2, 1 }, { 1, 3 }, { 3, 0 }, { 0, 4 }, { 1, 4 },
			     { 2, 4 }, { 3, 4 }, { 0, 5 }, { 1, 5 }, { 2, 5 }, { 3, 5 } };
	int escaped = 0, rays = 0;
	for (int i = 0; i < 20000; i++) {
		double s = log_uniform(1e-12, 1e12);
		vec3 c = v3_scale(v3(srand1(), srand1(), srand1()), s * pow(10, 12 * urand()));
		vec3 v[6];
		for (int k = 0; k < 6; k++) {
			vec3 e = v3(k == 0 ? 1 : k == 1 ? -1 : 0, k == 2 ? 1 : k == 3 ? -1 : 0,
				    k == 4 ? 1 : k == 5 ? -1 : 0);
			/* irregular vertices so that edges are not axis-aligned */
			v[k] = v3_madd(c, v3_add(e, v3_scale(rand_unit(), 0.3)), s);
		}
		vec3 X;
		if (i % 3 == 0) {
			X = v[rng_next() % 6];
		} else {
			int *e = edges[rng_next() % 12];
			double a = urand();
			X = v3_add(v3_scale(v[e[0]], 1 - a), v3_scale(v[e[1]], a));
		}
		/* enter the solid at X: from a far origin, towards the inside */
		vec3 cen = v3(0, 0, 0);
		for (int k = 0; k < 6; k++)
			cen = v3_add(cen, v3_scale(v3_sub(v[k], c), 1.0 / 6));
		cen = v3_add(cen, c);
		vec3 u = v3_norm(v3_madd(v3_sub(cen, X), rand_unit(), 0.3 * s));
		vec3 ro = v3_madd(X, u, -s * pow(10, 6 * urand()));
		int hits = 0;
		for (int f = 0; f < 8; f++) {
			struct robj o = leaf(SHAPE_TRIANGLE);
			for (int k = 0; k < 3; k++)
				o.g.tri.p[k] = v[faces[f][k]];
			struct hit hb[2];
			hits += shape_hits(&o, ro, u, 0, INFINITY, hb, 2);
		}
		rays++;
		if (hits < 2)
			escaped++;
	}
	print_message("triangles: %d of %d rays escaped\n", escaped, rays);
	assert_int_equal(escaped, 0);
}

/* ---- secondary rays never hit their own surface at t ~ 0 ---------------- */

static struct robj random_shape(int kind, double s, vec3 c)
{
	struct robj o;
	switch (kind) {
	case 0:
		o = leaf(SHAPE_SPHERE);
		o.g.sphere.c = c;
		o.g.sphere.r = s;
		break;
	case 1:
		o = leaf(SHAPE_BOX);
		o.g.box.lo = v3_sub(c, v3(s, 0.7 * s, 1.3 * s));
		o.g.box.hi = v3_add(c, v3(s, 0.7 * s, 1.3 * s));
		break;
	case 2:
	case 3:
		o = leaf(kind == 2 ? SHAPE_CYLINDER : SHAPE_CONE);
		o.g.cyl.axis = rand_unit();
		o.g.cyl.base = v3_madd(c, o.g.cyl.axis, -s);
		o.g.cyl.len = 2 * s;
		o.g.cyl.r0 = s;
		o.g.cyl.r1 = kind == 2 ? s : 0.3 * s;
		break;
	case 4:
		o = leaf(SHAPE_PLANE);
		o.g.plane.n = rand_unit();
		o.g.plane.d = v3_dot(o.g.plane.n, c);
		break;
	case 5:
		o = leaf(SHAPE_TORUS);
		o.xk = XK_TRANSLATE;
		o.off = c;
		o.g.torus.R = s;
		o.g.torus.r = 0.35 * s;
		break;
	case 6:
		o = leaf(SHAPE_TRIANGLE);
		for (int k = 0; k < 3; k++)
			o.g.tri.p[k] = v3_madd(c, rand_unit(), 1.5 * s);
		o.g.tri.ng = v3_norm(v3_cross(v3_sub(o.g.tri.p[1], o.g.tri.p[0]),
					      v3_sub(o.g.tri.p[2], o.g.tri.p[0])));
		break;
	default:
		o = leaf(SHAPE_DISC);
		o.g.disc.c = c;
		o.g.disc.n = rand_unit();
		o.g.disc.r2 = s * s;
		o.g.disc.h2 = 0.04 * s * s;
		break;
	}
	o.mag = v3_maxabs(c) + 2 * s;
	return o;
}

#define NSELF 100000

static void secondary_rays__from_random_hit_points_at_every_scale__never_hit_themselves(void **st)
{
	(void)st;
	rng_state = 7;
	static const double scales[] = { 1e-12, 1e-8, 1e-4, 1, 1e4, 1e8, 1e12 };
	for (size_t si = 0; si < sizeof scales / sizeof scales[0]; si++) {
		double s = scales[si];
		int self = 0, points = 0;
		for (int i = 0; points < NSELF && i < 4 * NSELF; i++) {
			int kind = i % 8;
			double D = s * pow(10, 0.5 + 5.5 * urand());
			vec3 ro = v3_scale(v3(srand1(), srand1(), srand1()), s);
			vec3 c = v3_madd(ro, rand_unit(), D);
			struct robj o = random_shape(kind, s, c);
			vec3 target = v3_madd(c, rand_unit(), s * 0.9 * urand());
			vec3 rd = v3_norm(v3_sub(target, ro));
			struct hit h;
			if (!shape_nearest(&o, ro, rd, 0, INFINITY, &h))
				continue;
			points++;
			vec3 P = v3_madd(ro, rd, h.t), ns, ng;
			shape_normals(&h, P, &ns, &ng);
			if (v3_dot(ng, rd) > 0)
				ng = v3_neg(ng);
			/* one ray out (reflection), one in (refraction) */
			for (int side = 0; side < 2; side++) {
				vec3 dir = rand_unit();
				if ((v3_dot(dir, ng) > 0) != (side == 0))
					dir = v3_neg(dir);
				vec3 org = trace_offset(P, ng, dir, o.mag, ro, h.t, rd);
				struct hit hb[8];
				int n = shape_hits(&o, org, dir, 0, INFINITY, hb, 8);
				for (int k = 0; k < n; k++)
					if (hb[k].t < 1e-7 * s) {
						self++;
						break;
					}
			}
		}
		print_message("scale %g: %d self-hits from %d hit points\n", s, self, points);
		assert_int_equal(points, NSELF);
		assert_int_equal(self, 0);
	}
}

/* ---- CSG: a subtracted union is the intersection of its inverses ------ */

static void csg_difference__subtracted_union_of_crossing_cylinders__opens_the_crossing(void **st)
{
	(void)st;
	struct robj box = leaf(SHAPE_BOX);
	box.g.box.lo = v3(-1, -1, -1);
	box.g.box.hi = v3(1, 1, 1);
	struct robj cx = leaf(SHAPE_CYLINDER), cz = leaf(SHAPE_CYLINDER);
	cx.g.cyl.base = v3(-2, 0, 0);
	cx.g.cyl.axis = v3(1, 0, 0);
	cz.g.cyl.base = v3(0, 0, -2);
	cz.g.cyl.axis = v3(0, 0, 1);
	cx.g.cyl.len = cz.g.cyl.len = 4;
	cx.g.cyl.r0 = cx.g.cyl.r1 = cz.g.cyl.r0 = cz.g.cyl.r1 = 0.5;
	struct robj *uc[2] = { &cx, &cz };
	struct robj un = leaf(SHAPE_UNION);
	un.g.csg.n = 2;
	un.g.csg.child = uc;
	un.flags = OBJ_INVERSE;
	un.bounded = false;
	struct robj *dc[2] = { &box, &un };
	struct robj diff = leaf(SHAPE_INTERSECTION);
	diff.g.csg.n = 2;
	diff.g.csg.child = dc;
	/* down the z tunnel: no wall of the x cylinder inside it */
	struct hit h;
	assert_false(shape_nearest(&diff, v3(0.1, 0.1, -5), v3(0, 0, 1), 0, INFINITY, &h));
	/* beside the tunnels the box is solid */
	assert_true(shape_nearest(&diff, v3(0.8, 0.8, -5), v3(0, 0, 1), 0, INFINITY, &h));
	assert_near(h.t, 4, 1e-15);
	/* from above through the crossing: the first hit is the tunnel's floor */
	assert_true(shape_nearest(&diff, v3(0.1, 5, 0.1), v3(0, -1, 0), 0, INFINITY, &h));
	assert_near(h.t, 4, 1e-15); /* the box's top face, y = 1 */
}

/* ---- extreme scales: transforms and triangles ---------------------------- */

static void lowering__rotated_box_scaled_by_1e_plus_minus_120__keeps_its_inverse(void **st)
{
	(void)st;
	static const double scales[] = { 1e-120, 1e120 };
	for (int i = 0; i < 2; i++) {
		double S = scales[i];
		struct scene *s = fx_scene();
		fx_camera(s, v3(0, 0, -10 * S), v3(0, 0, 0));
		struct scene_object *b = fx_box(s, v3(-1, -1, -1), v3(1, 1, 1), fx_tex(s, fx_rgb(1, 1, 1), NULL));
		struct xform r, sc;
		xform_rotate(&r, v3(0, 25, 0));
		xform_scale(&sc, v3(S, 2 * S, S)); /* not a similarity: full inverse */
		fx_transform(s, b, &r);
		fx_transform(s, b, &sc);
		fx_add(s, b);
		struct rform *rf = lower_scene(s, 1);
		const struct robj *o = rf->obj[0];
		assert_int_equal(o->xk, XK_MATRIX);
		/* the box's centre is 10 S in front of the camera */
		assert_true(shape_inside(o, v3(0, 0, 10 * S)));
		assert_false(shape_inside(o, v3(0, 0, 8 * S)));
		struct hit h;
		assert_true(shape_nearest(o, v3(0, 0, 0), v3(0, 0, 1), 0, INFINITY, &h));
		/* the front corner edge of the rotated unit box: z = -(cos 25 + sin 25) */
		double c = cos(25 * M_PI / 180), sn = sin(25 * M_PI / 180);
		double zf = 1 / fmax(c, sn); /* the ray x = 0 meets a face at |z| = 1/cos 25 */
		assert_near(h.t / S, 10 - zf, 1e-12);
		lower_free(rf);
		scene_free(s);
	}
}

static void triangle__scaled_by_1e_plus_minus_150__hit_distance_does_not_overflow(void **st)
{
	(void)st;
	static const double scales[] = { 1e-150, 1e-100, 1, 1e100, 1e150 };
	for (int i = 0; i < 5; i++) {
		double S = scales[i];
		struct robj o = leaf(SHAPE_TRIANGLE);
		o.g.tri.p[0] = v3(-S, -S, 5 * S);
		o.g.tri.p[1] = v3(S, -S, 5 * S);
		o.g.tri.p[2] = v3(0, S, 5 * S);
		struct hit h;
		assert_true(shape_nearest(&o, v3(0, 0, 0), v3(0, 0, 1), 0, INFINITY, &h));
		assert_near(h.t / S, 5, 1e-14);
		assert_near(h.u, 0.25, 1e-14); /* (0, 0) = p0/4 + p1/4 + p2/2 */
		assert_near(h.v, 0.5, 1e-14);
	}
}

/* ---- algebraic shapes: the direction's length does not matter --------- */

/* (issue #17 part 1) a quartic torus and a blob seen along a direction
 * scaled by 1e-150 .. 1e150, as an object scaled by 1/k sees a world ray:
 * the same hits in units of the direction's length */
static void poly_and_blob__direction_scaled_by_1e_plus_minus_150__same_hits(void **st)
{
	(void)st;
	/* (x^2+y^2+z^2+R^2-r^2)^2 - 4R^2(x^2+z^2), R = 0.5, r = 0.25 */
	static double coef[35];
	coef[0] = 1; coef[4] = 2; coef[7] = 2; coef[9] = -0.625;
	coef[20] = 1; coef[23] = 2; coef[25] = 0.375;
	coef[30] = 1; coef[32] = -0.625; coef[34] = 0.03515625;
	struct robj o = leaf(SHAPE_POLY);
	o.g.psurf.order = 4;
	o.g.psurf.coef = coef;
	static const struct blob_comp comp[2] = {
		{ false, { 0, 0, 0 }, { 0, 0, 0 }, 0.6, 1, NULL },
		{ false, { 0.4375, 0.25, 0 }, { 0, 0, 0 }, 0.5, 1, NULL },
	};
	struct blob_data bd = { 0.5, 2, comp };
	static const double k[] = { 1e-150, 1e-100, 1e-30, 1e-3, 3, 1e3, 1e30, 1e100, 1e150 };
	vec3 ro = v3(0.1, 0.05, -3), d = v3_norm(v3(0.05, 0.01, 1));
	double t1 = nearest(&o, ro, d), bt1[16];
	int nb1 = blob_hits(&bd, ro, d, 0, INFINITY, bt1, 16);
	assert_true(t1 > 0);
	assert_true(nb1 >= 2);
	for (size_t i = 0; i < sizeof k / sizeof k[0]; i++) {
		double tk = nearest(&o, ro, v3_scale(d, k[i])), bt[16];
		assert_near(tk * k[i], t1, 1e-13 * t1);
		int nb = blob_hits(&bd, ro, v3_scale(d, k[i]), 0, INFINITY, bt, 16);
		assert_int_equal(nb, nb1);
		for (int j = 0; j < nb; j++)
			assert_near(bt[j] * k[i], bt1[j], 1e-13 * bt1[j]);
	}
}

/* (issue #17 part 4) a camera 2^-18 above a ground sphere of radius 1e6:
 * f.f - r^2 = 2^-17 r + 2^-36 cancels 40 bits; compensated, the hit
 * distance is within a few ulps of binary128's */
static void sphere__origin_4e_minus_6_above_a_huge_sphere__near_root_within_16_ulps(void **st)
{
	(void)st;
	rng_state = 7;
	double worst = 0;
	for (int i = 0; i < 2000; i++) {
		vec3 c = v3(0, -1e6, 0), ro = v3(0, 0x1p-18, 0);
		/* looking down at 1e-3 .. 1 radians below the horizon */
		double a = log_uniform(1e-3, 1), az = 2 * M_PI * urand();
		vec3 rd = v3(cos(a) * cos(az), -sin(a), cos(a) * sin(az));
		struct robj o = leaf(SHAPE_SPHERE);
		o.g.sphere.c = c;
		o.g.sphere.r = 1e6;
		double t = nearest(&o, ro, rd);
		qv f = qv_sub(qv_of(ro), qv_of(c)), d = qv_of(rd);
		q128 qa = qv_dot(d, d), qb = -qv_dot(f, d);
		qv fp = qv_madd(f, d, qb / qa);
		q128 l = qsqrt(qv_dot(fp, fp)), r = (q128)1e6;
		q128 ts = q_nearest(qa, qb, qv_dot(f, f) - r * r, qa * (r - l) * (r + l));
		assert_true(t > 0);
		worst = fmax(worst, ulps(t, ts));
	}
	print_message("ground sphere: worst %.2f ulps\n", worst);
	assert_true(worst <= 16);
}

/* ---- world precision and slabs ------------------------------------------- */

static void lowering__scene_far_from_origin__is_recentred_on_the_camera_exactly(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	double T = 1e12;
	fx_camera(s, v3(T, T, T - 5), v3(T, T, T));
	fx_add(s, fx_sphere(s, v3(T, T, T), 1e-3, fx_tex(s, fx_rgb(1, 1, 1), NULL)));
	struct rform *rf = lower_scene(s, 1);
	const struct robj *o = rf->obj[0];
	assert_true(o->kind == SHAPE_SPHERE && o->xk == XK_NONE);
	/* centre - camera is exact in double: the sphere keeps its 1e-3 */
	assert_true(o->g.sphere.c.x == 0 && o->g.sphere.c.y == 0 && o->g.sphere.c.z == 5);
	assert_true(o->g.sphere.r == 1e-3);
	struct hit h;
	assert_true(shape_nearest(o, v3(0, 0, 0), v3(0, 0, 1), 0, INFINITY, &h));
	assert_near(h.t, 5 - 1e-3, 4 * DBL_EPSILON * 5);
	/* a ray 0.99 radii off the axis still hits; 1.01 radii misses */
	assert_true(shape_nearest(o, v3(0.99e-3, 0, 0), v3(0, 0, 1), 0, INFINITY, &h));
	assert_false(shape_nearest(o, v3(1.01e-3, 0, 0), v3(0, 0, 1), 0, INFINITY, &h));
	lower_free(rf);
	scene_free(s);
}

static void slab__axis_parallel_rays__inside_on_the_face_or_outside(void **st)
{
	(void)st;
	float lo[3] = { -1, -1, -1 }, hi[3] = { 1, 1, 1 };
	vec3 d = v3(0, 0, 1), id = shape_inv_dir(d);
	double te;
	assert_true(shape_slab(lo, hi, v3(0.5, -0.5, -5), id, 0, INFINITY, &te));
	assert_near(te, 4, 0);
	/* beside the box: misses within any finite range */
	assert_false(shape_slab(lo, hi, v3(1.5, 0, -5), id, 0, 1e300, &te));
	assert_false(shape_slab(lo, hi, v3(0, -1.0000001, -5), id, 0, 1e300, &te));
	/* a BVH over one box whose faces are exact floats: a ray on a face,
	 * parallel to it, must still reach the box (its leaf test says hit) */
	struct robj bx = leaf(SHAPE_BOX);
	bx.g.box.lo = v3(-1, -1, -1);
	bx.g.box.hi = v3(1, 1, 1);
	vec3 blo = bx.g.box.lo, bhi = bx.g.box.hi;
	struct bvh tree;
	memset(&tree, 0, sizeof tree);
	struct arena *ar = arena_new();
	bvh_build(&tree, ar, 1, &blo, &bhi);
	assert_true(tree.nnodes >= 1);
	assert_true(shape_slab(tree.nodes[0].lo, tree.nodes[0].hi, v3(1, 0, -5), id, 0, INFINITY, &te));
	assert_true(shape_slab(tree.nodes[0].lo, tree.nodes[0].hi, v3(-1, -1, -5), id, 0, INFINITY, &te));
	arena_free(ar);
	/* and the box itself, exactly: no division by the zero components */
	struct robj b = leaf(SHAPE_BOX);
	b.g.box.lo = v3(-1, -1, -1);
	b.g.box.hi = v3(1, 1, 1);
	struct hit h;
	assert_true(shape_nearest(&b, v3(1, 0.25, -5), d, 0, INFINITY, &h));
	assert_near(h.t, 4, 0);
	assert_false(shape_nearest(&b, v3(nextafter(1, 2), 0.25, -5), d, 0, INFINITY, &h));
	assert_true(shape_nearest(&b, v3(-0.0, 0, -5), v3(-0.0, 0.0, 1), 0, INFINITY, &h));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(sphere_oracle__random_rays_at_every_scale__within_16_ulps),
		cmocka_unit_test(box_oracle__random_rays_and_axis_parallel_rays__within_16_ulps),
		cmocka_unit_test(plane_oracle__random_rays_at_every_scale__within_16_ulps),
		cmocka_unit_test(cylinder_and_cone_oracle__side_hits_at_every_scale__within_16_ulps),
		cmocka_unit_test(torus_oracle__roots_polished_in_binary128__within_64_ulps),
		cmocka_unit_test(torus__tangent_ray_on_the_top__finds_the_double_root),
		cmocka_unit_test(triangles__rays_through_edges_and_vertices_of_closed_mesh__never_escape),
		cmocka_unit_test(secondary_rays__from_random_hit_points_at_every_scale__never_hit_themselves),
		cmocka_unit_test(csg_difference__subtracted_union_of_crossing_cylinders__opens_the_crossing),
		cmocka_unit_test(lowering__rotated_box_scaled_by_1e_plus_minus_120__keeps_its_inverse),
		cmocka_unit_test(triangle__scaled_by_1e_plus_minus_150__hit_distance_does_not_overflow),
		cmocka_unit_test(lowering__scene_far_from_origin__is_recentred_on_the_camera_exactly),
		cmocka_unit_test(slab__axis_parallel_rays__inside_on_the_face_or_outside),
		cmocka_unit_test(poly_and_blob__direction_scaled_by_1e_plus_minus_150__same_hits),
		cmocka_unit_test(sphere__origin_4e_minus_6_above_a_huge_sphere__near_root_within_16_ulps),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
