/* fnintern.c - the internal functions of POV-Ray's functions.inc
 * (internal(N), the f_* names): their parameter counts for every N POV-Ray
 * 3.7 has, and their values (these here, the algebraic surfaces and the
 * other shapes in fnintern2.c); f_pattern (77) exists only through
 * function { pattern { } } and is refused by name as internal(77).  p[0..2] are x, y, z; P(i) is the
 * i-th extra parameter, as functions.inc documents them. */
#include "math/fnvm.h"
#include "math/fnintern_int.h"

#include <math.h>
#include <stddef.h>

#define P(i) (p[(i) + 3])
#define X_ (p[0])
#define Y_ (p[1])
#define Z_ (p[2])

static double clamp10(double v)
{
	return v > 10.0 ? 10.0 : v < -10.0 ? -10.0 : v;
}

static double noise_at(const struct fn_ctx *cx, double x, double y, double z, int gen)
{
	double q[3];
	if (!cx || !cx->noise)
		return 0.0;
	q[0] = x; q[1] = y; q[2] = z;
	return cx->noise(q, gen, cx->user);
}

/* the generator a noise internal's parameter names: 0 is the scene's */
static int gen_of(const struct fn_ctx *cx, double v)
{
	int g = (int)v & 3;
	return g ? g : (cx ? cx->generator : 2);
}

static double f_sphere(const double *p, const struct fn_ctx *cx)
{
	(void)cx;
	return sqrt(X_ * X_ + Y_ * Y_ + Z_ * Z_) - P(0);
}

static double f_torus(const double *p, const struct fn_ctx *cx)
{
	double r = sqrt(X_ * X_ + Z_ * Z_) - P(0);
	(void)cx;
	return sqrt(r * r + Y_ * Y_) - P(1);
}

static double f_r(const double *p, const struct fn_ctx *cx)
{
	(void)cx;
	return sqrt(X_ * X_ + Y_ * Y_ + Z_ * Z_);
}

static double f_th(const double *p, const struct fn_ctx *cx)
{
	(void)cx;
	return atan2(X_, Z_);
}

static double f_ph(const double *p, const struct fn_ctx *cx)
{
	(void)cx;
	return atan2(sqrt(X_ * X_ + Z_ * Z_), Y_);
}

static double f_ellipsoid(const double *p, const struct fn_ctx *cx)
{
	(void)cx;
	return sqrt(X_ * X_ * P(0) * P(0) + Y_ * Y_ * P(1) * P(1) + Z_ * Z_ * P(2) * P(2));
}

static double f_superellipsoid(const double *p, const struct fn_ctx *cx)
{
	double e = 2.0 / P(0), n = 1.0 / P(1);
	double xy = pow(pow(fabs(X_), e) + pow(fabs(Y_), e), P(0) * n);
	(void)cx;
	return 1.0 - pow(xy + pow(fabs(Z_), 2.0 * n), P(1) * 0.5);
}

static double f_rounded_box(const double *p, const struct fn_ctx *cx)
{
	double r = P(0), q[3];
	int i;
	(void)cx;
	for (i = 0; i < 3; i++) {
		double hi = P(i + 1) - r, lo = r - P(i + 1), c = p[i];
		double over = c < hi ? 0.0 : c - hi;
		double under = c > lo ? 0.0 : lo - c;
		q[i] = under > over ? under : over;
	}
	return sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]) - r - 1e-6;
}

static double f_torus2(const double *p, const struct fn_ctx *cx)
{
	double x2 = X_ * X_, y2 = Y_ * Y_, z2 = Z_ * Z_;
	double a = P(1) * P(1), b = P(2) * P(2);
	double r = -(x2 * x2 + y2 * y2 + z2 * z2 + 2 * x2 * y2 + 2 * x2 * z2 + 2 * y2 * z2
		     - 2 * (a + b) * x2 + 2 * (a - b) * y2 - 2 * (a + b) * z2 + (a - b) * (a - b));
	(void)cx;
	return clamp10(P(0) * r);
}

static double f_paraboloid(const double *p, const struct fn_ctx *cx)
{
	(void)cx;
	return clamp10(-P(0) * (X_ * X_ - Y_ + Z_ * Z_));
}

static double f_heart(const double *p, const struct fn_ctx *cx)
{
	double x2 = X_ * X_, y2 = Y_ * Y_, z2 = Z_ * Z_, s = 2 * x2 + y2 + z2 - 1;
	(void)cx;
	return clamp10(-P(0) * (s * s * s - 0.1 * x2 * z2 * Z_ - y2 * z2 * Z_));
}

static double f_glob(const double *p, const struct fn_ctx *cx)
{
	double x2 = X_ * X_;
	(void)cx;
	return clamp10(P(0) * (0.5 * x2 * x2 * X_ + 0.5 * x2 * x2 - (Y_ * Y_ + Z_ * Z_)));
}

static double f_mitre(const double *p, const struct fn_ctx *cx)
{
	double x2 = X_ * X_, y2 = Y_ * Y_, z2 = Z_ * Z_;
	(void)cx;
	return clamp10(-P(0) * (4 * x2 * (x2 + y2 + z2) - y2 * (1 - y2 - z2)));
}

static double f_pillow(const double *p, const struct fn_ctx *cx)
{
	double x2 = X_ * X_, y2 = Y_ * Y_, z2 = Z_ * Z_;
	(void)cx;
	return clamp10(P(0) * (x2 * x2 + y2 * y2 + z2 * z2 - (x2 + y2 + z2)));
}

static double f_quartic_paraboloid(const double *p, const struct fn_ctx *cx)
{
	double x2 = X_ * X_, z2 = Z_ * Z_;
	(void)cx;
	return clamp10(-P(0) * (x2 * x2 + z2 * z2 - Y_));
}

static double f_witch_of_agnesi(const double *p, const struct fn_ctx *cx)
{
	(void)cx;
	return clamp10(-P(0) * (P(1) * (Y_ - 1) + (X_ * X_ + Z_ * Z_) * Y_));
}

static double f_blob(const double *p, const struct fn_ctx *cx)
{
	double y2 = Y_ * Y_, z2 = Z_ * Z_, h = P(0) * 0.5, a, b;
	(void)cx;
	a = ((X_ + h) * (X_ + h) + y2 + z2) * P(2) * P(2);
	if (a > 1.0)
		a = 1.0;
	b = ((X_ - h) * (X_ - h) + y2 + z2) * P(4) * P(4);
	if (b > 1.0)
		b = 1.0;
	return -(P(1) * (1 - a) * (1 - a) + P(3) * (1 - b) * (1 - b));
}

static double f_noise3d(const double *p, const struct fn_ctx *cx)
{
	return noise_at(cx, X_, Y_, Z_, cx ? cx->generator : 2);
}

static double f_noise_generator(const double *p, const struct fn_ctx *cx)
{
	return noise_at(cx, X_, Y_, Z_, gen_of(cx, P(0)));
}

/* |2 noise - 1| against the offset, squared */
static double ridged(const struct fn_ctx *cx, const double v[3], double off, int gen)
{
	double s = fabs(noise_at(cx, v[0], v[1], v[2], gen) * 2.0 - 1.0);
	s = off - s;
	return s * s;
}

static double f_ridged_mf(const double *p, const struct fn_ctx *cx)
{
	double v[3] = { X_, Y_, Z_ }, sig, res, freq = 1.0;
	int gen = gen_of(cx, P(5)), i;
	sig = ridged(cx, v, P(3), gen);
	res = sig;
	for (i = 1; i < P(2); i++) {
		double w;
		freq *= P(1);
		v[0] *= P(1); v[1] *= P(1); v[2] *= P(1);
		w = sig * P(4);
		w = w > 1.0 ? 1.0 : w < 0.0 ? 0.0 : w;
		sig = ridged(cx, v, P(3), gen) * w;
		res += sig * pow(freq, -P(0));
	}
	return res;
}

static double f_hetero_mf(const double *p, const struct fn_ctx *cx)
{
	double v[3] = { X_, Y_, Z_ }, sig, f = pow(P(1), -P(0)), ea = f, rem;
	int gen = gen_of(cx, P(5)), i, k;
	sig = noise_at(cx, v[0], v[1], v[2], gen) * 2.0 - 1.0 + P(3);
	v[0] *= P(1); v[1] *= P(1); v[2] *= P(1);
	for (i = 1; i < P(2); i++) {
		double inc = (noise_at(cx, v[0], v[1], v[2], gen) * 2.0 - 1.0 + P(3)) * ea;
		for (k = (int)P(4); k > 0; k--)
			inc *= sig;
		sig += inc;
		v[0] *= P(1); v[1] *= P(1); v[2] *= P(1);
		ea *= f;
	}
	rem = P(2) - (int)P(2);
	if (rem != 0.0)
		sig += rem * (noise_at(cx, v[0], v[1], v[2], gen) * 2.0 - 1.0 + P(3)) * ea * sig;
	return sig;
}

static double f_ridge(const double *p, const struct fn_ctx *cx)
{
	double l = P(0), o = P(2), off = P(3), ridge = P(4), tot = 1.0, v, val;
	double rs = 1.0 / fmax(ridge, 1.0 - ridge), sc = 1.0 / fmax(off, 1.0 - off);
	int oct = (int)P(1), gen = gen_of(cx, P(5)), i;
	double resid = P(1) - oct;
	v = fabs(noise_at(cx, X_, Y_, Z_, gen) - ridge) * rs;
	val = v - off;
	for (i = 2; i <= oct; i++) {
		v = fabs(noise_at(cx, X_ * l, Y_ * l, Z_ * l, gen) - ridge) * rs;
		val += o * (v - off);
		tot += o;
		l *= P(0);
		o *= P(2);
	}
	if (resid != 0.0) {
		v = fabs(noise_at(cx, X_ * l, Y_ * l, Z_ * l, gen) - ridge) * rs;
		val += o * (v - off) * resid;
		tot += o * resid;
	}
	return val * sc / tot;
}

/* helix and spiral cross sections: 1 circle, 0 square, else a superellipse */
static double section(double a, double b, double shape)
{
	double e;
	if (shape == 1.0)
		return sqrt(a * a + b * b);
	if (shape == 0.0)
		return fmax(fabs(a), fabs(b));
	e = 2.0 / shape;
	return pow(pow(fabs(a), e) + pow(fabs(b), e), 1.0 / e);
}

static double f_helix1(const double *p, const struct fn_ctx *cx)
{
	double x = X_, z = Z_, r = sqrt(x * x + z * z), th, r2;
	const double tau = 2.0 * M_PI;
	(void)cx;
	if (x == 0.0 && z == 0.0)
		x = 0.000001;
	th = fmod(atan2(z, x) * P(0) + Y_ * P(1) * P(0), tau);
	if (th < 0)
		th += tau;
	z = (th - M_PI) / P(4) / (P(1) * P(0));
	x = r - P(3);
	if (P(5) == 1.0) {
		r2 = sqrt(x * x + z * z);
	} else {
		if (P(6) != 0.0) {
			double c = cos(P(6) * M_PI / 180.0), s = sin(P(6) * M_PI / 180.0);
			double x2 = x * c - z * s;
			z = x * s + z * c;
			x = x2;
		}
		r2 = P(5) != 0.0 ? pow(pow(fabs(x), 2.0 / P(5)) + pow(fabs(z), 2.0 / P(5)), P(5) * 0.5)
				 : fmax(fabs(x), fabs(z));
	}
	return fmin(P(3) + r, r2) - P(2);
}

static double f_spiral(const double *p, const struct fn_ctx *cx)
{
	double x = X_, z = Z_, r = sqrt(x * x + z * z), r2;
	(void)cx;
	if (x == 0.0 && z == 0.0)
		x = 0.000001;
	r += P(0) * atan2(z, x) / (2.0 * M_PI);
	r2 = section(fmod(r, P(0)) - P(0) * 0.5, Y_, P(5));
	r = sqrt(x * x + Y_ * Y_ + z * z);
	return -fmin(P(2) - r, P(1) - fmin(r2, r));
}

typedef double (*fn_intern_fn)(const double *p, const struct fn_ctx *cx);

static const struct {
	const char *name;
	int nparams;
	fn_intern_fn f;
} table[FN_NINTERNAL] = {
	{ "f_algbr_cyl1", 8, fi_algbr_cyl1 }, /* 0 */
	{ "f_algbr_cyl2", 8, fi_algbr_cyl2 }, /* 1 */
	{ "f_algbr_cyl3", 8, fi_algbr_cyl3 }, /* 2 */
	{ "f_algbr_cyl4", 8, fi_algbr_cyl4 }, /* 3 */
	{ "f_bicorn", 5, fi_bicorn }, /* 4 */
	{ "f_bifolia", 5, fi_bifolia }, /* 5 */
	{ "f_blob", 8, f_blob }, /* 6 */
	{ "f_blob2", 7, fi_blob2 }, /* 7 */
	{ "f_boy_surface", 5, fi_boy_surface }, /* 8 */
	{ "f_comma", 4, fi_comma }, /* 9 */
	{ "f_cross_ellipsoids", 7, fi_cross_ellipsoids }, /* 10 */
	{ "f_crossed_trough", 4, fi_crossed_trough }, /* 11 */
	{ "f_cubic_saddle", 4, fi_cubic_saddle }, /* 12 */
	{ "f_cushion", 4, fi_cushion }, /* 13 */
	{ "f_devils_curve", 4, fi_devils_curve }, /* 14 */
	{ "f_devils_curve_2d", 9, fi_devils_curve_2d }, /* 15 */
	{ "f_dupin_cyclid", 9, fi_dupin_cyclid }, /* 16 */
	{ "f_ellipsoid", 6, f_ellipsoid }, /* 17 */
	{ "f_enneper", 4, fi_enneper }, /* 18 */
	{ "f_flange_cover", 7, fi_flange_cover }, /* 19 */
	{ "f_folium_surface", 6, fi_folium_surface }, /* 20 */
	{ "f_folium_surface_2d", 9, fi_folium_surface_2d }, /* 21 */
	{ "f_glob", 4, f_glob }, /* 22 */
	{ "f_heart", 4, f_heart }, /* 23 */
	{ "f_helical_torus", 13, fi_helical_torus }, /* 24 */
	{ "f_helix1", 10, f_helix1 }, /* 25 */
	{ "f_helix2", 10, fi_helix2 }, /* 26 */
	{ "f_hex_x", 4, fi_hex_x }, /* 27 */
	{ "f_hex_y", 4, fi_hex_y }, /* 28 */
	{ "f_hetero_mf", 9, f_hetero_mf }, /* 29 */
	{ "f_hunt_surface", 4, fi_hunt_surface }, /* 30 */
	{ "f_hyperbolic_torus", 6, fi_hyperbolic_torus }, /* 31 */
	{ "f_isect_ellipsoids", 7, fi_isect_ellipsoids }, /* 32 */
	{ "f_kampyle_of_eudoxus", 6, fi_kampyle_of_eudoxus }, /* 33 */
	{ "f_kampyle_of_eudoxus_2d", 9, fi_kampyle_of_eudoxus_2d }, /* 34 */
	{ "f_klein_bottle", 4, fi_klein_bottle }, /* 35 */
	{ "f_kummer_surface_v1", 4, fi_kummer_surface_v1 }, /* 36 */
	{ "f_kummer_surface_v2", 7, fi_kummer_surface_v2 }, /* 37 */
	{ "f_lemniscate_of_gerono", 4, fi_lemniscate_of_gerono }, /* 38 */
	{ "f_lemniscate_of_gerono_2d", 9, fi_lemniscate_of_gerono_2d }, /* 39 */
	{ "f_mesh1", 8, fi_mesh1 }, /* 40 */
	{ "f_mitre", 4, f_mitre }, /* 41 */
	{ "f_nodal_cubic", 4, fi_nodal_cubic }, /* 42 */
	{ "f_odd", 4, fi_odd }, /* 43 */
	{ "f_ovals_of_cassini", 7, fi_ovals_of_cassini }, /* 44 */
	{ "f_paraboloid", 4, f_paraboloid }, /* 45 */
	{ "f_parabolic_torus", 6, fi_parabolic_torus }, /* 46 */
	{ "f_ph", 3, f_ph }, /* 47 */
	{ "f_pillow", 4, f_pillow }, /* 48 */
	{ "f_piriform", 4, fi_piriform }, /* 49 */
	{ "f_piriform_2d", 10, fi_piriform_2d }, /* 50 */
	{ "f_poly4", 8, fi_poly4 }, /* 51 */
	{ "f_polytubes", 9, fi_polytubes }, /* 52 */
	{ "f_quantum", 4, fi_quantum }, /* 53 */
	{ "f_quartic_paraboloid", 4, f_quartic_paraboloid }, /* 54 */
	{ "f_quartic_saddle", 4, fi_quartic_saddle }, /* 55 */
	{ "f_quartic_cylinder", 6, fi_quartic_cylinder }, /* 56 */
	{ "f_r", 3, f_r }, /* 57 */
	{ "f_ridge", 9, f_ridge }, /* 58 */
	{ "f_ridged_mf", 9, f_ridged_mf }, /* 59 */
	{ "f_rounded_box", 7, f_rounded_box }, /* 60 */
	{ "f_sphere", 4, f_sphere }, /* 61 */
	{ "f_spikes", 8, fi_spikes }, /* 62 */
	{ "f_spikes_2d", 7, fi_spikes_2d }, /* 63 */
	{ "f_spiral", 9, f_spiral }, /* 64 */
	{ "f_steiners_roman", 4, fi_steiners_roman }, /* 65 */
	{ "f_strophoid", 7, fi_strophoid }, /* 66 */
	{ "f_strophoid_2d", 10, fi_strophoid_2d }, /* 67 */
	{ "f_superellipsoid", 5, f_superellipsoid }, /* 68 */
	{ "f_th", 3, f_th }, /* 69 */
	{ "f_torus", 5, f_torus }, /* 70 */
	{ "f_torus2", 6, f_torus2 }, /* 71 */
	{ "f_torus_gumdrop", 4, fi_torus_gumdrop }, /* 72 */
	{ "f_umbrella", 4, fi_umbrella }, /* 73 */
	{ "f_witch_of_agnesi", 5, f_witch_of_agnesi }, /* 74 */
	{ "f_witch_of_agnesi_2d", 9, fi_witch_of_agnesi_2d }, /* 75 */
	{ "f_noise3d", 3, f_noise3d }, /* 76 */
	{ "f_pattern", 3, NULL }, /* 77 */
	{ "f_noise_generator", 4, f_noise_generator }, /* 78 */
};

int fn_internal_params(int n)
{
	return n >= 0 && n < FN_NINTERNAL ? table[n].nparams : 0;
}

const char *fn_internal_name(int n)
{
	return n >= 0 && n < FN_NINTERNAL ? table[n].name : "";
}

int fn_internal_modelled(int n)
{
	return n >= 0 && n < FN_NINTERNAL && table[n].f != NULL;
}

int fn_internal_noise(int n)
{
	switch (n) {
	case 29: case 58: case 59: case 76: case 78:
		return 1;
	default:
		return 0;
	}
}

double fn_internal(int n, const double *p, const struct fn_ctx *cx)
{
	return table[n].f(p, cx);
}
