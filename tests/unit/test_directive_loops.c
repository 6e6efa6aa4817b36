/* test_directive_loops.c - the iterations of all loops of one compilation
 * together are bounded (limits.max_total_iterations), so nested loops each
 * under the per-loop limit cannot multiply (issue #8). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "front_fixtures.h"

/* Compiles text under the given limits; the diagnostics land in msg. */
static bool compile_loops(const char *text, long per_loop, long total, char *msg, size_t cap)
{
	struct compile_opts co;
	struct fx_run x;
	bool ok;
	compile_opts_default(&co);
	co.quiet = true;
	co.limits.max_loop_iterations = per_loop;
	co.limits.max_total_iterations = total;
	fx_compile_opts(&x, &co, text);
	ok = x.ok;
	snprintf(msg, cap, "%s", x.out ? x.out : "");
	fx_release(&x);
	return ok;
}

#define NESTED(n) "#declare K = 0;\n#for (I, 1, " n ")\n  #for (J, 1, " n ")\n    #declare K = K + 1;\n  #end\n#end\nsphere { 0, 1 }\n"

static void total_budget__default__is_ten_times_the_per_loop_limit(void **state)
{
	char msg[4096];
	(void)state;
	/* 40 x 40: each loop under 100, 40*39 + 39 = 1599 passes over 1000 */
	assert_false(compile_loops(NESTED("40"), 100, 0, msg, sizeof msg));
	assert_non_null(strstr(msg, "t.scene:3:3: error: #for loop: the loops of this scene exceeded 1000 "
				    "iterations in total (raise it with --max-total-iterations)"));
	/* 30 x 30: 30*29 + 29 = 899 passes */
	assert_true(compile_loops(NESTED("30"), 100, 0, msg, sizeof msg));
	assert_string_equal(msg, "");
}

static void total_budget__explicit__replaces_the_default(void **state)
{
	char msg[4096];
	(void)state;
	assert_true(compile_loops(NESTED("40"), 100, 2000, msg, sizeof msg));
	assert_false(compile_loops(NESTED("30"), 100, 500, msg, sizeof msg));
	assert_non_null(strstr(msg, "exceeded 500 iterations in total"));
}

static void total_budget__exceeded__stops_with_one_error(void **state)
{
	char msg[8192];
	const char *p;
	int n = 0;
	(void)state;
	/* the budget is spent for the loops that follow too: one error, not
	 * one per remaining loop */
	assert_false(compile_loops("#for (I, 1, 50) #end\n#for (I, 1, 50) #end\n#for (I, 1, 50) #end\n"
				   "sphere { 0, 1 }\n", 100, 60, msg, sizeof msg));
	for (p = msg; (p = strstr(p, "error:")) != NULL; p++)
		n++;
	assert_int_equal(n, 1);
	assert_non_null(strstr(msg, "t.scene:2:1: error: #for loop"));
}

static void total_budget__while_loops__count_too(void **state)
{
	char msg[4096];
	(void)state;
	assert_false(compile_loops("#declare I = 0;\n#while (I < 20)\n  #declare J = 0;\n"
				   "  #while (J < 20) #declare J = J + 1; #end\n  #declare I = I + 1;\n#end\n"
				   "sphere { 0, 1 }\n", 100, 300, msg, sizeof msg));
	assert_non_null(strstr(msg, "error: #while loop: the loops of this scene exceeded 300 iterations in total"));
}

static void per_loop_limit__still__applies_under_the_budget(void **state)
{
	char msg[4096];
	(void)state;
	assert_false(compile_loops("#for (I, 1, 500) #end\nsphere { 0, 1 }\n", 100, 100000, msg, sizeof msg));
	assert_non_null(strstr(msg, "loop exceeded 100 iterations (raise it with --max-iterations)"));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(total_budget__default__is_ten_times_the_per_loop_limit),
		cmocka_unit_test(total_budget__explicit__replaces_the_default),
		cmocka_unit_test(total_budget__exceeded__stops_with_one_error),
		cmocka_unit_test(total_budget__while_loops__count_too),
		cmocka_unit_test(per_loop_limit__still__applies_under_the_budget),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
