/* fuzz_common.h - what the fuzz harnesses share (tests/fuzz/README.md).
 *
 *   fuzz_lower.c   libFuzzer/AFL entry point: compile + lower, no render
 *   fuzz_render.c  libFuzzer/AFL entry point: compile + lower + an 8x6 render
 *   fuzz_main.c    main() of both: libFuzzer's driver on a 1 GiB stack,
 *                  or (AFL) one input on stdin
 *   fuzz_replay.c  main() of make check's replay: each file through both
 */
#ifndef STRAHL_FUZZ_COMMON_H
#define STRAHL_FUZZ_COMMON_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* Compile on the calling thread (its stack is 1 GiB deep: fuzz_main.c)? */
extern bool fuzz_same_thread;

/* Compiles one input and lowers it (the parse-and-lower harness). */
void fuzz_lower_one(const uint8_t *data, size_t size);
/* Compiles, lowers and renders one input at 8x6 pixels, one thread. */
void fuzz_render_one(const uint8_t *data, size_t size);
/* The whole of f in a new buffer (*n bytes); NULL when out of memory. */
uint8_t *fuzz_read_all(FILE *f, size_t *n);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#endif
