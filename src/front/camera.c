/* camera.c - the camera: the item functions of camera { } that the
 * statement grammar (grammar/scene.y) calls, and its checks. */

#include "front/parse_int.h"

void item_camera_begin(struct front *F)
{
	struct camera *c = sa(F, sizeof *c);
	*c = F->lang.cam_default;
	c->loc = F->it.camloc;
	F->it.cam = c;
	F->it.cam_id = false;
}

void item_camera_id(struct front *F, struct tv id)
{
	*F->it.cam = *(const struct camera *)id.val->p;
	F->it.cam_id = true;
}

void item_camera_id_xform(struct front *F, int xi)
{
	struct xform x = *xs_pop(F, xi);
	struct camera *c = F->it.cam;
	c->location = xform_point(&x, c->location);
	c->direction = xform_dir(&x, c->direction);
	c->up = xform_dir(&x, c->up);
	c->right = xform_dir(&x, c->right);
}

void item_camera_type(struct front *F, struct tv kw)
{
	struct camera *c = F->it.cam;
	switch (tkw(kw)) {
	case KW_perspective: c->kind = CAM_PERSPECTIVE; break;
	case KW_orthographic: c->kind = CAM_ORTHOGRAPHIC; break;
	case KW_fisheye: c->kind = CAM_FISHEYE; break;
	case KW_ultra_wide_angle: c->kind = CAM_ULTRA_WIDE_ANGLE; break;
	case KW_omnimax: c->kind = CAM_OMNIMAX; break;
	case KW_panoramic: c->kind = CAM_PANORAMIC; break;
	case KW_spherical:
		c->kind = CAM_SPHERICAL;
		c->angle = 360; /* POV-Ray's defaults: all around, half up and down */
		c->v_angle = 180;
		break;
	default: /* mesh_camera */
		c->kind = CAM_MESH;
		parse_mesh_camera(F, c, tloc(kw.t));
		break;
	}
}

void item_camera_cylinder(struct front *F, double d, struct src_loc l)
{
	if (!(d >= 1 && d < 5))
		fail_at(F, l, "cylinder camera type must be 1, 2, 3 or 4, found %g", d);
	F->it.cam->kind = (enum camera_kind)(CAM_CYLINDER1 + ((int)d - 1));
}

void item_camera_xform(struct front *F, int xi)
{
	struct xform x = *xs_pop(F, xi);
	xform_compose(&F->it.cam->trans, &F->it.cam->trans, &x);
}

void item_camera_vec(struct front *F, struct tv kw, vec3 v)
{
	struct camera *c = F->it.cam;
	switch (tkw(kw)) {
	case KW_location: c->location = v; break;
	case KW_look_at: c->look_at = v; c->has_look_at = true; break;
	case KW_right: c->right = v; c->has_right = true; break;
	case KW_up: c->up = v; c->has_up = true; break;
	case KW_direction: c->direction = v; break;
	case KW_sky: c->sky = v; break;
	default: c->focal_point = v; c->has_focal_point = true; break; /* focal_point */
	}
}

/* 'angle' without a value: an orthographic camera's "as perspective" */
void item_camera_no_angle(struct front *F, struct tv kw)
{
	(void)kw;
	if (F->it.cam->kind != CAM_ORTHOGRAPHIC)
		fail_expected(F, F->it.last, "a numeric expression");
	F->it.cam->has_angle = true;
	F->it.cam->angle = 0;
}

void item_camera_angle(struct front *F, struct tv kw, double a)
{
	struct camera *c = F->it.cam;
	if (a < 0)
		fail_at(F, tloc(kw.t), "the camera angle must be 0 or more, found %g", a);
	c->angle = a;
	c->has_angle = true;
	if (c->kind == CAM_SPHERICAL)
		c->v_angle = a * 0.5; /* angle H [, V]: V is half of H unless given */
}

void item_camera_v_angle(struct front *F, struct tv kw, double a, struct src_loc l)
{
	if (F->it.cam->kind != CAM_SPHERICAL)
		fail_at(F, l, "a second 'angle' value is read only for a spherical camera");
	if (a < 0)
		fail_at(F, tloc(kw.t), "the vertical camera angle must be 0 or more, found %g", a);
	F->it.cam->v_angle = a;
}

void item_camera_aperture(struct front *F, struct tv kw, double a)
{
	F->it.cam->aperture = a;
	F->it.camblur = tloc(kw.t);
}

/* blur_samples N or blur_samples MIN, MAX (MAX 0: as N), as POV-Ray reads them */
void item_camera_blur(struct front *F, struct tv kw, double a, double b, bool two)
{
	struct camera *c = F->it.cam;
	int mn = (int)fmax(fmin(a, 1e9), -1), mx = (int)fmax(fmin(b, 1e9), -1);
	if (!(a > 0) || mn <= 0)
		fail_at(F, tloc(kw.t), "blur_samples must be 1 or more, found %g", a);
	if (!two || mx == 0) {
		c->blur_samples = mn;
		c->blur_min = 0;
	} else if (mn > mx) {
		fail_at(F, tloc(kw.t), "the blur_samples minimum (%d) is larger than the maximum (%d)", mn, mx);
	} else {
		c->blur_min = mn;
		c->blur_samples = mx;
	}
}

/* confidence C (0 < C < 1) and variance V (0 <= V <= 1): else the default,
 * with a warning, as in POV-Ray */
void item_camera_flt(struct front *F, struct tv kw, double v)
{
	struct camera *c = F->it.cam;
	if (tkw(kw) == KW_confidence) {
		if (v > 0 && v < 1)
			c->confidence = v;
		else
			warn_at(F, tloc(kw.t), "confidence must be between 0 and 1, found %g: the default 0.9 is used", v);
	} else {
		if (v >= 0 && v <= 1)
			c->variance = v;
		else
			warn_at(F, tloc(kw.t), "variance must be between 0 and 1, found %g: the default 1/10000 is used", v);
	}
}

void item_camera_late_type(struct front *F, struct tv kw)
{
	fail_at(F, tloc(kw.t), "the camera type must be the first item in 'camera'");
}

void item_camera_body(struct front *F, struct tv kw)
{
	if (tkw(kw) == KW_normal) {
		/* normal { }: a second one changes the first, as in POV-Ray */
		const struct unsup *u = NULL;
		struct camera *c = F->it.cam;
		expect(F, '{', "after 'normal'");
		c->normal = parse_normal_body(F, c->normal, &u, tloc(kw.t));
		if (u)
			fail_at(F, u->loc, "'%s' is not supported by strahl (in a camera's normal)", u->what);
		return;
	}
	fail_expected(F, kw, "a camera item or '}'");
}

static struct camera *camera_end(struct front *F)
{
	const char *why;
	const struct camera *c = F->it.cam;
	if (!F->it.cam_id && !scene_camera_finish(F->it.cam, &why))
		fail_at(F, F->it.cam->loc, "%s", why);
	if (c->aperture != 0 && c->blur_samples > 0 && c->kind != CAM_PERSPECTIVE)
		fail_at(F, F->it.camblur, "focal blur is supported by strahl for the perspective camera only");
	return F->it.cam;
}

void item_camera_value(struct front *F)
{
	F->it.camres = camera_end(F);
}

/* camera { ... } after its '{' (the statement grammar reads it) */
struct camera *parse_camera_body(struct front *F, struct src_loc l)
{
	struct camera *saved = F->it.cam, *c;
	bool saved_id = F->it.cam_id;
	struct src_loc saved_loc = F->it.camloc;
	F->it.camloc = l;
	scene_parse(F, SC_START_CAMERA);
	c = F->it.camres;
	F->it.cam = saved;
	F->it.cam_id = saved_id;
	F->it.camloc = saved_loc;
	return c;
}

void item_camera(struct front *F, struct tv kw)
{
	struct src_loc l = tloc(kw.t);
	struct camera *c = parse_camera_body(F, l);
	if (F->lang.camera_seen)
		warn_at(F, l, "more than one camera in the scene: the last one is used");
	F->lang.camera_seen = true;
	F->scene->camera = *c;
	F->scene->has_camera = true;
}
