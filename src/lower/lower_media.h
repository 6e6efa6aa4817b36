/* lower_media.h - media { } for the tracer (lower_media.c). */
#ifndef STRAHL_LOWER_LOWER_MEDIA_H
#define STRAHL_LOWER_LOWER_MEDIA_H

#include "lower/lower_internal.h"

/* the interior with its media's render records (struct interior's
 * rmedia); in itself when it has no media.  Once per interior. */
const struct interior *lower_media_interior(struct lctx *L, const struct interior *in);
/* the atmosphere's media (rform.atmos) */
void lower_media_atmos(struct lctx *L, const struct scene *sc);

#endif
