/* main.c - the strahl command line: options -> library calls -> exit status.
 *
 *   strahl render [options] [FILE.scene]   compile and render a picture
 *   strahl check [--dump] FILE             compile only: diagnostics
 *   strahl export [-o OUT] FILE            the evaluated scene as flat SDL
 *   strahl compare [options] A B           image metrics
 *
 * Exit status: 0 success, 1 errors in the scene (or images differ),
 * 2 usage errors, 3 I/O or system errors, 130 interrupted.
 */
#include <errno.h>
#include <getopt.h>
#include <limits.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>

#include "front/features.h"
#include "strahl/cli.h"
#include "strahl/compile.h"
#include "strahl/image.h"
#include "strahl/lower.h"
#include "strahl/render.h"
#include "util/arena.h"
#include "util/atomic.h"

#define STRAHL_VERSION "0.1.0"

enum { EXIT_SCENE = 1, EXIT_USAGE = 2, EXIT_IO = 3, EXIT_INTERRUPTED = 130 };

static const char *progname = "strahl";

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

/* ---- small helpers ---------------------------------------------------- */

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static void usage_error(const char *cmd, const char *fmt, ...)
{
	va_list ap;
	fprintf(stderr, "%s: ", progname);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fprintf(stderr, "\nTry '%s %s--help' for more information.\n", progname, cmd ? cmd : "");
}

static bool parse_int(const char *s, long lo, long hi, long *out)
{
	char *end;
	errno = 0;
	long v = strtol(s, &end, 10);
	if (errno || end == s || *end || v < lo || v > hi)
		return false;
	*out = v;
	return true;
}

static bool parse_double(const char *s, double *out)
{
	char *end;
	errno = 0;
	double v = strtod(s, &end);
	if (errno || end == s || *end || !(v == v))
		return false;
	*out = v;
	return true;
}

static double now_seconds(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- render options -------------------------------------------------- */

struct render_cli {
	const char *input;
	const char *output;
	const char *depfile;
	bool write_deps;
	bool quiet, stats;
	int bits;
	bool exr_float;
	long max_pixels;
	bool max_errors_given;
	struct render_opts ro;
	struct compile_opts co;
	/* growable arrays */
	const char **incs;
	size_t nincs;
	struct compile_define *defs;
	size_t ndefs;
};

static volatile sig_atomic_t interrupted;

/* Memory the option parsers allocate lives until exit; it is tracked here
 * and released by an atexit handler, so every return path stays simple. */
static void **owned;
static size_t nowned;

static void owned_release(void)
{
	for (size_t i = 0; i < nowned; i++)
		free(owned[i]);
	free(owned);
	owned = NULL;
	nowned = 0;
}

/* Remember p (a fresh allocation) or, for a grown block, replace old. */
static void *own(void *old, void *p)
{
	for (size_t i = 0; i < nowned && old; i++)
		if (owned[i] == old) {
			owned[i] = p;
			return p;
		}
	if (nowned == 0)
		atexit(owned_release);
	owned = realloc(owned, (nowned + 1) * sizeof *owned);
	if (!owned)
		oom_fail();
	owned[nowned++] = p;
	return p;
}

static void add_include(struct render_cli *c, const char *dir)
{
	c->incs = own(c->incs, xrealloc(c->incs, (c->nincs + 1) * sizeof *c->incs));
	c->incs[c->nincs++] = dir;
}

/* NAME=VALUE; returns false when there is no '='. */
static bool add_define(struct render_cli *c, const char *arg)
{
	const char *eq = strchr(arg, '=');
	if (!eq || eq == arg)
		return false;
	char *name = own(NULL, xmalloc((size_t)(eq - arg) + 1));
	memcpy(name, arg, (size_t)(eq - arg));
	name[eq - arg] = 0;
	c->defs = own(c->defs, xrealloc(c->defs, (c->ndefs + 1) * sizeof *c->defs));
	c->defs[c->ndefs].name = name;
	c->defs[c->ndefs].value = eq + 1;
	c->ndefs++;
	return true;
}

static bool looks_numeric(const char *s)
{
	double d;
	return s && parse_double(s, &d);
}

/* POV-Ray's switches (+W640 +H480 +Oout.png +A0.3 +R3 +AM2 +J -J +Iscene.pov
 * Declare=N=5 +L/dir +Q9 +WT2 +UA +FN16 +FE +BS16, bare -D).  Returns 1 when
 * arg was one (consumed), 0 when it is not, -1 on a bad value. *skip_next is
 * set when the next argument was consumed too. */
static int pov_switch(struct render_cli *c, const char *arg, const char *next, int *skip_next)
{
	*skip_next = 0;
	if (strncmp(arg, "Declare=", 8) == 0 || strncmp(arg, "declare=", 8) == 0)
		return add_define(c, arg + 8) ? 1 : -1;
	if (strcmp(arg, "-D") == 0) {
		/* -D NAME=VALUE declares; a bare -D is POV-Ray's "display off" */
		if (next && strchr(next, '=') && next[0] != '-' && next[0] != '+') {
			*skip_next = 1;
			return add_define(c, next) ? 1 : -1;
		}
		return 1;
	}
	if (strncmp(arg, "-D", 2) == 0 && strchr(arg, '='))
		return add_define(c, arg + 2) ? 1 : -1;
	if (arg[0] != '+' && arg[0] != '-')
		return 0;
	bool on = arg[0] == '+';
	const char *s = arg + 1;
	long n;
	double d;
	if (arg[0] == '-' && (s[0] == '-' || s[0] == 0))
		return 0; /* a long option or "-" */
	if (!on) {
		/* only the '-' forms strahl does not use itself */
		if (strcmp(s, "J") == 0) { c->ro.jitter = false; return 1; }
		if (strcmp(s, "UA") == 0) { c->ro.alpha = false; return 1; }
		if (strcmp(s, "A") == 0) {
			if (looks_numeric(next)) return 0; /* strahl's -A THRESHOLD */
			c->ro.aa_method = 0;
			return 1;
		}
		if (s[0] == 'A' && looks_numeric(s + 1)) { c->ro.aa_method = 0; return 1; }
		if (strcmp(s, "GA") == 0 || strcmp(s, "P") == 0 || strcmp(s, "X") == 0 ||
		    strcmp(s, "V") == 0 || strcmp(s, "F") == 0)
			return 1;
		return 0;
	}
	switch (s[0]) {
	case 'W':
		if (s[1] == 'T') {
			if (!parse_int(s + 2, 1, 4096, &n)) return -1;
			c->ro.threads = (int)n;
			return 1;
		}
		if (!parse_int(s + 1, 1, INT_MAX, &n)) return -1;
		c->ro.width = (int)n;
		return 1;
	case 'H':
		if (!parse_int(s + 1, 1, INT_MAX, &n)) return -1;
		c->ro.height = (int)n;
		return 1;
	case 'O':
		if (!s[1]) return -1;
		c->output = s + 1;
		return 1;
	case 'I':
		if (!s[1]) return -1;
		c->input = s + 1;
		return 1;
	case 'L':
		if (!s[1]) return -1;
		add_include(c, s + 1);
		return 1;
	case 'Q':
		if (!parse_int(s + 1, 0, 11, &n)) return -1;
		c->ro.quality = n > 9 ? 9 : (int)n;
		return 1;
	case 'R':
		if (!parse_int(s + 1, 1, 9, &n)) return -1;
		c->ro.aa_depth = (int)n;
		return 1;
	case 'J':
		c->ro.jitter = true;
		if (s[1]) {
			if (!parse_double(s + 1, &d)) return -1;
			c->ro.jitter_amount = dclamp(d, 0, 1);
		}
		return 1;
	case 'U':
		if (strcmp(s, "UA") == 0) { c->ro.alpha = true; return 1; }
		return -1;
	case 'B':
		if (s[1] == 'S' && parse_int(s + 2, 4, 4096, &n)) { c->ro.block_size = (int)n; return 1; }
		return -1;
	case 'F':
		if (s[1] == 'N' || s[1] == 'n') {
			if (!s[2]) { c->bits = 8; return 1; }
			if (!parse_int(s + 2, 5, 16, &n)) return -1;
			c->bits = n > 8 ? 16 : 8;
			return 1;
		}
		if (s[1] == 'E' || s[1] == 'e') { c->bits = -1; return 1; }
		return -1;
	case 'A':
		if (s[1] == 'M') {
			if (!parse_int(s + 2, 1, 2, &n)) return -1;
			c->ro.aa_method = (int)n;
			return 1;
		}
		if (c->ro.aa_method == 0) c->ro.aa_method = 1;
		if (s[1]) {
			if (!parse_double(s + 1, &d)) return -1;
			c->ro.aa_threshold = dclamp(d, 0, 1);
		}
		return 1;
	case 'D': case 'P': case 'X': case 'V': case 'G':
		return 1; /* display, pause, abort, verbose, console streams: ignored */
	default:
		return -1;
	}
}

/* ---- progress ---------------------------------------------------------- */

struct progress {
	double start, last;
	bool shown;
};

static void progress_cb(void *ud, double frac, uint64_t rays)
{
	struct progress *p = ud;
	double t = now_seconds();
	if (t - p->last < 0.25 && frac < 1.0)
		return;
	p->last = t;
	double el = t - p->start;
	double left = frac > 0 ? el * (1 - frac) / frac : 0;
	double rps = el > 0 ? (double)rays / el : 0;
	fprintf(stderr, "\rstrahl: %5.1f%%  %7.2f Mrays/s  %4.0f s left ", 100 * frac, rps / 1e6, left);
	fflush(stderr);
	p->shown = true;
}

/* ---- dependency file (-MD) --------------------------------------------- */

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

/* ---- commands ---------------------------------------------------------- */

static void render_help(void)
{
	printf("Usage: %s render [OPTION]... [FILE.scene]\n"
	       "Compile a scene and render it to a PNG or OpenEXR picture.\n"
	       "Without FILE, renders the built-in demo scene.\n\n"
	       "  -o, --output=OUT       picture to write (.png or .exr; default FILE.png)\n"
	       "  -W, --width=N          width in pixels (default 800)\n"
	       "  -H, --height=N         height in pixels (default 600)\n"
	       "  -D NAME=VALUE          declare a float or string identifier\n"
	       "  -I, --include=DIR      add DIR to the include search path\n"
	       "      --threads=N        render threads (default: all cores)\n"
	       "  -A THRESHOLD           adaptive anti-aliasing with this threshold\n"
	       "      --aa-method=1|2    POV-Ray's sampling method (default 1)\n"
	       "      --aa-depth=N       anti-aliasing depth 1..9 (default 3)\n"
	       "      --jitter[=AMOUNT]  jitter anti-aliasing samples (default on with AA)\n"
	       "      --no-jitter        no jitter\n"
	       "      --spp=N            stratified supersampling, N samples per pixel\n"
	       "      --quality=Q        POV-Ray quality 0..9 (default 9), or a preset:\n"
	       "                         draft, preview, final, reference\n"
	       "      --bits=8|16        PNG bit depth (default 8)\n"
	       "      --exr-float        write 32-bit float OpenEXR instead of half\n"
	       "      --alpha            write an alpha channel (POV-Ray +UA)\n"
	       "      --block-size=N     render block size (default 32)\n"
	       "      --max-iterations=N loop iteration limit (default 10000000)\n"
	       "      --max-total-iterations=N  all loops together (default 10 x the above)\n"
	       "      --max-include-depth=N, --max-macro-depth=N, --max-nesting=N,\n"
	       "      --max-objects=N, --max-errors=N, --max-pixels=N,\n"
	       "      --max-string-length=N  other limits\n"
	       "  -MD                    also write a make dependency file (OUT.d)\n"
	       "  -MF FILE               name of the dependency file\n"
	       "      --stats            print phase times and ray counts\n"
	       "  -q, --quiet            no progress line, no #debug output\n"
	       "  -h, --help             show this help\n\n"
	       "POV-Ray's switches are accepted too: +W640 +H480 +Oout.png +A0.3 +AM2 +R3\n"
	       "+J -J +Q9 +WT2 +UA +FN16 +FE +BS32 +Iscene.pov +L/dir Declare=N=5 -D.\n",
	       progname);
}

static char *default_output(const char *input, const char *ext)
{
	size_t n = strlen(input);
	const char *dot = strrchr(input, '.');
	const char *slash = strrchr(input, '/');
	if (dot && (!slash || dot > slash))
		n = (size_t)(dot - input);
	char *out = xmalloc(n + strlen(ext) + 1);
	memcpy(out, input, n);
	strcpy(out + n, ext);
	return out;
}

static bool has_ext(const char *path, const char *ext)
{
	size_t n = strlen(path), e = strlen(ext);
	return n > e && strcasecmp(path + n - e, ext) == 0;
}

/* Named presets, chosen from the measured speed/accuracy curve (make
 * tradeoff; the figures are in strahl(1)). */
static bool apply_preset(struct render_opts *ro, const char *name)
{
	if (strcmp(name, "draft") == 0) {
		ro->aa_method = 0;
		ro->spp = 0;
	} else if (strcmp(name, "preview") == 0) {
		ro->aa_method = 1;
		ro->aa_threshold = 0.3;
		ro->aa_depth = 2;
		ro->spp = 0;
	} else if (strcmp(name, "final") == 0) {
		ro->aa_method = 1;
		ro->aa_threshold = 0.1;
		ro->aa_depth = 3;
		ro->spp = 0;
	} else if (strcmp(name, "reference") == 0) {
		ro->aa_method = 0;
		ro->spp = 64;
	} else {
		return false;
	}
	return true;
}


enum {
	OPT_THREADS = 256, OPT_AA_METHOD, OPT_AA_DEPTH, OPT_JITTER, OPT_NO_JITTER, OPT_SPP,
	OPT_QUALITY, OPT_BITS, OPT_EXR_FLOAT, OPT_ALPHA, OPT_BLOCK, OPT_STATS, OPT_MAX_ITER,
	OPT_MAX_INC, OPT_MAX_MACRO, OPT_MAX_NEST, OPT_MAX_OBJ, OPT_MAX_ERR, OPT_MAX_PIX, OPT_MAX_STR,
	OPT_MD, OPT_MF, OPT_DUMP, OPT_MAX_TOTAL, OPT_FEATURES
};

/* The limits options, the same for render, check and export. */
#define LIMIT_LONGOPTS                                                          \
	{ "max-iterations", required_argument, NULL, OPT_MAX_ITER },            \
	{ "max-total-iterations", required_argument, NULL, OPT_MAX_TOTAL },     \
	{ "max-include-depth", required_argument, NULL, OPT_MAX_INC },          \
	{ "max-macro-depth", required_argument, NULL, OPT_MAX_MACRO },          \
	{ "max-nesting", required_argument, NULL, OPT_MAX_NEST },               \
	{ "max-objects", required_argument, NULL, OPT_MAX_OBJ },                \
	{ "max-errors", required_argument, NULL, OPT_MAX_ERR },                 \
	{ "max-pixels", required_argument, NULL, OPT_MAX_PIX },                 \
	{ "max-string-length", required_argument, NULL, OPT_MAX_STR }

/* One limits option: 1 = taken, 0 = a bad value, -1 = not a limits option. */
static int limit_option(struct render_cli *c, int ch, const char *arg)
{
	struct compile_limits *l = &c->co.limits;
	long n;
	switch (ch) {
	case OPT_MAX_ITER:
		if (!parse_int(arg, 1, LONG_MAX, &n)) return 0;
		l->max_loop_iterations = n; return 1;
	case OPT_MAX_TOTAL:
		if (!parse_int(arg, 1, LONG_MAX, &n)) return 0;
		l->max_total_iterations = n; return 1;
	case OPT_MAX_INC:
		if (!parse_int(arg, 1, 100000, &n)) return 0;
		l->max_include_depth = (int)n; return 1;
	case OPT_MAX_MACRO:
		if (!parse_int(arg, 1, 1000000, &n)) return 0;
		l->max_macro_depth = (int)n; return 1;
	case OPT_MAX_NEST:
		if (!parse_int(arg, 1, 100000000, &n)) return 0;
		l->max_nesting = (int)n; return 1;
	case OPT_MAX_OBJ:
		if (!parse_int(arg, 1, LONG_MAX, &n)) return 0;
		l->max_objects = (size_t)n; return 1;
	case OPT_MAX_ERR:
		if (!parse_int(arg, 1, 1000000, &n)) return 0;
		l->max_errors = (int)n;
		c->max_errors_given = true;
		return 1;
	case OPT_MAX_STR:
		if (!parse_int(arg, 1, LONG_MAX, &n)) return 0;
		l->max_string_length = (size_t)n; return 1;
	case OPT_MAX_PIX: /* render's; check and export make no picture */
		if (!parse_int(arg, 1, LONG_MAX, &n)) return 0;
		c->max_pixels = n; return 1;
	default:
		return -1;
	}
}

/* Wire the command line's include folders and declarations into the
 * compile options (path already set) and compile; diagnostics go to diag
 * (NULL: standard error, coloured on a terminal). */
static bool compile_cli(struct render_cli *c, struct compile_result *cr, FILE *diag)
{
	c->co.include_dirs = c->incs;
	c->co.ninclude_dirs = c->nincs;
	c->co.defines = c->defs;
	c->co.ndefines = c->ndefs;
	c->co.diag = diag ? diag : stderr;
	c->co.diag_colour = !diag && isatty(2) && getenv("NO_COLOR") == NULL;
	c->co.cancel = &interrupted;
	return strahl_compile(&c->co, cr);
}

static int cmd_render(int argc, char **argv)
{
	struct render_cli c;
	memset(&c, 0, sizeof c);
	render_opts_default(&c.ro);
	compile_opts_default(&c.co);
	c.bits = 8;
	c.max_pixels = 200000000L;

	/* First pass: POV-Ray switches and -MD/-MF, which getopt cannot read. */
	char **rest = own(NULL, xcalloc((size_t)argc + 1, sizeof *rest));
	int nrest = 0;
	rest[nrest++] = argv[0];
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (strcmp(a, "--") == 0) {
			while (i < argc)
				rest[nrest++] = argv[i++];
			break;
		}
		if (strcmp(a, "-MD") == 0) { c.write_deps = true; continue; }
		if (strcmp(a, "-MF") == 0) {
			if (i + 1 >= argc) { usage_error("render ", "option '-MF' needs a file name"); return EXIT_USAGE; }
			c.depfile = argv[++i];
			continue;
		}
		int skip;
		int r = pov_switch(&c, a, i + 1 < argc ? argv[i + 1] : NULL, &skip);
		if (r < 0) { usage_error("render ", "invalid switch '%s'", a); return EXIT_USAGE; }
		if (r > 0) { i += skip; continue; }
		rest[nrest++] = argv[i];
	}
	rest[nrest] = NULL;

	static const struct option longopts[] = {
		{ "output", required_argument, NULL, 'o' },
		{ "width", required_argument, NULL, 'W' },
		{ "height", required_argument, NULL, 'H' },
		{ "include", required_argument, NULL, 'I' },
		{ "threads", required_argument, NULL, OPT_THREADS },
		{ "aa-method", required_argument, NULL, OPT_AA_METHOD },
		{ "aa-depth", required_argument, NULL, OPT_AA_DEPTH },
		{ "jitter", optional_argument, NULL, OPT_JITTER },
		{ "no-jitter", no_argument, NULL, OPT_NO_JITTER },
		{ "spp", required_argument, NULL, OPT_SPP },
		{ "quality", required_argument, NULL, OPT_QUALITY },
		{ "bits", required_argument, NULL, OPT_BITS },
		{ "exr-float", no_argument, NULL, OPT_EXR_FLOAT },
		{ "alpha", no_argument, NULL, OPT_ALPHA },
		{ "block-size", required_argument, NULL, OPT_BLOCK },
		{ "stats", no_argument, NULL, OPT_STATS },
		LIMIT_LONGOPTS,
		{ "quiet", no_argument, NULL, 'q' },
		{ "help", no_argument, NULL, 'h' },
		{ NULL, 0, NULL, 0 },
	};
	optind = 1;
	opterr = 0;
	int ch;
	long n;
	double d;
	while ((ch = getopt_long(nrest, rest, ":o:W:H:I:A:qh", longopts, NULL)) != -1) {
		switch (ch) {
		case 'o': c.output = optarg; break;
		case 'W':
			if (!parse_int(optarg, 1, INT_MAX, &n)) goto bad_value;
			c.ro.width = (int)n; break;
		case 'H':
			if (!parse_int(optarg, 1, INT_MAX, &n)) goto bad_value;
			c.ro.height = (int)n; break;
		case 'I': add_include(&c, optarg); break;
		case 'A':
			if (!parse_double(optarg, &d) || d < 0) goto bad_value;
			c.ro.aa_threshold = dclamp(d, 0, 1);
			if (c.ro.aa_method == 0) c.ro.aa_method = 1;
			break;
		case OPT_THREADS:
			if (!parse_int(optarg, 1, 4096, &n)) goto bad_value;
			c.ro.threads = (int)n; break;
		case OPT_AA_METHOD:
			if (!parse_int(optarg, 0, 2, &n)) goto bad_value;
			c.ro.aa_method = (int)n; break;
		case OPT_AA_DEPTH:
			if (!parse_int(optarg, 1, 9, &n)) goto bad_value;
			c.ro.aa_depth = (int)n; break;
		case OPT_JITTER:
			c.ro.jitter = true;
			if (optarg) {
				if (!parse_double(optarg, &d)) goto bad_value;
				c.ro.jitter_amount = dclamp(d, 0, 1);
			}
			break;
		case OPT_NO_JITTER: c.ro.jitter = false; break;
		case OPT_SPP:
			if (!parse_int(optarg, 1, 65536, &n)) goto bad_value;
			c.ro.spp = (int)n; break;
		case OPT_QUALITY:
			if (parse_int(optarg, 0, 11, &n)) {
				c.ro.quality = n > 9 ? 9 : (int)n;
			} else if (!apply_preset(&c.ro, optarg)) {
				goto bad_value;
			}
			break;
		case OPT_BITS:
			if (!parse_int(optarg, 8, 16, &n) || (n != 8 && n != 16)) goto bad_value;
			c.bits = (int)n; break;
		case OPT_EXR_FLOAT: c.exr_float = true; break;
		case OPT_ALPHA: c.ro.alpha = true; break;
		case OPT_BLOCK:
			if (!parse_int(optarg, 4, 4096, &n)) goto bad_value;
			c.ro.block_size = (int)n; break;
		case OPT_STATS: c.stats = true; break;
		case OPT_MAX_ITER: case OPT_MAX_TOTAL: case OPT_MAX_INC: case OPT_MAX_MACRO:
		case OPT_MAX_NEST: case OPT_MAX_OBJ: case OPT_MAX_ERR: case OPT_MAX_STR: case OPT_MAX_PIX:
			if (limit_option(&c, ch, optarg) == 0) goto bad_value;
			break;
		case 'q': c.quiet = true; break;
		case 'h': render_help(); return 0;
		case ':':
			usage_error("render ", "option '%s' needs a value", rest[optind - 1]);
			return EXIT_USAGE;
		default:
			usage_error("render ", "unknown option '%s'", rest[optind - 1]);
			return EXIT_USAGE;
		bad_value:
			usage_error("render ", "invalid value '%s'", optarg);
			return EXIT_USAGE;
		}
	}
	if (optind < nrest) {
		if (c.input) { usage_error("render ", "more than one scene file ('%s')", rest[optind]); return EXIT_USAGE; }
		c.input = rest[optind++];
	}
	if (optind < nrest) {
		usage_error("render ", "more than one scene file ('%s')", rest[optind]);
		return EXIT_USAGE;
	}

	/* the picture's size and memory, before any work */
	if ((double)c.ro.width * (double)c.ro.height > (double)c.max_pixels) {
		fprintf(stderr, "%s: error: image of %dx%d pixels exceeds the limit of %ld pixels "
			"(%.0f MiB); raise it with --max-pixels\n", progname, c.ro.width, c.ro.height,
			c.max_pixels, (double)c.ro.width * c.ro.height * 16.0 / 1048576.0);
		return EXIT_USAGE;
	}

	char *owned_output = NULL;
	if (!c.output) {
		owned_output = own(NULL, c.input ? default_output(c.input, ".png") : xstrdup("demo.png"));
		c.output = owned_output;
	}
	struct stat ost;
	bool special = strcmp(c.output, "-") == 0 ||
		       (stat(c.output, &ost) == 0 && !S_ISREG(ost.st_mode) && !S_ISDIR(ost.st_mode));
	enum img_format ofmt;
	if (!special && !img_format_from_ext(strrchr(c.output, '.'), &ofmt)) {
		usage_error("render ", "output '%s' must end in .png, .exr, .tga, .ppm, .hdr, .bmp, .jpg or .jpeg",
			    c.output);
		return EXIT_USAGE;
	}
	if (c.bits < 0 && !has_ext(c.output, ".exr")) {
		usage_error("render ", "+FE asks for OpenEXR, but the output '%s' is not .exr", c.output);
		return EXIT_USAGE;
	}

	/* compile */
	c.co.path = c.input ? c.input : "<demo>";
	if (!c.input) {
		c.co.text = demo_scene;
		c.co.text_len = sizeof demo_scene - 1;
	}
	c.co.image_width = c.ro.width;
	c.co.image_height = c.ro.height;
	c.co.quiet = c.quiet;

	double t0 = now_seconds();
	struct compile_result cr;
	bool ok = compile_cli(&c, &cr, NULL);
	double t_parse = now_seconds() - t0;
	if (interrupted) {
		compile_result_release(&cr);
		fprintf(stderr, "%s: interrupted; '%s' was not written\n", progname, c.output);
		return EXIT_INTERRUPTED;
	}
	if (!ok) {
		int rc = cr.oom || cr.io_error ? EXIT_IO : EXIT_SCENE;
		compile_result_release(&cr);
		return rc;
	}

	/* render */
	struct image *im = img_new(c.ro.width, c.ro.height);
	int rc = 0;
	if (!im) {
		fprintf(stderr, "%s: error: out of memory for a %dx%d image\n", progname, c.ro.width, c.ro.height);
		rc = EXIT_IO;
		goto done;
	}
	struct progress pr = { now_seconds(), 0, false };
	if (!c.quiet && isatty(2)) {
		c.ro.progress = progress_cb;
		c.ro.progress_ud = &pr;
	}
	c.ro.cancel = &interrupted;
	struct render_stats st;
	memset(&st, 0, sizeof st);
	char err[512];
	double t1 = now_seconds();
	struct rform *rf = lower_scene(cr.scene, c.ro.threads);
	st.seconds_lower = now_seconds() - t1;
	bool rendered = render_frame(rf, &c.ro, im, &st, err, sizeof err);
	lower_free(rf);
	double t_render = now_seconds() - t1;
	if (pr.shown)
		fputs("\n", stderr);
	if (interrupted) {
		fprintf(stderr, "%s: interrupted; '%s' was not written\n", progname, c.output);
		rc = EXIT_INTERRUPTED;
		goto done;
	}
	if (!rendered) {
		fprintf(stderr, "%s: error: %s\n", progname, err);
		rc = EXIT_IO;
		goto done;
	}

	struct img_write_opts wo;
	memset(&wo, 0, sizeof wo);
	wo.bits = c.bits == 16 ? 16 : 8;
	wo.alpha = c.ro.alpha;
	wo.exr_float = c.exr_float;
	wo.enc.linear = cr.scene->gamma_mode == GAMMA_NONE;
	wo.enc.working_gamma = cr.scene->gamma_mode == GAMMA_ASSUMED ? cr.scene->assumed_gamma : 1.0;
	if (c.write_deps) {
		char *dep = NULL; /* OUTPUT.d, as x.png.d and x.exr.d */
		enum img_format dfmt;
		if (!c.depfile && img_format_from_ext(strrchr(c.output, '.'), &dfmt)) {
			dep = xmalloc(strlen(c.output) + 3);
			strcpy(dep, c.output);
			strcat(dep, ".d");
		} else if (!c.depfile) {
			dep = default_output(c.output, ".png.d");
		}
		bool dok = write_deps(c.depfile ? c.depfile : dep, c.output, &cr, err, sizeof err);
		free(dep);
		if (!dok) {
			fprintf(stderr, "%s: error: %s\n", progname, err);
			rc = EXIT_IO;
			goto done;
		}
	}
	if (!img_write(c.output, im, &wo, err, sizeof err)) {
		fprintf(stderr, "%s: error: %s\n", progname, err);
		rc = EXIT_IO;
		goto done;
	}
	if (c.stats) {
		uint64_t total = st.rays_camera + st.rays_shadow + st.rays_reflected + st.rays_refracted;
		fprintf(stderr,
			"strahl statistics for %s (%dx%d)\n"
			"  parse      %10.3f s\n"
			"  lower      %10.3f s   render form %zu bytes\n"
			"  render     %10.3f s   (%.3f s wall)\n"
			"  camera rays     %12llu\n"
			"  shadow rays     %12llu\n"
			"  reflected rays  %12llu\n"
			"  refracted rays  %12llu\n"
			"  total rays      %12llu   %.2f Mrays/s\n"
			"  BVH node tests  %12llu\n"
			"  primitive tests %12llu\n",
			c.input ? c.input : "<demo>", c.ro.width, c.ro.height, t_parse, st.seconds_lower,
			st.bytes_render_form, st.seconds_render, t_render,
			(unsigned long long)st.rays_camera, (unsigned long long)st.rays_shadow,
			(unsigned long long)st.rays_reflected, (unsigned long long)st.rays_refracted,
			(unsigned long long)total, t_render > 0 ? (double)total / t_render / 1e6 : 0.0,
			(unsigned long long)st.tests_bvh_node, (unsigned long long)st.tests_primitive);
	}
done:
	img_free(im);
	compile_result_release(&cr);
	return rc;
}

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
static int check_features(struct render_cli *c)
{
	char *text = NULL;
	size_t len = 0;
	FILE *mem = open_memstream(&text, &len);
	struct compile_result cr;
	if (!mem) {
		fprintf(stderr, "%s: error: out of memory\n", progname);
		return EXIT_IO;
	}
	c->co.features = true;
	/* every use of an unmodelled feature is an error: let far more than
	 * the usual 20 pass, but not so many that their text fills memory */
	if (!c->max_errors_given)
		c->co.limits.max_errors = 10000;
	bool ok = compile_cli(c, &cr, mem);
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
	if (interrupted) {
		rc = EXIT_INTERRUPTED;
	} else if (cr.oom || cr.io_error) {
		rc = EXIT_IO;
	} else {
		feature_print(stdout, &cr);
		if (fflush(stdout) != 0) {
			fprintf(stderr, "%s: error: cannot write the feature list: %s\n", progname, strerror(errno));
			rc = EXIT_IO;
		} else if (!ok && others > 0) {
			rc = EXIT_SCENE;
		}
	}
	compile_features_release(&cr);
	compile_result_release(&cr);
	return rc;
}

static int cmd_check(int argc, char **argv)
{
	static const struct option longopts[] = {
		{ "dump", no_argument, NULL, OPT_DUMP },
		{ "features", no_argument, NULL, OPT_FEATURES },
		{ "include", required_argument, NULL, 'I' },
		LIMIT_LONGOPTS,
		{ "help", no_argument, NULL, 'h' },
		{ NULL, 0, NULL, 0 },
	};
	struct render_cli c;
	memset(&c, 0, sizeof c);
	compile_opts_default(&c.co);
	bool dump = false, features = false;
	optind = 1;
	opterr = 0;
	int ch, lr;
	while ((ch = getopt_long(argc, argv, ":I:D:h", longopts, NULL)) != -1) {
		if ((lr = limit_option(&c, ch, optarg)) >= 0) {
			if (lr == 0) { usage_error("check ", "invalid value '%s'", optarg); return EXIT_USAGE; }
			continue;
		}
		switch (ch) {
		case OPT_DUMP: dump = true; break;
		case OPT_FEATURES: features = true; break;
		case 'I': add_include(&c, optarg); break;
		case 'D':
			if (!add_define(&c, optarg)) { usage_error("check ", "invalid declaration '%s'", optarg); return EXIT_USAGE; }
			break;
		case 'h':
			printf("Usage: %s check [--dump] [--features] [-I DIR] [-D NAME=VALUE] [--max-...=N] FILE\n"
			       "Compile FILE without rendering: print its diagnostics; with --dump,\n"
			       "print the evaluated scene graph with source locations; with\n"
			       "--features, list the POV-Ray features it uses and whether strahl\n"
			       "models them.  The --max-* limits are those of 'render'.\n", progname);
			return 0;
		case ':':
			usage_error("check ", "option '%s' needs a value", argv[optind - 1]);
			return EXIT_USAGE;
		default:
			usage_error("check ", "unknown option '%s'", argv[optind - 1]);
			return EXIT_USAGE;
		}
	}
	if (optind + 1 != argc) {
		if (optind >= argc)
			usage_error("check ", "missing scene file");
		else
			usage_error("check ", "more than one scene file");
		return EXIT_USAGE;
	}
	c.co.path = argv[optind];
	if (features)
		return check_features(&c);
	struct compile_result cr;
	bool ok = compile_cli(&c, &cr, NULL);
	if (interrupted) {
		compile_result_release(&cr);
		return EXIT_INTERRUPTED;
	}
	if (ok && dump)
		scene_dump(stdout, cr.scene);
	int rc = ok ? 0 : (cr.oom || cr.io_error) ? EXIT_IO : EXIT_SCENE;
	compile_result_release(&cr);
	return rc;
}

static int cmd_export(int argc, char **argv)
{
	const char *out = NULL;
	struct render_cli c;
	memset(&c, 0, sizeof c);
	compile_opts_default(&c.co);
	optind = 1;
	opterr = 0;
	int ch;
	static const struct option longopts[] = {
		{ "output", required_argument, NULL, 'o' },
		{ "include", required_argument, NULL, 'I' },
		LIMIT_LONGOPTS,
		{ "help", no_argument, NULL, 'h' },
		{ NULL, 0, NULL, 0 },
	};
	int lr;
	while ((ch = getopt_long(argc, argv, ":o:I:D:h", longopts, NULL)) != -1) {
		if ((lr = limit_option(&c, ch, optarg)) >= 0) {
			if (lr == 0) { usage_error("export ", "invalid value '%s'", optarg); return EXIT_USAGE; }
			continue;
		}
		switch (ch) {
		case 'o': out = optarg; break;
		case 'I': add_include(&c, optarg); break;
		case 'D':
			if (!add_define(&c, optarg)) { usage_error("export ", "invalid declaration '%s'", optarg); return EXIT_USAGE; }
			break;
		case 'h':
			printf("Usage: %s export [-o OUT.pov] [-I DIR] [-D NAME=VALUE] [--max-...=N] FILE\n"
			       "Write the evaluated scene as flat POV-Ray SDL (loops, macros and\n"
			       "declarations resolved, transforms as matrix).  The --max-* limits\n"
			       "are those of 'render'.\n", progname);
			return 0;
		case ':':
			usage_error("export ", "option '%s' needs a value", argv[optind - 1]);
			return EXIT_USAGE;
		default:
			usage_error("export ", "unknown option '%s'", argv[optind - 1]);
			return EXIT_USAGE;
		}
	}
	if (optind + 1 != argc) {
		usage_error("export ", "expected one scene file");
		return EXIT_USAGE;
	}
	c.co.path = argv[optind];
	struct compile_result cr;
	if (!compile_cli(&c, &cr, NULL)) {
		int rc = (cr.oom || cr.io_error) ? EXIT_IO : EXIT_SCENE;
		compile_result_release(&cr);
		return rc;
	}
	char err[512];
	int rc = 0;
	if (out) {
		struct atomic_file af;
		if (!atomic_open(&af, out, err, sizeof err)) {
			fprintf(stderr, "%s: error: %s\n", progname, err);
			rc = EXIT_IO;
		} else if (!scene_export_sdl(af.fp, cr.scene)) {
			atomic_abort(&af);
			fprintf(stderr, "%s: error: cannot write '%s'\n", progname, out);
			rc = EXIT_IO;
		} else if (!atomic_commit(&af, err, sizeof err)) {
			fprintf(stderr, "%s: error: %s\n", progname, err);
			rc = EXIT_IO;
		}
	} else if (!scene_export_sdl(stdout, cr.scene) || fflush(stdout) != 0) {
		rc = EXIT_IO;
	}
	compile_result_release(&cr);
	return rc;
}

static void main_help(void)
{
	printf("Usage: %s COMMAND [OPTION]... [FILE]\n"
	       "strahl compiles POV-Ray scene files and renders them.\n\n"
	       "Commands:\n"
	       "  render [FILE.scene]   render a picture (the built-in demo without FILE)\n"
	       "  check FILE            compile only: diagnostics and exit status\n"
	       "  export FILE           write the evaluated scene as flat POV-Ray SDL\n"
	       "  compare A B           compare two pictures (PSNR, RMSE, heat map)\n\n"
	       "  -h, --help            show this help ('%s COMMAND --help' for more)\n"
	       "  -V, --version         show the version\n\n"
	       "Exit status: 0 success, 1 errors in the scene or images differ,\n"
	       "2 usage errors, 3 I/O or system errors.\n", progname, progname);
}

int main(int argc, char **argv)
{
	atomic_install_signal_cleanup(&interrupted);

	if (argc < 2) {
		main_help();
		return EXIT_USAGE;
	}
	const char *cmd = argv[1];
	if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0 || strcmp(cmd, "help") == 0) {
		main_help();
		return 0;
	}
	if (strcmp(cmd, "--version") == 0 || strcmp(cmd, "-V") == 0) {
		printf("strahl %s\n", STRAHL_VERSION);
		return 0;
	}
	if (strcmp(cmd, "render") == 0)
		return cmd_render(argc - 1, argv + 1);
	if (strcmp(cmd, "check") == 0)
		return cmd_check(argc - 1, argv + 1);
	if (strcmp(cmd, "export") == 0)
		return cmd_export(argc - 1, argv + 1);
	if (strcmp(cmd, "compare") == 0)
		return cmd_compare(argc - 1, argv + 1);
	/* POV-Ray habit: strahl +Iscene.pov +W640 ... */
	if (cmd[0] == '+' || strncmp(cmd, "Declare=", 8) == 0) {
		argv[0] = (char *)"render";
		return cmd_render(argc, argv);
	}
	usage_error(NULL, "unknown command '%s'", cmd);
	return EXIT_USAGE;
}
