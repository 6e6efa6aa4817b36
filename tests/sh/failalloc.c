/* failalloc.c - an LD_PRELOAD allocation fault injector for the shell tests
 * (hostile_oom.sh, formats_povray.sh): with STRAHL_FAIL_AFTER=N the first
 * N allocations succeed and every one after fails with ENOMEM. */
#include <errno.h>
#include <stddef.h>
#include <stdlib.h>
void *__libc_malloc(size_t);
void *__libc_calloc(size_t, size_t);
void *__libc_realloc(void *, size_t);
static long left = -2;
static int fail_now(void)
{
	if (left == -2) {
		const char *e = getenv("STRAHL_FAIL_AFTER");
		left = e ? atol(e) : -1;
	}
	if (left < 0)
		return 0;
	if (left == 0) {
		errno = ENOMEM;
		return 1;
	}
	left--;
	return 0;
}
void *malloc(size_t n) { return fail_now() ? NULL : __libc_malloc(n); }
void *calloc(size_t a, size_t b) { return fail_now() ? NULL : __libc_calloc(a, b); }
void *realloc(void *p, size_t n) { return fail_now() ? NULL : __libc_realloc(p, n); }
