/* hfield.c - height_field: POV-Ray 3.7's triangulation of a grid of
 * heights and its ray test.  The grid space is <0..w-1, 0..65536, 0..h-1>
 * (object space scaled by w-1, 65536, h-1); each cell (x, z) is two
 * triangles split along its diagonal from (x+1, z) to (x, z+1), tested
 * with POV-Ray's tolerances; the ray is clipped to the box from the water
 * level (or the lowest height) to the highest height first. */
#include <math.h>

#include "render/hfield.h"

#define HF_OFFSET 0.001
#define HF_TOL 1.0e-6
#define HF_EPS 1.0e-10

static double height(const struct hfield_data *f, int x, int z)
{
	return f->y[(size_t)z * (size_t)f->w + (size_t)x];
}

static void box_of(const struct hfield_data *f, vec3 *lo, vec3 *hi)
{
	double base = f->water > f->min_y ? f->water : f->min_y;
	*lo = v3(0, base - HF_OFFSET, 0);
	*hi = v3(f->w - 1, f->max_y + HF_OFFSET, f->h - 1);
}

/* the ray's parameter range inside the box; false: it misses it */
static bool clip_box(vec3 lo, vec3 hi, vec3 o, vec3 d, double *t0, double *t1)
{
	double a = -INFINITY, b = INFINITY;
	double oo[3] = { o.x, o.y, o.z }, dd[3] = { d.x, d.y, d.z };
	double l[3] = { lo.x, lo.y, lo.z }, h[3] = { hi.x, hi.y, hi.z };
	for (int i = 0; i < 3; i++) {
		if (fabs(dd[i]) < HF_EPS) {
			if (oo[i] < l[i] || oo[i] > h[i])
				return false;
			continue;
		}
		double u = (l[i] - oo[i]) / dd[i], v = (h[i] - oo[i]) / dd[i];
		if (u > v) {
			double s = u;
			u = v;
			v = s;
		}
		if (u > a)
			a = u;
		if (v < b)
			b = v;
	}
	*t0 = a;
	*t1 = b;
	return a <= b;
}

struct hf_walk {
	const struct hfield_data *f;
	vec3 o, d;
	double mind, maxd;
	double tscale;       /* the caller's ray parameter per unit of the walk's */
	struct hfield_hit *out;
	int n, cap;
};

static void add_hit(struct hf_walk *w, double t, int part)
{
	if (w->n < w->cap) {
		w->out[w->n].t = t * w->tscale;
		w->out[w->n].part = part;
		w->n++;
	}
}

/* one triangle with corner P and normal N (grid space) */
static bool tri_depth(const struct hf_walk *w, vec3 P, vec3 N, double *t)
{
	double dot = v3_dot(N, w->d);
	if (!(dot > HF_EPS || dot < -HF_EPS))
		return false;
	*t = v3_dot(N, v3_sub(P, w->o)) / dot;
	return *t >= w->mind && *t <= w->maxd;
}

/* POV-Ray's intersect_pixel: the cell (x, z), heights y1..y4 at its
 * corners (x,z) (x+1,z) (x,z+1) (x+1,z+1) */
static void cell(struct hf_walk *w, int x, int z)
{
	const struct hfield_data *f = w->f;
	if (x > f->w - 2)
		x = f->w - 2;
	if (z > f->h - 2)
		z = f->h - 2;
	if (x < 0 || z < 0)
		return;
	double y1 = height(f, x, z), y2 = height(f, x + 1, z), y3 = height(f, x, z + 1),
	       y4 = height(f, x + 1, z + 1), t, s, r;
	int part = (z * (f->w - 1) + x) * 2;
	if (tri_depth(w, v3(x, y1, z), v3(y1 - y2, 1, y1 - y3), &t)) {
		s = w->o.x + t * w->d.x - x;
		r = w->o.z + t * w->d.z - z;
		if (s >= -0.0001 && r >= -0.0001 && s + r <= 1.0001)
			add_hit(w, t, part);
	}
	if (tri_depth(w, v3(x + 1, y4, z + 1), v3(y3 - y4, 1, y2 - y4), &t)) {
		s = w->o.x + t * w->d.x - x;
		r = w->o.z + t * w->d.z - z;
		if (s <= 1.0001 && r <= 1.0001 && s + r >= 0.9999)
			add_hit(w, t, part + 1);
	}
}

/* the cells the ray crosses between t0 and t1, in order (a 2-D grid walk) */
static void walk(struct hf_walk *w, double t0, double t1)
{
	const struct hfield_data *f = w->f;
	vec3 s = v3_madd(w->o, w->d, t0);
	int x = (int)floor(s.x), z = (int)floor(s.z);
	int mx = f->w - 2, mz = f->h - 2;
	x = x < 0 ? 0 : x > mx ? mx : x;
	z = z < 0 ? 0 : z > mz ? mz : z;
	if (fabs(w->d.x) < HF_EPS && fabs(w->d.z) < HF_EPS) {
		cell(w, x, z);
		return;
	}
	int sx = w->d.x > 0 ? 1 : -1, sz = w->d.z > 0 ? 1 : -1;
	double dtx = fabs(w->d.x) < HF_EPS ? INFINITY : fabs(1.0 / w->d.x);
	double dtz = fabs(w->d.z) < HF_EPS ? INFINITY : fabs(1.0 / w->d.z);
	double tx = dtx == INFINITY ? INFINITY : ((sx > 0 ? x + 1 : x) - w->o.x) / w->d.x;
	double tz = dtz == INFINITY ? INFINITY : ((sz > 0 ? z + 1 : z) - w->o.z) / w->d.z;
	for (;;) {
		cell(w, x, z);
		double tn = tx < tz ? tx : tz;
		if (tn > t1 || w->n >= w->cap)
			return;
		if (tx < tz) {
			x += sx;
			tx += dtx;
		} else {
			z += sz;
			tz += dtz;
		}
		if (x < 0 || x > mx || z < 0 || z > mz)
			return;
	}
}

int hfield_hits(const struct hfield_data *f, vec3 ro, vec3 rd, double tmin, double tmax,
		struct hfield_hit *out, int cap)
{
	struct hf_walk w;
	vec3 lo, hi;
	double t0, t1;
	w.f = f;
	w.o = v3(ro.x * (f->w - 1), ro.y * 65536.0, ro.z * (f->h - 1));
	w.d = v3(rd.x * (f->w - 1), rd.y * 65536.0, rd.z * (f->h - 1));
	/* the walk's direction is a unit vector in grid space, so that its
	 * tolerances do not depend on the object's scale */
	double dl = v3_len(w.d);
	if (!(dl > 0) || !isfinite(dl))
		return 0;
	w.d = v3_scale(w.d, 1.0 / dl);
	w.tscale = 1.0 / dl;
	w.out = out;
	w.n = 0;
	w.cap = cap;
	box_of(f, &lo, &hi);
	if (!clip_box(lo, hi, w.o, w.d, &t0, &t1))
		return 0;
	/* POV-Ray's least depth (HFIELD_TOLERANCE) in grid units */
	if (t0 < HF_TOL) {
		t0 = HF_TOL;
		if (t0 > t1)
			return 0;
	}
	w.mind = t0 > tmin * dl ? t0 : tmin * dl;
	w.maxd = t1 < tmax * dl ? t1 : tmax * dl;
	if (w.mind > w.maxd)
		return 0;
	walk(&w, t0, t1);
	return w.n;
}

/* a grid-space normal in object space (before the object's transform) */
static vec3 to_obj(const struct hfield_data *f, vec3 n)
{
	return v3(n.x * (f->w - 1), n.y * 65536.0, n.z * (f->h - 1));
}

int hfield_normal_parts(const struct hfield_data *f, vec3 p, int part, vec3 n[4], double wt[4])
{
	if (!f->smooth) {
		int c = part / 2, x = c % (f->w - 1), z = c / (f->w - 1);
		if (part & 1) {
			double y1 = height(f, x + 1, z + 1), y2 = height(f, x, z + 1), y3 = height(f, x + 1, z);
			n[0] = to_obj(f, v3(y2 - y1, 1, y3 - y1));
		} else {
			double y1 = height(f, x, z), y2 = height(f, x + 1, z), y3 = height(f, x, z + 1);
			n[0] = to_obj(f, v3(y1 - y2, 1, y1 - y3));
		}
		return 1;
	}
	double gx = p.x * (f->w - 1), gz = p.z * (f->h - 1);
	int px = (int)gx, pz = (int)gz;
	if (px > f->w - 2)
		px = f->w - 2;
	if (pz > f->h - 2)
		pz = f->h - 2;
	if (px < 0)
		px = 0;
	if (pz < 0)
		pz = 0;
	double x = gx - px, z = gz - pz, u = 1 - x, v = 1 - z;
	static const int dx[4] = { 0, 1, 0, 1 }, dz[4] = { 0, 0, 1, 1 };
	for (int i = 0; i < 4; i++) {
		const float *q = f->normals + 3 * ((size_t)(pz + dz[i]) * (size_t)f->w + (size_t)(px + dx[i]));
		n[i] = to_obj(f, v3(q[0], q[1], q[2]));
	}
	wt[0] = v * u;
	wt[1] = v * x;
	wt[2] = z * u;
	wt[3] = z * x;
	return 4;
}

bool hfield_inside(const struct hfield_data *f, vec3 p)
{
	vec3 lo, hi;
	box_of(f, &lo, &hi);
	vec3 t = v3(p.x * (f->w - 1), p.y * 65536.0, p.z * (f->h - 1));
	double water = lo.y;
	if (t.x < 0 || t.x >= hi.x || t.z < 0 || t.z >= hi.z || t.y >= hi.y)
		return false;
	if (t.y < water)
		return true;
	int px = (int)t.x, pz = (int)t.z;
	double x = t.x - px, z = t.z - pz, y1, y2, y3;
	vec3 O, N;
	if (x + z < 1) {
		y1 = fmax(height(f, px, pz), water);
		y2 = fmax(height(f, px + 1, pz), water);
		y3 = fmax(height(f, px, pz + 1), water);
		O = v3(px, y1, pz);
		N = v3(y1 - y2, 1, y1 - y3);
	} else {
		px = (int)ceil(t.x);
		pz = (int)ceil(t.z);
		y1 = fmax(height(f, px, pz), water);
		y2 = fmax(height(f, px - 1, pz), water);
		y3 = fmax(height(f, px, pz - 1), water);
		O = v3(px, y1, pz);
		N = v3(y2 - y1, 1, y3 - y1);
	}
	return v3_dot(t, N) < v3_dot(O, N);
}
