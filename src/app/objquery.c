/* objquery.c - the parse-time questions the front end asks about objects
 * (strahl/compile.h struct compile_query): trace() and inside() through
 * lowering and the tracer's shape code, min_extent()/max_extent() as
 * POV-Ray's bounding boxes, vturbulence() through the turbulence noise.
 * The front end may not include lowering or the renderer; the app layer,
 * which includes everything, answers for it.
 *
 * A function that uses noise, pigment or pattern functions is lowered
 * alone (lower_function) the first time it is called, and kept.
 *
 * trace() and inside() lower the single object (a scene of its own, the
 * camera at the origin, so that the render form's centred world is the
 * world) once per object and keep the form until the compilation ends.
 *
 * The boxes are POV-Ray's (its Compute_BBox of each shape and CSG): a
 * shape's own box in its own space, the box of its eight corners after
 * the object's transform (so a rotated box is not tight), with the
 * sphere kept tight under a similarity (POV-Ray moves its centre then);
 * a union or merge the box around its members', an intersection the
 * overlap of its members' (inverted members and the subtracted ones of a
 * difference left out, an axis-aligned plane cutting its half-space), and
 * an unbounded one (a plane, a polynomial, a box longer than 1e6 across)
 * POV-Ray's <-1e10> to <1e10>. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "app/objquery.h"
#include "lower/bounds.h"
#include "lower/rform.h"
#include "math/xform.h"
#include "math/fnvm.h"
#include "render/fnctx.h"
#include "render/noise.h"
#include "render/pigment.h"
#include "render/shape.h"
#include "render/tables.h"
#include "strahl/lower.h"
#include "util/arena.h"

#define HUGE_HALF 1e10      /* POV-Ray's BOUND_HUGE / 2 */
#define CRITICAL_LEN 1e6    /* POV-Ray's CRITICAL_LENGTH */
#define POV_EPSILON 1e-10

struct oq_entry {
	const struct scene_object *key;
	struct scene *sc;
	struct rform *rf;
};

/* ---- one object lowered ------------------------------------------------ */

static size_t oq_hash(const void *p, size_t cap)
{
	size_t h = (size_t)((uintptr_t)p >> 4) * 2654435761u;
	return (h ^ (h >> 15)) & (cap - 1);
}

static struct oq_entry *oq_find(struct objquery *q, const struct scene_object *o)
{
	size_t i;
	if (!q->cap)
		return NULL;
	for (i = oq_hash(o, q->cap); q->e[i].key; i = (i + 1) & (q->cap - 1))
		if (q->e[i].key == o)
			return &q->e[i];
	return NULL;
}

static void oq_grow(struct objquery *q)
{
	size_t oc = q->cap, i;
	struct oq_entry *old = q->e;
	q->cap = oc ? oc * 2 : 16;
	q->e = calloc(q->cap, sizeof *q->e);
	if (!q->e)
		abort();
	for (i = 0; i < oc; i++)
		if (old[i].key) {
			size_t j = oq_hash(old[i].key, q->cap);
			while (q->e[j].key)
				j = (j + 1) & (q->cap - 1);
			q->e[j] = old[i];
		}
	free(old);
}

/* the render form of o alone (trans: with its transform or without) */
static struct rform *oq_lower(const struct scene_object *o, struct scene **scp)
{
	struct scene *sc = scene_new();
	struct texture *t = scene_alloc(sc, sizeof *t);
	struct pigment *p = scene_alloc(sc, sizeof *p);
	struct finish *f = scene_alloc(sc, sizeof *f);
	p->kind = PAT_SOLID;
	p->frequency = 1;
	*f = finish_default();
	t->nlayers = 1;
	t->layers = scene_alloc(sc, sizeof *t->layers);
	t->layers[0].pigment = p;
	t->layers[0].finish = f;
	sc->default_texture = t;
	sc->nobjects = 1;
	sc->objects = scene_alloc(sc, sizeof *sc->objects);
	sc->objects[0] = (struct scene_object *)o;
	*scp = sc;
	struct rform *rf = lower_scene_records(sc, 1);
	/* the noise tables, as render_frame builds them: an isosurface of
	 * f_noise3d traced here reads them */
	if (rf)
		render_tables_init((rf->features & FEAT_NOISE) != 0);
	return rf;
}

static void oq_clear(struct objquery *q)
{
	size_t i;
	for (i = 0; i < q->cap; i++)
		if (q->e[i].key) {
			lower_free(q->e[i].rf);
			scene_free(q->e[i].sc);
			q->e[i].key = NULL;
		}
	q->n = 0;
}

/* at most this many objects stay lowered (a loop that declares a new
 * object each time it traces it makes a new one each time) */
#define OQ_KEEP 64

static const struct rform *oq_form(struct objquery *q, const struct scene_object *o)
{
	struct oq_entry *e = oq_find(q, o);
	size_t i;
	if (e)
		return e->rf;
	if (q->n >= OQ_KEEP)
		oq_clear(q);
	if ((q->n + 1) * 2 > q->cap)
		oq_grow(q);
	for (i = oq_hash(o, q->cap); q->e[i].key; i = (i + 1) & (q->cap - 1))
		;
	e = &q->e[i];
	e->key = o;
	e->rf = oq_lower(o, &e->sc);
	q->n++;
	return e->rf;
}

static bool oq_trace(void *user, const struct scene_object *o, vec3 org, vec3 dir, vec3 *hit, vec3 *normal)
{
	const struct rform *rf = oq_form(user, o);
	struct hit h, best;
	vec3 ro = v3_sub(org, rf->origin), P, ns, ng;
	size_t i;
	bool any = false;
	/* lowering may split a union into its members: the nearest of all */
	for (i = 0; i < rf->nobj; i++)
		if (shape_nearest(rf->obj[i], ro, dir, 0, any ? best.t : INFINITY, &h) && (!any || h.t < best.t)) {
			best = h;
			any = true;
		}
	if (!any)
		return false;
	P = v3_add(ro, v3_scale(dir, best.t));
	shape_normals(&best, P, &ns, &ng);
	/* shape_normals turns the normal of an inverted shape (the subtracted
	 * members of a difference are inverted), as POV-Ray does */
	*hit = v3_add(P, rf->origin);
	*normal = ns;
	return true;
}

static bool oq_inside(void *user, const struct scene_object *o, vec3 p)
{
	const struct rform *rf = oq_form(user, o);
	size_t i;
	for (i = 0; i < rf->nobj; i++)
		if (shape_inside(rf->obj[i], v3_sub(p, rf->origin)))
			return true;
	return false;
}

static vec3 oq_vturb(void *user, vec3 p, int octaves, double omega, double lambda)
{
	struct noise_turb t;
	(void)user;
	render_tables_init(false);
	t.octaves = octaves;
	t.omega = omega;
	t.lambda = lambda;
	return noise_dturbulence(p, &t);
}

/* ---- functions called while the scene is read ---------------------------- */

#define OQ_FNS 32

struct oq_fn {
	const struct fn_code *key, *f;
	int gen;
	struct rform *rf;
};

static void oq_fn_clear(struct objquery *q)
{
	size_t i;
	for (i = 0; i < q->nfn; i++)
		lower_free(q->fn[i].rf);
	q->nfn = 0;
}

static void oq_function(void *user, const struct scene *sc, const struct fn_code *f, int gen, const double *args,
			double out[5])
{
	static const struct fn_pig_hook hook = { pig_eval, pig_value };
	struct objquery *q = user;
	struct oq_fn *e = NULL;
	struct fn_ctx cx;
	size_t i;
	render_tables_init(true);
	for (i = 0; i < q->nfn && !e; i++)
		if (q->fn[i].key == f && q->fn[i].gen == gen)
			e = &q->fn[i];
	if (!e) {
		if (!q->fn && !(q->fn = calloc(OQ_FNS, sizeof *q->fn)))
			abort();
		if (q->nfn == OQ_FNS)
			oq_fn_clear(q);
		e = &q->fn[q->nfn++];
		e->key = f;
		e->gen = gen;
		e->rf = lower_function(sc, f, gen, &e->f);
	}
	cx = render_fn_ctx(gen, &hook);
	if (e->f->pig && !e->f->pat) {
		/* a pigment function: its colour */
		cx.pigment(e->f->pig, args, out, cx.user);
		return;
	}
	out[0] = fn_eval(e->f, args, &cx);
}

/* ---- POV-Ray's bounding boxes ------------------------------------------ */

static void box_huge(vec3 *lo, vec3 *hi)
{
	*lo = v3(-HUGE_HALF, -HUGE_HALF, -HUGE_HALF);
	*hi = v3(HUGE_HALF, HUGE_HALF, HUGE_HALF);
}

static bool box_is_huge(vec3 lo, vec3 hi)
{
	return hi.x - lo.x > CRITICAL_LEN || hi.y - lo.y > CRITICAL_LEN || hi.z - lo.z > CRITICAL_LEN;
}

/* the box of n points after t (NULL: none) */
static void pts_box(const struct xform *t, const vec3 *p, size_t n, vec3 *lo, vec3 *hi)
{
	size_t i;
	*lo = v3(INFINITY, INFINITY, INFINITY);
	*hi = v3(-INFINITY, -INFINITY, -INFINITY);
	for (i = 0; i < n; i++) {
		vec3 q = t ? xform_point(t, p[i]) : p[i];
		*lo = v3_min(*lo, q);
		*hi = v3_max(*hi, q);
	}
}

static void corners(vec3 lo, vec3 hi, vec3 c[8])
{
	int i;
	for (i = 0; i < 8; i++)
		c[i] = v3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
}

/* the linear part of t is a rotation times a uniform scale */
static bool is_similarity(const struct xform *t, double *s)
{
	double n0 = t->m[0][0] * t->m[0][0] + t->m[0][1] * t->m[0][1] + t->m[0][2] * t->m[0][2];
	int i, j;
	for (i = 0; i < 3; i++)
		for (j = 0; j < 3; j++) {
			double d = t->m[i][0] * t->m[j][0] + t->m[i][1] * t->m[j][1] + t->m[i][2] * t->m[j][2];
			if (fabs(d - (i == j ? n0 : 0.0)) > 1e-12 * n0)
				return false;
		}
	*s = sqrt(n0);
	return true;
}

/* POV-Ray's Compute_Coordinate_Transform for a cylinder, cone or disc:
 * the local z axis turned onto the unit axis a about z x a (ex, ey: where
 * the local x and y go) */
static void pov_frame(vec3 a, vec3 *ex, vec3 *ey)
{
	vec3 k;
	double c, s;
	if (fabs(a.z) > 1.0 - POV_EPSILON) {
		k = v3(1, 0, 0);
		c = a.z < 0 ? -1 : 1;
	} else {
		k = v3_norm(v3(-a.y, a.x, 0));
		c = a.z;
	}
	s = sqrt(fmax(0, 1 - c * c));
	/* Rodrigues: v c + (k x v) s + k (k.v)(1 - c) */
	*ex = v3_add(v3_add(v3_scale(v3(1, 0, 0), c), v3_scale(v3_cross(k, v3(1, 0, 0)), s)),
		     v3_scale(k, k.x * (1 - c)));
	*ey = v3_add(v3_add(v3_scale(v3(0, 1, 0), c), v3_scale(v3_cross(k, v3(0, 1, 0)), s)),
		     v3_scale(k, k.y * (1 - c)));
}

/* the corners of POV-Ray's local box [-R,R]^2 x [z0,z1] of a shape with
 * origin o and unit axis a */
static void frame_corners(vec3 o, vec3 a, double R, double z0, double z1, vec3 c[8])
{
	vec3 ex, ey;
	int i;
	pov_frame(a, &ex, &ey);
	for (i = 0; i < 8; i++)
		c[i] = v3_add(v3_add(o, v3_scale(a, i & 4 ? z1 : z0)),
			      v3_add(v3_scale(ex, i & 1 ? R : -R), v3_scale(ey, i & 2 ? R : -R)));
}

/* cylinder and cone: POV-Ray's unit cone z in [dist, 1] around the end
 * with the larger radius */
static bool cone_corners(const struct scene_object *o, vec3 c[8])
{
	vec3 b, e, ax;
	double rb, re, len;
	if (o->kind == SHAPE_CYLINDER) {
		/* POV-Ray's frame of a cylinder starts at its second point */
		b = o->u.cylinder.cap;
		e = o->u.cylinder.base;
		rb = re = o->u.cylinder.radius;
	} else {
		b = o->u.cone.base;
		e = o->u.cone.cap;
		rb = o->u.cone.base_radius;
		re = o->u.cone.cap_radius;
	}
	if (rb > re) { /* the apex end is the one with the larger radius */
		vec3 tv = b;
		double tr = rb;
		b = e;
		e = tv;
		rb = re;
		re = tr;
	}
	ax = v3_sub(e, b);
	len = v3_len(ax);
	if (!(len > 0))
		return false;
	ax = v3_scale(ax, 1 / len);
	if (fabs(re - rb) < POV_EPSILON) {
		frame_corners(b, ax, re, 0, len, c);
	} else {
		double tip = rb * len / (re - rb);
		frame_corners(v3_sub(b, v3_scale(ax, tip)), ax, re, tip, len + tip, c);
	}
	return true;
}

/* the box of the object lowered alone without its transform */
static bool lowered_box(struct objquery *q, const struct scene_object *o, vec3 *lo, vec3 *hi)
{
	struct scene_object *c = malloc(sizeof *c);
	struct scene *sc;
	struct rform *rf;
	bool ok;
	if (!c)
		abort();
	*c = *o;
	c->trans = NULL;
	rf = oq_lower(c, &sc);
	ok = rf->nobj == 1 && rf->obj[0]->bounded;
	if (ok) {
		*lo = v3_add(rf->obj[0]->lo, rf->origin);
		*hi = v3_add(rf->obj[0]->hi, rf->origin);
	}
	lower_free(rf);
	scene_free(sc);
	free(c);
	(void)q;
	return ok;
}

/* POV-Ray's box of a quadric in its normal form (no mixed terms) that is
 * an ellipsoid, around its centre, in its own space (a transform moves
 * the box's corners); false otherwise (POV-Ray leaves it unbounded, or
 * bounds other forms only along some axes) */
static bool quadric_box(const struct scene_object *o, vec3 *lo, vec3 *hi)
{
	const double *c = o->u.poly.coef;
	double A = c[0], E = c[4], H = c[7], D = c[3] / 2, G = c[6] / 2, I = c[8] / 2, J = c[9];
	vec3 t = v3(0, 0, 0);
	if (o->u.poly.order != 2 || fabs(c[1]) >= 2 * POV_EPSILON || fabs(c[2]) >= 2 * POV_EPSILON ||
	    fabs(c[5]) >= 2 * POV_EPSILON)
		return false;
	if (A != 0)
		t.x = -D / A;
	if (E != 0)
		t.y = -G / E;
	if (H != 0)
		t.z = -I / H;
	D += A * t.x; /* as POV-Ray: the linear terms after the shift */
	G += E * t.y;
	I += H * t.z;
	J -= t.x * (A * t.x + 2 * D) + t.y * (E * t.y + 2 * G) + t.z * (H * t.z + 2 * I);
	if (A < 0) {
		A = -A;
		E = -E;
		H = -H;
		J = -J;
	}
	if (!(A > 0 && E > 0 && H > 0 && J < 0))
		return false;
	*lo = v3_sub(t, v3(sqrt(-J / A), sqrt(-J / E), sqrt(-J / H)));
	*hi = v3_add(t, v3(sqrt(-J / A), sqrt(-J / E), sqrt(-J / H)));
	return true;
}

/* a shape's box: false when POV-Ray leaves it unbounded */
static bool leaf_box(struct objquery *q, const struct scene_object *o, vec3 *lo, vec3 *hi)
{
	vec3 c[8], l, h;
	const struct xform *t = o->trans;
	double s;
	switch (o->kind) {
	case SHAPE_SPHERE: {
		vec3 ce = o->u.sphere.centre;
		double r = o->u.sphere.radius;
		if (!t || is_similarity(t, &s)) {
			if (t) {
				ce = xform_point(t, ce);
				r *= s;
			}
			*lo = v3_sub(ce, v3(r, r, r));
			*hi = v3_add(ce, v3(r, r, r));
			return true;
		}
		corners(v3_sub(ce, v3(r, r, r)), v3_add(ce, v3(r, r, r)), c);
		break;
	}
	case SHAPE_BOX:
		corners(o->u.box.lo, o->u.box.hi, c);
		break;
	case SHAPE_CYLINDER: case SHAPE_CONE:
		if (!cone_corners(o, c))
			return false;
		break;
	case SHAPE_DISC:
		frame_corners(v3_sub(o->u.disc.centre, v3_scale(o->u.disc.normal, 0.001)), o->u.disc.normal,
			      o->u.disc.radius, 0, 0.002, c);
		break;
	case SHAPE_TORUS: {
		double R = o->u.torus.major + o->u.torus.minor, r = o->u.torus.minor;
		corners(v3(-R, -r, -R), v3(R, r, R), c);
		break;
	}
	case SHAPE_TRIANGLE: case SHAPE_SMOOTH_TRIANGLE:
		pts_box(t, o->u.triangle.p, 3, lo, hi);
		return true;
	case SHAPE_POLYGON:
		pts_box(t, o->u.polygon.points, o->u.polygon.npoints, lo, hi);
		return o->u.polygon.npoints > 0;
	case SHAPE_MESH:
		if (!o->u.mesh->nvertices)
			return false;
		pts_box(NULL, o->u.mesh->vertices, o->u.mesh->nvertices, &l, &h);
		corners(l, h, c);
		break;
	case SHAPE_SWEEP: { /* POV-Ray's box: the modelling spheres (twice their
	                     * radius for cubic_spline) */
		const struct scene_sweep *w = o->u.sweep;
		double k = w->kind == SWEEP_CUBIC ? 2 : 1;
		vec3 bl = v3(INFINITY, INFINITY, INFINITY), bh = v3(-INFINITY, -INFINITY, -INFINITY);
		for (size_t i = 0; i < w->n; i++) {
			double r = k * w->r[i];
			bl = v3_min(bl, v3_sub(w->c[i], v3(r, r, r)));
			bh = v3_max(bh, v3_add(w->c[i], v3(r, r, r)));
		}
		if (!w->n)
			return false;
		corners(bl, bh, c);
		break;
	}
	case SHAPE_OVUS: {
		double B = o->u.ovus.bottom, T = o->u.ovus.top;
		if (T < 2 * B) {
			double w = scene_ovus_spindle(B, T).w;
			corners(v3(-w, -B, -w), v3(w, B + T, w), c);
		} else {
			corners(v3(-T, B - T, -T), v3(T, B + T, T), c);
		}
		break;
	}
	case SHAPE_SUPERELLIPSOID:
		corners(v3(-1.0001, -1.0001, -1.0001), v3(1.0001, 1.0001, 1.0001), c);
		break;
	case SHAPE_BLOB: {
		struct blob_data bd;
		bd.threshold = o->u.blob->threshold;
		bd.n = o->u.blob->n;
		bd.c = o->u.blob->c;
		if (!blob_bounds(&bd, &l, &h))
			return false;
		corners(l, h, c);
		break;
	}
	case SHAPE_TEXT: {
		struct rtext rt;
		lower_text(o->u.text, &rt);
		if (!text_bounds(&rt, &l, &h))
			return false;
		corners(l, h, c);
		break;
	}
	case SHAPE_POLY:
		if (!quadric_box(o, &l, &h))
			return false;
		corners(l, h, c);
		break;
	case SHAPE_PLANE:
		return false;
	default:
		if (!lowered_box(q, o, &l, &h))
			return false;
		corners(l, h, c);
		break;
	}
	if (o->kind == SHAPE_CYLINDER || o->kind == SHAPE_CONE || o->kind == SHAPE_DISC) {
		if (t)
			for (int i = 0; i < 8; i++)
				c[i] = xform_point(t, c[i]);
		pts_box(NULL, c, 8, lo, hi);
	} else {
		pts_box(t, c, 8, lo, hi);
	}
	return true;
}

/* an untransformed axis-aligned plane in an intersection: its half-space
 * (POV-Ray's Compute_Plane_Min_Max) */
static void plane_box(const struct scene_object *o, vec3 *lo, vec3 *hi)
{
	vec3 n = o->u.plane.normal;
	double d = o->u.plane.d;
	box_huge(lo, hi);
	if (o->trans)
		return;
	if (fabs(n.y) < POV_EPSILON && fabs(n.z) < POV_EPSILON) {
		if (n.x > 0) hi->x = d; else lo->x = -d;
	}
	if (fabs(n.x) < POV_EPSILON && fabs(n.z) < POV_EPSILON) {
		if (n.y > 0) hi->y = d; else lo->y = -d;
	}
	if (fabs(n.x) < POV_EPSILON && fabs(n.y) < POV_EPSILON) {
		if (n.z > 0) hi->z = d; else lo->z = -d;
	}
}

static void obj_box(struct objquery *q, const struct scene_object *o, vec3 *lo, vec3 *hi);

static void csg_box(struct objquery *q, const struct scene_object *o, vec3 *lo, vec3 *hi)
{
	size_t i, n = o->u.csg.n;
	vec3 l, h, cl, ch;
	if (o->kind == SHAPE_UNION || o->kind == SHAPE_MERGE) {
		l = v3(INFINITY, INFINITY, INFINITY);
		h = v3(-INFINITY, -INFINITY, -INFINITY);
		for (i = 0; i < n; i++) {
			obj_box(q, o->u.csg.children[i], &cl, &ch);
			l = v3_min(l, cl);
			h = v3_max(h, ch);
		}
	} else {
		l = v3(-2 * HUGE_HALF, -2 * HUGE_HALF, -2 * HUGE_HALF);
		h = v3(2 * HUGE_HALF, 2 * HUGE_HALF, 2 * HUGE_HALF);
		for (i = 0; i < n; i++) {
			const struct scene_object *c = o->u.csg.children[i];
			if ((c->flags & OBJ_INVERSE) || (o->kind == SHAPE_DIFFERENCE && i > 0))
				continue;
			if (c->kind == SHAPE_PLANE)
				plane_box(c, &cl, &ch);
			else
				obj_box(q, c, &cl, &ch);
			l = v3_max(l, cl);
			h = v3_min(h, ch);
		}
	}
	if (n == 0 || l.x > h.x || l.y > h.y || l.z > h.z || box_is_huge(l, h)) {
		box_huge(lo, hi);
		return;
	}
	*lo = l;
	*hi = h;
}

static void obj_box(struct objquery *q, const struct scene_object *o, vec3 *lo, vec3 *hi)
{
	if (o->kind >= SHAPE_UNION && o->kind < SHAPE_COUNT) {
		csg_box(q, o, lo, hi);
		return;
	}
	if (!leaf_box(q, o, lo, hi) || box_is_huge(*lo, *hi))
		box_huge(lo, hi);
}

static void oq_bounds(void *user, const struct scene_object *o, vec3 *lo, vec3 *hi)
{
	obj_box(user, o, lo, hi);
}

/* ---- the callbacks ------------------------------------------------------ */

void objquery_install(struct objquery *q, struct compile_opts *co)
{
	memset(q, 0, sizeof *q);
	co->query.user = q;
	co->query.trace = oq_trace;
	co->query.inside = oq_inside;
	co->query.bounds = oq_bounds;
	co->query.vturbulence = oq_vturb;
	co->query.function = oq_function;
}

void objquery_release(struct objquery *q, struct compile_opts *co)
{
	oq_clear(q);
	oq_fn_clear(q);
	free(q->fn);
	free(q->e);
	memset(q, 0, sizeof *q);
	memset(&co->query, 0, sizeof co->query);
}
