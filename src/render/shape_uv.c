/* shape_uv.c - the uv coordinates of a hit for uv_mapping, as POV-Ray 3.7
 * gives them: a mesh's uv_vectors weighted by the hit point's place in its
 * triangle (its Mesh::UVCoord; the code is strahl's), any other shape the
 * world hit point's x and y.  The front end refuses uv_mapping on the
 * shapes POV-Ray gives coordinates of their own (front/uvcheck.c). */
#include "render/pattern.h"

#include "render/shape.h"

/* the centred-world point P in o's own space */
static vec3 own_point(const struct robj *o, vec3 P)
{
	if (o->xk == XK_TRANSLATE)
		return v3_sub(P, o->off);
	if (o->xk == XK_MATRIX)
		return xf_point(o->xf.inv, P);
	return P;
}

/* the weight of corner a for the point p: 1 at a, 0 on the side b-c */
static double corner_weight(vec3 p, vec3 a, vec3 b, vec3 c)
{
	vec3 opp = v3_sub(c, b), adj = v3_sub(c, a), va = v3_sub(p, a);
	vec3 vb = v3_sub(v3_scale(opp, v3_dot(adj, opp) / v3_dot(opp, opp)), adj);
	return 1 + v3_dot(va, vb) / v3_dot(vb, vb);
}

static vec3 mesh_uv_at(const struct mesh_data *m, int part, int k)
{
	if (!m->uv || m->nuv == 0)
		return v3(0, 0, 0);
	int32_t i = m->uvi ? m->uvi[3 * (size_t)part + (size_t)k] : m->nuv == 1 ? 0 : m->tris[part].v[k];
	return m->uv[i];
}

static vec3 mesh_uv(const struct robj *o, int part, vec3 p)
{
	const struct mesh_data *m = o->g.mesh.m;
	const struct mesh_tri *t = &m->tris[part];
	vec3 a = m->vertices[t->v[0]], b = m->vertices[t->v[1]], c = m->vertices[t->v[2]];
	double w1 = corner_weight(p, a, b, c), w2 = corner_weight(p, b, a, c), w3 = corner_weight(p, c, a, b);
	vec3 u1 = mesh_uv_at(m, part, 0), u2 = mesh_uv_at(m, part, 1), u3 = mesh_uv_at(m, part, 2);
	return v3(w1 * u1.x + w2 * u2.x + w3 * u3.x, w1 * u1.y + w2 * u2.y + w3 * u3.y, 0);
}

vec3 shape_uv(const struct pat_isect *x)
{
	const struct robj *o = x->h->obj;
	if (o->kind == SHAPE_MESH && o->g.mesh.m->uv)
		return mesh_uv(o, x->h->part, own_point(o, x->P));
	if (o->kind == SHAPE_MESH)
		return v3(0, 0, 0);
	return v3(x->P.x + x->origin.x, x->P.y + x->origin.y, 0);
}
