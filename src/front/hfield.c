/* hfield.c - height_field { FILE water_level W smooth ... }: the grid of
 * heights POV-Ray 3.7 makes of an image (its image_height_at rule), the
 * water level and the smooth vertex normals (strahl/types.h struct
 * hfield_data; render/hfield.c traces it). */
#include <math.h>
#include <string.h>

#include "front/image.h"
#include "front/parse_int.h"

/* one grid point's height, 0..65535, from the file's values as POV-Ray
 * reads them (single precision where it uses it) */
static uint16_t height_at(const struct image_data *d, int x, int y)
{
	size_t at = (size_t)y * (size_t)d->width + (size_t)x;
	const float *p = d->px + 4 * at;
	if (d->index)
		return (uint16_t)(d->index[at] * 256);
	if (d->grey) {
		float v = p[0] * 65535.0f;
		return (uint16_t)(v < 0 ? 0 : v > 65535 ? 65535 : v);
	}
	double v;
	if (d->deep)
		v = (0.297 * p[0] + 0.589 * p[1] + 0.114 * p[2]) * 65535.0f;
	else
		v = ((double)p[0] * 256.0 + (double)p[1]) * 255.0;
	return (uint16_t)(v < 0 ? 0 : v > 65535 ? 65535 : v);
}

/* POV-Ray's smoothing: at each grid point the mean of the unit normals of
 * the four triangles around it that lie on the grid (heights unscaled),
 * each turned upwards */
static int add_normal(const struct hfield_data *f, int x0, int z0, int x1, int z1, int x2, int z2,
		      vec3 *N)
{
	int mx = f->w - 1, mz = f->h - 1;
	if (x0 < 0 || z0 < 0 || x1 < 0 || z1 < 0 || x2 < 0 || z2 < 0 || x0 > mx || z0 > mz ||
	    x1 > mx || z1 > mz || x2 > mx || z2 > mz)
		return 0;
	vec3 v0 = v3(x0, f->y[(size_t)z0 * f->w + x0], z0);
	vec3 v1 = v3(x1, f->y[(size_t)z1 * f->w + x1], z1);
	vec3 v2 = v3(x2, f->y[(size_t)z2 * f->w + x2], z2);
	vec3 n = v3_cross(v3_sub(v2, v0), v3_sub(v1, v0));
	double l = v3_len(n);
	n = fabs(l) > EPS ? v3_scale(n, 1.0 / l) : v3(0, 1, 0);
	if (n.y < 0)
		n = v3_neg(n);
	*N = v3_add(*N, n);
	return 1;
}

static void smooth_normals(struct front *F, struct hfield_data *f)
{
	f->normals = sa(F, (size_t)f->w * (size_t)f->h * 3 * sizeof(float));
	for (int z = 0; z < f->h; z++)
		for (int x = 0; x < f->w; x++) {
			vec3 N = v3(0, 0, 0);
			add_normal(f, x, z, x + 1, z, x, z + 1, &N);
			add_normal(f, x, z, x, z + 1, x - 1, z, &N);
			add_normal(f, x, z, x - 1, z, x, z - 1, &N);
			add_normal(f, x, z, x, z - 1, x + 1, z, &N);
			double l = v3_len(N);
			N = fabs(l) > EPS ? v3_scale(N, 1.0 / l) : v3(0, 1, 0);
			/* POV-Ray keeps them as shorts */
			float *q = f->normals + 3 * ((size_t)z * f->w + x);
			q[0] = (float)(short)(32767 * N.x);
			q[1] = (float)(short)(32767 * N.y);
			q[2] = (float)(short)(32767 * N.z);
		}
}

/* a refused height_field: its tokens up to (not through) its '}' */
static void skip_body(struct front *F)
{
	int depth = 0;
	for (;;) {
		struct tv t = next(F);
		if (t.t->kind == TK_EOF)
			fail_expected(F, t, "'}'");
		if (tpunct(t, '{') || tpunct(t, '[')) {
			depth++;
		} else if (depth == 0 && tpunct(t, '}')) {
			unget(F, t);
			return;
		} else if (tpunct(t, '}') || tpunct(t, ']')) {
			depth--;
		}
	}
}

void parse_height_field(struct front *F, struct scene_object *o, const struct unsup **u)
{
	struct src_loc l = tloc(peek(F).t);
	const struct image_data *d = parse_image_file(F, false, u);
	if (!d) {
		o->u.hfield = NULL;
		skip_body(F);
		return;
	}
	if (d->width < 2 || d->height < 2)
		fail_at(F, l, "a height_field image needs at least 2 x 2 pixels, found %d x %d", d->width,
			d->height);
	struct hfield_data *f = sa(F, sizeof *f);
	memset(f, 0, sizeof *f);
	f->w = d->width;
	f->h = d->height;
	f->y = sa(F, (size_t)f->w * (size_t)f->h * sizeof *f->y);
	f->min_y = 65535;
	f->max_y = 0;
	/* grid row z is the image's row h-1-z (the image's top row is at z = 1) */
	for (int z = 0; z < f->h; z++)
		for (int x = 0; x < f->w; x++) {
			uint16_t v = height_at(d, x, f->h - 1 - z);
			f->y[(size_t)z * f->w + x] = v;
			if (v < f->min_y)
				f->min_y = v;
			if (v > f->max_y)
				f->max_y = v;
		}
	for (;;) {
		struct tv t = peek(F);
		if (tkw(t) == KW_water_level) {
			next(F);
			f->water = 65536.0 * parse_float(F);
		} else if (tkw(t) == KW_smooth) {
			next(F);
			f->smooth = true;
		} else if (tkw(t) == KW_hierarchy) {
			/* only how POV-Ray bounds its blocks: no effect on the picture */
			next(F);
			if (is_num_start(peek(F)))
				(void)parse_float(F);
		} else {
			break;
		}
	}
	if (f->smooth)
		smooth_normals(F, f);
	o->u.hfield = f;
}
