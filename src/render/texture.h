/* texture.h - patterned textures (texture_map, the texture lists of checker
 * and hexagon, tiles, average): the plain textures one blends at a point,
 * each with its weight.  POV-Ray lights every entry on its own (its
 * pigment, normal and finish, its reflection and refraction) and weights
 * the results, so a patterned texture is the weighted sum of the plain
 * textures below it; render/trace_shade.c shades each. */
#ifndef STRAHL_RENDER_TEXTURE_H
#define STRAHL_RENDER_TEXTURE_H

#include "lower/rform.h"
#include "render/pattern.h"

/* The shading of one plain texture is inlined where a plain texture is
 * shaded, and the patterned path kept out of line: a scene without
 * patterned textures runs the code it ran before, plus one test. */
#if defined(__GNUC__)
#define TEX_PLAIN_INLINE __attribute__((always_inline)) inline
#define TEX_COLD __attribute__((noinline, cold))
#else
#define TEX_PLAIN_INLINE inline
#define TEX_COLD
#endif

/* the most plain textures one point blends (two per blending level;
 * average maps add their entries); further ones are left out */
#define TEX_MAX_LEAVES 32

struct tex_leaf {
	const struct rtex *tx; /* plain: tx->pat == NULL */
	double w;
	vec3 Q;                /* where its pigments and normals are evaluated */
};

/* the plain textures tx blends at the centred-world point P, with non-zero
 * weights summing to 1 (a plain tx is its own only leaf), and the point
 * each sees: P, moved by the turbulence of the patterns above it; x is the
 * hit, for the patterns of the hit (render/pattern.h) */
size_t tex_leaves(const struct rtex *tx, vec3 P, const struct pat_isect *x, struct tex_leaf out[TEX_MAX_LEAVES]);

#endif
