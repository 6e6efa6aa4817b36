/* args.c - one reader for the command lines of render, check and export:
 * strahl's own options (one table, each entry naming the commands that take
 * it), POV-Ray's switches (+W160, -GA), INI keys (Width=160), INI files
 * (scene.ini, scene.ini[Low]) and the scene file, in any order; later
 * settings override earlier ones, as in POV-Ray. */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "app/app.h"
#include "app/imgload.h"
#include "math/vec.h"
#include "util/arena.h"

enum { FOR_RENDER = 1, FOR_CHECK = 2, FOR_EXPORT = 4, FOR_ALL = 7 };
enum { A_NONE, A_REQ, A_OPT };

struct strahl_opt {
	const char *name; /* --name; "MD" and "MF" are read as -MD and -MF */
	char sh;          /* -X, or 0 */
	int arg;
	unsigned cmds;
	/* 0 ok, 1 a bad value, 2 the command is done (--help) */
	int (*set)(struct job *j, const char *val);
	const char *argname, *help;
};

void job_init(struct job *j, const char *cmd)
{
	memset(j, 0, sizeof *j);
	j->cmd = cmd;
	render_opts_default(&j->ro);
	compile_opts_default(&j->co);
	j->co.load_image = app_load_image;
	j->bits = 8;
	j->jpeg_quality = 0; /* POV-Ray's default (image.h) */
	j->max_pixels = 200000000L;
	j->kfi = 1;
	j->kff = 1;
	j->ki = 0;
	j->kf = 1;
	j->region.sc = j->region.ec = j->region.sr = j->region.er = -1;
	streams_default(&j->streams);
}

void job_add_include(struct job *j, const char *dir)
{
	j->incs = own(j->incs, xrealloc(j->incs, (j->nincs + 1) * sizeof *j->incs));
	j->incs[j->nincs++] = dir;
}

/* A -D value that is meant as a number but is not a finite double
 * (1e999, nan, inf, 3x): refused, rather than declared as a string that
 * fails later at its first use.  Other text is a string. */
static bool define_value_ok(const char *v)
{
	const char *w = v + (*v == '+' || *v == '-');
	if (strcasecmp(w, "nan") == 0 || strcasecmp(w, "inf") == 0 || strcasecmp(w, "infinity") == 0)
		return false;
	if (!*v || !strchr("0123456789+-.", *v))
		return true;
	char *end;
	errno = 0;
	double x = strtod(v, &end);
	if (end == v)
		return true; /* "-abc": text */
	return *end == 0 && isfinite(x) && !(errno == ERANGE && fabs(x) > 1);
}

bool job_add_define(struct job *j, const char *arg)
{
	const char *eq = strchr(arg, '=');
	if (!eq || eq == arg || !define_value_ok(eq + 1))
		return false;
	char *name = own(NULL, xmalloc((size_t)(eq - arg) + 1));
	memcpy(name, arg, (size_t)(eq - arg));
	name[eq - arg] = 0;
	j->defs = own(j->defs, xrealloc(j->defs, (j->ndefs + 1) * sizeof *j->defs));
	j->defs[j->ndefs].name = name;
	j->defs[j->ndefs].value = eq + 1;
	j->ndefs++;
	return true;
}

/* ---- strahl's options ---------------------------------------------------- */

static int int_opt(const char *v, long lo, long hi, int *field)
{
	long n;
	if (!parse_int(v, lo, hi, &n)) {
		app_allowed("a whole number from %ld to %ld", lo, hi);
		return 1;
	}
	*field = (int)n;
	return 0;
}

static int o_output(struct job *j, const char *v) { j->output = v; j->output_pov = false; return 0; }
static int o_width(struct job *j, const char *v) { return int_opt(v, 1, INT_MAX, &j->ro.width); }
static int o_height(struct job *j, const char *v) { return int_opt(v, 1, INT_MAX, &j->ro.height); }
static int o_include(struct job *j, const char *v) { job_add_include(j, v); return 0; }
static int o_write_path(struct job *j, const char *v)
{
	if (!*v) {
		app_allowed("a folder");
		return 1;
	}
	j->wdirs = own(j->wdirs, xrealloc(j->wdirs, (j->nwdirs + 1) * sizeof *j->wdirs));
	j->wdirs[j->nwdirs++] = v;
	return 0;
}
static int o_define(struct job *j, const char *v)
{
	if (job_add_define(j, v)) return 0;
	app_allowed("NAME=VALUE, VALUE a finite number or a string");
	return 1;
}
static int o_threads(struct job *j, const char *v) { return int_opt(v, 1, 4096, &j->ro.threads); }
static int o_aa_method(struct job *j, const char *v) { return int_opt(v, 0, 2, &j->ro.aa_method); }
static int o_aa_depth(struct job *j, const char *v) { return int_opt(v, 1, 9, &j->ro.aa_depth); }
static int o_spp(struct job *j, const char *v) { return int_opt(v, 1, 65536, &j->ro.spp); }
static int o_block(struct job *j, const char *v) { return int_opt(v, 4, 4096, &j->ro.block_size); }
static int o_exr_float(struct job *j, const char *v) { (void)v; j->exr_float = true; return 0; }
static int o_alpha(struct job *j, const char *v) { (void)v; j->ro.alpha = true; return 0; }
static int o_stats(struct job *j, const char *v) { (void)v; j->stats = true; return 0; }
static int o_quiet(struct job *j, const char *v) { (void)v; j->quiet = true; return 0; }
static int o_no_jitter(struct job *j, const char *v) { (void)v; j->ro.jitter = false; return 0; }
static int o_md(struct job *j, const char *v) { (void)v; j->write_deps = true; return 0; }
static int o_mf(struct job *j, const char *v) { j->depfile = v; return 0; }
static int o_dump(struct job *j, const char *v) { (void)v; j->dump = true; return 0; }
static int o_features(struct job *j, const char *v) { (void)v; j->features = true; return 0; }
static int o_region(struct job *j, const char *v)
{
	if (!region_parse_option(&j->region, v)) return 0;
	app_allowed("X0,Y0,X1,Y1 (pixels from 0, X0 < X1, Y0 < Y1) or I/N (band I of N)");
	return 1;
}

static int o_threshold(struct job *j, const char *v)
{
	double d;
	if (!parse_double(v, &d) || d < 0) {
		app_allowed("a number, 0 or more (the anti-aliasing threshold; above 1 counts as 1)");
		return 1;
	}
	j->ro.aa_threshold = dclamp(d, 0, 1);
	if (j->ro.aa_method <= 0)
		j->ro.aa_method = j->ro.aa_method < 0 ? -j->ro.aa_method : 1;
	return 0;
}

static int o_jitter(struct job *j, const char *v)
{
	double d;
	j->ro.jitter = true;
	if (v) {
		if (!parse_double(v, &d)) {
			app_allowed("a number (the jitter amount, 0 to 1)");
			return 1;
		}
		j->ro.jitter_amount = dclamp(d, 0, 1);
	}
	return 0;
}

/* Named presets, chosen from the measured speed/accuracy curve (make
 * tradeoff; the figures are in strahl(1)). */
static int o_quality(struct job *j, const char *v)
{
	struct render_opts *ro = &j->ro;
	long n;
	if (parse_int(v, 0, 11, &n)) {
		ro->quality = n > 9 ? 9 : (int)n;
	} else if (strcmp(v, "draft") == 0) {
		ro->aa_method = 0;
		ro->spp = 0;
	} else if (strcmp(v, "preview") == 0) {
		ro->aa_method = 1, ro->aa_threshold = 0.3, ro->aa_depth = 2, ro->spp = 0;
	} else if (strcmp(v, "final") == 0) {
		ro->aa_method = 1, ro->aa_threshold = 0.1, ro->aa_depth = 3, ro->spp = 0;
	} else if (strcmp(v, "reference") == 0) {
		ro->aa_method = 0;
		ro->spp = 64;
	} else {
		app_allowed("a whole number from 0 to 11, or draft, preview, final or reference");
		return 1;
	}
	return 0;
}

static int o_bits(struct job *j, const char *v)
{
	long n;
	if (!parse_int(v, 8, 16, &n) || (n != 8 && n != 16)) {
		app_allowed("8 or 16");
		return 1;
	}
	j->bits = (int)n;
	return 0;
}

/* --frames=N (1..N) or --frames=A-B */
static int o_frames(struct job *j, const char *v)
{
	char *end;
	app_allowed("N (frames 1 to N) or A-B (whole numbers, 0 <= A <= B)");
	long a = strtol(v, &end, 10), b;
	if (end == v) return 1;
	if (*end == 0) {
		b = a;
		a = 1;
	} else if (*end == '-') {
		const char *s = end + 1;
		b = strtol(s, &end, 10);
		if (end == s || *end) return 1;
	} else {
		return 1;
	}
	if (b < a || a < 0) return 1;
	j->kfi = a, j->kff = b;
	j->kfi_set = j->kff_set = true;
	return 0;
}

static int o_clock(struct job *j, const char *v)
{
	if (!parse_double(v, &j->clock)) {
		app_allowed("a finite number");
		return 1;
	}
	j->clock_set = true;
	return 0;
}

static int limit_long(const char *v, long hi, long *out)
{
	if (parse_int(v, 1, hi, out))
		return 0;
	app_allowed("a whole number from 1 to %ld", hi);
	return 1;
}

static int o_max_iter(struct job *j, const char *v) { return limit_long(v, LONG_MAX, &j->co.limits.max_loop_iterations); }
static int o_max_total(struct job *j, const char *v) { return limit_long(v, LONG_MAX, &j->co.limits.max_total_iterations); }
static int o_max_inc(struct job *j, const char *v) { return int_opt(v, 1, 100000, &j->co.limits.max_include_depth); }
static int o_max_macro(struct job *j, const char *v) { return int_opt(v, 1, 1000000, &j->co.limits.max_macro_depth); }
static int o_max_nest(struct job *j, const char *v) { return int_opt(v, 1, 100000000, &j->co.limits.max_nesting); }
static int o_max_pix(struct job *j, const char *v) { return limit_long(v, LONG_MAX, &j->max_pixels); }

static int o_max_obj(struct job *j, const char *v)
{
	long n;
	if (limit_long(v, LONG_MAX, &n)) return 1;
	j->co.limits.max_objects = (size_t)n;
	return 0;
}

static int o_max_str(struct job *j, const char *v)
{
	long n;
	if (limit_long(v, LONG_MAX, &n)) return 1;
	j->co.limits.max_string_length = (size_t)n;
	return 0;
}

static int o_max_mem(struct job *j, const char *v)
{
	long n;
	if (limit_long(v, LONG_MAX >> 20, &n)) return 1;
	j->co.limits.max_memory = (size_t)n << 20;
	return 0;
}

static int o_max_err(struct job *j, const char *v)
{
	j->max_errors_given = true;
	return int_opt(v, 1, 1000000, &j->co.limits.max_errors);
}

static int o_include_order(struct job *j, const char *v)
{
	j->co.include_pov_order = strcmp(v, "pov") == 0;
	j->co.include_own_first = strcmp(v, "strahl") == 0;
	if (!j->co.include_pov_order && !j->co.include_own_first) {
		app_allowed("pov or strahl");
		return 1;
	}
	return 0;
}

static int o_help(struct job *j, const char *v);
static int o_pov_options(struct job *j, const char *v)
{
	(void)j, (void)v;
	args_list_pov(stdout);
	return 2;
}

static const struct strahl_opt opts[] = {
	{ "output", 'o', A_REQ, FOR_RENDER | FOR_EXPORT, o_output, "OUT",
	  "picture (render; format by extension, default FILE.png) or SDL file (export)" },
	{ "width", 'W', A_REQ, FOR_ALL, o_width, "N", "width in pixels (default 800)" },
	{ "height", 'H', A_REQ, FOR_ALL, o_height, "N", "height in pixels (default 600)" },
	{ "define", 'D', A_REQ, FOR_ALL, o_define, "NAME=VALUE", "declare a float or string identifier" },
	{ "include", 'I', A_REQ, FOR_ALL, o_include, "DIR", "add DIR to the include search path" },
	{ "include-order", 0, A_REQ, FOR_ALL, o_include_order, "pov|strahl",
	  "#include: POV-Ray's search (default: then the including file's folder; pov: only), or that folder first (strahl)" },
	{ "write-path", 0, A_REQ, FOR_ALL, o_write_path, "DIR",
	  "#fopen ... write/append may also write into DIR and below (besides the current folder)" },
	{ "threads", 0, A_REQ, FOR_RENDER, o_threads, "N", "render threads (default: all cores)" },
	{ "threshold", 'A', A_REQ, FOR_RENDER, o_threshold, "T", "adaptive anti-aliasing with this threshold" },
	{ "aa-method", 0, A_REQ, FOR_RENDER, o_aa_method, "0|1|2", "POV-Ray's sampling method (default 1)" },
	{ "aa-depth", 0, A_REQ, FOR_RENDER, o_aa_depth, "N", "anti-aliasing depth 1..9 (default 3)" },
	{ "jitter", 0, A_OPT, FOR_RENDER, o_jitter, "AMOUNT", "jitter anti-aliasing samples (default on)" },
	{ "no-jitter", 0, A_NONE, FOR_RENDER, o_no_jitter, NULL, "no jitter" },
	{ "spp", 0, A_REQ, FOR_RENDER, o_spp, "N", "stratified supersampling, N samples per pixel" },
	{ "quality", 0, A_REQ, FOR_RENDER, o_quality, "Q",
	  "POV-Ray quality 0..9 (default 9), or draft, preview, final, reference" },
	{ "bits", 0, A_REQ, FOR_RENDER, o_bits, "8|16", "PNG bit depth (default 8)" },
	{ "exr-float", 0, A_NONE, FOR_RENDER, o_exr_float, NULL, "32-bit float OpenEXR instead of half" },
	{ "alpha", 0, A_NONE, FOR_RENDER, o_alpha, NULL, "write an alpha channel (POV-Ray +UA)" },
	{ "block-size", 0, A_REQ, FOR_RENDER, o_block, "N", "render block size (default 32)" },
	{ "frames", 0, A_REQ, FOR_RENDER, o_frames, "N|A-B", "render frames 1..N or A..B (+KFI +KFF)" },
	{ "clock", 0, A_REQ, FOR_ALL, o_clock, "X", "the clock of a single picture (+K)" },
	{ "region", 0, A_REQ, FOR_RENDER, o_region, "X0,Y0,X1,Y1|I/N",
	  "render only pixels [X0,X1) x [Y0,Y1), or the I-th of N bands of rows" },
	{ "max-iterations", 0, A_REQ, FOR_ALL, o_max_iter, "N", "loop iteration limit (default 10000000)" },
	{ "max-total-iterations", 0, A_REQ, FOR_ALL, o_max_total, "N", "all loops together (default 10 x the above)" },
	{ "max-include-depth", 0, A_REQ, FOR_ALL, o_max_inc, "N", "include depth (default 64)" },
	{ "max-macro-depth", 0, A_REQ, FOR_ALL, o_max_macro, "N", "macro depth (default 1000)" },
	{ "max-nesting", 0, A_REQ, FOR_ALL, o_max_nest, "N", "nested blocks (default 10000)" },
	{ "max-objects", 0, A_REQ, FOR_ALL, o_max_obj, "N", "objects (default 100000000)" },
	{ "max-errors", 0, A_REQ, FOR_ALL, o_max_err, "N", "stop after N errors (default 20)" },
	{ "max-memory", 0, A_REQ, FOR_ALL, o_max_mem, "MIB", "the scene's memory (default half the machine's)" },
	{ "max-pixels", 0, A_REQ, FOR_ALL, o_max_pix, "N", "picture size limit (default 200000000)" },
	{ "max-string-length", 0, A_REQ, FOR_ALL, o_max_str, "N", "string length limit (default 1 MiB)" },
	{ "MD", 0, A_NONE, FOR_RENDER, o_md, NULL, "also write a make dependency file (OUT.d)" },
	{ "MF", 0, A_REQ, FOR_RENDER, o_mf, "FILE", "name of the dependency file" },
	{ "dump", 0, A_NONE, FOR_CHECK, o_dump, NULL, "print the evaluated scene graph" },
	{ "features", 0, A_NONE, FOR_CHECK, o_features, NULL, "list the POV-Ray features the scene uses" },
	{ "stats", 0, A_NONE, FOR_RENDER, o_stats, NULL, "print the closing summary even off a terminal" },
	{ "pov-options", 0, A_NONE, FOR_RENDER, o_pov_options, NULL,
	  "list POV-Ray's switches and INI keys and what strahl does with each" },
	{ "quiet", 'q', A_NONE, FOR_RENDER, o_quiet, NULL, "no progress line, no summary, no #debug output" },
	{ "help", 'h', A_NONE, FOR_ALL, o_help, NULL, "show this help" },
};
#define NOPTS (sizeof opts / sizeof opts[0])

static unsigned cmd_mask(const struct job *j)
{
	return strcmp(j->cmd, "check ") == 0 ? FOR_CHECK : strcmp(j->cmd, "export ") == 0 ? FOR_EXPORT : FOR_RENDER;
}

static int o_help(struct job *j, const char *v)
{
	(void)v;
	unsigned m = cmd_mask(j);
	if (m == FOR_RENDER)
		printf("Usage: %s [render] [OPTION | +SWITCH | KEY=VALUE | FILE.ini[SECTION]]... [FILE]\n"
		       "Compile a scene and render it (the built-in demo scene without FILE).\n"
		       "POV-Ray's switches and INI keys go anywhere among the options; later\n"
		       "settings override earlier ones.  '%s render --pov-options' lists them.\n\n",
		       progname, progname);
	else if (m == FOR_CHECK)
		printf("Usage: %s check [OPTION]... FILE\n"
		       "Compile FILE without rendering and print its diagnostics.\n\n", progname);
	else
		printf("Usage: %s export [OPTION]... FILE\n"
		       "Write the evaluated scene as flat POV-Ray SDL (loops, macros and\n"
		       "declarations resolved, transforms as matrix).\n\n", progname);
	for (size_t i = 0; i < NOPTS; i++) {
		const struct strahl_opt *o = &opts[i];
		if (!(o->cmds & m))
			continue;
		char left[64];
		if (o->name[0] >= 'A' && o->name[0] <= 'Z')
			snprintf(left, sizeof left, "-%s%s%s", o->name, o->argname ? " " : "", o->argname ? o->argname : "");
		else
			snprintf(left, sizeof left, "%s%c%s--%s%s%s%s", o->sh ? "-" : "    ", o->sh ? o->sh : ' ',
				 o->sh ? ", " : "", o->name, o->arg == A_OPT ? "[=" : o->arg == A_REQ ? "=" : "",
				 o->argname ? o->argname : "", o->arg == A_OPT ? "]" : "");
		if (strlen(left) > 26)
			printf("  %s\n  %-26s %s\n", left, "", o->help);
		else
			printf("  %-26s %s\n", left, o->help);
	}
	if (m == FOR_RENDER)
		printf("\nExit status: 0 success, 1 errors in the scene, 2 usage errors,\n"
		       "3 I/O or system errors, 128+N stopped by signal N (130 SIGINT, 143 SIGTERM).\n");
	return 2;
}

/* ---- the one loop ----------------------------------------------------------- */

static const struct strahl_opt *find_long(const char *name, size_t n, unsigned m)
{
	for (size_t i = 0; i < NOPTS; i++)
		if ((opts[i].cmds & m) && strlen(opts[i].name) == n && strncmp(opts[i].name, name, n) == 0)
			return &opts[i];
	return NULL;
}

static const struct strahl_opt *find_short(char c, unsigned m)
{
	for (size_t i = 0; i < NOPTS; i++)
		if ((opts[i].cmds & m) && opts[i].sh == c)
			return &opts[i];
	return NULL;
}

static bool numeric(const char *s)
{
	double d;
	return s && parse_double(s, &d);
}

/* Meant as a number, finite or not ("0.3", "nan", "inf", "1e999", "3x"),
 * and not a file: the value of -A rather than the scene. */
static bool number_like(const char *s)
{
	if (!s || numeric(s))
		return s != NULL;
	char *end;
	(void)strtod(s, &end);
	struct stat st;
	return end != s && stat(s, &st) != 0;
}

/* Is a "-X..." argument strahl's short option rather than POV-Ray's switch?
 * -o -q -h -I -MD -MF are strahl's; -W -H with a value mean the same in
 * both; -D is a declaration only with NAME=VALUE; -A only before a number. */
static bool strahl_short(const char *a, const char *next)
{
	if (a[0] != '-' || !a[1])
		return false;
	switch (a[1]) {
	case 'o': case 'I': return true;
	case 'q': case 'h': return a[2] == 0;
	case 'W': case 'H': return a[2] == 0 || numeric(a + 2);
	case 'D':
		if (a[2]) return strchr(a, '=') != NULL;
		return next && strchr(next, '=') && next[0] != '-' && next[0] != '+' &&
		       strncasecmp(next, "Declare=", 8) != 0;
	case 'A': return a[2] == 0 && number_like(next);
	default: return false;
	}
}

/* KEY=VALUE with KEY a word (an INI key on the command line). */
static bool ini_key_arg(const char *a)
{
	const char *eq = strchr(a, '=');
	if (!eq || eq == a)
		return false;
	for (const char *p = a; p < eq; p++)
		if (!(*p == '_' || (*p >= 'A' && *p <= 'Z') || (*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9')))
			return false;
	return true;
}

/* Set option o from val (arg as written); a refused value is named with
 * the option and what it takes. */
static int take(struct job *j, const struct strahl_opt *o, const char *val, const char *arg)
{
	app_allowed_take();
	int r = o->set(j, val);
	if (r == 1) {
		const char *allowed = app_allowed_take();
		char name[64];
		if (o->name[0] >= 'A' && o->name[0] <= 'Z')
			snprintf(name, sizeof name, "-%s", o->name);
		else if (arg[1] == '-' || !o->sh)
			snprintf(name, sizeof name, "--%s", o->name);
		else
			snprintf(name, sizeof name, "-%c", o->sh);
		size_t al = strlen(arg), vl = val ? strlen(val) : 0;
		bool inside = val && al > vl && strcmp(arg + al - vl, val) == 0; /* --x=V, -WV */
		usage_error(j->cmd, "invalid value '%s' %s '%s': %s takes %s%s", val ? val : "",
			    inside ? "in" : "for", arg, name, allowed ? allowed : o->argname ? o->argname : "no value",
			    allowed ? "" : " (see --help)");
		return EXIT_USAGE;
	}
	return r == 2 ? -1 : 0;
}

/* One argument at argv[*i]; *i moves past a value taken from the next one. */
static int one_arg(struct job *j, int argc, char **argv, int *i, bool *files_only)
{
	unsigned m = cmd_mask(j);
	const char *a = argv[*i], *next = *i + 1 < argc ? argv[*i + 1] : NULL;
	struct origin w = { NULL, 0, a };
	if (!*files_only && strcmp(a, "--") == 0) {
		*files_only = true;
		return 0;
	}
	if (!*files_only && a[0] == '-' && a[1] == '-') {
		const char *eq = strchr(a, '=');
		size_t n = eq ? (size_t)(eq - a - 2) : strlen(a + 2);
		const struct strahl_opt *o = find_long(a + 2, n, m);
		if (!o) {
			usage_error(j->cmd, "unknown option '%s'", a);
			return EXIT_USAGE;
		}
		if (o->arg == A_NONE && eq) {
			usage_error(j->cmd, "option '--%s' takes no value ('%s')", o->name, a);
			return EXIT_USAGE;
		}
		const char *val = eq ? eq + 1 : NULL;
		if (!val && o->arg == A_REQ) {
			if (!next) {
				usage_error(j->cmd, "option '%s' needs a value", a);
				return EXIT_USAGE;
			}
			val = argv[++*i];
		}
		return take(j, o, val, a);
	}
	if (!*files_only && (strcmp(a, "-MD") == 0 || strcmp(a, "-MF") == 0) && (m & FOR_RENDER)) {
		const struct strahl_opt *o = find_long(a + 1, 2, m);
		if (o->arg == A_REQ && !next) {
			usage_error(j->cmd, "option '%s' needs a file name", a);
			return EXIT_USAGE;
		}
		return take(j, o, o->arg == A_REQ ? argv[++*i] : NULL, a);
	}
	if (!*files_only && strahl_short(a, next)) {
		const struct strahl_opt *o = find_short(a[1], m);
		if (!o) {
			usage_error(j->cmd, "unknown option '%s'", a);
			return EXIT_USAGE;
		}
		const char *val = NULL;
		if (o->arg != A_NONE) {
			if (a[2]) {
				val = a + 2;
			} else if (!next) {
				usage_error(j->cmd, "option '%s' needs a value", a);
				return EXIT_USAGE;
			} else {
				val = argv[++*i];
			}
		}
		return take(j, o, val, a);
	}
	if (!*files_only && (a[0] == '+' || (a[0] == '-' && a[1])))
		return args_pov_switch(j, a, &w);
	if (!*files_only && ini_key_arg(a)) {
		const char *eq = strchr(a, '=');
		char key[128];
		snprintf(key, sizeof key, "%.*s", (int)(eq - a < 127 ? eq - a : 127), a);
		return args_pov_key(j, key, eq + 1, &w);
	}
	if (!*files_only && ini_is_arg(a))
		return ini_read(j, a, &w);
	if (j->input) {
		usage_error(j->cmd, "more than one scene file ('%s' and '%s')", j->input, a);
		return EXIT_USAGE;
	}
	j->input = a;
	return 0;
}

static bool is_file(const char *p)
{
	struct stat st;
	return stat(p, &st) == 0 && !S_ISDIR(st.st_mode);
}

/* POV-Ray's +Iscene: the name as given, else with ".pov" added. */
static void resolve_input(struct job *j)
{
	if (!j->input || strcmp(j->input, "-") == 0 || is_file(j->input))
		return;
	size_t n = strlen(j->input);
	char *p = own(NULL, xmalloc(n + 5));
	memcpy(p, j->input, n);
	strcpy(p + n, ".pov");
	if (is_file(p))
		j->input = p;
}

int args_read(struct job *j, int argc, char **argv, bool *done)
{
	bool files_only = false;
	*done = false;
	if (cmd_mask(j) == FOR_RENDER) {
		int rc = ini_read_default(j);
		if (rc)
			return rc;
	}
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i];
		/* a bare NAME with NAME.ini beside it is that INI file, as POV-Ray */
		if (!files_only && a[0] != '-' && a[0] != '+' && !strchr(a, '=') && !strchr(a, '.') &&
		    !is_file(a) && cmd_mask(j) == FOR_RENDER) {
			char ini[4096];
			snprintf(ini, sizeof ini, "%s.ini", a);
			if (is_file(ini)) {
				struct origin w = { NULL, 0, a };
				int rc = ini_read(j, own(NULL, xstrdup(ini)), &w);
				if (rc)
					return rc;
				continue;
			}
		}
		int rc = one_arg(j, argc, argv, &i, &files_only);
		if (rc < 0) {
			*done = true;
			return 0;
		}
		if (rc)
			return rc;
	}
	resolve_input(j);
	if (j->ro.aa_method < 0)
		j->ro.aa_method = 0;
	return 0;
}
