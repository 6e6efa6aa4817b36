/* subsurface.h - POV-Ray 3.7's subsurface light transport (its "SSLT":
 * finish { subsurface { translucency C } } with global_settings
 * subsurface { samples D, S } and mm_per_unit), reimplemented from the
 * model it uses: Jensen et al.'s dipole diffusion approximation (2001).
 *
 * Where a layer's finish has it (and global_settings turns it on, at
 * quality 9 and above, outside radiosity's sample rays), the layer's
 * diffuse term is replaced by the sum of three parts, all in millimetres
 * (a scene unit is mm_per_unit of them):
 *   - the diffuse part: D points on the object's surface, found by rays in
 *     uniformly spread directions from a point one mean free path below the
 *     hit, each lit by the lights (point lights, shadows from the point)
 *     and weighted by the dipole's reflectance at its distance and by the
 *     area it stands for (4 pi r^2 / cos);
 *   - single scattering: S depths along the refracted eye ray per colour
 *     channel, each lit through the surface straight towards the lights;
 *   - the unscattered part: the eye ray refracted through the object and
 *     out again, dimmed by exp(-sigma'_t d).
 * The reduced scattering coefficient is 1 / translucency; the reduced
 * albedo is the one whose uniformly lit half space reflects pigment x
 * diffuse (POV-Ray's table of 100 steps, interpolated).  The 1/pi of the
 * BRDF is left out, as POV-Ray's light intensities imply it.
 *
 * Determinism: every random number is drawn from the hit point's bits,
 * never from thread order: a picture is the same for any thread count. */
#ifndef STRAHL_RENDER_SUBSURFACE_H
#define STRAHL_RENDER_SUBSURFACE_H

#include "render/trace.h"

/* one hit to light by subsurface transport */
struct sss_hit {
	vec3 P, D;      /* the hit, the unit direction of the ray arriving */
	vec3 N;         /* the raw (unperturbed) unit normal, facing the ray */
	vec3 Ng;        /* the geometric normal, facing the ray */
	double ofs;     /* secondary rays' origin offset (trace.h offset_size) */
	double eta;     /* the ratio of the IORs across the surface */
	const struct robj *o;
	int level;      /* the trace level and weight of the ray arriving */
	double weight;
	const struct containers *cont;
};

/* The layer of finish fin (pigment colour pc) at hit h: the light its
 * subsurface transport brings, added to E. */
void sss_shade(struct tctx *c, const struct sss_hit *h, const struct finish *fin, const double pc[3],
	       double E[3]);

/* ---- the model's terms (exported for the unit tests) ---- */

/* POV-Ray 3.7's approximation of the diffuse Fresnel reflectance at the
 * relative IOR eta */
double sss_fdr(double eta);
/* the Fresnel transmittance (unpolarised) of light arriving at cos_phi to
 * the normal of a surface of relative IOR eta; 1 past the critical angle,
 * as in POV-Ray */
double sss_fresnel_t(double cos_phi, double eta);
/* the total diffuse reflectance of a uniformly lit half space of reduced
 * albedo alpha, A = (1 + Fdr) / (1 - Fdr) */
double sss_rd_total(double A, double alpha);
/* the reduced albedo whose half space reflects rd (0..1), for an object of
 * IOR ior: POV-Ray's table (101 entries, single precision) interpolated */
double sss_reduced_albedo(double ior, double rd);
/* the dipole's diffuse reflectance at squared distance r2 (mm^2) for the
 * reduced scattering coefficient sps and the absorption coefficient sa
 * (per mm) */
double sss_dipole(double sps, double sa, double A, double r2);
/* the direction of the unit vector v refracted at the unit normal n (either
 * side) by the ratio eta (n_from / n_to); false on total reflection */
bool sss_refract(vec3 v, vec3 n, double eta, vec3 *out);

#endif
