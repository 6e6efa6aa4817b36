/* test_meshcam.c - the mesh camera's face numbering (render/meshcam.c):
 * distribution 0 takes ray k from mesh k, 1 runs on through the meshes'
 * faces in a row, 2 puts the meshes side by side; row r of the picture
 * takes the faces of row r - 1; a face past the end shoots no ray; the
 * ray starts at the centroid moved along the normal and turns back. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>

#include "lower/rform.h"
#include "math/xform.h"
#include "render/meshcam.h"

/* face i's centroid records its own number: <i, mesh, 0> */
static vec3 cents[2][64], norms[64];

static struct rmeshcam make(int dist, int rays, struct rmeshcam_mesh m[2], size_t end[2], size_t n0,
			    size_t n1)
{
	for (int i = 0; i < 64; i++) {
		cents[0][i] = v3(i, 0, 0);
		cents[1][i] = v3(i, 1, 0);
		norms[i] = v3(0, 0, 1);
	}
	m[0].nfaces = n0;
	m[1].nfaces = n1;
	for (int k = 0; k < 2; k++) {
		m[k].c = cents[k];
		m[k].n = norms;
		xform_identity(&m[k].xf);
	}
	end[0] = n0;
	end[1] = n0 + n1;
	struct rmeshcam mc = { rays, dist, 0.0, false, 2, n0 + n1, m, end };
	return mc;
}

/* the face (mesh*100 + number) ray k of pixel (col, row) comes from; -1: none */
static int face_of(const struct rmeshcam *mc, int W, int H, int col, int row, int k)
{
	vec3 ro, rd;
	if (!meshcam_ray(mc, W, H, col + 0.5, row + 0.5, k, &ro, &rd))
		return -1;
	return (int)ro.y * 100 + (int)ro.x;
}

static void distribution_0__ray_k_from_mesh_k_row_r_from_row_r_minus_1(void **st)
{
	(void)st;
	struct rmeshcam_mesh m[2];
	size_t end[2];
	struct rmeshcam mc = make(0, 2, m, end, 12, 12);
	/* a 4x3 picture */
	assert_int_equal(face_of(&mc, 4, 3, 0, 0, 0), 0);
	assert_int_equal(face_of(&mc, 4, 3, 3, 0, 0), 3);
	assert_int_equal(face_of(&mc, 4, 3, 2, 1, 0), 2);   /* row 1: faces of row 0 */
	assert_int_equal(face_of(&mc, 4, 3, 2, 2, 1), 106); /* row 2: row 1, mesh 1 */
	assert_int_equal(face_of(&mc, 4, 3, 2, 2, 2), -1);  /* no mesh 2 */
}

static void distribution_1__faces_run_on_through_the_meshes(void **st)
{
	(void)st;
	struct rmeshcam_mesh m[2];
	size_t end[2];
	struct rmeshcam mc = make(1, 2, m, end, 5, 10);
	assert_int_equal(face_of(&mc, 4, 3, 3, 0, 0), 3);
	assert_int_equal(face_of(&mc, 4, 3, 1, 2, 0), 100);  /* face 5: mesh 1's first */
	/* ray k adds k times all the faces (POV-Ray's numbering), so ray 1
	 * is always past them */
	assert_int_equal(face_of(&mc, 4, 3, 0, 0, 1), -1);
}

static void distribution_2__meshes_side_by_side(void **st)
{
	(void)st;
	struct rmeshcam_mesh m[2];
	size_t end[2];
	struct rmeshcam mc = make(2, 1, m, end, 64, 64);
	/* 8 wide: columns 0-3 mesh 0, 4-7 mesh 1; face row*(8/2) + col */
	assert_int_equal(face_of(&mc, 8, 3, 1, 0, 0), 1);
	assert_int_equal(face_of(&mc, 8, 3, 5, 0, 0), 105);
	assert_int_equal(face_of(&mc, 8, 3, 5, 2, 0), 100 + 4 + 5);
}

static void ray__offset_along_the_normal_and_turned_back(void **st)
{
	(void)st;
	struct rmeshcam_mesh m[2];
	size_t end[2];
	struct rmeshcam mc = make(0, 1, m, end, 12, 12);
	vec3 ro, rd;
	mc.offset = 0.25;
	mc.flip = true;
	xform_translate(&m[0].xf, v3(0, 0, -10));
	assert_true(meshcam_ray(&mc, 4, 3, 1.5, 0.5, 0, &ro, &rd));
	assert_true(fabs(ro.x - 1) < 1e-15 && fabs(ro.z - (-10 + 0.25)) < 1e-15);
	assert_true(fabs(rd.z + 1) < 1e-15);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(distribution_0__ray_k_from_mesh_k_row_r_from_row_r_minus_1),
		cmocka_unit_test(distribution_1__faces_run_on_through_the_meshes),
		cmocka_unit_test(distribution_2__meshes_side_by_side),
		cmocka_unit_test(ray__offset_along_the_normal_and_turned_back),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
