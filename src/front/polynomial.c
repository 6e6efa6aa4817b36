/* polynomial.c - POV-Ray 3.7's polynomial { ORDER, xyz(i, j, k): VALUE ...
 * [sturm] }: a poly written by its terms (a later term with the same
 * powers replaces the earlier one, as in POV-Ray), stored as the poly
 * of that order (strahl/scene.h; render/poly.h has the term order). */
#include <math.h>
#include <string.h>

#include "front/parse_int.h"

/* the place of x^i y^j z^k among the terms of a poly of order n: i from n
 * down to 0, then j from n - i down to 0, then k from n - i - j down */
static int term_index(int n, int i, int j, int k)
{
	int idx = 0;
	for (int a = n; a > i; a--)
		idx += (n - a + 1) * (n - a + 2) / 2;
	for (int b = n - i; b > j; b--)
		idx += n - i - b + 1;
	return idx + (n - i - j - k);
}

static int power(struct front *F)
{
	struct src_loc l = tloc(peek(F).t);
	double d = parse_float(F);
	if (!(d >= 0) || d != floor(d) || d > 64)
		fail_at(F, l, "a power of xyz() must be a whole number from 0, found %g", d);
	return (int)d;
}

void parse_polynomial(struct front *F, struct scene_object *o, struct src_loc l, const struct unsup **u)
{
	struct src_loc ol = tloc(peek(F).t);
	double d = parse_float(F);
	if (d != floor(d) || d < 2 || d > 35)
		fail_at(F, ol, "polynomial order must be an integer from 2 to 35, found %g", d);
	int order = (int)d;
	optional_comma(F);
	if (order > 4) /* an error only where the object is used */
		mark_unsup(F, u, "polynomial of order 5 or more", ol);
	int n = (order + 1) * (order + 2) * (order + 3) / 6;
	double *c = sa(F, (size_t)n * sizeof *c);
	memset(c, 0, (size_t)n * sizeof *c);
	while (accept_kw(F, KW_xyz)) {
		struct src_loc tl = tloc(peek(F).t);
		expect(F, '(', "after 'xyz'");
		int i = power(F);
		optional_comma(F);
		int j = power(F);
		optional_comma(F);
		int k = power(F);
		expect(F, ')', "after the powers of 'xyz'");
		expect(F, ':', "after 'xyz(...)'");
		double v = parse_float(F);
		optional_comma(F);
		if (i + j + k > order)
			fail_at(F, tl, "the term xyz(%d, %d, %d) has a degree above the polynomial's order %d",
				i, j, k, order);
		if (order <= 4)
			c[term_index(order, i, j, k)] = v;
	}
	int z = 0;
	while (z < n && c[z] == 0)
		z++;
	if (z == n && order <= 4)
		fail_at(F, l, "every coefficient of this polynomial is zero");
	o->u.poly.order = order <= 4 ? order : 4;
	o->u.poly.coef = c;
	o->u.poly.sturm = accept_kw(F, KW_sturm);
}
