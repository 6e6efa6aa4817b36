/* test_expr.c - the bison expression grammar (grammar/expr.y), its
 * trees and the expression cache of loop and macro bodies, through
 * strahl_compile and #debug output.  Where a result is POV-Ray's, it was
 * checked with povray 3.7.0.10 (SDL_SUBSET 2). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "front_fixtures.h"

#define OBJ "\nsphere { 0, 1 }\n"

static void levels__sum_stops_at_a_comparison_full_takes_it(void **state)
{
	(void)state;
	/* (1<2<3) = 1, (3>2>1) = 0: left associative, 0/1 results */
	assert_true(fx_debug_is("#debug str((1<2<3), 0, 0) #debug str((3>2>1), 0, 0)" OBJ, "10"));
	/* & and | at one level, left to right */
	assert_true(fx_debug_is("#debug str((1 | 0 & 0), 0, 0) #debug str((0 & 0 | 1), 0, 0)" OBJ, "01"));
	/* ?: is right associative and evaluates both branches */
	assert_true(fx_debug_is("#debug str((0 ? 1 : 0 ? 2 : 3), 0, 0)" OBJ, "3"));
}

static void minus_gotcha__juxtaposed_values_subtract(void **state)
{
	struct fx_run x;
	(void)state;
	/* <1 -1 0> has two components: 1-1 and 0 */
	assert_true(fx_debug_is("#declare V = <1 -1 0>;\n#debug vstr(2, V, \",\", 0, 0)" OBJ, "0,0"));
	/* commas between components are optional */
	assert_true(fx_debug_is("#declare V = <1 2 3>;\n#debug vstr(3, V, \",\", 0, 0)" OBJ, "1,2,3"));
	/* a comma after the fifth component is an error at that comma */
	fx_compile(&x, "#declare V = <1,2,3,4,5,>;" OBJ);
	assert_false(x.ok);
	assert_true(fx_contains(&x, "t.scene:1:24: error: expected '>' after the fifth vector component"));
	fx_release(&x);
}

static void long_sum__is_evaluated_without_deep_recursion(void **state)
{
	/* 200000 terms: a flat chain, not a 200000-deep tree */
	size_t n = 200000, i, k = 0;
	char *text = malloc(n * 2 + 64);
	(void)state;
	assert_non_null(text);
	k += (size_t)sprintf(text, "#declare A = 0");
	for (i = 0; i < n; i++) {
		text[k++] = '+';
		text[k++] = '1';
	}
	k += (size_t)sprintf(text + k, ";\n#debug str(A, 0, 0)" OBJ);
	assert_true(fx_debug_is(text, "200000"));
	free(text);
}

static void syntax_error__names_what_was_expected(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "#declare A = 2 * ;" OBJ);
	assert_false(x.ok);
	assert_true(fx_contains(&x, "t.scene:1:18: error: expected a numeric expression, found ';'"));
	fx_release(&x);
	fx_compile(&x, "#declare A = max(1, 2;" OBJ);
	assert_false(x.ok);
	assert_true(fx_contains(&x, "t.scene:1:22: error: expected"));
	assert_true(fx_contains(&x, "')'"));
	fx_release(&x);
}

static void cache__identifier_changing_type_in_a_loop__is_parsed_again(void **state)
{
	(void)state;
	/* the same tokens "A + 1" see a float, then a vector */
	assert_true(fx_debug_is("#declare A = 1;\n#declare I = 0;\n#while (I < 2)\n"
				"  #declare B = A + 1;\n  #debug vstr(3, B, \",\", 0, 0) #debug \" \"\n"
				"  #declare A = <1, 2, 3>;\n  #declare I = I + 1;\n#end" OBJ,
				"2,0,0 2,3,4 "));
}

static void cache__values_are_read_on_every_pass(void **state)
{
	(void)state;
	/* rand() advances on every pass, and the counter is read each time */
	assert_true(fx_debug_is("#declare S = seed(3);\n#declare I = 0;\n#declare T = 0;\n"
				"#while (I < 4)\n  #declare T = T + I * 10;\n  #declare I = I + 1;\n#end\n"
				"#debug str(T, 0, 0)" OBJ, "60"));
	assert_true(fx_debug_is("#macro Twice(X) (X * 2) #end\n#declare I = 0;\n#while (I < 3)\n"
				"  #debug str(Twice(I), 0, 0)\n  #declare I = I + 1;\n#end" OBJ, "024"));
}

static void cache__directive_inside_an_expression__is_not_cached(void **state)
{
	(void)state;
	/* the #if picks a different value on each pass: never reused */
	assert_true(fx_debug_is("#declare I = 0;\n#while (I < 3)\n"
				"  #declare V = (10 + #if (I = 1) 5 #else 0 #end);\n"
				"  #debug str(V, 0, 0) #debug \" \"\n  #declare I = I + 1;\n#end" OBJ,
				"10 15 10 "));
}

static void array_without_initialiser__is_bound_before_the_next_directive(void **state)
{
	(void)state;
	/* no ';' after array[2]: the #declare that follows uses it */
	assert_true(fx_debug_is("#declare A = array[2]\n#declare A[0] = 5;\n#debug str(A[0], 0, 0)" OBJ, "5"));
}

static void for_loop__limit__counts_every_pass(void **state)
{
	struct compile_opts o;
	struct fx_run x;
	(void)state;
	compile_opts_default(&o);
	o.limits.max_loop_iterations = 5;
	fx_compile_opts(&x, &o, "#for (I, 1, 5) #end" OBJ);
	assert_true(x.ok);
	fx_release(&x);
	fx_compile_opts(&x, &o, "#for (I, 1, 6) #end" OBJ);
	assert_false(x.ok);
	assert_true(fx_contains(&x, "#for loop exceeded 5 iterations"));
	fx_release(&x);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(levels__sum_stops_at_a_comparison_full_takes_it),
		cmocka_unit_test(minus_gotcha__juxtaposed_values_subtract),
		cmocka_unit_test(long_sum__is_evaluated_without_deep_recursion),
		cmocka_unit_test(syntax_error__names_what_was_expected),
		cmocka_unit_test(cache__identifier_changing_type_in_a_loop__is_parsed_again),
		cmocka_unit_test(cache__values_are_read_on_every_pass),
		cmocka_unit_test(cache__directive_inside_an_expression__is_not_cached),
		cmocka_unit_test(array_without_initialiser__is_bound_before_the_next_directive),
		cmocka_unit_test(for_loop__limit__counts_every_pass),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
