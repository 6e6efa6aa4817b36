/* compile.h - scene file to scene graph (the front end). */
#ifndef STRAHL_COMPILE_H
#define STRAHL_COMPILE_H

#include <signal.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "strahl/scene.h"

struct compile_define {
	const char *name;
	const char *value; /* a float literal or a string ("-D" from the command line) */
};

struct compile_limits {
	long max_loop_iterations;  /* per #while/#for loop; default 10,000,000 */
	long max_total_iterations; /* all loops of one compilation together;
	                            * 0 (default): 10 x max_loop_iterations */
	int max_include_depth;     /* default 64 */
	int max_macro_depth;       /* default 1000 */
	int max_nesting;           /* braces / nested blocks; default 10,000 */
	size_t max_string_length;  /* default 1 MiB (literals: 255 as POV-Ray) */
	size_t max_objects;        /* default 100,000,000 */
	int max_errors;            /* stop after this many errors; default 20 */
	size_t max_memory;         /* bytes the scene's memory may take; default
	                            * half the machine's physical memory */
};

/* Parse-time answers the front end cannot give itself, as it may not
 * include lowering or the renderer: trace(), inside(), min_extent() and
 * max_extent() of an object, vturbulence(), calls of functions that use
 * noise or pigments.  The app layer fills them
 * (src/app/objquery.c); a NULL one refuses its built-in by name.  o is
 * the object as the scene graph holds it (its transform to world). */
struct fn_code;

struct compile_query {
	void *user;
	/* the nearest hit of the ray org + t dir (dir unit, t > 0) on o:
	 * the point and o's normal there, outward (inverse applied) */
	bool (*trace)(void *user, const struct scene_object *o, vec3 org, vec3 dir, vec3 *hit, vec3 *normal);
	/* whether p is inside o (inverse applied) */
	bool (*inside)(void *user, const struct scene_object *o, vec3 p);
	/* POV-Ray's bounding box of o (its min_extent / max_extent) */
	void (*bounds)(void *user, const struct scene_object *o, vec3 *lo, vec3 *hi);
	/* POV-Ray's DTurbulence at p (noise generator independent) */
	vec3 (*vturbulence)(void *user, vec3 p, int octaves, double omega, double lambda);
	/* user function f (math/fnvm.h) at args, f needing the tracer (noise,
	 * pigment or pattern functions): sc as read so far, noise_gen the
	 * scene's noise generator now; out[0] the value, or for a pigment
	 * function its colour r g b f t */
	void (*function)(void *user, const struct scene *sc, const struct fn_code *f, int noise_gen,
			 const double *args, double out[5]);
};

/* An image file the scene reads (image_map, bump_map, image_pattern,
 * height_field), as the front end asks the image loader for it: the file
 * found, and how POV-Ray 3.7 would decode its values. */
enum compile_gamma_mode {
	CGAMMA_NONE,    /* no gamma handling (a legacy scene) */
	CGAMMA_36,      /* assumed_gamma under #version < 3.7 */
	CGAMMA_37       /* assumed_gamma under 3.7, or 3.7 without it (implied) */
};

struct compile_image_req {
	const char *path;        /* the file */
	bool gamma_correct;      /* image_map, material_map: true; height_field,
	                          * bump_map, image_pattern: false */
	enum compile_gamma_mode mode;
	double working_gamma;    /* assumed_gamma (1 when implied) */
	bool pot;                /* a POT file: a GIF whose right half holds the
	                          * low bytes of 16-bit grey values */
	bool gamma_given;        /* the image's own `gamma G` (or `gamma srgb`) */
	double gamma;            /* G; 0: sRGB */
};

/* Reads req->path into out (struct image_data of strahl/types.h; its
 * buffers malloc'd, the caller frees them) or says why not in err. */
typedef bool (*compile_image_loader)(const struct compile_image_req *req, struct image_data *out,
				     char *err, size_t errlen);

struct compile_opts {
	const char *path;        /* the scene file; "-" = stdin */
	const char *text;        /* if non-NULL: compile this text, named path */
	size_t text_len;
	const char *const *include_dirs; /* -I, in order */
	/* #include: by default POV-Ray's search (the current folder, -I,
	 * $STRAHL_PATH, POV-Ray's include folder), then the including file's
	 * folder; include_pov_order: POV-Ray's search only (--include-order=pov);
	 * include_own_first: the including file's folder first (=strahl) */
	bool include_pov_order;
	bool include_own_first;
	size_t ninclude_dirs;
	/* #fopen ... write/append: whether the scene may write files at all
	 * (false by default: the strahl commands set it), and besides the
	 * current folder and below, the folders it may write into
	 * (--write-path) */
	bool allow_write;
	const char *const *write_dirs;
	size_t nwrite_dirs;
	struct compile_query query;
	const struct compile_define *defines;
	size_t ndefines;
	int image_width, image_height; /* the values of image_width/image_height */
	double clock;
	/* animation (POV-Ray +K...): the predeclared identifiers; all 0 when
	 * the scene is not animated */
	bool clock_on;
	double clock_delta, initial_clock, final_clock;
	int frame_number, initial_frame, final_frame;
	/* where #debug, #render and #statistics text goes; NULL: diag
	 * (nothing when quiet) */
	FILE *debug_out;
	struct compile_limits limits;
	FILE *diag;              /* where diagnostics go (stderr) */
	bool diag_colour;        /* colour the output (a terminal) */
	bool quiet;              /* suppress #debug and warnings? no: only #debug */
	/* Polled while compiling (the SIGINT/SIGTERM flag of atomic.h): when it
	 * becomes nonzero the compile stops with an error.  NULL: never. */
	volatile sig_atomic_t *cancel;
	/* Record the POV-Ray features the scene uses into the result's
	 * features (strahl check --features; src/front/features.c). */
	bool features;
	/* Compile on the calling thread, not on a thread of its own with a
	 * 1 GiB stack (what bounds nesting is limits.max_nesting, not the C
	 * stack): the caller's stack must be as deep.  The fuzz harnesses run
	 * every input on one such thread (tests/fuzz/fuzz_main.c). */
	bool same_thread;
	/* Reads the image files of image_map, height_field ...; NULL: the
	 * scene may name none (a located error where it does). */
	compile_image_loader load_image;
};

/* One feature used: an item keyword, where it is first read, and whether
 * strahl models it (false: refused with an error, or read and ignored). */
struct compile_feature {
	const char *name;        /* the keyword */
	const char *kind;        /* "shape", "pattern", "finish", ... */
	bool modelled;
	char *file;              /* as diagnostics name it */
	unsigned line, col;
};

struct compile_result {
	struct scene *scene;     /* NULL when errors */
	int nerrors, nwarnings;
	bool oom;                /* ran out of memory (exit status 3) */
	bool io_error;           /* the main file could not be read (exit status 3) */
	size_t ndeps;            /* every file read, main file first (for -MD) */
	char **deps;
	struct compile_feature *features; /* opts.features: in order of first use */
	size_t nfeatures;
};

void compile_opts_default(struct compile_opts *o);
/* Returns true when the scene compiled without errors. */
bool strahl_compile(const struct compile_opts *o, struct compile_result *r);
void compile_result_release(struct compile_result *r);
/* Frees r->features (compile_result_release does not); idempotent. */
void compile_features_release(struct compile_result *r);

/* Inspection: scene_dump, scene_export_sdl (the scene layer's). */
#include "scene/output.h"

#endif
