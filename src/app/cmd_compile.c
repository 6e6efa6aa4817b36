/* cmd_compile.c - the commands that compile without rendering: strahl check
 * (diagnostics, --dump, --features) and strahl export (flat SDL).  Their
 * options are read by args.c's one table, like render's. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"
#include "front/features.h"
#include "strahl/cli.h"
#include "util/atomic.h"

/* Errors among diagnostics in text (as diag.c prints them) other than a
 * feature strahl does not model.  A message line is "FILE:L:C: error: ..."
 * or "strahl: error: ..."; quoted source lines are "  NNN | ..." and the
 * caret lines "      | ...", which a scene's own text could make look
 * like a message. */
static int other_errors(const char *text, size_t len)
{
	int n = 0;
	const char *p = text, *end = text + len;
	while (p < end) {
		const char *nl = memchr(p, '\n', (size_t)(end - p));
		size_t ll = nl ? (size_t)(nl - p) : (size_t)(end - p);
		char line[1024];
		const char *q = p;
		snprintf(line, sizeof line, "%.*s", (int)(ll < sizeof line ? ll : sizeof line - 1), p);
		while (*q == ' ')
			q++;
		while (*q >= '0' && *q <= '9')
			q++;
		bool quoted = strncmp(q, " | ", 3) == 0 || strncmp(q, "| ", 2) == 0 || (*q == '|' && q + 1 == p + ll);
		if (!quoted && strstr(line, ": error: ") &&
		    !strstr(line, " is not supported by strahl") && !strstr(line, " not modelled by strahl"))
			n++;
		p += ll + 1;
	}
	return n;
}

/* check --features: the feature list on standard output, the diagnostics
 * on standard error; exit 0 unless there are errors other than features
 * strahl does not model. */
static int check_features(struct job *j)
{
	char *text = NULL;
	size_t len = 0;
	FILE *mem = open_memstream(&text, &len);
	struct compile_result cr;
	if (!mem) {
		fprintf(stderr, "%s: error: out of memory\n", progname);
		return EXIT_IO;
	}
	j->co.features = true;
	/* every use of an unmodelled feature is an error: let far more than
	 * the usual 20 pass, but not so many that their text fills memory */
	if (!j->max_errors_given)
		j->co.limits.max_errors = 10000;
	bool ok = compile_job(j, &cr, mem);
	if (fclose(mem) != 0 || !text) {
		compile_features_release(&cr);
		compile_result_release(&cr);
		free(text);
		fprintf(stderr, "%s: error: out of memory\n", progname);
		return EXIT_IO;
	}
	fwrite(text, 1, len, stderr);
	int others = ok ? 0 : other_errors(text, len);
	free(text);
	int rc = 0;
	if (app_interrupted) {
		rc = EXIT_INTERRUPTED;
	} else if (cr.oom || cr.io_error) {
		rc = EXIT_IO;
	} else {
		feature_print(stdout, &cr);
		if (app_stdout_done("the feature list")) {
			rc = EXIT_IO;
		} else if (!ok && others > 0) {
			rc = EXIT_SCENE;
		}
	}
	compile_features_release(&cr);
	compile_result_release(&cr);
	return rc;
}

/* Read the arguments; exactly one scene file.  -1: done (help). */
static int read_args(struct job *j, int argc, char **argv)
{
	bool done;
	int rc = args_read(j, argc, argv, &done);
	if (rc)
		return rc;
	if (done)
		return -1;
	if (!j->input) {
		usage_error(j->cmd, "missing scene file");
		return EXIT_USAGE;
	}
	j->co.image_width = j->ro.width;
	j->co.image_height = j->ro.height;
	j->co.clock = j->clock_set ? j->clock : 0;
	j->co.clock_on = j->clock_set;
	return 0;
}

static int compile_status(const struct compile_result *cr, bool ok)
{
	if (app_interrupted)
		return EXIT_INTERRUPTED;
	return ok ? 0 : (cr->oom || cr->io_error) ? EXIT_IO : EXIT_SCENE;
}

int cmd_check(int argc, char **argv)
{
	struct job j;
	job_init(&j, "check ");
	int rc = read_args(&j, argc, argv);
	if (rc)
		return rc < 0 ? 0 : rc;
	if (j.features)
		return check_features(&j);
	struct compile_result cr;
	bool ok = compile_job(&j, &cr, NULL);
	rc = compile_status(&cr, ok);
	if (!rc && j.dump) {
		scene_dump(stdout, cr.scene);
		rc = app_stdout_done("the scene dump");
	}
	compile_result_release(&cr);
	return rc;
}

static int export_to(const char *out, const struct scene *sc)
{
	char err[512];
	struct atomic_file af;
	if (!out || strcmp(out, "-") == 0) {
		bool ok = scene_export_sdl(stdout, sc);
		if (app_stdout_done("the exported scene"))
			return EXIT_IO;
		if (!ok)
			fprintf(stderr, "%s: error: cannot write the exported scene to standard output\n", progname);
		return ok ? 0 : EXIT_IO;
	}
	if (!atomic_open(&af, out, err, sizeof err)) {
		fprintf(stderr, "%s: error: %s\n", progname, err);
		return EXIT_IO;
	}
	if (!scene_export_sdl(af.fp, sc)) {
		int e = ferror(af.fp) ? errno : 0;
		atomic_abort(&af);
		if (app_interrupted) {
			fprintf(stderr, "%s: interrupted; '%s' was not written\n", progname, out);
			return EXIT_INTERRUPTED;
		}
		fprintf(stderr, "%s: error: cannot write '%s'%s%s\n", progname, out, e ? ": " : "", e ? strerror(e) : "");
		return EXIT_IO;
	}
	if (!atomic_commit(&af, err, sizeof err)) {
		if (app_interrupted) {
			fprintf(stderr, "%s: interrupted; '%s' was not written\n", progname, out);
			return EXIT_INTERRUPTED;
		}
		fprintf(stderr, "%s: error: %s\n", progname, err);
		return EXIT_IO;
	}
	return 0;
}

/* export -o: not the scene, and writable, before compiling. */
static int export_check(const struct job *j)
{
	char err[512];
	if (!j->output || strcmp(j->output, "-") == 0)
		return 0;
	if (atomic_same_file(j->input, j->output)) {
		fprintf(stderr, "%s: error: input file '%s' is the same as output file '%s'\n", progname, j->input,
			j->output);
		return EXIT_USAGE;
	}
	if (!atomic_check(j->output, err, sizeof err)) {
		fprintf(stderr, "%s: error: %s\n", progname, err);
		return EXIT_IO;
	}
	return 0;
}

int cmd_export(int argc, char **argv)
{
	struct job j;
	job_init(&j, "export ");
	int rc = read_args(&j, argc, argv);
	if (rc)
		return rc < 0 ? 0 : rc;
	if ((rc = export_check(&j)))
		return rc;
	struct compile_result cr;
	bool ok = compile_job(&j, &cr, NULL);
	rc = compile_status(&cr, ok);
	if (!rc)
		rc = export_to(j.output, cr.scene);
	compile_result_release(&cr);
	return rc;
}
