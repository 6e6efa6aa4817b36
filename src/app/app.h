/* app.h - what the application layer's files share: one job (everything a
 * command line, INI files and POVINI set), the option readers, animation,
 * regions, the console streams and the compile -> render -> write pipeline.
 * Only src/main.c and src/app/ include it. */
#ifndef STRAHL_APP_APP_H
#define STRAHL_APP_APP_H

#include <signal.h>
#include <stdbool.h>
#include <stdio.h>

#include "strahl/compile.h"
#include "strahl/image.h"
#include "strahl/render.h"

enum { EXIT_SCENE = 1, EXIT_USAGE = 2, EXIT_IO = 3, EXIT_INTERRUPTED = 130 };

extern const char *progname;
extern volatile sig_atomic_t app_interrupted;

/* "strahl: error: ..." with "Try 'strahl CMD --help'" on standard error. */
#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
void usage_error(const char *cmd, const char *fmt, ...);
#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
#endif
void app_warning(const char *fmt, ...);
/* Standard output flushed: 0, or EXIT_IO after (once) "cannot write WHAT to
 * standard output: REASON" (a full device, a closed pipe). */
int app_stdout_done(const char *what);
/* atexit: every write to standard output checked; a failure not reported
 * yet is, and the status becomes EXIT_IO. */
void app_close_stdout(void);
/* EXIT_INTERRUPTED as 128 + the signal that stopped the work (130 for
 * SIGINT, 143 for SIGTERM); any other status as it is. */
int app_exit_status(int rc);
/* What a refused option value must be ("a whole number from 1 to 4096"),
 * said by the setter that refused it; taken (and cleared) by the message
 * that names the option.  NULL when no setter said. */
#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
#endif
void app_allowed(const char *fmt, ...);
const char *app_allowed_take(void);
/* Whole numbers lo..hi; finite numbers (not NaN, not infinite). */
bool parse_int(const char *s, long lo, long hi, long *out);
bool parse_double(const char *s, double *out);
double now_seconds(void);
double cpu_seconds(void); /* user + system, all threads */
/* Memory kept until exit (released by an atexit handler): p, or for a grown
 * block, the block that replaces old. */
void *own(void *old, void *p);

/* The picture formats POV-Ray 3.7 writes (+F letters N E T C P H B J).
 * img_write chooses the encoder by the file's extension; OUT_TGA_RLE
 * differs from OUT_TGA only in the encoder (pipeline.c). */
enum out_format { OUT_PNG, OUT_EXR, OUT_TGA, OUT_TGA_RLE, OUT_PPM, OUT_HDR, OUT_BMP, OUT_JPEG };
/* ".png", ".exr", ".tga", ".tga", ".ppm", ".hdr", ".bmp", ".jpg" */
const char *out_format_ext(enum out_format f);
/* The format an extension names (case-insensitive; ".jpeg" too). */
bool out_format_from_path(const char *path, enum out_format *f);

/* The console streams as POV-Ray names them (+G switches). */
enum stream_id { STREAM_DEBUG, STREAM_FATAL, STREAM_RENDER, STREAM_STATS, STREAM_WARNING, NSTREAMS };
struct stream_set {
	bool console[NSTREAMS];  /* shown on standard error */
	const char *file[NSTREAMS]; /* also appended to this file */
};

/* Where a setting came from, for messages: "+W12", "scene.ini:3". */
struct origin {
	const char *file; /* NULL: the command line */
	unsigned line;
	const char *text; /* the argument or the line as written */
};

/* Region bounds as given: a value < 0 is unset; POV-Ray's rules turn them
 * into pixels (region_resolve). */
struct region_spec {
	double sc, ec, sr, er;
	int piece, npieces; /* --region=I/N: the I-th of N bands of rows */
	bool pixels0;       /* --region=X0,Y0,X1,Y1 (0-based, ends excluded) */
};

struct job {
	const char *cmd;          /* "render ", "check ", "export " for messages */
	const char *input;
	const char *output;       /* -o (strahl naming) or +O (POV-Ray naming) */
	bool output_pov;          /* the output came from +O / Output_File_Name */
	bool output_off;          /* -F, Output_to_File=off */
	bool output_stdout;       /* +O- */
	bool format_set;          /* +F<type> */
	enum out_format format;
	int bits;                 /* 5..16 (PNG, PPM) */
	bool gray;                /* +FNg, +FPg, Grayscale_Output: a 16-bit grey PNG or PGM */
	bool exr_float;
	int jpeg_quality;
	const char *depfile;
	bool write_deps;
	bool quiet, stats, verbose;
	bool verbose_set;         /* +V or -V given: the progress line follows it, not the terminal */
	long max_pixels;
	bool max_errors_given;
	bool dump, features;      /* check */
	const char *export_out;   /* export -o */
	struct render_opts ro;
	struct compile_opts co;
	const char **incs;
	size_t nincs;
	const char **wdirs;       /* --write-path */
	size_t nwdirs;
	struct compile_define *defs;
	size_t ndefs;
	/* animation, as POV-Ray's +K switches set it */
	long kfi, kff, sf, ef;
	bool kfi_set, kff_set, sf_set, ef_set, cyclic;
	double ki, kf, clock;
	bool clock_set;
	struct region_spec region;
	struct stream_set streams;
	int ini_depth;
};

void job_init(struct job *j, const char *cmd);
/* Read argv[1..argc-1] (strahl's options, POV-Ray's switches, INI keys and
 * INI files, the scene file) into j: 0, or an exit status; *done when the
 * command has nothing more to do (--help). */
int args_read(struct job *j, int argc, char **argv, bool *done);
/* The POV-Ray INI keys and switches strahl knows (render --pov-options). */
void args_list_pov(FILE *out);
/* One INI key or switch: key NULL = sw is a switch ("+W160", "-GA"). 0 ok,
 * EXIT_USAGE after a message naming where. */
int args_pov_key(struct job *j, const char *key, const char *val, const struct origin *where);
int args_pov_switch(struct job *j, const char *sw, const struct origin *where);
/* The declarations and include folders of the job into its compile options. */
void job_add_include(struct job *j, const char *dir);
bool job_add_define(struct job *j, const char *name_eq_value);

/* INI files (ini.c): read path, optionally only "[section]" besides its
 * head; 0 or an exit status. */
int ini_read(struct job *j, const char *path_and_section, const struct origin *from);
/* POVINI, else ./povray.ini, else ~/.povray/3.7/povray.ini, as POV-Ray 3.7 on
 * Unix (the system-wide file is not read). */
int ini_read_default(struct job *j);
/* Is arg an INI file argument (ends in .ini, or .ini[Section])? */
bool ini_is_arg(const char *arg);

/* Animation (anim.c). */
struct frames {
	bool animated;
	long first, last;       /* the frames rendered (subset) */
	long initial, final;    /* as the scene sees them (final + 1 when cyclic) */
	double clock0, delta;
	int digits;             /* of the numbered output names */
};
int anim_resolve(const struct job *j, struct frames *fr);
double anim_clock(const struct frames *fr, long frame);
void anim_set_clock(struct compile_opts *co, const struct frames *fr, long frame, const struct job *j);
/* The output name of a frame (frame < 0: no number); allocated. */
char *output_name(const struct job *j, const struct frames *fr, long frame);
/* POV-Ray's extension for the job's format. */
const char *job_ext(const struct job *j);

/* Regions (region.c): resolve j->region for a w x h picture into
 * ro->region_*; 0 or EXIT_USAGE after naming the bad bound. */
int region_resolve(struct job *j);
/* Zero every pixel outside the region (POV-Ray's partial-render file). */
void region_clear_outside(const struct render_opts *ro, struct image *im);
int region_parse_option(struct region_spec *r, const char *val); /* 0 or 1 (bad) */

/* Streams (streams.c). */
void streams_default(struct stream_set *s);
/* Empty the stream files at the start of a run, as POV-Ray does. */
void streams_start(const struct stream_set *s);
/* Text of stream id: to the console when on, appended to its file when set. */
void stream_write(const struct stream_set *s, enum stream_id id, const char *text, size_t len);
/* Diagnostics text (errors and warnings as diag prints them) split onto the
 * fatal and warning streams. */
void stream_diagnostics(const struct stream_set *s, const char *text, size_t len);
/* Do the streams need the compile's output captured (a file, or a stream
 * turned off)? */
bool streams_capture(const struct stream_set *s);

/* The pipeline (pipeline.c): compile, lower and render one frame, write it. */
struct frame_times {
	double parse, lower, render, write, cpu;
	struct render_stats st;
	int threads;
};
/* 0 or an exit status; out NULL writes no picture (-F). */
int pipeline_frame(struct job *j, const char *out, long frame, struct frame_times *ft);
bool compile_job(struct job *j, struct compile_result *cr, FILE *diag);
/* The picture out (NULL: none) of a rendered frame and, once it is
 * written, the -M file; 0, EXIT_IO after a message, or EXIT_INTERRUPTED. */
/* Before the work: out and the -M file are not the scene and can be
 * written; 0 or an exit status after a message. */
int outputs_check(const struct job *j, const char *out);
int write_outputs(struct job *j, const char *out, const struct compile_result *cr, const struct image *im);
/* cmd_render.c: after args_read, the size limit, the format and the region
 * (0 or an exit status); the name frame (-1: no number) is written to, NULL
 * for -F (kept until exit). */
int job_settle(struct job *j);
char *frame_output(const struct job *j, const struct frames *fr, long frame);
/* The closing summary on the statistics stream. */
void summary_print(const struct job *j, const struct frame_times *ft, long nframes);

#endif
