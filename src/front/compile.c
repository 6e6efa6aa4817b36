/* compile.c - entry points: strahl_compile, its options and result, the
 * compile thread. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <pthread.h>

#include "front/fileio.h"
#include "front/parse_int.h"

struct job {
	const struct compile_opts *o;
	struct compile_result *r;
	bool ok;
};

/* ---- entry points ------------------------------------------------------------ */

void compile_opts_default(struct compile_opts *o)
{
	memset(o, 0, sizeof *o);
	o->image_width = 800;
	o->image_height = 600;
	o->limits.max_loop_iterations = 10000000;
	o->limits.max_include_depth = 64;
	o->limits.max_macro_depth = 1000;
	o->limits.max_nesting = 10000;
	o->limits.max_string_length = 1u << 20;
	o->limits.max_objects = 100000000;
	o->limits.max_errors = 20;
	o->limits.max_memory = mem_default();
	o->diag = stderr;
}


static void predeclare(struct front *F, const char *name, double v)
{
	struct name *nm = names_intern(F->names, name, strlen(name));
	struct src_loc none = { 0, 0, 0 };
	declare_global(F, nm, val_float(F, v, none));
}

/* A -D NAME=VALUE (or Declare=NAME=VALUE) declares an identifier: a name
 * that is a keyword (pi, sphere, clock) or not an identifier at all is an
 * error naming it (POV-Ray ignores such a declaration without a word). */
static bool define_name_ok(struct front *F, const char *s, size_t n, const char *name, const char *val)
{
	struct src_loc none = { 0, 0, 0 };
	size_t i;
	bool ident = n > 0 && (isalpha((unsigned char)s[0]) || s[0] == '_');
	for (i = 1; ident && i < n; i++)
		ident = isalnum((unsigned char)s[i]) || s[i] == '_';
	if (!ident) {
		error_at(F, none, "-D %s=%s: '%.*s' is not an identifier (a letter or '_', then letters, digits, '_')",
			 name, val, (int)n, s);
		return false;
	}
	if (kw_lookup(s, n) >= 0) {
		error_at(F, none, "-D %s=%s: '%.*s' is a keyword of the scene language and cannot be declared",
			 name, val, (int)n, s);
		return false;
	}
	return true;
}

static void apply_defines(struct front *F)
{
	size_t i;
	for (i = 0; i < F->opts->ndefines; i++) {
		const struct compile_define *d = &F->opts->defines[i];
		const char *nmtext = d->name, *val = d->value ? d->value : "1";
		size_t nlen = strlen(nmtext);
		struct name *nm;
		struct src_loc none = { 0, 0, 0 };
		char *end;
		double x;
		/* POV-Ray's INI form Declare=NAME=VALUE */
		if (strcmp(nmtext, "Declare") == 0 && strchr(val, '=')) {
			nmtext = val;
			nlen = (size_t)(strchr(val, '=') - val);
			val = strchr(val, '=') + 1;
		}
		if (!define_name_ok(F, nmtext, nlen, d->name, d->value ? d->value : ""))
			continue;
		nm = names_intern(F->names, nmtext, nlen);
		errno = 0;
		x = strtod(val, &end);
		if (*val && *end == 0 && errno == 0 && isfinite(x)) {
			declare_global(F, nm, val_float(F, x, none));
		} else {
			struct value *v = val_new(F, V_STR, none);
			v->s = lstr_make(F, val, strlen(val));
			declare_global(F, nm, v);
		}
	}
}

/* What a scene on standard input may hold at most: it has no size to check
 * before it is read, and one that never ends (/dev/zero) must stop. */
#define STDIN_MAX ((size_t)64 << 20)

static size_t stdin_limit(const struct compile_opts *o)
{
	return o->limits.max_memory && o->limits.max_memory < STDIN_MAX ? o->limits.max_memory : STDIN_MAX;
}

static void compile_run(struct job *job)
{
	const struct compile_opts *o = job->o;
	struct compile_result *r = job->r;
	struct front FF, *F = &FF;
	struct objlist out = { NULL, 0, 0 };
	char *text;
	size_t len, i;
	unsigned mainf;
	bool mapped = false;
	memset(F, 0, sizeof *F);
	F->arena = arena_new();
	F->scene = scene_new();
	F->opts = o;
	F->res = r;
	F->names = names_new(F->arena);
	F->err.diag.out = o->diag ? o->diag : stderr;
	F->err.diag.colour = o->diag_colour;
	F->err.diag.file = dfile;
	F->err.diag.user = F;
	F->err.diag.before = diag_before;
	front_eval_env(F);
	scene_camera_default(&F->lang.cam_default);
	{
		struct pigment *p = sa(F, sizeof *p);
		struct finish *f = sa(F, sizeof *f);
		p->kind = PAT_SOLID;
		p->frequency = 1;
		*f = finish_default();
		F->def.pig = p;
		F->def.fin = f;
	}
	if (o->text) {
		len = o->text_len ? o->text_len : strlen(o->text);
		text = xmalloc(len + 1);
		memcpy(text, o->text, len);
		text[len] = 0;
	} else if (!read_all(o->path ? o->path : "-", &text, &len, &mapped, stdin_limit(o))) {
		struct src_loc none = { 0, 0, 0 };
		if (errno == EFBIG)
			diag_msg(&F->err.diag, DIAG_ERROR, none,
				 "standard input holds more than %zu MiB, the most a scene read from it may have "
				 "(%s; name a file instead: a file may be of any size)", stdin_limit(o) >> 20,
				 stdin_limit(o) < STDIN_MAX ? "the limit of --max-memory" : "at most 64 MiB, less with --max-memory");
		else
			diag_msg(&F->err.diag, DIAG_ERROR, none, "cannot open '%s': %s", o->path ? o->path : "-",
				 read_error(o->path ? o->path : "-", errno));
		r->io_error = true;
		r->nerrors = 1;
		scene_free(F->scene);
		diag_release(&F->err.diag);
		arena_free(F->arena);
		job->ok = false;
		return;
	}
	add_dep(F, o->path ? o->path : "-");
	mainf = add_file(F, o->path ? o->path : "-", text, len, mapped, true);
	scope_push(F); /* the global table */
	F->st.nrd = 0;
	F->st.caprd = 16;
	F->st.rd = xmalloc(16 * sizeof *F->st.rd);
	F->st.rd[0].kind = RD_FILE;
	F->st.rd[0].file = mainf;
	F->st.rd[0].pos = 0;
	F->st.rd[0].end = F->src.files[mainf].ntok;
	F->st.rd[0].scope = 0;
	F->st.rd[0].cond_base = 0;
	F->st.nrd = 1;
	predeclare(F, "image_width", o->image_width);
	predeclare(F, "image_height", o->image_height);
	predeclare(F, "clock_delta", o->clock_delta);
	predeclare(F, "final_clock", o->final_clock);
	predeclare(F, "final_frame", o->final_frame);
	predeclare(F, "frame_number", o->frame_number);
	predeclare(F, "initial_clock", o->initial_clock);
	predeclare(F, "initial_frame", o->initial_frame);
	apply_defines(F);
	if (F->err.diag.nerrors == 0 || !F->err.stop) {
		F->it.parsing = true;
		mem_budget_start(F);
		parse_scene(F, &out);
		mem_budget_stop(F);
		F->it.parsing = false;
	}
	stream_settle(F);
	fio_close_all(F);
	lex_stream_close(F->src.lxs);
	if (F->src.lxs)
		F->src.files[mainf].tok = NULL;
	F->src.lxs = NULL;
	{
		struct scene *s = F->scene;
		s->nobjects = out.n;
		s->objects = sa(F, (out.n + 1) * sizeof *s->objects);
		if (out.n)
			memcpy(s->objects, out.v, out.n * sizeof *out.v);
		photons_scene_finish(s);
		if (F->err.diag.nerrors == 0)
			check_uv_shapes(F, s); /* uvcheck.c */
		s->default_texture = tex_default(F, F->lang.cam_default.loc);
		if (!F->lang.gamma_given) {
			if (s->version >= 370 && s->version_given) {
				struct src_loc none = { 0, 0, 0 };
				s->gamma_mode = GAMMA_IMPLIED;
				s->assumed_gamma = 1.0;
				if (F->err.diag.nerrors == 0)
					diag_msg(&F->err.diag, DIAG_WARNING, none, "assumed_gamma not specified in "
						"this POV-Ray 3.7 scene: working gamma 1.0 (add 'global_settings { assumed_gamma 1 }')");
			} else {
				s->gamma_mode = GAMMA_NONE;
			}
		}
		s->map_depth = F->lim.map_depth_max;
		s->nfiles = F->src.nfiles;
		s->files = sa(F, (F->src.nfiles + 1) * sizeof *s->files);
		for (i = 0; i < F->src.nfiles; i++)
			s->files[i] = arena_strdup(s->arena, F->src.files[i].path);
		if (F->err.diag.nerrors == 0 && s->nobjects == 0 && s->nlights == 0) {
			struct src_loc none = { 0, 0, 0 };
			diag_msg(&F->err.diag, DIAG_WARNING, none, "no objects in the scene");
		}
	}
	free(out.v);
	r->nerrors = F->err.diag.nerrors;
	r->nwarnings = F->err.diag.nwarnings;
	if (F->err.diag.nerrors) {
		scene_free(F->scene);
		r->scene = NULL;
	} else {
		r->scene = F->scene;
	}
	for (i = 0; i < F->src.nfiles; i++)
		src_free(&F->src.files[i]);
	free(F->src.files);
	free(F->src.dfiles);
	free(F->st.rd);
	free(F->dir.cond);
	free(F->sc.scopes);
	free(F->st.push);
	ast_pool_free(&F->ex.pool);
	xc_free(F);
	bm_free(F);
	free(F->ex.yy_ctx);
	free(F->ev.rng);
	free(F->err.brace);
	diag_release(&F->err.diag);
	arena_free(F->arena);
	job->ok = r->nerrors == 0;
}

static void *compile_thread(void *arg)
{
	compile_run(arg);
	return NULL;
}

bool strahl_compile(const struct compile_opts *o, struct compile_result *r)
{
	struct job job;
	pthread_attr_t at;
	pthread_t th;
	memset(r, 0, sizeof *r);
	job.o = o;
	job.r = r;
	job.ok = false;
	/* the recursive-descent parser gets a deep stack of its own, so that
	 * limits.max_nesting, not the C stack, bounds nesting */
	if (!o->same_thread && pthread_attr_init(&at) == 0) {
		bool done = false;
		if (pthread_attr_setstacksize(&at, (size_t)1 << 30) == 0 &&
		    pthread_create(&th, &at, compile_thread, &job) == 0) {
			pthread_join(th, NULL);
			done = true;
		}
		pthread_attr_destroy(&at);
		if (done)
			return job.ok;
	}
	compile_run(&job);
	return job.ok;
}

void compile_result_release(struct compile_result *r)
{
	size_t i;
	if (!r)
		return;
	scene_free(r->scene);
	for (i = 0; i < r->ndeps; i++)
		free(r->deps[i]);
	free(r->deps);
	compile_features_release(r);
	memset(r, 0, sizeof *r);
}
