/* image.c - image files in the scene: image_map { }, bump_map { },
 * image_pattern { } and height_field { } (POV-Ray 3.7's syntax and
 * defaults).  The file is read here, at compile time, by the loader the
 * application hands over (compile_opts.load_image): the front end never
 * includes the image stage.  A missing or unreadable file is a located
 * error, as in POV-Ray; the file goes into the -MD dependency list. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "front/function.h"
#include "front/image.h"
#include "front/parse_int.h"

/* the file-type keywords POV-Ray reads; false for the others */
static bool image_type_kw(int kw)
{
	switch (kw) {
	case KW_gif: case KW_tga: case KW_iff: case KW_ppm: case KW_pgm: case KW_png: case KW_jpeg:
	case KW_tiff: case KW_sys: case KW_exr: case KW_hdr: case KW_pot: case KW_bmp:
		return true;
	default:
		return false;
	}
}

/* the extensions POV-Ray adds to a name of each type that has none */
static const char *type_ext(int kw)
{
	switch (kw) {
	case KW_gif: return ".gif";
	case KW_tga: return ".tga";
	case KW_ppm: return ".ppm";
	case KW_pgm: return ".pgm";
	case KW_jpeg: return ".jpg";
	case KW_bmp: return ".bmp";
	case KW_exr: return ".exr";
	case KW_hdr: return ".hdr";
	default: return ".png";
	}
}

/* the type of a name's extension (POV-Ray's rule without a type
 * keyword): KW_png when it has none, -1 for an extension no reader has */
static int type_of_name(const char *name)
{
	static const struct { const char *ext; int kw; } t[] = {
		{ "png", KW_png }, { "gif", KW_gif }, { "tga", KW_tga }, { "ppm", KW_ppm },
		{ "pgm", KW_pgm }, { "jpg", KW_jpeg }, { "jpeg", KW_jpeg }, { "bmp", KW_bmp },
		{ "exr", KW_exr }, { "hdr", KW_hdr }, { "iff", KW_iff }, { "tif", KW_tiff },
		{ "tiff", KW_tiff },
	};
	const char *dot = strrchr(name, '.'), *sl = strrchr(name, '/');
	if (!dot || (sl && dot < sl) || !dot[1])
		return KW_png;
	for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
		const char *a = t[i].ext, *b = dot + 1;
		while (*a && (*b | 0x20) == *a)
			a++, b++;
		if (!*a && !*b)
			return t[i].kw;
	}
	return -1;
}

static bool has_ext(const char *name)
{
	const char *dot = strrchr(name, '.'), *sl = strrchr(name, '/');
	return dot && (!sl || dot > sl);
}

/* the file's path, searched as includes are; a located error when none */
static char *locate(struct front *F, const char *name, int type, struct src_loc l)
{
	const char *kind = NULL, *k2 = NULL;
	char *p = NULL;
	if (!has_ext(name)) {
		const char *ext = type_ext(type);
		char *wx = xmalloc(strlen(name) + strlen(ext) + 1);
		strcpy(wx, name);
		strcat(wx, ext);
		p = find_include_kind(F, wx, rd_top(F)->file, &kind);
		free(wx);
	}
	if (!p)
		p = find_include_kind(F, name, rd_top(F)->file, &k2);
	if (!p && (kind || k2))
		fail_at(F, l, "cannot read image file '%s': it is %s, not a regular file", name,
			kind ? kind : k2);
	if (!p)
		fail_at(F, l, "cannot find image file '%s'", name);
	char *r = sa(F, strlen(p) + 1);
	strcpy(r, p);
	free(p);
	return r;
}

/* the image's pixels copied into the scene's memory */
static const struct image_data *keep(struct front *F, struct image_data *d)
{
	struct image_data *r = sa(F, sizeof *r);
	size_t n = (size_t)d->width * (size_t)d->height;
	*r = *d;
	r->px = sa(F, (n ? n : 1) * 4 * sizeof(float));
	memcpy(r->px, d->px, n * 4 * sizeof(float));
	if (d->index) {
		r->index = sa(F, n ? n : 1);
		memcpy(r->index, d->index, n);
		r->pal = sa(F, 256 * 4 * sizeof(float));
		memset(r->pal, 0, 256 * 4 * sizeof(float));
		memcpy(r->pal, d->pal, (size_t)d->npal * 4 * sizeof(float));
	}
	free(d->px);
	free(d->index);
	free(d->pal);
	return r;
}

/* The file spec: [TYPE] "file" [gamma G] [premultiplied B], or a function
 * image (function W, H { ... }, fnimage.c).  NULL after marking a refused
 * form (iff, tiff, a refused function). */
const struct image_data *parse_image_file(struct front *F, bool gamma_correct, const struct unsup **u)
{
	struct tv t = next(F);
	struct src_loc l = tloc(t.t);
	int type = tkw(t);
	if (type == KW_function)
		return parse_function_image(F, l, u);
	if (type == KW_iff || type == KW_tiff) {
		mark_unsup(F, u, t.t->u.name->s, l);
		return NULL;
	}
	if (!image_type_kw(type)) {
		unget(F, t);
		type = 0;
	}
	l = tloc(peek(F).t);
	struct lstr *name = parse_string(F);
	if (!type) {
		type = type_of_name(name->s);
		if (type < 0)
			fail_at(F, l, "cannot tell the image type of '%s' from its extension", name->s);
		if (type == KW_iff || type == KW_tiff) {
			mark_unsup(F, u, type == KW_iff ? "iff" : "tiff", l);
			return NULL;
		}
	}
	struct compile_image_req q;
	memset(&q, 0, sizeof q);
	q.gamma_correct = gamma_correct;
	q.pot = type == KW_pot;
	for (;;) {
		struct tv g = peek(F);
		if (tkw(g) == KW_gamma) {
			next(F);
			q.gamma_given = true;
			if (accept_kw(F, KW_srgb)) {
				q.gamma = 0;
			} else {
				struct src_loc gl = tloc(peek(F).t);
				q.gamma = parse_float(F);
				if (!(q.gamma > 0))
					fail_at(F, gl, "gamma value must be positive");
			}
		} else if (tkw(g) == KW_premultiplied) {
			mark_unsup(F, u, "premultiplied", tloc(g.t));
			return NULL;
		} else {
			break;
		}
	}
	if (F->lang.gamma_given)
		q.mode = F->ev.version < 370 ? CGAMMA_36 : CGAMMA_37;
	else
		q.mode = F->lang.version_given && F->ev.version >= 370 ? CGAMMA_37 : CGAMMA_NONE;
	q.working_gamma = F->lang.gamma_given && F->scene->assumed_gamma > 0 ? F->scene->assumed_gamma : 1.0;
	q.path = locate(F, name->s, type, l);
	add_dep(F, q.path);
	if (!F->opts->load_image)
		fail_at(F, l, "image file '%s': no image reader in this build", name->s);
	struct image_data d;
	char err[512];
	if (!F->opts->load_image(&q, &d, err, sizeof err))
		fail_at(F, l, "%s", err);
	return keep(F, &d);
}

/* a palette image's palette as r g b filter transmit, alpha as transmit */
static float *palette5(struct front *F, const struct image_data *d)
{
	float *p = sa(F, 256 * 5 * sizeof(float));
	for (int i = 0; i < 256; i++) {
		const float *e = d->pal + 4 * i;
		p[5 * i] = e[0];
		p[5 * i + 1] = e[1];
		p[5 * i + 2] = e[2];
		p[5 * i + 3] = 0;
		p[5 * i + 4] = 1 - e[3];
	}
	return p;
}

static struct image_map *map_new(struct front *F, const struct image_data *d)
{
	struct image_map *m = sa(F, sizeof *m);
	memset(m, 0, sizeof *m);
	m->img = d;
	m->use = IMG_USE_COLOUR;
	m->width = d->width;
	m->height = d->height;
	if (d->index)
		m->pal5 = palette5(F, d);
	return m;
}

/* filter / transmit: "all V" or "N, V" (a palette entry) */
static void parse_ft(struct front *F, struct image_map *m, bool filter, struct src_loc l)
{
	float *pal = (float *)m->pal5;
	int ch = filter ? 3 : 4;
	if (accept_kw(F, KW_all)) {
		double v = parse_float(F);
		if (filter)
			m->all_filter = v;
		else
			m->all_transmit = v;
		for (int i = 0; pal && i < 256; i++)
			pal[5 * i + ch] = (float)v;
		/* a palette image takes them in its palette instead */
		if (pal) {
			m->all_filter = 0;
			m->all_transmit = 0;
		}
		return;
	}
	int reg = (int)(parse_float(F) + 0.01);
	if (!pal)
		fail_at(F, l, "cannot use '%s' with a non color-mapped image", filter ? "filter" : "transmit");
	if (reg < 0 || reg >= m->img->npal)
		fail_at(F, l, "%s color register value out of range", filter ? "filter" : "transmit");
	optional_comma(F);
	pal[5 * reg + ch] = (float)parse_float(F);
}

static void parse_repeat_offset(struct front *F, struct image_map *m, int kw, struct src_loc l)
{
	vec3 v = parse_vector(F);
	if (kw == KW_repeat) {
		if (v.x <= 0 || v.y <= 0)
			fail_at(F, l, "zero or negative image repeat vector");
		m->width = m->img->width * v.x;
		m->height = m->img->height * v.y;
	} else {
		m->off_u = v.x * -(double)m->img->width;
		m->off_v = v.y * -(double)m->img->height;
	}
}

/* The attributes of one use, through its '}'.  what: "image_map",
 * "bump_map", "image_pattern"; amount: bump_map's bump_size. */
static void parse_attrs(struct front *F, struct image_map *m, const char *what, double *amount)
{
	bool pigment = strcmp(what, "image_map") == 0;
	for (;;) {
		struct tv t = next(F);
		struct src_loc l = tloc(t.t);
		int kw = tkw(t);
		if (tpunct(t, '}'))
			return;
		if (kw == KW_once) {
			m->once = true;
		} else if (kw == KW_interpolate) {
			m->interpolate = (int)dclamp(parse_float(F), -1, 1000); /* no int overflow */
			if (pigment && m->interpolate != 2 && m->interpolate != 3 && m->interpolate != 4)
				fail_at(F, l, "invalid interpolate value (2, 3 or 4)");
		} else if (kw == KW_map_type) {
			m->map_type = (int)dclamp(parse_float(F), -1, 1000);
			if (m->map_type != 0 && m->map_type != 1 && m->map_type != 2 && m->map_type != 5) {
				if (pigment)
					fail_at(F, l, "invalid map_type value (0, 1, 2 or 5)");
				m->map_type = 0; /* POV-Ray maps the others as planar */
			}
		} else if (kw == KW_use_color || kw == KW_use_colour) {
			m->use = IMG_USE_COLOUR;
		} else if (kw == KW_use_index) {
			m->use = IMG_USE_INDEX;
		} else if (kw == KW_use_alpha && !strcmp(what, "image_pattern")) {
			m->use = IMG_USE_ALPHA;
		} else if (kw == KW_repeat || kw == KW_offset) {
			parse_repeat_offset(F, m, kw, l);
		} else if (pigment && (kw == KW_filter || kw == KW_transmit || kw == KW_alpha)) {
			if (kw == KW_alpha)
				warn_at(F, l, "keyword 'alpha' is discontinued: use 'filter'");
			parse_ft(F, m, kw != KW_transmit, l);
		} else if (amount && kw == KW_bump_size) {
			*amount = parse_float(F);
		} else {
			fail_expected(F, t, pigment ? "an image_map attribute or '}'" : "an attribute or '}'");
		}
	}
}

bool parse_image_map(struct front *F, struct pigment *p, const struct unsup **u)
{
	struct pat_params *pp;
	expect(F, '{', "after 'image_map'");
	const struct image_data *d = parse_image_file(F, true, u);
	if (!d) {
		skip_to(F, '}');
		return false;
	}
	struct image_map *m = map_new(F, d);
	parse_attrs(F, m, "image_map", NULL);
	pp = sa(F, sizeof *pp);
	memset(pp, 0, sizeof *pp);
	pp->image = m;
	p->pp = pp;
	p->kind = PAT_IMAGE;
	p->map = NULL;
	p->frequency = 1;
	return true;
}

bool parse_image_pattern(struct front *F, struct pigment *p, const struct unsup **u)
{
	struct pat_params *pp;
	expect(F, '{', "after 'image_pattern'");
	const struct image_data *d = parse_image_file(F, false, u);
	if (!d) {
		skip_to(F, '}');
		return false;
	}
	struct image_map *m = map_new(F, d);
	parse_attrs(F, m, "image_pattern", NULL);
	pp = sa(F, sizeof *pp);
	memset(pp, 0, sizeof *pp);
	pp->image = m;
	p->pp = pp;
	p->kind = PAT_IMAGE_PATTERN;
	p->map = NULL;
	p->frequency = 1;
	return true;
}

bool parse_bump_map(struct front *F, struct normal *n, const struct unsup **u)
{
	struct pat_params *pp;
	expect(F, '{', "after 'bump_map'");
	const struct image_data *d = parse_image_file(F, false, u);
	if (!d) {
		skip_to(F, '}');
		return false;
	}
	struct image_map *m = map_new(F, d);
	parse_attrs(F, m, "bump_map", &n->amount);
	pp = sa(F, sizeof *pp);
	memset(pp, 0, sizeof *pp);
	pp->image = m;
	n->pat.pp = pp;
	n->kind = NRM_BUMP_MAP;
	return true;
}

/* material_map { [TYPE] "file" [once] [interpolate N] [map_type N]
 * [repeat] [offset] texture { } ... } after the keyword: t's pattern and
 * its entries, entry i the i-th texture */
bool parse_material_map(struct front *F, struct texture *t, const struct unsup **u)
{
	struct texture_map_entry e[256];
	size_t n = 0;
	struct src_loc l = tloc(peek(F).t);
	expect(F, '{', "after 'material_map'");
	const struct image_data *d = parse_image_file(F, false, u);
	if (!d) {
		skip_to(F, '}');
		return false;
	}
	struct image_map *m = map_new(F, d);
	m->use = IMG_USE_INDEX;
	for (;;) {
		struct tv tk = next(F);
		struct src_loc kl = tloc(tk.t);
		int kw = tkw(tk);
		if (kw == KW_once) {
			m->once = true;
		} else if (kw == KW_interpolate) {
			m->interpolate = (int)dclamp(parse_float(F), -1, 1000); /* no int overflow */
		} else if (kw == KW_map_type) {
			m->map_type = (int)dclamp(parse_float(F), -1, 1000);
			if (m->map_type != 1 && m->map_type != 2 && m->map_type != 5)
				m->map_type = 0;
		} else if (kw == KW_repeat || kw == KW_offset) {
			parse_repeat_offset(F, m, kw, kl);
		} else if (kw == KW_texture) {
			if (n == 256)
				fail_at(F, kl, "more than 256 textures in material_map");
			expect(F, '{', "after 'texture'");
			e[n].value = (double)n;
			e[n].tex = parse_texture_body(F, u, kl);
			n++;
		} else if (tpunct(tk, '}')) {
			break;
		} else {
			fail_expected(F, tk, n ? "'texture' or '}'" : "a material_map attribute or 'texture'");
		}
	}
	if (n == 0)
		fail_at(F, l, "a material_map needs at least one texture");
	struct pat_params *pp = sa(F, sizeof *pp);
	memset(pp, 0, sizeof *pp);
	pp->image = m;
	t->pattern->pp = pp;
	t->pattern->kind = PAT_MATERIAL;
	t->pattern->frequency = 0;
	t->map = sa(F, n * sizeof *t->map);
	memcpy(t->map, e, n * sizeof *e);
	t->nmap = n;
	return true;
}
