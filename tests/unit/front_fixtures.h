/* front_fixtures.h - compile scene text in tests and capture diagnostics.
 * Header-only (static functions) for the front end's test programs. */
#ifndef STRAHL_TESTS_FRONT_FIXTURES_H
#define STRAHL_TESTS_FRONT_FIXTURES_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "strahl/compile.h"

#define assert_near(a, b, tol)                                                              \
	do {                                                                                \
		double a_ = (a), b_ = (b), t_ = (tol);                                      \
		if (!(fabs(a_ - b_) <= t_)) {                                               \
			print_error("%s = %.17g, expected %.17g (tol %g)\n", #a, a_, b_, t_); \
			fail();                                                             \
		}                                                                           \
	} while (0)

struct fx_run {
	struct compile_result r;
	char *out;   /* diagnostics and #debug output */
	size_t len;
	bool ok;
};

static inline void fx_compile_opts(struct fx_run *x, const struct compile_opts *o0, const char *text)
{
	struct compile_opts o = *o0;
	FILE *m;
	memset(x, 0, sizeof *x);
	m = open_memstream(&x->out, &x->len);
	o.text = text;
	o.text_len = strlen(text);
	if (!o.path)
		o.path = "t.scene";
	o.diag = m;
	x->ok = strahl_compile(&o, &x->r);
	fclose(m);
}

static inline void fx_compile(struct fx_run *x, const char *text)
{
	struct compile_opts o;
	compile_opts_default(&o);
	fx_compile_opts(x, &o, text);
}

static inline void fx_release(struct fx_run *x)
{
	compile_result_release(&x->r);
	free(x->out);
}

/* The #debug output of text, which must compile. */
static inline bool fx_debug_is(const char *text, const char *want)
{
	struct fx_run x;
	bool same;
	fx_compile(&x, text);
	same = x.ok && strcmp(x.out, want) == 0;
	if (!same)
		fprintf(stderr, "ok=%d output:\n%s\nwanted:\n%s\n", x.ok, x.out, want);
	fx_release(&x);
	return same;
}

static inline bool fx_contains(const struct fx_run *x, const char *s)
{
	return x->out && strstr(x->out, s) != NULL;
}

#endif
