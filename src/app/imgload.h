/* imgload.h - the image loader of compile_opts.load_image (imgload.c). */
#ifndef STRAHL_APP_IMGLOAD_H
#define STRAHL_APP_IMGLOAD_H

#include <stdbool.h>
#include <stddef.h>

#include "strahl/compile.h"

bool app_load_image(const struct compile_image_req *q, struct image_data *out, char *err,
		    size_t errlen);

#endif
