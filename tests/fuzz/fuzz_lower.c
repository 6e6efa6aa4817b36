/* fuzz_lower.c - the parse-and-lower harness: each input is compiled and
 * lowered, never rendered (make fuzz, make fuzz-long). */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	fuzz_lower_one(data, size);
	return 0;
}
