/* lower_media.c - participating media for the tracer (render/media.h):
 * each media { } of an interior or of the atmosphere becomes a struct rmedia
 * with its extinction, its densities lowered as pigments and the variance
 * limits of its sampling (POV-Ray 3.7's Media::PostProcess). */

#include <math.h>
#include <string.h>

#include "lower/lower_internal.h"
#include "lower/lower_media.h"

/* ---- the chi-square quantile of the variance limits -------------------- */

/* the regularized upper incomplete gamma function Q(a, x), x >= 0, a > 0:
 * the series below a + 1, Lentz's continued fraction above */
static double gamma_q(double a, double x)
{
	if (x <= 0)
		return 1.0;
	double lg = a * log(x) - x - lgamma(a);
	if (x < a + 1) {
		double sum = 1.0 / a, term = sum;
		for (int n = 1; n < 1000; n++) {
			term *= x / (a + n);
			sum += term;
			if (fabs(term) < fabs(sum) * 1e-16)
				break;
		}
		return 1.0 - sum * exp(lg);
	}
	double b = x + 1 - a, c = 1e300, d = 1 / b, h = d;
	for (int i = 1; i < 1000; i++) {
		double an = -i * (i - a);
		b += 2;
		d = an * d + b;
		if (fabs(d) < 1e-300)
			d = 1e-300;
		c = b + an / c;
		if (fabs(c) < 1e-300)
			c = 1e-300;
		d = 1 / d;
		double del = d * c;
		h *= del;
		if (fabs(del - 1) < 1e-16)
			break;
	}
	return exp(lg) * h;
}

/* x with P(chi-square of df degrees > x) = y (the Cephes chdtri POV-Ray
 * calls), by bisection: the tail falls as x grows */
static double chi2_quantile_upper(double df, double y)
{
	double lo = 0, hi = 1;
	while (gamma_q(df / 2, hi / 2) > y && hi < 1e12)
		hi *= 2;
	for (int i = 0; i < 200; i++) {
		double mid = 0.5 * (lo + hi);
		if (gamma_q(df / 2, mid / 2) > y)
			lo = mid;
		else
			hi = mid;
	}
	return 0.5 * (lo + hi);
}

/* ---- media ------------------------------------------------------------------ */

static void rgb3(double out[3], struct colour c)
{
	out[0] = c.r;
	out[1] = c.g;
	out[2] = c.b;
}

static void lower_one(struct lctx *L, const struct scene_media *s, struct rmedia *m)
{
	memset(m, 0, sizeof *m);
	m->type = s->type;
	m->method = s->method;
	m->intervals = s->intervals;
	m->min_samples = s->min_samples;
	m->max_samples = s->max_samples;
	m->aa_level = s->aa_level;
	m->ratio = s->ratio;
	m->aa_threshold = s->aa_threshold;
	m->jitter = s->jitter;
	m->ecc = s->eccentricity;
	rgb3(m->absorb, s->absorption);
	rgb3(m->emit, s->emission);
	rgb3(m->scatter, s->scattering);
	for (int k = 0; k < 3; k++)
		m->ext[k] = m->absorb[k] + s->sc_ext * m->scatter[k];
	m->use_emit = m->emit[0] != 0 || m->emit[1] != 0 || m->emit[2] != 0;
	m->use_scatter = m->scatter[0] != 0 || m->scatter[1] != 0 || m->scatter[2] != 0;
	m->use_ext = m->use_scatter || m->absorb[0] != 0 || m->absorb[1] != 0 || m->absorb[2] != 0;
	m->ndens = s->ndens;
	/* POV-Ray looks at the density it lists first: the last written */
	m->constant = s->ndens == 0 || s->dens[s->ndens - 1]->kind == PAT_SOLID;
	if (s->ndens) {
		const struct rpig **d = lalloc(L, s->ndens * sizeof *d);
		for (size_t i = 0; i < s->ndens; i++) {
			bool opaque = true;
			d[i] = lower_pig(L, s->dens[i], &opaque);
		}
		m->dens = d;
	}
	double *th = lalloc(L, (size_t)m->max_samples * sizeof *th);
	if (m->max_samples > 1) {
		double t = chi2_quantile_upper(m->max_samples - 1, s->confidence);
		t = t > 0 ? s->variance / t : s->variance * 1e-10;
		for (int i = 0; i < m->max_samples; i++)
			th[i] = t * chi2_quantile_upper(i + 1, s->confidence);
	} else {
		th[0] = 0;
	}
	m->threshold = th;
}

static const struct rmedia_list *lower_list(struct lctx *L, const struct media_list *ml)
{
	struct rmedia_list *r = lalloc(L, sizeof *r);
	struct rmedia *m = lalloc(L, ml->n * sizeof *m);
	for (size_t i = 0; i < ml->n; i++)
		lower_one(L, &ml->m[i], &m[i]);
	r->n = ml->n;
	r->m = m;
	L->rf->has_media = true;
	return r;
}

const struct interior *lower_media_interior(struct lctx *L, const struct interior *in)
{
	struct rform *rf = L->rf;
	if (!in || !in->media || !in->media->n)
		return in;
	for (size_t i = 0; i < rf->nmedia_done; i++)
		if (rf->media_from[i] == in)
			return rf->media_to[i];
	struct interior *n = lalloc(L, sizeof *n);
	*n = *in;
	n->rmedia = lower_list(L, in->media);
	/* the interiors done, grown by doubling */
	size_t k = rf->nmedia_done;
	if ((k & (k - 1)) == 0) {
		size_t cap = k ? 2 * k : 1;
		const struct interior **f = lalloc(L, cap * sizeof *f), **t = lalloc(L, cap * sizeof *t);
		if (k) {
			memcpy(f, rf->media_from, k * sizeof *f);
			memcpy(t, rf->media_to, k * sizeof *t);
		}
		rf->media_from = f;
		rf->media_to = t;
	}
	rf->media_from[k] = in;
	rf->media_to[k] = n;
	rf->nmedia_done = k + 1;
	return n;
}

void lower_media_atmos(struct lctx *L, const struct scene *sc)
{
	if (sc->media && sc->media->n)
		L->rf->atmos = lower_list(L, sc->media);
}
