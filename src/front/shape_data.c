/* shape_data.c - shapes with data lists: mesh, mesh2, polynomials, blob,
 * text, polygon. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "front/parse_int.h"
#include "front/font.h"

/* mesh { triangle {...} smooth_triangle {...} inside_vector V mods } */
void parse_mesh(struct front *F, struct scene_object *o, struct src_loc l)
{
	struct mesh_data *m = sa(F, sizeof *m);
	size_t capv = 0, capt = 0, capn = 0;
	struct texture **texs = NULL;
	size_t ntex = 0, captex = 0;
	o->u.mesh = m;
	for (;;) {
		struct tv t = next(F);
		int kw = tkw(t);
		vec3 p[3], n[3], uv[3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
		int i, tex = -1;
		bool has_uv = false;
		bool smooth = kw == KW_smooth_triangle;
		if (kw == KW_inside_vector) {
			m->has_inside_vector = true;
			m->inside_vector = parse_vector(F);
			continue;
		}
		if (kw != KW_triangle && kw != KW_smooth_triangle) {
			unget(F, t);
			break;
		}
		expect(F, '{', "after 'triangle'");
		for (i = 0; i < 3; i++) {
			p[i] = parse_vector(F);
			optional_comma(F);
			if (smooth) {
				n[i] = v3_norm(parse_vector(F));
				optional_comma(F);
			}
		}
		for (;;) {
			struct tv x = next(F);
			if (tkw(x) == KW_uv_vectors) {
				uv[0] = parse_vector(F); optional_comma(F);
				uv[1] = parse_vector(F); optional_comma(F);
				uv[2] = parse_vector(F);
				has_uv = true;
				continue;
			}
			if (tkw(x) == KW_texture) {
				struct tv id;
				expect(F, '{', "after 'texture'");
				id = next(F);
				if (!id.val || id.val->k != V_TEX)
					fail_expected(F, id, "a texture identifier in a mesh triangle");
				expect(F, '}', "after the texture identifier");
				if (ntex == captex) {
					struct texture **nt;
					captex = captex ? captex * 2 : 8;
					nt = fa(F, captex * sizeof *nt); /* arena: no leak on an error */
					if (ntex)
						memcpy(nt, texs, ntex * sizeof *nt);
					texs = nt;
				}
				texs[ntex] = id.val->p;
				tex = (int)ntex++;
				continue;
			}
			if (tkw(x) == KW_texture_list) {
				mark_unsup(F, NULL, "texture_list", tloc(x.t));
				fail_at(F, tloc(x.t), "'texture_list' in a mesh triangle is not supported by strahl");
			}
			if (!tpunct(x, '}'))
				fail_expected(F, x, "'}' to close the mesh triangle");
			break;
		}
		if (degenerate_triangle(p[0], p[1], p[2]))
			continue;
		if (m->nvertices + 3 > capv) {
			size_t oldv = capv;
			capv = capv ? capv * 2 : 64;
			m->vertices = sa_realloc_guard(F, m->vertices, m->nvertices, capv);
			if (m->uv || has_uv) {
				/* uv per vertex, from the first triangle with uv_vectors on */
				vec3 *nu = sa(F, capv * sizeof *nu);
				if (m->uv)
					memcpy(nu, m->uv, oldv * sizeof *nu);
				else
					memset(nu, 0, capv * sizeof *nu);
				m->uv = nu;
			}
		} else if (has_uv && !m->uv) {
			m->uv = sa(F, capv * sizeof *m->uv);
			memset(m->uv, 0, capv * sizeof *m->uv);
		}
		for (i = 0; i < 3; i++) {
			m->vertices[m->nvertices + (size_t)i] = p[i];
			if (m->uv)
				m->uv[m->nvertices + (size_t)i] = uv[i];
		}
		if (m->ntriangles == capt) {
			struct mesh_tri *nt;
			capt = capt ? capt * 2 : 32;
			nt = sa(F, capt * sizeof *nt);
			if (m->ntriangles)
				memcpy(nt, m->tris, m->ntriangles * sizeof *nt);
			m->tris = nt;
		}
		{
			struct mesh_tri *tr = &m->tris[m->ntriangles++];
			for (i = 0; i < 3; i++) {
				tr->v[i] = (int32_t)(m->nvertices + (size_t)i);
				tr->n[i] = -1;
			}
			tr->tex = tex;
			if (smooth) {
				if (m->nnormals + 3 > capn) {
					capn = capn ? capn * 2 : 64;
					m->normals = sa_realloc_guard(F, m->normals, m->nnormals, capn);
				}
				for (i = 0; i < 3; i++) {
					m->normals[m->nnormals] = n[i];
					tr->n[i] = (int32_t)m->nnormals++;
				}
				o->flags |= OBJ_SMOOTH;
			}
		}
		m->nvertices += 3;
	}
	if (m->ntriangles == 0)
		fail_at(F, l, "no triangles in mesh");
	if (m->uv)
		m->nuv = m->nvertices;
	if (ntex) {
		m->ntextures = ntex;
		m->textures = sa(F, ntex * sizeof *m->textures);
		memcpy(m->textures, texs, ntex * sizeof *texs);
	}
}

static size_t parse_count(struct front *F, const char *what)
{
	struct src_loc l = tloc(peek(F).t);
	double n = parse_float(F);
	if (n < 0 || n > 1e9)
		fail_at(F, l, "bad count %g in '%s'", n, what);
	optional_comma(F);
	return (size_t)n;
}

/* vertex_vectors { N, v1, v2 ... } after the keyword */
static vec3 *parse_vec_list(struct front *F, size_t *n, const char *what)
{
	size_t i, cnt;
	vec3 *v;
	expect(F, '{', what);
	cnt = parse_count(F, what);
	v = sa(F, (cnt + 1) * sizeof *v);
	size_t from = stream_here(F);
	for (i = 0; i < cnt; i++) {
		v[i] = parse_vector(F);
		optional_comma(F);
		if ((i & 4095) == 4095)
			stream_release(F, from); /* the tokens read so far may go */
	}
	expect(F, '}', what);
	*n = cnt;
	return v;
}

/* mesh2's uv indices, as POV-Ray 3.7 takes them: uv_indices (one a
 * face, in range), else the vertex indices when there is one uv a vertex,
 * else index 0 when there is at most one uv */
static void mesh2_uv_indices(struct front *F, struct mesh_data *m, const vec3 *idx, size_t n, struct src_loc l)
{
	if (!idx) {
		if (m->nuv > 1 && m->nuv != m->nvertices)
			fail_at(F, l, "mesh2: uv_indices missing (and not one uv vector per vertex)");
		return;
	}
	if (n != m->ntriangles)
		fail_at(F, l, "mesh2: uv_indices has %zu entries for %zu faces", n, m->ntriangles);
	m->uvi = sa(F, (3 * n + 1) * sizeof *m->uvi);
	for (size_t i = 0; i < n; i++) {
		int32_t ix[3] = { eval_dtoi(idx[i].x), eval_dtoi(idx[i].y), eval_dtoi(idx[i].z) };
		for (int k = 0; k < 3; k++) {
			if (ix[k] < 0 || (size_t)ix[k] >= (m->nuv ? m->nuv : 1))
				fail_at(F, l, "mesh2 uv index %d out of range", ix[k]);
			m->uvi[3 * i + (size_t)k] = ix[k];
		}
	}
}

void parse_mesh2(struct front *F, struct scene_object *o, struct src_loc l)
{
	struct mesh_data *m = sa(F, sizeof *m);
	vec3 *nidx = NULL, *uvidx = NULL;
	size_t nn = 0, nuvi = 0, i;
	struct src_loc uvl = l;
	o->u.mesh = m;
	for (;;) {
		struct tv t = next(F);
		int kw = tkw(t);
		if (kw == KW_vertex_vectors) {
			m->vertices = parse_vec_list(F, &m->nvertices, "vertex_vectors");
		} else if (kw == KW_normal_vectors) {
			m->normals = parse_vec_list(F, &m->nnormals, "normal_vectors");
			for (i = 0; i < m->nnormals; i++)
				m->normals[i] = v3_norm(m->normals[i]);
		} else if (kw == KW_uv_vectors) {
			if (m->uv)
				warn_at(F, tloc(t.t), "a second uv_vectors block: the first is ignored");
			m->uv = parse_vec_list(F, &m->nuv, "uv_vectors");
		} else if (kw == KW_uv_indices) {
			if (uvidx)
				fail_at(F, tloc(t.t), "only one uv_indices section is allowed in mesh2");
			uvl = tloc(t.t);
			uvidx = parse_vec_list(F, &nuvi, "uv_indices");
		} else if (kw == KW_texture_list) {
			size_t cnt;
			expect(F, '{', "after 'texture_list'");
			cnt = parse_count(F, "texture_list");
			m->ntextures = cnt;
			m->textures = sa(F, (cnt + 1) * sizeof *m->textures);
			for (i = 0; i < cnt; i++) {
				struct tv x = next(F);
				if (tkw(x) != KW_texture)
					fail_expected(F, x, "'texture' in 'texture_list'");
				expect(F, '{', "after 'texture'");
				m->textures[i] = parse_texture_body(F, NULL, tloc(x.t));
				optional_comma(F);
			}
			expect(F, '}', "to close 'texture_list'");
		} else if (kw == KW_face_indices) {
			size_t cnt;
			if (!m->vertices)
				fail_at(F, tloc(t.t), "mesh2: vertex_vectors must come before face_indices");
			expect(F, '{', "after 'face_indices'");
			cnt = parse_count(F, "face_indices");
			m->ntriangles = cnt;
			m->tris = sa(F, (cnt + 1) * sizeof *m->tris);
			size_t from = stream_here(F);
			for (i = 0; i < cnt; i++) {
				if ((i & 4095) == 4095)
					stream_release(F, from); /* the tokens read so far may go */
				struct src_loc fl = tloc(peek(F).t);
				vec3 v = parse_vector(F);
				struct mesh_tri *tr = &m->tris[i];
				int k;
				tr->v[0] = eval_dtoi(v.x); tr->v[1] = eval_dtoi(v.y); tr->v[2] = eval_dtoi(v.z);
				tr->n[0] = tr->n[1] = tr->n[2] = -1;
				tr->tex = -1;
				for (k = 0; k < 3; k++)
					if (tr->v[k] < 0 || (size_t)tr->v[k] >= m->nvertices)
						fail_at(F, fl, "mesh2 face index %d out of range (0..%zu)", tr->v[k],
							m->nvertices - 1);
				optional_comma(F);
				if (m->ntextures && peek(F).t->kind == TK_NUM) {
					double a = parse_float(F);
					tr->tex = eval_dtoi(a);
					optional_comma(F);
					if (peek(F).t->kind == TK_NUM) {
						(void)parse_float(F);
						optional_comma(F);
						(void)parse_float(F);
						optional_comma(F);
					}
					if (tr->tex < 0 || (size_t)tr->tex >= m->ntextures)
						fail_at(F, fl, "mesh2 texture index %d out of range", tr->tex);
				}
			}
			expect(F, '}', "to close 'face_indices'");
		} else if (kw == KW_normal_indices) {
			nidx = parse_vec_list(F, &nn, "normal_indices");
		} else if (kw == KW_inside_vector) {
			m->has_inside_vector = true;
			m->inside_vector = parse_vector(F);
		} else {
			unget(F, t);
			break;
		}
	}
	if (!m->vertices)
		fail_at(F, l, "mesh2 without vertex_vectors");
	if (!m->ntriangles)
		fail_at(F, l, "no triangles in mesh2");
	mesh2_uv_indices(F, m, uvidx, nuvi, uvl);
	if (m->nnormals) {
		if (nidx) {
			if (nn != m->ntriangles)
				fail_at(F, l, "mesh2: normal_indices has %zu entries for %zu faces", nn, m->ntriangles);
			for (i = 0; i < nn; i++) {
				int k;
				int32_t ix[3];
				ix[0] = eval_dtoi(nidx[i].x); ix[1] = eval_dtoi(nidx[i].y); ix[2] = eval_dtoi(nidx[i].z);
				for (k = 0; k < 3; k++) {
					if (ix[k] < 0 || (size_t)ix[k] >= m->nnormals)
						fail_at(F, l, "mesh2 normal index %d out of range", ix[k]);
					m->tris[i].n[k] = ix[k];
				}
			}
		} else if (m->nnormals == m->nvertices) {
			for (i = 0; i < m->ntriangles; i++) {
				int k;
				for (k = 0; k < 3; k++)
					m->tris[i].n[k] = m->tris[i].v[k];
			}
		} else {
			fail_at(F, l, "mesh2: normal_indices missing (and not one normal per vertex)");
		}
		o->flags |= OBJ_SMOOTH;
	}
}

/* quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }, cubic { <20> }, quartic { <35> },
 * poly { N[,] <(N+1)(N+2)(N+3)/6> } with N up to 4, and sturm, which only
 * chooses POV-Ray's root finder (strahl's is always the robust one) */
void parse_poly(struct front *F, struct scene_object *o, int kw, struct src_loc l, const struct unsup **u)
{
	int order = kw == KW_quadric ? 2 : kw == KW_cubic ? 3 : 4, n, i;
	double *c;
	if (kw == KW_poly) {
		struct src_loc ol = tloc(peek(F).t);
		double d = parse_float(F);
		if (d != floor(d) || d < 2 || d > 7)
			fail_at(F, ol, "poly order must be an integer from 2 to 7, found %g", d);
		order = (int)d;
		if (order > 4) /* an error only where the object is used */
			mark_unsup(F, u, order == 5 ? "poly of order 5" : order == 6 ? "poly of order 6"
						    : "poly of order 7", ol);
		optional_comma(F); /* POV-Ray takes poly { 4 <...> } too */
	}
	n = (order + 1) * (order + 2) * (order + 3) / 6;
	c = sa(F, (size_t)n * sizeof *c);
	if (kw == KW_quadric) {
		/* A x2 + B y2 + C z2 + D xy + E xz + F yz + G x + H y + I z + J
		 * into the order x2 xy xz x y2 yz y z2 z 1 */
		vec3 a = parse_vector(F), b, g;
		optional_comma(F);
		b = parse_vector(F);
		optional_comma(F);
		g = parse_vector(F);
		optional_comma(F);
		c[9] = parse_float(F);
		c[0] = a.x; c[4] = a.y; c[7] = a.z;
		c[1] = b.x; c[2] = b.y; c[5] = b.z;
		c[3] = g.x; c[6] = g.y; c[8] = g.z;
	} else {
		expect(F, '<', "before the coefficients");
		for (i = 0; i < n; i++) {
			if (i)
				optional_comma(F);
			c[i] = parse_float(F);
		}
		expect(F, '>', kw == KW_poly ? "after the coefficients of 'poly'" : "after the coefficients");
	}
	for (i = 0; i < n && c[i] == 0; i++)
		;
	if (i == n)
		fail_at(F, l, "every coefficient of this %s is zero", kw_name(kw));
	o->u.poly.order = order;
	o->u.poly.coef = c;
	o->u.poly.sturm = accept_kw(F, KW_sturm);
}

/* the modifiers of a blob component: transforms (its own frame), and
 * textures, which POV-Ray blends by field weight and strahl does not */
static void blob_comp_mods(struct front *F, struct blob_comp *c, const struct unsup **u)
{
	for (;;) {
		struct tv t = next(F);
		struct xform x;
		if (tpunct(t, '}'))
			return;
		if (parse_transform_item(F, t, &x)) {
			if (!c->xf) {
				c->xf = sa(F, sizeof *c->xf);
				xform_identity(c->xf);
			}
			xform_compose(c->xf, c->xf, &x);
			continue;
		}
		switch (tkw(t)) {
		case KW_texture: case KW_pigment: case KW_finish: case KW_normal:
			mark_unsup(F, u, "a texture on a blob component", tloc(t.t));
			skip_braces(F);
			continue;
		default:
			fail_expected(F, t, "a transformation, a texture or '}' in a blob component");
		}
	}
}

void parse_blob(struct front *F, struct scene_object *o, const struct unsup **u)
{
	struct scene_blob *b = sa(F, sizeof *b);
	size_t cap = 8;
	b->threshold = 1.0;
	b->c = sa(F, cap * sizeof *b->c);
	for (;;) {
		struct tv t = next(F);
		struct blob_comp *c;
		int kw = tkw(t);
		if (kw == KW_threshold) {
			b->threshold = parse_float(F);
			continue;
		}
		if (kw == KW_sturm || kw == KW_hierarchy) {
			(void)opt_bool(F);
			continue;
		}
		if (kw != KW_sphere && kw != KW_cylinder && kw != KW_component) {
			unget(F, t);
			break;
		}
		if (b->n == cap) {
			struct blob_comp *nc = sa(F, cap * 2 * sizeof *nc);
			memcpy(nc, b->c, cap * sizeof *nc);
			b->c = nc;
			cap *= 2;
		}
		c = &b->c[b->n++];
		memset(c, 0, sizeof *c);
		if (kw == KW_component) {
			/* component strength, radius, centre */
			c->strength = parse_float(F);
			optional_comma(F);
			c->radius = parse_float(F);
			optional_comma(F);
			c->a = parse_vector(F);
		} else {
			struct src_loc rl;
			expect(F, '{', kw == KW_sphere ? "after 'sphere' in a blob" : "after 'cylinder' in a blob");
			c->cylinder = kw == KW_cylinder;
			c->a = parse_vector(F);
			optional_comma(F);
			if (c->cylinder) {
				c->b = parse_vector(F);
				optional_comma(F);
			}
			rl = tloc(peek(F).t);
			c->radius = parse_float(F);
			positive(F, c->radius, rl, "blob component radius");
			optional_comma(F);
			(void)accept_kw(F, KW_strength);
			c->strength = parse_float(F);
			blob_comp_mods(F, c, u);
		}
	}
	if (!b->n)
		fail_at(F, o->loc, "a blob needs at least one component");
	o->u.blob = b;
}

/* text { ttf FILE | internal N [,] STRING [,] THICKNESS [,] OFFSET }: the
 * font is found like an include file and read here (front/font.h); POV-Ray's tiny
 * rotation <0.001, 0.001, 0.001> (against cracks along the axes) becomes
 * the object's first transform. */
void parse_text(struct front *F, struct scene_object *o, const struct unsup **u)
{
	struct tv t = next(F);
	struct src_loc fl = tloc(t.t);
	struct lstr *font = NULL, *str;
	double thick;
	vec3 off;
	(void)u;
	if (tkw(t) == KW_internal) {
		/* POV-Ray's built-in fonts are the fonts-povray files: 1 timrom,
		 * 2 cyrvetic, 3 crystal, any other number povlogo */
		static const char *const builtin[] = { "povlogo.ttf", "timrom.ttf", "cyrvetic.ttf", "crystal.ttf" };
		double n = parse_float(F);
		int k = n >= 1 && n <= 3 ? (int)n : 0;
		font = lstr_make(F, builtin[k], strlen(builtin[k]));
	} else if (tkw(t) == KW_ttf) {
		fl = tloc(peek(F).t);
		font = parse_string(F);
	} else {
		fail_expected(F, t, "'ttf' or 'internal' in 'text'");
	}
	optional_comma(F);
	str = parse_string(F);
	optional_comma(F);
	thick = parse_float(F);
	optional_comma(F);
	off = parse_vector(F);
	if (font) {
		/* as POV-Ray's file search: the name with ".ttf" added first,
		 * then as written */
		char *path = NULL;
		const char *err = NULL, *kind = NULL;
		char *p2;
		{
			char *wx = xmalloc(font->len + 5);
			memcpy(wx, font->s, font->len);
			memcpy(wx + font->len, ".ttf", 5);
			path = find_include_kind(F, wx, rd_top(F)->file, &kind);
			free(wx);
		}
		if (!path) {
			const char *k2;
			path = find_include_kind(F, font->s, rd_top(F)->file, &k2);
			kind = kind ? kind : k2;
		}
		if (!path && kind)
			fail_at(F, fl, "cannot read font file '%s': it is %s, not a regular file", font->s, kind);
		if (!path)
			fail_at(F, fl, "cannot find font file '%s'", font->s);
		p2 = sa(F, strlen(path) + 1);
		memcpy(p2, path, strlen(path) + 1);
		free(path);
		add_dep(F, p2);
		o->u.text = font_text_build(F->scene, font->s, p2, str->s, str->len, thick, off, &err);
		if (!o->u.text)
			fail_at(F, fl, "font file '%s': %s", font->s, err ? err : "cannot be read");
	}
	{
		struct xform x;
		xform_rotate(&x, v3(0.001, 0.001, 0.001));
		o->trans = xf_then(F, o->trans, &x);
	}
}


/* polygon { N, p1, p2 ... } after its '{' */
void parse_polygon(struct front *F, struct scene_object *o, struct src_loc l)
{
	struct src_loc cl = tloc(peek(F).t);
	double n = parse_float(F);
	size_t i, cnt;
	if (n < 3)
		fail_at(F, cl, "a polygon needs at least three points");
	if (n > 1e8)
		fail_at(F, cl, "too many polygon points");
	cnt = (size_t)n;
	o->u.polygon.npoints = cnt;
	o->u.polygon.points = sa(F, cnt * sizeof(vec3));
	for (i = 0; i < cnt; i++) {
		optional_comma(F);
		o->u.polygon.points[i] = parse_vector(F);
	}
	{
		vec3 a = o->u.polygon.points[0], b = o->u.polygon.points[cnt - 1];
		if (a.x != b.x || a.y != b.y || a.z != b.z)
			warn_at(F, l, "polygon not closed (the first point does not recur); POV-Ray closes it");
	}
}
