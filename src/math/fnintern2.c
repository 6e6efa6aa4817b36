/* fnintern2.c - the algebraic surfaces and other shapes of functions.inc
 * that fnintern.c's table names besides its own: each the value POV-Ray
 * 3.7 gives (its formulas, written out here; the "_2d" ones turn a plane
 * curve about the y axis first when their flag parameter is positive,
 * as POV-Ray's do).  Most clamp their value to +-10 (or +-P(1)). */
#include "math/fnintern_int.h"

#include <math.h>

#define P(i) (p[(i) + 3])
#define DEG 0.01745329251994329576 /* POV-Ray's M_PI_180 */

/* POV-Ray's min and max (C++'s: with a NaN they give the first) */
static double mn(double a, double b)
{
	return b < a ? b : a;
}

static double mx(double a, double b)
{
	return a < b ? b : a;
}

static double lim10(double a, double r)
{
	double v = a * r;
	return mn(10.0, mx(v, -10.0));
}

/* the curve (x, y) turned into a surface of revolution about y, at
 * distance d, tilted by ang degrees, when flag > 0 */
static void rot2d(double flag, double d, double ang, double z, double *x, double *y, double *x2, double *y2)
{
	double r, th;
	if (!(flag > 0))
		return;
	r = sqrt(*x2 + z * z) - d;
	th = ang * DEG;
	if (th != 0) {
		double nx = r * cos(th) - *y * sin(th);
		*y = r * sin(th) + *y * cos(th);
		*x = nx;
	} else {
		*x = r;
	}
	*x2 = *x * *x;
	*y2 = *y * *y;
}

#define XYZ double x = p[0], y = p[1], z = p[2], x2 = x * x, y2 = y * y, z2 = z * z; \
	(void)cx; (void)x2; (void)y2; (void)z2

double fi_algbr_cyl1(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double r, v;
	rot2d(P(2), P(3), P(4), z, &x, &y, &x2, &y2);
	x = fabs(x);
	r = -(x2 * x - x2 + y2);
	v = mx(P(0) * r, -P(1));
	return -mn(P(1), v);
}

static double lim_p1(const double *p, double r)
{
	double v = mx(P(0) * r, -P(1));
	return mn(P(1), v);
}

double fi_algbr_cyl2(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	rot2d(P(2), P(3), P(4), z, &x, &y, &x2, &y2);
	return lim_p1(p, -(2 * x2 * x2 - 3 * x2 * y + y2 - 2 * y2 * y + y2 * y2));
}

double fi_algbr_cyl3(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	rot2d(P(2), P(3), P(4), z, &x, &y, &x2, &y2);
	return lim_p1(p, -(x2 * x2 + x2 * y2 - 2 * x2 * y - x * y2 + y2));
}

double fi_algbr_cyl4(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	rot2d(P(2), P(3), P(4), z, &x, &y, &x2, &y2);
	return lim_p1(p, -(x2 * x2 + y2 * y2 + 2 * x2 * y2 + 3 * x2 * y - y2 * y));
}

double fi_bicorn(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double a2 = P(1) * P(1), q = x2 + z2 + 2 * P(1) * y - a2;
	return lim10(P(0), y2 * (a2 - (x2 + z2)) - q * q);
}

double fi_bifolia(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double s = x2 + y2 + z2;
	return lim10(P(0), -(s * s - P(1) * (x2 + z2) * y));
}

double fi_blob2(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double dx = x - P(0);
	double s = exp(-(x2 + y2 + z2) * P(1)) + exp(-(dx * dx + y2 + z2) * P(1));
	return P(3) - s * P(2);
}

double fi_boy_surface(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double a = 1 - z, h = x2 + y2, s2 = sqrt(2.0);
	double r = P(1) * (64 * a * a * a * z2 * z - 48 * a * a * z2 * (3 * x2 + 3 * y2 + 2 * z2) +
			   12 * a * z * (27 * h * h - 24 * z2 * h + 36 * s2 * y * z * (y2 - 3 * x2) + 4 * z2 * z2) +
			   (9 * x2 + 9 * y2 - 2 * z2) *
				   (-81 * h * h - 72 * z2 * h + 108 * s2 * x * z * (x2 - 3 * y2) + 4 * z2 * z2));
	return lim10(P(0), r);
}

double fi_comma(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double th, r, t, a, b;
	if (x == 0 && z == 0)
		x = 0.0001;
	th = atan2(z, x);
	a = x + P(0) * 0.25;
	r = sqrt(a * a + z * z);
	b = r - P(0) * 0.75;
	t = cos(th * 0.5) * P(0) * 0.5 - sqrt(b * b + y * y);
	t = mn(z, t);
	a = x - P(0) * 0.5;
	r = P(0) * 0.5 - sqrt(a * a + z * z + y * y);
	return -mx(t, r);
}

/* exp(-(a x2 + b y2 + c z2) k) of the three ellipsoids along the axes */
static void ellipsoids3(const double *p, double x2, double y2, double z2, double e[3])
{
	e[0] = exp(-(x2 * P(0) + y2 * P(0) + z2) * P(1));
	e[1] = exp(-(x2 * P(0) + y2 + z2 * P(0)) * P(1));
	e[2] = exp(-(x2 + y2 * P(0) + z2 * P(0)) * P(1));
}

double fi_cross_ellipsoids(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double e[3], r;
	ellipsoids3(p, x2, y2, z2, e);
	r = mx(e[0], e[1]);
	r = mx(r, e[2]);
	return P(3) - r * P(2);
}

double fi_crossed_trough(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	return lim10(P(0), x2 * z * z - y);
}

double fi_cubic_saddle(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	return lim10(P(0), -(x2 * x - y2 * y - z));
}

/* f_cushion and f_odd are one formula (y2 x2 and x2 y2 swapped) */
double fi_cushion(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double q = x2 - z;
	return lim10(P(0), z2 * x2 - z2 * z2 - 2 * z * x2 + 2 * z2 * z + x2 - z2 - q * q - y2 * y2 - 2 * x2 * y2 -
				   y2 * z2 + 2 * y2 * z + y2);
}

double fi_odd(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double q = x2 - z;
	return lim10(P(0), z2 * x2 - z2 * z2 - 2 * z * x2 + 2 * z2 * z + x2 - z2 - q * q - y2 * y2 - 2 * y2 * x2 -
				   y2 * z2 + 2 * y2 * z + y2);
}

double fi_devils_curve(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	return lim10(P(0), -(x2 * x2 + 2 * x2 * z2 - 0.36 * x2 - y2 * y2 + 0.25 * y2 + z2 * z2));
}

double fi_devils_curve_2d(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	rot2d(P(3), P(4), P(5), z, &x, &y, &x2, &y2);
	return lim10(P(0), -(x2 * (x2 - P(1) * P(1)) - y2 * (y2 - P(2) * P(2))));
}

double fi_dupin_cyclid(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double d2 = P(5) * P(5), b2 = P(2) * P(2), c2 = P(4) * P(4);
	double p1 = b2 - c2 - (P(3) + P(1)) * (P(3) + P(1));
	double p2 = b2 - c2 - (P(3) - P(1)) * (P(3) - P(1));
	double p3 = P(3) * P(3), p4 = P(1) * P(1);
	double r = -(p1 * p2 * (x2 * x2 + y2 * y2 + z2 * z2) + 2 * (p1 * p2 * (x2 * y2 + x2 * z2 + y2 * z2)) +
		     2 * d2 * ((-c2 - p3 + b2 + p4) * (2 * x * P(3) + 2 * y * P(4) - d2) - 4 * P(4) * b2 * y) *
			     (x2 + y2 + z2) +
		     4 * d2 * d2 * (P(3) * x + P(4) * y) * (-d2 + P(4) * y + P(3) * x) + 4 * d2 * d2 * p4 * y2 +
		     d2 * d2 * d2 * d2);
	return lim10(P(0), r);
}

double fi_enneper(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double r, r2;
	if (fabs(z) < 0.2)
		z = 0.2;
	/* POV-Ray's integer divisions (2/3, 1/4, 8/9 and 2/9 are 0) kept */
	r = (y2 - x2) / (2 * z) + 2 * z2 / 9 + 0;
	r2 = (y2 - x2) / (4 * z) - 0 * (x2 + y2 + 0 * z2) + 0;
	return lim10(P(0), -(r * r * r - 6 * r2 * r2));
}

double fi_flange_cover(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double e[3];
	ellipsoids3(p, x2, y2, z2, e);
	return P(3) - (e[0] + e[1] + e[2]) * P(2);
}

double fi_folium_surface(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	return lim10(P(0), (y2 + z2) * (1 + (P(2) - 4 * P(1)) * x) + x2 * (1 + P(2)));
}

double fi_folium_surface_2d(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	rot2d(P(3), P(4), P(5), z, &x, &y, &x2, &y2);
	return lim10(P(0), -(y2 * (1 + (P(2) - 4 * P(1)) * x) + x2 * (1 + P(2))));
}

double fi_helical_torus(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	const double two_pi = 6.283185307179586476925286766560;
	double r2 = sqrt(x * x + z * z), ph, t, r, th, d;
	if (x == 0 && z == 0)
		x = 0.000001;
	ph = atan2(x, z);
	t = atan2(r2 - P(0), y);
	r = sqrt((r2 - P(0)) * (r2 - P(0)) + y * y);
	th = fmod(ph * P(1) + t * P(2), two_pi);
	if (th < 0)
		th += two_pi;
	t = atan2((th - M_PI) * P(8), r - P(5));
	t = cos(t * P(7) + ph * P(9)) * P(3) + P(4);
	r2 = P(4) + P(5) - P(0) - r2;
	th = th - M_PI;
	d = sqrt((r - P(5)) * (r - P(5)) + th * th * P(6));
	t = t - mn(d, r + P(5));
	return -mx(r2, t);
}

/* the cross section of the helices: circle (1), superellipse, square (0) */
static double section2(double a, double b, double s)
{
	if (s != 0) {
		double e = 2.0 / s;
		return pow(pow(fabs(a), e) + pow(fabs(b), e), s * 0.5);
	}
	return mx(fabs(a), fabs(b));
}

double fi_helix2(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double th = y * P(1), c = cos(th), s = sin(th);
	double a = x - P(3) * c, b = z - P(3) * s;
	x = a * c + b * s;
	z = -a * s + b * c;
	if (P(5) == 1)
		return sqrt(x * x + z * z) - P(2);
	return section2(x, z, P(5)) - P(2);
}

/* f_hex_x and f_hex_y: the nearer hexagon centre's offset, folded */
static void hex_fold(const double *p, double *x1, double *y1, int *far)
{
	const double s3 = sqrt(3.0);
	double a = fabs(fmod(fabs(p[0]), s3) - s3 / 2), b = fabs(fmod(fabs(p[1]), 3) - 1.5);
	double a2 = s3 / 2 - a, b2 = 1.5 - b;
	if (a * a + b * b > a2 * a2 + b2 * b2) {
		a = a2;
		b = b2;
	}
	*x1 = a;
	*y1 = b;
	*far = !(atan2(b, a) < M_PI / 6);
}

double fi_hex_x(const double *p, const struct fn_ctx *cx)
{
	double a, b;
	int far;
	(void)cx;
	hex_fold(p, &a, &b, &far);
	return far ? cos(M_PI / 3) * a + sin(M_PI / 3) * b : a;
}

double fi_hex_y(const double *p, const struct fn_ctx *cx)
{
	double a, b;
	int far;
	(void)cx;
	hex_fold(p, &a, &b, &far);
	return far ? fabs(-sin(M_PI / 3) * a + cos(M_PI / 3) * b) : b;
}

double fi_hunt_surface(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double a = x2 + y2 + z2 - 13, b = 3 * x2 + y2 - 4 * z2 - 12;
	return lim10(P(0), -(4 * a * a * a + 27 * b * b));
}

double fi_hyperbolic_torus(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double a = P(1) * P(1), b = P(2) * P(2);
	return lim10(P(0), -(x2 * x2 + 2 * x2 * y2 - 2 * x2 * z2 - 2 * (a + b) * x2 + y2 * y2 - 2 * y2 * z2 +
			     2 * (a - b) * y2 + z2 * z2 + 2 * (a + b) * z2 + (a - b) * (a - b)));
}

double fi_isect_ellipsoids(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double e[3], r;
	ellipsoids3(p, x2, y2, z2, e);
	r = mn(e[0], e[1]);
	r = mn(r, e[2]);
	return P(3) - r * P(2);
}

double fi_kampyle_of_eudoxus(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double c2 = P(2) * P(2);
	return lim10(P(0), -((y2 + z2) - c2 * x2 * x2 + c2 * P(1) * P(1) * x2));
}

double fi_kampyle_of_eudoxus_2d(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double c2;
	rot2d(P(3), P(4), P(5), z, &x, &y, &x2, &y2);
	c2 = P(2) * P(2);
	/* POV-Ray's P(1) * P(2) (not P(1) squared) kept */
	return lim10(P(0), -(y2 - c2 * x2 * x2 + c2 * P(1) * P(2) * x2));
}

double fi_klein_bottle(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double s = x2 + y2 + z2, a = s - 2 * y - 1;
	return lim10(P(0), -((s + 2 * y - 1) * (a * a - 8 * z2) + 16 * x * z * a));
}

double fi_kummer_surface_v1(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	return lim10(P(0), -(x2 * x2 + y2 * y2 + z2 * z2 - x2 - y2 - z2 - x2 * y2 - x2 * z2 - y2 * z2 + 1));
}

double fi_kummer_surface_v2(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	return lim10(P(0), -(x2 * x2 + y2 * y2 + z2 * z2 + P(1) * (x2 + y2 + z2) + P(2) * (x2 * y2 + x2 * z2 + y2 * z2) +
			     P(3) * x * y * z - 1));
}

double fi_lemniscate_of_gerono(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	return lim10(P(0), -(x2 * x2 - x2 + y2 + z2));
}

double fi_lemniscate_of_gerono_2d(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double c2;
	rot2d(P(3), P(4), P(5), z, &x, &y, &x2, &y2);
	c2 = P(2) * P(2);
	return lim10(P(0), -(y2 - c2 * P(1) * P(1) * x2 + c2 * x2 * x2));
}

/* one thread of f_mesh1: the distance to a wave along u, at offset off */
static double mesh_thread(double u, double off, double period, double wave, double sign, const double *p)
{
	double r = fmod(u - off, period * 2), r2;
	if (r < 0)
		r += period * 2;
	r = fabs(r - period) * P(2);
	r2 = (p[1] + sign * cos(wave) * P(3)) * P(4);
	return -sqrt(r2 * r2 + r * r);
}

double fi_mesh1(const double *p, const struct fn_ctx *cx)
{
	double th = M_PI / P(0), ph = M_PI / P(1), t, v;
	(void)cx;
	t = mesh_thread(p[0], 0, P(0), p[2] * ph, -1, p);
	v = mesh_thread(p[0], P(0), P(0), p[2] * ph, 1, p);
	t = mx(v, t);
	v = mesh_thread(p[2], 0, P(1), p[0] * th, 1, p);
	t = mx(v, t);
	v = mesh_thread(p[2], P(1), P(1), p[0] * th, -1, p);
	return -mx(v, t);
}

double fi_nodal_cubic(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	return lim10(P(0), -(y2 * y + z2 * z - 6 * y * z));
}

double fi_ovals_of_cassini(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double s = x2 + y2 + z2 + P(1) * P(1);
	return lim10(P(0), -(s * s - P(3) * P(1) * P(1) * (x2 + z2) - P(2) * P(2)));
}

double fi_parabolic_torus(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double a = P(1) * P(1), b = P(2) * P(2);
	return lim10(P(0), -(x2 * x2 + 2 * x2 * y2 - 2 * x2 * z - (a + b) * x2 + y2 * y2 - 2 * y2 * z + (a - b) * y2 +
			     z2 + (a + b) * z + (a - b) * (a - b)));
}

double fi_piriform(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	return -lim10(P(0), -((x2 * x2 - x2 * x) + y2 + z2));
}

double fi_piriform_2d(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	rot2d(P(4), P(5), P(6), z, &x, &y, &x2, &y2);
	return lim10(P(0), -(y * y - P(1) * P(3) * P(3) * x2 * x - P(2) * P(3) * P(3) * x2 * x2));
}

double fi_poly4(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double t = P(0) + P(1) * y + P(2) * y2 + P(3) * y2 * y + P(4) * y2 * y2;
	if (t < -5.)
		t = -5.;
	return -t + sqrt(x * x + z * z);
}

double fi_polytubes(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double rr = P(1) + P(2) * y + P(3) * y2 + P(4) * y2 * y + P(5) * y2 * y2, r = -10000;
	int i, n = (int)P(0);
	for (i = 0; i < n; i++) {
		double a = x - rr * sin(2 * M_PI / P(0) * i), b = z - rr * cos(2 * M_PI / P(0) * i);
		double d = -sqrt(a * a + b * b);
		r = mx(r, d);
	}
	return -r;
}

double fi_quantum(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double r, th, t;
	if (x == 0 && z == 0)
		x = 1e-6;
	r = sqrt(x * x + z * z);
	th = cos(atan2(r, y));
	r = sqrt(r * r + y * y) * 2.;
	t = r * r * exp(-r * 0.33333333) * (3. * th * th - 1);
	return (t * t - 12.0) * (-0.1);
}

double fi_quartic_saddle(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	return lim10(P(0), -(x2 * x2 - z2 * z2 - y));
}

double fi_quartic_cylinder(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double c2 = P(2) * P(2);
	return lim10(P(0), -((x2 + z2) * y * y + c2 * (x2 + z2) - c2 * P(1) * P(1)));
}

double fi_spikes(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double e[3];
	ellipsoids3(p, x2, y2, z2, e);
	return -(exp(-(x2 + y2 + z2) * P(3)) * P(4) - e[0] - e[1] - e[2]) * P(2);
}

double fi_spikes_2d(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	return -(P(0) * cos(P(1) * x) * cos(P(2) * z) * exp(-P(3) * (x * x + z * z)) - y);
}

double fi_steiners_roman(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	return lim10(P(0), -(x2 * y2 + x2 * z2 + y2 * z2 + x * y * z));
}

double fi_strophoid(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double c2 = P(3) * P(3);
	return lim10(P(0), -((P(2) - x) * (y2 + z2) - c2 * P(1) * x2 - c2 * x2 * x));
}

double fi_strophoid_2d(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double c2;
	rot2d(P(4), P(5), P(6), z, &x, &y, &x2, &y2);
	c2 = P(3) * P(3);
	return lim10(P(0), -((P(2) - x) * y2 - c2 * P(1) * x2 - c2 * x2 * x));
}

double fi_torus_gumdrop(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	double s = y2 + z2;
	return lim10(P(0), -(4 * (x2 * x2 + s * s) + 17 * x2 * s - 20 * (x2 + y2 + z2) + 17));
}

double fi_umbrella(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	return lim10(P(0), -(x2 - y * z * z));
}

double fi_witch_of_agnesi_2d(const double *p, const struct fn_ctx *cx)
{
	XYZ;
	rot2d(P(3), P(4), P(5), z, &x, &y, &x2, &y2);
	return lim10(P(0), -(P(1) * P(1) * y + x2 * y - P(2)));
}
