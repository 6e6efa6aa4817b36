/* anim.c - animation as POV-Ray 3.7 runs it, and the output names.
 *
 * Frames +KFI..+KFF (Initial_Frame, Final_Frame; a negative first frame
 * reads as 0), clock from +KI to +KF (0 and 1): clock = KI + (frame - KFI) *
 * delta with delta = (KF - KI) / (KFF - KFI), or / (KFF - KFI + 1) when
 * cyclic (+KC; the scene then sees final_frame = KFF + 1).  +SF/+EF render a
 * subset.  One frame (KFF <= KFI) is no animation: clock is +K (clock_on
 * only when +K is given).  Output names as POV-Ray's: the scene's name
 * beside it, or +O's; the frame number, with as many digits as the final
 * frame has, goes before the extension, which is added when the name does
 * not end in it (case-sensitive: +Oa.PNG gives a.PNG.png), and +Odir/ puts
 * the scene's name in dir.  The clock values are POV-Ray's 32-bit floats
 * (anim_clock). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "app/app.h"
#include "util/arena.h"

/* POV-Ray carries the clock settings in 32-bit floats (POVMSFloat): the
 * clock of a frame is rounded to float, and so are +KI, +KF and their
 * difference; clock_delta and final_clock reach the scene as declares,
 * printed with 6 significant digits.  floor(clock * 10) of frame 6 of 51
 * frames is 1 there (0.1f is 0.100000001...), 0 in plain doubles. */
static double fl(double x)
{
	return (double)(float)x;
}

static double declared(double x)
{
	char buf[32];
	snprintf(buf, sizeof buf, "%g", (double)(float)x);
	return strtod(buf, NULL);
}

int anim_resolve(const struct job *j, struct frames *fr)
{
	memset(fr, 0, sizeof *fr);
	long kfi = j->kfi < 0 ? 0 : j->kfi, kff = j->kff;
	if (kff <= kfi) {
		fr->first = fr->last = 0;
		return 0;
	}
	fr->animated = true;
	fr->initial = kfi;
	fr->final = j->cyclic ? kff + 1 : kff;
	fr->clock0 = fl(j->ki);
	fr->delta = (double)((float)j->kf - (float)j->ki) / (double)(fr->final - kfi);
	fr->first = j->sf_set && j->sf > kfi ? j->sf : kfi;
	fr->last = j->ef_set && j->ef < kff ? j->ef : kff;
	if (fr->first > fr->last) {
		usage_error(j->cmd, "the subset of frames %ld..%ld is empty (the animation has frames %ld..%ld)",
			    j->sf_set ? j->sf : kfi, j->ef_set ? j->ef : kff, kfi, kff);
		return EXIT_USAGE;
	}
	char num[32];
	fr->digits = snprintf(num, sizeof num, "%ld", fr->final);
	return 0;
}

double anim_clock(const struct frames *fr, long frame)
{
	return fl(fr->delta * (double)(frame - fr->initial) + fl(fr->clock0));
}

void anim_set_clock(struct compile_opts *co, const struct frames *fr, long frame, const struct job *j)
{
	if (!fr->animated) {
		co->clock = j->clock_set ? fl(j->clock) : 0;
		co->clock_on = j->clock_set;
		co->clock_delta = co->initial_clock = co->final_clock = 0;
		co->frame_number = co->initial_frame = co->final_frame = 0;
		return;
	}
	co->clock = anim_clock(fr, frame);
	co->clock_on = true;
	co->clock_delta = declared(fr->delta);
	co->initial_clock = declared(j->ki);
	co->final_clock = declared(j->kf);
	co->frame_number = (int)frame;
	co->initial_frame = (int)fr->initial;
	co->final_frame = (int)fr->final;
}

const char *job_ext(const struct job *j)
{
	return out_format_ext(j->format);
}

static bool ends_with(const char *s, const char *e, bool nocase)
{
	size_t n = strlen(s), m = strlen(e);
	return n > m && (nocase ? strcasecmp(s + n - m, e) : strcmp(s + n - m, e)) == 0;
}

/* The scene's name without its extension (or "demo"). */
static size_t stem(const char *input, const char **start)
{
	*start = input;
	size_t n = strlen(input);
	const char *dot = strrchr(input, '.'), *slash = strrchr(input, '/');
	if (dot && (!slash || dot > slash + 1))
		n = (size_t)(dot - input);
	return n;
}

char *output_name(const struct job *j, const struct frames *fr, long frame)
{
	const char *ext = job_ext(j);
	const char *input = j->input && strcmp(j->input, "-") != 0 ? j->input : "demo";
	char num[32] = "";
	if (fr->animated && frame >= 0)
		snprintf(num, sizeof num, "%0*ld", fr->digits, frame);
	const char *base;
	size_t bn;
	const char *dir = "";
	size_t dn = 0;
	bool strahl_o = j->output && !j->output_pov;
	if (!j->output) {
		bn = stem(input, &base);
	} else if (j->output_pov && j->output[strlen(j->output) - 1] == '/') {
		dir = j->output;
		dn = strlen(dir);
		const char *sl = strrchr(input, '/');
		bn = stem(sl ? sl + 1 : input, &base);
	} else if (strahl_o) {
		enum out_format f;
		base = j->output;
		bn = strlen(base);
		if (out_format_from_path(base, &f)) {
			const char *dot = strrchr(base, '.');
			ext = dot; /* as the user wrote it */
			bn = (size_t)(dot - base);
		}
	} else {
		base = j->output;
		bn = strlen(base);
		if (ends_with(base, ext, false))
			bn -= strlen(ext);
	}
	char *out = xmalloc(dn + bn + strlen(num) + strlen(ext) + 1);
	memcpy(out, dir, dn);
	memcpy(out + dn, base, bn);
	strcpy(out + dn + bn, num);
	strcat(out, ext);
	return out;
}
