/* povopts.c - POV-Ray 3.7's switches and INI keys: one table, read the same
 * way from the command line (+W160, -GA, Width=160) and from INI files.
 * Each entry is honoured, accepted and ignored with a warning, or refused
 * with an error; `strahl render --pov-options` prints the table, and the
 * README and strahl(1) list it (tests/sh/pov_options.sh keeps them equal). */
#include <ctype.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "app/app.h"
#include "math/vec.h"
#include "util/arena.h"

enum pov_class { HONOURED, IGNORED, REFUSED };

struct pov_opt;
/* on: 1 for '+', 0 for '-', -1 for an INI key; val: what follows the
 * switch letters or the '='.  0 ok, 1 bad value, 2 refused (message out). */
typedef int (*pov_set)(struct job *j, const struct pov_opt *o, int on, const char *val,
		       const struct origin *w);

struct pov_opt {
	const char *key;   /* INI key, case-insensitive */
	const char *sw;    /* switch letters (case-insensitive), NULL: INI only */
	enum pov_class cls;
	pov_set set;
	const char *note;  /* what strahl does */
};

/* ---- values -------------------------------------------------------------- */

static bool bool_word(const char *v, bool *b)
{
	static const char *const yes[] = { "on", "true", "yes", "1" };
	static const char *const no[] = { "off", "false", "no", "0" };
	for (int i = 0; i < 4; i++) {
		if (strcasecmp(v, yes[i]) == 0) { *b = true; return true; }
		if (strcasecmp(v, no[i]) == 0) { *b = false; return true; }
	}
	app_allowed("on or off (also true/false, yes/no, 1/0)");
	return false;
}

/* A switch's sign, or an INI key's on/off word. */
static bool want_bool(int on, const char *val, bool *b)
{
	if (on >= 0) {
		*b = on == 1;
		return true;
	}
	return bool_word(val, b);
}

static bool want_int(const char *val, long lo, long hi, long *n)
{
	double d;
	if (parse_int(val, lo, hi, n))
		return true;
	/* POV-Ray reads numbers as floats: Width=320.0 */
	if (!parse_double(val, &d) || d < (double)lo || d > (double)hi) {
		app_allowed("a whole number from %ld to %ld", lo, hi);
		return false;
	}
	*n = (long)d;
	return true;
}

/* A finite number >= lo. */
static bool want_number(const char *val, double lo, double *d)
{
	if (parse_double(val, d) && *d >= lo)
		return true;
	if (lo > -HUGE_VAL)
		app_allowed("a number, %g or more", lo);
	else
		app_allowed("a finite number");
	return false;
}

static void say_where(const struct origin *w, const char *what)
{
	if (w->file)
		fprintf(stderr, "%s:%u: %s: ", w->file, w->line, what);
	else
		fprintf(stderr, "%s: %s: ", progname, what);
}

/* ---- handlers -------------------------------------------------------------- */

#define SETTER(name) static int name(struct job *j, const struct pov_opt *o, int on, const char *val, \
				      const struct origin *w)
#define UNUSED_ARGS (void)j, (void)o, (void)on, (void)val, (void)w

SETTER(s_width)
{
	long n;
	UNUSED_ARGS;
	if (!want_int(val, 1, INT_MAX, &n)) return 1;
	j->ro.width = (int)n;
	return 0;
}

SETTER(s_height)
{
	long n;
	UNUSED_ARGS;
	if (!want_int(val, 1, INT_MAX, &n)) return 1;
	j->ro.height = (int)n;
	return 0;
}

SETTER(s_input)
{
	UNUSED_ARGS;
	app_allowed("a file name");
	if (!*val) return 1;
	j->input = val;
	return 0;
}

SETTER(s_output)
{
	UNUSED_ARGS;
	if (!*val) {
		if (on == 0) { j->output_off = true; return 0; } /* -O: no file */
		app_allowed("a file name, a folder ending in '/', or '-'");
		return 1;
	}
	j->output = val;
	j->output_pov = true;
	j->output_stdout = strcmp(val, "-") == 0;
	return 0;
}

SETTER(s_output_to_file)
{
	bool b;
	UNUSED_ARGS;
	if (!want_bool(on, val, &b)) return 1;
	j->output_off = !b;
	return 0;
}

/* POV-Ray's bits per colour: 0 the default 8, then 5 to 16 */
static int pov_bits(long n)
{
	return n == 0 ? 8 : n < 5 ? 5 : n > 16 ? 16 : (int)n;
}

/* +F[type[depth|g]], Output_File_Type=type[depth|g] */
SETTER(s_file_type)
{
	UNUSED_ARGS;
	if (on == 0) { j->output_off = true; return 0; }
	if (on == 1)
		j->output_off = false;
	app_allowed("a type letter N E T C P H B J (or S), with a bit depth 5 to 16 or (J) a quality 0 to 100");
	if (!*val)
		return on == 1 ? 0 : 1;
	enum out_format f;
	switch (toupper((unsigned char)val[0])) {
	case 'N': case 'S': f = OUT_PNG; break;
	case 'E': f = OUT_EXR; break;
	case 'T': f = OUT_TGA; break;
	case 'C': f = OUT_TGA_RLE; break;
	case 'P': f = OUT_PPM; break;
	case 'H': f = OUT_HDR; break;
	case 'B': f = OUT_BMP; break;
	case 'J': f = OUT_JPEG; break;
	default:
		say_where(w, "error");
		fprintf(stderr, "'%s': output type '%c' is not one strahl writes (N E T C P H B J, S = N)\n",
			w->text, val[0]);
		return 2;
	}
	j->format = f;
	j->format_set = true;
	if (val[1] && tolower((unsigned char)val[1]) == 'g') {
		/* +FNg, +FPg: grey, 16 bits (POV-Ray has it for PNG and PPM) */
		if (f != OUT_PNG && f != OUT_PPM) {
			say_where(w, "error");
			fprintf(stderr, "'%s': grey output (g) is for the types N and P only, as in POV-Ray\n", w->text);
			return 2;
		}
		app_allowed("%c or %cg, nothing after the g", toupper((unsigned char)val[0]), toupper((unsigned char)val[0]));
		if (val[2]) return 1;
		j->gray = true;
	} else if (val[1]) {
		long n;
		if (f == OUT_JPEG) {
			app_allowed("J with a quality from 0 to 100");
			if (!parse_int(val + 1, 0, 100, &n)) return 1;
			j->jpeg_quality = (int)n;
		} else {
			app_allowed("%c with a bit depth (5 to 16; 0 is 8, below 5 is 5, above 16 is 16)",
				    toupper((unsigned char)val[0]));
			if (!parse_int(val + 1, 0, 1000000, &n)) return 1;
			j->bits = pov_bits(n);
		}
	}
	return 0;
}

SETTER(s_bits)
{
	long n;
	UNUSED_ARGS;
	if (!want_int(val, 0, 1000000, &n)) return 1;
	j->bits = pov_bits(n);
	return 0;
}

SETTER(s_gray)
{
	bool b;
	UNUSED_ARGS;
	if (!want_bool(on, val, &b)) return 1;
	j->gray = b;
	return 0;
}

SETTER(s_alpha)
{
	bool b;
	UNUSED_ARGS;
	if (!want_bool(on, val, &b)) return 1;
	j->ro.alpha = b;
	return 0;
}

/* +A[threshold], -A, Antialias=on */
SETTER(s_aa)
{
	bool b;
	double d;
	UNUSED_ARGS;
	if (!want_bool(on, val, &b)) return 1;
	if (on >= 0 && *val) {
		if (!want_number(val, 0, &d)) return 1;
		j->ro.aa_threshold = dclamp(d, 0, 1);
	}
	/* off keeps the method as a negative number for a later +A */
	int m = j->ro.aa_method;
	if (b)
		j->ro.aa_method = m < 0 ? -m : m == 0 ? 1 : m;
	else
		j->ro.aa_method = m > 0 ? -m : m;
	return 0;
}

SETTER(s_aa_threshold)
{
	double d;
	UNUSED_ARGS;
	if (!want_number(val, 0, &d)) return 1;
	j->ro.aa_threshold = dclamp(d, 0, 1);
	return 0;
}

SETTER(s_aa_depth)
{
	long n;
	UNUSED_ARGS;
	if (!want_int(val, 1, 9, &n)) return 1;
	j->ro.aa_depth = (int)n;
	return 0;
}

SETTER(s_aa_method)
{
	long n;
	UNUSED_ARGS;
	if (!want_int(val, 1, 2, &n)) return 1;
	j->ro.aa_method = j->ro.aa_method > 0 ? (int)n : -(int)n; /* < 0: until +A */
	return 0;
}

SETTER(s_jitter)
{
	bool b;
	double d;
	UNUSED_ARGS;
	if (!want_bool(on, val, &b)) return 1;
	j->ro.jitter = b;
	if (on >= 0 && *val) {
		if (!want_number(val, -HUGE_VAL, &d)) return 1;
		j->ro.jitter_amount = dclamp(d, 0, 1);
	}
	return 0;
}

SETTER(s_jitter_amount)
{
	double d;
	UNUSED_ARGS;
	if (!want_number(val, -HUGE_VAL, &d)) return 1;
	j->ro.jitter_amount = dclamp(d, 0, 1);
	return 0;
}

SETTER(s_quality)
{
	long n;
	UNUSED_ARGS;
	if (!want_int(val, 0, 11, &n)) return 1;
	j->ro.quality = n > 9 ? 9 : (int)n;
	return 0;
}

SETTER(s_library)
{
	UNUSED_ARGS;
	app_allowed("a folder");
	if (!*val) return 1;
	job_add_include(j, val);
	return 0;
}

SETTER(s_declare)
{
	UNUSED_ARGS;
	if (!job_add_define(j, val)) {
		app_allowed("NAME=VALUE, VALUE a finite number or a string");
		return 1;
	}
	/* POV-Ray carries a declared number as a 32-bit float and hands it to
	 * the scene printed with 6 significant digits (Declare=X=0.123456789
	 * gives 0.123457): the same here */
	struct compile_define *d = &j->defs[j->ndefs - 1];
	char *end;
	double x = strtod(d->value, &end);
	if (end != d->value && !*end && isfinite((float)x)) {
		char *t = own(NULL, xmalloc(32));
		snprintf(t, 32, "%g", (double)(float)x);
		d->value = t;
	}
	return 0;
}

SETTER(s_threads)
{
	long n;
	UNUSED_ARGS;
	if (!want_int(val, 1, 4096, &n)) return 1;
	j->ro.threads = (int)n;
	return 0;
}

SETTER(s_block)
{
	long n;
	UNUSED_ARGS;
	if (!want_int(val, 4, 4096, &n)) return 1;
	j->ro.block_size = (int)n;
	return 0;
}

static int frame_value(const char *val, long *out)
{
	return want_int(val, LONG_MIN / 2, LONG_MAX / 2, out) ? 0 : 1;
}

SETTER(s_kfi) { UNUSED_ARGS; j->kfi_set = true; return frame_value(val, &j->kfi); }
SETTER(s_kff) { UNUSED_ARGS; j->kff_set = true; return frame_value(val, &j->kff); }
SETTER(s_sf) { UNUSED_ARGS; j->sf_set = true; return frame_value(val, &j->sf); }
SETTER(s_ef) { UNUSED_ARGS; j->ef_set = true; return frame_value(val, &j->ef); }
SETTER(s_ki) { UNUSED_ARGS; return want_number(val, -HUGE_VAL, &j->ki) ? 0 : 1; }
SETTER(s_kf) { UNUSED_ARGS; return want_number(val, -HUGE_VAL, &j->kf) ? 0 : 1; }

SETTER(s_clock)
{
	UNUSED_ARGS;
	if (!want_number(val, -HUGE_VAL, &j->clock)) return 1;
	j->clock_set = true;
	return 0;
}

SETTER(s_cyclic)
{
	bool b;
	UNUSED_ARGS;
	if (!want_bool(on, val, &b)) return 1;
	j->cyclic = b;
	return 0;
}

static int region_value(const char *val, double *out)
{
	double d;
	if (!want_number(val, 0, &d)) return 1;
	*out = d;
	return 0;
}

SETTER(s_sc) { UNUSED_ARGS; return region_value(val, &j->region.sc); }
SETTER(s_ec) { UNUSED_ARGS; return region_value(val, &j->region.ec); }
SETTER(s_sr) { UNUSED_ARGS; return region_value(val, &j->region.sr); }
SETTER(s_er) { UNUSED_ARGS; return region_value(val, &j->region.er); }

SETTER(s_verbose)
{
	bool b;
	UNUSED_ARGS;
	if (!want_bool(on, val, &b)) return 1;
	j->verbose = b;
	j->verbose_set = true;
	return 0;
}

/* +GD[file] -GD, Debug_Console=on, Debug_File=name|on|off; +GA for all.
 * The stream is the entry's note's first letter set: see the table. */
static int stream_of(const struct pov_opt *o)
{
	const char *k = o->key;
	if (strncasecmp(k, "Debug", 5) == 0) return STREAM_DEBUG;
	if (strncasecmp(k, "Fatal", 5) == 0) return STREAM_FATAL;
	if (strncasecmp(k, "Render", 6) == 0) return STREAM_RENDER;
	if (strncasecmp(k, "Statistic", 9) == 0) return STREAM_STATS;
	if (strncasecmp(k, "Warning", 7) == 0) return STREAM_WARNING;
	return -1; /* All */
}

static const char *const stream_default_file[NSTREAMS] = {
	"debug.out", "fatal.out", "render.out", "stats.out", "warning.out",
};

SETTER(s_console)
{
	bool b;
	UNUSED_ARGS;
	int s = stream_of(o);
	const char *file = NULL;
	if (on >= 0) {
		b = on == 1;
		if (*val)
			file = val;
	} else if (!bool_word(val, &b)) {
		return 1;
	}
	for (int i = 0; i < NSTREAMS; i++)
		if (s < 0 || s == i) {
			j->streams.console[i] = b;
			if (file)
				j->streams.file[i] = file;
		}
	return 0;
}

SETTER(s_stream_file)
{
	bool b;
	UNUSED_ARGS;
	int s = stream_of(o);
	for (int i = 0; i < NSTREAMS; i++) {
		if (s >= 0 && s != i)
			continue;
		if (bool_word(val, &b))
			j->streams.file[i] = !b ? NULL : s < 0 ? "alltext.out" : stream_default_file[i];
		else
			j->streams.file[i] = *val ? val : NULL;
	}
	return 0;
}

/* Display, Pause_When_Done: strahl opens no window and never waits; asking
 * for it is ignored with a warning. */
SETTER(s_off_only)
{
	bool b = on == 1;
	UNUSED_ARGS;
	if (on < 0 && !bool_word(val, &b)) return 1;
	if (b) {
		say_where(w, "warning");
		fprintf(stderr, "'%s' ignored: %s\n", w->text, o->note);
	}
	return 0;
}

/* Accepted, and means what strahl does anyway. */
SETTER(s_same)
{
	UNUSED_ARGS;
	return 0;
}

SETTER(s_ignore)
{
	UNUSED_ARGS;
	if (o->sw == NULL && on < 0 && !*val)
		return 0; /* an empty INI setting (Pre_Scene_Command=) */
	say_where(w, "warning");
	fprintf(stderr, "'%s' ignored: %s\n", w->text, o->note);
	return 0;
}

/* Antialias_Gamma: strahl's is POV-Ray's default 2.5; another is refused */
SETTER(s_aa_gamma)
{
	double d;
	UNUSED_ARGS;
	if (!want_number(val, -HUGE_VAL, &d)) return 1;
	if (d == 2.5) return 0;
	say_where(w, "error");
	fprintf(stderr, "'%s' is not supported by strahl: %s\n", w->text, o->note);
	return 2;
}

SETTER(s_refuse)
{
	UNUSED_ARGS;
	say_where(w, "error");
	fprintf(stderr, "'%s' is not supported by strahl: %s\n", w->text, o->note);
	return 2;
}

/* ---- the table ------------------------------------------------------------ */

static const struct pov_opt pov_opts[] = {
	{ "Width", "W", HONOURED, s_width, "picture width in pixels" },
	{ "Height", "H", HONOURED, s_height, "picture height in pixels" },
	{ "Input_File_Name", "I", HONOURED, s_input, "the scene; '.pov' added when the name is not found" },
	{ "Output_File_Name", "O", HONOURED, s_output, "picture name; extension added, a folder ending in '/', '-' = standard output" },
	{ "Output_to_File", NULL, HONOURED, s_output_to_file, "off: no picture written" },
	{ "Output_File_Type", "F", HONOURED, s_file_type, "N PNG, E OpenEXR, T TGA, C TGA RLE, P PPM, H HDR, B BMP, J JPEG, S = N; -F writes nothing" },
	{ "Bits_Per_Color", NULL, HONOURED, s_bits, "5..16 bits a channel (PNG, PPM); below 5 is 5, above 16 is 16" },
	{ "Output_Alpha", "UA", HONOURED, s_alpha, "alpha channel" },
	{ "Antialias", "A", HONOURED, s_aa, "anti-aliasing, +A0.3 with its threshold" },
	{ "Antialias_Threshold", NULL, HONOURED, s_aa_threshold, "anti-aliasing threshold" },
	{ "Antialias_Depth", "R", HONOURED, s_aa_depth, "anti-aliasing depth 1..9" },
	{ "Sampling_Method", "AM", HONOURED, s_aa_method, "anti-aliasing method 1 or 2" },
	{ "Jitter", "J", HONOURED, s_jitter, "jitter, +J0.5 with its amount" },
	{ "Jitter_Amount", NULL, HONOURED, s_jitter_amount, "jitter amount" },
	{ "Quality", "Q", HONOURED, s_quality, "quality 0..11 (10, 11 = 9)" },
	{ "Library_Path", "L", HONOURED, s_library, "include folder" },
	{ "Declare", NULL, HONOURED, s_declare, "Declare=NAME=VALUE" },
	{ "Work_Threads", "WT", HONOURED, s_threads, "render threads" },
	{ "Render_Block_Size", "BS", HONOURED, s_block, "render block size" },
	{ "Initial_Frame", "KFI", HONOURED, s_kfi, "first frame number" },
	{ "Final_Frame", "KFF", HONOURED, s_kff, "last frame number" },
	{ "Initial_Clock", "KI", HONOURED, s_ki, "clock of the first frame" },
	{ "Final_Clock", "KF", HONOURED, s_kf, "clock of the last frame" },
	{ "Clock", "K", HONOURED, s_clock, "clock of a single picture" },
	{ "Cyclic_Animation", "KC", HONOURED, s_cyclic, "cyclic animation" },
	{ "Subset_Start_Frame", "SF", HONOURED, s_sf, "first frame rendered" },
	{ "Subset_End_Frame", "EF", HONOURED, s_ef, "last frame rendered" },
	{ "Start_Column", "SC", HONOURED, s_sc, "region: first column (pixel, or fraction < 1)" },
	{ "End_Column", "EC", HONOURED, s_ec, "region: last column (pixel, or fraction <= 1)" },
	{ "Start_Row", "SR", HONOURED, s_sr, "region: first row" },
	{ "End_Row", "ER", HONOURED, s_er, "region: last row" },
	{ "Verbose", "V", HONOURED, s_verbose, "the progress line (terminal or not) and a line a frame on the render stream; -V: neither" },
	{ "All_Console", "GA", HONOURED, s_console, "every stream on/off the console, +GAfile to a file too" },
	{ "Debug_Console", "GD", HONOURED, s_console, "#debug text" },
	{ "Fatal_Console", "GF", HONOURED, s_console, "errors and #error" },
	{ "Render_Console", "GR", HONOURED, s_console, "progress line and verbose messages" },
	{ "Statistic_Console", "GS", HONOURED, s_console, "closing summary" },
	{ "Warning_Console", "GW", HONOURED, s_console, "warnings and #warning" },
	{ "All_File", NULL, HONOURED, s_stream_file, "every stream to a file" },
	{ "Debug_File", NULL, HONOURED, s_stream_file, "#debug text to a file" },
	{ "Fatal_File", NULL, HONOURED, s_stream_file, "errors to a file" },
	{ "Render_File", NULL, HONOURED, s_stream_file, "render stream to a file" },
	{ "Statistic_File", NULL, HONOURED, s_stream_file, "summary to a file" },
	{ "Warning_File", NULL, HONOURED, s_stream_file, "warnings to a file" },
	{ "Test_Abort", "X", HONOURED, s_same, "strahl always stops on Ctrl-C" },
	{ "Test_Abort_Count", NULL, HONOURED, s_same, "strahl always stops on Ctrl-C" },
	{ "Display", "D", HONOURED, s_off_only, "strahl opens no preview window" },
	{ "Pause_When_Done", "P", HONOURED, s_off_only, "strahl does not wait at the end" },
	{ "Bounding", "MB", IGNORED, s_ignore, "strahl always bounds with its BVH" },
	{ "Bounding_Threshold", NULL, IGNORED, s_ignore, "strahl always bounds with its BVH" },
	{ "Bounding_Method", NULL, IGNORED, s_ignore, "strahl always bounds with its BVH" },
	{ "Remove_Bounds", "UR", IGNORED, s_ignore, "strahl always bounds with its BVH" },
	{ "Split_Unions", "SU", IGNORED, s_ignore, "strahl always bounds with its BVH" },
	{ "Light_Buffer", "UL", IGNORED, s_ignore, "a speed-up strahl does not need" },
	{ "Vista_Buffer", "UV", IGNORED, s_ignore, "a speed-up strahl does not need" },
	{ "Draw_Vistas", "UD", IGNORED, s_ignore, "no preview window" },
	{ "Continue_Trace", "C", IGNORED, s_ignore, "the picture is rendered whole" },
	{ "Preview_Start_Size", "SP", IGNORED, s_ignore, "no preview window" },
	{ "Preview_End_Size", "EP", IGNORED, s_ignore, "no preview window" },
	{ "Display_Gamma", NULL, IGNORED, s_ignore, "no preview window" },
	{ "Palette", NULL, IGNORED, s_ignore, "no preview window" },
	{ "Render_Pattern", NULL, IGNORED, s_ignore, "the order of blocks does not change the picture" },
	{ "Render_Block_Step", NULL, IGNORED, s_ignore, "the order of blocks does not change the picture" },
	{ "Buffer_Output", "B", IGNORED, s_ignore, "strahl writes each file whole" },
	{ "Buffer_Size", NULL, IGNORED, s_ignore, "strahl writes each file whole" },
	{ "Create_Ini", "GI", IGNORED, s_ignore, "strahl writes no INI file" },
	{ "Pre_Scene_Command", NULL, IGNORED, s_ignore, "strahl runs no shell hooks" },
	{ "Pre_Frame_Command", NULL, IGNORED, s_ignore, "strahl runs no shell hooks" },
	{ "Post_Scene_Command", NULL, IGNORED, s_ignore, "strahl runs no shell hooks" },
	{ "Post_Frame_Command", NULL, IGNORED, s_ignore, "strahl runs no shell hooks" },
	{ "User_Abort_Command", NULL, IGNORED, s_ignore, "strahl runs no shell hooks" },
	{ "Fatal_Error_Command", NULL, IGNORED, s_ignore, "strahl runs no shell hooks" },
	{ "Pre_Scene_Return", NULL, IGNORED, s_ignore, "strahl runs no shell hooks" },
	{ "Pre_Frame_Return", NULL, IGNORED, s_ignore, "strahl runs no shell hooks" },
	{ "Post_Scene_Return", NULL, IGNORED, s_ignore, "strahl runs no shell hooks" },
	{ "Post_Frame_Return", NULL, IGNORED, s_ignore, "strahl runs no shell hooks" },
	{ "User_Abort_Return", NULL, IGNORED, s_ignore, "strahl runs no shell hooks" },
	{ "Fatal_Error_Return", NULL, IGNORED, s_ignore, "strahl runs no shell hooks" },
	{ "Antialias_Gamma", NULL, HONOURED, s_aa_gamma, "2.5 only: strahl's anti-aliasing gamma is fixed at 2.5, another is refused" },
	{ "File_Gamma", NULL, REFUSED, s_refuse, "the scene's assumed_gamma decides the file's encoding" },
	{ "Version", "MV", REFUSED, s_refuse, "write '#version' in the scene" },
	{ "Include_Header", "HI", REFUSED, s_refuse, "write '#include' in the scene" },
	{ "Grayscale_Output", NULL, HONOURED, s_gray, "a 16-bit grey PNG or PGM (PPM), as +FNg, +FPg" },
	{ "Dither", NULL, REFUSED, s_refuse, "strahl does not dither" },
	{ "Dither_Method", NULL, REFUSED, s_refuse, "strahl does not dither" },
	{ "Field_Render", NULL, REFUSED, s_refuse, "no interlaced fields" },
	{ "Odd_Field", NULL, REFUSED, s_refuse, "no interlaced fields" },
	{ "Clockless_Animation", NULL, REFUSED, s_refuse, "animation needs the clock" },
	{ "Real_Time_Raytracing", NULL, REFUSED, s_refuse, "no real-time mode" },
	{ "High_Reproducibility", "HR", IGNORED, s_ignore, "strahl's radiosity is always reproducible" },
	{ "Radiosity_From_File", NULL, REFUSED, s_refuse, "the radiosity cache file is not modelled" },
	{ "Radiosity_To_File", NULL, REFUSED, s_refuse, "the radiosity cache file is not modelled" },
	{ "Radiosity_File_Name", NULL, REFUSED, s_refuse, "the radiosity cache file is not modelled" },
	{ "Radiosity_Vain_Pretrace", NULL, IGNORED, s_ignore, "no preview window" },
	{ "Histogram_Type", NULL, REFUSED, s_refuse, "no render-time histogram" },
	{ "Histogram_Name", NULL, REFUSED, s_refuse, "no render-time histogram" },
	{ "Histogram_Grid_Size", NULL, REFUSED, s_refuse, "no render-time histogram" },
};
#define NPOV (sizeof pov_opts / sizeof pov_opts[0])

static const char *const class_name[] = { "honoured", "ignored", "refused" };

void args_list_pov(FILE *out)
{
	for (size_t i = 0; i < NPOV; i++) {
		const struct pov_opt *o = &pov_opts[i];
		fprintf(out, "%-24s %-5s %-8s %s\n", o->key, o->sw ? o->sw : "-", class_name[o->cls], o->note);
	}
}

/* Set o; a refused value is named with the key (and switch), what the
 * key is and what it takes. */
static int run(struct job *j, const struct pov_opt *o, int on, const char *val, const struct origin *w)
{
	app_allowed_take();
	int r = o->set(j, o, on, val, w);
	if (r == 1) {
		const char *allowed = app_allowed_take();
		char name[256];
		if (o->sw)
			snprintf(name, sizeof name, "%s (+%s, %s)", o->key, o->sw, o->note);
		else
			snprintf(name, sizeof name, "%s (%s)", o->key, o->note);
		if (w->file)
			fprintf(stderr, "%s:%u: error: invalid value '%s' in '%s': %s takes %s\n", w->file, w->line,
				val, w->text, name, allowed ? allowed : "another value");
		else
			usage_error(j->cmd, "invalid value '%s' in '%s': %s takes %s", val, w->text, name,
				    allowed ? allowed : "another value");
	}
	return r ? EXIT_USAGE : 0;
}

int args_pov_key(struct job *j, const char *key, const char *val, const struct origin *w)
{
	for (size_t i = 0; i < NPOV; i++)
		if (strcasecmp(pov_opts[i].key, key) == 0)
			/* an empty value (Final_Frame=) leaves the setting as it was */
			return *val ? run(j, &pov_opts[i], -1, val, w) : 0;
	/* an unknown key: POV-Ray warns and goes on */
	say_where(w, "warning");
	fprintf(stderr, "unknown INI key '%s' ignored\n", key);
	return 0;
}

int args_pov_switch(struct job *j, const char *sw, const struct origin *w)
{
	const struct pov_opt *best = NULL;
	size_t bestn = 0;
	const char *s = sw + 1;
	for (size_t i = 0; i < NPOV; i++) {
		const char *l = pov_opts[i].sw;
		size_t n = l ? strlen(l) : 0;
		if (n > bestn && strncasecmp(s, l, n) == 0) {
			best = &pov_opts[i];
			bestn = n;
		}
	}
	/* +KFF10 reads as KFF, but +KF1 as KF and +K0.5 as K */
	if (!best) {
		usage_error(j->cmd, "unknown switch '%s'", sw);
		return EXIT_USAGE;
	}
	return run(j, best, sw[0] == '+' ? 1 : 0, s + bestn, w);
}
