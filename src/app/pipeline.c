/* pipeline.c - one frame through the house: compile -> lower -> render ->
 * write.  This is the only caller of the renderer; the progress line and
 * the closing summary are here too. */
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include "app/app.h"
#include "app/objquery.h"
#include "app/isowarn.h"
#include "strahl/lower.h"
#include "util/arena.h"
#include "util/atomic.h"

static const char demo_scene[] =
	"// strahl's built-in demo scene\n"
	"#version 3.7;\n"
	"global_settings { assumed_gamma 1 }\n"
	"camera { location <0, 2.6, -8> look_at <0, 0.8, 0> right x*image_width/image_height angle 50 }\n"
	"light_source { <-6, 9, -7> color rgb 1 }\n"
	"light_source { <7, 5, -3> color rgb 0.35 shadowless }\n"
	"background { rgb <0.55, 0.7, 0.95> }\n"
	"plane { y, 0 pigment { checker rgb <0.9, 0.9, 0.85> rgb <0.25, 0.3, 0.4> }\n"
	"  finish { reflection 0.12 } }\n"
	"sphere { <-1.6, 1, 0.6>, 1 pigment { rgb <0.9, 0.25, 0.2> }\n"
	"  finish { phong 0.8 phong_size 60 reflection 0.08 } }\n"
	"sphere { <0.55, 0.8, -0.6>, 0.8 pigment { rgbf <0.96, 0.98, 1, 0.92> }\n"
	"  finish { ambient 0 diffuse 0.05 specular 0.9 roughness 0.002\n"
	"           reflection { 0.02, 1 fresnel } conserve_energy }\n"
	"  interior { ior 1.5 } }\n"
	"difference {\n"
	"  box { <-0.75, 0, -0.75>, <0.75, 1.5, 0.75> }\n"
	"  sphere { <0, 1.5, 0>, 0.95 }\n"
	"  pigment { gradient y color_map { [0 rgb <0.2, 0.5, 0.9>] [1 rgb <0.9, 0.95, 1>] } scale 1.5 }\n"
	"  finish { specular 0.5 }\n"
	"  rotate y*30 translate <2.2, 0, 1.2>\n"
	"}\n"
	"torus { 0.45, 0.15 rotate x*-20 translate <-1.6, 0.18, -1.9>\n"
	"  pigment { rgb <0.95, 0.75, 0.2> } finish { metallic phong 0.9 reflection 0.3 } }\n";

/* ---- compiling ------------------------------------------------------------- */

/* The job's include folders, declarations and streams into its compile
 * options, then compile; diag given: the diagnostics go there as they are
 * (check --features), else onto the fatal and warning streams. */
bool compile_job(struct job *j, struct compile_result *cr, FILE *diag)
{
	struct compile_opts *co = &j->co;
	struct objquery oq;
	co->path = j->input ? j->input : "<demo>";
	if (!j->input) {
		co->text = demo_scene;
		co->text_len = sizeof demo_scene - 1;
	}
	co->include_dirs = j->incs;
	co->ninclude_dirs = j->nincs;
	co->allow_write = true;
	co->write_dirs = j->wdirs;
	co->nwrite_dirs = j->nwdirs;
	co->defines = j->defs;
	co->ndefines = j->ndefs;
	co->cancel = &app_interrupted;
	const struct stream_set *s = &j->streams;
	co->quiet = j->quiet || (!s->console[STREAM_DEBUG] && !s->file[STREAM_DEBUG]);
	if (diag || !streams_capture(s)) {
		co->diag = diag ? diag : stderr;
		co->diag_colour = !diag && isatty(2) && getenv("NO_COLOR") == NULL;
		co->debug_out = NULL;
		objquery_install(&oq, co);
		bool ok = strahl_compile(co, cr);
		objquery_release(&oq, co);
		return ok;
	}
	char *dt = NULL, *gt = NULL;
	size_t dl = 0, gl = 0;
	FILE *dm = open_memstream(&dt, &dl), *gm = open_memstream(&gt, &gl);
	co->diag = dm ? dm : stderr;
	co->diag_colour = false;
	co->debug_out = co->quiet ? NULL : gm;
	objquery_install(&oq, co);
	bool ok = strahl_compile(co, cr);
	objquery_release(&oq, co);
	if (dm)
		fclose(dm);
	if (gm)
		fclose(gm);
	if (gt)
		stream_write(s, STREAM_DEBUG, gt, gl);
	if (dt)
		stream_diagnostics(s, dt, dl);
	free(dt);
	free(gt);
	co->diag = stderr;
	co->debug_out = NULL;
	return ok;
}

/* ---- the progress line ------------------------------------------------------- */

struct progress {
	const struct job *j;
	long frame;
	double start, last, frac;
	bool shown;
};

static void progress_cb(void *ud, double frac, uint64_t rays)
{
	struct progress *p = ud;
	double t = now_seconds();
	if (frac < p->frac)
		frac = p->frac; /* blocks finish out of order */
	p->frac = frac;
	if (t - p->last < 0.25 && frac < 1.0)
		return;
	p->last = t;
	double el = t - p->start;
	double left = frac > 0 ? el * (1 - frac) / frac : 0;
	double rps = el > 0 ? (double)rays / el : 0;
	char line[160], fr[48] = "";
	if (p->frame >= 0)
		snprintf(fr, sizeof fr, "frame %ld  ", p->frame);
	int n = snprintf(line, sizeof line, "\r%s: %s%5.1f%%  %7.2f Mrays/s  %4.0f s left ", progname, fr,
			 100 * frac, rps / 1e6, left);
	stream_write(&p->j->streams, STREAM_RENDER, line, (size_t)n);
	p->shown = true;
}

/* ---- writing ------------------------------------------------------------------- */

static bool write_deps(const char *depfile, const char *target, const struct compile_result *r,
		       char *err, size_t errlen)
{
	struct atomic_file af;
	if (!atomic_open(&af, depfile, err, errlen))
		return false;
	FILE *f = af.fp;
	fprintf(f, "%s:", target);
	for (size_t i = 0; i < r->ndeps; i++)
		fprintf(f, " \\\n  %s", r->deps[i]);
	fputs("\n", f);
	for (size_t i = 1; i < r->ndeps; i++)
		fprintf(f, "\n%s:\n", r->deps[i]);
	return atomic_commit(&af, err, errlen);
}

/* The -M file of the picture out: -MF's, else OUT.d; NULL without -MD
 * or a picture (kept until exit). */
static const char *dep_name(const struct job *j, const char *out)
{
	if (!j->write_deps || !out)
		return NULL;
	if (j->depfile)
		return j->depfile;
	char *dep = own(NULL, xmalloc(strlen(out) + 3));
	sprintf(dep, "%s.d", out);
	return dep;
}

/* A write that failed: 130 (or 128 + the signal) when a signal stopped
 * it, else EXIT_IO after the message. */
static int write_failed(const char *what, const char *err)
{
	if (app_interrupted) {
		fprintf(stderr, "%s: interrupted; '%s' was not written\n", progname, what);
		return EXIT_INTERRUPTED;
	}
	fprintf(stderr, "%s: error: %s\n", progname, err);
	return EXIT_IO;
}

/* Before any work: the picture and the -M file can be written, and
 * neither is the scene (by device and inode, as gcc compares). */
int outputs_check(const struct job *j, const char *out)
{
	const char *outs[2] = { out, dep_name(j, out) };
	char err[512];
	for (int i = 0; i < 2; i++) {
		if (!outs[i])
			continue;
		if (j->input && atomic_same_file(j->input, outs[i])) {
			fprintf(stderr, "%s: error: input file '%s' is the same as output file '%s'\n", progname,
				j->input, outs[i]);
			return EXIT_USAGE;
		}
		if (!atomic_check(outs[i], err, sizeof err)) {
			fprintf(stderr, "%s: error: %s\n", progname, err);
			return EXIT_IO;
		}
	}
	if (outs[1] && (strcmp(outs[0], outs[1]) == 0 || atomic_same_file(outs[0], outs[1]))) {
		fprintf(stderr, "%s: error: the dependency file '%s' is the picture '%s'\n", progname, outs[1],
			outs[0]);
		return EXIT_USAGE;
	}
	return 0;
}

/* The picture, then (only when it was written) the -M file. */
int write_outputs(struct job *j, const char *out, const struct compile_result *cr, const struct image *im)
{
	char err[512];
	if (!out)
		return 0;
	struct img_write_opts wo;
	memset(&wo, 0, sizeof wo);
	wo.bits = j->bits;
	wo.gray = j->gray;
	wo.alpha = j->ro.alpha;
	wo.exr_float = j->exr_float;
	wo.enc.linear = cr->scene->gamma_mode == GAMMA_NONE;
	wo.enc.working_gamma = cr->scene->gamma_mode == GAMMA_ASSUMED ? cr->scene->assumed_gamma : 1.0;
	static const enum img_format fmt[] = {
		[OUT_PNG] = IMG_PNG, [OUT_EXR] = IMG_EXR, [OUT_TGA] = IMG_TGA, [OUT_TGA_RLE] = IMG_TGA_RLE,
		[OUT_PPM] = IMG_PPM, [OUT_HDR] = IMG_HDR, [OUT_BMP] = IMG_BMP, [OUT_JPEG] = IMG_JPEG,
	};
	wo.format = fmt[j->format];
	wo.jpeg_quality = j->jpeg_quality;
	if (!img_write(out, im, &wo, err, sizeof err))
		return write_failed(out, err);
	const char *dep = dep_name(j, out);
	if (dep && !write_deps(dep, out, cr, err, sizeof err))
		return write_failed(dep, err);
	return 0;
}

/* ---- one frame --------------------------------------------------------------------- */

static void add_stats(struct frame_times *ft, const struct render_stats *st)
{
	ft->st.seconds_lower += st->seconds_lower;
	ft->st.seconds_render += st->seconds_render;
	ft->st.rays_camera += st->rays_camera;
	ft->st.rays_shadow += st->rays_shadow;
	ft->st.rays_reflected += st->rays_reflected;
	ft->st.rays_refracted += st->rays_refracted;
	ft->st.tests_bvh_node += st->tests_bvh_node;
	ft->st.tests_primitive += st->tests_primitive;
	ft->st.stack_cuts += st->stack_cuts;
	ft->st.bytes_render_form = st->bytes_render_form;
}

static int render_compiled(struct job *j, const struct compile_result *cr, const char *out, long frame,
			   struct frame_times *ft)
{
	struct image *im = img_new(j->ro.width, j->ro.height);
	if (!im) {
		fprintf(stderr, "%s: error: out of memory for a %dx%d image\n", progname, j->ro.width, j->ro.height);
		return EXIT_IO;
	}
	struct progress pr = { j, frame, now_seconds(), 0, 0, false };
	struct render_opts ro = j->ro;
	/* +V: the progress, terminal or not, as POV-Ray's "Rendered N of M
	 * pixels"; -V: none; neither: on a terminal */
	bool show = j->verbose_set ? j->verbose : isatty(2);
	if (!j->quiet && show && (j->streams.console[STREAM_RENDER] || j->streams.file[STREAM_RENDER])) {
		ro.progress = progress_cb;
		ro.progress_ud = &pr;
	}
	ro.cancel = &app_interrupted;
	struct render_stats st;
	memset(&st, 0, sizeof st);
	char err[512];
	double t1 = now_seconds();
	/* lowering stops at SIGINT/SIGTERM as the render does (NULL) */
	struct rform *rf = lower_scene_cancel(cr->scene, ro.threads, &app_interrupted);
	st.seconds_lower = now_seconds() - t1;
	bool rendered = rf && render_frame(rf, &ro, im, &st, err, sizeof err);
	lower_free(rf);
	ft->render += now_seconds() - t1;
	add_stats(ft, &st);
	if (rendered && st.stack_cuts)
		fprintf(stderr, "%s: warning: %llu rays were cut short where a render thread's stack ran out "
			"(black there, as at max_trace_level); a larger OMP_STACKSIZE gives them room\n",
			progname, (unsigned long long)st.stack_cuts);
	if (pr.shown)
		stream_write(&j->streams, STREAM_RENDER, "\n", 1);
	int rc = 0;
	if (app_interrupted) {
		fprintf(stderr, "%s: interrupted; '%s' was not written\n", progname, out ? out : "(no file)");
		rc = EXIT_INTERRUPTED;
	} else if (!rendered) {
		fprintf(stderr, "%s: error: %s\n", progname, err);
		rc = EXIT_IO;
	} else {
		iso_warnings(j, cr->scene);
		region_clear_outside(&ro, im);
		double t2 = now_seconds();
		rc = write_outputs(j, out, cr, im);
		ft->write += now_seconds() - t2;
	}
	img_free(im);
	return rc;
}

int pipeline_frame(struct job *j, const char *out, long frame, struct frame_times *ft)
{
	int rc = outputs_check(j, out);
	if (rc)
		return rc;
	double c0 = cpu_seconds(), t0 = now_seconds();
	struct compile_result cr;
	j->co.image_width = j->ro.width;
	j->co.image_height = j->ro.height;
	bool ok = compile_job(j, &cr, NULL);
	ft->parse += now_seconds() - t0;
	if (app_interrupted) {
		fprintf(stderr, "%s: interrupted; '%s' was not written\n", progname, out ? out : "(no file)");
		rc = EXIT_INTERRUPTED;
	} else if (!ok) {
		rc = cr.oom || cr.io_error ? EXIT_IO : EXIT_SCENE;
	} else {
		rc = render_compiled(j, &cr, out, frame, ft);
	}
	compile_result_release(&cr);
	ft->cpu += cpu_seconds() - c0;
	ft->threads = j->ro.threads > 0 ? j->ro.threads : omp_get_max_threads();
	return rc;
}

/* ---- the closing summary -------------------------------------------------------------- */

void summary_print(const struct job *j, const struct frame_times *ft, long nframes)
{
	const struct render_stats *st = &ft->st;
	uint64_t total = st->rays_camera + st->rays_shadow + st->rays_reflected + st->rays_refracted;
	char *text = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&text, &len);
	if (!m)
		return;
	fprintf(m, "strahl statistics for %s (%dx%d, %ld frame%s)\n"
		"  parse      %10.3f s\n"
		"  lower      %10.3f s   render form %zu bytes\n"
		"  render     %10.3f s   (%.3f s wall)\n"
		"  write      %10.3f s\n"
		"  camera rays     %12llu\n"
		"  shadow rays     %12llu\n"
		"  reflected rays  %12llu\n"
		"  refracted rays  %12llu\n"
		"  total rays      %12llu   %.2f Mrays/s\n"
		"  BVH node tests  %12llu\n"
		"  primitive tests %12llu\n"
		"  CPU time   %10.3f s   on %d thread%s\n",
		j->input ? j->input : "<demo>", j->ro.width, j->ro.height, nframes, nframes == 1 ? "" : "s",
		ft->parse, st->seconds_lower, st->bytes_render_form, st->seconds_render, ft->render, ft->write,
		(unsigned long long)st->rays_camera, (unsigned long long)st->rays_shadow,
		(unsigned long long)st->rays_reflected, (unsigned long long)st->rays_refracted,
		(unsigned long long)total, ft->render > 0 ? (double)total / ft->render / 1e6 : 0.0,
		(unsigned long long)st->tests_bvh_node, (unsigned long long)st->tests_primitive, ft->cpu,
		ft->threads, ft->threads == 1 ? "" : "s");
	fclose(m);
	stream_write(&j->streams, STREAM_STATS, text, len);
	free(text);
}
