/* test_lex.c - the scanner (grammar/scene.l) on its own. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "front/keywords.h"
#include "front/lex.h"
#include "util/arena.h"

#define assert_near(a, b, tol) assert_true(fabs((double)(a) - (double)(b)) <= (tol))

struct lx {
	struct arena *a;
	struct names *nm;
	struct lex_out o;
	int nerr;
	int stop_after; /* the callback asks to stop after this many (0: never) */
	unsigned eline, ecol;
	char emsg[200];
};

static int on_err(void *user, unsigned file, unsigned line, unsigned col, const char *msg)
{
	struct lx *x = user;
	(void)file;
	if (!x->nerr) {
		x->eline = line;
		x->ecol = col;
		snprintf(x->emsg, sizeof x->emsg, "%s", msg);
	}
	x->nerr++;
	return x->nerr >= x->stop_after && x->stop_after > 0;
}

static void lx_run(struct lx *x, const char *text, size_t len, int bom)
{
	memset(x, 0, sizeof *x);
	x->a = arena_new();
	x->nm = names_new(x->a);
	lex_text(text, len, 0, bom, x->a, x->nm, on_err, x, &x->o);
}

static void lx_free(struct lx *x)
{
	free(x->o.tok);
	arena_free(x->a);
}

static void lex_numbers__povray_forms__give_the_values_povray_reads(void **state)
{
	static const double want[] = { 0.5, 1, 1000, 0.01, 100, 7, 20, 2 };
	struct lx x;
	size_t i;
	(void)state;
	lx_run(&x, ".5 1. 1e3 1E-2 1.e2 007 2e+1 2e", 31, 0);
	assert_int_equal(x.nerr, 0);
	assert_int_equal(x.o.n, 9);
	for (i = 0; i < 8; i++) {
		assert_int_equal(x.o.tok[i].kind, TK_NUM);
		assert_near(x.o.tok[i].u.num, want[i], 1e-15);
	}
	assert_int_equal(x.o.tok[8].kind, TK_EOF);
	lx_free(&x);
}

static void lex_number__hex_prefix__is_zero_then_identifier(void **state)
{
	struct lx x;
	(void)state;
	lx_run(&x, "0x10", 4, 0);
	assert_int_equal(x.o.tok[0].kind, TK_NUM);
	assert_int_equal(x.o.tok[1].kind, TK_WORD);
	assert_string_equal(x.o.tok[1].u.name->s, "x10");
	lx_free(&x);
}

static void lex_number__two_dots__is_a_located_error(void **state)
{
	struct lx x;
	(void)state;
	lx_run(&x, "a 1.2.3", 7, 0);
	assert_int_equal(x.nerr, 1);
	assert_int_equal(x.ecol, 3);
	lx_free(&x);
}

static void lex_number__overflowing_literal__is_an_error(void **state)
{
	struct lx x;
	(void)state;
	lx_run(&x, "1e999", 5, 0);
	assert_int_equal(x.nerr, 1);
	assert_int_equal(x.o.tok[0].kind, TK_ERROR);
	lx_free(&x);
}

static void lex_period__not_followed_by_digit__is_a_token(void **state)
{
	struct lx x;
	(void)state;
	lx_run(&x, "V.x repeat.5", 12, 0);
	assert_int_equal(x.o.tok[1].kind, TK_PUNCT);
	assert_int_equal(x.o.tok[1].ch, '.');
	assert_int_equal(x.o.tok[3].kind, TK_WORD);
	assert_int_equal(x.o.tok[4].kind, TK_NUM);
	assert_near(x.o.tok[4].u.num, 0.5, 0);
	lx_free(&x);
}

static void lex_comments__nested_block_comment__is_skipped_whole(void **state)
{
	struct lx x;
	const char *t = "a /* x /* y */ z */ b // c\nd";
	(void)state;
	lx_run(&x, t, strlen(t), 0);
	assert_int_equal(x.nerr, 0);
	assert_int_equal(x.o.n, 4);
	assert_string_equal(x.o.tok[1].u.name->s, "b");
	assert_string_equal(x.o.tok[2].u.name->s, "d");
	assert_int_equal(x.o.tok[2].line, 2);
	lx_free(&x);
}

static void lex_comments__unclosed_block__reports_where_it_opened(void **state)
{
	struct lx x;
	const char *t = "a\n  /* x /* y */\n";
	(void)state;
	lx_run(&x, t, strlen(t), 0);
	assert_int_equal(x.nerr, 1);
	assert_int_equal(x.eline, 2);
	assert_int_equal(x.ecol, 3);
	lx_free(&x);
}

static void lex_lines__cr_crlf_lfcr__each_count_one_line(void **state)
{
	struct lx x;
	const char t[] = "a\r\nb\rc\n\rd\ne";
	(void)state;
	lx_run(&x, t, sizeof t - 1, 0);
	assert_int_equal(x.o.tok[1].line, 2);
	assert_int_equal(x.o.tok[2].line, 3);
	assert_int_equal(x.o.tok[3].line, 4);
	assert_int_equal(x.o.tok[4].line, 5);
	assert_int_equal(x.o.tok[4].col, 1);
	lx_free(&x);
}

static void lex_bom__main_file__skips_leading_high_bytes(void **state)
{
	struct lx x;
	const char t[] = "\xef\xbb\xbfsphere";
	(void)state;
	lx_run(&x, t, sizeof t - 1, 1);
	assert_int_equal(x.nerr, 0);
	assert_int_equal(x.o.tok[0].kind, TK_WORD);
	assert_int_equal(x.o.tok[0].u.name->kw, KW_sphere);
	lx_free(&x);
	lx_run(&x, t, sizeof t - 1, 0);
	assert_true(x.nerr > 0);
	lx_free(&x);
}

static void lex_strings__escaped_quote__is_reduced_and_others_kept(void **state)
{
	struct lx x;
	const char t[] = "\"a\\\"b\\n\"";
	(void)state;
	lx_run(&x, t, sizeof t - 1, 0);
	assert_int_equal(x.o.tok[0].kind, TK_STR);
	assert_string_equal(x.o.tok[0].u.str->s, "a\"b\\n");
	lx_free(&x);
}

static void lex_strings__unterminated__is_an_error(void **state)
{
	struct lx x;
	(void)state;
	lx_run(&x, "x \"abc", 6, 0);
	assert_int_equal(x.nerr, 1);
	assert_int_equal(x.ecol, 3);
	lx_free(&x);
	lx_run(&x, "\"ab\\\ncd\"", 8, 0);
	assert_true(x.nerr >= 1);
	lx_free(&x);
}

static void lex_strings__longer_than_255__is_an_error(void **state)
{
	struct lx x;
	char t[300];
	(void)state;
	t[0] = '"';
	memset(t + 1, 'a', 256);
	t[257] = '"';
	lx_run(&x, t, 258, 0);
	assert_int_equal(x.nerr, 1);
	lx_free(&x);
	t[256] = '"';
	lx_run(&x, t, 257, 0);
	assert_int_equal(x.nerr, 0);
	lx_free(&x);
}

static void lex_punctuation__two_char_operators__are_single_tokens(void **state)
{
	struct lx x;
	(void)state;
	lx_run(&x, "<= >= != == #", 13, 0);
	assert_int_equal(x.o.tok[0].kind, TK_LE);
	assert_int_equal(x.o.tok[1].kind, TK_GE);
	assert_int_equal(x.o.tok[2].kind, TK_NE);
	assert_int_equal(x.o.tok[3].ch, '=');
	assert_int_equal(x.o.tok[4].ch, '=');
	assert_int_equal(x.o.tok[5].kind, TK_HASH);
	lx_free(&x);
}

static void lex_illegal_byte__is_reported_with_its_column(void **state)
{
	struct lx x;
	(void)state;
	lx_run(&x, "ab \x01", 4, 0);
	assert_int_equal(x.nerr, 1);
	assert_int_equal(x.ecol, 4);
	lx_free(&x);
}

static void lex_errors__callback_asking_to_stop__ends_the_scan(void **state)
{
	struct lx x;
	const char t[] = "\001 \002 \003 \004 a";
	(void)state;
	memset(&x, 0, sizeof x);
	x.stop_after = 2;
	x.a = arena_new();
	x.nm = names_new(x.a);
	lex_text(t, sizeof t - 1, 0, 0, x.a, x.nm, on_err, &x, &x.o);
	assert_int_equal(x.nerr, 2);
	assert_int_equal(x.o.tok[x.o.n - 1].kind, TK_EOF);
	assert_int_not_equal(x.o.tok[x.o.n - 2].kind, TK_WORD);
	lx_free(&x);
}

static void lex_keywords__all_498_reserved_words__are_recognised(void **state)
{
	int k;
	(void)state;
	assert_int_equal(KW_COUNT, 498);
	for (k = 0; k < KW_COUNT; k++)
		assert_int_equal(kw_lookup(kw_name(k), strlen(kw_name(k))), k);
	assert_int_equal(kw_lookup("Sphere", 6), KW_NONE);
	assert_int_equal(kw_lookup("grey", 4), KW_NONE);
}

static void lex_identifiers__same_spelling__are_interned_once(void **state)
{
	struct lx x;
	(void)state;
	lx_run(&x, "Foo bar Foo", 11, 0);
	assert_ptr_equal(x.o.tok[0].u.name, x.o.tok[2].u.name);
	assert_ptr_not_equal(x.o.tok[0].u.name, x.o.tok[1].u.name);
	assert_int_equal(x.o.tok[0].u.name->kw, KW_NONE);
	lx_free(&x);
}

/* ---- linear time and wide file indices (issue 21) ---------------------- */

static void lex_file_index__past_65535__is_kept_whole(void **state)
{
	struct arena *a = arena_new();
	struct names *nm = names_new(a);
	struct lex_out o;
	(void)state;
	lex_text("a b", 3, 70001, 0, a, nm, NULL, NULL, &o);
	assert_int_equal(o.n, 3);
	assert_int_equal(o.tok[0].file, 70001);
	assert_int_equal(o.tok[2].file, 70001);
	free(o.tok);
	arena_free(a);
}

/* NUL bytes are blanks; in a string literal they are kept, wherever the
 * literal lies in the scanner's buffer */
static void lex_nul_bytes__runs_and_in_strings__are_read_as_before(void **state)
{
	size_t n = 300000, i, k = 0, nstr = 0;
	char *t = malloc(n + 64);
	struct lx x;
	(void)state;
	memset(t, 0, n);
	for (i = 1000; i + 20 < n; i += 7919) { /* strings "a\0b" scattered over NUL runs */
		memcpy(t + i, "\"a\0b\"", 5);
		nstr++;
	}
	memcpy(t + n, "\nword", 5);
	lx_run(&x, t, n + 5, 0);
	assert_int_equal(x.nerr, 0);
	for (i = 0; i < x.o.n; i++) {
		if (x.o.tok[i].kind == TK_STR) {
			assert_int_equal(x.o.tok[i].u.str->len, 3);
			assert_memory_equal(x.o.tok[i].u.str->s, "a\0b", 3);
			k++;
		}
	}
	assert_int_equal(k, nstr);
	assert_int_equal(x.o.tok[x.o.n - 2].kind, TK_WORD);
	assert_int_equal(x.o.tok[x.o.n - 2].line, 2);
	assert_int_equal(x.o.tok[x.o.n - 2].col, 1);
	lx_free(&x);
	free(t);
}

/* the least CPU time of 3 scans of text */
static double lex_cpu(const char *text, size_t len)
{
	double best = 1e30;
	int r;
	for (r = 0; r < 3; r++) {
		struct lx x;
		clock_t c0 = clock();
		double d;
		lx_run(&x, text, len, 0);
		d = (double)(clock() - c0) / CLOCKS_PER_SEC;
		assert_int_equal(x.nerr, 0);
		lx_free(&x);
		if (d < best)
			best = d;
	}
	return best;
}

/* 4 times the text: less than 8 times the time (quadratic: 16); the 20 ms
 * are the clock's granularity, not a deadline */
static void lex_scaling(int fill, const char *head, size_t small)
{
	size_t big = 4 * small, h = strlen(head);
	char *t = malloc(big + h + 16);
	double t1, t4;
	memcpy(t, head, h);
	memset(t + h, fill, small);
	memcpy(t + h + small, "\nx", 3);
	t1 = lex_cpu(t, h + small + 2);
	memset(t + h, fill, big);
	memcpy(t + h + big, "\nx", 3);
	t4 = lex_cpu(t, h + big + 2);
	free(t);
	if (!(t4 < 8 * t1 + 0.02))
		fail_msg("%zu bytes: %.3f s, %zu bytes: %.3f s", small, t1, big, t4);
}

static void lex_time__long_comment_line__is_linear(void **state)
{
	(void)state;
	lex_scaling('x', "//", (size_t)2 << 20);
}

static void lex_time__nul_run__is_linear(void **state)
{
	(void)state;
	lex_scaling(0, "", (size_t)1 << 19);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(lex_numbers__povray_forms__give_the_values_povray_reads),
		cmocka_unit_test(lex_file_index__past_65535__is_kept_whole),
		cmocka_unit_test(lex_nul_bytes__runs_and_in_strings__are_read_as_before),
		cmocka_unit_test(lex_time__long_comment_line__is_linear),
		cmocka_unit_test(lex_time__nul_run__is_linear),
		cmocka_unit_test(lex_number__hex_prefix__is_zero_then_identifier),
		cmocka_unit_test(lex_number__two_dots__is_a_located_error),
		cmocka_unit_test(lex_number__overflowing_literal__is_an_error),
		cmocka_unit_test(lex_period__not_followed_by_digit__is_a_token),
		cmocka_unit_test(lex_comments__nested_block_comment__is_skipped_whole),
		cmocka_unit_test(lex_comments__unclosed_block__reports_where_it_opened),
		cmocka_unit_test(lex_lines__cr_crlf_lfcr__each_count_one_line),
		cmocka_unit_test(lex_bom__main_file__skips_leading_high_bytes),
		cmocka_unit_test(lex_strings__escaped_quote__is_reduced_and_others_kept),
		cmocka_unit_test(lex_strings__unterminated__is_an_error),
		cmocka_unit_test(lex_strings__longer_than_255__is_an_error),
		cmocka_unit_test(lex_punctuation__two_char_operators__are_single_tokens),
		cmocka_unit_test(lex_illegal_byte__is_reported_with_its_column),
		cmocka_unit_test(lex_errors__callback_asking_to_stop__ends_the_scan),
		cmocka_unit_test(lex_keywords__all_498_reserved_words__are_recognised),
		cmocka_unit_test(lex_identifiers__same_spelling__are_interned_once),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
