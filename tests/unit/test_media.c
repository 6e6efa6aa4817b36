/* test_media.c - participating media: what the front end reads
 * (front/media.c), what lowering makes of it (lower/lower_media.c), the
 * integration along rays (render/media.c) and the density_file pattern
 * (render/df3.c), against values worked out by hand from POV-Ray 3.7's
 * formulas. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "lower/rform.h"
#include "render/df3.h"
#include "strahl/image.h"
#include "strahl/lower.h"
#include "strahl/render.h"
#include "front_fixtures.h"

/* the centre pixel (1x1: the camera's own direction) of text, which must
 * compile, in the working colour space */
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
#define TOL 1e-5

static void media__defaults__are_3_7s_method_3_one_interval_ten_samples(void **st)
{
	struct fx_run x;
	(void)st;
	fx_compile(&x, "#version 3.7;\nsphere { 0, 1 hollow interior { media { emission 1 } } }");
	assert_true(x.ok);
	const struct interior *in = x.r.scene->objects[0]->interior;
	assert_non_null(in);
	assert_non_null(in->media);
	assert_int_equal(in->media->n, 1);
	const struct scene_media *m = &in->media->m[0];
	assert_int_equal(m->method, 3);
	assert_int_equal(m->intervals, 1);
	assert_int_equal(m->min_samples, 10);
	assert_int_equal(m->max_samples, 10);
	assert_int_equal(m->type, 1);
	assert_int_equal(m->aa_level, 3);
	assert_near(m->aa_threshold, 0.1, 0);
	assert_near(m->ratio, 0.9, 0);
	fx_release(&x);
	/* before 3.5: method 1, ten intervals of one sample */
	fx_compile(&x, "#version 3.1;\nmedia { absorption 1 }");
	assert_true(x.ok);
	assert_non_null(x.r.scene->media);
	assert_int_equal(x.r.scene->media->m[0].method, 1);
	assert_int_equal(x.r.scene->media->m[0].intervals, 10);
	assert_int_equal(x.r.scene->media->m[0].min_samples, 1);
	fx_release(&x);
}

static void media__identifier_and_densities__copy_and_multiply(void **st)
{
	struct fx_run x;
	(void)st;
	fx_compile(&x, "#version 3.7;\n#declare D = density { bozo }\n"
		       "#declare M = media { scattering { 5, rgb 0.5 eccentricity 0.3 extinction 0.5 } density { D } }\n"
		       "sphere { 0, 1 hollow interior { media { M samples 4 density { spherical } } media { M } } }");
	assert_true(x.ok);
	const struct media_list *ml = x.r.scene->objects[0]->interior->media;
	assert_int_equal(ml->n, 2);
	assert_int_equal(ml->m[0].ndens, 2);
	assert_int_equal(ml->m[1].ndens, 1);
	assert_true(ml->m[0].dens[0]->kind == PAT_BOZO && ml->m[0].dens[1]->kind == PAT_SPHERICAL);
	assert_int_equal(ml->m[0].min_samples, 4);
	assert_int_equal(ml->m[1].min_samples, 10);
	assert_int_equal(ml->m[0].type, 5);
	assert_near(ml->m[0].eccentricity, 0.3, 0);
	assert_near(ml->m[0].sc_ext, 0.5, 0);
	fx_release(&x);
}

static void media__lowered__extinction_and_variance_limits(void **st)
{
	struct fx_run x;
	(void)st;
	fx_compile(&x, "#version 3.7;\nsphere { 0, 1 hollow interior { media { method 1 samples 1, 10 "
		       "absorption rgb <0.1, 0.2, 0.3> scattering { 1, rgb 1 extinction 0.5 } } } }");
	assert_true(x.ok);
	struct rform *rf = lower_scene(x.r.scene, 1);
	assert_true(rf->has_media);
	assert_null(rf->atmos);
	const struct rmedia_list *rl = rf->obj[0]->interior->rmedia;
	assert_non_null(rl);
	const struct rmedia *m = &rl->m[0];
	assert_near(m->ext[0], 0.6, 1e-12);
	assert_near(m->ext[2], 0.8, 1e-12);
	/* variance / chi2(9 dof, upper 0.9) x chi2(k dof, upper 0.9):
	 * the quantiles 4.168159 (9) and 0.0157908 (1), 1.063623 (4) */
	assert_near(m->threshold[0], (1.0 / 128) / 4.168159 * 0.0157908, 1e-8);
	assert_near(m->threshold[3], (1.0 / 128) / 4.168159 * 1.063623, 1e-7);
	assert_near(m->threshold[8], 1.0 / 128, 1e-7);
	lower_free(rf);
	fx_release(&x);
}

static void media__constant_emission__adds_emission_times_length(void **st)
{
	double c[3];
	(void)st;
	/* two units of emitting media before a black background */
	centre_pixel(HEAD "sphere { 5*z, 1 pigment { rgbt 1 } hollow interior { media { emission rgb <0.5, 0.25, 0.1> } } }",
		     c);
	assert_near(c[0], 1.0, TOL);
	assert_near(c[1], 0.5, TOL);
	assert_near(c[2], 0.2, TOL);
}

static void media__solid_object__has_no_media(void **st)
{
	double c[3];
	(void)st;
	centre_pixel(HEAD "sphere { 5*z, 1 pigment { rgbt 1 } interior { media { emission 0.5 } } }", c);
	assert_near(c[0], 0, TOL);
}

static void media__atmosphere__absorbs_by_exp_of_depth(void **st)
{
	double c[3];
	(void)st;
	centre_pixel(HEAD "media { absorption rgb <0.2, 0.1, 0> }\n"
		     "box { <-1, -1, 4>, <1, 1, 5> pigment { rgb 1 } finish { ambient 0 diffuse 0 emission 1 } }",
		     c);
	assert_near(c[0], exp(-0.8), TOL);
	assert_near(c[1], exp(-0.4), TOL);
	assert_near(c[2], 1, TOL);
}

static void media__below_quality_9__is_not_computed(void **st)
{
	struct fx_run x;
	struct render_opts o;
	struct render_stats s;
	char err[128];
	(void)st;
	fx_compile(&x, HEAD "sphere { 5*z, 1 pigment { rgbt 1 } hollow interior { media { emission 0.5 } } }");
	assert_true(x.ok);
	render_opts_default(&o);
	o.width = o.height = 1;
	o.quality = 8; /* POV-Ray computes media from +Q9 */
	struct image *im = img_new(1, 1);
	struct rform *rf = lower_scene(x.r.scene, o.threads);
	memset(&s, 0, sizeof s);
	assert_true(render_frame(rf, &o, im, &s, err, sizeof err));
	assert_near(im->px[0], 0, TOL);
	lower_free(rf);
	img_free(im);
	fx_release(&x);
}

/* media need hollow objects: hollow on a CSG reaches its members unless
 * they set their own (POV-Ray's Set_CSG_Children_Flag) */
static void media__hollow_on_csg__reaches_members_that_set_none(void **st)
{
	struct fx_run x;
	(void)st;
	fx_compile(&x, "difference { sphere { 0, 2 } sphere { 0, 1 hollow off } union { box { -3, -2 } } hollow }");
	assert_true(x.ok);
	const struct scene_object *d = x.r.scene->objects[0];
	assert_true(d->flags & OBJ_HOLLOW);
	assert_true(d->u.csg.children[0]->flags & OBJ_HOLLOW);
	assert_false(d->u.csg.children[1]->flags & OBJ_HOLLOW);
	assert_true(d->u.csg.children[2]->u.csg.children[0]->flags & OBJ_HOLLOW);
	fx_release(&x);
}

static void df3__nearest_trilinear_and_outside(void **st)
{
	(void)st;
	static const uint32_t v[8] = { 0, 255, 51, 102, 0, 0, 0, 255 };
	struct df3_data d = { "t.df3", 2, 2, 2, 1, v };
	struct pat_params pp;
	memset(&pp, 0, sizeof pp);
	pp.df3 = &d;
	pp.df3_interp = 0;
	assert_near(df3_value(&pp, v3(0.75, 0.25, 0.25)), 1.0, 1e-12);
	assert_near(df3_value(&pp, v3(0.25, 0.75, 0.25)), 0.2, 1e-12);
	assert_near(df3_value(&pp, v3(0.75, 0.75, 0.75)), 1.0, 1e-12);
	assert_near(df3_value(&pp, v3(1.0, 0.5, 0.5)), 0, 0);
	assert_near(df3_value(&pp, v3(-1e-9, 0.5, 0.5)), 0, 0);
	pp.df3_interp = 1;
	/* halfway between voxel x 0 and 1 of the first row: their mean */
	assert_near(df3_value(&pp, v3(0.25, 0, 0)), 0.5, 1e-12);
	/* past the last voxel the next one wraps to the first */
	assert_near(df3_value(&pp, v3(0.75, 0, 0)), 0.5, 1e-12);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(media__defaults__are_3_7s_method_3_one_interval_ten_samples),
		cmocka_unit_test(media__identifier_and_densities__copy_and_multiply),
		cmocka_unit_test(media__lowered__extinction_and_variance_limits),
		cmocka_unit_test(media__constant_emission__adds_emission_times_length),
		cmocka_unit_test(media__solid_object__has_no_media),
		cmocka_unit_test(media__atmosphere__absorbs_by_exp_of_depth),
		cmocka_unit_test(media__below_quality_9__is_not_computed),
		cmocka_unit_test(media__hollow_on_csg__reaches_members_that_set_none),
		cmocka_unit_test(df3__nearest_trilinear_and_outside),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
