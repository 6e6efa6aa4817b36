/* team.h - strahl's exit status when OpenMP cannot start its threads.
 *
 * Around every OpenMP parallel construct (the tracer's tiles, the BVH
 * builds): team_starting(true) just before it, team_starting(false) as the
 * first thing each thread does in it.  While it is on at exit, libgomp
 * could not start the team (it exits 1 with its own message): strahl then
 * says so and exits 3 (out of memory). */
#ifndef STRAHL_UTIL_TEAM_H
#define STRAHL_UTIL_TEAM_H

#include <stdbool.h>
#include <stddef.h>

void team_starting(bool on);

/* fn(arg, i) for i = 0 .. n - 1, each on a thread of its own with a stack
 * of `stack` bytes (at least; OMP_STACKSIZE when that asks for more), and
 * back when all have returned.  A thread that cannot start: strahl's
 * message above and exit 3. */
void team_run(int n, size_t stack, void (*fn)(void *arg, int i), void *arg);

#endif
