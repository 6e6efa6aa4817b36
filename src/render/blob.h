/* blob.h - POV-Ray's blob: the surface where the summed field of its
 * components reaches the threshold, inside where it is above.
 *
 * Each component adds s (1 - d^2 / r^2)^2 where d < r: d is the distance
 * to a sphere component's centre or to a cylinder component's segment
 * (a capsule: the tube and its two hemispherical ends), measured in the
 * component's own frame when it has a transform.  Along a ray every piece
 * of support contributes a quartic in t on an interval; the blob's hits are
 * the roots of the summed quartic on each interval between consecutive
 * interval ends.
 */
#ifndef STRAHL_RENDER_BLOB_H
#define STRAHL_RENDER_BLOB_H

#include <stdbool.h>
#include <stddef.h>

#include "lower/rform.h"
#include "math/vec.h"

/* struct blob_comp (strahl/types.h) and struct blob_data (lower/rform.h) */

/* the field at P (blob frame) */
double blob_field(const struct blob_data *b, vec3 P);
/* its gradient at P (blob frame); the outward normal is its negative */
vec3 blob_gradient(const struct blob_data *b, vec3 P);
/* hits with tmin < t < tmax of the ray ro + t rd (blob frame), sorted;
 * at most cap written; a root within the field's rounding error of a
 * ray that starts on the surface is that surface and is left out */
int blob_hits(const struct blob_data *b, vec3 ro, vec3 rd, double tmin, double tmax, double *t, int cap);

#endif
