/* scene.c - scene graph allocation, POV-Ray's defaults, camera finishing. */
#include "strahl/scene.h"

#include <float.h>
#include <math.h>
#include <string.h>

#include "util/arena.h"

const struct colour scene_list_colours[3] = {
	{ 0, 0, 1, 0, 0 },
	{ 0, 1, 0, 0, 0 },
	{ 1, 0, 0, 0, 0 },
};

struct finish finish_default(void)
{
	struct finish f;
	memset(&f, 0, sizeof f);
	f.ambient.r = f.ambient.g = f.ambient.b = 0.1;
	f.diffuse = 0.6;
	f.brilliance = 1.0;
	f.phong_size = 40.0;
	f.roughness_inv = 1.0 / 0.05;
	f.reflect_falloff = 1.0;
	f.reflect_exponent_inv = 1.0;
	f.legacy_refraction = 1.0;
	return f;
}

struct interior interior_default(void)
{
	struct interior in;
	memset(&in, 0, sizeof in);
	in.ior = 1.0;
	in.dispersion = 1.0;
	in.dispersion_samples = 7;
	return in;
}

void scene_camera_default(struct camera *c)
{
	memset(c, 0, sizeof *c);
	c->kind = CAM_PERSPECTIVE;
	c->location = v3(0, 0, 0);
	c->direction = v3(0, 0, 1);
	c->up = v3(0, 1, 0);
	c->right = v3(1.33, 0, 0);
	c->sky = v3(0, 1, 0);
	c->look_at = v3(0, 0, 1);
	c->angle = 90.0;
	c->v_angle = 180.0;
	c->confidence = 0.9;
	c->variance = 1.0 / 10000.0;
	xform_identity(&c->trans);
}

struct rad_settings rad_settings_default(void)
{
	struct rad_settings r;
	memset(&r, 0, sizeof r);
	r.brightness = 1.0;
	r.count = 35;
	r.pool = 1600;
	r.error_bound = 1.8;
	r.low_error_factor = 0.5;
	r.minimum_reuse = 0.015;
	r.maximum_reuse = 0.2;
	r.nearest_count = 5;
	r.recursion_limit = 2;
	r.max_sample = -1.0;
	r.adc_bailout = 0.01;
	r.pretrace_start = 0.08;
	r.pretrace_end = 0.04;
	r.importance = 1.0;
	return r;
}

struct scene *scene_new(void)
{
	struct arena *a = arena_new();
	struct scene *s = arena_alloc(a, sizeof *s);
	s->arena = a;
	s->version = 362;
	s->gamma_mode = GAMMA_NONE;
	s->assumed_gamma = 1.0;
	scene_camera_default(&s->camera);
	s->background = (struct colour){ 0, 0, 0, 0, 1 };
	s->ambient_light = (struct colour){ 1, 1, 1, 0, 0 };
	s->max_trace_level = 5;
	s->adc_bailout = 1.0 / 255.0;
	s->irid_wavelength = v3(0.70, 0.52, 0.48);
	s->radiosity = rad_settings_default();
	s->sss.mm_per_unit = 10;
	s->sss.samples_diffuse = s->sss.samples_single = 50;
	return s;
}

void scene_free(struct scene *s)
{
	if (s)
		arena_free(s->arena);
}

void *scene_alloc(struct scene *s, size_t size)
{
	return arena_alloc(s->arena, size);
}

/* Relative degeneracy: |v| is negligible against the scale m it came from. */
static bool negligible(double len, double scale)
{
	return !(len > 64.0 * DBL_EPSILON * scale) || !isfinite(len);
}

bool scene_camera_finish(struct camera *c, const char **why)
{
	*why = NULL;
	/* (2) angle */
	if (c->has_angle && (c->kind == CAM_PERSPECTIVE || c->kind == CAM_ORTHOGRAPHIC)) {
		if (!(c->angle < 180.0)) {
			*why = "camera angle must be less than 180 degrees";
			return false;
		}
		if (!(c->angle > 0.0)) {
			*why = "camera angle must be greater than 0 degrees";
			return false;
		}
		{
			double t = tan(c->angle * (M_PI / 360.0));
			c->direction = v3_scale(v3_norm(c->direction), 0.5 * v3_len(c->right) / t);
		}
	}
	/* (3) look_at */
	if (c->has_look_at) {
		double ld = v3_len(c->direction), lu = v3_len(c->up), lr = v3_len(c->right);
		double h = v3_dot(v3_cross(c->up, c->direction), c->right);
		vec3 d0 = v3_sub(c->look_at, c->location), d;
		double m = v3_maxabs(d0);
		/* any difference gives a direction (a close pair only a coarse
		 * one); none, or an infinite one, gives none */
		if (!(m > 0) || !isfinite(m)) {
			*why = "camera look_at equals its location: they must differ, by at least the "
			       "spacing of doubles at their coordinates (2.2e-16 of their magnitude)";
			return false;
		}
		d = v3_norm(d0);
		if (!isfinite(v3_maxabs(d)))
			d = v3_norm(v3_scale(d0, 1 / m)); /* |d0|^2 left the range of doubles */
		vec3 r = v3_cross(c->sky, d);
		if (negligible(v3_len(r), v3_len(c->sky))) {
			/* POV-Ray warns and keeps the old right vector */
			r = v3_norm(c->right);
		} else {
			r = v3_norm(r);
		}
		vec3 u = v3_cross(d, r);
		c->direction = v3_scale(d, ld);
		c->right = v3_scale(r, h > 0 ? lr : -lr);
		c->up = v3_scale(u, lu);
	}
	/* (4) orthographic rescale */
	if (c->kind == CAM_ORTHOGRAPHIC && ((!c->has_up && !c->has_right) || c->has_angle)) {
		vec3 la = c->has_look_at ? c->look_at : v3(0, 0, 1);
		double k1 = v3_len(v3_sub(la, c->location)), k2 = v3_len(c->direction);
		if (k1 > 0 && k2 > 0) {
			c->right = v3_scale(c->right, k1 / k2);
			c->up = v3_scale(c->up, k1 / k2);
		}
	}
	/* (5) the focal distance, before the transform: to focal_point, else
	 * POV-Ray's direction length (what angle or look_at left, else 1) */
	if (c->has_focal_point)
		c->focal_distance = v3_len(v3_sub(c->focal_point, c->location));
	else if (c->has_look_at || (c->has_angle && c->kind == CAM_PERSPECTIVE))
		c->focal_distance = v3_len(c->direction);
	else
		c->focal_distance = 1.0;
	if (c->focal_distance == 0)
		c->focal_distance = 1.0;
	/* (6) the camera transform */
	c->location = xform_point(&c->trans, c->location);
	c->direction = xform_dir(&c->trans, c->direction);
	c->up = xform_dir(&c->trans, c->up);
	c->right = xform_dir(&c->trans, c->right);
	if (!isfinite(v3_maxabs(c->location)) || !isfinite(v3_maxabs(c->direction)) ||
	    !isfinite(v3_maxabs(c->up)) || !isfinite(v3_maxabs(c->right))) {
		*why = "the camera is not finite (a transformation overflowed)";
		return false;
	}
	if (negligible(v3_len(c->direction), 1.0) && c->kind == CAM_PERSPECTIVE) {
		*why = "camera direction has zero length";
		return false;
	}
	{
		/* the picture plane: up and right span it, and a perspective
		 * direction must leave it; each judged against its own size */
		double lu = v3_len(c->up), lr = v3_len(c->right), ld = v3_len(c->direction);
		if (!(lu > 0) || negligible(lu, lr)) {
			*why = "camera up has zero length";
			return false;
		}
		if (!(lr > 0) || negligible(lr, lu)) {
			*why = "camera right has zero length";
			return false;
		}
		vec3 nu = v3_scale(c->up, 1.0 / lu), nr = v3_scale(c->right, 1.0 / lr);
		if (negligible(v3_len(v3_cross(nu, nr)), 1.0)) {
			*why = "camera up and right are parallel: the picture has no area";
			return false;
		}
		if (c->kind == CAM_PERSPECTIVE &&
		    negligible(fabs(v3_dot(v3_cross(nu, v3_scale(c->direction, 1.0 / ld)), nr)), 1.0)) {
			*why = "camera direction lies in the plane of up and right";
			return false;
		}
	}
	return true;
}

struct ovus_spindle scene_ovus_spindle(double B, double T)
{
	struct ovus_spindle o;
	if (B > T) {
		o.c = 2 * B;
		o.v = 2 * T - B - T * T / (2 * B);
		o.h = sqrt(fmax(0, B * B - o.v * o.v));
		o.bv = -o.v;
		o.tv = (B - o.v) * T / (o.c - T) + B;
	} else {
		o.c = 2 * T;
		o.v = -2 * T + B + 1.5 * T * T / B;
		o.h = sqrt(fmax(0, T * T - (o.v - B) * (o.v - B)));
		o.tv = 2 * B - o.v;
		o.bv = -o.v * B / (o.c - B);
	}
	o.w = fmax(fmax(o.c - o.h, B), T);
	return o;
}
