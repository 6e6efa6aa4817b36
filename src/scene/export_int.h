/* export_int.h - what the files of strahl export (export.c: the scene,
 * objects, pigments and patterns; export_tex.c: normals, finishes and
 * textures; export_light.c: lights and light groups) share. */
#ifndef STRAHL_SCENE_EXPORT_INT_H
#define STRAHL_SCENE_EXPORT_INT_H

#include <stdio.h>

#include "strahl/scene.h"

#define G "%.17g"

/* export.c */
void ind(FILE *o, int d);
/* an object at depth d (its members from an explicit stack) */
void wobject(FILE *o, int d, const struct scene_object *ob);
void wv(FILE *o, vec3 v);
void wrgb(FILE *o, struct colour c);
void wxf(FILE *o, const struct xform *x);
void wxf_rel(FILE *o, const struct xform *p, const struct xform *obj);
void wmap(FILE *o, const char *kw, const void *m, size_t n, double (*value)(const void *, size_t),
	  void (*entry)(FILE *, const void *, size_t));
void wpigment(FILE *o, const struct pigment *p, const struct xform *obj);
void wpattern_head(FILE *o, const struct pigment *p);
void wpattern_body(FILE *o, const struct pigment *p);
void wxf_pattern(FILE *o, const struct pigment *p, const struct xform *outer);

/* export_light.c */
void wlight(FILE *o, const struct light *l);
/* a top-level object in the light group of its lights, if it has one */
void wobject_lg(FILE *o, const struct scene *s, const struct scene_object *ob);

/* export_tex.c */
void wnormal(FILE *o, const struct normal *n, const struct xform *obj);
void wfinish(FILE *o, const struct finish *f);
void wtex_patterned(FILE *o, const struct texture *t, const struct xform *outer);
void wtexture(FILE *o, int d, const char *kw, const struct texture *t, const struct xform *obj);
/* the layered textures inside texture maps, collected over the scene's
 * objects (in order), declared, and forgotten again */
void layered_collect_obj(const struct scene_object *ob);
void wlayered_declarations(FILE *o);
void layered_reset(void);

#endif
