/* test_trace_atmos.c - sky_sphere and fog: parsing, defaults and the
 * colours of rays that miss or travel through fog (POVRAY_FACTS 7.1,
 * POV-Ray 3.7 ComputeSky / ComputeFog). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "strahl/image.h"
#include "strahl/lower.h"
#include "strahl/render.h"
#include "front_fixtures.h"

/* Compile text (which must compile) and render its centre pixel (1x1
 * picture: the camera's own direction) in the working colour space. */
static void centre_pixel(const char *text, double out[3])
{
	struct fx_run x;
	struct render_opts o;
	struct render_stats st;
	char err[128];
	fx_compile(&x, text);
	if (!x.ok)
		fprintf(stderr, "%s\n", x.out);
	assert_true(x.ok);
	render_opts_default(&o);
	o.width = 1;
	o.height = 1;
	struct image *im = img_new(1, 1);
	assert_non_null(im);
	struct rform *rf = lower_scene(x.r.scene, o.threads);
	memset(&st, 0, sizeof st);
	assert_true(render_frame(rf, &o, im, &st, err, sizeof err));
	lower_free(rf);
	for (int i = 0; i < 3; i++)
		out[i] = im->px[i];
	img_free(im);
	fx_release(&x);
}

#define HEAD "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n" \
	     "camera { location 0 direction z look_at z }\n"

/* float pictures: allow for their single precision */
#define TOL 1e-6

static void sky_sphere__parsed__keeps_pigments_emission_and_transform(void **st)
{
	struct fx_run x;
	(void)st;
	fx_compile(&x, "sky_sphere { pigment { rgb 1 } pigment { bozo } rotate 30*y }");
	assert_true(x.ok);
	const struct sky_sphere *sk = x.r.scene->sky_sphere;
	assert_non_null(sk);
	assert_true(sk->npigments == 2);
	assert_true(sk->pigments[1]->kind == PAT_BOZO);
	assert_near(sk->emission.r + sk->emission.g + sk->emission.b, 3, 0);
	assert_non_null(sk->trans);
	fx_release(&x);
}

static void sky_sphere__empty__is_an_error(void **st)
{
	struct fx_run x;
	(void)st;
	fx_compile(&x, "sky_sphere { rotate x }");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "sky_sphere"));
	fx_release(&x);
}

static void sky_sphere__miss__shows_pigment_times_emission_not_background(void **st)
{
	double c[3];
	(void)st;
	centre_pixel(HEAD "background { rgb <0,1,0> }\n"
		     "sky_sphere { pigment { rgb <0.2,0.4,0.6> } emission <1,0.5,2> }\n", c);
	assert_near(c[0], 0.2, TOL);
	assert_near(c[1], 0.2, TOL);
	assert_near(c[2], 1.2, TOL);
}

static void sky_sphere__layers__last_pigment_lies_on_top(void **st)
{
	double c[3];
	(void)st;
	/* the top layer (written last) lets half through to the blue one */
	centre_pixel(HEAD "sky_sphere { pigment { rgb <0,0,1> } pigment { rgbt <1,0,0,0.5> } }\n", c);
	assert_near(c[0], 0.5, TOL);
	assert_near(c[1], 0, TOL);
	assert_near(c[2], 0.5, TOL);
}

static void sky_sphere__transparent_layer__shows_the_background(void **st)
{
	double c[3];
	(void)st;
	centre_pixel(HEAD "background { rgb <0,1,0> }\n"
		     "sky_sphere { pigment { rgbt <1,0,0,0.25> } }\n", c);
	assert_near(c[0], 0.75, TOL);
	assert_near(c[1], 0.25, TOL);
	assert_near(c[2], 0, TOL);
}

static void sky_sphere__rotate__turns_the_direction_the_pattern_sees(void **st)
{
	double a[3], b[3];
	(void)st;
	/* gradient x at the view direction z is 0 (black); rotated by -90
	 * about y the sky pigment sees direction x: the map's end, white */
	centre_pixel(HEAD "sky_sphere { pigment { gradient x color_map { [0 rgb 0][1 rgb 1] } } }\n", a);
	centre_pixel(HEAD "sky_sphere { pigment { gradient x color_map { [0 rgb 0][1 rgb 1] } } "
			  "rotate -90*y }\n", b);
	assert_near(a[0], 0, TOL);
	assert_near(b[0], 1, TOL);
}

static void fog__defaults__constant_black_up_y(void **st)
{
	struct fx_run x;
	(void)st;
	fx_compile(&x, "fog { distance 3 } fog { fog_type 2 distance 1 fog_alt 2 up <0,2,0> rotate 90*x }");
	assert_true(x.ok);
	assert_true(x.r.scene->nfogs == 2);
	const struct fog *f = &x.r.scene->fogs[0], *g = &x.r.scene->fogs[1];
	assert_true(f->type == FOG_CONSTANT && f->colour.r == 0 && f->up.y == 1);
	assert_near(f->turb_depth, 0.5, 0);
	assert_true(g->type == FOG_GROUND);
	/* up turned by the rotation and normalised */
	assert_near(g->up.z, 1, 1e-12);
	assert_near(g->up.y, 0, 1e-12);
	fx_release(&x);
}

static void fog__constant__blends_by_exp_of_depth_over_distance(void **st)
{
	double c[3];
	(void)st;
	/* a white self-lit wall at depth 5, fog distance 2: e^-2.5 of the wall
	 * survives, the rest is the fog's red */
	centre_pixel(HEAD "fog { distance 2 color rgb <1,0,0> }\n"
		     "plane { -z, -5 pigment { rgb 1 } finish { ambient 1 diffuse 0 } }\n", c);
	double k = exp(-2.5);
	assert_near(c[0], 1, TOL);
	assert_near(c[1], k, TOL);
	assert_near(c[2], k, TOL);
}

static void fog__miss__is_the_full_fog_colour(void **st)
{
	double c[3];
	(void)st;
	centre_pixel(HEAD "background { rgb 1 } fog { distance 2 color rgb <0.3,0.2,0.1> }\n", c);
	assert_near(c[0], 0.3, TOL);
	assert_near(c[1], 0.2, TOL);
	assert_near(c[2], 0.1, TOL);
}

static void fog__transmit__is_the_least_transmittance(void **st)
{
	double c[3];
	(void)st;
	/* a miss would be all fog; transmit 0.4 lets 0.4 of the background
	 * through */
	centre_pixel(HEAD "background { rgb <0,0,1> } fog { distance 2 color rgbt <1,0,0,0.4> }\n", c);
	assert_near(c[0], 0.6, TOL);
	assert_near(c[2], 0.4, TOL);
}

static void fog__ground__horizontal_ray_sees_density_of_its_height(void **st)
{
	double c[3];
	(void)st;
	/* camera at height 0, fog_offset -1, fog_alt 1: the ray runs at height
	 * 1 where the density is 1/(1+1^2) = 1/2 */
	centre_pixel(HEAD "fog { fog_type 2 distance 2 fog_offset -1 fog_alt 1 color rgb <1,0,0> }\n"
		     "plane { -z, -5 pigment { rgb 1 } finish { ambient 1 diffuse 0 } }\n", c);
	double k = exp(-5 * 0.5 / 2);
	assert_near(c[1], k, TOL);
	assert_near(c[0], 1, TOL);
}

static void fog__inside_a_solid_object__is_not_applied(void **st)
{
	double c[3];
	(void)st;
	/* the camera sits inside a (non-hollow) sphere: its rays are not in
	 * the atmosphere, so no fog; the inside wall is self-lit white */
	centre_pixel(HEAD "fog { distance 0.1 color rgb <1,0,0> }\n"
		     "sphere { 0, 3 pigment { rgb 1 } finish { ambient 1 diffuse 0 } }\n", c);
	assert_near(c[1], 1, TOL);
}

static void fog__inside_a_hollow_object__is_applied(void **st)
{
	double c[3];
	(void)st;
	centre_pixel(HEAD "fog { distance 0.1 color rgb <1,0,0> }\n"
		     "sphere { 0, 3 pigment { rgb 1 } finish { ambient 1 diffuse 0 } hollow }\n", c);
	assert_near(c[0], 1, TOL);
	assert_near(c[1], exp(-30), TOL);
}

static void fog__light_with_media_attenuation__is_dimmed_on_its_way(void **st)
{
	double a[3], b[3];
	(void)st;
	/* a light at the camera, a wall at depth 5 lit head-on, black fog of
	 * distance 10: the camera ray loses e^-0.5; with media_attenuation the
	 * light loses e^-0.5 more (POV-Ray: 0.606531 and 0.36788) */
	centre_pixel(HEAD "fog { distance 10 color rgb 0 }\n"
		     "light_source { 0 rgb 1 }\n"
		     "plane { -z, -5 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }\n", a);
	centre_pixel(HEAD "fog { distance 10 color rgb 0 }\n"
		     "light_source { 0 rgb 1 media_attenuation on }\n"
		     "plane { -z, -5 pigment { rgb 1 } finish { ambient 0 diffuse 1 } }\n", b);
	assert_near(a[0], exp(-0.5), TOL);
	assert_near(b[0], exp(-1.0), TOL);
}

static void export__sky_fog_and_noise_pigments__compile_back_the_same(void **st)
{
	static const char *text =
		"sky_sphere { pigment { gradient y pigment_map { [0 rgb 1] [1 bozo turbulence 0.3 scale 0.2] } } "
		"rotate 20*x emission 0.5 }\n"
		"fog { fog_type 2 distance 4 fog_offset 1 fog_alt 2 color rgbt <1,0.5,0,0.2> turbulence 0.1 }\n"
		"plane { y, 0 pigment { crackle metric 1 turbulence 0.2 octaves 3 scale 2 } }\n";
	struct fx_run a, b;
	char *buf = NULL;
	size_t len = 0;
	(void)st;
	fx_compile(&a, text);
	assert_true(a.ok);
	FILE *m = open_memstream(&buf, &len);
	assert_true(scene_export_sdl(m, a.r.scene));
	fclose(m);
	fx_compile(&b, buf);
	if (!b.ok)
		fprintf(stderr, "%s\n%s\n", buf, b.out);
	assert_true(b.ok);
	const struct scene *x = a.r.scene, *y = b.r.scene;
	assert_non_null(y->sky_sphere);
	assert_true(y->sky_sphere->npigments == 1 && y->nfogs == 1);
	assert_near(y->sky_sphere->emission.g, 0.5, 0);
	const struct pigment *px = x->sky_sphere->pigments[0], *py = y->sky_sphere->pigments[0];
	assert_true(py->map && py->map->n == 2 && py->map->e[1].pigment);
	assert_true(py->map->e[1].pigment->kind == PAT_BOZO && py->map->e[1].pigment->has_turb);
	assert_near(py->map->e[1].pigment->trans->m[0][0], px->map->e[1].pigment->trans->m[0][0], 1e-12);
	assert_true(y->fogs[0].type == FOG_GROUND && y->fogs[0].has_turb);
	assert_near(y->fogs[0].alt, 2, 0);
	assert_near(y->fogs[0].colour.t, 0.2, 1e-12);
	const struct pigment *q = y->objects[0]->texture->layers[0].pigment;
	assert_true(q->kind == PAT_CRACKLE && q->crackle_metric == 1 && q->octaves == 3);
	free(buf);
	fx_release(&a);
	fx_release(&b);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(sky_sphere__parsed__keeps_pigments_emission_and_transform),
		cmocka_unit_test(sky_sphere__empty__is_an_error),
		cmocka_unit_test(sky_sphere__miss__shows_pigment_times_emission_not_background),
		cmocka_unit_test(sky_sphere__layers__last_pigment_lies_on_top),
		cmocka_unit_test(sky_sphere__transparent_layer__shows_the_background),
		cmocka_unit_test(sky_sphere__rotate__turns_the_direction_the_pattern_sees),
		cmocka_unit_test(fog__defaults__constant_black_up_y),
		cmocka_unit_test(fog__constant__blends_by_exp_of_depth_over_distance),
		cmocka_unit_test(fog__miss__is_the_full_fog_colour),
		cmocka_unit_test(fog__transmit__is_the_least_transmittance),
		cmocka_unit_test(fog__ground__horizontal_ray_sees_density_of_its_height),
		cmocka_unit_test(fog__inside_a_solid_object__is_not_applied),
		cmocka_unit_test(fog__inside_a_hollow_object__is_applied),
		cmocka_unit_test(fog__light_with_media_attenuation__is_dimmed_on_its_way),
		cmocka_unit_test(export__sky_fog_and_noise_pigments__compile_back_the_same),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
