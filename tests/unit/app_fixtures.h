/* app_fixtures.h - what the application layer's suites (test_args.c,
 * test_ini.c, ...) share: standard error captured around a call. */
#ifndef STRAHL_TESTS_APP_FIXTURES_H
#define STRAHL_TESTS_APP_FIXTURES_H

#include <stdio.h>
#include <unistd.h>

#include "app/app.h"

/* what the captured calls wrote on standard error */
static char errbuf[4096];
static int err_saved = -1;
static FILE *err_tmp;

static inline void stderr_capture(void)
{
	fflush(stderr);
	err_saved = dup(2);
	err_tmp = tmpfile();
	assert_non_null(err_tmp);
	dup2(fileno(err_tmp), 2);
}

static inline void stderr_release(void)
{
	fflush(stderr);
	dup2(err_saved, 2);
	close(err_saved);
	rewind(err_tmp);
	size_t got = fread(errbuf, 1, sizeof errbuf - 1, err_tmp);
	errbuf[got] = 0;
	fclose(err_tmp);
}

#endif
