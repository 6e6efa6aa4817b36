/* embree_mesh.c - the ceiling of make bench's mesh section (issue #16 item
 * 4): Embree's single-ray rate on the very mesh and camera of a scene that
 * tools/bench/mesh2.sh wrote.  strahl does not link Embree; only this
 * harness does (tools/bench.sh builds it where libembree-dev is installed).
 *   embree_mesh SCENE W H [SECONDS]
 * Reads the scene's camera (location, look_at, angle; POV-Ray's default
 * right 1.33 and up 1) and its one mesh2 (vertex_vectors, face_indices),
 * builds an Embree scene (robust, high quality), then traces the W x H
 * primary rays of that camera, one rtcIntersect1 each, on one thread,
 * frame after frame until SECONDS (default 1) have passed.  Prints
 *   embree build_s S rays_per_s R hits H triangles T
 * on one line (H: the rays of one frame that hit). */
#define _XOPEN_SOURCE 700 /* M_PI */
#include <embree3/rtcore.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void die(const char *what)
{
	fprintf(stderr, "embree_mesh: %s\n", what);
	exit(1);
}

static char *slurp(const char *path)
{
	FILE *fp = fopen(path, "rb");
	if (!fp)
		die("cannot read the scene");
	fseek(fp, 0, SEEK_END);
	long n = ftell(fp);
	fseek(fp, 0, SEEK_SET);
	char *s = malloc((size_t)n + 1);
	if (!s || fread(s, 1, (size_t)n, fp) != (size_t)n)
		die("cannot read the scene");
	s[n] = 0;
	fclose(fp);
	return s;
}

/* the next number at or after *p (skipping '<', ',', blanks) */
static double num(char **p)
{
	char *e;
	while (**p && !(**p == '-' || **p == '+' || **p == '.' || (**p >= '0' && **p <= '9')))
		(*p)++;
	double v = strtod(*p, &e);
	if (e == *p)
		die("a number was expected");
	*p = e;
	return v;
}

static char *after(char *s, const char *word)
{
	char *p = strstr(s, word);
	if (!p)
		die(word);
	return p + strlen(word);
}

typedef struct { double x, y, z; } v3;
static v3 sub(v3 a, v3 b) { v3 r = { a.x - b.x, a.y - b.y, a.z - b.z }; return r; }
static v3 scl(v3 a, double k) { v3 r = { a.x * k, a.y * k, a.z * k }; return r; }
static double len(v3 a) { return sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }
static v3 nrm(v3 a) { return scl(a, 1 / len(a)); }
static v3 cross(v3 a, v3 b)
{
	v3 r = { a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x };
	return r;
}

int main(int argc, char **argv)
{
	if (argc < 4)
		die("usage: embree_mesh SCENE W H [SECONDS]");
	int W = atoi(argv[2]), H = atoi(argv[3]);
	double secs = argc > 4 ? atof(argv[4]) : 1.0;
	char *s = slurp(argv[1]), *p;
	/* the camera, as POV-Ray finishes it (look_at, angle) */
	v3 loc, at;
	p = after(s, "location");
	loc.x = num(&p), loc.y = num(&p), loc.z = num(&p);
	p = after(s, "look_at");
	at.x = num(&p), at.y = num(&p), at.z = num(&p);
	p = after(s, "angle");
	double angle = num(&p);
	v3 sky = { 0, 1, 0 };
	double rl = 1.33, ul = 1.0, dl = 0.5 * rl / tan(angle * M_PI / 360);
	v3 d = nrm(sub(at, loc)), r = nrm(cross(sky, d)), u = cross(d, r);
	v3 dir = scl(d, dl), right = scl(r, rl), up = scl(u, ul);
	/* the mesh */
	p = after(s, "vertex_vectors");
	size_t nv = (size_t)num(&p);
	float *vb;
	RTCDevice dev = rtcNewDevice("threads=1"); /* as strahl's mesh run: one thread */
	if (!dev)
		die("no Embree device");
	RTCScene sc = rtcNewScene(dev);
	rtcSetSceneBuildQuality(sc, RTC_BUILD_QUALITY_HIGH);
	rtcSetSceneFlags(sc, RTC_SCENE_FLAG_ROBUST);
	RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
	vb = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), nv);
	for (size_t i = 0; i < nv; i++)
		for (int k = 0; k < 3; k++)
			vb[3 * i + k] = (float)(num(&p) - (k == 0 ? loc.x : k == 1 ? loc.y : loc.z));
	p = after(p, "face_indices");
	size_t nt = (size_t)num(&p);
	unsigned *ib = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
					       3 * sizeof(unsigned), nt);
	for (size_t i = 0; i < 3 * nt; i++) {
		double v = num(&p);
		if (v < 0 || v >= (double)nv)
			die("a face index is out of range");
		ib[i] = (unsigned)v;
	}
	free(s);
	double t0 = now();
	rtcCommitGeometry(g);
	rtcAttachGeometry(sc, g);
	rtcReleaseGeometry(g);
	rtcCommitScene(sc);
	double build = now() - t0;
	/* primary rays from the camera (at the origin: the vertices are moved),
	 * frame after frame */
	struct RTCIntersectContext ctx;
	rtcInitIntersectContext(&ctx);
	long frames = 0, hits = 0;
	double t1 = now(), el = 0;
	do {
		long h = 0;
		for (int y = 0; y < H; y++)
			for (int x = 0; x < W; x++) {
				double a = (x + 0.5) / W - 0.5, b = 0.5 - (y + 0.5) / H;
				struct RTCRayHit rh;
				memset(&rh, 0, sizeof rh);
				rh.ray.dir_x = (float)(dir.x + a * right.x + b * up.x);
				rh.ray.dir_y = (float)(dir.y + a * right.y + b * up.y);
				rh.ray.dir_z = (float)(dir.z + a * right.z + b * up.z);
				rh.ray.tfar = INFINITY;
				rh.ray.mask = ~0u;
				rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
				rtcIntersect1(sc, &ctx, &rh);
				h += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
			}
		hits = h;
		frames++;
		el = now() - t1;
	} while (el < secs);
	printf("embree build_s %.3f rays_per_s %.0f hits %ld triangles %zu\n", build,
	       (double)frames * W * H / el, hits, nt);
	rtcReleaseScene(sc);
	rtcReleaseDevice(dev);
	return 0;
}
