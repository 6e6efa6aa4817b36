/* fuzz_common.c - one input through the pipeline, as the fuzz harnesses
 * run it: scene text -> scene graph -> render form (-> a tiny render).
 *
 * Every input is compiled with the same options: diagnostics to /dev/null,
 * small limits, the include search of the strahl command (the current
 * folder, $STRAHL_PATH, POV-Ray's include folder: make fuzz runs in
 * build/fuzz/run and puts the folders of the corpus's includes on
 * STRAHL_PATH).
 */
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_common.h"
#include "strahl/compile.h"
#include "strahl/image.h"
#include "strahl/lower.h"
#include "strahl/render.h"

#define FUZZ_W 8
#define FUZZ_H 6

static FILE *devnull;
bool fuzz_same_thread;

static bool fuzz_compile(const uint8_t *data, size_t size, struct compile_result *r)
{
	if (!devnull)
		devnull = fopen("/dev/null", "w");
	struct compile_opts co;
	compile_opts_default(&co);
	co.path = "fuzz.scene";
	/* text_len 0 means "NUL-terminated": an empty input is the empty text,
	 * never a strlen() past libFuzzer's unterminated buffer */
	co.text = size ? (const char *)data : "";
	co.text_len = size;
	co.diag = devnull;
	co.debug_out = devnull;
	co.quiet = true;
	co.same_thread = fuzz_same_thread;
	co.image_width = FUZZ_W;
	co.image_height = FUZZ_H;
	/* small limits keep each input fast (the limits themselves are tested
	 * in make check): a mutated sample that loops to the object limit was
	 * a fifth of a second under ASan at 5,000 objects and 2,000 passes a
	 * loop.  The loop limit is per loop and nested loops multiply (a
	 * mutated grid.scene whose outer counter never advances ran 20000 x 12
	 * passes, 10 s under ASan), so the total is bounded too. */
	co.limits.max_loop_iterations = 250;
	co.limits.max_total_iterations = 2000;
	co.limits.max_macro_depth = 32;
	co.limits.max_include_depth = 8;
	co.limits.max_nesting = 500;
	co.limits.max_objects = 400;
	co.limits.max_string_length = 1u << 16;
	co.limits.max_errors = 5;
	return strahl_compile(&co, r);
}

void fuzz_lower_one(const uint8_t *data, size_t size)
{
	struct compile_result r;
	if (fuzz_compile(data, size, &r))
		lower_free(lower_scene(r.scene, 1));
	compile_result_release(&r);
}

void fuzz_render_one(const uint8_t *data, size_t size)
{
	struct compile_result r;
	if (fuzz_compile(data, size, &r)) {
		struct render_opts ro;
		render_opts_default(&ro);
		ro.width = FUZZ_W;
		ro.height = FUZZ_H;
		ro.threads = 1;
		struct image *im = img_new(ro.width, ro.height);
		if (im) {
			struct render_stats st;
			char err[256];
			struct rform *rf = lower_scene(r.scene, ro.threads);
			memset(&st, 0, sizeof st);
			render_frame(rf, &ro, im, &st, err, sizeof err);
			lower_free(rf);
			img_free(im);
		}
	}
	compile_result_release(&r);
}

uint8_t *fuzz_read_all(FILE *f, size_t *n)
{
	size_t cap = 1 << 16, k;
	uint8_t *buf = malloc(cap);
	*n = 0;
	if (!buf)
		return NULL;
	while ((k = fread(buf + *n, 1, cap - *n, f)) > 0) {
		*n += k;
		if (*n == cap) {
			uint8_t *nb = realloc(buf, cap *= 2);
			if (!nb) {
				free(buf);
				return NULL;
			}
			buf = nb;
		}
	}
	return buf;
}
