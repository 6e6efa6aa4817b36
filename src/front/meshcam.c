/* meshcam.c - mesh_camera { RAYS DISTRIBUTION [MAX_DISTANCE] mesh { }
 * ... [smooth] }, read as POV-Ray 3.7 reads it: the rays per pixel (1 or
 * more), the distribution (0: ray k of a pixel from mesh k; 1: the faces
 * of all meshes in a row, pixel after pixel, then ray after ray; 2: the
 * meshes side by side across the picture, one ray a pixel; 3: by the
 * meshes' uv coordinates, which strahl does not model and refuses), then
 * the meshes (literal mesh or mesh2 objects; their transforms place the
 * faces). */
#include <math.h>

#include "front/parse_int.h"

static int whole(struct front *F, const char *what, double lo, double hi)
{
	struct src_loc l = tloc(peek(F).t);
	double d = parse_float(F);
	if (!(d >= lo && d <= hi))
		fail_at(F, l, "mesh_camera: the %s must be from %g to %g, found %g", what, lo, hi, d);
	return (int)d;
}

void parse_mesh_camera(struct front *F, struct camera *c, struct src_loc l)
{
	expect(F, '{', "after 'mesh_camera'");
	struct src_loc rl = tloc(peek(F).t);
	c->mc_rays = whole(F, "number of rays per pixel", 1, 1e6);
	struct src_loc dl = tloc(peek(F).t);
	c->mc_dist = whole(F, "distribution", 0, 3);
	if (c->mc_dist == 3)
		fail_at(F, dl, "'mesh_camera distribution 3' (by the meshes' uv coordinates) is not supported by strahl");
	if (c->mc_dist == 2 && c->mc_rays != 1)
		fail_at(F, rl, "mesh_camera: distribution 2 takes 1 ray per pixel, found %d", c->mc_rays);
	int k = tkw(peek(F));
	if (k != KW_mesh && k != KW_mesh2 && k != KW_smooth && !tpunct(peek(F), '}')) {
		struct src_loc ml = tloc(peek(F).t);
		double d = parse_float(F);
		if (d != 0)
			fail_at(F, ml, "'mesh_camera maximum ray distance' is not supported by strahl");
	}
	size_t cap = 0;
	const struct scene_object **m = NULL;
	struct camera *saved = F->it.cam;
	while (tkw(peek(F)) == KW_mesh || tkw(peek(F)) == KW_mesh2) {
		struct src_loc ol = tloc(peek(F).t);
		struct objv *v = parse_object(F, next(F));
		F->it.cam = saved;
		if (!v || !v->o || v->o->kind != SHAPE_MESH)
			fail_at(F, ol, "mesh_camera: expected a mesh or mesh2");
		if (v->unsup)
			error_unsup(F, v->unsup, ol);
		if (c->mc_n == cap) {
			size_t nc = cap ? 2 * cap : 8;
			const struct scene_object **nm = sa(F, nc * sizeof *nm);
			for (size_t i = 0; i < c->mc_n; i++)
				nm[i] = m[i];
			m = nm;
			cap = nc;
		}
		m[c->mc_n++] = v->o;
	}
	c->mc_meshes = m;
	if (accept_kw(F, KW_smooth))
		fail_at(F, l, "mesh_camera: smooth is read only with distribution 3");
	expect(F, '}', "after the meshes of 'mesh_camera'");
	if (!c->mc_n)
		fail_at(F, l, "mesh_camera needs at least one mesh or mesh2");
	if (c->mc_dist == 0 && (size_t)c->mc_rays > c->mc_n)
		fail_at(F, rl, "mesh_camera: distribution 0 takes at most one ray per mesh: %d rays, %zu meshes",
			c->mc_rays, c->mc_n);
}
