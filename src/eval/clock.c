/* clock.c - the wall-clock built-ins: now (days since 2000-01-01 00:00 UTC,
 * as POV-Ray 3.7 counts them) and datetime(days [, format]) (strftime of
 * that instant in UTC, by default "%Y-%m-%d %H:%M:%SZ"). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <string.h>
#include <time.h>

#include "eval/clock.h"

/* 2000-01-01 00:00:00 UTC in seconds since the Unix epoch */
#define EPOCH_2000 946684800.0

double eval_now(void)
{
	struct timespec ts;
	if (clock_gettime(CLOCK_REALTIME, &ts) != 0)
		return 0;
	return ((double)ts.tv_sec - EPOCH_2000 + ts.tv_nsec * 1e-9) / 86400.0;
}

size_t eval_datetime(char *out, size_t cap, double days, const char *fmt)
{
	double secs = floor(days * 86400.0 + 0.5) + EPOCH_2000;
	time_t t;
	struct tm tm;
	size_t n;
	/* time_t holds the years 1..9999 everywhere strahl runs */
	if (!(secs >= -62135596800.0 && secs <= 253402300799.0))
		return 0;
	t = (time_t)secs;
	if (!gmtime_r(&t, &tm))
		return 0;
	if (!fmt)
		fmt = "%Y-%m-%d %H:%M:%SZ";
	if (!*fmt || cap == 0)
		return 0;
	/* the format is the scene's, as POV-Ray's datetime() takes it */
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
	n = strftime(out, cap, fmt, &tm);
#pragma GCC diagnostic pop
	return n;
}
