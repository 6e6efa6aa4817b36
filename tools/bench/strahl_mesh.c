/* strahl_mesh.c - make bench's intersection-only rate for the mesh section
 * (issue #16 item 3): strahl's closest-hit traversal alone on the scene that
 * tools/bench/mesh2.sh wrote, the twin of tools/bench/embree_mesh.c.
 *   strahl_mesh SCENE W H [SECONDS [MASK.pgm]]
 * Compiles and lowers the scene as strahl render does (one thread), then
 * traces the W x H primary rays of its camera (pixel centres), one
 * trace_intersect each, no shading, no shadow rays, on one thread, frame
 * after frame until SECONDS (default 1) have passed.  Prints
 *   strahl build_s S rays_per_s R hits H
 * on one line (S: the lowering, which builds the mesh's BVH; H: the rays of
 * one frame that hit).  MASK.pgm: the first frame's hits as a binary PGM,
 * 255 where a ray hit (tests/sh/bench_mesh.sh compares it with a render).
 * Linked against build/libstrahl.a (make bench builds
 * it); it reaches into the renderer's internal headers on purpose. */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "render/render_internal.h"
#include "render/trace.h"
#include "strahl/compile.h"
#include "strahl/lower.h"

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int die(const char *what)
{
	fprintf(stderr, "strahl_mesh: %s\n", what);
	return 1;
}

int main(int argc, char **argv)
{
	if (argc < 4)
		return die("usage: strahl_mesh SCENE W H [SECONDS]");
	int W = atoi(argv[2]), H = atoi(argv[3]);
	double secs = argc > 4 ? atof(argv[4]) : 1.0;
	if (W <= 0 || H <= 0 || W > 65536 || H > 65536)
		return die("W and H must be 1 to 65536");
	unsigned char *mask = argc > 5 ? calloc((size_t)W, (size_t)H) : NULL;
	if (argc > 5 && !mask)
		return die("out of memory for the mask");
	struct compile_opts co;
	compile_opts_default(&co);
	co.path = argv[1];
	co.quiet = true;
	co.image_width = W;
	co.image_height = H;
	struct compile_result cr;
	if (!strahl_compile(&co, &cr)) {
		compile_result_release(&cr);
		return die("the scene did not compile");
	}
	double t0 = now();
	struct rform *rf = lower_scene(cr.scene, 1);
	double build = now() - t0;
	if (!rf) {
		compile_result_release(&cr);
		return die("the scene did not lower");
	}
	struct tctx tc;
	trace_ctx_init(&tc, rf, 9, false);
	long frames = 0, hits = 0;
	double t1 = now(), el = 0;
	do {
		long h = 0;
		for (int y = 0; y < H; y++)
			for (int x = 0; x < W; x++) {
				vec3 ro, rd;
				struct hit hit;
				bool got = render_camera_ray(rf, W, H, x + 0.5, y + 0.5, &ro, &rd) &&
					   trace_intersect(&tc, ro, rd, 0, INFINITY, RT_CAMERA, &hit);
				h += got;
				if (mask && frames == 0)
					mask[(size_t)y * (size_t)W + (size_t)x] = got ? 255 : 0;
			}
		hits = h;
		frames++;
		el = now() - t1;
	} while (el < secs);
	if (mask) {
		FILE *f = fopen(argv[5], "wb");
		bool ok = f && fprintf(f, "P5\n%d %d\n255\n", W, H) > 0 &&
			  fwrite(mask, 1, (size_t)W * (size_t)H, f) == (size_t)W * (size_t)H;
		if (f && fclose(f) != 0)
			ok = false;
		free(mask);
		if (!ok)
			return die("cannot write the mask");
	}
	printf("strahl build_s %.3f rays_per_s %.0f hits %ld\n", build, (double)frames * W * H / el, hits);
	trace_ctx_release(&tc);
	lower_free(rf);
	compile_result_release(&cr);
	return 0;
}
