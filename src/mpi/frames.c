/* frames.c - an animation with at least as many frames as ranks: each unit
 * is a whole frame, compiled, rendered and written (atomically) by the rank
 * that took it, through the same pipeline as strahl render. */
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mpi/smpi.h"

static int run_frame(struct round *r, long u, const float **px, size_t *npx)
{
	struct mpi_job *m = r->ud;
	struct job *j = m->j;
	long f = m->fr.first + u;
	(void)px, (void)npx;
	anim_set_clock(&j->co, &m->fr, f, j);
	const char *out = frame_output(j, &m->fr, f);
	if (j->verbose && !j->quiet)
		fprintf(stderr, "%s: rank %d: frame %ld of %ld: %s\n", progname, m->rank, f, m->fr.last,
			out ? out : "(no file)");
	int rc = pipeline_frame(j, out, f, &m->ft);
	if (!rc)
		m->frames_done++;
	return rc;
}

/* The first frame compiled on every rank, its diagnostics shown by rank 0
 * only: a scene that does not compile stops the job with one message
 * rather than one from each rank. */
static int precheck(struct mpi_job *m)
{
	struct job *j = m->j;
	anim_set_clock(&j->co, &m->fr, m->fr.first, j);
	j->co.image_width = j->ro.width;
	j->co.image_height = j->ro.height;
	struct compile_result cr;
	int rc = compile_everywhere(m, &cr, true);
	compile_result_release(&cr);
	return rc;
}

int mpi_frames(struct mpi_job *m)
{
	int rc = m->size > 1 ? precheck(m) : 0;
	if (rc)
		return rc;
	struct round r;
	memset(&r, 0, sizeof r);
	r.n = m->fr.last - m->fr.first + 1;
	r.run = run_frame;
	r.ud = m;
	rc = round_run(m, &r);
	long done = 0;
	MPI_Reduce(&m->frames_done, &done, 1, MPI_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
	m->frames_done = done;
	if (rc && m->rank == 0) {
		if (rc == EXIT_INTERRUPTED)
			fprintf(stderr, "%s: interrupted; %ld of %ld frames written\n", progname, done, r.n);
		else
			fprintf(stderr, "%s: error: frame %ld failed on rank %d; %ld of %ld frames written\n",
				progname, m->fr.first + r.failed_unit, r.failed_rank, done, r.n);
	}
	return rc;
}
