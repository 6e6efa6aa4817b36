/* pixels.h - the plain pixel buffer the tracer fills and the image module
 * writes (strahl/image.h: img_new, img_free and the files). */
#ifndef STRAHL_UTIL_PIXELS_H
#define STRAHL_UTIL_PIXELS_H

/* A picture as the renderer makes it: 4 floats per pixel, row 0 at the top.
 * r g b are linear working-space values (not clipped); a is alpha = 1 - t,
 * with rgb already including the transparent background's contribution
 * (POV-Ray's premultiplied internal form, POVRAY_FACTS 7.3). */
struct image {
	int width, height;
	float *px; /* width*height*4 */
};

#endif
