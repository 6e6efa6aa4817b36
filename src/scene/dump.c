/* dump.c - the evaluated scene graph as indented text (strahl check --dump). */
#include <stdio.h>
#include <stdlib.h>

#include "scene/output.h"

static const char *file_of(const struct scene *s, struct src_loc l)
{
	return l.file < s->nfiles ? s->files[l.file] : "?";
}

/* Two spaces a level up to DUMP_INDENT levels; deeper lines carry their
 * level as a number instead, so the text stays linear in the scene's size
 * (100k nested unions were 10 GB of spaces). */
#define DUMP_INDENT 32

static void ind(FILE *o, int d)
{
	int k = d < DUMP_INDENT ? d : DUMP_INDENT;
	while (k-- > 0)
		fputs("  ", o);
	if (d > DUMP_INDENT)
		fprintf(o, "[level %d] ", d);
}

static void pv(FILE *o, vec3 v)
{
	fprintf(o, "<%.9g, %.9g, %.9g>", v.x, v.y, v.z);
}

static void pc(FILE *o, struct colour c)
{
	fprintf(o, "rgbft <%.9g, %.9g, %.9g, %.9g, %.9g>", c.r, c.g, c.b, c.f, c.t);
}

static void pxf(FILE *o, int d, const char *what, const struct xform *x)
{
	int i;
	if (!x)
		return;
	ind(o, d);
	fprintf(o, "%s matrix <", what);
	for (i = 0; i < 4; i++)
		fprintf(o, "%s%.9g, %.9g, %.9g", i ? ", " : "", x->m[i][0], x->m[i][1], x->m[i][2]);
	fputs(">\n", o);
}

static void ppig(FILE *o, int d, const struct pigment *p)
{
	static const char *const kinds[] = { "solid", "checker", "gradient", "bozo", "spotted",
		"granite", "marble", "wood", "agate", "leopard", "onion", "wrinkles", "radial", "planar",
		"spherical", "cylindrical", "boxed", "spiral1", "spiral2", "hexagon", "crackle", "brick",
		"cells", "mandel", "waves", "ripples", "bumps", "dents", "quilted", "pigment_pattern", "average", "function", "image_map", "image_pattern", "material_map", "density_file",
		"slope", "object", "uv_mapping", "aoi" };
	size_t i;
	ind(o, d);
	fprintf(o, "pigment %s", p->kind < PAT_COUNT ? kinds[p->kind] : "?");
	if (p->kind == PAT_SOLID) {
		fputc(' ', o);
		pc(o, p->colour);
	} else if (p->kind == PAT_GRADIENT) {
		fputc(' ', o);
		pv(o, p->vector);
	}
	fprintf(o, " frequency %.9g phase %.9g wave %d", p->frequency, p->phase, (int)p->wave);
	if (p->kind == PAT_AGATE)
		fprintf(o, " agate_turb %.9g", p->agate_turb);
	if (p->kind == PAT_SPIRAL1 || p->kind == PAT_SPIRAL2)
		fprintf(o, " arms %.9g", p->arms);
	if (p->has_turb) {
		fputs(" turbulence ", o);
		pv(o, p->turbulence);
		fprintf(o, " octaves %d omega %.9g lambda %.9g", p->octaves, p->omega, p->lambda);
	}
	if (p->noise_generator)
		fprintf(o, " noise_generator %d", p->noise_generator);
	fputc('\n', o);
	pxf(o, d + 1, "trans", p->trans);
	if (p->map) {
		for (i = 0; i < p->map->n; i++) {
			ind(o, d + 1);
			fprintf(o, "[%.9g ", p->map->e[i].value);
			if (p->map->e[i].pigment) {
				fputs("pigment]\n", o);
				ppig(o, d + 2, p->map->e[i].pigment);
			} else {
				pc(o, p->map->e[i].colour);
				fputs("]\n", o);
			}
		}
	}
}

static void ptex(FILE *o, int d, const char *what, const struct texture *t)
{
	size_t i;
	if (!t)
		return;
	ind(o, d);
	fprintf(o, "%s (%zu layers)\n", what, t->nlayers);
	for (i = 0; i < t->nlayers; i++) {
		const struct finish *f = t->layers[i].finish;
		if (t->layers[i].pigment)
			ppig(o, d + 1, t->layers[i].pigment);
		if (t->layers[i].normal) {
			static const char *const nk[] = { "bumps", "dents", "wrinkles", "ripples", "waves",
				"pattern", "average", "quilted" };
			const struct normal *n = t->layers[i].normal;
			ind(o, d + 1);
			fprintf(o, "normal %s amount %.9g accuracy %.9g%s slope_map %zu normal_map %zu\n",
				nk[n->kind], n->amount, n->accuracy, n->no_bump_scale ? " no_bump_scale" : "",
				n->nslope, n->nmap);
			ppig(o, d + 2, &n->pat);
		}
		if (f) {
			ind(o, d + 1);
			fprintf(o, "finish ambient %.9g diffuse %.9g phong %.9g specular %.9g reflection %.9g\n",
				f->ambient.r, f->diffuse, f->phong, f->specular, f->reflect_max.r);
		}
	}
	if (t->pattern) {
		ind(o, d + 1);
		fprintf(o, "patterned, %zu entries\n", t->nmap);
		ppig(o, d + 1, t->pattern);
		for (i = 0; i < t->nmap; i++) {
			char what_v[48];
			snprintf(what_v, sizeof what_v, "entry %.9g:", t->map[i].value);
			ptex(o, d + 2, what_v, t->map[i].tex);
		}
	}
}

/* One object's own lines, without its children (pobj_tree walks them). */
static void pobj(FILE *o, const struct scene *s, int d, const struct scene_object *ob)
{
	static const char *const names[SHAPE_COUNT] = {
		[SHAPE_SPHERE] = "sphere", [SHAPE_BOX] = "box", [SHAPE_PLANE] = "plane",
		[SHAPE_CYLINDER] = "cylinder", [SHAPE_CONE] = "cone", [SHAPE_DISC] = "disc",
		[SHAPE_TORUS] = "torus", [SHAPE_TRIANGLE] = "triangle",
		[SHAPE_SMOOTH_TRIANGLE] = "smooth_triangle", [SHAPE_MESH] = "mesh",
		[SHAPE_POLYGON] = "polygon", [SHAPE_SUPERELLIPSOID] = "superellipsoid",
		[SHAPE_POLY] = "poly", [SHAPE_BLOB] = "blob", [SHAPE_TEXT] = "text",
		[SHAPE_PRISM] = "prism", [SHAPE_LATHE] = "lathe", [SHAPE_SOR] = "sor",
		[SHAPE_BICUBIC] = "bicubic_patch", [SHAPE_ISOSURFACE] = "isosurface",
		[SHAPE_HFIELD] = "height_field", [SHAPE_OVUS] = "ovus", [SHAPE_SWEEP] = "sphere_sweep",
		[SHAPE_JULIA] = "julia_fractal", [SHAPE_PARAMETRIC] = "parametric",
		[SHAPE_UNION] = "union", [SHAPE_MERGE] = "merge",
		[SHAPE_INTERSECTION] = "intersection", [SHAPE_DIFFERENCE] = "difference" };
	size_t i;
	ind(o, d);
	fprintf(o, "%s (%s:%u:%u)", ob->kind < SHAPE_COUNT ? names[ob->kind] : "?", file_of(s, ob->loc),
		ob->loc.line, ob->loc.col);
	switch (ob->kind) {
	case SHAPE_SPHERE: fputc(' ', o); pv(o, ob->u.sphere.centre); fprintf(o, " %.9g", ob->u.sphere.radius); break;
	case SHAPE_BOX: fputc(' ', o); pv(o, ob->u.box.lo); fputc(' ', o); pv(o, ob->u.box.hi); break;
	case SHAPE_PLANE: fputc(' ', o); pv(o, ob->u.plane.normal); fprintf(o, " %.9g", ob->u.plane.d); break;
	case SHAPE_CYLINDER: fputc(' ', o); pv(o, ob->u.cylinder.base); fputc(' ', o); pv(o, ob->u.cylinder.cap);
		fprintf(o, " %.9g", ob->u.cylinder.radius); break;
	case SHAPE_CONE: fputc(' ', o); pv(o, ob->u.cone.base); fprintf(o, " %.9g ", ob->u.cone.base_radius);
		pv(o, ob->u.cone.cap); fprintf(o, " %.9g", ob->u.cone.cap_radius); break;
	case SHAPE_DISC: fputc(' ', o); pv(o, ob->u.disc.centre); fputc(' ', o); pv(o, ob->u.disc.normal);
		fprintf(o, " %.9g %.9g", ob->u.disc.radius, ob->u.disc.hole); break;
	case SHAPE_TORUS: fprintf(o, " %.9g %.9g", ob->u.torus.major, ob->u.torus.minor); break;
	case SHAPE_TRIANGLE: case SHAPE_SMOOTH_TRIANGLE:
		for (i = 0; i < 3; i++) { fputc(' ', o); pv(o, ob->u.triangle.p[i]); }
		break;
	case SHAPE_POLYGON: fprintf(o, " %zu points", ob->u.polygon.npoints); break;
	case SHAPE_POLY: fprintf(o, " order %d", ob->u.poly.order); break;
	case SHAPE_SUPERELLIPSOID: fprintf(o, " <%.9g, %.9g>", ob->u.superell.e, ob->u.superell.n); break;
	case SHAPE_OVUS: fprintf(o, " %.9g %.9g", ob->u.ovus.bottom, ob->u.ovus.top); break;
	case SHAPE_SWEEP: fprintf(o, " %s %zu", ob->u.sweep->kind == SWEEP_LINEAR ? "linear_spline"
				  : ob->u.sweep->kind == SWEEP_CUBIC ? "cubic_spline" : "b_spline", ob->u.sweep->n); break;
	case SHAPE_BLOB: fprintf(o, " threshold %.9g, %zu components", ob->u.blob->threshold, ob->u.blob->n); break;
	case SHAPE_TEXT:
		if (ob->u.text)
			fprintf(o, " ttf \"%s\" %zu glyphs thickness %.9g offset <%.9g, %.9g, %.9g>",
				ob->u.text->font, ob->u.text->nglyphs, ob->u.text->thickness,
				ob->u.text->offset.x, ob->u.text->offset.y, ob->u.text->offset.z);
		break;
	case SHAPE_MESH: fprintf(o, " %zu vertices %zu triangles", ob->u.mesh->nvertices, ob->u.mesh->ntriangles); break;
	case SHAPE_BICUBIC:
		fprintf(o, " type %d flatness %.9g u_steps %d v_steps %d", ob->u.patch->type, ob->u.patch->flatness,
			ob->u.patch->u_steps, ob->u.patch->v_steps);
		break;
	case SHAPE_PRISM: case SHAPE_LATHE: case SHAPE_SOR:
		fprintf(o, " spline %d, %zu points, %zu segments%s%s", (int)ob->u.spline->kind, ob->u.spline->npoints,
			ob->u.spline->nseg, ob->u.spline->conic ? " conic" : "", ob->u.spline->open ? " open" : "");
		break;
	case SHAPE_ISOSURFACE:
		fprintf(o, " %s threshold %.9g accuracy %.9g max_gradient %.9g max_trace %d%s",
			ob->u.iso->sphere ? "sphere" : "box", ob->u.iso->threshold, ob->u.iso->accuracy,
			ob->u.iso->max_gradient, ob->u.iso->max_trace, ob->u.iso->closed ? "" : " open");
		break;
	case SHAPE_JULIA:
		fprintf(o, " <%.9g, %.9g, %.9g, %.9g> %s function %d max_iteration %d step %.9g",
			ob->u.julia.p->c[0], ob->u.julia.p->c[1], ob->u.julia.p->c[2], ob->u.julia.p->c[3],
			ob->u.julia.p->algebra == JULIA_QUATERNION ? "quaternion" : "hypercomplex",
			(int)ob->u.julia.p->func, ob->u.julia.p->iter, ob->u.julia.p->step);
		break;
	case SHAPE_PARAMETRIC:
		fprintf(o, " %s <%.9g, %.9g> <%.9g, %.9g> accuracy %.9g max_gradient %.9g precompute %d/%d",
			ob->u.param->sphere ? "sphere" : "box", ob->u.param->umin, ob->u.param->vmin, ob->u.param->umax,
			ob->u.param->vmax, ob->u.param->accuracy, ob->u.param->max_gradient, ob->u.param->pre_depth,
			ob->u.param->pre_flags);
		break;
	default: fprintf(o, " %zu children", ob->u.csg.n); break;
	}
	if (ob->flags)
		fprintf(o, " flags 0x%x", ob->flags);
	fputc('\n', o);
	pxf(o, d + 1, "trans", ob->trans);
	if (ob->kind < SHAPE_UNION) {
		/* a CSG node's texture is shown in its children */
		ptex(o, d + 1, "texture", ob->texture);
		ptex(o, d + 1, "interior_texture", ob->interior_texture);
	}
	if (ob->interior) {
		ind(o, d + 1);
		fprintf(o, "interior ior %.9g\n", ob->interior->ior);
	}
}

/* An object and everything under it, in order, from a stack of its own: the
 * input controls the nesting (100k nested unions overran the C stack under
 * ASan). */
struct dump_job {
	const struct scene_object *ob;
	int d;
};

static void pobj_tree(FILE *o, const struct scene *s, const struct scene_object *top)
{
	size_t n = 0, cap = 64;
	struct dump_job *st = malloc(cap * sizeof *st);
	if (!st) {
		fputs("(out of memory)\n", o);
		return;
	}
	st[n++] = (struct dump_job){ top, 0 };
	while (n) {
		struct dump_job j = st[--n];
		pobj(o, s, j.d, j.ob);
		if (j.ob->kind < SHAPE_UNION)
			continue;
		size_t k = j.ob->u.csg.n;
		if (k > cap - n) {
			size_t nc = cap * 2 > n + k ? cap * 2 : n + k;
			struct dump_job *ns = realloc(st, nc * sizeof *st);
			if (!ns) {
				fputs("(out of memory)\n", o);
				break;
			}
			st = ns, cap = nc;
		}
		while (k--) /* the first child on top */
			st[n++] = (struct dump_job){ j.ob->u.csg.children[k], j.d + 1 };
	}
	free(st);
}

static const char *camera_kind_name(enum camera_kind k)
{
	switch (k) {
	case CAM_ORTHOGRAPHIC: return "orthographic";
	case CAM_FISHEYE: return "fisheye";
	case CAM_ULTRA_WIDE_ANGLE: return "ultra_wide_angle";
	case CAM_OMNIMAX: return "omnimax";
	case CAM_PANORAMIC: return "panoramic";
	case CAM_SPHERICAL: return "spherical";
	case CAM_CYLINDER1: return "cylinder 1";
	case CAM_CYLINDER2: return "cylinder 2";
	case CAM_CYLINDER3: return "cylinder 3";
	case CAM_CYLINDER4: return "cylinder 4";
	case CAM_MESH: return "mesh_camera";
	default: return "perspective";
	}
}

void scene_dump(FILE *o, const struct scene *s)
{
	size_t i;
	const struct camera *c = &s->camera;
	fprintf(o, "scene version %d%s gamma_mode %d assumed_gamma %.9g\n", s->version,
		s->version_given ? "" : " (default)", (int)s->gamma_mode, s->assumed_gamma);
	fprintf(o, "camera%s %s location ", s->has_camera ? "" : " (default)", camera_kind_name(c->kind));
	pv(o, c->location);
	fputs(" direction ", o);
	pv(o, c->direction);
	fputs(" up ", o);
	pv(o, c->up);
	fputs(" right ", o);
	pv(o, c->right);
	fputs("\nbackground ", o);
	pc(o, s->background);
	fprintf(o, "\nmax_trace_level %d adc_bailout %.9g\n", s->max_trace_level, s->adc_bailout);
	if (s->sky_sphere) {
		const struct sky_sphere *sk = s->sky_sphere;
		fprintf(o, "sky_sphere (%s:%u:%u) emission ", file_of(s, sk->loc), sk->loc.line, sk->loc.col);
		pc(o, sk->emission);
		fputc('\n', o);
		pxf(o, 1, "trans", sk->trans);
		for (i = 0; i < sk->npigments; i++)
			ppig(o, 1, sk->pigments[i]);
	}
	for (i = 0; i < s->nfogs; i++) {
		const struct fog *f = &s->fogs[i];
		fprintf(o, "fog (%s:%u:%u) type %d distance %.9g ", file_of(s, f->loc), f->loc.line,
			f->loc.col, f->type, f->distance);
		pc(o, f->colour);
		fprintf(o, " offset %.9g alt %.9g up ", f->offset, f->alt);
		pv(o, f->up);
		if (f->has_turb) {
			fputs(" turbulence ", o);
			pv(o, f->turbulence);
			fprintf(o, " octaves %d omega %.9g lambda %.9g turb_depth %.9g", f->octaves, f->omega,
				f->lambda, f->turb_depth);
		}
		fputc('\n', o);
	}
	for (i = 0; i < s->nlights; i++) {
		const struct light *l = s->lights[i];
		fprintf(o, "light_source (%s:%u:%u) kind %d ", file_of(s, l->loc), l->loc.line, l->loc.col,
			(int)l->kind);
		pv(o, l->location);
		fputc(' ', o);
		pc(o, l->colour);
		if (l->area)
			fprintf(o, " area %dx%d", l->size1, l->size2);
		fputc('\n', o);
	}
	for (i = 0; i < s->nobjects; i++)
		pobj_tree(o, s, s->objects[i]);
}
