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

void team_starting(bool on);

#endif
