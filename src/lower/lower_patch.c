/* lower_patch.c - bicubic_patch into a smooth triangle mesh, as POV-Ray 3.7
 * makes it (types 0 and 1 alike): the control points carried into the
 * (centred) world first, then halved by de Casteljau until a piece lies
 * within flatness of a plane or u_steps / v_steps halvings are done; each
 * piece's four corners make two triangles, whose normals are the patch's
 * own at their (u, v).  The degenerate-corner tests are relative to the
 * patch's size, not POV-Ray's absolute 1e-10. */
#include "lower/lower_patch.h"

#include <math.h>
#include <string.h>

typedef struct {
	vec3 q[4][4];
} cpts;

struct pbuild {
	const cpts *orig;  /* the whole patch, for the normals */
	double tol;        /* lengths this small are none */
	double flatness;
	int us, vs;
	struct mesh_data *m;
};

static vec3 mid(vec3 a, vec3 b) { return v3_scale(v3_add(a, b), 0.5); }

/* halve along u (the first index): lo gets u in [0, 1/2] */
static void split_u(const cpts *p, cpts *lo, cpts *hi)
{
	for (int j = 0; j < 4; j++) {
		vec3 a = p->q[0][j], b = p->q[1][j], c = p->q[2][j], d = p->q[3][j];
		vec3 ab = mid(a, b), bc = mid(b, c), cd = mid(c, d);
		vec3 abc = mid(ab, bc), bcd = mid(bc, cd), m = mid(abc, bcd);
		lo->q[0][j] = a; lo->q[1][j] = ab; lo->q[2][j] = abc; lo->q[3][j] = m;
		hi->q[0][j] = m; hi->q[1][j] = bcd; hi->q[2][j] = cd; hi->q[3][j] = d;
	}
}

/* halve along v (the second index) */
static void split_v(const cpts *p, cpts *lo, cpts *hi)
{
	for (int i = 0; i < 4; i++) {
		vec3 a = p->q[i][0], b = p->q[i][1], c = p->q[i][2], d = p->q[i][3];
		vec3 ab = mid(a, b), bc = mid(b, c), cd = mid(c, d);
		vec3 abc = mid(ab, bc), bcd = mid(bc, cd), m = mid(abc, bcd);
		lo->q[i][0] = a; lo->q[i][1] = ab; lo->q[i][2] = abc; lo->q[i][3] = m;
		hi->q[i][0] = m; hi->q[i][1] = bcd; hi->q[i][2] = cd; hi->q[i][3] = d;
	}
}

/* the unit normal to a and b when the sine of their angle squared exceeds
 * POV-Ray's 1e-10 (its |a x b|^2 > 1e-10 |a|^2 |b|^2, without the
 * products that leave the range of doubles at 1e+-100) */
static bool unit_cross(vec3 a, vec3 b, vec3 *n)
{
	vec3 c = v3_cross(v3_norm(a), v3_norm(b));
	if (!(v3_len2(c) > 1e-10))
		return false;
	*n = v3_norm(c);
	return true;
}

/* the unit normal of the plane through a, b, c (POV-Ray's subpatch_normal) */
static bool plane_normal(vec3 a, vec3 b, vec3 c, vec3 *n)
{
	return unit_cross(v3_sub(a, b), v3_sub(c, b), n);
}

/* how far the control points stray from the plane of three corners; < 0
 * when the corners give none (POV-Ray's choice of corners) */
static double flatness_of(const struct pbuild *B, const cpts *p)
{
	vec3 v0 = p->q[0][0], v1 = p->q[0][3], v2, n;
	if (v3_len(v3_sub(v0, v1)) < B->tol) {
		v1 = p->q[3][3];
		if (v3_len(v3_sub(v0, v1)) < B->tol)
			return -1;
	}
	v2 = p->q[3][0];
	if (v3_len(v3_sub(v1, v2)) < B->tol || !plane_normal(v0, v1, v2, &n))
		return -1;
	double d = -v3_dot(n, v0), dist = 0;
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			dist = fmax(dist, fabs(v3_dot(n, p->q[i][j]) + d));
	return dist;
}

/* the patch's unit normal at (u, v): the cross product of its tangents */
static vec3 patch_normal(const cpts *p, double u, double v)
{
	double bu[4], bv[4], du[4], dv[4], a = 1 - u, b = 1 - v;
	bu[0] = a * a * a; bu[1] = 3 * u * a * a; bu[2] = 3 * u * u * a; bu[3] = u * u * u;
	bv[0] = b * b * b; bv[1] = 3 * v * b * b; bv[2] = 3 * v * v * b; bv[3] = v * v * v;
	du[0] = -3 * a * a; du[1] = 3 * a * a - 6 * u * a; du[2] = 6 * u * a - 3 * u * u; du[3] = 3 * u * u;
	dv[0] = -3 * b * b; dv[1] = 3 * b * b - 6 * v * b; dv[2] = 6 * v * b - 3 * v * v; dv[3] = 3 * v * v;
	vec3 tu = v3(0, 0, 0), tv = v3(0, 0, 0);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			tu = v3_madd(tu, p->q[i][j], du[i] * bv[j]);
			tv = v3_madd(tv, p->q[i][j], bu[i] * dv[j]);
		}
	vec3 n;
	return unit_cross(tu, tv, &n) ? n : v3(1, 0, 0);
}

static bool tri_ok(vec3 a, vec3 b, vec3 c)
{
	vec3 n;
	return unit_cross(v3_sub(b, a), v3_sub(c, a), &n);
}

/* a piece: corners (u0, v0), (u0, v1), (u1, v1), (u1, v0), two triangles */
static void leaf(struct pbuild *B, const cpts *p, double u0, double u1, double v0, double v1)
{
	struct mesh_data *m = B->m;
	size_t k = m->nvertices;
	int32_t b = (int32_t)k;
	m->vertices[k] = p->q[0][0];
	m->vertices[k + 1] = p->q[0][3];
	m->vertices[k + 2] = p->q[3][3];
	m->vertices[k + 3] = p->q[3][0];
	m->normals[k] = patch_normal(B->orig, u0, v0);
	m->normals[k + 1] = patch_normal(B->orig, u0, v1);
	m->normals[k + 2] = patch_normal(B->orig, u1, v1);
	m->normals[k + 3] = patch_normal(B->orig, u1, v0);
	m->nvertices += 4;
	m->nnormals += 4;
	static const int tv[2][3] = { { 0, 1, 2 }, { 0, 2, 3 } };
	for (int t = 0; t < 2; t++) {
		if (!tri_ok(m->vertices[k + tv[t][0]], m->vertices[k + tv[t][1]], m->vertices[k + tv[t][2]]))
			continue;
		struct mesh_tri *tr = &m->tris[m->ntriangles++];
		for (int c = 0; c < 3; c++)
			tr->v[c] = tr->n[c] = b + tv[t][c];
		tr->tex = -1;
	}
}

static void subdivide(struct pbuild *B, const cpts *p, double u0, double u1, double v0, double v1,
		      int depth)
{
	double f = flatness_of(B, p), um = 0.5 * (u0 + u1), vm = 0.5 * (v0 + v1);
	cpts a, b, c, d;
	if ((f >= 0 && f < B->flatness) || (depth >= B->us && depth >= B->vs)) {
		leaf(B, p, u0, u1, v0, v1);
	} else if (depth >= B->us) {
		split_v(p, &a, &b);
		subdivide(B, &a, u0, u1, v0, vm, depth + 1);
		subdivide(B, &b, u0, u1, vm, v1, depth + 1);
	} else if (depth >= B->vs) {
		split_u(p, &a, &b);
		subdivide(B, &a, u0, um, v0, v1, depth + 1);
		subdivide(B, &b, um, u1, v0, v1, depth + 1);
	} else {
		cpts l, r;
		split_u(p, &l, &r);
		split_v(&l, &a, &b);
		split_v(&r, &c, &d);
		subdivide(B, &a, u0, um, v0, vm, depth + 1);
		subdivide(B, &b, u0, um, vm, v1, depth + 1);
		subdivide(B, &c, um, u1, v0, vm, depth + 1);
		subdivide(B, &d, um, u1, vm, v1, depth + 1);
	}
}

const struct mesh_data *lower_patch(struct lctx *L, const struct scene_patch *sp, double m[4][3])
{
	cpts w;
	vec3 lo = v3(INFINITY, INFINITY, INFINITY), hi = v3(-INFINITY, -INFINITY, -INFINITY);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			w.q[i][j] = xf_point(CM(m), sp->p[i][j]);
			lo = v3_min(lo, w.q[i][j]);
			hi = v3_max(hi, w.q[i][j]);
		}
	double ext = v3_maxabs(v3_sub(hi, lo));
	if (!(ext > 0 && ext < INFINITY))
		return NULL;
	/* at most one piece per step in each direction */
	size_t maxleaves = (size_t)1 << (sp->u_steps + sp->v_steps);
	struct mesh_data *md = lalloc(L, sizeof *md);
	memset(md, 0, sizeof *md);
	md->vertices = lalloc(L, 4 * maxleaves * sizeof *md->vertices);
	md->normals = lalloc(L, 4 * maxleaves * sizeof *md->normals);
	md->tris = lalloc(L, 2 * maxleaves * sizeof *md->tris);
	struct pbuild B = { &w, 1e-10 * ext, sp->flatness, sp->u_steps, sp->v_steps, md };
	subdivide(&B, &w, 0, 1, 0, 1, 0);
	return md->ntriangles ? md : NULL;
}
