/* fuzz_render.c - the render harness: each input is compiled, lowered and
 * rendered at 8x6 pixels on one thread (make fuzz). */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	fuzz_render_one(data, size);
	return 0;
}
