/* gif.c - GIF input (giflib) for image_map and height_field: the first
 * image of the file with its palette indices kept (POV-Ray's filter N and
 * transmit N name palette entries), the transparent colour of a graphics
 * control block as alpha 0. */
#include <gif_lib.h>
#include <stdlib.h>
#include <string.h>

#include "image/img_io.h"

struct gif_mem {
	const unsigned char *p;
	size_t n, at;
};

static int gif_input(GifFileType *g, GifByteType *buf, int len)
{
	struct gif_mem *m = g->UserData;
	size_t k = len < 0 ? 0 : (size_t)len;
	if (k > m->n - m->at)
		k = m->n - m->at;
	memcpy(buf, m->p + m->at, k);
	m->at += k;
	return (int)k;
}

static int transparent_index(const GifFileType *g)
{
	GraphicsControlBlock gcb;
	for (int i = 0; i < g->ImageCount; i++)
		if (DGifSavedExtensionToGCB((GifFileType *)g, i, &gcb) == GIF_OK)
			return gcb.TransparentColor;
	return NO_TRANSPARENT_COLOR;
}

static bool gif_fill(const GifFileType *g, const char *path, struct img_file *out, char *err,
		     size_t errlen)
{
	const SavedImage *im = &g->SavedImages[0];
	const ColorMapObject *cm = im->ImageDesc.ColorMap ? im->ImageDesc.ColorMap : g->SColorMap;
	int w = im->ImageDesc.Width, h = im->ImageDesc.Height, tr = transparent_index(g);
	if (!cm)
		return img_read_fail(out, path, err, errlen, "a GIF image without a colour map");
	if (!img_file_alloc(out, w, h, path, err, errlen))
		return false;
	size_t n = (size_t)w * (size_t)h;
	out->index = malloc(n ? n : 1);
	out->pal = calloc(256 * 4, sizeof(float));
	if (!out->index || !out->pal)
		return img_read_fail(out, path, err, errlen, "out of memory");
	out->npal = cm->ColorCount > 256 ? 256 : cm->ColorCount;
	for (int i = 0; i < out->npal; i++) {
		out->pal[4 * i] = (float)(cm->Colors[i].Red / 255.0);
		out->pal[4 * i + 1] = (float)(cm->Colors[i].Green / 255.0);
		out->pal[4 * i + 2] = (float)(cm->Colors[i].Blue / 255.0);
		out->pal[4 * i + 3] = i == tr ? 0.0f : 1.0f;
	}
	for (size_t i = 0; i < n; i++) {
		unsigned k = im->RasterBits[i];
		if ((int)k >= out->npal)
			k = 0;
		out->index[i] = (unsigned char)k;
		memcpy(out->px + 4 * i, out->pal + 4 * k, 4 * sizeof(float));
	}
	out->channels = tr != NO_TRANSPARENT_COLOR ? 4 : 3;
	out->bits = 8;
	return true;
}

bool img_gif_read(const unsigned char *p, size_t n, const char *path, struct img_file *out,
		  char *err, size_t errlen)
{
	struct gif_mem m = { p, n, 0 };
	int e = 0;
	GifFileType *g = DGifOpen(&m, gif_input, &e);
	if (!g)
		return img_read_fail(out, path, err, errlen, GifErrorString(e));
	if (!img_check_size(g->SWidth, g->SHeight, path, err, errlen)) {
		DGifCloseFile(g, &e);
		return false;
	}
	if (DGifSlurp(g) != GIF_OK || g->ImageCount < 1) {
		const char *why = g->Error ? GifErrorString(g->Error) : "no image in the GIF file";
		bool r = img_read_fail(out, path, err, errlen, why ? why : "bad GIF file");
		DGifCloseFile(g, &e);
		return r;
	}
	bool ok = gif_fill(g, path, out, err, errlen);
	DGifCloseFile(g, &e);
	return ok;
}
