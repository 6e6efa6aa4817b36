/* object.c - objects and CSG: object values, copying and transforming them,
 * the object items of the statement grammar, placing objects in the scene. */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "front/function.h"
#include "front/julia.h"
#include "front/image.h"
#include "front/parse_int.h"

/* texture { ... } after the '{' */
/* ---- objects ------------------------------------------------------------- */

/* objv records of objects already placed or taken into a CSG are used
 * again (a scene of a million spheres would otherwise keep a million) */
struct objv *objv_new(struct front *F)
{
	struct objv *v = F->it.objv_free;
	if (!v)
		return fa(F, sizeof(struct objv));
	F->it.objv_free = (struct objv *)(void *)v->o;
	memset(v, 0, sizeof *v);
	return v;
}

void objv_free(struct front *F, struct objv *v)
{
	v->o = (struct scene_object *)(void *)F->it.objv_free;
	F->it.objv_free = v;
}

/* An object holds only its own shape's member of the union: a sphere
 * needs 104 of the 216 bytes a smooth triangle does.  Nothing copies or
 * reads an object as a whole struct (obj_copy copies this size). */
static size_t obj_size(enum shape_kind k)
{
	const struct scene_object *o = NULL;
	size_t u = offsetof(struct scene_object, u);
	switch (k) {
	case SHAPE_SPHERE: return u + sizeof o->u.sphere;
	case SHAPE_BOX: return u + sizeof o->u.box;
	case SHAPE_PLANE: return u + sizeof o->u.plane;
	case SHAPE_CYLINDER: return u + sizeof o->u.cylinder;
	case SHAPE_CONE: return u + sizeof o->u.cone;
	case SHAPE_DISC: return u + sizeof o->u.disc;
	case SHAPE_TORUS: return u + sizeof o->u.torus;
	case SHAPE_POLYGON: return u + sizeof o->u.polygon;
	case SHAPE_POLY: return u + sizeof o->u.poly;
	case SHAPE_BLOB: return u + sizeof o->u.blob;
	case SHAPE_TEXT: return u + sizeof o->u.text;
	case SHAPE_PRISM: case SHAPE_LATHE: case SHAPE_SOR: return u + sizeof o->u.spline;
	case SHAPE_BICUBIC: return u + sizeof o->u.patch;
	case SHAPE_HFIELD: return u + sizeof o->u.hfield;
	case SHAPE_SUPERELLIPSOID: return u + sizeof o->u.superell;
	case SHAPE_OVUS: return u + sizeof o->u.ovus;
	case SHAPE_SWEEP: return u + sizeof o->u.sweep;
	case SHAPE_ISOSURFACE: return u + sizeof o->u.iso;
	case SHAPE_JULIA: return u + sizeof o->u.julia;
	case SHAPE_PARAMETRIC: return u + sizeof o->u.param;
	case SHAPE_MESH: return u + sizeof o->u.mesh;
	case SHAPE_UNION: case SHAPE_MERGE: case SHAPE_INTERSECTION: case SHAPE_DIFFERENCE:
		return u + sizeof o->u.csg;
	default: return sizeof *o; /* triangles */
	}
}

static struct scene_object *obj_new(struct front *F, enum shape_kind k, struct src_loc l)
{
	struct scene_object *o = sa(F, obj_size(k));
	if (++F->lang.nobjects > F->opts->limits.max_objects)
		fail_at(F, l, "more than %zu objects (raise it with --max-objects)", F->opts->limits.max_objects);
	o->kind = k;
	o->loc = l;
	return o;
}

static bool is_csg(enum shape_kind k)
{
	return k == SHAPE_UNION || k == SHAPE_MERGE || k == SHAPE_INTERSECTION || k == SHAPE_DIFFERENCE;
}

static struct scene_object *obj_copy(struct front *F, const struct scene_object *s)
{
	struct scene_object *o;
	size_t i;
	/* a copy is an object too: `#declare O = union { object { O } ... }`
	 * in a loop must meet --max-objects (issue 21) */
	if (++F->lang.nobjects > F->opts->limits.max_objects)
		fail_at(F, F->st.tv_last ? tloc(F->st.tv_last) : s->loc,
			"more than %zu objects (raise it with --max-objects)", F->opts->limits.max_objects);
	o = sa(F, obj_size(s->kind));
	memcpy(o, s, obj_size(s->kind));
	if (s->nbound) {
		o->bound = sa(F, s->nbound * sizeof *o->bound);
		for (i = 0; i < s->nbound; i++)
			o->bound[i] = obj_copy(F, s->bound[i]);
	}
	if (is_csg(s->kind)) {
		o->u.csg.children = sa(F, (s->u.csg.n + 1) * sizeof *o->u.csg.children);
		for (i = 0; i < s->u.csg.n; i++)
			o->u.csg.children[i] = obj_copy(F, s->u.csg.children[i]);
	}
	return o;
}

static struct light *light_copy(struct front *F, const struct light *s)
{
	struct light *l = sa(F, sizeof *l);
	*l = *s;
	if (s->looks_like)
		l->looks_like = obj_copy(F, s->looks_like);
	if (s->projected_through)
		l->projected_through = obj_copy(F, s->projected_through);
	return l;
}

struct objv *objv_copy(struct front *F, const struct objv *s)
{
	struct objv *v = objv_new(F);
	size_t i;
	*v = *s;
	if (s->o)
		v->o = obj_copy(F, s->o);
	if (s->l)
		v->l = light_copy(F, s->l);
	if (s->nlights) {
		v->lights = fa(F, s->nlights * sizeof *v->lights);
		for (i = 0; i < s->nlights; i++)
			v->lights[i] = light_copy(F, s->lights[i]);
	}
	lg_renumber(F, v);
	return v;
}

/* an inversion of o as POV-Ray applies it to the julia_fractals in it:
 * counted, with those a later transform undoes, for lowering (lower_julia) */
static void julia_invert(struct scene_object *o)
{
	if (o->kind == SHAPE_JULIA) {
		o->u.julia.inv ^= 1;
		o->u.julia.all ^= 1;
	} else if (is_csg(o->kind)) {
		for (size_t i = 0; i < o->u.csg.n; i++)
			julia_invert(o->u.csg.children[i]);
	}
}

void obj_xform(struct front *F, struct scene_object *o, const struct xform *x)
{
	size_t b;
	for (b = 0; b < o->nbound; b++)
		obj_xform(F, o->bound[b], x);
	if (is_csg(o->kind)) {
		size_t i;
		for (i = 0; i < o->u.csg.n; i++)
			obj_xform(F, o->u.csg.children[i], x);
	} else {
		o->trans = xf_then(F, o->trans, x);
		if (o->kind == SHAPE_JULIA)
			o->u.julia.inv = 0; /* POV-Ray's transform undoes its inversion */
	}
	if (o->flags & OBJ_UV)
		return; /* uv_mapping: the textures stay in uv space (POV-Ray) */
	o->texture = tex_xform(F, o->texture, x);
	o->interior_texture = tex_xform(F, o->interior_texture, x);
	o->interior = interior_xform(F, o->interior, x); /* media.c */
	if (o->kind == SHAPE_MESH && o->u.mesh->ntextures) {
		struct mesh_data *m = sa(F, sizeof *m);
		size_t i;
		*m = *o->u.mesh;
		m->textures = sa(F, m->ntextures * sizeof *m->textures);
		for (i = 0; i < m->ntextures; i++)
			m->textures[i] = tex_xform(F, o->u.mesh->textures[i], x);
		o->u.mesh = m;
	}
}

static void light_xform(struct front *F, struct light *l, const struct xform *x)
{
	l->location = xform_point(x, l->location);
	l->point_at = xform_point(x, l->point_at);
	l->axis1 = xform_dir(x, l->axis1);
	l->axis2 = xform_dir(x, l->axis2);
	if (l->looks_like)
		obj_xform(F, l->looks_like, x);
	if (l->projected_through)
		obj_xform(F, l->projected_through, x);
}

static void objv_xform(struct front *F, struct objv *v, const struct xform *x)
{
	size_t i;
	if (v->o)
		obj_xform(F, v->o, x);
	if (v->l)
		light_xform(F, v->l, x);
	for (i = 0; i < v->nlights; i++)
		light_xform(F, v->lights[i], x);
}

bool opt_bool(struct front *F)
{
	if (is_num_start(peek(F)))
		return fabs(parse_float(F)) > EPS;
	return true;
}

static void set_flag(struct scene_object *o, unsigned f, bool on)
{
	if (!o)
		return;
	if (on)
		o->flags |= f;
	else
		o->flags &= ~f;
}

/* hollow on a CSG: its members' own, unless they say so themselves
 * (POV-Ray's Set_CSG_Children_Flag: the leaves take it, CSG members pass it on) */
static void csg_hollow(struct scene_object *o, bool on)
{
	for (size_t i = 0; i < o->u.csg.n; i++) {
		struct scene_object *c = o->u.csg.children[i];
		if (c->flags & OBJ_HOLLOW_SET)
			continue;
		if (is_csg(c->kind))
			csg_hollow(c, on);
		else
			set_flag(c, OBJ_HOLLOW, on);
	}
}

/* The plain texture of o for pigment/finish written straight in the object. */
static struct texture *obj_plain_texture(struct front *F, struct scene_object *o, struct src_loc l)
{
	/* one this function made for o, which nothing else holds yet, is
	 * changed in place (a pigment and a finish make one texture, not two) */
	if (o->texture && o->texture == F->def.plain_fresh && o == F->def.plain_obj)
		return o->texture;
	if (!o->texture)
		o->texture = tex_default(F, l);
	else
		o->texture = tex_copy(F, o->texture);
	F->def.plain_fresh = o->texture;
	F->def.plain_obj = o;
	return o->texture;
}

/* OBJ_MODS up to and including the closing '}' */
/* A clipped_by B: intersection { A, B } with B a member that only limits
 * (OBJ_NO_SURFACE): hits of A outside B are dropped, B never shows, and a
 * point is inside only when it is inside both (POV-Ray's Point_In_Clip) */
static void clip_object(struct front *F, struct objv *v, struct scene_object **c, size_t nc, struct src_loc l)
{
	struct scene_object *w;
	size_t i;
	if (!v->o)
		return;
	if (!nc) {
		warn_at(F, l, "'clipped_by' without objects has no effect");
		return;
	}
	w = obj_new(F, SHAPE_INTERSECTION, l);
	w->u.csg.n = nc + 1;
	w->u.csg.children = sa(F, (nc + 2) * sizeof *w->u.csg.children);
	w->u.csg.children[0] = v->o;
	for (i = 0; i < nc; i++) {
		struct scene_object *k = obj_copy(F, c[i]);
		k->flags |= OBJ_NO_SURFACE;
		w->u.csg.children[i + 1] = k;
	}
	v->o = w;
}

void positive(struct front *F, double r, struct src_loc l, const char *what)
{
	if (!(r > 0))
		fail_at(F, l, "%s must be positive, found %g", what, r);
}

static vec3 unit_or_fail(struct front *F, vec3 v, struct src_loc l, const char *what)
{
	if (!(v3_len(v) > EPS))
		fail_at(F, l, "%s has zero length", what);
	return v3_norm(v);
}

bool degenerate_triangle(vec3 a, vec3 b, vec3 c)
{
	vec3 n = v3_cross(v3_sub(b, a), v3_sub(c, a));
	double s = fmax(v3_len2(v3_sub(b, a)), v3_len2(v3_sub(c, a)));
	return !(v3_len2(n) > 64 * DBL_EPSILON * s * s) || s == 0;
}

vec3 *sa_realloc_guard(struct front *F, vec3 *old, size_t n, size_t cap)
{
	vec3 *r = sa(F, cap * sizeof *r);
	if (n)
		memcpy(r, old, n * sizeof *r);
	return r;
}

/* ---- placing objects in the scene ------------------------------------------- */

static void add_light(struct front *F, struct light *l)
{
	struct scene *s = F->scene;
	struct light **n = sa(F, (s->nlights + 1) * sizeof *n);
	if (s->nlights)
		memcpy(n, s->lights, s->nlights * sizeof *n);
	n[s->nlights++] = l;
	s->lights = n;
}

/* POV-Ray's Post_Process: CSG children without a texture share their
 * parent's, leaves left without one get the current #default. */
static void post_process(struct front *F, struct scene_object *o, struct texture *tex,
			 struct interior *in, unsigned flags, struct texture **deflt)
{
	const unsigned inherit = OBJ_NO_IMAGE | OBJ_NO_REFLECTION | OBJ_NO_SHADOW;
	if (!o->texture)
		o->texture = tex;
	if (!o->interior)
		o->interior = in;
	o->flags |= flags;
	if (is_csg(o->kind)) {
		size_t i;
		for (i = 0; i < o->u.csg.n; i++)
			post_process(F, o->u.csg.children[i], o->texture, o->interior, o->flags & inherit, deflt);
	} else if (!o->texture) {
		if (!*deflt) {
			/* one copy per #default state, shared by the objects placed with it */
			if (!F->def.cache || F->def.cache->layers[0].pigment != F->def.pig ||
			    F->def.cache->layers[0].finish != F->def.fin ||
			    F->def.cache->layers[0].normal != (F->def.nrm_typed ? F->def.nrm : NULL))
				F->def.cache = tex_default(F, o->loc);
			*deflt = F->def.cache;
		}
		o->texture = *deflt;
	}
}

static bool loc_in(struct src_loc x, struct src_loc a, struct src_loc b)
{
	if (x.file != a.file || x.file != b.file)
		return false;
	if (x.line < a.line || (x.line == a.line && x.col < a.col))
		return false;
	if (x.line > b.line || (x.line == b.line && x.col > b.col))
		return false;
	return true;
}

static void place_object(struct front *F, struct scene_object *o, struct texture **deflt, struct objlist *out)
{
	post_process(F, o, NULL, NULL, 0, deflt);
	if (out->n == out->cap) {
		out->cap = out->cap ? out->cap * 2 : 64;
		out->v = xrealloc(out->v, out->cap * sizeof *out->v);
	}
	out->v[out->n++] = o;
}

void place(struct front *F, struct objv *v, struct src_loc start, struct objlist *out)
{
	size_t i;
	struct texture *deflt = NULL;
	if (v->unsup) {
		struct tv last = peek(F);
		struct src_loc end = tloc(last.t);
		if (loc_in(v->unsup->loc, start, end)) {
			struct src_loc none = { 0, 0, 0 };
			error_unsup(F, v->unsup, none);
		} else {
			error_unsup(F, v->unsup, start);
		}
		return;
	}
	if (v->l)
		add_light(F, v->l);
	for (i = 0; i < v->nlights; i++)
		add_light(F, v->lights[i]);
	/* looks_like objects are placed as ordinary no_shadow objects too */
	if (v->l && v->l->looks_like)
		place_object(F, v->l->looks_like, &deflt, out);
	for (i = 0; i < v->nlights; i++)
		if (v->lights[i]->looks_like)
			place_object(F, v->lights[i]->looks_like, &deflt, out);
	if (v->o)
		place_object(F, v->o, &deflt, out);
}

void item_push(struct front *F, struct objv *v, const char *what)
{
	struct item_cur *c;
	F->it.cur = it_grow(F, F->it.cur, F->it.ncur, &F->it.capcur, sizeof *F->it.cur);
	c = &F->it.cur[F->it.ncur++];
	c->v = v;
	c->o = v->o;
	c->what = what;
}

/* uv_mapping on o: its textures wrapped once into uv map textures */
static struct texture *uv_wrapped(struct front *F, struct texture *t, struct src_loc l)
{
	if (!t || (t->pattern && t->pattern->kind == PAT_UV))
		return t;
	return tex_uv_wrap(F, t, l);
}

struct objv *item_pop(struct front *F)
{
	struct scene_object *o = F->it.cur[F->it.ncur - 1].o;
	if (o && (o->flags & OBJ_UV)) {
		o->texture = uv_wrapped(F, o->texture, o->loc);
		o->interior_texture = uv_wrapped(F, o->interior_texture, o->loc);
	}
	return F->it.cur[--F->it.ncur].v;
}

void item_place(struct front *F, struct objv *v)
{
	place(F, v, F->it.stmt, F->it.out);
	objv_free(F, v);
}

/* ---- the object items of the statement grammar ---- */

struct objv *item_copy(struct front *F, struct tv id)
{
	return objv_copy(F, id.val->p);
}

struct objv *item_unsup_value(struct front *F, struct tv id)
{
	struct objv *v = objv_new(F);
	v->unsup = id.val->unsup;
	return v;
}

struct objv *item_unsup_shape(struct front *F, struct tv kw)
{
	struct objv *v = objv_new(F);
	mark_unsup(F, &v->unsup, kw.t->u.name->s, tloc(kw.t));
	skip_braces(F);
	return v;
}

static enum shape_kind shape_of(int kw)
{
	switch (kw) {
	case KW_sphere: return SHAPE_SPHERE;
	case KW_box: return SHAPE_BOX;
	case KW_plane: return SHAPE_PLANE;
	case KW_cylinder: return SHAPE_CYLINDER;
	case KW_cone: return SHAPE_CONE;
	case KW_disc: return SHAPE_DISC;
	case KW_torus: return SHAPE_TORUS;
	case KW_triangle: return SHAPE_TRIANGLE;
	case KW_smooth_triangle: return SHAPE_SMOOTH_TRIANGLE;
	case KW_mesh: case KW_mesh2: return SHAPE_MESH;
	case KW_polygon: return SHAPE_POLYGON;
	case KW_quadric: case KW_cubic: case KW_quartic: case KW_poly: case KW_polynomial: return SHAPE_POLY;
	case KW_blob: return SHAPE_BLOB;
	case KW_text: return SHAPE_TEXT;
	case KW_prism: return SHAPE_PRISM;
	case KW_lathe: return SHAPE_LATHE;
	case KW_sor: return SHAPE_SOR;
	case KW_bicubic_patch: return SHAPE_BICUBIC;
	case KW_height_field: return SHAPE_HFIELD;
	case KW_superellipsoid: return SHAPE_SUPERELLIPSOID;
	case KW_ovus: return SHAPE_OVUS;
	case KW_sphere_sweep: return SHAPE_SWEEP;
	case KW_isosurface: return SHAPE_ISOSURFACE;
	case KW_julia_fractal: return SHAPE_JULIA;
	case KW_parametric: return SHAPE_PARAMETRIC;
	case KW_merge: return SHAPE_MERGE;
	case KW_intersection: return SHAPE_INTERSECTION;
	case KW_difference: return SHAPE_DIFFERENCE;
	default: return SHAPE_UNION;
	}
}

/* A pigment, normal or texture inside another (through maps, layers or
 * pigment_pattern): counted against limits.max_nesting like objects, and
 * the deepest is kept for lowering and the render's stacks. */
void nest_in(struct front *F, struct src_loc l)
{
	if (F->lim.depth + ++F->lim.map_depth > F->opts->limits.max_nesting)
		fail_at(F, l, "pigments, normals and textures nested more than %d deep (raise it with --max-nesting)",
			F->opts->limits.max_nesting);
	if (F->lim.map_depth > F->lim.map_depth_max)
		F->lim.map_depth_max = F->lim.map_depth;
}

void nest_out(struct front *F)
{
	F->lim.map_depth--;
}

struct nest {
	int depth;
	double parts;
};

static void nest_add(struct nest *n, int depth, double parts)
{
	if (depth > n->depth)
		n->depth = depth;
	n->parts += parts > 0 ? parts : 1;
}

/* depth = 1 + the deepest part inside, against limits.max_nesting (a
 * pigment declared in terms of itself in a loop nests without braces);
 * parts = itself and its parts as copies, against limits.max_objects (a
 * map naming the pigment before it twice doubles with each pass) */
static void nest_depth(struct front *F, struct src_loc l, int *depth, double *parts, struct nest n)
{
	*depth = n.depth + 1;
	*parts = n.parts + 1;
	if (*depth > F->opts->limits.max_nesting)
		fail_at(F, l, "pigments, normals and textures nested more than %d deep (raise it with --max-nesting)",
			F->opts->limits.max_nesting);
	if (*parts > (double)F->opts->limits.max_objects)
		fail_at(F, l, "a pigment, normal or texture of more than %zu parts, counting each use of a part "
			"(raise it with --max-objects)", F->opts->limits.max_objects);
	if (*depth > F->lim.map_depth_max)
		F->lim.map_depth_max = *depth;
}

void pig_depth(struct front *F, struct pigment *p)
{
	struct nest n = { 0, 0 };
	if (p->map)
		for (size_t i = 0; i < p->map->n; i++)
			if (p->map->e[i].pigment)
				nest_add(&n, p->map->e[i].pigment->depth, p->map->e[i].pigment->parts);
	if (p->pp && p->pp->sub)
		nest_add(&n, p->pp->sub->depth, p->pp->sub->parts);
	nest_depth(F, p->loc, &p->depth, &p->parts, n);
}

void nrm_depth(struct front *F, struct normal *nr)
{
	struct nest n = { 0, 0 };
	nest_add(&n, nr->pat.depth, nr->pat.parts);
	for (size_t i = 0; i < nr->nmap; i++)
		if (nr->map[i].normal)
			nest_add(&n, nr->map[i].normal->depth, nr->map[i].normal->parts);
	nest_depth(F, nr->loc, &nr->depth, &nr->parts, n);
}

void tex_depth(struct front *F, struct texture *t)
{
	struct nest n = { 0, 0 };
	if (t->pattern)
		nest_add(&n, t->pattern->depth, t->pattern->parts);
	for (size_t i = 0; i < t->nlayers; i++) {
		if (t->layers[i].pigment)
			nest_add(&n, t->layers[i].pigment->depth, t->layers[i].pigment->parts);
		if (t->layers[i].normal)
			nest_add(&n, t->layers[i].normal->depth, t->layers[i].normal->parts);
	}
	for (size_t i = 0; i < t->nmap; i++)
		if (t->map[i].tex)
			nest_add(&n, t->map[i].tex->depth, t->map[i].tex->parts);
	nest_depth(F, t->loc, &t->depth, &t->parts, n);
}

void item_begin(struct front *F, struct tv kw)
{
	struct src_loc l = tloc(kw.t);
	struct objv *v;
	if (++F->lim.depth > F->opts->limits.max_nesting)
		fail_at(F, l, "objects nested more than %d deep (raise it with --max-nesting)",
			F->opts->limits.max_nesting);
	v = objv_new(F);
	v->o = obj_new(F, shape_of(tkw(kw)), l);
	item_push(F, v, kw.t->u.name->s);
	cur(F)->kw = tkw(kw);
	cur(F)->loc = l;
}

struct objv *item_end(struct front *F)
{
	struct item_cur *c = cur(F);
	if (c->kw == KW_julia_fractal && c->o && c->o->kind == SHAPE_JULIA)
		c->o->u.julia.inv = 0; /* POV-Ray's setup after the modifiers */
	F->lim.depth--;
	return item_pop(F);
}

/* "sphere { S ... }": the object is a copy of S */
void item_like(struct front *F, struct tv id)
{
	struct item_cur *c = cur(F);
	F->lang.nobjects--; /* the object item_begin made is dropped */
	c->v = objv_copy(F, id.val->p);
	c->o = c->v->o;
}

void item_sphere(struct front *F, vec3 c, double r, struct src_loc rl)
{
	struct scene_object *o = cur(F)->o;
	positive(F, r, rl, "sphere radius");
	o->u.sphere.centre = c;
	o->u.sphere.radius = r;
}

void item_box(struct front *F, vec3 a, vec3 b)
{
	struct scene_object *o = cur(F)->o;
	o->u.box.lo = v3_min(a, b);
	o->u.box.hi = v3_max(a, b);
}

void item_plane(struct front *F, vec3 n, struct src_loc nl, double d)
{
	struct scene_object *o = cur(F)->o;
	o->u.plane.normal = unit_or_fail(F, n, nl, "plane normal");
	o->u.plane.d = d;
}

void item_cylinder(struct front *F, vec3 a, vec3 b, double r, struct src_loc rl, bool open)
{
	struct item_cur *c = cur(F);
	struct scene_object *o = c->o;
	o->u.cylinder.base = a;
	o->u.cylinder.cap = b;
	o->u.cylinder.radius = r;
	positive(F, r, rl, "cylinder radius");
	if (!(v3_len(v3_sub(b, a)) > 0))
		fail_at(F, c->loc, "cylinder base and cap are the same point");
	if (open)
		o->flags |= OBJ_OPEN;
}

void item_cone(struct front *F, vec3 a, double ra, struct src_loc rl, vec3 b, double rb, bool open)
{
	struct item_cur *c = cur(F);
	struct scene_object *o = c->o;
	o->u.cone.base = a;
	o->u.cone.base_radius = ra;
	o->u.cone.cap = b;
	o->u.cone.cap_radius = rb;
	if (ra < 0 || rb < 0 || (ra == 0 && rb == 0))
		fail_at(F, rl, "cone radii must not be negative, and not both zero");
	if (!(v3_len(v3_sub(b, a)) > 0))
		fail_at(F, c->loc, "cone base and cap are the same point");
	if (open)
		o->flags |= OBJ_OPEN;
}

void item_disc(struct front *F, vec3 c, vec3 n, struct src_loc nl, double r, struct src_loc rl)
{
	struct scene_object *o = cur(F)->o;
	o->u.disc.centre = c;
	o->u.disc.normal = unit_or_fail(F, n, nl, "disc normal");
	o->u.disc.radius = r;
	positive(F, r, rl, "disc radius");
}

void item_disc_hole(struct front *F, double h)
{
	cur(F)->o->u.disc.hole = h;
}

void item_torus(struct front *F, double major, double minor, struct src_loc rl)
{
	struct scene_object *o = cur(F)->o;
	o->u.torus.major = major;
	o->u.torus.minor = minor;
	positive(F, major, rl, "torus major radius");
	positive(F, minor, rl, "torus minor radius");
}

void item_triangle(struct front *F, vec3 a, vec3 b, vec3 c)
{
	struct item_cur *k = cur(F);
	struct scene_object *o = k->o;
	o->u.triangle.p[0] = a;
	o->u.triangle.p[1] = b;
	o->u.triangle.p[2] = c;
	if (degenerate_triangle(a, b, c))
		warn_at(F, k->loc, "degenerate triangle");
}

void item_smooth_triangle(struct front *F, vec3 a, struct src_loc la, vec3 na, vec3 b, struct src_loc lb, vec3 nb,
			  vec3 c, struct src_loc lc, vec3 nc)
{
	struct scene_object *o = cur(F)->o;
	o->u.triangle.n[0] = unit_or_fail(F, na, la, "smooth_triangle normal");
	o->u.triangle.n[1] = unit_or_fail(F, nb, lb, "smooth_triangle normal");
	o->u.triangle.n[2] = unit_or_fail(F, nc, lc, "smooth_triangle normal");
	item_triangle(F, a, b, c);
}

void item_superellipsoid(struct front *F, vec3 en, struct src_loc l)
{
	struct scene_object *o = cur(F)->o;
	if (!(en.x > 0 && en.y > 0))
		fail_at(F, l, "superellipsoid exponents must be positive, found <%g, %g>", en.x, en.y);
	o->u.superell.e = en.x;
	o->u.superell.n = en.y;
}

/* ovus { bottom, top }: POV-Ray takes a zero radius and turns an ovus whose
 * top radius reaches twice the bottom one into a sphere (lowering does) */
void item_ovus(struct front *F, double bottom, double top, struct src_loc l)
{
	struct scene_object *o = cur(F)->o;
	if (!(bottom >= 0 && top >= 0))
		fail_at(F, l, "ovus radii must not be negative, found %g and %g", bottom, top);
	if (!(top < 2 * bottom))
		warn_at(F, l, "the ovus's top radius %g is not less than twice its bottom radius %g: "
			"it is the sphere of radius %g at <0, %g, 0>, as POV-Ray makes it", top, bottom, top, bottom);
	o->u.ovus.bottom = bottom;
	o->u.ovus.top = top;
}

/* the heads the item functions read: meshes, polygon, polynomials, blob,
 * text (or an object identifier, as for the other shapes) */
void item_hshape(struct front *F)
{
	struct item_cur *c = cur(F);
	struct scene_object *o = c->o;
	struct tv t = peek(F);
	if (t.val && t.val->k == V_OBJ) {
		next(F);
		item_like(F, t);
		return;
	}
	switch (c->kw) {
	case KW_mesh: parse_mesh(F, o, c->loc); break;
	case KW_mesh2: parse_mesh2(F, o, c->loc); break;
	case KW_blob: parse_blob(F, o, &c->v->unsup); break;
	case KW_text: parse_text(F, o, &c->v->unsup); break;
	case KW_polygon: parse_polygon(F, o, c->loc); break;
	case KW_prism: parse_prism(F, o, c->loc); break;
	case KW_lathe: parse_lathe(F, o, c->loc); break;
	case KW_sphere_sweep: parse_sphere_sweep(F, o); break;
	case KW_polynomial: parse_polynomial(F, o, c->loc, &c->v->unsup); break;
	case KW_sor: parse_sor(F, o, c->loc); break;
	case KW_bicubic_patch: parse_patch(F, o, c->loc); break;
	case KW_isosurface: parse_isosurface(F, o, c->loc); break;
	case KW_parametric: parse_parametric(F, o, c->loc); break;
	case KW_height_field: parse_height_field(F, o, &c->v->unsup); break;
	case KW_julia_fractal: parse_julia(F, o, c->loc); break;
	default: parse_poly(F, o, c->kw, c->loc, &c->v->unsup); break;
	}
}

struct olist *item_list(struct front *F)
{
	return fa(F, sizeof(struct olist));
}

void item_list_add(struct front *F, struct olist *l, struct objv *c)
{
	inherit_unsup(&l->unsup, c->unsup);
	if (c->o) {
		if (l->n == l->cap) {
			size_t cap = l->cap ? 2 * l->cap : 8;
			struct scene_object **a = fa(F, cap * sizeof *a);
			if (l->n)
				memcpy(a, l->v, l->n * sizeof *a);
			l->v = a;
			l->cap = cap;
		}
		l->v[l->n++] = c->o;
	}
	if (c->l || c->nlights) {
		size_t add = (c->l ? 1 : 0) + c->nlights, j;
		struct light **nl = fa(F, (l->nlights + add) * sizeof *nl);
		if (l->nlights)
			memcpy(nl, l->lights, l->nlights * sizeof *nl);
		if (c->l)
			nl[l->nlights++] = c->l;
		for (j = 0; j < c->nlights; j++)
			nl[l->nlights++] = c->lights[j];
		l->lights = nl;
	}
	objv_free(F, c);
}

struct scene_object **item_list_take(struct front *F, struct objv *v, const struct olist *l)
{
	struct scene_object **out = sa(F, (l->n + 1) * sizeof *out);
	if (l->n)
		memcpy(out, l->v, l->n * sizeof *out);
	inherit_unsup(&v->unsup, l->unsup);
	if (l->nlights) {
		struct light **nl = fa(F, (v->nlights + l->nlights) * sizeof *nl);
		if (v->nlights)
			memcpy(nl, v->lights, v->nlights * sizeof *nl);
		memcpy(nl + v->nlights, l->lights, l->nlights * sizeof *nl);
		v->nlights += l->nlights;
		v->lights = nl;
	}
	return out;
}

void item_csg(struct front *F, struct olist *kids)
{
	struct item_cur *c = cur(F);
	struct scene_object *o = c->o;
	if (kids->n < 2)
		warn_at(F, c->loc, "'%s' should have at least two objects", c->what);
	o->u.csg.children = item_list_take(F, c->v, kids);
	o->u.csg.n = kids->n;
	if (o->kind == SHAPE_DIFFERENCE)
		for (size_t i = 1; i < o->u.csg.n; i++)
			julia_invert(o->u.csg.children[i]);
}

void item_xform(struct front *F, int xi)
{
	struct xform x = *xs_pop(F, xi);
	objv_xform(F, cur(F)->v, &x);
}

/* texture pigment finish normal interior interior_texture material, after
 * their '{' */
void item_body(struct front *F, struct tv kw)
{
	struct item_cur *c = cur(F);
	struct objv *v = c->v;
	struct scene_object *o = c->o;
	struct src_loc l = tloc(kw.t);
	if (o && o->texture && o->texture->pattern &&
	    (tkw(kw) == KW_pigment || tkw(kw) == KW_finish || tkw(kw) == KW_normal))
		fail_at(F, l, "cannot layer over a patterned texture"); /* POV-Ray's rule */
	switch (tkw(kw)) {
	case KW_texture: {
		struct texture *tx = parse_texture_body(F, &v->unsup, l);
		if (o)
			o->texture = o->texture ? tex_stack(F, tx, o->texture) : tx;
		break;
	}
	case KW_pigment:
		if (o) {
			struct pigment *pg = parse_pigment_body(F, o->texture ? o->texture->layers[0].pigment
								: F->def.pig, &v->unsup, l);
			if (!o->texture && F->def.last_plain && F->def.last_plain->layers[0].pigment == pg &&
			    F->def.last_plain->layers[0].finish == F->def.fin) {
				o->texture = F->def.last_plain; /* equal plain textures are shared */
				F->def.plain_fresh = NULL;
			} else {
				struct texture *tx = obj_plain_texture(F, o, l);
				tx->layers[0].pigment = pg;
				if (tx->nlayers == 1)
					F->def.last_plain = tx;
			}
		} else {
			(void)parse_pigment_body(F, F->def.pig, &v->unsup, l);
		}
		break;
	case KW_finish:
		if (o) {
			struct texture *tx = obj_plain_texture(F, o, l);
			tx->layers[0].finish = parse_finish_body(F, tx->layers[0].finish, &v->unsup);
		} else {
			(void)parse_finish_body(F, F->def.fin, &v->unsup);
		}
		break;
	case KW_interior: {
		struct interior *in = parse_interior_body(F, o ? o->interior : NULL, &v->unsup);
		if (o)
			o->interior = in;
		break;
	}
	case KW_interior_texture: {
		struct texture *tx = parse_texture_body(F, &v->unsup, l);
		if (o) /* layered as textures are (POV-Ray's Link_Textures) */
			o->interior_texture = o->interior_texture ? tex_stack(F, tx, o->interior_texture) : tx;
		break;
	}
	case KW_material: {
		struct material m;
		parse_material_body(F, &m, o ? o->interior : NULL, &v->unsup);
		if (o && m.tex)
			o->texture = o->texture ? tex_stack(F, m.tex, o->texture) : m.tex;
		if (o && m.itex)
			o->interior_texture = o->interior_texture ? tex_stack(F, m.itex, o->interior_texture)
								  : m.itex;
		if (o && m.in)
			o->interior = m.in;
		break;
	}
	default: /* KW_normal */
		if (o) {
			struct texture *tx = obj_plain_texture(F, o, l);
			tx->layers[0].normal = parse_normal_body(F, tx->layers[0].normal, &v->unsup, l);
		} else {
			(void)parse_normal_body(F, NULL, &v->unsup, l);
		}
		break;
	}
}

/* no_shadow no_image no_reflection belong to the whole, clipped_by
 * included (v->o is the clip wrapper then); the others to the object */
void item_flag(struct front *F, struct tv kw, bool on)
{
	struct item_cur *c = cur(F);
	switch (tkw(kw)) {
	case KW_no_shadow: set_flag(c->v->o, OBJ_NO_SHADOW, true); break;
	case KW_hollow:
		set_flag(c->o, OBJ_HOLLOW, on);
		set_flag(c->o, OBJ_HOLLOW_SET, true);
		if (c->o && is_csg(c->o->kind))
			csg_hollow(c->o, on);
		break;
	case KW_no_image: set_flag(c->v->o, OBJ_NO_IMAGE, on); break;
	case KW_no_reflection: set_flag(c->v->o, OBJ_NO_REFLECTION, on); break;
	case KW_double_illuminate: set_flag(c->o, OBJ_DOUBLE_ILLUMINATE, on); break;
	case KW_uv_mapping:
		/* POV-Ray's rule; the textures are wrapped at the object's end */
		if (c->o && (c->o->texture || c->o->interior_texture))
			fail_at(F, tloc(kw.t), "uv_mapping must be specified before texture");
		set_flag(c->o, OBJ_UV, true);
		break;
	case KW_cutaway_textures:
		warn_at(F, tloc(kw.t), "'cutaway_textures' is not modelled by strahl; ignored");
		break;
	case KW_no_radiosity: set_flag(c->v->o, OBJ_NO_RADIOSITY, on); break;
	default: break; /* sturm hierarchy */
	}
}

void item_inverse(struct front *F)
{
	struct item_cur *c = cur(F);
	if (c->o) {
		c->o->flags ^= OBJ_INVERSE;
		julia_invert(c->o);
	}
}

bool item_bool(double v)
{
	return fabs(v) > EPS;
}

/* POV-Ray tests the object only for rays that meet these and may replace
 * its bounding box by theirs (which can cut what a shape shows); strahl
 * ignores them (man strahl-scene), but keeps them on the object for
 * export, which writes them back so that POV-Ray renders the export as
 * the original */
void item_bounded_by(struct front *F, struct olist *l)
{
	struct item_cur *c = cur(F);
	struct objv *v = c->v;
	size_t b;
	v->bound = item_list_take(F, v, l);
	v->nbound = l->n;
	if (c->o && v->nbound) {
		c->o->nbound = v->nbound;
		c->o->bound = sa(F, v->nbound * sizeof *c->o->bound);
		for (b = 0; b < v->nbound; b++)
			c->o->bound[b] = obj_copy(F, v->bound[b]);
	}
}

void item_clipped_by_bound(struct front *F, struct tv kw)
{
	struct objv *v = cur(F)->v;
	clip_object(F, v, v->bound, v->nbound, tloc(kw.t));
}

void item_clipped_by(struct front *F, struct tv kw, struct olist *l)
{
	struct objv *v = cur(F)->v;
	clip_object(F, v, item_list_take(F, v, l), l->n, tloc(kw.t));
}

void item_skip_block(struct front *F)
{
	skip_rest(F);
}

/* photons { } (front/photons.c) or radiosity { importance V } in an
 * object or a light */
void item_photons_rad(struct front *F, struct tv kw)
{
	if (tkw(kw) != KW_radiosity) {
		struct item_cur *pc = cur(F);
		if (pc->v->l && !pc->v->o)
			photons_light_body(F, pc->v->l);
		else
			photons_object_body(F, pc->o);
		return;
	}
	double v = parse_rad_importance(F);
	struct item_cur *c = cur(F);
	if (v > 0 && c->o) {
		c->o->rad_importance = (float)v;
		if (v < 1)
			F->scene->radiosity.any_importance = true;
	}
}

void item_stray_colour(struct front *F, struct tv t)
{
	char w[96];
	if (is_colour_start(t)) {
		unget(F, t);
		(void)parse_colour(F, false);
		warn_at(F, tloc(t.t), "a colour directly in an object is ignored (put it in a pigment)");
		return;
	}
	snprintf(w, sizeof w, "an object modifier or '}' to close '%s'", cur(F)->what);
	fail_expected(F, t, w);
}
