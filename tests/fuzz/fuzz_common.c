/* fuzz_scene.c - one entry point over the whole pipeline: scene text ->
 * scene graph -> render form -> a tiny render.
 *
 * Built three ways:
 *   - with libFuzzer (make fuzz): clang -fsanitize=fuzzer,address,undefined;
 *   - with AFL++ (make fuzz-afl): afl-clang-fast, reading one input on stdin;
 *   - as a replay program (make check): each argument is a file to run, so
 *     tests/fuzz/regressions/ stays fixed.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "strahl/compile.h"
#include "strahl/image.h"
#include "strahl/lower.h"
#include "strahl/render.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static FILE *devnull;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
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
	co.quiet = true;
	co.image_width = 8;
	co.image_height = 6;
	/* small limits keep each input fast; the limits themselves are tested.
	 * The loop limit is per loop and nested loops multiply (a mutated
	 * grid.scene whose outer counter never advances ran 20000 x 12 passes,
	 * 10 s under ASan), so it is small here. */
	co.limits.max_loop_iterations = 2000;
	co.limits.max_macro_depth = 64;
	co.limits.max_include_depth = 8;
	co.limits.max_nesting = 2000;
	co.limits.max_objects = 5000;
	struct compile_result r;
	if (strahl_compile(&co, &r)) {
		struct render_opts ro;
		render_opts_default(&ro);
		ro.width = 8;
		ro.height = 6;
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
	return 0;
}

#if defined(STRAHL_FUZZ_REPLAY) || defined(STRAHL_FUZZ_AFL)
static int run_stream(FILE *f, const char *name)
{
	size_t cap = 1 << 16, n = 0;
	uint8_t *buf = malloc(cap);
	if (!buf)
		return 3;
	size_t k;
	while ((k = fread(buf + n, 1, cap - n, f)) > 0) {
		n += k;
		if (n == cap) {
			uint8_t *nb = realloc(buf, cap *= 2);
			if (!nb) {
				free(buf);
				return 3;
			}
			buf = nb;
		}
	}
	(void)name;
	LLVMFuzzerTestOneInput(buf, n);
	free(buf);
	return 0;
}

int main(int argc, char **argv)
{
	if (argc < 2)
		return run_stream(stdin, "<stdin>");
	for (int i = 1; i < argc; i++) {
		FILE *f = fopen(argv[i], "rb");
		if (!f) {
			fprintf(stderr, "fuzz_replay: cannot open '%s'\n", argv[i]);
			return 3;
		}
		int rc = run_stream(f, argv[i]);
		fclose(f);
		if (rc)
			return rc;
	}
	return 0;
}
#endif
