/* exr.c - OpenEXR output and input through the OpenEXR Core C API
 * (POVRAY_FACTS 8.7): linear values, half or float, ZIP, premultiplied alpha,
 * no clipping.  Output goes through the caller's stream (pwrite on its
 * descriptor), so img_write's temporary-file handling applies. */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
#endif
#include <openexr.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#include "image/img_io.h"

/* What the stream callbacks and the error handler report back. */
struct exr_io {
	int fd;
	int sys_errno;
	char msg[160];
};

/* OpenEXR's own report is left out: the handler may run while the
 * context's lock is held (exr_add_part failing to allocate), so asking it
 * for the user data deadlocks.  The result code says enough. */
static void on_exr_error(exr_const_context_t ctxt, exr_result_t code, const char *msg)
{
	(void)ctxt;
	(void)code;
	(void)msg;
}

static int64_t on_exr_write(exr_const_context_t ctxt, void *ud, const void *buf, uint64_t sz,
			    uint64_t offset, exr_stream_error_func_ptr_t error_cb)
{
	struct exr_io *io = ud;
	const char *p = buf;
	uint64_t done = 0;
	while (done < sz) {
		ssize_t n = pwrite(io->fd, p + done, (size_t)(sz - done), (off_t)(offset + done));
		if (n < 0 && errno == EINTR)
			continue;
		if (n <= 0) {
			if (!io->sys_errno)
				io->sys_errno = n < 0 ? errno : ENOSPC;
			if (error_cb)
				error_cb(ctxt, EXR_ERR_WRITE_IO, "write failed: %s", strerror(io->sys_errno));
			return -1;
		}
		done += (uint64_t)n;
	}
	return (int64_t)sz;
}

static bool exr_fail(struct exr_io *io, exr_result_t rv, const char *verb, const char *path, char *err,
		     size_t errlen)
{
	if (io->sys_errno)
		snprintf(err, errlen, "cannot %s '%s': %s", verb, path, strerror(io->sys_errno));
	else if (rv == EXR_ERR_OUT_OF_MEMORY)
		snprintf(err, errlen, "cannot %s '%s': out of memory", verb, path);
	else
		snprintf(err, errlen, "cannot %s '%s': OpenEXR: %s", verb, path,
			 io->msg[0] ? io->msg : exr_get_default_error_message(rv));
	return false;
}

bool img_exr_write(FILE *fp, const char *path, const struct image *im,
		   const struct img_write_opts *o, char *err, size_t errlen)
{
	int w = im->width, h = im->height;
	int nch = o->alpha ? 4 : 3;
	size_t n = (size_t)w * (size_t)h * 4;
	float *buf = malloc(n * sizeof(float));
	if (!buf) {
		snprintf(err, errlen, "cannot write '%s': out of memory", path);
		return false;
	}
	/* working space -> linear (img_linear_value: in gamma mode None the sRGB
	 * decoded, as POV-Ray 3.7), kept unclipped; alpha premultiplied as is */
	for (size_t i = 0; i < n; i++) {
		double v = im->px[i];
		if ((i & 3) != 3)
			v = img_linear_value(&o->enc, v);
		buf[i] = (float)v;
	}
	if (!o->alpha)
		for (size_t i = 3; i < n; i += 4)
			buf[i] = 1.0f;

	fflush(fp);
	struct exr_io io = {fileno(fp), 0, {0}};
	exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
	init.user_data = &io;
	init.write_fn = on_exr_write;
	init.error_handler_fn = on_exr_error;
	exr_context_t ctxt = NULL;
	exr_result_t rv = exr_start_write(&ctxt, path, EXR_WRITE_FILE_DIRECTLY, &init);
	int part = 0;
	exr_pixel_type_t ptype = o->exr_float ? EXR_PIXEL_FLOAT : EXR_PIXEL_HALF;
	static const char *const names[4] = {"R", "G", "B", "A"};
	if (rv == EXR_ERR_SUCCESS)
		rv = exr_add_part(ctxt, NULL, EXR_STORAGE_SCANLINE, &part); /* single part: no name */
	if (rv == EXR_ERR_SUCCESS)
		rv = exr_initialize_required_attr_simple(ctxt, part, w, h, EXR_COMPRESSION_ZIP);
	for (int c = 0; c < nch && rv == EXR_ERR_SUCCESS; c++)
		rv = exr_add_channel(ctxt, part, names[c], ptype, EXR_PERCEPTUALLY_LOGARITHMIC, 1, 1);
	if (rv == EXR_ERR_SUCCESS)
		rv = exr_write_header(ctxt);
	int32_t spc = 1;
	if (rv == EXR_ERR_SUCCESS)
		rv = exr_get_scanlines_per_chunk(ctxt, part, &spc);
	exr_encode_pipeline_t enc;
	memset(&enc, 0, sizeof enc);
	bool enc_live = false;
	for (int y = 0; y < h && rv == EXR_ERR_SUCCESS; y += spc) {
		exr_chunk_info_t cinfo;
		rv = exr_write_scanline_chunk_info(ctxt, part, y, &cinfo);
		if (rv != EXR_ERR_SUCCESS)
			break;
		rv = enc_live ? exr_encoding_update(ctxt, part, &cinfo, &enc)
			      : exr_encoding_initialize(ctxt, part, &cinfo, &enc);
		if (rv != EXR_ERR_SUCCESS)
			break;
		for (int i = 0; i < enc.channel_count; i++) {
			exr_coding_channel_info_t *ci = &enc.channels[i];
			int c = 0;
			while (c < 3 && strcmp(ci->channel_name, names[c]) != 0)
				c++;
			const float *base = buf + ((size_t)cinfo.start_y * (size_t)w) * 4 + (size_t)c;
			ci->encode_from_ptr = (const uint8_t *)base;
			ci->user_pixel_stride = 4 * (int32_t)sizeof(float);
			ci->user_line_stride = w * 4 * (int32_t)sizeof(float);
			ci->user_data_type = EXR_PIXEL_FLOAT;
			ci->user_bytes_per_element = (int16_t)sizeof(float);
		}
		if (!enc_live) {
			enc_live = true;
			rv = exr_encoding_choose_default_routines(ctxt, part, &enc);
			if (rv != EXR_ERR_SUCCESS)
				break;
		}
		rv = exr_encoding_run(ctxt, part, &enc);
	}
	if (enc_live)
		exr_encoding_destroy(ctxt, &enc);
	exr_result_t fin = ctxt ? exr_finish(&ctxt) : EXR_ERR_SUCCESS;
	free(buf);
	if (rv == EXR_ERR_SUCCESS)
		rv = fin;
	if (rv != EXR_ERR_SUCCESS || io.sys_errno)
		return exr_fail(&io, rv, "write", path, err, errlen);
	return true;
}

bool img_exr_read(const char *path, struct img_file *out, char *err, size_t errlen)
{
	struct exr_io io = {-1, 0, {0}};
	exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
	init.user_data = &io;
	init.error_handler_fn = on_exr_error;
	exr_context_t ctxt = NULL;
	exr_result_t rv = exr_start_read(&ctxt, path, &init);
	if (rv != EXR_ERR_SUCCESS) {
		if (ctxt)
			exr_finish(&ctxt);
		FILE *probe = fopen(path, "rb");
		if (!probe) {
			io.sys_errno = errno;
		} else {
			fclose(probe);
		}
		return exr_fail(&io, rv, "read", path, err, errlen);
	}
	exr_storage_t storage = EXR_STORAGE_LAST_TYPE;
	exr_attr_box2i_t dw;
	const exr_attr_chlist_t *chl = NULL;
	int32_t spc = 1;
	float *px = NULL;
	exr_decode_pipeline_t dec;
	memset(&dec, 0, sizeof dec);
	bool dec_live = false;
	rv = exr_get_storage(ctxt, 0, &storage);
	if (rv == EXR_ERR_SUCCESS && storage != EXR_STORAGE_SCANLINE) {
		snprintf(io.msg, sizeof io.msg, "only scanline images are supported");
		rv = EXR_ERR_FEATURE_NOT_IMPLEMENTED;
	}
	if (rv == EXR_ERR_SUCCESS)
		rv = exr_get_data_window(ctxt, 0, &dw);
	if (rv == EXR_ERR_SUCCESS)
		rv = exr_get_channels(ctxt, 0, &chl);
	if (rv == EXR_ERR_SUCCESS)
		rv = exr_get_scanlines_per_chunk(ctxt, 0, &spc);
	int64_t w = 0, h = 0;
	int have = 0; /* bit c: channel c (R G B A, or Y as grey) */
	bool is_float = false;
	if (rv == EXR_ERR_SUCCESS) {
		w = (int64_t)dw.max.arr[0] - dw.min.arr[0] + 1;
		h = (int64_t)dw.max.arr[1] - dw.min.arr[1] + 1;
		for (int i = 0; i < chl->num_channels; i++) {
			const char *nm = chl->entries[i].name.str;
			int bit = !strcmp(nm, "R") ? 1 : !strcmp(nm, "G") ? 2 : !strcmp(nm, "B") ? 4
				: !strcmp(nm, "A") ? 8 : !strcmp(nm, "Y") ? 16 : 0;
			have |= bit;
			if (bit && chl->entries[i].pixel_type != EXR_PIXEL_HALF)
				is_float = true;
		}
		if (!img_check_size((long)w, (long)h, path, err, errlen)) {
			exr_finish(&ctxt);
			return false;
		} else if ((have & 7) != 7 && !(have & 16)) {
			snprintf(io.msg, sizeof io.msg, "no R G B (or Y) channels");
			rv = EXR_ERR_INVALID_ATTR;
		}
	}
	size_t plane_n = 0;
	float *planes = NULL;
	if (rv == EXR_ERR_SUCCESS) {
		px = calloc((size_t)w * (size_t)h * 4, sizeof(float));
		plane_n = (size_t)w * (size_t)spc;
		planes = calloc(plane_n * 4, sizeof(float));
		if (!px || !planes) {
			snprintf(io.msg, sizeof io.msg, "out of memory");
			rv = EXR_ERR_OUT_OF_MEMORY;
		}
	}
	for (int64_t y = 0; y < h && rv == EXR_ERR_SUCCESS; y += spc) {
		exr_chunk_info_t cinfo;
		rv = exr_read_scanline_chunk_info(ctxt, 0, (int)(dw.min.arr[1] + y), &cinfo);
		if (rv != EXR_ERR_SUCCESS)
			break;
		rv = dec_live ? exr_decoding_update(ctxt, 0, &cinfo, &dec)
			      : exr_decoding_initialize(ctxt, 0, &cinfo, &dec);
		if (rv != EXR_ERR_SUCCESS)
			break;
		for (int i = 0; i < dec.channel_count; i++) {
			exr_coding_channel_info_t *ci = &dec.channels[i];
			const char *nm = ci->channel_name;
			int c = !strcmp(nm, "R") ? 0 : !strcmp(nm, "G") ? 1 : !strcmp(nm, "B") ? 2
				: !strcmp(nm, "A") ? 3 : (!strcmp(nm, "Y") && (have & 7) != 7) ? 0 : -1;
			if (c < 0) {
				ci->decode_to_ptr = NULL;
				continue;
			}
			/* one plane per channel: the library's interleaving fast path
			 * for four half channels ignores the pointers' order */
			ci->decode_to_ptr = (uint8_t *)(planes + (size_t)c * plane_n);
			ci->user_pixel_stride = (int32_t)sizeof(float);
			ci->user_line_stride = (int32_t)w * (int32_t)sizeof(float);
			ci->user_data_type = EXR_PIXEL_FLOAT;
			ci->user_bytes_per_element = (int16_t)sizeof(float);
		}
		if (!dec_live) {
			dec_live = true;
			rv = exr_decoding_choose_default_routines(ctxt, 0, &dec);
			if (rv != EXR_ERR_SUCCESS)
				break;
		}
		rv = exr_decoding_run(ctxt, 0, &dec);
		if (rv != EXR_ERR_SUCCESS)
			break;
		int64_t row0 = (int64_t)cinfo.start_y - dw.min.arr[1];
		for (int64_t r = 0; r < cinfo.height && row0 + r < h; r++)
			for (int64_t x = 0; x < w; x++)
				for (int c = 0; c < 4; c++)
					px[((size_t)(row0 + r) * (size_t)w + (size_t)x) * 4 + (size_t)c] =
						planes[(size_t)c * plane_n + (size_t)(r * w + x)];
	}
	if (dec_live)
		exr_decoding_destroy(ctxt, &dec);
	exr_finish(&ctxt);
	free(planes);
	if (rv != EXR_ERR_SUCCESS) {
		free(px);
		return exr_fail(&io, rv, "read", path, err, errlen);
	}
	size_t n = (size_t)w * (size_t)h;
	for (size_t i = 0; i < n; i++) {
		float *p = px + 4 * i;
		if ((have & 7) != 7)
			p[1] = p[2] = p[0];
		if (!(have & 8))
			p[3] = 1.0f;
	}
	out->width = (int)w;
	out->height = (int)h;
	out->channels = (have & 8) ? 4 : 3;
	out->bits = is_float ? 32 : 16;
	out->linear = true;
	out->px = px;
	return true;
}
