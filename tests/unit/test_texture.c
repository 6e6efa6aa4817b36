/* test_texture.c - patterned textures (render/texture.h): which plain
 * textures a point blends and their weights, as POV-Ray's blend map search
 * and average give them. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "render/texture.h"

/* a gradient x pattern without transform or turbulence: its value at x is
 * frac(x) */
static struct rpig gradient_x(void)
{
	struct rpig p;
	memset(&p, 0, sizeof p);
	p.kind = PAT_GRADIENT;
	p.vector = v3(1, 0, 0);
	p.frequency = 1;
	p.wave = WAVE_RAMP;
	return p;
}

static struct rtex plain(void)
{
	struct rtex t;
	memset(&t, 0, sizeof t);
	t.n = 1;
	t.layers = &t.one;
	return t;
}

/* the pattern parts live as long as the test: one slot per call */
static struct rtex_pattern pats[8];
static size_t npats;

static struct rtex patterned(const struct rpig *pat, const struct rtmap *m, size_t n)
{
	struct rtex t;
	struct rtex_pattern *tp = &pats[npats++ % 8];
	memset(&t, 0, sizeof t);
	memset(tp, 0, sizeof *tp);
	t.layers = &t.one;
	tp->pig = pat;
	tp->map = m;
	tp->nmap = n;
	t.pat = tp;
	return t;
}

static void texture_map__between_and_beyond_entries__povray_weights(void **st)
{
	(void)st;
	struct rpig g = gradient_x();
	struct rtex a = plain(), b = plain();
	struct rtmap m[] = { { 0.2, &a }, { 0.6, &b } };
	struct rtex t = patterned(&g, m, 2);
	struct tex_leaf lv[TEX_MAX_LEAVES];
	/* before the first entry: the first alone */
	size_t n = tex_leaves(&t, v3(0.1, 0, 0), NULL, lv);
	assert_int_equal(n, 1);
	assert_ptr_equal(lv[0].tx, &a);
	assert_true(lv[0].w == 1);
	/* between: both, by distance (0.5 to 0.25 of the way: 3/4 of a) */
	n = tex_leaves(&t, v3(0.3, 0, 0), NULL, lv);
	assert_int_equal(n, 2);
	assert_ptr_equal(lv[0].tx, &b);
	assert_ptr_equal(lv[1].tx, &a);
	assert_true(fabs(lv[0].w - 0.25) < 1e-12 && fabs(lv[1].w - 0.75) < 1e-12);
	/* at an entry's value: that entry alone; past the last: the last */
	n = tex_leaves(&t, v3(0.6, 0, 0), NULL, lv);
	assert_int_equal(n, 1);
	assert_ptr_equal(lv[0].tx, &b);
	n = tex_leaves(&t, v3(0.9, 0, 0), NULL, lv);
	assert_int_equal(n, 1);
	assert_ptr_equal(lv[0].tx, &b);
	/* a plain texture is its own leaf, at the point given */
	n = tex_leaves(&a, v3(1, 2, 3), NULL, lv);
	assert_int_equal(n, 1);
	assert_ptr_equal(lv[0].tx, &a);
	assert_true(lv[0].w == 1 && lv[0].Q.y == 2);
}

static void average__weights__normalised_and_nested_maps_multiply(void **st)
{
	(void)st;
	struct rpig avg;
	memset(&avg, 0, sizeof avg);
	avg.kind = PAT_AVERAGE;
	struct rpig g = gradient_x();
	struct rtex a = plain(), b = plain(), c = plain();
	struct rtmap inner[] = { { 0, &b }, { 1, &c } };
	struct rtex in = patterned(&g, inner, 2);
	struct rtmap m[] = { { 3, &a }, { 1, &in } };
	struct rtex t = patterned(&avg, m, 2);
	struct tex_leaf lv[TEX_MAX_LEAVES];
	size_t n = tex_leaves(&t, v3(0.5, 0, 0), NULL, lv);
	assert_int_equal(n, 3);
	assert_ptr_equal(lv[0].tx, &a);
	assert_true(fabs(lv[0].w - 0.75) < 1e-12);
	/* the inner gradient at 0.5: half of b, half of c, of the quarter */
	assert_ptr_equal(lv[1].tx, &c);
	assert_ptr_equal(lv[2].tx, &b);
	assert_true(fabs(lv[1].w - 0.125) < 1e-12 && fabs(lv[2].w - 0.125) < 1e-12);
	/* weights summing to 0: nothing (no division by zero) */
	struct rtmap z[] = { { 0, &a }, { 0, &b } };
	struct rtex tz = patterned(&avg, z, 2);
	assert_int_equal(tex_leaves(&tz, v3(0, 0, 0), NULL, lv), 0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(texture_map__between_and_beyond_entries__povray_weights),
		cmocka_unit_test(average__weights__normalised_and_nested_maps_multiply),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
