/* main.c - strahl-mpi: strahl render across the ranks of an MPI job.
 *
 *   mpirun -np N strahl-mpi render [strahl render's options, POV-Ray
 *                                   switches, INI files] SCENE
 *
 * Every rank reads the same command line, compiles and lowers the scene
 * itself, and takes units of work from rank 0's queue (work.c): whole
 * frames when an animation has at least as many frames as there are ranks
 * (frames.c), else tiles of each frame (tiles.c).  Each rank renders with
 * its own OpenMP threads (--threads, OMP_NUM_THREADS).  Exit status as
 * strahl render's, the same on every rank. */
#include <fcntl.h>
#include <mpi.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "mpi/smpi.h"
#include "util/atomic.h"

#define STRAHL_VERSION "0.1.0"

#if defined(__SANITIZE_ADDRESS__)
/* Open MPI leaks at MPI_Finalize, much of it from plugins it has unloaded
 * by then (no names left to suppress): LeakSanitizer is off in strahl-mpi
 * (SANITIZE=address); strahl and the unit tests check the shared code. */
const char *__asan_default_options(void);
const char *__asan_default_options(void) { return "detect_leaks=0"; }
#endif

static const char mpi_help[] =
	"Usage: mpirun [-np N] strahl-mpi render [OPTION | +SWITCH | KEY=VALUE | FILE.ini]... [FILE]\n"
	"Render a picture or an animation with strahl across the ranks of an MPI job:\n"
	"the same options as 'strahl render' (see strahl render --help), the same\n"
	"picture byte for byte.  Rank 0 hands out tiles of a frame, or whole frames\n"
	"of an animation that has at least as many frames as ranks; each rank\n"
	"renders with --threads (or OMP_NUM_THREADS) threads.\n\n"
	"  -h, --help     show this help\n"
	"      --version  show the version\n\n"
	"Exit status: 0 success, 1 errors in the scene, 2 usage errors,\n"
	"3 I/O or system errors, 128+N stopped by signal N (130 SIGINT, 143 SIGTERM).\n";

int compile_everywhere(struct mpi_job *m, struct compile_result *cr, bool check_only)
{
	struct job *j = m->j;
	char *text = NULL;
	size_t len = 0;
	FILE *mem = m->rank || check_only ? open_memstream(&text, &len) : NULL;
	bool ok = compile_job(j, cr, mem);
	if (mem)
		fclose(mem);
	int rc = ok ? 0 : cr->oom || cr->io_error ? EXIT_IO : EXIT_SCENE;
	if (app_interrupted)
		rc = EXIT_INTERRUPTED;
	int bad = all_ok(rc == 0), worst = rc;
	MPI_Allreduce(&rc, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
	if (m->rank == 0 && check_only && rc && text)
		fwrite(text, 1, len, stderr);
	if (bad > 0 && m->rank == bad) {
		if (text)
			fwrite(text, 1, len, stderr);
		fprintf(stderr, "%s: error: rank %d could not compile '%s', which rank 0 compiled; nothing was "
			"written\n", progname, bad, j->co.path);
	}
	free(text);
	return worst;
}

/* The command line on every rank; only rank 0 says what is wrong with it
 * (every rank would say the same).  0, or an exit status; *done: --help. */
static int read_job(struct mpi_job *m, int argc, char **argv, bool *done)
{
	int saved[2] = { -1, -1 };
	if (m->rank != 0) {
		int null = open("/dev/null", O_WRONLY);
		fflush(stdout);
		fflush(stderr);
		for (int fd = 1; fd <= 2 && null >= 0; fd++) {
			saved[fd - 1] = dup(fd);
			dup2(null, fd);
		}
		if (null >= 0)
			close(null);
	}
	int rc = args_read(m->j, argc, argv, done);
	if (!rc && !*done)
		rc = job_settle(m->j);
	if (!rc && !*done)
		rc = anim_resolve(m->j, &m->fr);
	if (m->rank != 0) {
		fflush(stdout);
		fflush(stderr);
		for (int fd = 1; fd <= 2; fd++)
			if (saved[fd - 1] >= 0) {
				dup2(saved[fd - 1], fd);
				close(saved[fd - 1]);
			}
	}
	int bad = all_ok(rc == 0), worst = rc;
	MPI_Allreduce(&rc, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
	if (bad > 0 && m->rank == 0)
		fprintf(stderr, "%s: error: rank %d was given a command line that rank 0 accepted and it did not\n",
			progname, bad);
	return worst;
}

/* The summary of strahl render, once: the rays, tests and CPU time of every
 * rank added up, the threads of every rank counted, the phases' wall
 * clock as rank 0 saw it. */
static void print_summary(struct mpi_job *m)
{
	struct render_stats *st = &m->ft.st;
	uint64_t v[6] = { st->rays_camera, st->rays_shadow, st->rays_reflected, st->rays_refracted,
			  st->tests_bvh_node, st->tests_primitive };
	uint64_t s[6];
	MPI_Reduce(v, s, 6, MPI_UINT64_T, MPI_SUM, 0, MPI_COMM_WORLD);
	double d[2] = { m->ft.cpu, st->seconds_render }, ds[2];
	MPI_Reduce(d, ds, 2, MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
	if (m->rank != 0)
		return;
	st->rays_camera = s[0], st->rays_shadow = s[1], st->rays_reflected = s[2], st->rays_refracted = s[3];
	st->tests_bvh_node = s[4], st->tests_primitive = s[5];
	m->ft.cpu = ds[0];
	st->seconds_render = ds[1];
	m->ft.threads = (m->j->ro.threads > 0 ? m->j->ro.threads : omp_get_max_threads()) * m->size;
	if (m->frames_done > 0)
		summary_print(m->j, &m->ft, m->frames_done);
}

static int mpi_render(struct mpi_job *m, int argc, char **argv)
{
	bool done = false;
	int rc = read_job(m, argc, argv, &done);
	if (rc || done)
		return rc;
	struct job *j = m->j;
	if (m->rank == 0)
		streams_start(&j->streams);
	long nframes = m->fr.last - m->fr.first + 1;
	if (m->fr.animated && nframes >= m->size)
		rc = mpi_frames(m);
	else
		rc = mpi_tiles(m);
	bool show = j->stats || (!j->quiet && isatty(2));
	int any = show;
	MPI_Bcast(&any, 1, MPI_INT, 0, MPI_COMM_WORLD);
	if (any)
		print_summary(m);
	return rc;
}

int main(int argc, char **argv)
{
	int provided = 0;
	if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
		fprintf(stderr, "strahl-mpi: error: MPI could not start\n");
		return EXIT_IO;
	}
	struct mpi_job m;
	memset(&m, 0, sizeof m);
	MPI_Comm_rank(MPI_COMM_WORLD, &m.rank);
	MPI_Comm_size(MPI_COMM_WORLD, &m.size);
	progname = "strahl-mpi";
	atomic_install_signal_cleanup(&app_interrupted);
	int rc;
	const char *cmd = argc > 1 ? argv[1] : "";
	if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0) {
		if (m.rank == 0)
			fputs(mpi_help, stdout);
		rc = 0;
	} else if (strcmp(cmd, "--version") == 0) {
		if (m.rank == 0)
			printf("strahl-mpi %s (MPI ranks: %d)\n", STRAHL_VERSION, m.size);
		rc = 0;
	} else if (strcmp(cmd, "render") == 0) {
		struct job j;
		job_init(&j, "render ");
		m.j = &j;
		rc = mpi_render(&m, argc - 1, argv + 1);
	} else {
		if (m.rank == 0) {
			if (argc < 2)
				fputs(mpi_help, stderr);
			else
				fprintf(stderr, "strahl-mpi: error: unknown command '%s' (strahl-mpi render ...)\n", cmd);
		}
		rc = EXIT_USAGE;
	}
	MPI_Finalize();
	return app_exit_status(rc); /* 128 + the signal, as strahl */
}
