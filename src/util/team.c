/* team.c - the guard around OpenMP's team start (team.h). */
#include "util/team.h"

#include <limits.h>
#include <pthread.h>
#include <signal.h>
#include <stdint.h>
#include <stdlib.h>
#include <unistd.h>

#include "util/arena.h"

/* libgomp reports a team it cannot start (no memory for a thread's stack or
 * its own records) with its own message and exit(1), from inside the
 * parallel construct.  The flag is set just before the construct and cleared
 * by the first thing every thread does in it, so while it is still set at
 * exit the threads never started: say so and exit 3, strahl's status for
 * running out of memory. */
static volatile sig_atomic_t starting;
static int team_guard_installed;

static const char team_msg[] =
	"strahl: error: cannot start the render threads (out of memory); try --threads 1\n";

static void team_guard(void)
{
	if (starting) {
		ssize_t w = write(2, team_msg, sizeof team_msg - 1);
		(void)w;
		_exit(3);
	}
}

void team_starting(bool on)
{
	if (!on) {
#pragma omp atomic write
		starting = 0;
		return;
	}
#pragma omp critical(strahl_team_guard)
	{
		if (!team_guard_installed) {
			team_guard_installed = 1;
			if (atexit(team_guard) != 0)
				team_guard_installed = 0;
		}
	}
	starting = 1;
}

/* OMP_STACKSIZE as libgomp reads it: a size with an optional B, K, M or G
 * (K when none); 0 when unset or not a size. */
static size_t env_stacksize(void)
{
	const char *e = getenv("OMP_STACKSIZE");
	if (!e)
		return 0;
	char *end;
	unsigned long long v = strtoull(e, &end, 10);
	if (end == e)
		return 0;
	while (*end == ' ' || *end == '\t')
		end++;
	unsigned shift = 10;
	switch (*end) {
	case 'b': case 'B': shift = 0; end++; break;
	case 'k': case 'K': shift = 10; end++; break;
	case 'm': case 'M': shift = 20; end++; break;
	case 'g': case 'G': shift = 30; end++; break;
	default: break;
	}
	while (*end == ' ' || *end == '\t')
		end++;
	if (*end || v > (SIZE_MAX >> shift))
		return 0;
	return (size_t)v << shift;
}

struct team_job {
	void (*fn)(void *, int);
	void *arg;
	int i;
};

static void *team_entry(void *p)
{
	struct team_job *j = p;
	j->fn(j->arg, j->i);
	return NULL;
}

void team_run(int n, size_t stack, void (*fn)(void *arg, int i), void *arg)
{
	size_t env = env_stacksize(), page = (size_t)sysconf(_SC_PAGESIZE);
	if (env > stack)
		stack = env;
	if (stack < (size_t)PTHREAD_STACK_MIN)
		stack = (size_t)PTHREAD_STACK_MIN;
	if (page > 0 && page <= stack / 2)
		stack = (stack + page - 1) / page * page;
	if (n < 1)
		n = 1;
	pthread_t *th = xmalloc((size_t)n * sizeof *th);
	struct team_job *jobs = xmalloc((size_t)n * sizeof *jobs);
	pthread_attr_t at;
	bool ok = pthread_attr_init(&at) == 0;
	ok = ok && pthread_attr_setstacksize(&at, stack) == 0;
	for (int i = 0; ok && i < n; i++) {
		jobs[i] = (struct team_job){ fn, arg, i };
		ok = pthread_create(&th[i], &at, team_entry, &jobs[i]) == 0;
		if (!ok) {
			ssize_t w = write(2, team_msg, sizeof team_msg - 1);
			(void)w;
			oom_fail(); /* removes a temporary output, exits 3 */
		}
	}
	if (!ok) {
		ssize_t w = write(2, team_msg, sizeof team_msg - 1);
		(void)w;
		oom_fail();
	}
	pthread_attr_destroy(&at);
	for (int i = 0; i < n; i++)
		pthread_join(th[i], NULL);
	free(th);
	free(jobs);
}
