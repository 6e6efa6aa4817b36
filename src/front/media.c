/* media.c - participating media as POV-Ray 3.7 reads them: media { } in
 * interiors and in the scene (the atmosphere), density { } patterns (the
 * pigment grammar with density_map for pigment_map), and the transforms of
 * an object that move its media's densities. */

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "front/parse_int.h"

/* POV-Ray 3.7's media defaults; from language version 3.5 on, method 3
 * with one interval of 10 samples */
static struct scene_media media_default(int version)
{
	struct scene_media m;
	memset(&m, 0, sizeof m);
	m.type = 1;
	m.intervals = 10;
	m.min_samples = m.max_samples = 1;
	m.method = 1;
	if (version >= 350) {
		m.intervals = 1;
		m.min_samples = m.max_samples = 10;
		m.method = 3;
	}
	m.sc_ext = 1.0;
	m.ratio = 0.9;
	m.confidence = 0.9;
	m.variance = 1.0 / 128.0;
	m.aa_threshold = 0.1;
	m.aa_level = 3;
	return m;
}

/* ---- densities ------------------------------------------------------------- */

/* density { [DENSITY_ID] [PATTERN] modifiers } after its '{': a pigment
 * whose map may be a density_map (of densities); its base is POV-Ray's
 * new pigment, black */
struct pigment *parse_density_body(struct front *F, struct src_loc l, const struct unsup **u)
{
	struct pigment base;
	memset(&base, 0, sizeof base);
	base.kind = PAT_SOLID;
	base.frequency = 1;
	bool saved = F->it.density;
	F->it.density = true;
	struct pigment *p = parse_pigment_body(F, &base, u, l);
	F->it.density = saved;
	return p;
}

/* ---- media ------------------------------------------------------------------ */

static struct scene_media *media_xform(struct front *F, const struct scene_media *m, const struct xform *x)
{
	struct scene_media *n = sa(F, sizeof *n);
	*n = *m;
	if (m->ndens) {
		n->dens = sa(F, m->ndens * sizeof *n->dens);
		for (size_t i = 0; i < m->ndens; i++)
			n->dens[i] = pig_xform(F, m->dens[i], x);
	}
	return n;
}

static void media_add_density(struct front *F, struct scene_media *m, struct pigment *p)
{
	struct pigment **d = sa(F, (m->ndens + 1) * sizeof *d);
	if (m->ndens)
		memcpy(d, m->dens, m->ndens * sizeof *d);
	d[m->ndens++] = p;
	m->dens = d;
}

/* scattering { TYPE, COLOUR [eccentricity E] [extinction X] } after its '{' */
static void parse_scattering(struct front *F, struct scene_media *m, struct src_loc l)
{
	double type = parse_float(F);
	if (type < 1 || type >= 6) {
		warn_at(F, l, "unknown scattering type %g: treated as isotropic", type);
		m->type = 1;
	} else {
		m->type = (int)type;
	}
	optional_comma(F);
	m->scattering = parse_colour(F, false);
	for (;;) {
		struct tv t = next(F);
		if (tpunct(t, '}'))
			return;
		if (tkw(t) == KW_eccentricity) {
			if (m->type != 5)
				fail_at(F, tloc(t.t), "'eccentricity' needs scattering type 5 (Henyey-Greenstein)");
			m->eccentricity = parse_float(F);
		} else if (tkw(t) == KW_extinction) {
			m->sc_ext = parse_float(F);
		} else {
			fail_expected(F, t, "'eccentricity', 'extinction' or '}' in 'scattering'");
		}
	}
}

/* strahl's limits: a ray keeps its intervals in memory, and method 3's
 * refinement recurses aa_level deep */
#define MEDIA_MAX_COUNT 100000
#define MEDIA_MAX_AA_LEVEL 30

static int media_int(struct front *F, struct tv t, int least, const char *what)
{
	double v = parse_float(F);
	int most = tkw(t) == KW_aa_level ? MEDIA_MAX_AA_LEVEL : MEDIA_MAX_COUNT;
	if (!(v >= least))
		fail_at(F, tloc(t.t), "%s", what);
	if (v > most)
		fail_at(F, tloc(t.t), "'%s' %g is beyond strahl's limit of %d", tok_text(t), v, most);
	return (int)v;
}

/* one item of a media body; false at its '}' */
static bool media_item(struct front *F, struct scene_media *m, const struct unsup **u)
{
	struct tv t = next(F);
	struct xform x;
	if (tpunct(t, '}'))
		return false;
	switch (tkw(t)) {
	case KW_intervals: m->intervals = media_int(F, t, 1, "at least one interval is needed in media"); break;
	case KW_samples: {
		m->min_samples = media_int(F, t, 1, "at least one sample per interval is needed in media");
		m->max_samples = m->min_samples;
		optional_comma(F);
		if (is_num_start(peek(F)))
			m->max_samples = media_int(F, t, 1, "at least one sample per interval is needed in media");
		if (m->max_samples < m->min_samples)
			fail_at(F, tloc(t.t), "the most samples per interval are fewer than the least");
		break;
	}
	case KW_method: {
		double v = parse_float(F);
		if (v != 1 && v != 2 && v != 3)
			fail_at(F, tloc(t.t), "the media method is 1, 2 or 3");
		m->method = (int)v;
		break;
	}
	case KW_jitter: m->jitter = parse_float(F); break;
	case KW_aa_threshold:
		m->aa_threshold = parse_float(F);
		if (!(m->aa_threshold > 0))
			fail_at(F, tloc(t.t), "aa_threshold in media must be greater than zero");
		break;
	case KW_aa_level: m->aa_level = media_int(F, t, 1, "aa_level in media must be at least one"); break;
	case KW_collect: (void)opt_bool(F); break; /* photons only: strahl has none */
	case KW_absorption: m->absorption = parse_colour(F, false); break;
	case KW_emission: m->emission = parse_colour(F, false); break;
	case KW_scattering:
		expect(F, '{', "after 'scattering'");
		parse_scattering(F, m, tloc(t.t));
		break;
	case KW_confidence:
		m->confidence = parse_float(F);
		if (!(m->confidence >= 0 && m->confidence < 1))
			fail_at(F, tloc(t.t), "the media confidence must be at least 0 and below 1");
		break;
	case KW_variance: m->variance = parse_float(F); break;
	case KW_ratio: m->ratio = parse_float(F); break;
	case KW_density:
		expect(F, '{', "after 'density'");
		media_add_density(F, m, parse_density_body(F, tloc(t.t), u));
		break;
	default:
		if (parse_transform_item(F, t, &x)) {
			for (size_t i = 0; i < m->ndens; i++)
				m->dens[i] = pig_xform(F, m->dens[i], &x);
			break;
		}
		fail_expected(F, t, "a media item or '}'");
	}
	return true;
}

/* media { [MEDIA_ID] items } after its '{' */
struct scene_media *parse_media_body(struct front *F, struct src_loc l, const struct unsup **u)
{
	struct scene_media *m = sa(F, sizeof *m);
	struct tv t = peek(F);
	if (t.val && t.val->k == V_MEDIA) {
		next(F);
		inherit_unsup(u, t.val->unsup);
		*m = *(const struct scene_media *)t.val->p;
		if (m->ndens) {
			struct pigment **d = sa(F, m->ndens * sizeof *d);
			memcpy(d, m->dens, m->ndens * sizeof *d);
			m->dens = d;
		}
	} else {
		*m = media_default(F->ev.version);
	}
	m->loc = l;
	while (media_item(F, m, u))
		;
	return m;
}

static struct media_list *media_list_add(struct front *F, const struct media_list *old,
					 const struct scene_media *m)
{
	struct media_list *n = sa(F, sizeof *n);
	n->n = old ? old->n + 1 : 1;
	n->m = sa(F, n->n * sizeof *n->m);
	if (old && old->n)
		memcpy(n->m, old->m, old->n * sizeof *n->m);
	n->m[n->n - 1] = *m;
	return n;
}

/* interior { ... media { } ... }: after 'media' */
void interior_add_media(struct front *F, struct interior *in, struct tv kw)
{
	expect(F, '{', "after 'media'");
	struct scene_media *m = parse_media_body(F, tloc(kw.t), F->it.u);
	in->media = media_list_add(F, in->media, m);
}

/* media { } in the scene: the atmosphere's */
void item_atmos_media(struct front *F, struct tv kw)
{
	const struct unsup *u = NULL;
	expect(F, '{', "after 'media'");
	struct scene_media *m = parse_media_body(F, tloc(kw.t), &u);
	if (u) {
		error_unsup(F, u, tloc(kw.t));
		return;
	}
	F->scene->media = media_list_add(F, F->scene->media, m);
}

/* the interior moved by x (an object's transform): its media's densities
 * move with it; in itself when it has no media */
struct interior *interior_xform(struct front *F, struct interior *in, const struct xform *x)
{
	if (!in || !in->media)
		return in;
	struct interior *n = sa(F, sizeof *n);
	struct media_list *ml = sa(F, sizeof *ml);
	*n = *in;
	ml->n = in->media->n;
	ml->m = sa(F, ml->n * sizeof *ml->m);
	for (size_t i = 0; i < ml->n; i++)
		ml->m[i] = *media_xform(F, &in->media->m[i], x);
	n->media = ml;
	return n;
}

/* ---- density_file df3 --------------------------------------------------------- */

/* the voxels of a df3 file: a header of three big-endian 16-bit sizes, then
 * 8, 16 or 32 bits a voxel by the file's length (POV-Ray's Read_Density_File) */
static const struct df3_data *df3_read(struct front *F, const char *name, struct src_loc l)
{
	const char *kind = NULL;
	char *path = find_include_kind(F, name, rd_top(F)->file, &kind);
	if (!path && kind)
		fail_at(F, l, "cannot read density file '%s': it is %s, not a regular file", name, kind);
	if (!path)
		fail_at(F, l, "cannot find density file '%s'", name);
	FILE *f = fopen(path, "rb");
	if (!f) {
		const char *why = strerror(errno);
		free(path);
		fail_at(F, l, "cannot open density file '%s': %s", name, why);
	}
	add_dep(F, path);
	free(path);
	unsigned char h[6];
	long len = -1;
	if (fread(h, 1, 6, f) == 6 && fseek(f, 0, SEEK_END) == 0)
		len = ftell(f) - 6;
	size_t sx = (size_t)h[0] << 8 | h[1], sy = (size_t)h[2] << 8 | h[3], sz = (size_t)h[4] << 8 | h[5];
	size_t n = sx * sy * sz;
	int bytes = len < 0 ? 0 : (size_t)len == n * 4 ? 4 : (size_t)len == n * 2 ? 2 : (size_t)len == n ? 1 : 0;
	if (bytes == 0 || fseek(f, 6, SEEK_SET) != 0) {
		fclose(f);
		fail_at(F, l, "density file '%s': its size does not match its %zux%zux%zu voxels of 8, 16 or 32 bits",
			name, sx, sy, sz);
	}
	struct df3_data *d = sa(F, sizeof *d);
	uint32_t *v = sa(F, (n ? n : 1) * sizeof *v);
	unsigned char buf[4096];
	size_t got = 0, i = 0, per = (size_t)bytes;
	while (i < n) {
		size_t want = (n - i) * per < sizeof buf ? (n - i) * per : sizeof buf - sizeof buf % per;
		got = fread(buf, 1, want, f);
		if (got < want) {
			fclose(f);
			fail_at(F, l, "cannot read density file '%s'", name);
		}
		for (size_t k = 0; k < got; k += per, i++) {
			uint32_t x = 0;
			for (size_t b = 0; b < per; b++)
				x = x << 8 | buf[k + b];
			v[i] = x;
		}
	}
	fclose(f);
	char *nm = sa(F, strlen(name) + 1);
	strcpy(nm, name);
	d->name = nm;
	d->sx = sx;
	d->sy = sy;
	d->sz = sz;
	d->bytes = bytes;
	d->v = v;
	return d;
}

static struct pat_params *own_params(struct front *F, struct pigment *p)
{
	struct pat_params *pp = sa(F, sizeof *pp);
	if (p->pp)
		*pp = *p->pp;
	p->pp = pp;
	return pp;
}

/* density_file df3 "name" [interpolate N], after 'density_file' */
void parse_density_file(struct front *F, struct pigment *p, struct tv kw)
{
	struct tv t = next(F);
	if (tkw(t) != KW_df3)
		fail_expected(F, t, "'df3' after 'density_file'");
	struct src_loc l = tloc(peek(F).t);
	struct lstr *s = parse_string(F);
	struct pat_params *pp = own_params(F, p);
	p->kind = PAT_DENSITY_FILE;
	p->map = NULL;
	pp->df3 = df3_read(F, s->s, l);
	pp->df3_interp = 0;
	(void)kw;
	if (accept_kw(F, KW_interpolate))
		parse_density_interpolate(F, p);
}

/* interpolate N of a density_file: 0 none, 1 trilinear, 2 tricubic (POV-Ray
 * takes N modulo 10) */
void parse_density_interpolate(struct front *F, struct pigment *p)
{
	double v = parse_float(F);
	own_params(F, p)->df3_interp = (int)(fabs(v) < 1e9 ? fmod(floor(v), 10.0) : 0);
}
