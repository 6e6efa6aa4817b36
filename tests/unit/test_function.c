/* test_function.c - user functions (src/front/function.c, src/math/fnvm.c,
 * src/math/fnintern.c): values against POV-Ray 3.7's for the same calls
 * (povray, #debug with str(v, 0, 6)), the function syntax's rules, and the
 * refusals of what strahl does not model. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "front_fixtures.h"
#include "math/fnvm.h"

#define DBG(e) "#debug concat(str(" e ", 0, 6), \"\\n\")\n"
#define OBJ "sphere { 0, 1 }\n"
#define G37 "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n"

static void operators_and_builtins__give_povrays_values(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#declare F = function { x*x + y - z/2 }\n" DBG("F(1, 2, 3)") OBJ, "1.500000\n"));
	assert_true(fx_debug_is("#declare G = function(a, b) { select(a, b, -b) + pow(a, 2) + max(a, b, 3) + min(a, 1) }\n"
				DBG("G(-1, 2)") DBG("G(3, 2)") OBJ, "5.000000\n11.000000\n"));
	assert_true(fx_debug_is("#declare S = function(n) { sum(i, 1, n, i*i) + prod(j, 1, 4, j) }\n" DBG("S(4)") OBJ,
				"54.000000\n"));
	assert_true(fx_debug_is("#declare K = 2.5;\n"
				"#declare KF = function { K * x + (x < 1) + (x >= 2 & y = 0) + (x != 0 | 0) + div(7,2) + mod(7.5,2)"
				" + int(-2.5) + floor(-2.5) + degrees(pi) + radians(180) }\n"
				DBG("KF(1, 0, 0)") DBG("KF(2, 0, 0)") OBJ, "186.141593\n189.641593\n"));
	/* select with four parameters: < 0, = 0, > 0 */
	assert_true(fx_debug_is("#declare S4 = function(c) { select(c, 1, 2, 3) }\n" DBG("S4(-1)") DBG("S4(0)") DBG("S4(1)") OBJ,
				"1.000000\n2.000000\n3.000000\n"));
}

static void parameters__x_u_and_y_v_are_aliases_and_missing_ones_are_0(void **state)
{
	(void)state;
	/* H has parameters u and v: x is u, y is v, z is 0 */
	assert_true(fx_debug_is("#declare H = function(u, v) { x + v*10 + z }\n" DBG("H(1, 2)") OBJ, "21.000000\n"));
	assert_true(fx_debug_is("#declare H = function(a, b) { a + b + x }\n" DBG("H(1, 2)") OBJ, "3.000000\n"));
}

static void declared_floats__are_taken_when_the_function_is_read(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#declare K = 2;\n#declare F = function { K * x }\n#declare K = 100;\n" DBG("F(3, 0, 0)") OBJ,
				"6.000000\n"));
}

static void calls__of_other_functions_and_copies(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#declare F = function(a) { a * 2 }\n#declare G = function(a, b) { F(a) + F(F(b)) }\n"
				"#declare H = G;\n" DBG("H(1, 2) + 1") OBJ, "11.000000\n"));
}

static void internal_functions__give_povrays_values(void **state)
{
	(void)state;
	assert_true(fx_debug_is(G37 "#include \"functions.inc\"\n"
				DBG("f_sphere(1,2,2,1)") DBG("f_torus(3,1,0,2,0.5)") DBG("f_r(1,2,3)") DBG("f_th(1,2,3)")
				DBG("f_ph(1,2,3)") OBJ,
				"2.000000\n0.914214\n3.741657\n0.321751\n1.006854\n"));
	assert_true(fx_debug_is(G37 "#include \"functions.inc\"\n"
				DBG("f_rounded_box(0.9,0.8,1.2,0.1,1,1,1)") DBG("f_superellipsoid(0.3,0.5,0.7,0.5,0.8)")
				DBG("f_ellipsoid(1,2,3,0.5,1,2)") DBG("f_helix1(0.5,0.3,0.2,2,5,0.1,1,1,1,0)")
				DBG("f_spiral(0.5,0.3,0.2,0.3,0.1,2,0.5,1,1)") OBJ,
				"0.199999\n0.184410\n6.344289\n0.365622\n0.218405\n"));
	assert_true(fx_debug_is(G37 "#include \"functions.inc\"\n"
				DBG("f_torus2(0.3,0.4,0.5,1,2,0.5)") DBG("f_heart(0.3,0.4,0.5,1)") DBG("f_glob(0.3,0.4,0.5,2)")
				DBG("f_witch_of_agnesi(0.3,0.4,0.5,1,2)") DBG("f_mitre(0.3,0.4,0.5,1)") DBG("f_pillow(0.3,0.4,0.5,1)")
				DBG("f_paraboloid(0.3,0.4,0.5,1)") DBG("f_quartic_paraboloid(0.3,0.4,0.5,1)") OBJ,
				"-10.000000\n0.090046\n-0.809470\n1.064000\n-0.085600\n-0.403800\n0.060000\n0.329400\n"));
	/* fnintern2.c's, values printed by POV-Ray 3.7 (f_helical_torus's
	 * negative square root meets POV-Ray's min and max) */
	assert_true(fx_debug_is(G37 "#include \"functions.inc\"\n"
				DBG("f_helical_torus(-0.7,1.2,0.25,-0.052,2.258,1.212,1.601,-0.232,-0.327,1.565,0.776,-0.283,2.315)")
				DBG("f_helical_torus(0.05,0.02,-0.3,0.304,-0.112,1.081,0.215,-0.172,-0.016,-0.349,0.105,0.436,0.415)")
				DBG("f_mesh1(-0.7,1.2,0.25,1.659,-0.352,1.697,0.853,1.758)")
				DBG("f_helix2(-0.7,1.2,0.25,2.004,0.679,1.02,1.563,2.447,0.528,1.997)")
				DBG("f_hex_x(-0.7,1.2,0.25,2.418)") DBG("f_quantum(-0.7,1.2,0.25,0.057)")
				DBG("f_dupin_cyclid(-0.7,1.2,0.25,0.256,0.379,0.222,1.259,0.278,0.757)")
				DBG("f_enneper(-0.7,1.2,0.25,1.169)") DBG("f_comma(-0.7,1.2,0.25,-0.016)")
				DBG("f_algbr_cyl1(-0.7,1.2,0.25,0.597,-0.326,1.022,-0.388,0.801)")
				DBG("f_piriform_2d(-0.7,1.2,0.25,-0.173,-0.037,1.067,1.546,2.324,1.665,1.442)") OBJ,
				"1.250303\n0.796138\n1.681186\n0.852112\n0.342820\n-0.119844\n-3.909260\n-1.865162\n"
				"1.415609\n0.326000\n-0.135542\n"));
	assert_true(fx_debug_is(G37 "#include \"math.inc\"\n" DBG("sind(30)") DBG("even(4)") DBG("clamp(5,0,3)") OBJ,
				"0.500000\n1.000000\n2.000000\n"));
}

static void spline_functions__give_povrays_values(void **state)
{
	struct fx_run x;
	(void)state;
	/* values printed by POV-Ray 3.7 */
	assert_true(fx_debug_is("#declare S = function { spline { linear_spline 0, <0,0,0>, 1, <1,2,3> } }\n"
				"#declare F = function { S(x).y + S(x).z*10 + S(x).x*100 }\n" DBG("F(0.5, 0, 0)")
				"#declare V = S(0.25);\n" DBG("V.x + V.y * 10 + V.z * 100") OBJ, "66.000000\n80.250000\n"));
	assert_true(fx_debug_is("#declare S2 = function { spline { natural_spline 0, <0,0>, 0.5, <1,5>, 1, <1,2>, 2, <3,1> } }\n"
				"#declare G = function { S2(x).v + S2(x).u*10 }\n" DBG("G(0.7, 0, 0)") DBG("G(-1, 0, 0)")
				DBG("G(3, 0, 0)") OBJ, "14.818435\n0.000000\n31.000000\n"));
	assert_true(fx_debug_is("#declare S5 = function { spline { cubic_spline 0, <0,0,0,0,0>, 1, <1,2,3,4,5>, "
				"2, <2,3,4,5,6>, 3, <0,0,0,0,0> } }\n"
				"#declare H = function { S5(x).t + S5(x).transmit*10 + S5(x).filter * 100 + S5(x).red * 1000 "
				"+ S5(x).gray*10000 }\n" DBG("H(1.5, 0, 0)") OBJ, "28326.937500\n"));
	fx_compile(&x, "#declare S = function { spline { linear_spline 0, 1, 1, 2 } }\n#declare F = function { S(x) }\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "'S' is a spline function: its value is a vector, so a member ('.x', '.y' ...) must follow"));
	fx_release(&x);
	fx_compile(&x, "#declare S = function { spline { linear_spline 0, 1, 1, 2 } }\n#declare F = function { S(x, y).x }\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "spline function 'S' takes 1 parameter, not 2"));
	fx_release(&x);
	fx_compile(&x, "#declare S = function(a) { spline { linear_spline 0, 1, 1, 2 } }\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "a spline function takes no parameter list"));
	fx_release(&x);
}

static void wrong_parameter_count__is_an_error(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "#declare F = function(a) { a }\n#declare B = F(1, 2);\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "t.scene:2:17: error: function 'F' takes 1 parameter"));
	fx_release(&x);
	fx_compile(&x, "#declare F = function(a) { a }\n#declare G = function { F(x, y) }\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "function 'F' takes 1 parameter, not 2"));
	fx_release(&x);
	fx_compile(&x, "#declare G = function { select(x, y) }\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "'select' takes 3 to 4 parameters, not 2"));
	fx_release(&x);
}

static void function_syntax__refuses_what_povray_refuses(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "#declare F = function(a) { a + q }\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "t.scene:1:32: error: 'q' is neither a parameter of the function nor a declared float"));
	fx_release(&x);
	fx_compile(&x, "#declare F = function { !x }\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "'!' is not an operator of functions"));
	fx_release(&x);
	fx_compile(&x, "#declare V = <1, 2, 3>;\n#declare F = function { V }\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "'V' is a vector or colour: functions take only floats"));
	fx_release(&x);
	fx_compile(&x, "#declare A = 1;\n#declare F = function(A) { A }\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "a parameter name"));
	fx_release(&x);
	fx_compile(&x, "sphere { 0, 1 pigment { function(a) { a } } }\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "a parameter list is allowed only where a function is declared"));
	fx_release(&x);
}

static void unmodelled_functions__are_refused_where_they_are_used(void **state)
{
	struct fx_run x;
	(void)state;
	/* functions.inc declares them all: that alone is no error */
	fx_compile(&x, "#include \"functions.inc\"\n#declare P = function { pigment { rgb 1 } }\nsphere { 0, 1 }\n");
	assert_true(x.ok);
	fx_release(&x);
	fx_compile(&x, "#declare A = function { internal(77) }\n#declare B = A(1, 2, 3);\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "'internal(77) ('f_pattern' of functions.inc)' is not supported by strahl"));
	fx_release(&x);
	fx_compile(&x, "#declare P = function { transform { scale 2 } }\n#declare F = function { P(x, y, z) }\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "'P' is a transform function: 'a transform function in a function' is not supported by strahl"));
	fx_release(&x);
	/* while the scene is read, a transform function gives the point moved */
	fx_compile(&x, "#declare P = function { transform { scale 2 translate x } }\n#declare V = P(1, 2, 3);\n"
		       "#if (V.x != 3 | V.y != 4 | V.z != 6) #error \"wrong\" #end\n");
	assert_true(x.ok);
	fx_release(&x);
	/* a pattern function is a float function of x, y, z for the tracer */
	fx_compile(&x, "#declare P = function { pattern { bozo scale 2 } }\n#declare F = function { P(x, y, z) * 2 }\n"
		       "sphere { 0, 1 pigment { function { F(x, y, z) } } }\n");
	assert_true(x.ok);
	fx_release(&x);
	fx_compile(&x, "#declare P = function { pattern { bozo } }\n#declare A = P(1, 2, 3);\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "'P' is a pattern function: calling it while the scene is read is not supported"));
	fx_release(&x);
	fx_compile(&x, "#declare P = function { pattern { bozo } }\n#declare F = function { P(x, y, z).red }\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "'.' after a call of the float function 'P'"));
	fx_release(&x);
	fx_compile(&x, "#declare P = function(a) { pattern { bozo } }\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "a pattern function takes no parameter list"));
	fx_release(&x);
	fx_compile(&x, "#declare P = function { pattern { rgb 1 } }\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "a pattern function needs a pattern"));
	fx_release(&x);
	/* a pigment function is for functions the tracer runs */
	fx_compile(&x, "#declare P = function { pigment { rgb 1 } }\n#declare F = function { P(x, y, z).red }\n"
		       "#declare A = F(1, 2, 3);\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "t.scene:3:14: error: function 'F' uses a pigment function"));
	fx_release(&x);
	fx_compile(&x, "#declare P = function { pigment { rgb 1 } }\n#declare A = P(1, 2, 3);\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "'P' is a pigment function: calling it while the scene is read is not supported"));
	fx_release(&x);
	fx_compile(&x, "#declare P = function { pigment { rgb 1 } }\n#declare F = function { P(x, y, z) }\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "'P' is a pigment function: its value is a colour"));
	fx_release(&x);
	fx_compile(&x, "#declare P = function { pigment { rgb 1 } }\n#declare F = function { P(x, y, z).q }\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "invalid member"));
	fx_release(&x);
	fx_compile(&x, "#declare P = function(a) { pigment { rgb 1 } }\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "a pigment function takes no parameter list"));
	fx_release(&x);
	fx_compile(&x, "#include \"functions.inc\"\n#declare A = f_noise3d(1, 2, 3);\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "uses noise"));
	fx_release(&x);
	fx_compile(&x, "#declare F = function { internal(200) }\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "internal function 200 does not exist"));
	fx_release(&x);
}

static double pattern_hook(const void *pig, const double p[3], const void *user)
{
	/* the pigment is the code's own (pig) and user the context's */
	return pig == user ? p[0] * 100 + p[1] * 10 + p[2] + 0.5 : -1;
}

static int spline_hook(const void *spl, double t, int kind, double out[5])
{
	int i;
	for (i = 0; i < 5; i++)
		out[i] = spl && kind < 0 ? t * (i + 1) : -1;
	return 5;
}

/* the interpreter on hand-made code: jumps of select, a loop, a call */
static void interpreter__runs_hand_made_code(void **state)
{
	/* f(a) = select(a, 10, 20, 30): each branch jumps to the end */
	struct fn_ins sel[9];
	struct fn_code c = { sel, 9, 1, 1, 8, 0, "", NULL, 0, 0, NULL, NULL, NULL };
	double a;
	int i;
	(void)state;
	memset(sel, 0, sizeof sel);
	sel[0].op = FN_VAR; sel[0].a = 0;
	sel[1].op = FN_JSEL; sel[1].a = 2; sel[1].u.j[0] = 4; sel[1].u.j[1] = 6;
	for (i = 0; i < 3; i++) {
		sel[2 + 2 * i].op = FN_K;
		sel[2 + 2 * i].u.k = 10 * (i + 1);
		sel[3 + 2 * i].op = FN_JMP;
		sel[3 + 2 * i].a = 8;
	}
	sel[8].op = FN_RET;
	a = -1;
	assert_true(fn_eval(&c, &a, NULL) == 10);
	a = 0;
	assert_true(fn_eval(&c, &a, NULL) == 20);
	a = 0.5;
	assert_true(fn_eval(&c, &a, NULL) == 30);
	{
		/* g(a) = f(a) + 1 through FN_CALL, f(a) = a * 2 */
		struct fn_ins fi[4], gi[5];
		struct fn_code f = { fi, 4, 1, 1, 4, 0, "f", NULL, 0, 0, NULL, NULL, NULL }, g = { gi, 5, 1, 1, 12, 0, "g", NULL, 0, 0, NULL, NULL, NULL };
		memset(fi, 0, sizeof fi);
		memset(gi, 0, sizeof gi);
		fi[0].op = FN_VAR; fi[0].a = 0;
		fi[1].op = FN_K; fi[1].u.k = 2;
		fi[2].op = FN_MUL;
		fi[3].op = FN_RET;
		gi[0].op = FN_VAR; gi[0].a = 0;
		gi[1].op = FN_CALL; gi[1].a = 1; gi[1].u.f = &f;
		gi[2].op = FN_K; gi[2].u.k = 1;
		gi[3].op = FN_ADD;
		gi[4].op = FN_RET;
		a = 4;
		assert_true(fn_eval(&g, &a, NULL) == 9);
	}
	{
		/* FN_PIG_PATTERN: the context's pattern hook at (x, y, z); 0 without one */
		struct fn_ins pi[5];
		struct fn_code p = { pi, 5, 3, 3, 8, 1, "p", &p, 1, 1, NULL, NULL, NULL };
		struct fn_ctx cx;
		double q[3] = { 1, 2, 3 };
		memset(pi, 0, sizeof pi);
		memset(&cx, 0, sizeof cx);
		for (i = 0; i < 3; i++) {
			pi[i].op = FN_VAR;
			pi[i].a = i;
		}
		pi[3].op = FN_PIG; pi[3].a = FN_PIG_PATTERN; pi[3].u.f = &p;
		pi[4].op = FN_RET;
		assert_true(fn_eval(&p, q, NULL) == 0);
		assert_true(fn_eval(&p, q, &cx) == 0);
		cx.pattern = pattern_hook;
		cx.user = &p;
		assert_true(fn_eval(&p, q, &cx) == 123.5);
	}
	{
		/* FN_SPL: component a (5: grey) of the code's spline through its evaluator */
		struct fn_ins si[3];
		struct fn_code s = { si, 3, 1, 1, 4, 0, "s", NULL, 0, 0, &s, spline_hook, NULL };
		memset(si, 0, sizeof si);
		si[0].op = FN_VAR;
		si[1].op = FN_SPL; si[1].a = 2; si[1].u.f = &s;
		si[2].op = FN_RET;
		a = 2;
		assert_true(fn_eval(&s, &a, NULL) == 6);
		si[1].a = 5;
		assert_true(fabs(fn_eval(&s, &a, NULL) - (0.297 * 2 + 0.589 * 4 + 0.114 * 6)) < 1e-12);
		s.spl_eval = NULL;
		assert_true(fn_eval(&s, &a, NULL) == 0);
	}
}

static double uv_plane(const void *user, double u, double v)
{
	(void)user;
	return u + 2 * v;
}

/* parametric's bounds over a rectangle (POV-Ray's Interval widened by
 * the slope bound), worked by hand for u + 2v on the unit square */
static void uv_bounds__widen_the_corners_by_the_slope_bound(void **state)
{
	double lo, hi, f[4] = { 0, 2, 1, 3 };
	(void)state;
	fn_uv_bounds(uv_plane, NULL, 0, 0, 0, 1, 1, 3, &lo, &hi);
	assert_true(lo == -1.5 && hi == 4.5);
	fn_uv_bounds4(f, 0.5, 1, 1, 3, &lo, &hi);
	assert_true(lo == -2 && hi == 4);
	/* a bound below the corners' own slope widens nothing */
	fn_uv_bounds(uv_plane, NULL, 0, 0, 0, 1, 1, 0.5, &lo, &hi);
	assert_true(lo == 0 && hi == 3);
}

static void internal_table__names_and_counts_match_functions_inc(void **state)
{
	(void)state;
	assert_string_equal(fn_internal_name(61), "f_sphere");
	assert_int_equal(fn_internal_params(61), 4);
	assert_int_equal(fn_internal_params(24), 13); /* f_helical_torus: 10 + x, y, z */
	assert_string_equal(fn_internal_name(78), "f_noise_generator");
	assert_int_equal(fn_internal_params(79), 0);
	assert_int_equal(fn_internal_params(-1), 0);
	assert_true(fn_internal_modelled(76));
	assert_false(fn_internal_modelled(77)); /* f_pattern: only through function { pattern { } } */
	assert_true(fn_internal_noise(59));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(operators_and_builtins__give_povrays_values),
		cmocka_unit_test(parameters__x_u_and_y_v_are_aliases_and_missing_ones_are_0),
		cmocka_unit_test(declared_floats__are_taken_when_the_function_is_read),
		cmocka_unit_test(calls__of_other_functions_and_copies),
		cmocka_unit_test(spline_functions__give_povrays_values),
		cmocka_unit_test(uv_bounds__widen_the_corners_by_the_slope_bound),
		cmocka_unit_test(internal_functions__give_povrays_values),
		cmocka_unit_test(wrong_parameter_count__is_an_error),
		cmocka_unit_test(function_syntax__refuses_what_povray_refuses),
		cmocka_unit_test(unmodelled_functions__are_refused_where_they_are_used),
		cmocka_unit_test(interpreter__runs_hand_made_code),
		cmocka_unit_test(internal_table__names_and_counts_match_functions_inc),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
