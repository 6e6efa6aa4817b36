/* isowarn.c - the max_gradient warnings POV-Ray 3.7 gives when a render
 * ends (isowarn.h), by its rule: a found slope above the given bound by
 * enough means holes, one far below it a slower render than needed.
 * An isosurface placed through an identifier (a copy) gets none, as in
 * POV-Ray, whose copies leave the warning to the original, which is not
 * in the scene.  Isosurfaces with evaluate get none (POV-Ray reports its statistics of
 * the adapted bound there, which strahl does not keep). */
#include "app/isowarn.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "strahl/scene.h"

struct seen {
	const struct iso_params **p;
	size_t n, cap;
};

static bool seen_add(struct seen *v, const struct iso_params *p)
{
	for (size_t i = 0; i < v->n; i++)
		if (v->p[i] == p)
			return false;
	if (v->n == v->cap) {
		size_t c = v->cap ? 2 * v->cap : 8;
		const struct iso_params **np = realloc(v->p, c * sizeof *np);
		if (!np)
			return false;
		v->p = np;
		v->cap = c;
	}
	v->p[v->n++] = p;
	return true;
}

static void warn_one(const struct job *j, const struct scene *s, const struct scene_object *o)
{
	const struct iso_params *p = o->u.iso;
	double found = p->found ? *p->found : 0.0, mg = p->max_gradient, diff, prop;
	char buf[512];
	const char *file = o->loc.file < s->nfiles ? s->files[o->loc.file] : "?";
	int len = 0;
	if (p->eval || !(found > 1e-10) || !(mg > 1e-10))
		return;
	diff = mg - found;
	prop = mg / found;
	if ((prop <= 0.9 && diff <= -0.5) || ((prop <= 0.95 || diff <= -0.1) && mg < 10.0))
		len = snprintf(buf, sizeof buf,
			       "%s:%u:%u: warning: the maximum gradient found was %.3f, but max_gradient of the "
			       "isosurface was set to %.3f: the isosurface may contain holes (adjust max_gradient "
			       "for a proper rendering)\n",
			       file, o->loc.line, o->loc.col, (double)(float)found, (double)(float)mg);
	else if (diff >= 10.0 || (prop >= 1.1 && diff >= 0.5))
		len = snprintf(buf, sizeof buf,
			       "%s:%u:%u: warning: the maximum gradient found was %.3f, but max_gradient of the "
			       "isosurface was set to %.3f (adjust max_gradient for a faster rendering)\n",
			       file, o->loc.line, o->loc.col, (double)(float)found, (double)(float)mg);
	if (len > 0)
		stream_write(&j->streams, STREAM_WARNING, buf, (size_t)len < sizeof buf ? (size_t)len : sizeof buf - 1);
}

static void walk(const struct job *j, const struct scene *s, const struct scene_object *o, struct seen *v,
		 int depth)
{
	if (!o || depth > 10000)
		return;
	if (o->kind == SHAPE_ISOSURFACE) {
		if (o->u.iso && o->u.iso->owner == o && seen_add(v, o->u.iso))
			warn_one(j, s, o);
		return;
	}
	if (o->kind >= SHAPE_UNION && o->kind < SHAPE_COUNT)
		for (size_t i = 0; i < o->u.csg.n; i++)
			walk(j, s, o->u.csg.children[i], v, depth + 1);
}

void iso_warnings(const struct job *j, const struct scene *s)
{
	struct seen v;
	memset(&v, 0, sizeof v);
	for (size_t i = 0; i < s->nobjects; i++)
		walk(j, s, s->objects[i], &v, 0);
	free(v.p);
}
