/* fnintern_int.h - the internal functions fnintern2.c computes, for the
 * table of fnintern.c: p[0..2] are x, y, z, p[3..] the extra parameters. */
#ifndef STRAHL_MATH_FNINTERN_INT_H
#define STRAHL_MATH_FNINTERN_INT_H

#include "math/fnvm.h"

double fi_algbr_cyl1(const double *p, const struct fn_ctx *cx);
double fi_algbr_cyl2(const double *p, const struct fn_ctx *cx);
double fi_algbr_cyl3(const double *p, const struct fn_ctx *cx);
double fi_algbr_cyl4(const double *p, const struct fn_ctx *cx);
double fi_bicorn(const double *p, const struct fn_ctx *cx);
double fi_bifolia(const double *p, const struct fn_ctx *cx);
double fi_blob2(const double *p, const struct fn_ctx *cx);
double fi_boy_surface(const double *p, const struct fn_ctx *cx);
double fi_comma(const double *p, const struct fn_ctx *cx);
double fi_cross_ellipsoids(const double *p, const struct fn_ctx *cx);
double fi_crossed_trough(const double *p, const struct fn_ctx *cx);
double fi_cubic_saddle(const double *p, const struct fn_ctx *cx);
double fi_cushion(const double *p, const struct fn_ctx *cx);
double fi_odd(const double *p, const struct fn_ctx *cx);
double fi_devils_curve(const double *p, const struct fn_ctx *cx);
double fi_devils_curve_2d(const double *p, const struct fn_ctx *cx);
double fi_dupin_cyclid(const double *p, const struct fn_ctx *cx);
double fi_enneper(const double *p, const struct fn_ctx *cx);
double fi_flange_cover(const double *p, const struct fn_ctx *cx);
double fi_folium_surface(const double *p, const struct fn_ctx *cx);
double fi_folium_surface_2d(const double *p, const struct fn_ctx *cx);
double fi_helical_torus(const double *p, const struct fn_ctx *cx);
double fi_helix2(const double *p, const struct fn_ctx *cx);
double fi_hex_x(const double *p, const struct fn_ctx *cx);
double fi_hex_y(const double *p, const struct fn_ctx *cx);
double fi_hunt_surface(const double *p, const struct fn_ctx *cx);
double fi_hyperbolic_torus(const double *p, const struct fn_ctx *cx);
double fi_isect_ellipsoids(const double *p, const struct fn_ctx *cx);
double fi_kampyle_of_eudoxus(const double *p, const struct fn_ctx *cx);
double fi_kampyle_of_eudoxus_2d(const double *p, const struct fn_ctx *cx);
double fi_klein_bottle(const double *p, const struct fn_ctx *cx);
double fi_kummer_surface_v1(const double *p, const struct fn_ctx *cx);
double fi_kummer_surface_v2(const double *p, const struct fn_ctx *cx);
double fi_lemniscate_of_gerono(const double *p, const struct fn_ctx *cx);
double fi_lemniscate_of_gerono_2d(const double *p, const struct fn_ctx *cx);
double fi_mesh1(const double *p, const struct fn_ctx *cx);
double fi_nodal_cubic(const double *p, const struct fn_ctx *cx);
double fi_ovals_of_cassini(const double *p, const struct fn_ctx *cx);
double fi_parabolic_torus(const double *p, const struct fn_ctx *cx);
double fi_piriform(const double *p, const struct fn_ctx *cx);
double fi_piriform_2d(const double *p, const struct fn_ctx *cx);
double fi_poly4(const double *p, const struct fn_ctx *cx);
double fi_polytubes(const double *p, const struct fn_ctx *cx);
double fi_quantum(const double *p, const struct fn_ctx *cx);
double fi_quartic_saddle(const double *p, const struct fn_ctx *cx);
double fi_quartic_cylinder(const double *p, const struct fn_ctx *cx);
double fi_spikes(const double *p, const struct fn_ctx *cx);
double fi_spikes_2d(const double *p, const struct fn_ctx *cx);
double fi_steiners_roman(const double *p, const struct fn_ctx *cx);
double fi_strophoid(const double *p, const struct fn_ctx *cx);
double fi_strophoid_2d(const double *p, const struct fn_ctx *cx);
double fi_torus_gumdrop(const double *p, const struct fn_ctx *cx);
double fi_umbrella(const double *p, const struct fn_ctx *cx);
double fi_witch_of_agnesi_2d(const double *p, const struct fn_ctx *cx);

#endif
