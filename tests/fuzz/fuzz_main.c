/* fuzz_main.c - main() of the fuzz harnesses (fuzz_lower.c, fuzz_render.c).
 *
 * libFuzzer (linked with its runtime's fuzzer_no_main part): the whole
 * driver runs on one thread with a 1 GiB stack, and every input compiles on
 * it (compile_opts.same_thread).  strahl_compile otherwise makes such a
 * thread per call, and under ASan that thread, its stack's shadow and the
 * leak check it triggers cost more than a small input's compile.
 *
 * AFL++ (-DSTRAHL_FUZZ_AFL): one input on stdin, compiled on a thread of
 * its own as the strahl command does.
 */
#include <pthread.h>
#include <signal.h>
#include <stdlib.h>

#include "fuzz_common.h"

#if defined(STRAHL_FUZZ_AFL)
int main(void)
{
	size_t n;
	uint8_t *buf = fuzz_read_all(stdin, &n);
	if (!buf)
		return 3;
	LLVMFuzzerTestOneInput(buf, n);
	free(buf);
	return 0;
}
#else
int LLVMFuzzerRunDriver(int *argc, char ***argv, int (*cb)(const uint8_t *data, size_t size));
const char *__asan_default_options(void);

/* ASan's quarantine of freed memory is 256 MiB by default: every input's
 * allocations then land on fresh pages (a page fault each 4 KiB, half of
 * a small input's time).  16 MiB still holds all one input frees, which is
 * where a use after free would be. ASAN_OPTIONS overrides it. */
const char *__asan_default_options(void)
{
	return "quarantine_size_mb=16:max_malloc_fill_size=0";
}

struct driver {
	int argc;
	char **argv;
	int rc;
};

/* libFuzzer's -timeout is a SIGALRM whose handler acts only on the thread
 * that runs the inputs: a process-directed SIGALRM taken by main() (waiting
 * in pthread_join) or by libFuzzer's RSS thread was ignored, so a slow
 * input ran on for minutes instead of being reported.  SIGALRM is blocked
 * in main() before the driver thread starts (every thread libFuzzer starts
 * inherits that) and unblocked on the driver thread alone, at its first
 * input, once libFuzzer's own threads are running. */
static int test_one(const uint8_t *data, size_t size)
{
	static int unblocked;
	if (!unblocked) {
		sigset_t s;
		sigemptyset(&s);
		sigaddset(&s, SIGALRM);
		pthread_sigmask(SIG_UNBLOCK, &s, NULL);
		unblocked = 1;
	}
	return LLVMFuzzerTestOneInput(data, size);
}

static void *driver_thread(void *arg)
{
	struct driver *d = arg;
	fuzz_same_thread = true;
	d->rc = LLVMFuzzerRunDriver(&d->argc, &d->argv, test_one);
	return NULL;
}

int main(int argc, char **argv)
{
	struct driver d = { argc, argv, 1 };
	sigset_t s;
	sigemptyset(&s);
	sigaddset(&s, SIGALRM);
	pthread_sigmask(SIG_BLOCK, &s, NULL);
	pthread_attr_t at;
	pthread_t th;
	if (pthread_attr_init(&at) != 0 || pthread_attr_setstacksize(&at, (size_t)1 << 30) != 0 ||
	    pthread_create(&th, &at, driver_thread, &d) != 0) {
		fputs("fuzz: cannot start the driver thread (1 GiB stack)\n", stderr);
		return 3;
	}
	pthread_join(th, NULL);
	return d.rc;
}
#endif
