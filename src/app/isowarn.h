/* isowarn.h - POV-Ray's closing warnings about isosurfaces whose
 * max_gradient was too low or much too high for the slopes the root
 * search met while rendering (isowarn.c). */
#ifndef STRAHL_APP_ISOWARN_H
#define STRAHL_APP_ISOWARN_H

#include "app/app.h"

/* one warning per isosurface that needs one, onto the warning stream */
void iso_warnings(const struct job *j, const struct scene *s);

#endif
