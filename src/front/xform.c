/* xform.c - transformations: translate, rotate, scale, matrix, transform { }
 * (item functions and helpers). */
#include <float.h>
#include <math.h>
#include <string.h>

#include "front/parse_int.h"

/* ---- transforms ------------------------------------------------------------ */

/* a then x, as a fresh transform (never changes a shared one) */
static bool xf_finite(const struct xform *x)
{
	int i, j;
	for (i = 0; i < 4; i++)
		for (j = 0; j < 3; j++)
			if (!isfinite(x->m[i][j]) || !isfinite(x->inv[i][j]))
				return false;
	return true;
}

struct xform *xf_then(struct front *F, const struct xform *a, const struct xform *x)
{
	struct xform *r = sa(F, sizeof *r);
	if (a)
		xform_compose(r, a, x);
	else
		*r = *x;
	if (!xf_finite(r))
		fail_at(F, F->it.xf_loc, "the transformations together overflow: the result is not a finite number");
	return r;
}

vec3 scale_vector(struct front *F, struct src_loc l)
{
	vec3 v = parse_vector(F);
	if (v.x == 0 || v.y == 0 || v.z == 0) {
		warn_at(F, l, "scale by 0 (in%s%s%s) changed to 1", v.x == 0 ? " x" : "", v.y == 0 ? " y" : "",
			v.z == 0 ? " z" : "");
		if (v.x == 0) v.x = 1;
		if (v.y == 0) v.y = 1;
		if (v.z == 0) v.z = 1;
	}
	return v;
}

static void parse_matrix(struct front *F, struct xform *x, struct src_loc l)
{
	double m[12];
	int i;
	expect(F, '<', "to start the 12 matrix values");
	for (i = 0; i < 12; i++) {
		m[i] = parse_float(F);
		if (i < 11)
			optional_comma(F);
	}
	expect(F, '>', "after the 12th matrix value");
	/* POV-Ray replaces a zero column of the linear part by a unit scale,
	 * testing against an absolute 1e-10, which also hits every column of
	 * a matrix that is simply small (scale 1e-12).  Zero here is relative
	 * to the matrix's largest linear entry: below the rounding of the
	 * other columns, it cannot be told from 0.  The translation row plays
	 * no part in singularity. */
	{
		double big = 0, col[3];
		for (i = 0; i < 3; i++) {
			col[i] = fmax(fabs(m[i]), fmax(fabs(m[3 + i]), fabs(m[6 + i])));
			big = fmax(big, col[i]);
		}
		for (i = 0; i < 3; i++) {
			if (col[i] == 0) {
				warn_at(F, l, "matrix column %d is zero: scale by 0 changed to 1", i);
				m[i * 4] = 1;
			} else if (col[i] <= 8 * DBL_EPSILON * big) {
				warn_at(F, l, "matrix column %d is %.3g times the matrix's largest entry, "
					"zero to rounding: scale changed to 1", i, col[i] / big);
				m[i * 4] = 1;
			}
		}
	}
	if (!xform_matrix(x, m))
		fail_at(F, l, "singular matrix");
}

/* a transformation item starting at t (a keyword already read) */
bool parse_transform_item(struct front *F, struct tv t, struct xform *out)
{
	switch (tkw(t)) {
	case KW_translate: case KW_rotate: case KW_scale: case KW_matrix: case KW_transform:
		break;
	default:
		return false;
	}
	unget(F, t);
	scene_parse(F, SC_START_XF);
	*out = F->it.xf;
	return true;
}

/* ---- the transformation items of the statement grammar ---- */

static void xf_done(struct front *F, const struct xform *x, struct src_loc l)
{
	F->it.xf_loc = l;
	/* e.g. scale 1e-310: finite, but its inverse is not */
	if (!xf_finite(x))
		fail_at(F, l, "the transformation or its inverse is not a finite number");
}

static int xs_push(struct front *F)
{
	F->it.xs = it_grow(F, F->it.xs, F->it.nxs, &F->it.capxs, sizeof *F->it.xs);
	F->it.xs[F->it.nxs].inverse = false;
	F->it.xs[F->it.nxs].kw = KW_transform;
	return F->it.nxs++;
}

/* the transformation xi, taken off the stack (valid until the next push) */
struct xform *xs_pop(struct front *F, int xi)
{
	if (xi != F->it.nxs - 1)
		fail_at(F, F->it.xf_loc, "internal error: transformations taken out of order");
	F->it.nxs--;
	return &F->it.xs[xi].x;
}

static int xs_done(struct front *F, int xi, struct src_loc l)
{
	xf_done(F, &F->it.xs[xi].x, l);
	return xi;
}

int item_translate(struct front *F, vec3 v, struct src_loc l)
{
	int xi = xs_push(F);
	F->it.xs[xi].kw = KW_translate;
	xform_translate(&F->it.xs[xi].x, v);
	return xs_done(F, xi, l);
}

int item_rotate(struct front *F, vec3 v, struct src_loc l)
{
	int xi = xs_push(F);
	F->it.xs[xi].kw = KW_rotate;
	xform_rotate(&F->it.xs[xi].x, v);
	return xs_done(F, xi, l);
}

int item_scale(struct front *F, vec3 v, struct src_loc l)
{
	int xi = xs_push(F);
	F->it.xs[xi].kw = KW_scale;
	xform_scale(&F->it.xs[xi].x, v);
	return xs_done(F, xi, l);
}

int item_matrix(struct front *F, struct src_loc l)
{
	struct xform m;
	int xi;
	parse_matrix(F, &m, l);
	xi = xs_push(F);
	F->it.xs[xi].x = m;
	return xs_done(F, xi, l);
}

int item_xf_id(struct front *F, struct tv id, struct src_loc l)
{
	int xi = xs_push(F);
	F->it.xs[xi].x = *(const struct xform *)id.val->p;
	return xs_done(F, xi, l);
}

int item_xf_list(struct front *F)
{
	int xi = xs_push(F);
	xform_identity(&F->it.xs[xi].x);
	return xi;
}

void item_xf_add(struct front *F, int list, int xi)
{
	struct xform x = *xs_pop(F, xi);
	xform_compose(&F->it.xs[list].x, &F->it.xs[list].x, &x);
}

void item_xf_inverse(struct front *F, int list)
{
	F->it.xs[list].inverse = true;
}

int item_xf_block(struct front *F, int list, struct src_loc l)
{
	struct item_xf *b = &F->it.xs[list];
	if (b->inverse)
		xform_invert(&b->x);
	b->inverse = false;
	return xs_done(F, list, l);
}

void item_xf_result(struct front *F, int xi)
{
	F->it.xf = *xs_pop(F, xi);
}
