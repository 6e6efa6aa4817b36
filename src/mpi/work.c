/* work.c - one dynamic queue of units on rank 0.
 *
 * Rank 0's main thread is the queue: it answers each rank's "done with U,
 * status S; next?" with the next unit, or -1 when none is left or a unit
 * failed.  A thread of rank 0 takes units from the same queue and runs
 * them, so rank 0 renders too (only the main thread calls MPI: the
 * FUNNELED level).  Slow and fast ranks finish together: no rank is given
 * a second unit before it asks.  At the end rank 0 broadcasts the round's
 * status, so every rank leaves with the same one. */
#include <mpi.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "mpi/smpi.h"
#include "util/atomic.h"

enum { TAG_ASK = 11, TAG_PIX = 12, TAG_GO = 13 };

struct queue {
	pthread_mutex_t mu;
	struct round *r;
	long next;
	int fail_rc, fail_rank;
	long fail_unit;
	bool local_done;
};

static long take(struct queue *q)
{
	pthread_mutex_lock(&q->mu);
	long u = -1;
	if (!q->fail_rc && !app_interrupted && q->next < q->r->n)
		u = q->next++;
	pthread_mutex_unlock(&q->mu);
	return u;
}

static void report(struct queue *q, int rank, long u, int rc)
{
	pthread_mutex_lock(&q->mu);
	if (rc && !q->fail_rc) {
		q->fail_rc = rc;
		q->fail_rank = rank;
		q->fail_unit = u;
	}
	pthread_mutex_unlock(&q->mu);
}

static void *local_main(void *arg)
{
	struct queue *q = arg;
	struct round *r = q->r;
	for (long u; (u = take(q)) >= 0;) {
		const float *px = NULL;
		size_t npx = 0;
		int rc = r->run(r, u, &px, &npx);
		if (!rc && r->pixels)
			r->gather(r, u, px, npx);
		report(q, 0, u, rc);
	}
	pthread_mutex_lock(&q->mu);
	q->local_done = true;
	pthread_mutex_unlock(&q->mu);
	return NULL;
}

static void nap(void)
{
	struct timespec ts = { 0, 200000 }; /* 0.2 ms */
	nanosleep(&ts, NULL);
}

/* Wait for a request without spinning: MPI's blocking calls poll at full
 * speed, which takes a core from the ranks still rendering beside it. */
static void wait_quietly(MPI_Request *rq)
{
	for (int done = 0;;) {
		MPI_Test(rq, &done, MPI_STATUS_IGNORE);
		if (done)
			return;
		nap();
	}
}

/* A rank's "done with msg[0] (status msg[1])": its pixels into the
 * picture, then the next unit for it; false when it was told to stop. */
static bool serve(struct queue *q, int src, const int msg[2])
{
	struct round *r = q->r;
	if (msg[0] >= 0 && msg[1] == 0 && r->pixels) {
		MPI_Status st;
		int n = 0;
		MPI_Probe(src, TAG_PIX, MPI_COMM_WORLD, &st);
		MPI_Get_count(&st, MPI_FLOAT, &n);
		float *px = malloc((size_t)n * sizeof *px + 1);
		if (!px) {
			fprintf(stderr, "%s: error: out of memory for the pixels of rank %d\n", progname, src);
			exit(EXIT_IO);
		}
		MPI_Recv(px, n, MPI_FLOAT, src, TAG_PIX, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
		r->gather(r, msg[0], px, (size_t)n);
		free(px);
	}
	if (msg[0] >= 0)
		report(q, src, msg[0], msg[1]);
	long u = take(q);
	int go = (int)u;
	MPI_Send(&go, 1, MPI_INT, src, TAG_GO, MPI_COMM_WORLD);
	return u >= 0;
}

/* Rank 0: the queue until every rank has been told to stop and the local
 * thread is through; the round's status.  Interrupted (SIGINT, SIGTERM),
 * the queue stops handing out and waits at most 3 s for the ranks to
 * answer: the launcher that sent the signal ends them anyway. */
static int queue_main(struct mpi_job *m, struct round *r, bool *abandoned)
{
	struct queue q;
	memset(&q, 0, sizeof q);
	pthread_mutex_init(&q.mu, NULL);
	q.r = r;
	pthread_t th;
	bool threaded = pthread_create(&th, NULL, local_main, &q) == 0;
	if (!threaded)
		local_main(&q);
	int active = m->size - 1;
	double t_int = 0;
	*abandoned = false;
	while (active > 0) {
		if (app_interrupted) {
			if (t_int == 0)
				t_int = now_seconds();
			else if (now_seconds() - t_int > 3) {
				*abandoned = true;
				break;
			}
		}
		int flag = 0;
		MPI_Status st;
		MPI_Iprobe(MPI_ANY_SOURCE, TAG_ASK, MPI_COMM_WORLD, &flag, &st);
		if (!flag) {
			nap();
			continue;
		}
		int msg[2];
		MPI_Recv(msg, 2, MPI_INT, st.MPI_SOURCE, TAG_ASK, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
		if (!serve(&q, st.MPI_SOURCE, msg))
			active--;
	}
	if (threaded)
		pthread_join(th, NULL);
	pthread_mutex_destroy(&q.mu);
	r->failed_unit = q.fail_unit;
	r->failed_rank = q.fail_rank;
	if (app_interrupted && !q.fail_rc)
		return EXIT_INTERRUPTED;
	return q.fail_rc;
}

static void worker_main(struct round *r)
{
	int msg[2] = { -1, 0 };
	const float *px = NULL;
	size_t npx = 0;
	for (;;) {
		MPI_Send(msg, 2, MPI_INT, 0, TAG_ASK, MPI_COMM_WORLD);
		if (msg[0] >= 0 && msg[1] == 0 && r->pixels)
			MPI_Send(px, (int)npx, MPI_FLOAT, 0, TAG_PIX, MPI_COMM_WORLD);
		int go;
		MPI_Request rq;
		MPI_Irecv(&go, 1, MPI_INT, 0, TAG_GO, MPI_COMM_WORLD, &rq);
		wait_quietly(&rq);
		if (go < 0)
			return;
		msg[0] = go;
		msg[1] = r->run(r, go, &px, &npx);
	}
}

int round_run(struct mpi_job *m, struct round *r)
{
	int rc = 0;
	r->failed_unit = -1;
	r->failed_rank = -1;
	if (m->rank == 0) {
		bool abandoned;
		rc = queue_main(m, r, &abandoned);
		if (abandoned) {
			/* a rank did not answer: it is gone, or stuck; the
			 * job ends here without the collective goodbye */
			fprintf(stderr, "%s: interrupted; a rank did not stop within 3 s and the job ends "
				"without it; no unfinished picture was written\n", progname);
			fflush(NULL);
			atomic_cleanup_all();
			_exit(app_exit_status(EXIT_INTERRUPTED));
		}
	} else {
		worker_main(r);
	}
	bcast_int(&rc);
	return rc;
}

void bcast_int(int *v)
{
	MPI_Request rq;
	MPI_Ibcast(v, 1, MPI_INT, 0, MPI_COMM_WORLD, &rq);
	wait_quietly(&rq);
}

int all_ok(bool ok)
{
	int me = 0, size = 1, low;
	MPI_Comm_rank(MPI_COMM_WORLD, &me);
	MPI_Comm_size(MPI_COMM_WORLD, &size);
	int v = ok ? size : me;
	MPI_Allreduce(&v, &low, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
	return low == size ? -1 : low;
}
