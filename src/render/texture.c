/* texture.c - patterned textures: which entries of a texture_map blend at
 * a point and with what weights (render/texture.h).  The entries' own
 * transforms already hold the pattern's (front/texture.c), so every
 * entry is evaluated at the same point. */
#include "render/texture.h"

#include "render/noise.h"
#include "render/pigment.h"

/* the point a patterned texture's entries see: P moved by the pattern's
 * turbulence, taken back to the centred world */
static vec3 shifted(const struct rtex_pattern *tp, vec3 P)
{
	const struct rpig *p = tp->pig;
	vec3 q = p->has_xf ? xf_point(p->inv, P) : P;
	struct noise_turb t;
	t.octaves = p->octaves;
	t.omega = p->omega;
	t.lambda = p->lambda;
	vec3 d = noise_dturbulence(q, &t);
	d = v3(d.x * p->turbulence.x, d.y * p->turbulence.y, d.z * p->turbulence.z);
	return v3_add(P, xf_dir(tp->fwd, d));
}

/* the point a warped pattern's entries see: P warped in the pattern's
 * space, taken back to the centred world */
static vec3 warped(const struct rtex_pattern *tp, vec3 P)
{
	return xf_point(tp->fwd, pig_point(tp->pig, P));
}

static size_t leaves(const struct rtex *tx, vec3 P, const struct pat_isect *x, double w, struct tex_leaf *out,
		     size_t n)
{
	if (!tx->pat) {
		if (n < TEX_MAX_LEAVES && w != 0) {
			out[n].tx = tx;
			out[n].w = w;
			out[n].Q = P;
			n++;
		}
		return n;
	}
	const struct rtex_pattern *tp = tx->pat;
	const struct rtmap *m = tp->map;
	size_t k = tp->nmap;
	vec3 E = tp->warp ? warped(tp, P) : tp->shift ? shifted(tp, P) : P;
	if (tp->pig->kind == PAT_AVERAGE) {
		/* the weighted mean; POV-Ray sums the weights in single precision */
		float total = 0;
		for (size_t i = 0; i < k; i++)
			total += (float)m[i].value;
		if (total == 0)
			return n;
		for (size_t i = 0; i < k; i++)
			n = leaves(m[i].tex, E, x, w * (float)m[i].value / total, out, n);
		return n;
	}
	if (tp->pig->kind == PAT_UV) {
		/* uv_mapping: its one texture at the hit's <u, v, 0> */
		vec3 uv = x && x->h ? shape_uv(x) : v3(0, 0, 0);
		return leaves(m[0].tex, uv, x, w, out, n);
	}
	if (tp->pig->kind == PAT_MATERIAL) {
		/* material_map: the image's index picks one entry (POV-Ray's
		 * wrap: only an index past the count wraps) */
		int mi = pig_material(tp->pig, P);
		if ((size_t)mi > k)
			mi %= (int)k;
		return leaves(m[(size_t)mi < k ? (size_t)mi : k - 1].tex, E, x, w, out, n);
	}
	/* POV-Ray's blend map search: at or past an entry's value that entry
	 * alone, between two entries both, weighted by the distance */
	double v = pig_value_x(tp->pig, P, x);
	if (v >= m[k - 1].value)
		return leaves(m[k - 1].tex, E, x, w, out, n);
	size_t i = 0;
	while (v > m[i].value)
		i++;
	if (i == 0 || v == m[i].value)
		return leaves(m[i].tex, E, x, w, out, n);
	double pw = (m[i].value - v) / (m[i].value - m[i - 1].value);
	n = leaves(m[i].tex, E, x, w * (1 - pw), out, n);
	return leaves(m[i - 1].tex, E, x, w * pw, out, n);
}

size_t tex_leaves(const struct rtex *tx, vec3 P, const struct pat_isect *x, struct tex_leaf out[TEX_MAX_LEAVES])
{
	return leaves(tx, P, x, 1, out, 0);
}
