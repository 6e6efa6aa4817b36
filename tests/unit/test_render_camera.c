/* test_render_camera.c - primary rays (POVRAY_FACTS 1.4). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "lower/rform.h"
#include "strahl/lower.h"
#include "render/render_internal.h"
#include "render_fixtures.h"

static void perspective_ray__top_left_pixel__goes_up_and_left(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	struct rform *rf = lower_scene(s, 1);
	vec3 ro, rd;
	render_camera_ray(rf, 10, 10, 0.5, 0.5, &ro, &rd);
	vec3 e = v3_norm(v3(-0.45 * 1.33, 0.45, 1));
	assert_near(rd.x, e.x, 1e-15);
	assert_near(rd.y, e.y, 1e-15);
	assert_near(rd.z, e.z, 1e-15);
	assert_near(ro.x, 0, 0);
	/* bottom-right pixel of a 10x10 image */
	render_camera_ray(rf, 10, 10, 9.5, 9.5, &ro, &rd);
	e = v3_norm(v3(0.45 * 1.33, -0.45, 1));
	assert_near(rd.x, e.x, 1e-15);
	assert_near(rd.y, e.y, 1e-15);
	lower_free(rf);
	scene_free(s);
}

static void orthographic_ray__moves_origin_not_direction(void **st)
{
	(void)st;
	struct scene *s = fx_scene();
	s->camera.kind = CAM_ORTHOGRAPHIC;
	s->camera.location = v3(0, 0, -10);
	s->camera.look_at = v3(0, 0, 0);
	s->camera.has_look_at = true;
	const char *why;
	assert_true(scene_camera_finish(&s->camera, &why));
	struct rform *rf = lower_scene(s, 1);
	vec3 ro, rd;
	render_camera_ray(rf, 10, 10, 0.5, 9.5, &ro, &rd);
	/* 13.3 x 10 units at distance 10; centred on the camera */
	assert_near(ro.x, -0.45 * 13.3, 1e-12);
	assert_near(ro.y, -4.5, 1e-12);
	assert_near(rd.z, 1, 0);
	assert_near(rd.x, 0, 0);
	lower_free(rf);
	scene_free(s);
}

static void image_plane__pixel_centres__see_x_plus_half_by_column(void **st)
{
	(void)st;
	/* orthographic camera over a gradient x plane: column c sees (c+0.5)/10 */
	struct scene *s = fx_scene();
	s->camera.kind = CAM_ORTHOGRAPHIC;
	s->camera.location = v3(0.5, 0.5, -1);
	s->camera.direction = v3(0, 0, 1);
	s->camera.right = v3(1, 0, 0);
	s->camera.up = v3(0, 1, 0);
	s->camera.has_up = s->camera.has_right = true;
	struct pigment *p = fx_solid(s, fx_rgb(0, 0, 0));
	p->kind = PAT_GRADIENT;
	p->vector = v3(1, 0, 0);
	p->frequency = 1;
	struct finish *f = fx_finish(s);
	f->ambient = fx_rgb(1, 1, 1);
	f->diffuse = 0;
	fx_add(s, fx_plane(s, v3(0, 0, -1), 0, fx_tex_pf(s, p, f)));
	struct image *im = fx_render(s, 10, 10);
	for (int c = 0; c < 10; c++)
		assert_near(fx_px(im, c, 3)[0], (c + 0.5) / 10, 1e-6);
	img_free(im);
	scene_free(s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(perspective_ray__top_left_pixel__goes_up_and_left),
		cmocka_unit_test(orthographic_ray__moves_origin_not_direction),
		cmocka_unit_test(image_plane__pixel_centres__see_x_plus_half_by_column),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
