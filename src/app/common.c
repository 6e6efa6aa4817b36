/* common.c - the application layer's small helpers: messages, number
 * parsing, clocks, memory kept until exit, picture formats by name. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include "app/app.h"
#include "util/arena.h"
#include "util/atomic.h"

const char *progname = "strahl";
volatile sig_atomic_t app_interrupted;

void usage_error(const char *cmd, const char *fmt, ...)
{
	va_list ap;
	fprintf(stderr, "%s: error: ", progname);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fprintf(stderr, "\nTry '%s %s--help' for more information.\n", progname, cmd ? cmd : "");
}

void app_warning(const char *fmt, ...)
{
	va_list ap;
	fprintf(stderr, "%s: warning: ", progname);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
}

static bool stdout_reported;

int app_stdout_done(const char *what)
{
	errno = 0;
	bool bad = ferror(stdout) != 0;
	if (fflush(stdout) == 0 && !bad && !ferror(stdout))
		return 0;
	int e = errno;
	if (!stdout_reported)
		fprintf(stderr, "%s: error: cannot write %s to standard output%s%s\n", progname, what,
			e ? ": " : "", e ? strerror(e) : "");
	stdout_reported = true;
	return EXIT_IO;
}

void app_close_stdout(void)
{
	if (app_stdout_done("the output") != 0) {
		fflush(stderr);
		_exit(EXIT_IO);
	}
	if (fclose(stdout) != 0 && !stdout_reported) {
		fprintf(stderr, "%s: error: cannot write the output to standard output: %s\n", progname,
			strerror(errno));
		_exit(EXIT_IO);
	}
}

int app_exit_status(int rc)
{
	int sig = atomic_signal_seen();
	return rc == EXIT_INTERRUPTED && sig > 0 ? 128 + sig : rc;
}

static char allowed_text[200];

void app_allowed(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(allowed_text, sizeof allowed_text, fmt, ap);
	va_end(ap);
}

const char *app_allowed_take(void)
{
	static char out[sizeof allowed_text];
	memcpy(out, allowed_text, sizeof out);
	allowed_text[0] = '\0';
	return out[0] ? out : NULL;
}

bool parse_int(const char *s, long lo, long hi, long *out)
{
	char *end;
	errno = 0;
	long v = strtol(s, &end, 10);
	if (errno || end == s || *end || v < lo || v > hi)
		return false;
	*out = v;
	return true;
}

bool parse_double(const char *s, double *out)
{
	char *end;
	errno = 0;
	double v = strtod(s, &end);
	if (errno || end == s || *end || !isfinite(v))
		return false;
	*out = v;
	return true;
}

/* user + system CPU seconds of the process so far (all threads) */
double cpu_seconds(void)
{
	struct rusage ru;
	if (getrusage(RUSAGE_SELF, &ru) != 0)
		return 0;
	return (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec + (double)ru.ru_stime.tv_sec +
	       1e-6 * (double)ru.ru_stime.tv_usec;
}

double now_seconds(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void **owned;
static size_t nowned;

static void owned_release(void)
{
	for (size_t i = 0; i < nowned; i++)
		free(owned[i]);
	free(owned);
	owned = NULL;
	nowned = 0;
}

void *own(void *old, void *p)
{
	for (size_t i = 0; i < nowned && old; i++)
		if (owned[i] == old) {
			owned[i] = p;
			return p;
		}
	if (nowned == 0)
		atexit(owned_release);
	void **grown = realloc(owned, (nowned + 1) * sizeof *owned);
	if (!grown)
		oom_fail();
	owned = grown;
	owned[nowned++] = p;
	return p;
}

static const char *const format_ext[] = {
	[OUT_PNG] = ".png", [OUT_EXR] = ".exr", [OUT_TGA] = ".tga", [OUT_TGA_RLE] = ".tga",
	[OUT_PPM] = ".ppm", [OUT_HDR] = ".hdr", [OUT_BMP] = ".bmp", [OUT_JPEG] = ".jpg",
};

const char *out_format_ext(enum out_format f)
{
	return format_ext[f];
}

bool out_format_from_path(const char *path, enum out_format *f)
{
	const char *dot = strrchr(path, '.');
	if (!dot || strchr(dot, '/'))
		return false;
	for (int i = OUT_PNG; i <= OUT_JPEG; i++)
		if (i != OUT_TGA_RLE && strcasecmp(dot, format_ext[i]) == 0) {
			*f = (enum out_format)i;
			return true;
		}
	if (strcasecmp(dot, ".jpeg") == 0) {
		*f = OUT_JPEG;
		return true;
	}
	return false;
}
