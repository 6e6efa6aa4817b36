/* render.c - render_frame(): camera rays, sampling (POVRAY_FACTS 1.4, 9.x)
 * and the OpenMP tile loop. */
#include "strahl/render.h"

#include <omp.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "render/focal.h"
#include "render/noise.h"
#include "render/normal.h"
#include "render/photons.h"
#include "render/radiosity.h"
#include "render/meshcam.h"
#include "render/render_internal.h"
#include "render/tables.h"
#include "render/trace.h"
#include "util/arena.h"
#include "util/team.h"

void render_opts_default(struct render_opts *o)
{
	memset(o, 0, sizeof *o);
	o->width = 800;
	o->height = 600;
	o->threads = 0;
	o->quality = 9;
	o->aa_method = 0;
	o->aa_threshold = 0.3;
	o->aa_depth = 3;
	o->jitter = true;
	o->jitter_amount = 1.0;
	o->block_size = 32;
	o->spp = 0;
	o->alpha = false;
}

/* ---- deterministic jitter (POVRAY_FACTS 6.7, 9.4) ---------------------- */

unsigned render_hash(int i) { return noise_hash[i & 0xFFF]; }

void render_jitter2d(double x, double y, double *jx, double *jy)
{
	int ix = (int)(1021 * x), iy = (int)(1019 * y);
	int ix2 = (int)(1019 * x), iy2 = (int)(1021 * y);
	*jx = rt_jitter[noise_hash[(noise_hash[ix & 0xFFF] ^ iy) & 0xFFF] & 0xFF];
	*jy = rt_jitter[noise_hash[(noise_hash[ix2 & 0xFFF] ^ iy2) & 0xFFF] & 0xFF];
}

/* ---- camera ----------------------------------------------------------------- */

struct rctx {
	const struct rform *rf;
	const struct render_opts *o;
	int W, H;
	struct containers cam_cont;
	double aa_gamma; /* exponent applied before the threshold test */
	bool blur;       /* focal blur: sample() goes through blur_sample() */
	struct focal focal;
	struct rad_shared *rad; /* radiosity (NULL: none) */
	struct photon_map *ph;  /* photons (NULL: none) */
};

/* a d + b u + c r, normalised */
static vec3 comb3(double a, vec3 d, double b, vec3 u, double c, vec3 r)
{
	return v3_norm(v3_add(v3_scale(d, a), v3_add(v3_scale(u, b), v3_scale(r, c))));
}

/* POV-Ray's other projections (tracepixel.cpp CreateCameraRay): right, up
 * and direction are unit vectors for the cylinder, ultra wide angle,
 * fisheye and omnimax cameras, as given for panoramic and spherical.
 * *sp: the point of the camera's screen a camera normal is evaluated at
 * (the projection's own two coordinates, as POV-Ray takes them). */
static bool other_camera_ray(const struct rform *rf, double px, double py, int W, int H, vec3 *ro, vec3 *rd,
			     vec3 *sp)
{
	vec3 R = rf->cam_right, U = rf->cam_up, D = rf->cam_dir;
	double lr = v3_len(R), lu = v3_len(U), deg = M_PI / 180.0, A = rf->cam_angle;
	double x0 = px / W - 0.5, y0 = 0.5 - py / H;
	enum camera_kind k = rf->cam_kind;
	*ro = v3(0, 0, 0);
	if (k != CAM_PANORAMIC && k != CAM_SPHERICAL) {
		R = v3_norm(R);
		U = v3_norm(U);
		D = v3_norm(D);
	}
	switch (k) {
	case CAM_FISHEYE: case CAM_OMNIMAX: {
		double rad, phi, th;
		x0 *= 2;
		y0 *= 2;
		if (k == CAM_FISHEYE) {
			x0 *= lr;
			y0 *= lu;
		} else {
			double ar = lr / lu;
			if (ar > 1.0) {
				if (ar > 1.283458) {
					x0 *= ar / 1.283458;
					y0 = (y0 - 1.0) / 1.283458 + 1.0;
				} else {
					y0 = (y0 - 1.0) / ar + 1.0;
				}
			} else {
				y0 /= ar;
			}
		}
		rad = sqrt(x0 * x0 + y0 * y0);
		if (rad > 1.0)
			return false;
		phi = rad == 0 ? 0 : x0 < 0 ? M_PI - asin(y0 / rad) : asin(y0 / rad);
		th = k == CAM_FISHEYE ? rad * A * (M_PI / 360.0)
				      : 1.411269 * rad - 0.09439 * rad * rad * rad + 0.25674 * pow(rad, 5);
		if (k == CAM_OMNIMAX && sin(phi) * sin(th) < tan(135.0 * deg) * cos(th))
			return false;
		*rd = comb3(cos(th), D, sin(phi) * sin(th), U, cos(phi) * sin(th), R);
		*sp = v3(phi, th, 0);
		return true;
	}
	case CAM_PANORAMIC: {
		double a = (1.0 - px / W) * M_PI, b = M_PI_2 * 2 * y0, ty;
		ty = fabs(M_PI_2 - fabs(b)) < 1e-10 ? (b > 0 ? 2e10 : -2e10) : tan(b);
		*rd = comb3(sin(a), D, ty, U, cos(a), R);
		*sp = v3(a, b, 0);
		return true;
	}
	case CAM_ULTRA_WIDE_ANGLE: {
		double a = x0 * A * deg, b = y0 * A * (lu / lr) * deg;
		*rd = comb3(cos(a) * cos(b), D, sin(b), U, sin(a), R);
		*sp = v3(a, b, 0);
		return true;
	}
	case CAM_CYLINDER1: case CAM_CYLINDER3: {
		double a = x0 * A * deg, h = y0 * lu;
		if (k == CAM_CYLINDER1) {
			*rd = comb3(cos(a), D, h, U, sin(a), R);
		} else {
			*rd = comb3(cos(a), D, 0, U, sin(a), R);
			*ro = v3_scale(U, h);
		}
		*sp = v3(a, h, 0);
		return true;
	}
	case CAM_CYLINDER2: case CAM_CYLINDER4: {
		double b = y0 * A * deg, w = x0 * lr;
		if (k == CAM_CYLINDER2) {
			*rd = comb3(cos(b), D, sin(b), U, w, R);
		} else {
			*rd = comb3(cos(b), D, sin(b), U, 0, R);
			*ro = v3_scale(R, w);
		}
		*sp = v3(w, b, 0);
		return true;
	}
	case CAM_SPHERICAL: {
		/* latitude: direction turned about right by -y; longitude:
		 * that turned about up by x (left-handed rotations, as
		 * POV-Ray's Compute_Axis_Rotation_Transform) */
		struct xform t1, t2;
		vec3 v;
		xform_axis_rotate(&t1, R, -(y0 * rf->cam_vangle));
		v = xform_dir(&t1, D);
		xform_axis_rotate(&t2, U, x0 * rf->cam_angle);
		*rd = v3_norm(xform_dir(&t2, v));
		*sp = v3(x0 * rf->cam_angle * deg, y0 * rf->cam_vangle * deg, 0);
		return true;
	}
	default:
		return false;
	}
}

bool render_camera_ray(const struct rform *rf, int W, int H, double px, double py, vec3 *ro,
		       vec3 *rd)
{
	double x0 = px / W - 0.5, y0 = 0.5 - py / H;
	vec3 sp = v3(x0, y0, 0);
	if (rf->cam_kind == CAM_ORTHOGRAPHIC) {
		*ro = v3_add(v3_scale(rf->cam_right, x0), v3_scale(rf->cam_up, y0));
		*rd = v3_norm(rf->cam_dir);
	} else if (rf->cam_kind == CAM_PERSPECTIVE) {
		*ro = v3(0, 0, 0);
		*rd = v3_norm(v3_add(rf->cam_dir, v3_add(v3_scale(rf->cam_right, x0),
							  v3_scale(rf->cam_up, y0))));
	} else if (!other_camera_ray(rf, px, py, W, H, ro, rd, &sp)) {
		return false;
	}
	/* camera { normal }: the unit direction bent by the normal at the
	 * screen point, as POV-Ray perturbs a surface normal */
	if (rf->cam_normal)
		*rd = normal_perturb(rf->cam_normal, *rd, sp);
	return true;
}

static void cadd(struct col5 *a, const struct col5 *b, double s);

/* One ray of a focal blur sample, number k, at pixel coordinates (px, py):
 * the perspective ray from a point of the aperture to where the pinhole
 * ray meets the focal plane (tracepixel.cpp's JitterCameraRay), the camera
 * normal after that, as in POV-Ray. */
static struct col5 blur_ray(struct rctx *R, struct tctx *c, double px, double py, int k)
{
	const struct rform *rf = R->rf;
	const struct focal *f = &R->focal;
	double x0 = px / R->W - 0.5, y0 = 0.5 - py / R->H, xj, yj;
	vec3 d = v3_add(rf->cam_dir, v3_add(v3_scale(rf->cam_right, x0), v3_scale(rf->cam_up, y0)));
	struct containers ct;
	/* POV-Ray's own coordinates: x + 0.5, y - 0.5 of its pixel grid */
	render_jitter2d(px, py - 1, &xj, &yj);
	double xl = f->r * (f->grid[k][0] + xj * f->max_jitter * 2.0);
	double yl = f->r * (f->grid[k][1] + yj * f->max_jitter * 2.0);
	vec3 defl = v3_sub(v3_scale(f->xp, xl), v3_scale(f->yp, yl));
	vec3 rd = v3_norm(v3_sub(v3_scale(d, f->fdist), defl));
	if (rf->cam_normal)
		rd = normal_perturb(rf->cam_normal, rd, v3(x0, y0, 0));
	c->rays_camera++;
	trace_containers_at(rf, defl, &ct);
	return trace_ray(c, defl, rd, 1, 1.0, RT_CAMERA, &ct, NULL);
}

/* A focal blur sample at (px, py) (tracepixel.cpp's TraceRayWithFocalBlur):
 * rounds of rays at sub-pixel offsets from the noise hash, jittered, until
 * the variance of the mean is under the threshold or all rays are in. */
static struct col5 blur_sample(struct rctx *R, struct tctx *c, double px, double py)
{
	const struct focal *f = &R->focal;
	double X = px - 0.5, Y = py - 0.5; /* POV-Ray's pixel coordinates */
	int seed = (int)(X * 313.0 + 11.0) + (int)(Y * 311.0 + 17.0);
	int nr = 0, level = 0;
	struct col5 sum = { 0, 0, 0, 0, 0 };
	double s1[4] = { 0, 0, 0, 0 }, s2[4] = { 0, 0, 0, 0 };
	do {
		int ns = 4;
		if (f->rounds && f->rounds[level] > 0)
			ns = f->rounds[level++];
		for (int i = 0; i < ns && nr < f->n; i++, nr++) {
			int dxi = (int)(render_hash(seed + nr) % 16), dyi = (int)(render_hash(seed + nr + 1) % 16);
			double dx = (2 * dxi + 1) / 32.0 - 0.5, dy = (2 * dyi + 1) / 32.0 - 0.5, jx, jy;
			render_jitter2d(dx, dy, &jx, &jy);
			dx += (jx - 0.5) / 16.0;
			dy += (jy - 0.5) / 16.0;
			struct col5 s = blur_ray(R, c, px + dx, py + dy, nr);
			double ch[4] = { s.r, s.g, s.b, s.t };
			cadd(&sum, &s, 1.0);
			for (int k = 0; k < 4; k++) {
				s1[k] += ch[k];
				s2[k] += ch[k] * ch[k];
			}
		}
		double n = nr;
		bool calm = nr >= f->nmin;
		for (int k = 0; k < 4 && calm; k++)
			calm = (s2[k] / n - (s1[k] / n) * (s1[k] / n)) / n < f->thr[nr - 1];
		if (calm)
			break;
	} while (nr < f->n);
	double k = 1.0 / nr;
	sum.r *= k;
	sum.g *= k;
	sum.b *= k;
	sum.f *= k;
	sum.t *= k;
	return sum;
}

/* a mesh camera's sample: the mean of the rays it shoots (meshcam.h);
 * none shot: transparent black, as POV-Ray leaves such a pixel */
static struct col5 meshcam_sample(struct rctx *R, struct tctx *c, double px, double py)
{
	struct col5 sum = { 0, 0, 0, 0, 0 };
	int n = 0;
	vec3 ro, rd;
	for (int k = 0; k < R->rf->meshcam->rays; k++) {
		if (!meshcam_ray(R->rf->meshcam, R->W, R->H, px, py, k, &ro, &rd))
			continue;
		struct containers ct;
		c->rays_camera++;
		trace_containers_at(R->rf, ro, &ct);
		struct col5 s = trace_ray(c, ro, rd, 1, 1.0, RT_CAMERA, &ct, NULL);
		cadd(&sum, &s, 1.0);
		n++;
	}
	if (!n) {
		struct col5 none = { 0, 0, 0, 0, 1 };
		return none;
	}
	double k = 1.0 / n;
	sum.r *= k;
	sum.g *= k;
	sum.b *= k;
	sum.f *= k;
	sum.t *= k;
	return sum;
}

/* one camera sample at continuous pixel coordinates (centre = col + 0.5) */
static struct col5 sample(struct rctx *R, struct tctx *c, double px, double py)
{
	vec3 ro, rd;
	if (R->blur)
		return blur_sample(R, c, px, py);
	if (R->rf->meshcam)
		return meshcam_sample(R, c, px, py);
	if (!render_camera_ray(R->rf, R->W, R->H, px, py, &ro, &rd)) {
		struct col5 none = { 0, 0, 0, 0, 1 };
		return none;
	}
	c->rays_camera++;
	if (R->rf->cam_kind == CAM_ORTHOGRAPHIC || R->rf->cam_kind == CAM_CYLINDER3 ||
	    R->rf->cam_kind == CAM_CYLINDER4) {
		struct containers ct;
		trace_containers_at(R->rf, ro, &ct);
		return trace_ray(c, ro, rd, 1, 1.0, RT_CAMERA, &ct, NULL);
	}
	return trace_ray(c, ro, rd, 1, 1.0, RT_CAMERA, &R->cam_cont, NULL);
}

/* a pretrace sample of radiosity (its colour is not kept) */
static void pretrace_px(void *ud, struct tctx *c, double px, double py)
{
	(void)sample(ud, c, px, py);
}

/* AA threshold test on gamma-encoded colours (POVRAY_FACTS 9.2): x^0.4,
 * transcoded from the working gamma G as (x^G)^0.4.  Checked against
 * POV-Ray renders: with no gamma handling at all (mode None) it is plain
 * x^0.4, with assumed_gamma 2.2 it is x^(2.2/2.5). */
static double enc(const struct rctx *R, double x)
{
	if (!(x > 0))
		return 0;
	return pow(x, R->aa_gamma);
}

static bool col_differ(const struct rctx *R, const struct col5 *a, const struct col5 *b)
{
	double d = fabs(enc(R, a->r) - enc(R, b->r)) + fabs(enc(R, a->g) - enc(R, b->g)) +
		   fabs(enc(R, a->b) - enc(R, b->b)) + fabs(a->t - b->t);
	return d >= R->o->aa_threshold;
}

static void put(struct image *im, int col, int row, const struct col5 *c)
{
	float *p = &im->px[((size_t)row * (size_t)im->width + (size_t)col) * 4];
	p[0] = (float)c->r;
	p[1] = (float)c->g;
	p[2] = (float)c->b;
	p[3] = (float)(1.0 - c->t);
}

static void cadd(struct col5 *a, const struct col5 *b, double s)
{
	a->r += b->r * s;
	a->g += b->g * s;
	a->b += b->b * s;
	a->f += b->f * s;
	a->t += b->t * s;
}

static bool cancelled(const struct render_opts *o) { return o->cancel && *o->cancel; }

/* ---- method 0 and spp ------------------------------------------------------- */

static uint32_t mix32(uint32_t x)
{
	x ^= x >> 16;
	x *= 0x7feb352dU;
	x ^= x >> 15;
	x *= 0x846ca68bU;
	x ^= x >> 16;
	return x;
}

static void block_plain(struct rctx *R, struct tctx *c, struct image *im, int x0, int y0, int w,
			int h)
{
	int spp = R->o->spp;
	int n = 0;
	if (spp > 0) {
		n = 1;
		while (n * n < spp)
			n++;
	}
	for (int y = y0; y < y0 + h; y++) {
		if (cancelled(R->o))
			return;
		for (int x = x0; x < x0 + w; x++) {
			struct col5 s;
			if (n > 0 && cancelled(R->o))
				return;
			if (n == 0) {
				s = sample(R, c, x + 0.5, y + 0.5);
			} else {
				struct col5 acc = { 0, 0, 0, 0, 0 };
				for (int j = 0; j < n; j++)
					for (int i = 0; i < n; i++) {
						double jx = 0.5, jy = 0.5;
						if (R->o->jitter) {
							uint32_t hh = mix32((uint32_t)(y * 40503 + x) * 2654435761u ^
									    (uint32_t)(j * n + i));
							jx = (hh & 0xFFFF) / 65536.0;
							jy = (hh >> 16) / 65536.0;
						}
						struct col5 t = sample(R, c, x + (i + jx) / n, y + (j + jy) / n);
						cadd(&acc, &t, 1.0);
					}
				s = acc;
				double k = 1.0 / (n * n);
				s.r *= k;
				s.g *= k;
				s.b *= k;
				s.f *= k;
				s.t *= k;
			}
			put(im, x, y, &s);
		}
	}
}

/* ---- method 1: non-adaptive supersampling of differing pixels -------------- */

static void supersample(struct rctx *R, struct tctx *c, int x, int y, struct col5 *col)
{
	int n = R->o->aa_depth;
	struct col5 acc = *col;
	double amt = R->o->jitter ? R->o->jitter_amount / n : 0;
	/* POV-Ray's sub-sample offsets, summed step by step as it sums them;
	 * its jitter hashes the pixel's corner coordinates plus the offset */
	double step = 1.0 / n, range = 0.5 - step * 0.5, oy = -range;
	for (int j = 0; j < n; j++, oy += step) {
		double ox = -range;
		for (int i = 0; i < n; i++, ox += step) {
			double px = x + 0.5 + ox, py = y + 0.5 + oy;
			if (amt != 0) {
				double jx, jy;
				render_jitter2d(x + ox, y + oy, &jx, &jy);
				px += jx * amt;
				py += jy * amt;
			}
			struct col5 s = sample(R, c, px, py);
			cadd(&acc, &s, 1.0);
		}
	}
	double k = 1.0 / (n * n + 1);
	acc.r *= k;
	acc.g *= k;
	acc.b *= k;
	acc.f *= k;
	acc.t *= k;
	*col = acc;
}

static void block_m1(struct rctx *R, struct tctx *c, struct image *im, int x0, int y0, int w,
		     int h, struct col5 *buf, unsigned char *done)
{
	/* buffer (w+1) x (h+1): index 0 row/column is the frame */
	int bw = w + 1;
	for (int j = 0; j <= h; j++) {
		if (cancelled(R->o))
			return;
		for (int i = 0; i <= w; i++) {
			int x = x0 + i - 1, y = y0 + j - 1;
			size_t k = (size_t)j * bw + i;
			done[k] = (i == 0 || j == 0) ? 1 : 0;
			/* the frame is traced even outside the image, as POV-Ray does */
			if (i == 0 && j == 0)
				continue;
			buf[k] = sample(R, c, x + 0.5, y + 0.5);
		}
	}
	for (int j = 1; j <= h; j++)
		for (int i = 1; i <= w; i++) {
			int x = x0 + i - 1, y = y0 + j - 1;
			size_t k = (size_t)j * bw + i, kl = k - 1, kt = k - bw;
			bool dl = col_differ(R, &buf[k], &buf[kl]);
			bool dt = col_differ(R, &buf[k], &buf[kt]);
			if (!dl && !dt)
				continue;
			if (!done[k]) {
				supersample(R, c, x, y, &buf[k]);
				done[k] = 1;
			}
			if (dl && !done[kl]) {
				supersample(R, c, x - 1, y, &buf[kl]);
				done[kl] = 1;
			}
			if (dt && !done[kt]) {
				supersample(R, c, x, y - 1, &buf[kt]);
				done[kt] = 1;
			}
		}
	for (int j = 1; j <= h; j++)
		for (int i = 1; i <= w; i++)
			put(im, x0 + i - 1, y0 + j - 1, &buf[(size_t)j * bw + i]);
}

/* ---- method 2: adaptive recursive subdivision ------------------------------ */

static struct col5 subdivide(struct rctx *R, struct tctx *c, double x, double y, double s,
			     int level, struct col5 c00, struct col5 c10, struct col5 c01,
			     struct col5 c11)
{
	bool d = col_differ(R, &c00, &c10) || col_differ(R, &c00, &c01) ||
		 col_differ(R, &c00, &c11) || col_differ(R, &c10, &c01) ||
		 col_differ(R, &c10, &c11) || col_differ(R, &c01, &c11);
	struct col5 r = { 0, 0, 0, 0, 0 };
	if (!d || level <= 0) {
		cadd(&r, &c00, 0.25);
		cadd(&r, &c10, 0.25);
		cadd(&r, &c01, 0.25);
		cadd(&r, &c11, 0.25);
		return r;
	}
	double h = s * 0.5;
	double amt = R->o->jitter ? R->o->jitter_amount / ((1 << R->o->aa_depth) + 1) : 0;
	double pts[5][2] = { { x + h, y }, { x, y + h }, { x + h, y + h }, { x + s, y + h }, { x + h, y + s } };
	struct col5 m[5];
	for (int i = 0; i < 5; i++) {
		double px = pts[i][0], py = pts[i][1];
		if (amt != 0) {
			/* POV-Ray hashes its own coordinates: pixel centres on
			 * whole numbers, strahl's on halves */
			double jx, jy;
			render_jitter2d(px - 0.5, py - 0.5, &jx, &jy);
			px += jx * amt;
			py += jy * amt;
		}
		m[i] = sample(R, c, px, py);
	}
	struct col5 q0 = subdivide(R, c, x, y, h, level - 1, c00, m[0], m[1], m[2]);
	struct col5 q1 = subdivide(R, c, x + h, y, h, level - 1, m[0], c10, m[2], m[3]);
	struct col5 q2 = subdivide(R, c, x, y + h, h, level - 1, m[1], m[2], c01, m[4]);
	struct col5 q3 = subdivide(R, c, x + h, y + h, h, level - 1, m[2], m[3], m[4], c11);
	cadd(&r, &q0, 0.25);
	cadd(&r, &q1, 0.25);
	cadd(&r, &q2, 0.25);
	cadd(&r, &q3, 0.25);
	return r;
}

static void block_m2(struct rctx *R, struct tctx *c, struct image *im, int x0, int y0, int w,
		     int h, struct col5 *buf)
{
	int bw = w + 1;
	for (int j = 0; j <= h; j++) {
		if (cancelled(R->o))
			return;
		for (int i = 0; i <= w; i++)
			buf[(size_t)j * bw + i] = sample(R, c, x0 + i, y0 + j);
	}
	for (int j = 0; j < h; j++)
		for (int i = 0; i < w; i++) {
			size_t k = (size_t)j * bw + i;
			struct col5 r = subdivide(R, c, x0 + i, y0 + j, 1.0, R->o->aa_depth - 1, buf[k],
						  buf[k + 1], buf[k + bw], buf[k + bw + 1]);
			put(im, x0 + i, y0 + j, &r);
		}
}

/* ---- the stacks of the render threads ---------------------------------------- */

/* A ray recurses trace_level -> trace_shade -> trace_level once per level
 * and once per surface a straight-on ray passes (those keep their level),
 * and the CSG tests recurse once per CSG level.  The bytes per level,
 * measured (frames of gcc 12 -O2: trace_level 416 + trace_shade 2688 =
 * 3.1 KB; with ASan+UBSan 832 + 5280 = 6.1 KB; shape_hits 320 / 752 and
 * shape_inside 128 / 272 per CSG level), with room to spare: */
#if defined(__SANITIZE_ADDRESS__)
#define STRAHL_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define STRAHL_ASAN 1
#endif
#endif
#ifdef STRAHL_ASAN
#define STACK_PER_LEVEL ((size_t)16 << 10)
#define STACK_PER_CSG ((size_t)2 << 10)
#define STACK_PER_MAP ((size_t)8 << 10)
#define STACK_RESERVE ((size_t)8 << 20)  /* one ray's intersection and shading */
#else
#define STACK_PER_LEVEL ((size_t)6 << 10)
#define STACK_PER_CSG ((size_t)1 << 10)
#define STACK_PER_MAP ((size_t)2 << 10)
#define STACK_RESERVE ((size_t)2 << 20)
#endif
#define STACK_MIN ((size_t)8 << 20)       /* what a thread had before */
#define STACK_MAX_PASSED 4096             /* straight-on surfaces allowed for */
#define STACK_MAX_CSG ((size_t)1 << 20)   /* CSG levels allowed for */

/* The surfaces a straight line can pass (2 per object, more for a mesh,
 * a blob, a torus, a poly; at most STACK_MAX_PASSED) and the deepest CSG,
 * walked without recursion. */
static void scene_depths(const struct rform *rf, size_t *passed, size_t *csg)
{
	size_t n = 0, cap = 64, deep = 0, cross = 0;
	struct dw {
		const struct robj *o;
		size_t d;
	} *st = xmalloc(cap * sizeof *st);
	for (size_t i = 0; i < rf->nobj; i++) {
		st[n++] = (struct dw){ rf->obj[i], 0 };
		while (n) {
			struct dw e = st[--n];
			const struct robj *o = e.o;
			if (o->kind < SHAPE_UNION) {
				size_t k = 2;
				if (o->kind == SHAPE_MESH)
					k = o->g.mesh.m->ntriangles;
				else if (o->kind == SHAPE_BLOB)
					k = 2 * o->g.blob->n;
				else if (o->kind == SHAPE_TORUS || o->kind == SHAPE_OVUS)
					k = 4;
				else if (o->kind == SHAPE_SWEEP)
					k = 2 * o->g.sweep->nseg;
				else if (o->kind == SHAPE_POLY)
					k = (size_t)o->g.psurf.order;
				else if (o->kind == SHAPE_ISOSURFACE)
					k = (size_t)o->g.iso->max_trace + 2;
				else if (o->kind == SHAPE_JULIA)
					k = 16; /* a fractal's lobes */
				if (cross < STACK_MAX_PASSED)
					cross += k;
				continue;
			}
			if (e.d + 1 > deep)
				deep = e.d + 1;
			for (size_t j = 0; j < o->g.csg.n; j++) {
				if (n == cap) {
					cap *= 2;
					st = xrealloc(st, cap * sizeof *st);
				}
				st[n++] = (struct dw){ o->g.csg.child[j], e.d + 1 };
			}
		}
	}
	free(st);
	/* the compact spheres (lower/rform.h), 2 each */
	if (cross < STACK_MAX_PASSED)
		cross += 2 * (rf->ncs < STACK_MAX_PASSED ? rf->ncs : STACK_MAX_PASSED);
	*passed = cross < STACK_MAX_PASSED ? cross : STACK_MAX_PASSED;
	*csg = deep < STACK_MAX_CSG ? deep : STACK_MAX_CSG;
}

/* the stack of a render thread, and the room its rays keep below them */
static size_t render_stack(const struct rform *rf, size_t *reserve)
{
	size_t passed, csg;
	scene_depths(rf, &passed, &csg);
	size_t levels = (size_t)(rf->max_trace_level > 0 ? rf->max_trace_level : 1) + 2 + passed;
	/* radiosity's sample rays nest: each bounce a trace level of its own
	 * (and a raised limit) */
	if (rf->rad.on)
		levels += (size_t)rf->rad.recursion_limit * (levels + (size_t)(1.5 * rf->rad.recursion_limit) + 2);
	/* a pigment, normal or texture map evaluates its entries recursively */
	*reserve = STACK_RESERVE + csg * STACK_PER_CSG + (size_t)rf->map_depth * STACK_PER_MAP;
	size_t s = *reserve + levels * STACK_PER_LEVEL + ((size_t)1 << 20);
	return s > STACK_MIN ? s : STACK_MIN;
}

/* ---- the tile loop ------------------------------------------------------------ */

/* What the render threads share. */
struct render_team {
	struct rctx *R;
	struct image *out;
	struct render_stats *st;
	int nbx;
	long nblocks, todo_blocks;
	long next_block, done_blocks; /* atomic */
	uint64_t rays_done;           /* all threads' rays, for the progress line */
	size_t stack, reserve;
	pthread_mutex_t lock;
};

/* One render thread: blocks in turn until none is left. */
static void render_worker(void *arg, int thread)
{
	struct render_team *T = arg;
	struct rctx *Rp = T->R;
	const struct render_opts *oo = Rp->o;
	const struct rform *rf = Rp->rf;
	int bs = oo->block_size;
	(void)thread;
	struct tctx tc;
	uint64_t tc_reported = 0;
	trace_ctx_init(&tc, rf, oo->quality, oo->alpha);
	/* this frame is near the top of the thread's stack */
	uintptr_t top = (uintptr_t)&tc;
	if (top > T->stack)
		tc.stack_floor = top - T->stack + T->reserve;
	struct rad_thread rt;
	if (Rp->rad) {
		rad_thread_init(&rt, Rp->rad);
		tc.rad = &rt;
	}
	photons_thread_init(&tc, Rp->ph);
	struct col5 *buf = xmalloc((size_t)(bs + 1) * (size_t)(bs + 1) * sizeof *buf);
	unsigned char *dn = xmalloc((size_t)(bs + 1) * (size_t)(bs + 1));
	for (;;) {
		long b;
#pragma omp atomic capture
		b = T->next_block++;
		if (b >= T->nblocks)
			break;
		if (cancelled(oo))
			continue;
		int x0 = (int)(b % T->nbx) * bs, y0 = (int)(b / T->nbx) * bs;
		int w = Rp->W - x0 < bs ? Rp->W - x0 : bs, h = Rp->H - y0 < bs ? Rp->H - y0 : bs;
		if (oo->region_x1 > 0 && (x0 + w <= oo->region_x0 || x0 >= oo->region_x1 ||
					  y0 + h <= oo->region_y0 || y0 >= oo->region_y1))
			continue;
		if (tc.rad)
			rad_begin(tc.rad, b, true);
		if (oo->spp > 0 || oo->aa_method == 0)
			block_plain(Rp, &tc, T->out, x0, y0, w, h);
		else if (oo->aa_method == 1)
			block_m1(Rp, &tc, T->out, x0, y0, w, h, buf, dn);
		else
			block_m2(Rp, &tc, T->out, x0, y0, w, h, buf);
		long d;
#pragma omp atomic capture
		d = ++T->done_blocks;
		if (oo->progress) {
			uint64_t tr = tc.rays_camera + tc.rays_shadow + tc.rays_reflected + tc.rays_refracted;
			pthread_mutex_lock(&T->lock);
			T->rays_done += tr - tc_reported;
			oo->progress(oo->progress_ud, (double)d / (double)T->todo_blocks, T->rays_done);
			pthread_mutex_unlock(&T->lock);
			tc_reported = tr;
		}
	}
	free(buf);
	free(dn);
	if (tc.rad)
		rad_thread_release(&rt);
	photons_thread_release(&tc);
	trace_ctx_release(&tc);
	pthread_mutex_lock(&T->lock);
	T->st->rays_camera += tc.rays_camera;
	T->st->rays_shadow += tc.rays_shadow;
	T->st->rays_reflected += tc.rays_reflected;
	T->st->rays_refracted += tc.rays_refracted;
	T->st->tests_bvh_node += tc.tests_node;
	T->st->tests_primitive += tc.tests_prim;
	T->st->stack_cuts += tc.stack_cuts;
	pthread_mutex_unlock(&T->lock);
}

/* trace_containers_at for the camera, on a stack that holds the CSG tests */
struct cam_job {
	const struct rform *rf;
	struct containers *out;
};

static void cam_containers(void *arg, int i)
{
	struct cam_job *j = arg;
	(void)i;
	trace_containers_at(j->rf, v3(0, 0, 0), j->out);
}

bool render_frame(const struct rform *rf, const struct render_opts *o, struct image *out,
		  struct render_stats *stats, char *err, size_t errlen)
{
	double t1 = omp_get_wtime();
	render_tables_init((rf->features & FEAT_NOISE) != 0);
	struct render_stats st;
	memset(&st, 0, sizeof st);
	if (stats)
		st.seconds_lower = stats->seconds_lower;
	int threads = o->threads > 0 ? o->threads : omp_get_max_threads();
	st.features = rf->features;
	st.bytes_render_form = rf->bytes;

	struct render_opts oo = *o;
	if (oo.block_size < 4)
		oo.block_size = oo.block_size <= 0 ? 32 : 4;
	if (oo.aa_depth < 1)
		oo.aa_depth = 1;
	if (oo.aa_depth > 9)
		oo.aa_depth = 9;
	if (oo.quality < 0)
		oo.quality = 0;
	if (oo.quality > 9)
		oo.quality = 9;
	struct rctx R;
	memset(&R, 0, sizeof R);
	R.rf = rf;
	R.o = &oo;
	R.W = out->width;
	R.H = out->height;
	R.aa_gamma = 1.0 / 2.5;
	if (rf->gamma_mode == GAMMA_ASSUMED)
		R.aa_gamma = rf->assumed_gamma / 2.5;
	size_t reserve, stack = render_stack(rf, &reserve);
	struct cam_job cj = { rf, &R.cam_cont };
	team_run(1, stack, cam_containers, &cj);
	R.blur = focal_init(&R.focal, rf);

	/* a block larger than the image renders exactly like the whole image */
	int maxdim = R.W > R.H ? R.W : R.H;
	if (oo.block_size > maxdim)
		oo.block_size = maxdim < 4 ? 4 : maxdim;
	int bs = oo.block_size;
	int nbx = (R.W + bs - 1) / bs, nby = (R.H + bs - 1) / bs;
	long nblocks = (long)nbx * nby;
	/* the picture is the same for any thread count, so use no more threads
	 * than pay: starting a team costs about a millisecond, and up to a
	 * scheduler tick when the cores are busy; a picture under 128 x 128
	 * renders faster than that on one core */
	if ((long)R.W * R.H < 128L * 128 && !(rf->rad.on && oo.quality >= 9) && !rf->photons)
		threads = 1;
	if (threads > nblocks)
		threads = (int)nblocks;
	if (threads < 1)
		threads = 1;
	long todo_blocks = nblocks;
	if (oo.region_x1 > 0) {
		int bx0 = oo.region_x0 / bs, bx1 = (oo.region_x1 + bs - 1) / bs;
		int by0 = oo.region_y0 / bs, by1 = (oo.region_y1 + bs - 1) / bs;
		todo_blocks = (long)(bx1 - bx0) * (by1 - by0);
	}
	bool stop = false;
	memset(out->px, 0, (size_t)R.W * (size_t)R.H * 4 * sizeof(float));

	struct render_team T;
	memset(&T, 0, sizeof T);
	T.R = &R;
	T.out = out;
	T.st = &st;
	T.nbx = nbx;
	T.nblocks = nblocks;
	T.todo_blocks = todo_blocks;
	T.stack = stack;
	T.reserve = reserve;
	pthread_mutex_init(&T.lock, NULL);
	if (rf->photons && oo.quality >= 9 &&
	    !(R.ph = photons_build(rf, threads, T.stack, oo.quality, oo.cancel, err, errlen))) {
		pthread_mutex_destroy(&T.lock);
		focal_free(&R.focal);
		return false;
	}
	if (rf->rad.on && oo.quality >= 9) {
		/* the whole picture's pretrace, whatever the region: a part
		 * rendered alone is that part of the whole */
		R.rad = rad_new(rf);
		struct rad_pretrace rp = { R.rad, R.W, R.H, bs, threads, oo.quality, oo.alpha, T.stack,
					   T.reserve, pretrace_px, &R, oo.cancel };
		rad_pretrace(&rp);
	}
	team_run(threads, T.stack, render_worker, &T);
	rad_free(R.rad);
	photons_free(R.ph);
	pthread_mutex_destroy(&T.lock);
	if (cancelled(&oo))
		stop = true;
	else if (oo.progress)
		oo.progress(oo.progress_ud, 1.0, st.rays_camera + st.rays_shadow + st.rays_reflected + st.rays_refracted);
	st.seconds_render = omp_get_wtime() - t1;
	focal_free(&R.focal);
	if (stats)
		*stats = st;
	if (stop) {
		if (err && errlen)
			snprintf(err, errlen, "render cancelled");
		return false;
	}
	return true;
}
