/* test_eval_rand.c - seed()/rand() give POV-Ray 3.7's exact sequences.
 * The expected digits were printed by povray 3.7.0.10 with #debug. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "front_fixtures.h"

#define THREE(s) "#declare R = seed(" s ");\n" \
	"#debug concat(str(rand(R),0,10),\" \",str(rand(R),0,10),\" \",str(rand(R),0,10),\"\\n\")\nsphere{0,1}\n"

static void rand__seed_0__matches_povray(void **state)
{
	(void)state;
	assert_true(fx_debug_is(THREE("0"), "0.0000028743 0.4665636845 0.2490702288\n"));
}

static void rand__seed_7__matches_povray(void **state)
{
	(void)state;
	assert_true(fx_debug_is(THREE("7"), "0.9539328806 0.6104662804 0.1668521357\n"));
}

static void rand__seed_minus_1__matches_povray(void **state)
{
	(void)state;
	assert_true(fx_debug_is(THREE("-1"), "0.5780128736 0.4460061708 0.8322442423\n"));
}

static void rand__seed_12345__is_seed_0_shifted_by_one(void **state)
{
	(void)state;
	assert_true(fx_debug_is(THREE("12345"), "0.4665636845 0.2490702288 0.9658760421\n"));
}

static void rand__fractional_seed__is_truncated(void **state)
{
	(void)state;
	assert_true(fx_debug_is(THREE("7.9"), "0.9539328806 0.6104662804 0.1668521357\n"));
}

static void rand__two_streams_with_one_seed__are_independent(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#declare A = seed(7); #declare B = seed(7);\n"
				"#debug concat(str(A,0,0), str(B,0,0), \" \", str(rand(A),0,6), \" \", str(rand(B),0,6))\n"
				"sphere{0,1}",
				"01 0.953933 0.953933"));
}

static void rand__unknown_stream__is_an_error(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "#declare A = rand(3);\nsphere{0,1}\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "t.scene:1:14: error: rand(3)"));
	fx_release(&x);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(rand__seed_0__matches_povray),
		cmocka_unit_test(rand__seed_7__matches_povray),
		cmocka_unit_test(rand__seed_minus_1__matches_povray),
		cmocka_unit_test(rand__seed_12345__is_seed_0_shifted_by_one),
		cmocka_unit_test(rand__fractional_seed__is_truncated),
		cmocka_unit_test(rand__two_streams_with_one_seed__are_independent),
		cmocka_unit_test(rand__unknown_stream__is_an_error),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
