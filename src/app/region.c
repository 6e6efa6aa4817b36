/* region.c - partial renders and merging them.
 *
 * POV-Ray's bounds (+SC +EC +SR +ER, Start_Column ...) count from 1 and
 * include both ends; a start below 1 and an end up to 1 are fractions of
 * the size (+SC0.25 starts at column int(0.25 W) + 1, +EC0.5 ends at
 * int(0.5 W)).  strahl's --region=X0,Y0,X1,Y1 counts from 0 and excludes the
 * ends; --region=I/N is the I-th of N bands of rows.  As POV-Ray, the file
 * of a partial render is the whole picture with the pixels outside the
 * region black (alpha 0): 'strahl merge' puts such files together again,
 * byte-identical to the whole render. */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/app.h"
#include "strahl/cli.h"
#include "util/atomic.h"

int region_parse_option(struct region_spec *r, const char *v)
{
	int a, b, c, d, n = 0;
	if (sscanf(v, "%d/%d%n", &a, &b, &n) == 2 && v[n] == 0) {
		if (b < 1 || a < 1 || a > b)
			return 1;
		r->piece = a, r->npieces = b;
		return 0;
	}
	if (sscanf(v, "%d,%d,%d,%d%n", &a, &b, &c, &d, &n) == 4 && v[n] == 0) {
		if (a < 0 || b < 0 || c <= a || d <= b)
			return 1;
		r->pixels0 = true;
		r->sc = a, r->sr = b, r->ec = c, r->er = d;
		return 0;
	}
	return 1;
}

/* A POV-Ray start bound as a 0-based first pixel, an end bound as a 0-based
 * end (excluded). */
static long pov_start(double v, int size) { return v < 1 ? (long)(v * size) : (long)v - 1; }
static long pov_end(double v, int size) { return v <= 1 ? (long)(v * size) : (long)v; }

int region_resolve(struct job *j)
{
	struct region_spec *r = &j->region;
	struct render_opts *ro = &j->ro;
	int W = ro->width, H = ro->height;
	long x0 = 0, x1 = W, y0 = 0, y1 = H;
	if (r->npieces) {
		y0 = (long)((long long)(r->piece - 1) * H / r->npieces);
		y1 = (long)((long long)r->piece * H / r->npieces);
	} else if (r->pixels0) {
		x0 = (long)r->sc, y0 = (long)r->sr, x1 = (long)r->ec, y1 = (long)r->er;
	} else {
		if (r->sc >= 0) x0 = pov_start(r->sc, W);
		if (r->ec >= 0) x1 = pov_end(r->ec, W);
		if (r->sr >= 0) y0 = pov_start(r->sr, H);
		if (r->er >= 0) y1 = pov_end(r->er, H);
	}
	if (x0 < 0 || y0 < 0 || x1 > W || y1 > H || x0 >= x1 || y0 >= y1) {
		usage_error(j->cmd, "the region columns %ld..%ld, rows %ld..%ld (counted from 1) is empty or "
			    "outside the %dx%d picture", x0 + 1, x1, y0 + 1, y1, W, H);
		return EXIT_USAGE;
	}
	if (x0 == 0 && y0 == 0 && x1 == W && y1 == H) {
		ro->region_x0 = ro->region_y0 = ro->region_x1 = ro->region_y1 = 0;
		return 0;
	}
	ro->region_x0 = (int)x0, ro->region_y0 = (int)y0;
	ro->region_x1 = (int)x1, ro->region_y1 = (int)y1;
	return 0;
}

void region_clear_outside(const struct render_opts *ro, struct image *im)
{
	if (ro->region_x1 <= 0)
		return;
	for (int y = 0; y < im->height; y++)
		for (int x = 0; x < im->width; x++)
			if (x < ro->region_x0 || x >= ro->region_x1 || y < ro->region_y0 || y >= ro->region_y1)
				memset(im->px + ((size_t)y * im->width + x) * 4, 0, 4 * sizeof(float));
}

/* ---- strahl merge -o OUT PIECE... --------------------------------------------- */

static const char merge_help[] =
	"Usage: strahl merge -o OUT PIECE...\n"
	"Put the files of a picture's partial renders (+SR +ER +SC +EC, --region)\n"
	"together into the whole picture: each pixel from the piece that rendered\n"
	"it (the one piece where it is not black with alpha 0).  The pieces must\n"
	"have one size and format; OUT gets it.  Pieces that overlap must agree.\n"
	"  --max-pixels=N   refuse a piece of more than N pixels (default 200000000)\n";

static bool zero_px(const float *p) { return p[0] == 0 && p[1] == 0 && p[2] == 0 && p[3] == 0; }

/* A file pixel as img_read gives it, 4 channels; alpha 0 where the file has
 * none only when the pixel is black (so "outside" reads the same). */
static void file_px(const struct img_file *f, size_t i, float out[4])
{
	memcpy(out, f->px + i * 4, 4 * sizeof(float));
	if (f->channels == 3 && out[0] == 0 && out[1] == 0 && out[2] == 0)
		out[3] = 0;
}

static int merge_into(struct image *im, struct img_file *pieces, int n, char **names)
{
	size_t np = (size_t)im->width * im->height;
	for (size_t i = 0; i < np; i++) {
		float *d = im->px + i * 4;
		int from = -1;
		memset(d, 0, 4 * sizeof(float));
		for (int k = 0; k < n; k++) {
			float v[4];
			file_px(&pieces[k], i, v);
			if (zero_px(v))
				continue;
			if (from >= 0 && memcmp(v, d, sizeof v) != 0) {
				fprintf(stderr, "%s: error: '%s' and '%s' both rendered pixel (%zu, %zu), differently\n",
					progname, names[from], names[k], i % (size_t)im->width, i / (size_t)im->width);
				return EXIT_SCENE;
			}
			memcpy(d, v, sizeof v);
			from = k;
		}
		if (pieces[0].channels == 3)
			d[3] = 1;
	}
	return 0;
}

/* The stored values written back unchanged: no encoding, and (with alpha)
 * premultiplied again, which the PNG writer undoes. */
static void to_premultiplied(struct image *im, bool alpha)
{
	if (!alpha)
		return;
	size_t np = (size_t)im->width * im->height;
	for (size_t i = 0; i < np; i++) {
		float *d = im->px + i * 4;
		d[0] *= d[3], d[1] *= d[3], d[2] *= d[3];
	}
}

int cmd_merge(int argc, char **argv)
{
	const char *out = NULL;
	char **names = calloc((size_t)argc, sizeof *names);
	int n = 0, rc = 0;
	if (!names)
		return EXIT_IO;
	for (int i = 1; i < argc; i++) {
		if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
			fputs(merge_help, stdout);
			free(names);
			return 0;
		}
		if (strcmp(argv[i], "-o") == 0 && i + 1 < argc)
			out = argv[++i];
		else if (strncmp(argv[i], "--output=", 9) == 0)
			out = argv[i] + 9;
		else if (strncmp(argv[i], "--max-pixels=", 13) == 0) {
			long lim;
			if (!parse_int(argv[i] + 13, 1, LONG_MAX, &lim)) {
				usage_error("merge ", "invalid value '%s' for --max-pixels (a whole number, 1 to %ld)",
					    argv[i] + 13, LONG_MAX);
				free(names);
				return EXIT_USAGE;
			}
			img_set_max_pixels(lim);
		}
		else if (argv[i][0] == '-' && argv[i][1]) {
			usage_error("merge ", "unknown option '%s'", argv[i]);
			free(names);
			return EXIT_USAGE;
		} else
			names[n++] = argv[i];
	}
	if (!out || n < 1) {
		usage_error("merge ", "%s", !out ? "no output (-o OUT)" : "no pieces to merge");
		free(names);
		return EXIT_USAGE;
	}
	char err[512];
	atomic_signal_polling(false); /* nothing here polls: a signal stops it at once */
	for (int k = 0; k < n; k++)
		if (atomic_same_file(names[k], out)) {
			fprintf(stderr, "%s: error: input file '%s' is the same as output file '%s'\n", progname,
				names[k], out);
			free(names);
			return EXIT_USAGE;
		}
	if (!atomic_check(out, err, sizeof err)) {
		fprintf(stderr, "%s: error: %s\n", progname, err);
		free(names);
		return EXIT_IO;
	}
	struct img_file *pieces = calloc((size_t)n, sizeof *pieces);
	int nread = 0;
	for (; nread < n && pieces; nread++) {
		if (!img_read(names[nread], &pieces[nread], err, sizeof err)) {
			fprintf(stderr, "%s: error: %s\n", progname, err);
			rc = EXIT_IO;
			break;
		}
		const struct img_file *a = &pieces[0], *b = &pieces[nread];
		if (b->width != a->width || b->height != a->height || b->channels != a->channels ||
		    b->bits != a->bits || b->linear != a->linear) {
			fprintf(stderr, "%s: error: '%s' is %dx%d, %d channels, %d bits; '%s' is %dx%d, %d, %d\n",
				progname, names[nread], b->width, b->height, b->channels, b->bits, names[0],
				a->width, a->height, a->channels, a->bits);
			rc = EXIT_USAGE;
			nread++;
			break;
		}
	}
	struct image *im = NULL;
	if (!rc && pieces && (im = img_new(pieces[0].width, pieces[0].height)) != NULL)
		rc = merge_into(im, pieces, n, names);
	else if (!rc)
		rc = EXIT_IO;
	if (!rc) {
		struct img_write_opts wo;
		memset(&wo, 0, sizeof wo);
		wo.bits = pieces[0].bits == 16 ? 16 : 8;
		wo.alpha = pieces[0].channels == 4;
		wo.exr_float = pieces[0].linear && pieces[0].bits == 32;
		/* the pieces' values as stored: codes for encoded files (written
		 * as they are), linear values for EXR (no sRGB decoding) */
		wo.enc.linear = !pieces[0].linear;
		wo.enc.working_gamma = 1.0;
		to_premultiplied(im, wo.alpha && !pieces[0].linear);
		if (!img_write(out, im, &wo, err, sizeof err)) {
			fprintf(stderr, "%s: error: %s\n", progname, err);
			rc = EXIT_IO;
		}
	}
	img_free(im);
	for (int k = 0; k < nread && pieces; k++)
		img_file_release(&pieces[k]);
	free(pieces);
	free(names);
	return rc;
}
