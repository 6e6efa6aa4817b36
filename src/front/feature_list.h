/* feature_list.h - the POV-Ray features strahl knows of, and whether it
 * models each: the one table that the parser's refusals (unsup.c) and
 * strahl check --features (features.c) both read.  X(keyword, kind,
 * modelled); "not modelled" means strahl refuses the feature (an error
 * when it is used) or reads and ignores it (the picture lacks it).
 * tests/unit/test_features.c compiles a use of every entry and fails when
 * the table and the compiler disagree: whoever models a new feature flips
 * its entry here, and the parser follows.
 *
 * Keywords with several meanings are listed under the one a scene most
 * often means: 'object' the statement (not the pattern), 'cylinder' the
 * shape (not the light or camera), 'cubic' the shape (not the pattern). */
#ifndef STRAHL_FRONT_FEATURE_LIST_H
#define STRAHL_FRONT_FEATURE_LIST_H

/* the kinds, as --features prints them */
#define FEATURE_KINDS(K) \
	K(SHAPE, "shape") K(CSG, "csg") K(OBJECT, "object") K(LIGHT, "light") K(CAMERA, "camera") \
	K(ATMOSPHERE, "atmosphere") K(GLOBAL, "global setting") K(TEXTURE, "texture") \
	K(PATTERN, "pattern") K(PATTERN_MOD, "pattern modifier") K(FINISH, "finish") \
	K(INTERIOR, "interior") K(OBJECT_MOD, "object modifier") K(NORMAL_PATTERN, "normal pattern")

enum feature_kind {
#define FEATURE_KIND_(id, name) FK_##id,
	FEATURE_KINDS(FEATURE_KIND_)
#undef FEATURE_KIND_
	FK_COUNT
};

/* every feature keyword, by its usual meaning */
#define FEATURES(X) \
	/* shapes */ \
	X(sphere, SHAPE, 1) \
	X(box, SHAPE, 1) \
	X(plane, SHAPE, 1) \
	X(cylinder, SHAPE, 1) \
	X(cone, SHAPE, 1) \
	X(disc, SHAPE, 1) \
	X(torus, SHAPE, 1) \
	X(triangle, SHAPE, 1) \
	X(smooth_triangle, SHAPE, 1) \
	X(mesh, SHAPE, 1) \
	X(mesh2, SHAPE, 1) \
	X(polygon, SHAPE, 1) \
	X(isosurface, SHAPE, 1) \
	X(blob, SHAPE, 1) \
	X(lathe, SHAPE, 1) \
	X(sor, SHAPE, 1) \
	X(prism, SHAPE, 1) \
	X(superellipsoid, SHAPE, 1) \
	X(height_field, SHAPE, 1) \
	X(julia_fractal, SHAPE, 1) \
	X(parametric, SHAPE, 1) \
	X(text, SHAPE, 1) \
	X(sphere_sweep, SHAPE, 1) \
	X(bicubic_patch, SHAPE, 1) \
	X(quadric, SHAPE, 1) \
	X(poly, SHAPE, 1) \
	X(cubic, SHAPE, 1) \
	X(quartic, SHAPE, 1) \
	X(ovus, SHAPE, 1) \
	X(polynomial, SHAPE, 1) \
	/* CSG and objects */ \
	X(union, CSG, 1) \
	X(merge, CSG, 1) \
	X(intersection, CSG, 1) \
	X(difference, CSG, 1) \
	X(composite, CSG, 1) \
	X(object, OBJECT, 1) \
	/* lights */ \
	X(light_source, LIGHT, 1) \
	X(spotlight, LIGHT, 1) \
	X(parallel, LIGHT, 1) \
	X(shadowless, LIGHT, 1) \
	X(area_light, LIGHT, 1) \
	X(looks_like, LIGHT, 1) \
	X(projected_through, LIGHT, 1) \
	X(light_group, LIGHT, 1) \
	/* camera */ \
	X(camera, CAMERA, 1) \
	X(perspective, CAMERA, 1) \
	X(orthographic, CAMERA, 1) \
	X(fisheye, CAMERA, 1) \
	X(ultra_wide_angle, CAMERA, 1) \
	X(omnimax, CAMERA, 1) \
	X(panoramic, CAMERA, 1) \
	X(mesh_camera, CAMERA, 1) \
	X(aperture, CAMERA, 1) \
	X(bokeh, CAMERA, 0) \
	/* atmosphere and other scene statements */ \
	X(background, ATMOSPHERE, 1) \
	X(fog, ATMOSPHERE, 1) \
	X(sky_sphere, ATMOSPHERE, 1) \
	X(rainbow, ATMOSPHERE, 1) \
	X(media, ATMOSPHERE, 1) \
	X(global_settings, GLOBAL, 1) \
	/* textures */ \
	X(texture, TEXTURE, 1) \
	X(pigment, TEXTURE, 1) \
	X(finish, TEXTURE, 1) \
	X(normal, TEXTURE, 1) \
	X(material, TEXTURE, 1) \
	X(interior_texture, TEXTURE, 1) \
	X(texture_map, TEXTURE, 1) \
	X(material_map, TEXTURE, 1) \
	X(tiles, TEXTURE, 1) \
	X(normal_map, TEXTURE, 1) \
	X(slope_map, TEXTURE, 1) \
	/* patterns */ \
	X(checker, PATTERN, 1) \
	X(gradient, PATTERN, 1) \
	X(agate, PATTERN, 1) \
	X(bozo, PATTERN, 1) \
	X(granite, PATTERN, 1) \
	X(leopard, PATTERN, 1) \
	X(marble, PATTERN, 1) \
	X(onion, PATTERN, 1) \
	X(spotted, PATTERN, 1) \
	X(wood, PATTERN, 1) \
	X(radial, PATTERN, 1) \
	X(bumps, PATTERN, 1) \
	X(dents, PATTERN, 1) \
	X(ripples, PATTERN, 1) \
	X(waves, PATTERN, 1) \
	X(wrinkles, PATTERN, 1) \
	X(crackle, PATTERN, 1) \
	X(boxed, PATTERN, 1) \
	X(planar, PATTERN, 1) \
	X(spherical, PATTERN, 1) \
	X(cylindrical, PATTERN, 1) \
	X(cells, PATTERN, 1) \
	X(quilted, PATTERN, 1) \
	X(facets, PATTERN, 0) \
	X(brick, PATTERN, 1) \
	X(hexagon, PATTERN, 1) \
	X(spiral1, PATTERN, 1) \
	X(spiral2, PATTERN, 1) \
	X(mandel, PATTERN, 1) \
	X(julia, PATTERN, 1) \
	X(pigment_pattern, PATTERN, 1) \
	X(image_map, PATTERN, 1) \
	X(image_pattern, PATTERN, 1) \
	X(tiling, PATTERN, 0) \
	X(pavement, PATTERN, 0) \
	X(average, PATTERN, 1) \
	X(slope, PATTERN, 1) \
	X(aoi, PATTERN, 1) \
	X(magnet, PATTERN, 1) \
	X(square, PATTERN, 0) \
	X(triangular, PATTERN, 0) \
	X(density_file, PATTERN, 1) \
	X(function, PATTERN, 1) \
	X(color_map, PATTERN_MOD, 1) \
	X(colour_map, PATTERN_MOD, 1) \
	X(turbulence, PATTERN_MOD, 1) \
	X(ramp_wave, PATTERN_MOD, 1) \
	X(sine_wave, PATTERN_MOD, 1) \
	X(triangle_wave, PATTERN_MOD, 1) \
	X(scallop_wave, PATTERN_MOD, 1) \
	X(cubic_wave, PATTERN_MOD, 1) \
	X(poly_wave, PATTERN_MOD, 1) \
	X(pigment_map, PATTERN_MOD, 1) \
	X(warp, PATTERN_MOD, 1) \
	/* finish */ \
	X(ambient, FINISH, 1) \
	X(emission, FINISH, 1) \
	X(diffuse, FINISH, 1) \
	X(brilliance, FINISH, 1) \
	X(phong, FINISH, 1) \
	X(specular, FINISH, 1) \
	X(metallic, FINISH, 1) \
	X(reflection, FINISH, 1) \
	X(fresnel, FINISH, 1) \
	X(conserve_energy, FINISH, 1) \
	X(irid, FINISH, 1) \
	X(crand, FINISH, 1) \
	X(subsurface, FINISH, 1) \
	/* interior */ \
	X(interior, INTERIOR, 1) \
	X(ior, INTERIOR, 1) \
	X(fade_distance, INTERIOR, 1) \
	X(fade_power, INTERIOR, 1) \
	X(fade_color, INTERIOR, 1) \
	X(fade_colour, INTERIOR, 1) \
	X(dispersion, INTERIOR, 1) \
	X(caustics, INTERIOR, 1) \
	X(density, INTERIOR, 1) \
	/* global settings */ \
	X(assumed_gamma, GLOBAL, 1) \
	X(max_trace_level, GLOBAL, 1) \
	X(adc_bailout, GLOBAL, 1) \
	X(ambient_light, GLOBAL, 1) \
	X(irid_wavelength, GLOBAL, 1) \
	X(photons, GLOBAL, 1) \
	X(radiosity, GLOBAL, 1) \
	X(mm_per_unit, GLOBAL, 1) \
	/* object modifiers */ \
	X(no_shadow, OBJECT_MOD, 1) \
	X(no_image, OBJECT_MOD, 1) \
	X(no_reflection, OBJECT_MOD, 1) \
	X(double_illuminate, OBJECT_MOD, 1) \
	X(hollow, OBJECT_MOD, 1) \
	X(inverse, OBJECT_MOD, 1) \
	X(open, OBJECT_MOD, 1) \
	X(bounded_by, OBJECT_MOD, 1) \
	X(clipped_by, OBJECT_MOD, 1) \
	X(uv_mapping, OBJECT_MOD, 1) \
	X(cutaway_textures, OBJECT_MOD, 0)

/* inside a normal { } block a pattern keyword is a normal pattern, which
 * strahl may model where it does not model the pigment pattern (bumps) or
 * the other way round (checker) */
#define NORMAL_FEATURES(X) \
	X(bumps, NORMAL_PATTERN, 1) \
	X(dents, NORMAL_PATTERN, 1) \
	X(wrinkles, NORMAL_PATTERN, 1) \
	X(ripples, NORMAL_PATTERN, 1) \
	X(waves, NORMAL_PATTERN, 1) \
	X(gradient, NORMAL_PATTERN, 1) \
	X(agate, NORMAL_PATTERN, 1) \
	X(bozo, NORMAL_PATTERN, 1) \
	X(granite, NORMAL_PATTERN, 1) \
	X(leopard, NORMAL_PATTERN, 1) \
	X(marble, NORMAL_PATTERN, 1) \
	X(onion, NORMAL_PATTERN, 1) \
	X(spotted, NORMAL_PATTERN, 1) \
	X(wood, NORMAL_PATTERN, 1) \
	X(checker, NORMAL_PATTERN, 1) \
	X(hexagon, NORMAL_PATTERN, 1) \
	X(brick, NORMAL_PATTERN, 1) \
	X(crackle, NORMAL_PATTERN, 1) \
	X(cells, NORMAL_PATTERN, 1) \
	X(quilted, NORMAL_PATTERN, 1) \
	X(facets, NORMAL_PATTERN, 1) \
	X(radial, NORMAL_PATTERN, 1) \
	X(boxed, NORMAL_PATTERN, 1) \
	X(planar, NORMAL_PATTERN, 1) \
	X(spherical, NORMAL_PATTERN, 1) \
	X(cylindrical, NORMAL_PATTERN, 1) \
	X(spiral1, NORMAL_PATTERN, 1) \
	X(spiral2, NORMAL_PATTERN, 1) \
	X(bump_map, NORMAL_PATTERN, 1) \
	X(function, NORMAL_PATTERN, 1)

#endif
