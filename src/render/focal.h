/* focal.h - focal blur as POV-Ray 3.7 samples it (camera aperture,
 * blur_samples, focal_point, confidence, variance).
 *
 * Each pixel sample traces up to `n` rays, in rounds (the hexagonal grids'
 * rings, else 4 at a time), from points of the aperture: a fixed pattern of
 * positions (hexagonal grids of 7, 19 and 37 points, a 4-point square
 * below 7, further points from a Halton sequence on the disc), each
 * jittered through POV-Ray's jitter table, and a sub-pixel offset from the
 * noise hash.  After each round it stops once at least `nmin` rays are in
 * and every channel's variance of the mean is under the round's threshold
 * (the variance scaled by chi-square quantiles at the confidence).  The
 * whole is deterministic, as in POV-Ray. */
#ifndef STRAHL_RENDER_FOCAL_H
#define STRAHL_RENDER_FOCAL_H

#include <stdbool.h>

#include "lower/rform.h"

struct focal {
	int n, nmin;
	const int *rounds;   /* rays per round, 0-terminated; NULL: 4 a round */
	double max_jitter;   /* of the aperture positions */
	double r;            /* aperture / 2 */
	double fdist;        /* focal distance / |direction| */
	vec3 xp, yp;         /* unit vectors across the aperture */
	double *thr;         /* [n]: variance thresholds */
	double (*grid)[2];   /* [n]: aperture positions in [-0.5, 0.5]^2 */
};

/* false when the camera has no focal blur; else f is set up (focal_free) */
bool focal_init(struct focal *f, const struct rform *rf);
void focal_free(struct focal *f);

/* the inverse of the complemented chi-square distribution: the x with
 * P(X > x) = y for df degrees of freedom (exposed for the unit tests) */
double focal_chdtri(double df, double y);

#endif
