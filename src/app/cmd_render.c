/* cmd_render.c - strahl render (and a bare POV-Ray command line): read the
 * arguments, settle the picture's size, format, names and region, then run
 * each frame through the pipeline and print the closing summary. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "app/app.h"
#include "strahl/cli.h"
#include "util/arena.h"

/* The picture's size and memory, before any work. */
static int check_size(const struct job *j)
{
	if ((double)j->ro.width * (double)j->ro.height > (double)j->max_pixels) {
		fprintf(stderr, "%s: error: image of %dx%d pixels exceeds the limit of %ld pixels "
			"(%.0f MiB); raise it with --max-pixels\n", progname, j->ro.width, j->ro.height,
			j->max_pixels, (double)j->ro.width * j->ro.height * 16.0 / 1048576.0);
		return EXIT_USAGE;
	}
	return 0;
}

/* "-", or an existing file that is not a regular one (/dev/null): written
 * as named. */
static bool special_output(const char *p)
{
	struct stat st;
	return strcmp(p, "-") == 0 || (stat(p, &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode));
}

/* The format: +F, else the extension of -o, else PNG; -o's extension must
 * agree with +F. */
static int settle_format(struct job *j)
{
	if (!j->output || j->output_pov || special_output(j->output))
		return 0;
	enum out_format f;
	bool known = out_format_from_path(j->output, &f);
	if (!known && strrchr(j->output, '.') && !strchr(strrchr(j->output, '.'), '/')) {
		usage_error(j->cmd, "output '%s': unknown picture extension (.png .exr .tga .ppm .hdr .bmp .jpg)",
			    j->output);
		return EXIT_USAGE;
	}
	if (!known)
		return 0;
	if (j->format_set && f != j->format && !(f == OUT_TGA && j->format == OUT_TGA_RLE)) {
		usage_error(j->cmd, "the output '%s' does not end in %s, the type +F asks for", j->output,
			    out_format_ext(j->format));
		return EXIT_USAGE;
	}
	if (!j->format_set)
		j->format = f;
	return 0;
}

/* The name frame (or -1) is written to; NULL for -F. */
char *frame_output(const struct job *j, const struct frames *fr, long frame)
{
	if (j->output_off)
		return NULL;
	if (j->output && (j->output_stdout || (!j->output_pov && special_output(j->output))))
		return own(NULL, xstrdup(j->output));
	return own(NULL, output_name(j, fr, fr->animated ? frame : -1));
}

static void verbose_frame(const struct job *j, long f, long last, const char *out)
{
	if (!j->verbose || j->quiet)
		return;
	char line[512];
	int n = snprintf(line, sizeof line, "%s: frame %ld of %ld: %s\n", progname, f, last, out ? out : "(no file)");
	stream_write(&j->streams, STREAM_RENDER, line, (size_t)(n < (int)sizeof line ? n : (int)sizeof line - 1));
}

static int run_frames(struct job *j, const struct frames *fr, struct frame_times *ft, long *done)
{
	*done = 0;
	for (long f = fr->first; f <= fr->last; f++) {
		anim_set_clock(&j->co, fr, f, j);
		const char *out = frame_output(j, fr, f);
		if (fr->animated)
			verbose_frame(j, f, fr->last, out);
		int rc = pipeline_frame(j, out, fr->animated ? f : -1, ft);
		if (rc) {
			if (fr->animated)
				fprintf(stderr, "%s: error: frame %ld (clock %g) failed; %ld frame%s before it written\n",
					progname, f, j->co.clock, *done, *done == 1 ? "" : "s");
			return rc;
		}
		++*done;
	}
	return 0;
}

int job_settle(struct job *j)
{
	int rc;
	if ((rc = check_size(j)) || (rc = settle_format(j)) || (rc = region_resolve(j)))
		return rc;
	if (j->gray && !j->output_off && j->format != OUT_PNG && j->format != OUT_PPM) {
		/* POV-Ray: "Unsupported combination of options" */
		usage_error(j->cmd, "Grayscale_Output is for PNG and PPM pictures (+FN, +FP), not %s",
			    out_format_ext(j->format));
		return EXIT_USAGE;
	}
	return 0;
}

/* The stream files (+GD file, Debug_File=...) go beside the picture, as
 * POV-Ray puts them: a name with a folder is refused as there; with -F,
 * or a picture in the current folder, they are written here. */
static int place_streams(struct job *j, const struct frames *fr)
{
	char *out = frame_output(j, fr, fr->first);
	const char *slash = out && strcmp(out, "-") != 0 ? strrchr(out, '/') : NULL;
	for (int i = 0; i < NSTREAMS; i++) {
		const char *f = j->streams.file[i];
		if (!f)
			continue;
		if (strchr(f, '/')) {
			usage_error(j->cmd, "stream file '%s': the stream files go beside the picture, as in POV-Ray: "
				    "give a file name without a folder", f);
			return EXIT_USAGE;
		}
		if (slash) {
			size_t d = (size_t)(slash - out) + 1, n = strlen(f);
			char *p = xmalloc(d + n + 1);
			memcpy(p, out, d);
			memcpy(p + d, f, n + 1);
			j->streams.file[i] = own(NULL, p);
		}
	}
	return 0;
}

int cmd_render(int argc, char **argv)
{
	struct job j;
	bool done;
	job_init(&j, "render ");
	int rc = args_read(&j, argc, argv, &done);
	if (rc || done)
		return rc;
	if ((rc = job_settle(&j)))
		return rc;
	struct frames fr;
	if ((rc = anim_resolve(&j, &fr)) || (rc = place_streams(&j, &fr)))
		return rc;
	streams_start(&j.streams);
	struct frame_times ft;
	memset(&ft, 0, sizeof ft);
	long n;
	rc = run_frames(&j, &fr, &ft, &n);
	if (n > 0 && (j.stats || (!j.quiet && isatty(2))))
		summary_print(&j, &ft, n);
	return rc;
}
