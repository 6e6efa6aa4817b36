/* photons_map.c - the photon map's kd-tree, POV-Ray's gather (a max-heap
 * of the nearest, the sphere flattened to a disc along the normal), its
 * adaptive radius and the estimate of the first radius (photons.h). */
#include "render/photons.h"

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "render/trace.h"
#include "util/arena.h"

/* ---- encoding ---------------------------------------------------------------- */

void photon_rgbe(float col[3])
{
	float v = col[0];
	if (col[1] > v)
		v = col[1];
	if (col[2] > v)
		v = col[2];
	if (!(v >= 1e-32f)) {
		col[0] = col[1] = col[2] = 0;
		return;
	}
	int e;
	float s = (float)(frexp(v, &e) * 256.0 / v);
	unsigned char b[3];
	for (int k = 0; k < 3; k++) {
		float x = col[k] * s;
		b[k] = x <= 0 ? 0 : x >= 255 ? 255 : (unsigned char)x;
	}
	/* POV-Ray keeps e + 250 in a byte: e below -250 wraps; photons are
	 * never that dim in practice, and a byte out of range means none */
	int ebyte = e + 250;
	if (ebyte <= 0 || ebyte > 255) {
		col[0] = col[1] = col[2] = 0;
		return;
	}
	float f = (float)ldexp(1.0, ebyte - (250 + 8));
	for (int k = 0; k < 3; k++)
		col[k] = b[k] * f;
}

void photon_set_dir(struct photon *p, vec3 d)
{
	double dl = sqrt(d.x * d.x + d.z * d.z);
	double phi = dl > 0 ? acos(dclamp(d.x / dl, -1, 1)) : 0;
	if (d.z < 0)
		phi = -phi;
	double theta = acos(dclamp(dl, -1, 1));
	if (d.y < 0)
		theta = -theta;
	p->theta = (signed char)(theta * 127.0 / M_PI);
	p->phi = (signed char)(phi * 127.0 / M_PI);
}

/* the sines and cosines of the angles a signed byte holds (as POV-Ray
 * keeps them), filled once */
static double sin_tab[256], cos_tab[256];
static pthread_once_t tab_once = PTHREAD_ONCE_INIT;

static void tab_fill(void)
{
	for (int i = 0; i < 256; i++) {
		double a = (i - 128) * M_PI / 127.0;
		sin_tab[i] = sin(a);
		cos_tab[i] = cos(a);
	}
}

vec3 photon_dir(const struct photon *p)
{
	(void)pthread_once(&tab_once, tab_fill);
	int th = p->theta + 128, ph = p->phi + 128;
	double ct = cos_tab[th];
	return v3(ct * cos_tab[ph], sin_tab[th], ct * sin_tab[ph]);
}

/* ---- the tree ------------------------------------------------------------------- */

static double coord(const struct photon *p, int a)
{
	return a == 0 ? p->pos.x : a == 1 ? p->pos.y : p->pos.z;
}

static void swap_ph(struct photon *p, size_t i, size_t j)
{
	struct photon t = p[i];
	p[i] = p[j];
	p[j] = t;
}

/* p[lo .. hi] partly sorted on axis a so that p[k] is in its sorted place
 * (Hoare's selection, the middle element as pivot: deterministic) */
static void select_k(struct photon *p, size_t lo, size_t hi, size_t k, int a)
{
	while (lo < hi) {
		double pv = coord(&p[lo + (hi - lo) / 2], a);
		size_t i = lo, j = hi;
		while (i <= j) {
			while (coord(&p[i], a) < pv)
				i++;
			while (coord(&p[j], a) > pv)
				j--;
			if (i <= j) {
				swap_ph(p, i, j);
				i++;
				if (j == 0)
					break;
				j--;
			}
		}
		if (k <= j)
			hi = j;
		else if (k >= i)
			lo = i;
		else
			return;
	}
}

/* the subtree over [lo, hi]: split on its widest axis at the median; a
 * stack of ranges instead of recursion */
void photons_tree(struct photon *p, size_t n)
{
	if (n == 0)
		return;
	size_t cap = 128, top = 0;
	size_t *st = xmalloc(cap * 2 * sizeof *st);
	st[top * 2] = 0;
	st[top * 2 + 1] = n - 1;
	top++;
	while (top) {
		top--;
		size_t lo = st[top * 2], hi = st[top * 2 + 1];
		vec3 mn = p[lo].pos, mx = p[lo].pos;
		for (size_t i = lo + 1; i <= hi; i++) {
			mn = v3_min(mn, p[i].pos);
			mx = v3_max(mx, p[i].pos);
		}
		vec3 e = v3_sub(mx, mn);
		int a = e.x >= e.y && e.x >= e.z ? 0 : e.y >= e.z ? 1 : 2;
		size_t mid = lo + (hi - lo) / 2;
		select_k(p, lo, hi, mid, a);
		p[mid].axis = (unsigned char)a;
		if (top + 2 > cap) {
			cap *= 2;
			st = xrealloc(st, cap * 2 * sizeof *st);
		}
		if (mid > lo) {
			st[top * 2] = lo;
			st[top * 2 + 1] = mid - 1;
			top++;
		}
		if (mid < hi) {
			st[top * 2] = mid + 1;
			st[top * 2 + 1] = hi;
			top++;
		}
	}
	free(st);
}

/* ---- gathering ------------------------------------------------------------------ */

void ph_gather_init(struct ph_gather *g, int cap)
{
	memset(g, 0, sizeof *g);
	g->cap = cap > 0 ? cap : 1;
	g->p = xmalloc((size_t)g->cap * sizeof *g->p);
	g->d = xmalloc((size_t)g->cap * sizeof *g->d);
	g->p2 = xmalloc((size_t)g->cap * sizeof *g->p2);
	g->d2 = xmalloc((size_t)g->cap * sizeof *g->d2);
}

void ph_gather_release(struct ph_gather *g)
{
	free(g->p);
	free(g->d);
	free(g->p2);
	free(g->d2);
	memset(g, 0, sizeof *g);
}

static void heap_push(struct ph_gather *g, const struct photon *ph, double d)
{
	int k = g->n++;
	while (k > 0) {
		int up = (k - 1) / 2;
		if (g->d[up] >= d)
			break;
		g->d[k] = g->d[up];
		g->p[k] = g->p[up];
		k = up;
	}
	g->d[k] = d;
	g->p[k] = ph;
}

/* the farthest out, ph in */
static void heap_replace(struct ph_gather *g, const struct photon *ph, double d)
{
	int k = 0, n = g->n;
	for (;;) {
		int c = 2 * k + 1;
		if (c >= n)
			break;
		if (c + 1 < n && g->d[c + 1] > g->d[c])
			c++;
		if (!(g->d[c] > d))
			break;
		g->d[k] = g->d[c];
		g->p[k] = g->p[c];
		k = c;
	}
	g->d[k] = d;
	g->p[k] = ph;
	g->dmax = g->d[0];
	g->rmax = sqrt(g->dmax);
}

static void gather_node(const struct photon_map *m, struct ph_gather *g, const struct photon *ph)
{
	vec3 v = v3_sub(ph->pos, g->pt);
	double dx = v.x * v.x, dy = v.y * v.y, dz = v.z * v.z;
	int a = ph->axis;
	if ((a == 0 && dx > g->dmax) || (a == 1 && dy > g->dmax) || (a == 2 && dz > g->dmax))
		return;
	double d = dx + dy + dz;
	if (g->flatten)
		d += fabs(v3_dot(g->nrm, v)) * d * 16; /* POV-Ray's disc */
	if (!(d < g->dmax))
		return;
	(void)m;
	if (g->n + 1 > g->cap)
		heap_replace(g, ph, d);
	else
		heap_push(g, ph, d);
}

/* the photons of [lo, hi] near g->pt, as POV-Ray's gatherPhotonsRec visits
 * them (the near side first), on a stack of ranges.  A range carries the
 * point's offsets from its cell along each axis and their squared sum
 * (Arya and Mount's incremental distance): a cell at or beyond the radius,
 * which shrinks meanwhile, is skipped when it is taken.  Such a cell holds
 * no photon the gather would keep, so the photons kept and their order are
 * those of the plain test against the splitting plane. */
struct range {
	size_t a, b;
	double off[3];
	double dd; /* the squared distance to the cell: 0 for the near side */
};

static void gather_rec(const struct photon_map *m, struct ph_gather *g, size_t lo, size_t hi)
{
	struct range st[128];
	int top = 0;
	st[top++] = (struct range){ lo, hi, { 0, 0, 0 }, 0 };
	while (top) {
		struct range e = st[--top];
		if (e.dd >= g->dmax)
			continue;
		size_t a = e.a, b = e.b;
		size_t mid = a + (b - a) / 2;
		const struct photon *ph = &m->p[mid];
		gather_node(m, g, ph);
		int ax = ph->axis;
		double c = coord(ph, ax), q = ax == 0 ? g->pt.x : ax == 1 ? g->pt.y : g->pt.z;
		struct range far = e, near = e;
		far.off[ax] = q - c;
		far.dd = e.dd - e.off[ax] * e.off[ax] + far.off[ax] * far.off[ax];
		bool has_lo = mid > a, has_hi = mid < b;
		if (q - c < 0) {
			far.a = mid + 1;
			near.b = mid - 1;
		} else {
			far.b = mid - 1;
			near.a = mid + 1;
		}
		/* pushed far side first: the near side is taken next */
		if ((q - c < 0 ? has_hi : has_lo) && top < 128)
			st[top++] = far;
		if ((q - c < 0 ? has_lo : has_hi) && top < 128)
			st[top++] = near;
	}
}

int photons_gather(const struct photon_map *m, struct ph_gather *g, vec3 pt, double r, vec3 nrm,
		   bool flatten, double *rused)
{
	g->n = 0;
	*rused = r;
	if (m->n == 0)
		return 0;
	g->pt = pt;
	g->nrm = nrm;
	g->flatten = flatten;
	g->dmax = r * r;
	g->rmax = r;
	gather_rec(m, g, 0, m->n - 1);
	*rused = g->rmax;
	return g->n;
}

static double gather_adaptive(const struct photon_map *m, struct ph_gather *g, vec3 pt, vec3 nrm, bool flatten)
{
	const struct photon_settings *s = &m->set->set;
	double size = m->min_rad, r;
	int num = photons_gather(m, g, pt, size, nrm, flatten, &r);
	double prev = num / (r * r);
	if (prev == 0)
		prev = 1e-16;
	for (int step = 1; num < s->gather_min && step < m->nsteps;) {
		step++;
		size += m->rad_step;
		/* the wider gather into the second buffer: kept only if taken */
		struct ph_gather t = *g;
		t.p = g->p2;
		t.d = g->d2;
		double tr;
		int tn = photons_gather(m, &t, pt, size, nrm, flatten, &tr);
		double dens = tn / (tr * tr);
		if (!((dens - prev) / prev < s->expand_tol || (tn < s->expand_min && tn > 0)))
			break;
		prev = dens == 0 ? 1e-16 : dens;
		r = tr;
		num = tn;
		g->p2 = g->p;
		g->d2 = g->d;
		g->p = t.p;
		g->d = t.d;
		g->n = t.n;
	}
	return r;
}

double photons_gather_adaptive(const struct photon_map *m, struct ph_gather *g, vec3 pt, vec3 nrm)
{
	return gather_adaptive(m, g, pt, nrm, true);
}

/* POV-Ray gathers media photons the same way, its density still per area */
double photons_gather_adaptive_vol(const struct photon_map *m, struct ph_gather *g, vec3 pt)
{
	return gather_adaptive(m, g, pt, v3(0, 0, 0), false);
}

/* a fixed sequence of indices into the map in place of POV-Ray's rand() */
static size_t sample_index(size_t i, size_t n)
{
	uint64_t x = (uint64_t)(i + 1) * 0x9E3779B97F4A7C15ull;
	x ^= x >> 31;
	x *= 0xBF58476D1CE4E5B9ull;
	x ^= x >> 29;
	return (size_t)(x % n);
}

void photons_extent(struct photon_map *m)
{
	vec3 lo = v3(INFINITY, INFINITY, INFINITY), hi = v3(-INFINITY, -INFINITY, -INFINITY);
	for (size_t i = 0; i < m->n; i++) {
		vec3 p = m->p[i].pos;
		lo = v3(fmin(lo.x, p.x), fmin(lo.y, p.y), fmin(lo.z, p.z));
		hi = v3(fmax(hi.x, p.x), fmax(hi.y, p.y), fmax(hi.z, p.z));
	}
	m->extent = m->n ? fmax(fmax(hi.x - lo.x, hi.y - lo.y), hi.z - lo.z) : 0;
}

/* photons per area around a gather of n in radius r, or per volume */
static double density(const struct photon_map *m, int n, double r)
{
	return m->volume ? 3.0 * n / (4.0 * M_PI * r * r * r) : n / (M_PI * r * r);
}

void photons_gather_options(struct photon_map *m)
{
	const struct photon_settings *s = &m->set->set;
	double radius = m->volume ? s->media_radius : s->radius;
	m->nsteps = 2;
	if (radius > 0) {
		m->min_rad = radius;
	} else if (m->n > 0) {
		size_t ns = m->n / 20;
		ns = ns > 1000 ? 1000 : ns < 100 ? 100 : ns;
		struct ph_gather g;
		ph_gather_init(&g, s->gather_max);
		double sum = 0, r;
		for (size_t i = 0; i < ns; i++) {
			const struct photon *p = &m->p[sample_index(i, m->n)];
			/* POV-Ray's 1e7, or beyond every photon of a larger scene */
			int n = photons_gather(m, &g, p->pos, fmax(1e7, 4 * m->extent), v3(0, 0, 0), false, &r);
			double dens = r > 0 ? density(m, n, r) : (i ? sum / (double)i : 0);
			sum += dens;
		}
		double avg = sum / (double)ns;
		if (m->volume) /* POV-Ray's cube root is a power of 0.3333 */
			m->min_rad = avg > 0 ? pow(3.0 * s->gather_max / (avg * M_PI * 4.0), 0.3333) : 1;
		else
			m->min_rad = avg > 0 ? sqrt(s->gather_max / (avg * M_PI)) : 1;
		size_t less = 0;
		for (size_t i = 0; i < ns; i++) {
			const struct photon *p = &m->p[sample_index(ns + i, m->n)];
			int n = photons_gather(m, &g, p->pos, m->min_rad, v3(0, 0, 0), false, &r);
			if (r > 0) {
				double dens = density(m, n, r);
				if (dens < avg * 0.7 && dens > avg * 0.05)
					less++;
			}
		}
		m->min_rad *= 1.0 + 20.0 * ((double)less / (double)ns);
		ph_gather_release(&g);
	}
	m->min_rad *= m->volume ? s->media_radius_mult : s->radius_mult;
	if (m->volume)
		m->min_rad *= 2; /* POV-Ray doubles a media map's radius */
	m->rad_step = m->min_rad * 2;
}
