/* fnimage.c - function images: `function W, H { ... }` in place of an
 * image file (height_field, image_map, image_pattern, bump_map), made as
 * POV-Ray 3.7 makes them (its Make_Pattern_Image): a W x H image whose
 * pixel (j, i) is the function at <j / (W-1), i / (H-1), 0>, row 0 first;
 * a float function gives a 16-bit grey image, a pigment function a 16-bit
 * RGBA one (alpha 1 - transmit; filter dropped), each value clipped to
 * 0..1 and rounded to 16 bits in single precision.  Functions that use
 * noise, pattern or pigment functions are evaluated by the tracer through
 * compile_query.function. */
#include <math.h>
#include <string.h>

#include "front/function.h"
#include "front/parse_int.h"

#define FNIMAGE_MAX_PIXELS ((size_t)1 << 26)

/* POV-Ray's IntEncode(x, 65535) then IntDecode: 16 bits, single precision */
static float q16(double x)
{
	float f = (float)x;
	f = f < 0.0f ? 0.0f : f > 1.0f ? 1.0f : f;
	return floorf(f * 65535.0f + 0.5f) / 65535.0f;
}

static int image_side(struct front *F, struct src_loc l, const char *what)
{
	double v = parse_float(F);
	if (!(v + 0.5 >= 2) || v + 0.5 > 65536)
		fail_at(F, l, "the %s of a function image must be 2 to 65535 pixels, not %g", what, v);
	return (int)(v + 0.5);
}

const struct image_data *parse_function_image(struct front *F, struct src_loc l, const struct unsup **u)
{
	struct src_loc sl = tloc(peek(F).t);
	const char *refused = NULL;
	struct image_data *d;
	struct fn_code *f;
	int w, h, i, j, gen;
	bool tracer, pig;
	w = image_side(F, sl, "width");
	optional_comma(F);
	sl = tloc(peek(F).t);
	h = image_side(F, sl, "height");
	if ((size_t)w * (size_t)h > FNIMAGE_MAX_PIXELS)
		fail_at(F, l, "a function image of %d x %d pixels is larger than strahl's limit of %zu pixels", w, h,
			FNIMAGE_MAX_PIXELS);
	if (!tpunct(peek(F), '{'))
		fail_expected(F, peek(F), "'{' after the size of the function image");
	f = parse_function(F, l, true, NULL, &refused);
	if (!f) {
		mark_unsup(F, u, refused, l);
		return NULL;
	}
	if (f->xf || f->spl) /* POV-Ray's error: a vector function makes no image */
		fail_at(F, l, "a function image takes a float or pigment function, not a %s function",
			f->xf ? "transform" : "spline");
	pig = f->pig && !f->pat;
	tracer = f->pig || f->has_pig || f->noise;
	if (tracer && !F->opts->query.function) {
		mark_unsup(F, u, "function image (of a function that needs the tracer)", l);
		return NULL;
	}
	gen = front_noise_gen(F);
	d = sa(F, sizeof *d);
	memset(d, 0, sizeof *d);
	d->width = w;
	d->height = h;
	d->grey = !pig;
	d->deep = true;
	d->has_alpha = pig;
	d->px = sa(F, (size_t)w * (size_t)h * 4 * sizeof *d->px);
	for (i = 0; i < h; i++)
		for (j = 0; j < w; j++) {
			double a[3] = { (double)j / (w - 1), (double)i / (h - 1), 0 }, out[5] = { 0, 0, 0, 0, 0 };
			float *p = d->px + 4 * ((size_t)i * (size_t)w + (size_t)j);
			if (tracer)
				F->opts->query.function(F->opts->query.user, F->scene, f, gen, a, out);
			else
				out[0] = fn_eval(f, a, NULL);
			if (pig) {
				p[0] = q16(out[0]);
				p[1] = q16(out[1]);
				p[2] = q16(out[2]);
				p[3] = q16(1.0 - (float)out[4]);
			} else {
				p[0] = p[1] = p[2] = q16(out[0]);
				p[3] = 1.0f;
			}
		}
	F->st.events++;
	return d;
}
