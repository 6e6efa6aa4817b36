/* lower_meshcam.c - a mesh_camera's meshes into the render form: each
 * face's centroid and unit normal (n = (P3 - P1) x (P2 - P1), as POV-Ray's
 * mesh computes it; faces of zero area dropped, as POV-Ray drops them, so
 * the face numbers the distributions use are POV-Ray's), shared by the
 * copies of a mesh, and each mesh's transform into the centred world. */
#include <math.h>

#include "lower/lower_internal.h"
#include "math/xform.h"

static void faces_of(struct lctx *L, const struct mesh_data *md, struct rmeshcam_mesh *m)
{
	vec3 *c = lalloc(L, (md->ntriangles ? md->ntriangles : 1) * sizeof *c);
	vec3 *n = lalloc(L, (md->ntriangles ? md->ntriangles : 1) * sizeof *n);
	size_t k = 0;
	for (size_t i = 0; i < md->ntriangles; i++) {
		vec3 p1 = md->vertices[md->tris[i].v[0]], p2 = md->vertices[md->tris[i].v[1]];
		vec3 p3 = md->vertices[md->tris[i].v[2]];
		vec3 nn = v3_cross(v3_sub(p3, p1), v3_sub(p2, p1));
		double l = v3_len(nn);
		if (!(l > 0))
			continue;
		c[k] = v3((p1.x + p2.x + p3.x) / 3, (p1.y + p2.y + p3.y) / 3, (p1.z + p2.z + p3.z) / 3);
		n[k] = v3_scale(nn, 1.0 / l);
		k++;
	}
	m->nfaces = k;
	m->c = c;
	m->n = n;
}

const struct rmeshcam *lower_meshcam(struct lctx *L, const struct camera *cam, vec3 origin)
{
	struct rmeshcam *r = lalloc(L, sizeof *r);
	struct rmeshcam_mesh *m = lalloc(L, cam->mc_n * sizeof *m);
	size_t *end = lalloc(L, cam->mc_n * sizeof *end);
	size_t total = 0;
	for (size_t i = 0; i < cam->mc_n; i++) {
		const struct scene_object *o = cam->mc_meshes[i];
		const struct mesh_data *md = o->u.mesh;
		size_t j;
		for (j = 0; j < i && cam->mc_meshes[j]->u.mesh != md; j++)
			;
		if (j < i) { /* a copy of an earlier mesh: its faces */
			m[i].nfaces = m[j].nfaces;
			m[i].c = m[j].c;
			m[i].n = m[j].n;
		} else {
			faces_of(L, md, &m[i]);
		}
		struct xform t;
		if (o->trans)
			t = *o->trans;
		else
			xform_identity(&t);
		struct xform sh;
		xform_translate(&sh, v3_neg(origin));
		xform_compose(&m[i].xf, &t, &sh);
		total += m[i].nfaces;
		end[i] = total;
	}
	r->rays = cam->mc_rays;
	r->dist = cam->mc_dist;
	r->offset = cam->location.z;
	r->flip = cam->direction.z < -1e-10;
	r->nmesh = cam->mc_n;
	r->total = total;
	r->m = m;
	r->end = end;
	return r;
}
