/* radiosity_pass.c - radiosity's pretrace: passes over the picture at
 * falling pixel spacing (pretrace_start down to pretrace_end of the larger
 * image side, halved each pass) that fill the sample cache before the
 * final pass (after POV-Ray's radiositytask.cpp and the pretrace loop of
 * view.cpp in High_Reproducibility mode; see radiosity.h for the order). */
#include "render/radiosity.h"

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "render/trace.h"
#include "util/arena.h"
#include "util/team.h"

/* What the threads of one pass share. */
struct pass_team {
	const struct rad_pretrace *p;
	double size;      /* pixel spacing of this pass */
	int pass;         /* 1, 2, ... */
	long groups, nblocks;
	int nbx;
	long next_group;  /* atomic */
	struct rad_cache *out; /* per group: its samples */
};

/* a deterministic jitter in [-1, 1) for sample k of a block in a pass */
static double jit(uint64_t seed, unsigned k)
{
	uint64_t x = seed * 0x9E3779B97F4A7C15ull + k * 0xBF58476D1CE4E5B9ull + 0x94D049BB133111EBull;
	x ^= x >> 31;
	x *= 0xD6E8FEB86659FD93ull;
	x ^= x >> 32;
	x *= 0xD6E8FEB86659FD93ull;
	x ^= x >> 32;
	return (double)(x >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

/* the pretrace samples of one block */
static void pass_block(struct pass_team *T, struct tctx *c, long b)
{
	const struct rad_pretrace *p = T->p;
	int x0 = (int)(b % T->nbx) * p->bs, y0 = (int)(b / T->nbx) * p->bs;
	int x1 = x0 + p->bs < p->W ? x0 + p->bs : p->W, y1 = y0 + p->bs < p->H ? y0 + p->bs : p->H;
	double sz = T->size;
	double sx = ceil((x0 - 0.5) / sz) * sz, sy = ceil((y0 - 0.5) / sz) * sz;
	double j = fmin(1.0, sz / 2.0), off = (sz - 1.0) / 2.0;
	uint64_t seed = (uint64_t)T->pass * 17u + (uint64_t)b * 13u;
	unsigned k = 0;
	for (double y = sy; y < y1; y += sz)
		for (double x = sx; x < x1; x += sz) {
			if (p->cancel && *p->cancel)
				return;
			double px = x + off + j * jit(seed, k++) + 0.5;
			double py = y + off + j * jit(seed, k++) + 0.5;
			p->trace_px(p->ud, c, px, py);
		}
}

static void pass_worker(void *arg, int thread)
{
	struct pass_team *T = arg;
	const struct rad_pretrace *p = T->p;
	(void)thread;
	struct tctx tc;
	struct rad_thread rt;
	trace_ctx_init(&tc, p->sh->rf, p->quality, p->alpha);
	uintptr_t top = (uintptr_t)&tc;
	if (top > p->stack)
		tc.stack_floor = top - p->stack + p->reserve;
	rad_thread_init(&rt, p->sh);
	tc.rad = &rt;
	for (;;) {
		long g;
#pragma omp atomic capture
		g = T->next_group++;
		if (g >= T->groups)
			break;
		rad_begin(&rt, g, false);
		for (long b = g; b < T->nblocks; b += T->groups)
			pass_block(T, &tc, b);
		/* hand the group's samples over: the cache is read-only this pass */
		struct rad_cache *o = &T->out[g];
		for (size_t i = 0; i < rt.local.n; i++)
			rad_cache_add(o, &rt.local.s[i], rt.local.s[i].hm * p->sh->d[rt.local.s[i].depth].radius);
	}
	rad_thread_release(&rt);
	trace_ctx_release(&tc);
}

void rad_pretrace(const struct rad_pretrace *p)
{
	struct rad_shared *sh = p->sh;
	double maxwh = p->W > p->H ? p->W : p->H;
	double start = maxwh * sh->set.pretrace_start, end = maxwh * sh->set.pretrace_end;
	if (end < 1.0)
		end = 1.0;
	int steps = (int)floor(log(start / end) / log(2.0) + (1.0 - 1e-10)) + 1;
	if (steps > 126) {
		steps = 126;
		start = end * pow(2.0, steps);
	}
	int nbx = (p->W + p->bs - 1) / p->bs, nby = (p->H + p->bs - 1) / p->bs;
	long nblocks = (long)nbx * nby;
	double size = start;
	long groups = 1;
	for (int pass = 1; pass <= steps; pass++) {
		if (p->cancel && *p->cancel)
			return;
		struct pass_team T;
		memset(&T, 0, sizeof T);
		T.p = p;
		T.size = fmax(size, end);
		T.pass = pass;
		T.groups = groups < nblocks ? groups : nblocks;
		T.nblocks = nblocks;
		T.nbx = nbx;
		T.out = xcalloc((size_t)T.groups, sizeof *T.out);
		int threads = p->threads < T.groups ? p->threads : (int)T.groups;
		team_run(threads < 1 ? 1 : threads, p->stack, pass_worker, &T);
		for (long g = 0; g < T.groups; g++) {
			const struct rad_cache *o = &T.out[g];
			for (size_t i = 0; i < o->n; i++)
				rad_cache_add(&sh->cache, &o->s[i], o->s[i].hm * sh->d[o->s[i].depth].radius);
			rad_cache_free(&T.out[g]);
		}
		free(T.out);
		size *= 0.5;
		if (groups < (1L << 20))
			groups *= 2;
	}
}
