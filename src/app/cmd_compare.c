/* cmd_compare.c - strahl compare: how far apart two pictures are (the
 * command; the metrics are image/metrics.c). */
#include "strahl/cli.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"
#include "image/metrics.h"
#include "strahl/image.h"
#include "util/atomic.h"

static const char usage_line[] =
	"usage: strahl compare [--tolerance T] [--diff OUT.png] [--side-by-side OUT.png]\n"
	"                      [--min-psnr DB] [--max-bad PCT] [--max-pixels N] [--json]\n"
	"                      [--quiet] A B\n";

static const char help_text[] =
	"Compare two pictures (PNG, OpenEXR, TGA, PPM, Radiance HDR, BMP, JPEG) and\n"
	"print how they differ.\n"
	"\n"
	"  --tolerance T        a pixel is bad when a channel is off by more than T\n"
	"                       (N/255 or a fraction of full scale; default 2/255)\n"
	"  --diff OUT.png       write a heat map of |A-B| with a labelled scale\n"
	"  --side-by-side OUT.png  write A | B | heat map\n"
	"  --min-psnr DB        exit 1 when the PSNR is below DB\n"
	"  --max-bad PCT        exit 1 when more than PCT % of the pixels are bad\n"
	"  --max-pixels N       refuse a picture of more than N pixels, before\n"
	"                       decoding it (default 200000000)\n"
	"  --json               print one JSON object instead of the table\n"
	"  --quiet              print nothing (the exit status tells)\n"
	"\n"
	"PSNR is computed as ImageMagick 6's compare -metric PSNR does (R G B, each\n"
	"weighted by its pixel's alpha; \"inf\" when identical).  Errors are\n"
	"in 0-255 units of the stored values, and in linear 0-1 units after decoding\n"
	"sRGB (the integer formats) or as stored (EXR, HDR).\n"
	"Exit status: 0 compared (and matched), 1 did not match, 2 usage error,\n"
	"3 unreadable file, different sizes, or an output that could not be written.\n";

#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
#endif
static int cmp_usage(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	fputs("strahl: error: ", stderr);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
	fputs(usage_line, stderr);
	return 2;
}

static bool cmp_double(const char *s, double *out)
{
	char *end = NULL;
	if (!s || !*s)
		return false;
	double v = strtod(s, &end);
	if (end == s || *end || isnan(v))
		return false;
	*out = v;
	return true;
}

/* "N/255" (any denominator) or a plain fraction of full scale. */
static bool parse_tolerance(const char *s, double *out)
{
	const char *slash = strchr(s, '/');
	if (slash) {
		char num[64];
		size_t n = (size_t)(slash - s);
		if (n == 0 || n >= sizeof num)
			return false;
		memcpy(num, s, n);
		num[n] = '\0';
		double a, b;
		if (!cmp_double(num, &a) || !cmp_double(slash + 1, &b) || b <= 0)
			return false;
		*out = a / b;
	} else if (!cmp_double(s, out)) {
		return false;
	}
	return *out >= 0.0 && *out <= 1.0;
}

static void describe(const char *label, const char *path, const struct img_file *f, FILE *out)
{
	fprintf(out, "%s: %s (%dx%d, %s %s%s)\n", label, path, f->width, f->height,
		f->linear ? (f->bits == 32 ? "float" : "half") : (f->bits == 16 ? "16-bit" : "8-bit"),
		f->channels == 4 ? "RGBA" : "RGB", f->linear ? ", linear" : "");
}

static void fmt_db(char *buf, size_t n, double v)
{
	if (isinf(v))
		snprintf(buf, n, "inf");
	else
		snprintf(buf, n, "%.4f", v);
}

static void print_row(FILE *out, const char *name, const double *v, int nch, int prec)
{
	fprintf(out, "%-16s", name);
	for (int c = 0; c < nch; c++)
		fprintf(out, "%12.*f", prec, v[c]);
	fputc('\n', out);
}

static void print_text(FILE *out, const char *pa, const char *pb, const struct img_file *a,
		       const struct img_file *b, const struct img_metrics *m)
{
	static const char *const names[4] = {"R", "G", "B", "A"};
	char db[32];
	describe("A", pa, a, out);
	describe("B", pb, b, out);
	fmt_db(db, sizeof db, m->psnr);
	fprintf(out, "PSNR            %s dB\n", db);
	fprintf(out, "%-16s", "");
	for (int c = 0; c < m->nch; c++)
		fprintf(out, "%12s", names[c]);
	fputc('\n', out);
	fprintf(out, "%-16s", "PSNR dB");
	for (int c = 0; c < m->nch; c++) {
		fmt_db(db, sizeof db, m->psnr_ch[c]);
		fprintf(out, "%12s", db);
	}
	fputc('\n', out);
	print_row(out, "RMSE /255", m->rmse, m->nch, 4);
	print_row(out, "mean |d| /255", m->mean_abs, m->nch, 4);
	print_row(out, "max |d| /255", m->max_abs, m->nch, 4);
	print_row(out, "linear RMSE", m->lin_rmse, m->nch, 6);
	print_row(out, "linear mean |d|", m->lin_mean_abs, m->nch, 6);
	print_row(out, "linear max |d|", m->lin_max_abs, m->nch, 6);
	fprintf(out, "bad pixels      %zu of %zu (%.4f%%), off by more than %.4g/255\n", m->bad,
		(size_t)m->width * (size_t)m->height, m->bad_pct, m->tolerance * 255.0);
	if (m->bad)
		fprintf(out, "differing region x %d..%d, y %d..%d (%dx%d)\n", m->bbox[0], m->bbox[2],
			m->bbox[1], m->bbox[3], m->bbox[2] - m->bbox[0] + 1, m->bbox[3] - m->bbox[1] + 1);
	else
		fprintf(out, "differing region none\n");
}

static void json_str(FILE *out, const char *s)
{
	fputc('"', out);
	for (; *s; s++) {
		unsigned char c = (unsigned char)*s;
		if (c == '"' || c == '\\')
			fprintf(out, "\\%c", c);
		else if (c < 0x20)
			fprintf(out, "\\u%04x", c);
		else
			fputc(c, out);
	}
	fputc('"', out);
}

static void json_num(FILE *out, double v)
{
	if (isinf(v))
		fputs("\"inf\"", out);
	else
		fprintf(out, "%.10g", v);
}

static void json_arr(FILE *out, const char *key, const double *v, int nch)
{
	fprintf(out, ", \"%s\": [", key);
	for (int c = 0; c < nch; c++) {
		if (c)
			fputs(", ", out);
		json_num(out, v[c]);
	}
	fputc(']', out);
}

static void json_file(FILE *out, const char *key, const char *path, const struct img_file *f)
{
	fprintf(out, "\"%s\": {\"path\": ", key);
	json_str(out, path);
	fprintf(out, ", \"width\": %d, \"height\": %d, \"channels\": %d, \"bits\": %d, \"linear\": %s}",
		f->width, f->height, f->channels, f->bits, f->linear ? "true" : "false");
}

static void print_json(FILE *out, const char *pa, const char *pb, const struct img_file *a,
		       const struct img_file *b, const struct img_metrics *m, bool match)
{
	fputc('{', out);
	json_file(out, "a", pa, a);
	fputs(", ", out);
	json_file(out, "b", pb, b);
	fprintf(out, ", \"channels\": \"%s\", \"psnr\": ", m->nch == 4 ? "RGBA" : "RGB");
	json_num(out, m->psnr);
	json_arr(out, "psnr_channel", m->psnr_ch, m->nch);
	json_arr(out, "rmse", m->rmse, m->nch);
	json_arr(out, "mean_abs", m->mean_abs, m->nch);
	json_arr(out, "max_abs", m->max_abs, m->nch);
	json_arr(out, "linear_rmse", m->lin_rmse, m->nch);
	json_arr(out, "linear_mean_abs", m->lin_mean_abs, m->nch);
	json_arr(out, "linear_max_abs", m->lin_max_abs, m->nch);
	fprintf(out, ", \"tolerance\": %.10g, \"bad_pixels\": %zu, \"bad_percent\": %.10g", m->tolerance,
		m->bad, m->bad_pct);
	if (m->bad)
		fprintf(out, ", \"bbox\": [%d, %d, %d, %d]", m->bbox[0], m->bbox[1], m->bbox[2], m->bbox[3]);
	else
		fputs(", \"bbox\": null", out);
	fprintf(out, ", \"match\": %s}\n", match ? "true" : "false");
}

static bool write_picture(const char *path, struct image *im)
{
	char err[512];
	if (!im) {
		fprintf(stderr, "strahl: error: cannot write '%s': out of memory\n", path);
		return false;
	}
	struct img_write_opts o = {.bits = 8, .enc = {true, 1.0}};
	bool ok = img_write(path, im, &o, err, sizeof err);
	if (!ok)
		fprintf(stderr, "strahl: error: %s\n", err);
	img_free(im);
	return ok;
}

int cmd_compare(int argc, char **argv)
{
	double tolerance = 2.0 / 255.0, min_psnr = -INFINITY, max_bad = INFINITY;
	bool have_min_psnr = false, have_max_bad = false, json = false, quiet = false;
	const char *diff_path = NULL, *sbs_path = NULL, *files[2] = {NULL, NULL};
	int nfiles = 0;
	bool options_done = false;
	for (int i = 1; i < argc; i++) {
		const char *arg = argv[i];
		if (options_done || arg[0] != '-' || strcmp(arg, "-") == 0) {
			if (nfiles == 2)
				return cmp_usage("too many files: '%s'", arg);
			files[nfiles++] = arg;
			continue;
		}
		if (strcmp(arg, "--") == 0) {
			options_done = true;
			continue;
		}
		if (!strcmp(arg, "--help") || !strcmp(arg, "-h")) {
			fputs(usage_line, stdout);
			fputs(help_text, stdout);
			return 0;
		}
		if (!strcmp(arg, "--json")) {
			json = true;
			continue;
		}
		if (!strcmp(arg, "--quiet") || !strcmp(arg, "-q")) {
			quiet = true;
			continue;
		}
		/* options with a value: --name VALUE or --name=VALUE */
		static const char *const valued[] = {"--tolerance", "--diff", "--side-by-side", "--min-psnr",
						     "--max-bad", "--max-pixels"};
		int k = -1;
		const char *val = NULL;
		for (int j = 0; j < (int)(sizeof valued / sizeof valued[0]); j++) {
			size_t n = strlen(valued[j]);
			if (!strncmp(arg, valued[j], n) && (arg[n] == '\0' || arg[n] == '=')) {
				k = j;
				val = arg[n] == '=' ? arg + n + 1 : NULL;
				break;
			}
		}
		if (k < 0)
			return cmp_usage("unknown option '%s'", arg);
		if (!val) {
			if (i + 1 >= argc)
				return cmp_usage("option '%s' needs a value", arg);
			val = argv[++i];
		}
		switch (k) {
		case 0:
			if (!parse_tolerance(val, &tolerance))
				return cmp_usage("invalid value '%s' for --tolerance (N/255 or a fraction 0 to 1)", val);
			break;
		case 1:
			diff_path = val;
			break;
		case 2:
			sbs_path = val;
			break;
		case 3:
			if (!cmp_double(val, &min_psnr))
				return cmp_usage("invalid value '%s' for --min-psnr (a number of dB)", val);
			have_min_psnr = true;
			break;
		case 4:
			if (!cmp_double(val, &max_bad) || max_bad < 0)
				return cmp_usage("invalid value '%s' for --max-bad (a percentage, 0 or more)", val);
			have_max_bad = true;
			break;
		default: {
			char *end;
			errno = 0;
			long n = strtol(val, &end, 10);
			if (errno || end == val || *end || n < 1)
				return cmp_usage("invalid value '%s' for --max-pixels (a whole number, 1 to %ld)",
						   val, LONG_MAX);
			img_set_max_pixels(n);
			break;
		}
		}
	}
	if (nfiles != 2)
		return cmp_usage("%s", nfiles ? "a second file is needed" : "two files are needed");
	atomic_signal_polling(false); /* nothing here polls: a signal stops it at once */
	const char *outs[2] = { diff_path, sbs_path };
	for (int k = 0; k < 2; k++) {
		char err[512];
		for (int f = 0; f < 2 && outs[k]; f++)
			if (atomic_same_file(files[f], outs[k])) {
				fprintf(stderr, "strahl: error: input file '%s' is the same as output file '%s'\n",
					files[f], outs[k]);
				return 2;
			}
		if (outs[k] && !atomic_check(outs[k], err, sizeof err)) {
			fprintf(stderr, "strahl: error: %s\n", err);
			return 3;
		}
	}

	struct img_file a, b;
	char err[512];
	if (!img_read(files[0], &a, err, sizeof err)) {
		fprintf(stderr, "strahl: error: %s\n", err);
		return 3;
	}
	if (!img_read(files[1], &b, err, sizeof err)) {
		fprintf(stderr, "strahl: error: %s\n", err);
		img_file_release(&a);
		return 3;
	}
	struct img_metrics m;
	if (!img_metrics_compute(&a, &b, tolerance, &m, err, sizeof err)) {
		fprintf(stderr, "strahl: error: '%s' and '%s': %s\n", files[0], files[1], err);
		img_file_release(&a);
		img_file_release(&b);
		return 3;
	}
	bool match = true;
	if (have_min_psnr && !(m.psnr >= min_psnr))
		match = false;
	if (have_max_bad && !(m.bad_pct <= max_bad))
		match = false;
	int status = match ? 0 : 1;
	if (json && !quiet)
		print_json(stdout, files[0], files[1], &a, &b, &m, match);
	else if (!quiet)
		print_text(stdout, files[0], files[1], &a, &b, &m);
	if (!quiet && !json && (have_min_psnr || have_max_bad))
		printf("%s\n", match ? "match" : "MISMATCH");
	if (app_stdout_done("the comparison"))
		status = 3;
	if (diff_path && !write_picture(diff_path, img_heatmap(&a, &b, &m)))
		status = 3;
	if (sbs_path && !write_picture(sbs_path, img_side_by_side(&a, &b, &m)))
		status = 3;
	img_file_release(&a);
	img_file_release(&b);
	return status;
}
