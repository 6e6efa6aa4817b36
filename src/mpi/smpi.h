/* smpi.h - what strahl-mpi's files share (src/mpi, the application layer:
 * the job, the pipeline and the writers come from src/app).
 *
 * The work is cut into units, handed out by rank 0 from one queue as the
 * ranks ask (work.c): whole frames of an animation (each written by the
 * rank that rendered it), or tiles of one frame (tiles.c: rectangles of the
 * renderer's blocks, gathered and written by rank 0). */
#ifndef STRAHL_MPI_SMPI_H
#define STRAHL_MPI_SMPI_H

#include <stdbool.h>
#include <stddef.h>

#include "app/app.h"

struct mpi_job {
	int rank, size;
	struct job *j;
	struct frames fr;
	struct frame_times ft; /* this rank's */
	long frames_done;      /* this rank's (frame mode) */
};

/* One round of work: n units, run by every rank as rank 0 hands them out.
 * run() does unit u on this rank: 0 or an exit status; in a round with
 * pixels, *px and *npx are the unit's floats, sent to rank 0 and given to
 * gather() there (rank 0's own units are run and gathered in a thread of
 * rank 0 beside the queue). */
struct round {
	long n;
	bool pixels;
	int (*run)(struct round *r, long u, const float **px, size_t *npx);
	void (*gather)(struct round *r, long u, const float *px, size_t npx);
	void *ud;
	/* after the round, on rank 0 */
	long failed_unit;
	int failed_rank;
};

/* The round on every rank: 0 when every unit succeeded on every rank, else
 * the first failure's exit status (the same on every rank); rank 0's
 * failed_unit and failed_rank say which. */
int round_run(struct mpi_job *m, struct round *r);
/* Compile the job on every rank, the diagnostics shown by rank 0 (or by
 * the one rank that failed where rank 0 did not); check_only: rank 0 shows
 * them only when it failed (the frame is compiled again to render it).
 * 0 or the worst exit status, the same on every rank. */
int compile_everywhere(struct mpi_job *m, struct compile_result *cr, bool check_only);
/* Rank 0's *v to every rank, waiting without spinning (rank 0 may be
 * writing a file meanwhile). */
void bcast_int(int *v);
/* Every rank's flag: the lowest rank whose ok is false, or -1. */
int all_ok(bool ok);

/* Frame mode and tile mode (frames.c, tiles.c): exit status. */
int mpi_frames(struct mpi_job *m);
int mpi_tiles(struct mpi_job *m);

#endif
