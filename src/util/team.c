/* team.c - the guard around OpenMP's team start (team.h). */
#include "util/team.h"

#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

/* libgomp reports a team it cannot start (no memory for a thread's stack or
 * its own records) with its own message and exit(1), from inside the
 * parallel construct.  The flag is set just before the construct and cleared
 * by the first thing every thread does in it, so while it is still set at
 * exit the threads never started: say so and exit 3, strahl's status for
 * running out of memory. */
static volatile sig_atomic_t starting;
static int team_guard_installed;

static void team_guard(void)
{
	if (starting) {
		static const char msg[] =
			"strahl: error: cannot start the render threads (out of memory); try --threads 1\n";
		ssize_t w = write(2, msg, sizeof msg - 1);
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
