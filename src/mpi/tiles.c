/* tiles.c - one frame cut into tiles across the ranks.
 *
 * A tile is a rectangle of the renderer's blocks (+BS, 32 by default): rows
 * of blocks, or part of one when there are few rows.  Each rank renders
 * a tile as a partial render of the whole picture (render_opts' region),
 * and the renderer traces every block that meets a region whole, as the
 * full render does: a pixel does not depend on the region, so anti-aliasing
 * (method 1 looks at its block's neighbours, method 2 at the corners) gives
 * the same bytes for any number of ranks.  Aligning tiles to blocks only
 * keeps any block from being traced twice.  Rank 0 gathers the pixels and
 * writes the file with the same writers as strahl render. */
#include <mpi.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

#include "mpi/smpi.h"
#include "strahl/lower.h"

struct tiling {
	struct mpi_job *m;
	const struct rform *rf;
	struct image *scratch; /* this rank's partial renders */
	struct image *picture; /* rank 0: the gathered frame */
	float *buf;            /* a tile's pixels, rows one after the other */
	int bs;                /* the renderer's block size for this picture */
	int bx0, by0;          /* the first block of the region */
	int ntx, cols;         /* tiles across, blocks across a tile */
	int nty, rows;         /* tiles down, rows of blocks in a tile */
	int rx0, ry0, rx1, ry1; /* the region (the whole picture when none) */
	struct render_stats st; /* this rank's sums */
};

/* The block size render_frame works with (render.c). */
static int block_size(const struct render_opts *o)
{
	int bs = o->block_size;
	if (bs < 4)
		bs = bs <= 0 ? 32 : 4;
	int maxdim = o->width > o->height ? o->width : o->height;
	if (bs > maxdim)
		bs = maxdim < 4 ? 4 : maxdim;
	return bs;
}

/* About four tiles per rank, for the queue to even the ranks out, but at
 * least two blocks per thread in a tile where the picture has them, for the
 * rank's threads to even out: whole rows of blocks, several to a tile or
 * a row cut into parts. */
static long tiling_init(struct tiling *t, const struct render_opts *o, int size, int threads)
{
	t->bs = block_size(o);
	bool reg = o->region_x1 > 0;
	t->rx0 = reg ? o->region_x0 : 0, t->ry0 = reg ? o->region_y0 : 0;
	t->rx1 = reg ? o->region_x1 : o->width, t->ry1 = reg ? o->region_y1 : o->height;
	int bs = t->bs;
	t->bx0 = t->rx0 / bs, t->by0 = t->ry0 / bs;
	int nbx = (t->rx1 + bs - 1) / bs - t->bx0, nby = (t->ry1 + bs - 1) / bs - t->by0;
	long nb = (long)nbx * nby, want = 4L * size;
	if (want > nb / (2L * threads))
		want = nb / (2L * threads);
	if (want < size)
		want = size < nb ? size : nb;
	if (want <= nby) {
		t->rows = (int)((nby + want - 1) / want);
		t->ntx = 1, t->cols = nbx;
	} else {
		t->rows = 1;
		t->ntx = (int)((want + nby - 1) / nby);
		if (t->ntx > nbx)
			t->ntx = nbx;
		t->cols = (nbx + t->ntx - 1) / t->ntx;
		t->ntx = (nbx + t->cols - 1) / t->cols;
	}
	t->nty = (nby + t->rows - 1) / t->rows;
	return (long)t->ntx * t->nty;
}

static void tile_rect(const struct tiling *t, long u, int *x0, int *y0, int *x1, int *y1)
{
	int by = t->by0 + (int)(u / t->ntx) * t->rows, bx = t->bx0 + (int)(u % t->ntx) * t->cols;
	*x0 = bx * t->bs, *y0 = by * t->bs;
	*x1 = *x0 + t->cols * t->bs, *y1 = *y0 + t->rows * t->bs;
	if (*x0 < t->rx0) *x0 = t->rx0;
	if (*y0 < t->ry0) *y0 = t->ry0;
	if (*x1 > t->rx1) *x1 = t->rx1;
	if (*y1 > t->ry1) *y1 = t->ry1;
}

static void add_stats(struct render_stats *a, const struct render_stats *b)
{
	a->seconds_render += b->seconds_render;
	a->rays_camera += b->rays_camera;
	a->rays_shadow += b->rays_shadow;
	a->rays_reflected += b->rays_reflected;
	a->rays_refracted += b->rays_refracted;
	a->tests_bvh_node += b->tests_bvh_node;
	a->tests_primitive += b->tests_primitive;
	a->bytes_render_form = b->bytes_render_form;
}

static int run_tile(struct round *r, long u, const float **px, size_t *npx)
{
	struct tiling *t = r->ud;
	struct job *j = t->m->j;
	int x0, y0, x1, y1;
	tile_rect(t, u, &x0, &y0, &x1, &y1);
	struct render_opts ro = j->ro;
	ro.region_x0 = x0, ro.region_y0 = y0, ro.region_x1 = x1, ro.region_y1 = y1;
	ro.cancel = &app_interrupted;
	ro.progress = NULL;
	struct render_stats st;
	memset(&st, 0, sizeof st);
	char err[256];
	/* no render form: the lowering stopped at SIGINT/SIGTERM; the tile
	 * still answers the round, so that every rank ends it together */
	if (!t->rf || !render_frame(t->rf, &ro, t->scratch, &st, err, sizeof err))
		return EXIT_INTERRUPTED;
	add_stats(&t->st, &st);
	size_t w = (size_t)(x1 - x0), W = (size_t)t->scratch->width;
	for (int y = y0; y < y1; y++)
		memcpy(t->buf + (size_t)(y - y0) * w * 4, t->scratch->px + ((size_t)y * W + (size_t)x0) * 4,
		       w * 4 * sizeof(float));
	*px = t->buf;
	*npx = w * (size_t)(y1 - y0) * 4;
	return 0;
}

static void gather_tile(struct round *r, long u, const float *px, size_t npx)
{
	struct tiling *t = r->ud;
	int x0, y0, x1, y1;
	tile_rect(t, u, &x0, &y0, &x1, &y1);
	size_t w = (size_t)(x1 - x0), W = (size_t)t->picture->width;
	if (npx != w * (size_t)(y1 - y0) * 4) {
		fprintf(stderr, "%s: error: tile %ld came back with %zu values, not %zu\n", progname, u, npx,
			w * (size_t)(y1 - y0) * 4);
		exit(EXIT_IO);
	}
	for (int y = y0; y < y1; y++)
		memcpy(t->picture->px + ((size_t)y * W + (size_t)x0) * 4, px + (size_t)(y - y0) * w * 4,
		       w * 4 * sizeof(float));
}

static int render_tiles(struct mpi_job *m, struct compile_result *cr, const char *out)
{
	struct job *j = m->j;
	struct tiling t;
	memset(&t, 0, sizeof t);
	t.m = m;
	struct round r;
	memset(&r, 0, sizeof r);
	int threads = j->ro.threads > 0 ? j->ro.threads : omp_get_max_threads();
	r.n = tiling_init(&t, &j->ro, m->size, threads);
	r.pixels = true;
	r.run = run_tile;
	r.gather = gather_tile;
	r.ud = &t;
	t.scratch = img_new(j->ro.width, j->ro.height);
	t.buf = malloc((size_t)t.bs * (size_t)t.cols * (size_t)t.bs * (size_t)t.rows * 4 * sizeof(float));
	t.picture = m->rank == 0 ? img_new(j->ro.width, j->ro.height) : t.scratch;
	bool mem = t.scratch && t.buf && t.picture;
	if (!mem)
		fprintf(stderr, "%s: error: rank %d: out of memory for a %dx%d image\n", progname, m->rank,
			j->ro.width, j->ro.height);
	int rc = 0;
	if (all_ok(mem) >= 0) {
		rc = EXIT_IO;
	} else {
		double t0 = now_seconds();
		/* the lowering stops at SIGINT/SIGTERM as in strahl render (NULL) */
		struct rform *rf = lower_scene_cancel(cr->scene, j->ro.threads, &app_interrupted);
		m->ft.st.seconds_lower += now_seconds() - t0;
		t.rf = rf;
		rc = round_run(m, &r);
		lower_free(rf);
		m->ft.render += now_seconds() - t0;
		add_stats(&m->ft.st, &t.st);
	}
	if (m->rank == 0 && rc == EXIT_INTERRUPTED) {
		fprintf(stderr, "%s: interrupted; '%s' was not written\n", progname, out ? out : "(no file)");
	} else if (m->rank == 0 && !rc) {
		region_clear_outside(&j->ro, t.picture);
		double t2 = now_seconds();
		rc = write_outputs(j, out, cr, t.picture);
		m->ft.write += now_seconds() - t2;
	}
	if (t.picture != t.scratch)
		img_free(t.picture);
	img_free(t.scratch);
	free(t.buf);
	bcast_int(&rc);
	return rc;
}

/* Frame f: compiled on every rank, tiled, written by rank 0. */
static int tile_frame(struct mpi_job *m, long f)
{
	struct job *j = m->j;
	anim_set_clock(&j->co, &m->fr, f, j);
	const char *out = m->rank == 0 ? frame_output(j, &m->fr, f) : NULL;
	j->co.image_width = j->ro.width;
	j->co.image_height = j->ro.height;
	double t0 = now_seconds();
	struct compile_result cr;
	int rc = compile_everywhere(m, &cr, false);
	m->ft.parse += now_seconds() - t0;
	if (rc == EXIT_INTERRUPTED && m->rank == 0)
		fprintf(stderr, "%s: interrupted; '%s' was not written\n", progname, out ? out : "(no file)");
	if (!rc)
		rc = render_tiles(m, &cr, out);
	compile_result_release(&cr);
	if (rc && m->rank == 0 && m->fr.animated)
		fprintf(stderr, "%s: error: frame %ld (clock %g) failed; %ld frame%s before it written\n", progname, f,
			j->co.clock, m->frames_done, m->frames_done == 1 ? "" : "s");
	if (!rc)
		m->frames_done++;
	return rc;
}

int mpi_tiles(struct mpi_job *m)
{
	int rc = 0;
	double c0 = cpu_seconds();
	for (long f = m->fr.first; f <= m->fr.last && !rc; f++)
		rc = tile_frame(m, f);
	m->ft.cpu += cpu_seconds() - c0;
	return rc;
}
