/* trace_atmos.c - what a ray meets on its way: the sky_sphere and the
 * background at its end, rainbows and fog along it (POVRAY_FACTS 7.x). */
#include "render/trace.h"

#include <string.h>

#include "util/lcg.h"

#include "render/media.h"
#include "render/noise.h"
#include "render/pigment.h"

/* ---- background ------------------------------------------------------------ */

/* The sky_sphere's layers at direction rd (POVRAY_FACTS 7.1), the last
 * pigment first: col accumulates emitted light, fil the filter that the
 * layers above leave for what lies behind them. */
static void sky_layers(const struct tctx *c, vec3 rd, double col[3], double fil[3])
{
	const struct rform *rf = c->rf;
	vec3 p = rf->sky_has_xf ? xf_point(rf->sky_inv, rd) : rd;
	const struct colour em = rf->sky_emission;
	for (size_t i = rf->nsky; i-- > 0;) {
		struct colour k = pig_eval(rf->sky[i], p);
		double op = 1 - k.f - k.t;
		col[0] += k.r * op * fil[0] * em.r;
		col[1] += k.g * op * fil[1] * em.g;
		col[2] += k.b * op * fil[2] * em.b;
		fil[0] *= k.r * k.f + k.t;
		fil[1] *= k.g * k.f + k.t;
		fil[2] *= k.b * k.f + k.t;
	}
}

/* The colour of a ray that hits nothing: sky_sphere, then background. */
struct col5 trace_sky(const struct tctx *c, vec3 rd, enum ray_type type)
{
	const struct rform *rf = c->rf;
	struct colour bg = rf->background;
	struct col5 r = { 0, 0, 0, 0, 0 };
	if (rf->version >= 370) {
		double col[3] = { 0, 0, 0 }, fil[3] = { 1, 1, 1 };
		if (rf->nsky)
			sky_layers(c, rd, col, fil);
		if (!c->alpha) {
			/* the parser premultiplied nothing: the background's rgb is
			 * scaled by (1 - t) and it is opaque */
			r.r = col[0] + bg.r * (1 - bg.t) * fil[0];
			r.g = col[1] + bg.g * (1 - bg.t) * fil[1];
			r.b = col[2] + bg.b * (1 - bg.t) * fil[2];
		} else if (type == RT_REFLECT && !rf->nsky) {
			r.r = bg.r;
			r.g = bg.g;
			r.b = bg.b;
		} else {
			double op = 1 - bg.f - bg.t;
			r.r = col[0] + bg.r * op * fil[0];
			r.g = col[1] + bg.g * op * fil[1];
			r.b = col[2] + bg.b * op * fil[2];
			fil[0] *= bg.r * bg.f + bg.t;
			fil[1] *= bg.g * bg.f + bg.t;
			fil[2] *= bg.b * bg.f + bg.t;
			r.t = fmin(1.0, fabs(grey(fil[0], fil[1], fil[2])));
		}
	} else {
		if (c->alpha && type != RT_REFLECT) {
			r.t = 1;
			return r;
		}
		r.r = bg.r;
		r.g = bg.g;
		r.b = bg.b;
		if (rf->nsky) {
			/* POV-Ray 3.6's compositing */
			const struct colour em = rf->sky_emission;
			vec3 p = rf->sky_has_xf ? xf_point(rf->sky_inv, rd) : rd;
			double col[3] = { 0, 0, 0 }, fc[5] = { 1, 1, 1, 1, 1 }, trans = 1;
			for (size_t i = rf->nsky; i-- > 0;) {
				struct colour k = pig_eval(rf->sky[i], p);
				double att = trans * (1 - k.f - k.t);
				col[0] += k.r * att;
				col[1] += k.g * att;
				col[2] += k.b * att;
				fc[0] *= k.r;
				fc[1] *= k.g;
				fc[2] *= k.b;
				fc[3] *= k.f;
				fc[4] *= k.t;
				trans = fabs(fc[3]) + fabs(fc[4]);
			}
			r.r = col[0] * em.r + r.r * (fc[0] * fc[3] + fc[4]);
			r.g = col[1] * em.g + r.g * (fc[1] * fc[3] + fc[4]);
			r.b = col[2] * em.b + r.b * (fc[2] * fc[3] + fc[4]);
		}
	}
	return r;
}

/* ---- fog --------------------------------------------------------------------- */

/* POV-Ray's fog turbulence: the fog's width shrinks by the turbulence
 * at the segment's middle pm (world), less so the longer the segment. */
static double fog_turb_width(const struct rfog *f, vec3 pm, double width)
{
	struct noise_turb nt;
	nt.octaves = f->octaves;
	nt.omega = f->omega;
	nt.lambda = f->lambda;
	vec3 p = v3_mul(pm, f->turbulence);
	double k = exp(-width / f->distance);
	double tv = noise_turbulence(p, &nt, f->noise_gen) * f->turb_depth;
	return width * (1.0 - k * fmin(1.0, tv));
}

/* Transmittance of one fog along the segment (origin ro centred, unit
 * rd, length width) (POV-Ray 3.7 constant and ground fog). */
static double fog_att(const struct tctx *c, const struct rfog *f, vec3 ro, vec3 rd, double width)
{
	vec3 p1 = v3_add(ro, c->rf->origin);
	if (f->type == FOG_GROUND) {
		vec3 p2 = v3_madd(p1, rd, width);
		double y1 = v3_dot(p1, f->up), y2 = v3_dot(p2, f->up);
		double s = (y1 - f->offset) / f->alt, e = (y2 - f->offset) / f->alt, dens;
		/* the density 1/(1+h^2) above the offset, 1 below, averaged over
		 * the segment through its integral atan(h) */
		if (s <= 0) {
			dens = e <= 0 ? 1.0 : (atan(e) - s) / (e - s);
		} else if (e <= 0) {
			dens = (atan(s) - e) / (s - e);
		} else {
			double d = s - e;
			/* relative: the difference quotient loses all digits when the
			 * heights agree to the last few bits */
			if (fabs(d) > 1e-8 * fmax(1.0, fmax(fabs(s), fabs(e))))
				dens = (atan(s) - atan(e)) / d;
			else
				dens = 1.0 / (s * s + 1.0);
		}
		if (f->has_turb)
			width = fog_turb_width(f, v3_scale(v3_add(p1, p2), 0.5), width);
		return exp(-width * dens / f->distance);
	}
	if (f->has_turb)
		width = fog_turb_width(f, v3_madd(p1, rd, width / 2), width);
	return exp(-width / f->distance);
}

/* The fogs between the ray's origin and depth: their transmittance sa
 * (rgb) and, when sc_ is given, the colour they add (POV-Ray's
 * ComputeFog). */
static void fog_sum(const struct tctx *c, vec3 ro, vec3 rd, double depth, double sa[3], double *sc_)
{
	const struct rform *rf = c->rf;
	sa[0] = sa[1] = sa[2] = 1;
	if (sc_)
		sc_[0] = sc_[1] = sc_[2] = 0;
	for (size_t i = 0; i < rf->nfogs; i++) {
		const struct rfog *f = &rf->fogs[i];
		if (f->distance == 0 || !isfinite(f->distance))
			continue; /* distance 0: no fog (any other is a length) */
		double att = fog_att(c, f, ro, rd, depth);
		const struct colour k = f->colour;
		if (att < k.t)
			att = k.t;
		sa[0] *= att * ((1 - k.f) + k.f * k.r);
		sa[1] *= att * ((1 - k.f) + k.f * k.g);
		sa[2] *= att * ((1 - k.f) + k.f * k.b);
		if (sc_) {
			sc_[0] += (1 - att) * k.r;
			sc_[1] += (1 - att) * k.g;
			sc_[2] += (1 - att) * k.b;
		}
	}
}

/* The fogs' transmittance (rgb) between the ray's origin and depth. */
static void fog_transmit(const struct tctx *c, vec3 ro, vec3 rd, double depth, double sa[3])
{
	fog_sum(c, ro, rd, depth, sa, NULL);
}

/* The fogs' transmittance on the way from P to a light at distance dist
 * along L: only the stretches outside non-hollow objects count (POV-Ray
 * applies fog to hollow light rays only).  The crossings are walked with
 * shadow-ray intersections; an opaque crossing has already blacked the
 * light out, so only transparent objects are walked through. */
void trace_fog_light_path(struct tctx *c, vec3 P, vec3 L, double dist, double a[3])
{
	struct containers ct;
	vec3 o = P;
	double left = dist;
	trace_containers_at(c->rf, P, &ct);
	a[0] = a[1] = a[2] = 1;
	for (int k = 0; k < MAX_SHADOW_CROSSINGS && left > 0; k++) {
		struct hit h;
		bool hit = trace_intersect(c, o, L, 0, left, RT_SHADOW, &h);
		double seg = hit ? h.t : left, s[3];
		bool hollow = true;
		for (int i = 0; i < ct.n; i++)
			hollow = hollow && ct.hollow[i];
		if (hollow) {
			fog_transmit(c, o, L, seg, s);
			a[0] *= s[0];
			a[1] *= s[1];
			a[2] *= s[2];
		}
		if (!hit)
			return;
		int idx = cont_find(&ct, h.obj->ikey);
		if (idx >= 0) {
			for (int i = idx; i + 1 < ct.n; i++) {
				ct.key[i] = ct.key[i + 1];
				ct.ior[i] = ct.ior[i + 1];
				ct.hollow[i] = ct.hollow[i + 1];
			}
			ct.n--;
		} else if (ct.n < TRACE_MAX_CONT) {
			ct.key[ct.n] = h.obj->ikey;
			ct.ior[ct.n] = h.obj->interior->ior;
			ct.hollow[ct.n] = (h.obj->flags & OBJ_HOLLOW) != 0;
			ct.n++;
		}
		vec3 Q = v3_madd(o, L, h.t), ns, ng;
		shape_normals(&h, Q, &ns, &ng);
		vec3 target = v3_madd(P, L, dist);
		o = trace_offset(Q, ng, L, h.obj->mag, o, h.t, L);
		left = v3_dot(v3_sub(target, o), L);
	}
}

/* Fog between the ray's origin and depth (POV-Ray's ComputeFog). */
void trace_apply_fog(const struct tctx *c, vec3 ro, vec3 rd, double depth, struct col5 *col)
{
	double sa[3], sc_[3];
	fog_sum(c, ro, rd, depth, sa, sc_);
	col->r = sc_[0] + sa[0] * col->r;
	col->g = sc_[1] + sa[1] * col->g;
	col->b = sc_[2] + sa[2] * col->b;
	col->t *= grey(sa[0], sa[1], sa[2]);
}


/* ---- media --------------------------------------------------------------------- */

void trace_apply_media(struct tctx *c, vec3 ro, vec3 rd, double depth, const struct containers *cont,
		       struct col5 *col)
{
	if (cont)
		media_interior(c, ro, rd, depth, cont, col);
	else
		media_atmos(c, ro, rd, depth, col);
}

/* ---- rainbows ------------------------------------------------------------------ */

/* jitter's draw in -1..1: POV-Ray draws from a random generator; strahl
 * from the ray's direction, so that a picture does not depend on threads */
static double rainbow_draw(vec3 rd)
{
	uint64_t b[3];
	memcpy(&b[0], &rd.x, 8);
	memcpy(&b[1], &rd.y, 8);
	memcpy(&b[2], &rd.z, 8);
	uint32_t s = (uint32_t)(b[0] ^ b[0] >> 32) ^ (uint32_t)(b[1] ^ b[1] >> 29) * 2654435761u ^
		     (uint32_t)(b[2] ^ b[2] >> 27) * 40503u;
	lcg_step(&s);
	return 2.0 * ((double)lcg_step(&s) / 4294967296.0) - 1.0;
}

/* The rainbows over col, the colour a ray brought back from depth (POV-Ray's
 * ComputeRainbow): each rainbow whose arc and band the direction is in adds
 * its colour map's colour, faded by distance and falloff; the colours of
 * all that apply are averaged. */
void trace_apply_rainbows(const struct tctx *c, vec3 rd, double depth, struct col5 *col)
{
	const struct rform *rf = c->rf;
	double ct[3] = { 0, 0, 0 }, cf = 1, ctr = 1;
	int n = 0;
	vec3 d = v3_norm(rd);
	for (size_t i = 0; i < rf->nrainbows; i++) {
		const struct rrainbow *rb = &rf->rainbows[i];
		double x = v3_dot(d, rb->right), y = v3_dot(d, rb->up);
		double l = x * x + y * y;
		if (l > 0)
			y /= sqrt(l);
		double angle = fabs(acos(fmax(-1.0, fmin(1.0, y))));
		if (angle > rb->arc_angle)
			continue;
		double dot1 = v3_dot(d, rb->antisolar);
		if (dot1 < 0)
			continue;
		double index = (acos(fmin(1.0, dot1)) - rb->angle) / rb->width;
		if (rb->jitter > 0)
			index += rainbow_draw(d) * rb->jitter;
		if (index < 0 || index > 1.0 - 1e-10)
			continue;
		struct colour cr = pig_eval(rb->pig, v3(index, 0, 0));
		double fade = 0;
		if (rb->falloff_width > 0 && angle > rb->falloff_angle) {
			fade = (angle - rb->falloff_angle) / rb->falloff_width;
			fade = (3.0 - 2.0 * fade) * fade * fade;
		}
		double k = exp(-depth / rb->distance);
		k = fmax(k, fade * (1.0 - cr.t) + cr.t);
		double ki = 1.0 - k, f = cr.f * ki;
		ct[0] += k * col->r * ((1.0 - f) + f * cr.r) + ki * cr.r;
		ct[1] += k * col->g * ((1.0 - f) + f * cr.g) + ki * cr.g;
		ct[2] += k * col->b * ((1.0 - f) + f * cr.b) + ki * cr.b;
		cf *= k * cr.f;
		ctr *= k * cr.t;
		n++;
	}
	if (n > 0) {
		col->r = ct[0] / n;
		col->g = ct[1] / n;
		col->b = ct[2] / n;
		col->f *= cf;
		col->t *= ctr;
	}
}
