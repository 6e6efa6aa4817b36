/* sphere.c - the out-of-line parts of the sphere test (render/sphere.h). */
#include "render/sphere.h"

/* the products by error-free fma splits, the sums by TwoSum */
double shape_sq_minus_exact(vec3 f, double r)
{
	double p1 = f.x * f.x, p2 = f.y * f.y, p3 = f.z * f.z, pr = r * r;
	double e = (fma(f.x, f.x, -p1) + fma(f.y, f.y, -p2)) + (fma(f.z, f.z, -p3) - fma(r, r, -pr));
	double s1 = p1 + p2, z = s1 - p1, e1 = (p1 - (s1 - z)) + (p2 - z);
	double s2 = s1 + p3;
	z = s2 - s1;
	double e2 = (s1 - (s2 - z)) + (p3 - z);
	double c = s2 - pr; /* exact (Sterbenz) when it cancels */
	return c + ((e1 + e2) + e);
}

void shape_sphere_near(vec3 f, double r, double a, double b, double disc, double *t0, double *t1)
{
	double c = shape_sq_minus_exact(f, r), dt = b * b - a * c;
	shape_qroots(a, b, c, dt >= 0 ? dt : disc, t0, t1);
}
