/* clock.h - now and datetime(): the evaluator's wall-clock built-ins. */
#ifndef STRAHL_EVAL_CLOCK_H
#define STRAHL_EVAL_CLOCK_H

#include <stddef.h>

/* days since 2000-01-01 00:00 UTC, with the fraction of the day */
double eval_now(void);
/* the instant `days` after 2000-01-01 00:00 UTC as strftime(fmt) writes it
 * in UTC (fmt NULL: "%Y-%m-%d %H:%M:%SZ"): its length, or 0 when the
 * instant lies outside the years 1 to 9999, fmt is empty or the text does
 * not fit cap bytes */
size_t eval_datetime(char *out, size_t cap, double days, const char *fmt);

#endif
