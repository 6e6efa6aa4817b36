/* julia.c - julia_fractal { } (julia.h), as POV-Ray 3.7 traces it.
 *
 * The set lives in its own object space, where its size is fixed by the
 * algebra (the bounding sphere has radius at most 2 for the quaternions, 4
 * for the hypercomplex numbers); the object's transform carries it into
 * the scene.  The march's step (1 / precision), its start and its polish
 * tolerance are lengths of that space, so they scale with the object: the
 * picture does not depend on where or at what size the fractal stands
 * (tests/numerics/julia.scene).
 *
 * POV-Ray's rules kept, because its pictures show them:
 * - the march steps by the distance estimate where there is one (the
 *   quaternions' log-norm estimate, the hypercomplex slope estimate), never
 *   less than 1 / precision, and a crossing of the set's boundary is then
 *   halved down to the tolerance;
 * - the normal is the analytic one of each map (the orbit's derivative
 *   product) for sqr and cube; reciprocal and the functions use POV-Ray's
 *   products as written (for the functions the function's value, not its
 *   derivative);
 * - hypercomplex cube iterates the square, as in POV-Ray 3.7;
 * - for the function types the inside test (also used by the polish and for
 *   the normal) starts its orbit at (x, y, y) rather than (x, y, z), as
 *   POV-Ray 3.7's does;
 * - hits nearer than POV-Ray's minimum depth to the ray's origin are
 *   dropped, and outside CSG the march ends at its first crossing anyway;
 * - the orbit buffer keeps what an earlier orbit of the same ray left past
 *   a shorter one's escape, which the normal may read, as POV-Ray's
 *   per-thread stack does. */
#include "render/julia.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/arena.h"

/* POV-Ray's tolerances, lengths of the set's own space (see above) */
#define JTOL 1e-7      /* the march's start; the polish ends below it */
#define JSLOPE 1e-8    /* the hypercomplex step estimate needs a slope above it */
/* POV-Ray drops every hit nearer than its MIN_ISECT_DEPTH (1e-4) to the
 * ray's origin, and an object outside CSG reports only its first: a ray
 * leaving the surface then sees nothing of this fractal.  Taken here in the
 * set's space, so that it scales with the object */
#define JMIN 1e-4

#define LOCAL_STEPS 65

struct orbit {
	const struct julia_params *p;
	double (*z)[4];     /* z[0] the point, z[i] after step i */
	double local[LOCAL_STEPS][4];
};

typedef struct {
	double x, y;
} cplx;

/* ---- the complex functions (POV-Ray's formulas; where POV-Ray leaves its
 * result unset, *t keeps what it held) ---- */

static cplx c_mul(cplx a, cplx b)
{
	return (cplx){ a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x };
}

static void c_div(cplx *t, cplx a, cplx b)
{
	double m = b.x * b.x + b.y * b.y;
	if (m == 0)
		return;
	double bx = b.x / m, by = -b.y / m;
	*t = (cplx){ a.x * bx - a.y * by, a.x * by + a.y * bx };
}

static cplx c_ln(cplx a)
{
	return (cplx){ log(sqrt(a.x * a.x + a.y * a.y)), atan2(a.y, a.x) };
}

static cplx c_sqrt(cplx a)
{
	if (a.x == 0 && a.y == 0)
		return (cplx){ 0, 0 };
	double m = sqrt(sqrt(a.x * a.x + a.y * a.y)), th = atan2(a.y, a.x) / 2;
	return (cplx){ m * cos(th), m * sin(th) };
}

static void c_atanh(cplx *t, cplx a)
{
	if (a.x == 0) {
		*t = (cplx){ 0, atan(a.y) };
	} else if (fabs(a.x) == 1.0 && a.y == 0) {
		return;
	} else if (fabs(a.x) < 1.0 && a.y == 0) {
		*t = (cplx){ log((1 + a.x) / (1 - a.x)) / 2, 0 };
	} else {
		cplx q = { 0, 0 };
		c_div(&q, (cplx){ 1 + a.x, a.y }, (cplx){ 1 - a.x, -a.y });
		q = c_ln(q);
		*t = (cplx){ 0.5 * q.x, 0.5 * q.y };
	}
}

static void c_atan(cplx *t, cplx a)
{
	if (a.x == 0 && a.y == 0) {
		*t = (cplx){ 0, 0 };
	} else if (a.y == 0) {
		*t = (cplx){ atan(a.x), 0 };
	} else if (a.x == 0) {
		cplx q = { a.y, 0 };
		c_atanh(&q, q);
		*t = (cplx){ -q.y, q.x };
	} else {
		cplx iz = { -a.y, a.x }, q = { 0, 0 };
		c_div(&q, (cplx){ 1 - iz.x, -iz.y }, (cplx){ 1 + iz.x, iz.y });
		q = c_ln(q);
		*t = (cplx){ -0.5 * q.y, 0.5 * q.x };
	}
}

/* tan (hyp false) and tanh (hyp true) by the double-angle form */
static void c_tan(cplx *t, cplx a, bool hyp)
{
	double x = 2 * a.x, y = 2 * a.y;
	double d = hyp ? cosh(x) + cos(y) : cos(x) + cosh(y);
	if (d == 0)
		return;
	*t = hyp ? (cplx){ sinh(x) / d, sin(y) / d } : (cplx){ sin(x) / d, sinh(y) / d };
}

static cplx c_pwr(cplx a, cplx e)
{
	if (a.x == 0 && a.y == 0)
		return (cplx){ 0, 0 };
	cplx l = c_mul(c_ln(a), e);
	double m = l.x < -690 ? 0 : exp(l.x);
	return (cplx){ m * cos(l.y), m * sin(l.y) };
}

/* z*z + k (k real) */
static cplx c_sq_plus(cplx a, double k)
{
	cplx s = c_mul(a, a);
	return (cplx){ s.x + k, s.y };
}

static void c_fun(const struct julia_params *p, cplx *t, cplx a)
{
	cplx s;
	switch (p->func) {
	case JF_EXP: {
		double m = exp(a.x);
		*t = (cplx){ m * cos(a.y), m * sin(a.y) };
		break;
	}
	case JF_LN: *t = c_ln(a); break;
	case JF_SIN: *t = (cplx){ sin(a.x) * cosh(a.y), cos(a.x) * sinh(a.y) }; break;
	case JF_SINH: *t = (cplx){ sinh(a.x) * cos(a.y), cosh(a.x) * sin(a.y) }; break;
	case JF_COS: *t = (cplx){ cos(a.x) * cosh(a.y), -sin(a.x) * sinh(a.y) }; break;
	case JF_COSH: *t = (cplx){ cosh(a.x) * cos(a.y), sinh(a.x) * sin(a.y) }; break;
	case JF_ASIN: /* -i ln(i z + sqrt(1 - z^2)) */
		s = c_mul(a, a);
		s = c_sqrt((cplx){ 1 - s.x, -s.y });
		s = c_ln((cplx){ s.x - a.y, s.y + a.x });
		*t = (cplx){ s.y, -s.x };
		break;
	case JF_ACOS: /* -i ln(z + sqrt(z^2 - 1)) */
		s = c_sqrt(c_sq_plus(a, -1));
		s = c_ln((cplx){ s.x + a.x, s.y + a.y });
		*t = (cplx){ s.y, -s.x };
		break;
	case JF_ASINH: /* ln(z + sqrt(z^2 + 1)) */
		s = c_sqrt(c_sq_plus(a, 1));
		*t = c_ln((cplx){ s.x + a.x, s.y + a.y });
		break;
	case JF_ACOSH: /* ln(z + sqrt(z^2 - 1)) */
		s = c_sqrt(c_sq_plus(a, -1));
		*t = c_ln((cplx){ a.x + s.x, a.y + s.y });
		break;
	case JF_TAN: c_tan(t, a, false); break;
	case JF_TANH: c_tan(t, a, true); break;
	case JF_ATAN: c_atan(t, a); break;
	case JF_ATANH: c_atanh(t, a); break;
	case JF_PWR: *t = c_pwr(a, (cplx){ p->pwr[0], p->pwr[1] }); break;
	default: break;
	}
}

void julia_cfun(const struct julia_params *p, const double z[2], double out[2])
{
	cplx t = { 0, 0 };
	c_fun(p, &t, (cplx){ z[0], z[1] });
	out[0] = t.x;
	out[1] = t.y;
}

/* ---- the hypercomplex numbers ---- */

void julia_hmul(const double a[4], const double b[4], double r[4])
{
	double x = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] + a[3] * b[3];
	double y = a[1] * b[0] + a[0] * b[1] - a[3] * b[2] - a[2] * b[3];
	double z = a[2] * b[0] - a[3] * b[1] + a[0] * b[2] - a[1] * b[3];
	double w = a[3] * b[0] + a[2] * b[1] + a[1] * b[2] + a[0] * b[3];
	r[0] = x;
	r[1] = y;
	r[2] = z;
	r[3] = w;
}

static void h_sqr(const double a[4], double r[4])
{
	double x = a[0], y = a[1], z = a[2], w = a[3];
	r[0] = x * x - y * y - z * z + w * w;
	r[1] = 2.0 * (x * y - z * w);
	r[2] = 2.0 * (z * x - w * y);
	r[3] = 2.0 * (w * x + z * y);
}

/* 1 / a; where a has no inverse POV-Ray leaves the result unset: zero here */
static void h_recip(const double a[4], double r[4])
{
	double x = a[0], y = a[1], z = a[2], w = a[3];
	double det = ((x - w) * (x - w) + (y + z) * (y + z)) * ((x + w) * (x + w) + (y - z) * (y - z));
	if (det == 0) {
		r[0] = r[1] = r[2] = r[3] = 0;
		return;
	}
	double m = x * x + y * y + z * z + w * w, k = x * w - y * z;
	r[0] = (x * m - 2 * w * k) / det;
	r[1] = (-y * m - 2 * z * k) / det;
	r[2] = (-z * m - 2 * y * k) / det;
	r[3] = (w * m - 2 * x * k) / det;
}

/* the complex function on the duplex parts x - w + i(y + z), x + w + i(y - z) */
static void h_fun(const struct julia_params *p, const double a[4], double r[4])
{
	cplx u = { 0, 0 }, v = { 0, 0 };
	c_fun(p, &u, (cplx){ a[0] - a[3], a[1] + a[2] });
	c_fun(p, &v, (cplx){ a[0] + a[3], a[1] - a[2] });
	r[0] = 0.5 * (u.x + v.x);
	r[1] = 0.5 * (u.y + v.y);
	r[2] = 0.5 * (u.y - v.y);
	r[3] = 0.5 * (v.x - u.x);
}

static bool is_fun(const struct julia_params *p)
{
	return p->algebra == JULIA_HYPERCOMPLEX && p->func >= JF_EXP;
}

void julia_map(const struct julia_params *p, const double a[4], double r[4])
{
	double x = a[0], y = a[1], z = a[2], w = a[3];
	if (p->algebra == JULIA_QUATERNION) {
		double d = y * y + z * z + w * w, x2 = x * x;
		if (p->func == JF_CUBE) {
			double k = 3.0 * x2 - d;
			r[0] = x * (x2 - 3.0 * d);
			r[1] = y * k;
			r[2] = z * k;
			r[3] = w * k;
		} else {
			double x_2 = 2.0 * x;
			r[0] = x2 - d;
			r[1] = x_2 * y;
			r[2] = x_2 * z;
			r[3] = x_2 * w;
		}
		return;
	}
	switch (p->func) {
	case JF_SQR: {
		double yz = y * y + z * z, xw = x * x + w * w;
		r[0] = xw - yz;
		r[1] = 2.0 * (x * y - z * w);
		r[2] = 2.0 * (x * z - w * y);
		r[3] = 2.0 * (x * w + y * z);
		break;
	}
	case JF_CUBE: h_sqr(a, r); break; /* POV-Ray 3.7 squares here too */
	case JF_RECIPROCAL: h_recip(a, r); break;
	default: h_fun(p, a, r); break;
	}
}

/* the escape test's squared norm, summed as POV-Ray sums it per type */
static double norm2(const struct julia_params *p, const double a[4])
{
	double x = a[0], y = a[1], z = a[2], w = a[3];
	if (p->algebra == JULIA_QUATERNION)
		return (y * y + z * z + w * w) + x * x;
	if (p->func == JF_SQR)
		return (x * x + w * w) + (y * y + z * z);
	return x * x + y * y + z * z + w * w;
}

/* ---- orbits ---- */

static void orbit_open(struct orbit *o, const struct julia_params *p)
{
	size_t n = (size_t)p->iter + 1;
	o->p = p;
	o->z = n <= LOCAL_STEPS ? o->local : xmalloc(n * sizeof *o->z);
	memset(o->z, 0, n * sizeof *o->z);
}

static void orbit_close(struct orbit *o)
{
	if (o->z != o->local)
		free(o->z);
}

/* z[0]: the point and its slice coordinate; zbug: z taken from y */
static void orbit_start(struct orbit *o, vec3 P, bool zbug)
{
	const struct julia_params *p = o->p;
	double *z = o->z[0];
	z[0] = P.x;
	z[1] = P.y;
	z[2] = zbug ? P.y : P.z;
	z[3] = (p->slice_d - p->slice[0] * z[0] - p->slice[1] * z[1] - p->slice[2] * z[2]) / p->slice[3];
}

/* the orbit from z[0]: 0 when it stays bounded for all steps, else the
 * step i at which z[i-1] escaped (its squared norm in *nn) */
static int orbit_run(struct orbit *o, double *nn)
{
	const struct julia_params *p = o->p;
	for (int i = 1; i <= p->iter; i++) {
		double n = norm2(p, o->z[i - 1]);
		if (n > p->exit2) {
			*nn = n;
			return i;
		}
		double m[4];
		julia_map(p, o->z[i - 1], m);
		for (int k = 0; k < 4; k++)
			o->z[i][k] = m[k] + p->c[k];
	}
	return 0;
}

/* POV-Ray's plain test (the polish, the normal's orbit, inside) */
static bool iterate(struct orbit *o, vec3 P)
{
	double nn;
	orbit_start(o, P, is_fun(o->p));
	return orbit_run(o, &nn) == 0;
}

/* the quaternion map's derivative applied to the row n at z */
static void q_deriv(const struct julia_params *p, double n[4], const double z[4])
{
	double x = z[0], y = z[1], zz = z[2], w = z[3];
	if (p->func == JF_CUBE) {
		double t = y * y + zz * zz + w * w, x2 = x * x, x3 = x2 - t, x4 = 3.0 * x2 - t;
		double d = 2.0 * (n[1] * y + n[2] * zz + n[3] * w), d2 = 6.0 * x * n[0] - d;
		n[0] = (n[0] * x3 - x * d) * 3.0;
		n[1] = n[1] * x4 + y * d2;
		n[2] = n[2] * x4 + zz * d2;
		n[3] = n[3] * x4 + w * d2;
	} else {
		double t = n[0] * x - n[1] * y - n[2] * zz - n[3] * w;
		n[1] = n[0] * y + x * n[1];
		n[2] = n[0] * zz + x * n[2];
		n[3] = n[0] * w + x * n[3];
		n[0] = t;
	}
}

/* the normal from the orbit's first nmax + 1 entries (POV-Ray's Normal_Calc) */
static vec3 orbit_normal(const struct orbit *o, int nmax)
{
	const struct julia_params *p = o->p;
	if (p->algebra == JULIA_QUATERNION) {
		double r[3][4] = { { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 } };
		for (int i = 1; i <= nmax; i++)
			for (int k = 0; k < 3; k++)
				q_deriv(p, r[k], o->z[i - 1]);
		const double *e = o->z[nmax];
		double v[3];
		for (int k = 0; k < 3; k++)
			v[k] = r[k][0] * e[0] + r[k][1] * e[1] + r[k][2] * e[2] + r[k][3] * e[3];
		return v3(v[0], v[1], v[2]);
	}
	double q[4], f[4], g[4], scale = 2.0;
	memcpy(q, o->z[0], sizeof q);
	for (int i = 1; i < nmax; i++) {
		switch (p->func) {
		case JF_SQR: julia_hmul(o->z[i], q, q); scale *= 2.0; break;
		case JF_CUBE: julia_hmul(o->z[i], q, q); break;
		case JF_RECIPROCAL:
			h_recip(o->z[i], f);
			h_sqr(f, g);
			for (int k = 0; k < 4; k++)
				g[k] = -g[k];
			julia_hmul(q, g, q);
			break;
		default:
			h_fun(p, o->z[i], f);
			julia_hmul(f, q, q);
			break;
		}
	}
	double n[4];
	for (int k = 0; k < 4; k++)
		n[k] = p->func == JF_SQR ? o->z[nmax][k] * scale : o->z[nmax][k];
	return v3(q[0] * n[0] + q[1] * n[1] + q[2] * n[2] + q[3] * n[3],
		  -q[1] * n[0] + q[0] * n[1] - q[3] * n[2] + q[2] * n[3],
		  -q[2] * n[0] - q[3] * n[1] + q[0] * n[2] + q[1] * n[3]);
}

/* POV-Ray's D_Iteration: inside or not, and in *dist how far the march
 * may step (at least what it must step is the caller's rule) */
static bool d_iterate(struct orbit *o, vec3 P, vec3 D, double *dist)
{
	const struct julia_params *p = o->p;
	double nn = 0;
	orbit_start(o, P, false);
	int i = orbit_run(o, &nn);
	*dist = p->step;
	if (i == 0)
		return true;
	if (p->algebra == JULIA_QUATERNION) {
		/* the log-norm estimate over the product of the orbit */
		double q[4], k = p->func == JF_CUBE ? 3.0 : 2.0, pw = 1.0 / k;
		memcpy(q, o->z[0], sizeof q);
		for (int j = 1; j < i; j++) {
			const double *b = o->z[j];
			double x = q[0] * b[0] - q[1] * b[1] - q[2] * b[2] - q[3] * b[3];
			double y = q[0] * b[1] + q[1] * b[0] + q[3] * b[2] - q[2] * b[3];
			double z = q[0] * b[2] + q[2] * b[0] + q[1] * b[3] - q[3] * b[1];
			double w = q[0] * b[3] + q[3] * b[0] + q[2] * b[1] - q[1] * b[2];
			q[0] = x;
			q[1] = y;
			q[2] = z;
			q[3] = w;
			pw /= k;
		}
		*dist = pw * sqrt(nn / (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])) * log(nn);
		return false;
	}
	/* the hypercomplex estimate from the slope along the ray */
	double sl = v3_dot(orbit_normal(o, i - 1), D);
	if (sl < -JSLOPE) {
		sl = -2.0 * sl;
		if (nn > p->step * sl && nn < 30 * p->step * sl)
			*dist = nn / sl;
	}
	return false;
}

/* ---- the ray ---- */

/* the ray's span in the bounding sphere (centre 0, radius R): POV-Ray's
 * formula, whose start the march's every point inherits (the fractal's dust
 * depends on it); from far away (R below a thousandth of the distance),
 * where its chord loses digits, the cancellation-free one (NUMERICS.md 1) */
static bool bound(double R, vec3 P, vec3 D, double *s0, double *s1)
{
	double oc2 = v3_dot(P, P), tca = -v3_dot(P, D), r2 = R * R;
	if (oc2 >= r2 && !(tca > 0))
		return false;
	if (oc2 < 1e6 * r2) {
		double h2 = r2 - oc2 + tca * tca;
		if (!(h2 > 0))
			return false;
		double h = sqrt(h2);
		*s0 = tca - h;
		*s1 = tca + h;
		return true;
	}
	vec3 f = v3_madd(P, D, tca);
	double fl = v3_len(f), disc = (R - fl) * (R + fl);
	if (!(disc > 0))
		return false;
	double h = sqrt(disc), q = tca + h;
	*s0 = (oc2 - r2) / q;
	*s1 = q;
	return true;
}

struct march {
	struct orbit o;
	vec3 P, D;
	double smax;
	double depth;  /* POV-Ray's depth: the tests against smax use it */
	double si, sn; /* where the last point on this side and the next point are */
	vec3 pi, pn;   /* those points, moved step by step as POV-Ray moves them */
	double dist, dnext;
	bool cur, next;
	bool last;     /* the polish's last test, kept across crossings */
};

/* step until the side changes; false: past smax */
static bool march_cross(struct march *m)
{
	const struct julia_params *p = m->o.p;
	for (;;) {
		if (m->dist < p->step)
			m->dist = p->step;
		m->depth += m->dist;
		if (m->depth > m->smax)
			return false;
		m->si = m->sn;
		m->pi = m->pn;
		m->sn += m->dist;
		m->pn = v3_madd(m->pn, m->D, m->dist);
		m->next = d_iterate(&m->o, m->pn, m->D, &m->dnext);
		if (m->next != m->cur) {
			m->depth -= m->dist;
			return true;
		}
		m->dist = m->dnext;
	}
}

/* halve the crossing down to the tolerance; false: past smax.  Leaves the
 * orbit of the hit point in m->o and its depth in m->si */
static bool march_polish(struct march *m)
{
	double d = m->dist;
	while (d > JTOL) {
		d *= 0.5;
		vec3 mid = v3_madd(m->pi, m->D, d);
		m->last = iterate(&m->o, mid);
		if (m->last == m->cur) {
			m->pi = mid;
			m->si += d;
			m->depth += d;
			if (m->depth > m->smax)
				return false;
		}
	}
	if (!m->cur) {
		m->si += d;
		m->pi = v3_madd(m->pi, m->D, d);
		m->depth += d;
		iterate(&m->o, m->pi);
	} else if (m->last != m->cur) {
		iterate(&m->o, m->pi);
	}
	return true;
}

int julia_hits(const struct julia_params *p, vec3 P, vec3 D, double smax, bool all, struct julia_hit *h,
	       int cap)
{
	struct march m;
	double s0, s1;
	int n = 0;
	if (cap <= 0 || !bound(p->radius, P, D, &s0, &s1) || s1 < JTOL)
		return 0;
	m.smax = s1 < smax ? s1 : smax;
	m.P = P;
	m.D = D;
	m.depth = s0 < JTOL ? JTOL : s0;
	m.si = m.sn = m.depth;
	m.pi = m.pn = v3_add(v3_scale(D, m.depth), P);
	m.last = false;
	orbit_open(&m.o, p);
	m.cur = d_iterate(&m.o, m.pn, D, &m.dist);
	if (m.cur) { /* starting inside: a step on, as POV-Ray's light rays */
		m.depth += 2.0 * JTOL;
		m.sn = m.si = m.depth;
		m.pn = m.pi = v3_madd(m.pn, D, 2.0 * JTOL);
		if (m.depth > m.smax) {
			orbit_close(&m.o);
			return 0;
		}
		m.cur = d_iterate(&m.o, m.pn, D, &m.dist);
	}
	while (m.depth < m.smax) {
		if (!march_cross(&m) || !march_polish(&m))
			break;
		if (m.si >= JMIN) {
			h[n].s = m.si;
			h[n].n = orbit_normal(&m.o, p->iter);
			n++;
		}
		if (!all || n >= cap)
			break;
		/* on from the point past the crossing */
		m.si = m.sn;
		m.pi = m.pn;
		m.dist = m.dnext;
		m.cur = m.next;
	}
	orbit_close(&m.o);
	return n;
}

bool julia_inside(const struct julia_params *p, vec3 P)
{
	struct orbit o;
	orbit_open(&o, p);
	bool in = iterate(&o, P);
	orbit_close(&o);
	return in;
}

static double sgn(double a)
{
	return a >= 0 ? 1.0 : -1.0;
}

void julia_pack_normal(vec3 n, double *u, double *v)
{
	double a = fabs(n.x) + fabs(n.y) + fabs(n.z);
	if (!(a > 0) || !isfinite(a)) {
		*u = *v = 0;
		return;
	}
	double x = n.x / a, y = n.y / a;
	if (n.z < 0) {
		double ox = x;
		x = (1 - fabs(y)) * sgn(ox);
		y = (1 - fabs(ox)) * sgn(y);
	}
	*u = x;
	*v = y;
}

vec3 julia_unpack_normal(double u, double v)
{
	double z = 1 - fabs(u) - fabs(v), x = u, y = v;
	if (z < 0) {
		x = (1 - fabs(v)) * sgn(u);
		y = (1 - fabs(u)) * sgn(v);
	}
	return v3_norm(v3(x, y, z));
}
