/* spline.h - the spline value of the scene language (spline { } and its
 * evaluation S(t), S(t, kind)), with POV-Ray 3.7's four kinds and rules.
 *
 * A spline is a list of (t, value) entries kept sorted by t.  Its value
 * has `terms` components (2 to 5: the most any entry was given, at least
 * 2, as POV-Ray keeps them).  The front end builds one entry at a time
 * (vspline_insert) and then seals it (vspline_seal); a sealed spline is
 * never changed again, so values may share it. */
#ifndef STRAHL_EVAL_SPLINE_H
#define STRAHL_EVAL_SPLINE_H

#include <stdbool.h>
#include <stddef.h>

struct arena;

enum vspline_kind {
	VSPLINE_LINEAR,     /* linear_spline (the default) */
	VSPLINE_QUADRATIC,  /* quadratic_spline */
	VSPLINE_CUBIC,      /* cubic_spline: Catmull-Rom */
	VSPLINE_NATURAL     /* natural_spline */
};

struct vspline_pt {
	double t;
	double v[5];
	double m[5];        /* natural_spline: the second derivative here */
};

struct vspline {
	enum vspline_kind kind;
	int terms;          /* 2..5 */
	size_t n, cap;
	struct vspline_pt *e;
};

/* an empty spline of kind k (terms 2), in arena a */
struct vspline *vspline_new(struct arena *a, enum vspline_kind k);
/* a copy of s, to be extended with vspline_insert */
struct vspline *vspline_copy(struct arena *a, const struct vspline *s);
/* The entry t -> v[0..terms-1] (terms 1: a float, given to the two terms
 * a spline has at least, as POV-Ray promotes it; the terms not given 0).  A t that is
 * already there replaces that entry's value, except the spline's largest
 * t, whose first value stays: POV-Ray 3.7 drops the later one there. */
void vspline_insert(struct arena *a, struct vspline *s, double t, const double *v, int terms);
/* computes what evaluation needs (natural_spline's derivatives) */
void vspline_seal(struct vspline *s);
/* the value at t as the spline's own kind or as kind k (k < 0: its own):
 * out[0..4], returns the number of terms */
int vspline_eval(const struct vspline *s, double t, int k, double out[5]);

#endif
