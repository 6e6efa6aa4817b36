/* fuzz_replay.c - make check's replay of tests/fuzz/regressions: each file
 * named goes through both harnesses, the parse-and-lower one and the render
 * one (--lower or --render: only that one).  Exit 0, or the crash. */
#include <stdlib.h>
#include <string.h>

#include "fuzz_common.h"

int main(int argc, char **argv)
{
	int lower = 1, render = 1, i = 1;
	if (i < argc && strcmp(argv[i], "--lower") == 0)
		render = 0, i++;
	else if (i < argc && strcmp(argv[i], "--render") == 0)
		lower = 0, i++;
	for (; i < argc; i++) {
		FILE *f = fopen(argv[i], "rb");
		size_t n;
		uint8_t *buf;
		if (!f) {
			fprintf(stderr, "fuzz_replay: cannot open '%s'\n", argv[i]);
			return 3;
		}
		buf = fuzz_read_all(f, &n);
		fclose(f);
		if (!buf) {
			fprintf(stderr, "fuzz_replay: out of memory reading '%s'\n", argv[i]);
			return 3;
		}
		if (lower)
			fuzz_lower_one(buf, n);
		if (render)
			fuzz_render_one(buf, n);
		free(buf);
	}
	return 0;
}
