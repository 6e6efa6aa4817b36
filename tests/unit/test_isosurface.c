/* test_isosurface.c - isosurfaces (src/render/isosurface.c): POV-Ray's
 * root search on a sphere function (the first root within accuracy), the
 * container's faces where the function is negative there, open, the
 * sphere container, all_intersections, holes under a too low max_gradient,
 * normals and the inside test. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "math/fnvm.h"
#include "render/isosurface.h"

/* x*x + y*y + z*z - r2 as stack code */
static struct fn_ins ins[12];
static struct fn_code sq = { ins, 0, 3, 3, 16, 0, "", NULL, 0, 0, NULL, NULL, NULL };

static void make_sphere_fn(double r2)
{
	int n = 0;
	memset(ins, 0, sizeof ins);
	for (int i = 0; i < 3; i++) {
		ins[n].op = FN_VAR; ins[n++].a = i;
		ins[n].op = FN_M1; ins[n++].a = FM_SQR;
		if (i)
			ins[n++].op = FN_ADD;
	}
	ins[n].op = FN_K; ins[n++].u.k = r2;
	ins[n++].op = FN_SUB;
	ins[n++].op = FN_RET;
	sq.nins = n;
}

static struct iso_params base(void)
{
	struct iso_params p;
	memset(&p, 0, sizeof p);
	p.fn = &sq;
	p.lo = v3(-1, -1, -1);
	p.hi = v3(1, 1, 1);
	p.accuracy = 0.001;
	p.max_gradient = 2.5;
	p.closed = true;
	p.max_trace = 1;
	p.noise_gen = 2;
	return p;
}

static void sphere_function__first_root_within_accuracy(void **state)
{
	struct iso_params p;
	struct iso_hit h[12];
	int n;
	(void)state;
	make_sphere_fn(0.25);
	p = base();
	n = iso_hits(&p, v3(0, 0, -5), v3(0, 0, 1), h, 12);
	assert_int_equal(n, 1);
	assert_int_equal(h[0].side, 0);
	/* the root is at 4.5; the halving stops within accuracy past it */
	assert_true(h[0].s >= 4.5 && h[0].s < 4.5 + 0.001);
	/* a ray that misses the sphere but crosses the box */
	assert_int_equal(iso_hits(&p, v3(0.8, 0, -5), v3(0, 0, 1), h, 12), 0);
	/* a ray that misses the box */
	assert_int_equal(iso_hits(&p, v3(3, 0, -5), v3(0, 0, 1), h, 12), 0);
}

static void all_intersections__entry_and_exit(void **state)
{
	struct iso_params p;
	struct iso_hit h[12];
	int n;
	(void)state;
	make_sphere_fn(0.25);
	p = base();
	p.max_trace = ISO_MAX_TRACE;
	n = iso_hits(&p, v3(0, 0, -5), v3(0, 0, 1), h, 12);
	assert_int_equal(n, 2);
	assert_true(h[0].s >= 4.5 && h[0].s < 4.501);
	assert_true(h[1].s >= 5.5 && h[1].s < 5.501);
}

static void container_face__where_the_function_is_negative(void **state)
{
	struct iso_params p;
	struct iso_hit h[12];
	int n;
	vec3 nn;
	(void)state;
	make_sphere_fn(4); /* negative in the whole box */
	p = base();
	n = iso_hits(&p, v3(0.2, 0.1, -5), v3(0, 0, 1), h, 12);
	assert_int_equal(n, 1);
	assert_true(fabs(h[0].s - 4) < 1e-12);
	assert_int_equal(h[0].side, 5); /* the -z face */
	nn = iso_normal(&p, v3(0.2, 0.1, -1), h[0].side);
	assert_true(nn.z == -1 && nn.x == 0 && nn.y == 0);
	/* open: no faces, and no surface inside */
	p.closed = false;
	assert_int_equal(iso_hits(&p, v3(0.2, 0.1, -5), v3(0, 0, 1), h, 12), 0);
}

static void sphere_container__clips_the_function(void **state)
{
	struct iso_params p;
	struct iso_hit h[12];
	(void)state;
	make_sphere_fn(4);
	p = base();
	p.sphere = true;
	p.centre = v3(0, 0, 0);
	p.radius = 0.5;
	assert_int_equal(iso_hits(&p, v3(0, 0, -5), v3(0, 0, 1), h, 12), 1);
	assert_true(fabs(h[0].s - 4.5) < 1e-12);
	assert_true(iso_inside(&p, v3(0.1, 0.1, 0.1)));
	assert_false(iso_inside(&p, v3(0.6, 0, 0)));
}

static void low_max_gradient__misses_like_povray(void **state)
{
	struct iso_params p;
	struct iso_hit h[12];
	(void)state;
	/* a thin shell: f dips below 0 only on a short stretch, and the
	 * bound 0.1 says the ends cannot enclose a root */
	make_sphere_fn(0.25);
	p = base();
	p.max_gradient = 0.1;
	assert_int_equal(iso_hits(&p, v3(0.45, 0, -5), v3(0, 0, 1), h, 12), 0);
	p.max_gradient = 2.5;
	assert_int_equal(iso_hits(&p, v3(0.45, 0, -5), v3(0, 0, 1), h, 12), 1);
}

static void normal__is_the_gradients_direction(void **state)
{
	struct iso_params p;
	vec3 n;
	(void)state;
	make_sphere_fn(0.25);
	p = base();
	n = iso_normal(&p, v3(0, 0, -0.5), 0);
	assert_true(n.z < -0.999 && fabs(n.x) < 0.01 && fabs(n.y) < 0.01);
	assert_true(iso_inside(&p, v3(0, 0, 0)));
	assert_false(iso_inside(&p, v3(0, 0, 0.7)));
	assert_false(iso_inside(&p, v3(0, 0, 1.5)));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(sphere_function__first_root_within_accuracy),
		cmocka_unit_test(all_intersections__entry_and_exit),
		cmocka_unit_test(container_face__where_the_function_is_negative),
		cmocka_unit_test(sphere_container__clips_the_function),
		cmocka_unit_test(low_max_gradient__misses_like_povray),
		cmocka_unit_test(normal__is_the_gradients_direction),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
