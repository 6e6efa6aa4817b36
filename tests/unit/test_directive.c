/* test_directive.c - the token stream and directives, through strahl_compile.
 * Expected outputs were checked against povray 3.7.0.10 (#debug). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <unistd.h>
#include <sys/stat.h>

#include "front_fixtures.h"

#define OBJ "\nsphere{0,1}\n"

static void if_chain__first_true_branch__is_the_only_one_run(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#if (0) #debug \"a\" #elseif (1) #debug \"b\" #elseif (1) #debug \"c\" "
				"#else #debug \"d\" #end" OBJ, "b"));
	assert_true(fx_debug_is("#if (0.00000000001) #debug \"t\" #else #debug \"f\" #end" OBJ, "f"));
}

static void if_directive__inside_an_object__selects_tokens(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "sphere { 0, #if (1) 2 #else 3 #end }");
	assert_true(x.ok);
	assert_near(x.r.scene->objects[0]->u.sphere.radius, 2, 0);
	fx_release(&x);
}

static void ifdef__declared_and_reserved_names__are_told_apart(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#declare A = 1;\n#ifdef (A) #debug \"A\" #end #ifndef (B) #debug \"B\" #end "
				"#ifdef (sphere) #debug \"s\" #end #ifdef (image_width) #debug \"w\" #end"
				"#debug str(defined(A) + defined(Q), 0, 0)" OBJ, "ABw1"));
}

static void switch__matching_case__falls_through_to_break(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#macro Sw(V) #switch (V) #case (1) #debug \"c1 \" #case (2) #debug \"c2 \" #break "
				"#range (3, 5) #debug \"r \" #else #debug \"e \" #end #end\n"
				"Sw(1) Sw(4) Sw(9) Sw(0.1+0.9)" OBJ, "c1 c2 r e e c1 c2 "));
}

static void while__loop__runs_until_the_condition_fails(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#declare I = 0; #while (I < 4) #debug str(I,0,0) #declare I = I + 1; #end" OBJ,
				"0123"));
}

static void for__loop__includes_the_end_and_leaves_last_plus_step(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#for (I, 1, 3) #debug str(I,0,0) #end #debug str(I,0,0)\n"
				"#for (J, 0, 0.3, 0.1) #debug str(J,0,1) #end\n"
				"#for (K, 3, 1, -1) #debug str(K,0,0) #end\n"
				"#for (L, 5, 1) #debug \"x\" #end #debug str(L,0,0)" OBJ,
				"12340.00.10.20.33215"));
}

static void for__zero_step__is_an_error(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "#for (I, 1, 3, 0) #end" OBJ);
	assert_false(x.ok);
	assert_true(fx_contains(&x, "increment must be non-zero"));
	fx_release(&x);
}

static void break__in_for_inside_if__leaves_the_loop(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#for (I, 1, 10) #if (I = 3) #break #end #debug str(I,0,0) #end #debug \"!\"" OBJ,
				"12!"));
}

static void while__endless_loop__stops_at_the_iteration_limit(void **state)
{
	struct compile_opts o;
	struct fx_run x;
	(void)state;
	compile_opts_default(&o);
	o.limits.max_loop_iterations = 1000;
	fx_compile_opts(&x, &o, "#while (1)\n#end" OBJ);
	assert_false(x.ok);
	assert_true(fx_contains(&x, "t.scene:1:1: error: #while loop exceeded 1000 iterations (raise it with --max-iterations)"));
	fx_release(&x);
}

static void macro__identifier_argument__is_passed_by_reference(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#macro Inc(N) #declare N = N + 1; #end\n"
				"#declare A = 1; Inc(A) Inc(A + 0) Inc((A))\n#debug str(A,0,0)" OBJ, "2"));
}

static void macro__body__may_expand_to_a_fragment(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "#macro Head() sphere { <1,2, #end #macro Tail() 3>, 4 #end\nHead() Tail() }");
	assert_true(x.ok);
	assert_near(x.r.scene->objects[0]->u.sphere.centre.z, 3, 0);
	assert_near(x.r.scene->objects[0]->u.sphere.radius, 4, 0);
	fx_release(&x);
}

static void macro__recursion__computes_a_factorial(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#macro F(N) #if (N <= 1) 1 #else N * F(N - 1) #end #end\n"
				"#declare X = F(5);\n#debug str(X,0,0)" OBJ, "120"));
}

static void macro__local__shadows_and_declare_updates_it(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#declare G = 1;\n#macro M() #local G = 100; #declare G = 200; #debug str(G,0,0) #end\n"
				"M() #debug concat(\" \", str(G,0,0))" OBJ, "200 1"));
}

static void macro__local_return_value__is_read_before_the_end(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#macro V(A) #local R = A * 2; R #end\n#declare X = V(3) + 1;\n#debug str(X,0,0)" OBJ,
				"7"));
}

static void macro__too_few_arguments__is_an_error(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "#macro M(A, B) #end\nM(1)" OBJ);
	assert_false(x.ok);
	assert_true(fx_contains(&x, "t.scene:2:1: error: macro 'M' expects 2 arguments but 1 were given"));
	fx_release(&x);
}

static void macro__error_in_body__notes_the_call_site(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "#macro M()\n  sqrt(-1)\n#end\n#declare A = M();" OBJ);
	assert_false(x.ok);
	assert_true(fx_contains(&x, "t.scene:2:3: error: sqrt of negative number -1"));
	assert_true(fx_contains(&x, "t.scene:4:14: note: in macro 'M' called here"));
	fx_release(&x);
}

static void macro__deep_recursion__stops_at_the_macro_limit(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "#macro R() R() #end\nR()" OBJ);
	assert_false(x.ok);
	assert_true(fx_contains(&x, "nested more than 1000 deep"));
	fx_release(&x);
}

static void declare__value__is_fixed_when_declared(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "#declare R = 1;\n#declare S = sphere { 0, R }\n#declare R = 2;\nobject { S }\n"
		       "sphere { R, 1 #declare R = 3; scale R }");
	assert_true(x.ok);
	assert_near(x.r.scene->objects[0]->u.sphere.radius, 1, 0);
	assert_near(x.r.scene->objects[1]->u.sphere.centre.x, 2, 0);
	assert_near(x.r.scene->objects[1]->trans->m[0][0], 3, 0);
	fx_release(&x);
}

static void declare__missing_semicolon_after_float__is_an_error(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "#version 3.7;\n#declare A = 1\nsphere {0,1}");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "t.scene:3:1: error: expected ';'"));
	fx_release(&x);
}

static void undef__removes_the_binding(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#declare A = 1; #undef A #ifdef (A) #debug \"y\" #else #debug \"n\" #end" OBJ, "n"));
}

static void expressions__promotion__follows_the_expected_term_count(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#declare A = 1 + <1,2>; #declare B = <1,2> + 1;\n"
				"#debug concat(vstr(3, A, \",\", 0, 0), \" \", vstr(3, B, \",\", 0, 0), \" \", "
				"str(vlength(1 + <1,2>), 0, 6))" OBJ,
				"2,3,0 2,3,0 3.741657"));
}

static void expressions__logic_and_comparisons__match_povray(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#debug concat(str((1 | 0 & 0),0,0), str((0 & 0 | 1),0,0), str((1<2<3),0,0), "
				"str((3>2>1),0,0), str((1=1.00000000001),0,0), str((1 ? 2 : 3),0,0), str(!0,0,0), "
				"str(2*-3,0,0), str(2--3,0,0), str(+-+2,0,0))" OBJ,
				"0110121-65-2"));
}

static void expressions__components__read_vectors_and_colours(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#declare V = <1,2,3>; #declare C = rgbft <.1,.2,.3,.4,.5>;\n"
				"#declare R = C.red;\n"
				"#debug concat(str(V.y,0,0), str(-V.x,0,0), str(C.transmit,0,1), str(R,0,1), str(C.gray,0,4))" OBJ,
				"2-10.50.10.1817"));
}

static void expressions__builtins__give_povray_values(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#debug concat(str(div(-7,2),0,0), str(mod(-7,3),0,0), str(int(-1.5),0,0), "
				"str(floor(-1.5),0,0), str(ceil(-1.5),0,0), str(atan2(1 2),0,6), str(min(4),0,0), "
				"str(max(1,5,2),0,0), str(select(-1,1,2),0,0), str(select(0,1,2,3),0,0), "
				"str(bitwise_and(12,10),0,0), str(degrees(pi),0,0), str(pow(2,10),0,0), str(abs(-3),0,0))" OBJ,
				"-3-1-1-2-10.4636484512818010243"));
	assert_true(fx_debug_is("#declare A = vrotate(<1,0,0>, <0,0,90>); #declare B = vaxis_rotate(x, z, 90);\n"
				"#declare C = vcross(x, y); #declare D = vnormalize(<3,0,4>);\n"
				"#debug concat(vstr(3,A,\",\",0,0), \" \", vstr(3,B,\",\",0,0), \" \", vstr(3,C,\",\",0,0), \" \", "
				"vstr(3,D,\",\",0,1), \" \", str(vdot(<1,2,3>,<4,5,6>),0,0), \" \", str(vlength(2),0,4))" OBJ,
				"0,1,0 0,1,0 0,0,1 0.6,0.0,0.8 32 3.4641"));
	/* vrotate computes sin and cos as POV-Ray does: a quarter turn keeps
	 * its rounding, which str() shows (POV-Ray 3.7 prints the same) */
	assert_true(fx_debug_is("#declare V = vrotate(x, 270*z); #declare W = vrotate(<1,2,3>, <90,180,270>);\n"
				"#debug concat(str(V.x,0,1), \" \", str(V.x,0,20), \" \", vstr(3,W,\",\",0,20))" OBJ,
				"-0.0 -0.00000000000000018370 "
				"-2.99999999999999955591,1.00000000000000022204,-2.00000000000000000000"));
}

static void expressions__math_errors__are_located(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "#declare A = sqrt(-4);\n#declare B = 1 / 0;\n#declare C = ln(0);" OBJ);
	assert_false(x.ok);
	assert_int_equal(x.r.nerrors, 3);
	assert_true(fx_contains(&x, "t.scene:1:14: error: sqrt of negative number -4"));
	assert_true(fx_contains(&x, "t.scene:2:16: error: division by zero"));
	assert_true(fx_contains(&x, "t.scene:3:14: error: ln of non-positive number 0"));
	fx_release(&x);
}

static void strings__functions__match_povray(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#debug concat(str(3.14159,0,2), \"|\", str(3.14159,8,3), \"|\", str(3.14159,-8,3), \"|\", "
				"str(3.14159,0,-1), \"|\", str(2.5,0,0), str(3.5,0,0), \"|\", str(-3.14159,-8,2))" OBJ,
				"3.14|   3.142|0003.142|3.141590|24|-0003.14"));
	assert_true(fx_debug_is("#debug concat(str(strlen(\"a\\tb\\\\c\\\"d\\u0041\\'e\"),0,0), substr(\"hello\",2,3), "
				"strupr(\"abC\"), strlwr(\"DeF\"), chr(65), str(asc(\"A\"),0,0), str(val(\"3.5abc\"),0,1), "
				"str(strcmp(\"a\",\"b\"),0,0), vstr(1,5,\",\",0,1))" OBJ,
				"10ellABCdefA653.5-15.0,0.0"));
}

static void strings__bad_escape__is_an_error(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "#declare S = \"a\\qb\";" OBJ);
	assert_false(x.ok);
	assert_true(fx_contains(&x, "illegal escape sequence '\\q'"));
	fx_release(&x);
}

static void defines__number_and_string__are_declared(void **state)
{
	struct compile_opts o;
	struct compile_define d[2] = { { "N", "2.5" }, { "S", "hello" } };
	struct fx_run x;
	(void)state;
	compile_opts_default(&o);
	o.defines = d;
	o.ndefines = 2;
	o.image_width = 320;
	fx_compile_opts(&x, &o, "#debug concat(str(N,0,1), S, str(image_width,0,0))" OBJ);
	assert_true(x.ok);
	assert_string_equal(x.out, "2.5hello320");
	fx_release(&x);
}

static void version__directive__sets_the_scene_version(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "#version 3.6;\n#debug str(version,0,1)" OBJ);
	assert_true(x.ok);
	assert_int_equal(x.r.scene->version, 360);
	assert_true(x.r.scene->version_given);
	assert_string_equal(x.out, "3.6");
	fx_release(&x);
	fx_compile(&x, "sphere{0,1}");
	assert_int_equal(x.r.scene->version, 362);
	assert_false(x.r.scene->version_given);
	fx_release(&x);
}

static void write_file(const char *path, const char *text)
{
	FILE *f = fopen(path, "w");
	assert_non_null(f);
	fputs(text, f);
	fclose(f);
}

static void include__search__tries_own_folder_then_include_dirs_and_inc_suffix(void **state)
{
	char dir[] = "/tmp/strahl_inc_XXXXXX";
	char p[256], p2[256], p3[256], main_path[256], sub[256];
	struct compile_opts o;
	const char *dirs[1];
	struct fx_run x;
	(void)state;
	assert_non_null(mkdtemp(dir));
	snprintf(sub, sizeof sub, "%s/lib", dir);
	mkdir(sub, 0700);
	snprintf(p, sizeof p, "%s/a.inc", dir);
	snprintf(p2, sizeof p2, "%s/lib/b.inc", dir);
	snprintf(p3, sizeof p3, "%s/lib/c.inc", dir);
	write_file(p, "#declare A = 1;\n#include \"c\"\n");
	write_file(p2, "#declare B = 2;\n");
	write_file(p3, "#declare C = 3;\n");
	snprintf(main_path, sizeof main_path, "%s/m.scene", dir);
	compile_opts_default(&o);
	dirs[0] = sub;
	o.include_dirs = dirs;
	o.ninclude_dirs = 1;
	o.path = main_path;
	fx_compile_opts(&x, &o, "#include \"a.inc\"\n#include \"b\"\n#debug str(A+B+C,0,0)" OBJ);
	assert_true(x.ok);
	assert_string_equal(x.out, "6");
	assert_int_equal(x.r.ndeps, 4);
	assert_string_equal(x.r.deps[0], main_path);
	fx_release(&x);
	fx_compile_opts(&x, &o, "#include \"nothere.inc\"" OBJ);
	assert_false(x.ok);
	assert_true(fx_contains(&x, "cannot find include file 'nothere.inc'"));
	fx_release(&x);
	unlink(p);
	unlink(p2);
	unlink(p3);
	rmdir(sub);
	rmdir(dir);
}

static void include__self_inclusion__is_an_error_naming_the_chain(void **state)
{
	char dir[] = "/tmp/strahl_cyc_XXXXXX";
	char p[256], main_path[256];
	struct compile_opts o;
	struct fx_run x;
	(void)state;
	assert_non_null(mkdtemp(dir));
	snprintf(p, sizeof p, "%s/loop.inc", dir);
	write_file(p, "#include \"loop.inc\"\n");
	snprintf(main_path, sizeof main_path, "%s/m.scene", dir);
	compile_opts_default(&o);
	o.path = main_path;
	fx_compile_opts(&x, &o, "#include \"loop.inc\"" OBJ);
	assert_false(x.ok);
	assert_true(fx_contains(&x, "includes itself"));
	fx_release(&x);
	unlink(p);
	rmdir(dir);
}

static void include__standard_files__are_read_without_error(void **state)
{
	struct fx_run x;
	(void)state;
	if (access("/usr/share/povray-3.7/include/colors.inc", R_OK) != 0) {
		skip();
		return;
	}
	fx_compile(&x, "#version 3.7;\n#include \"colors.inc\"\n#include \"shapes.inc\"\n#include \"transforms.inc\"\n"
		       "#include \"math.inc\"\n#include \"consts.inc\"\n#include \"finish.inc\"\n#include \"textures.inc\"\n"
		       "#include \"metals.inc\"\n#include \"glass.inc\"\n#include \"stones.inc\"\n"
		       "sphere { 0, 1 pigment { Red } finish { Phong_Shiny } }\nsphere { 0, 1 texture { T_Gold_1A } }\n");
	assert_true(x.ok);
	assert_int_equal(x.r.nerrors, 0);
	assert_near(x.r.scene->objects[0]->texture->layers[0].pigment->colour.r, 1, 0);
	assert_near(x.r.scene->objects[0]->texture->layers[0].finish->phong, 1, 0);
	fx_release(&x);
}

static void unsupported__feature_used__is_a_located_error_with_a_note(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "#declare I = julia_fractal { <0.3, 0.2, 0, 0> }\n#declare F = function { transform { scale 2 } }\n"
		       "object { I }\njulia_fractal { }\n");
	assert_false(x.ok);
	assert_int_equal(x.r.nerrors, 2);
	assert_true(fx_contains(&x, "t.scene:3:1: error: 'julia_fractal' is not supported by strahl"));
	assert_true(fx_contains(&x, "t.scene:1:14: note: 'julia_fractal' appears here"));
	assert_true(fx_contains(&x, "t.scene:4:1: error: 'julia_fractal' is not supported by strahl"));
	fx_release(&x);
}

static void errors__three_independent_errors__are_all_reported(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "sphere { 0, 1 pigmnt { rgb 1 } }\nbox { 0, 1 }\n#declare A = 1 / 0;\nsphere { 0, -1 }\n");
	assert_false(x.ok);
	assert_int_equal(x.r.nerrors, 3);
	assert_true(fx_contains(&x, "t.scene:1:15: error: undeclared identifier 'pigmnt' (expected an object modifier"));
	assert_true(fx_contains(&x, "note: did you mean 'pigment'?"));
	assert_true(fx_contains(&x, "t.scene:3:16: error: division by zero"));
	assert_true(fx_contains(&x, "t.scene:4:13: error: sphere radius must be positive"));
	fx_release(&x);
}

static void errors__caret_line__points_at_the_column(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "sphere {\n\t0, 1 foo }\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "t.scene:2:7: error: undeclared identifier 'foo' (expected an object modifier "
				    "or '}' to close 'sphere')\n    2 | \t0, 1 foo }\n      | \t     ^\n"));
	fx_release(&x);
}

static void errors__limit__stops_with_a_note(void **state)
{
	struct compile_opts o;
	struct fx_run x;
	(void)state;
	compile_opts_default(&o);
	o.limits.max_errors = 3;
	fx_compile_opts(&x, &o, "sphere{0,-1}\nsphere{0,-1}\nsphere{0,-1}\nsphere{0,-1}\nsphere{0,-1}\n");
	assert_false(x.ok);
	assert_int_equal(x.r.nerrors, 3);
	assert_true(fx_contains(&x, "too many errors (3), stopping"));
	fx_release(&x);
}

static void errors__deep_nesting__is_a_clean_error(void **state)
{
	size_t n = 200000, i;
	char *t = malloc(n * 2 + 64);
	struct fx_run x;
	(void)state;
	strcpy(t, "#declare A = ");
	for (i = 0; i < n; i++)
		strcat(t + 13 + i, "(");
	strcat(t, "1");
	for (i = 0; i < n; i++)
		t[14 + n + i] = ')';
	t[14 + 2 * n] = 0;
	strcat(t, ";\nsphere{0,1}");
	fx_compile(&x, t);
	assert_false(x.ok);
	assert_true(fx_contains(&x, "t.scene:1:2014: error: expression nested too deeply"));
	fx_release(&x);
	free(t);
}

static void errors__unclosed_if__is_reported_at_its_opening(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "sphere{0,1}\n  #if (1)\nsphere{0,1}\n");
	assert_false(x.ok);
	assert_true(fx_contains(&x, "t.scene:2:3: error: end of file reached but #end expected for this '#if'"));
	fx_release(&x);
}

static void arrays__elements__are_declared_read_and_copied(void **state)
{
	(void)state;
	assert_true(fx_debug_is("#declare A = array[3] { 1, 2, 3 };\n#declare M = array[2][3] { {1,2,3}, {4,5,6} };\n"
				"#declare P = array[4];\n#declare P[0] = <1,0,0>;\n#declare B = A;\n#declare B[0] = 10;\n"
				"#debug concat(str(A[1],0,0), str(M[1][2],0,0), str(dimensions(M),0,0), "
				"str(dimension_size(M,2),0,0), str(defined(P[0]),0,0), str(defined(P[1]),0,0), \" \", "
				"str(A[0],0,0), str(B[0],0,0))" OBJ,
				"262310 110"));
}

static void arrays__bad_subscript_and_unassigned_element__are_errors(void **state)
{
	struct fx_run x;
	(void)state;
	fx_compile(&x, "#declare A = array[2];\n#declare B = A[2];\n#declare C = A[1];" OBJ);
	assert_false(x.ok);
	assert_int_equal(x.r.nerrors, 2);
	assert_true(fx_contains(&x, "t.scene:2:16: error: array subscript 2 out of range (0..1)"));
	assert_true(fx_contains(&x, "t.scene:3:14: error: array element of 'A' used before it was assigned"));
	fx_release(&x);
}

static void cancel__flag_set__stops_a_long_loop(void **state)
{
	struct compile_opts o;
	struct fx_run x;
	volatile sig_atomic_t flag = 1;
	(void)state;
	compile_opts_default(&o);
	o.cancel = &flag;
	fx_compile_opts(&x, &o, "#declare I = 0;\n#while (I < 1e9) #declare I = I + 1; #end" OBJ);
	assert_false(x.ok);
	assert_true(fx_contains(&x, "strahl: error: interrupted"));
	fx_release(&x);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(if_chain__first_true_branch__is_the_only_one_run),
		cmocka_unit_test(if_directive__inside_an_object__selects_tokens),
		cmocka_unit_test(ifdef__declared_and_reserved_names__are_told_apart),
		cmocka_unit_test(switch__matching_case__falls_through_to_break),
		cmocka_unit_test(while__loop__runs_until_the_condition_fails),
		cmocka_unit_test(for__loop__includes_the_end_and_leaves_last_plus_step),
		cmocka_unit_test(for__zero_step__is_an_error),
		cmocka_unit_test(break__in_for_inside_if__leaves_the_loop),
		cmocka_unit_test(while__endless_loop__stops_at_the_iteration_limit),
		cmocka_unit_test(macro__identifier_argument__is_passed_by_reference),
		cmocka_unit_test(macro__body__may_expand_to_a_fragment),
		cmocka_unit_test(macro__recursion__computes_a_factorial),
		cmocka_unit_test(macro__local__shadows_and_declare_updates_it),
		cmocka_unit_test(macro__local_return_value__is_read_before_the_end),
		cmocka_unit_test(macro__too_few_arguments__is_an_error),
		cmocka_unit_test(macro__error_in_body__notes_the_call_site),
		cmocka_unit_test(macro__deep_recursion__stops_at_the_macro_limit),
		cmocka_unit_test(declare__value__is_fixed_when_declared),
		cmocka_unit_test(declare__missing_semicolon_after_float__is_an_error),
		cmocka_unit_test(undef__removes_the_binding),
		cmocka_unit_test(expressions__promotion__follows_the_expected_term_count),
		cmocka_unit_test(expressions__logic_and_comparisons__match_povray),
		cmocka_unit_test(expressions__components__read_vectors_and_colours),
		cmocka_unit_test(expressions__builtins__give_povray_values),
		cmocka_unit_test(expressions__math_errors__are_located),
		cmocka_unit_test(strings__functions__match_povray),
		cmocka_unit_test(strings__bad_escape__is_an_error),
		cmocka_unit_test(defines__number_and_string__are_declared),
		cmocka_unit_test(version__directive__sets_the_scene_version),
		cmocka_unit_test(include__search__tries_own_folder_then_include_dirs_and_inc_suffix),
		cmocka_unit_test(include__self_inclusion__is_an_error_naming_the_chain),
		cmocka_unit_test(include__standard_files__are_read_without_error),
		cmocka_unit_test(unsupported__feature_used__is_a_located_error_with_a_note),
		cmocka_unit_test(errors__three_independent_errors__are_all_reported),
		cmocka_unit_test(errors__caret_line__points_at_the_column),
		cmocka_unit_test(errors__limit__stops_with_a_note),
		cmocka_unit_test(errors__deep_nesting__is_a_clean_error),
		cmocka_unit_test(errors__unclosed_if__is_reported_at_its_opening),
		cmocka_unit_test(arrays__elements__are_declared_read_and_copied),
		cmocka_unit_test(arrays__bad_subscript_and_unassigned_element__are_errors),
		cmocka_unit_test(cancel__flag_set__stops_a_long_loop),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
