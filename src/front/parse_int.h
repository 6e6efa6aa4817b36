/* parse_int.h - what the files of the front end share: the token stream,
 * directives and macros, the expression drivers and the item builders call
 * one another across them.  Not for outside src/front (the statement
 * grammar calls items.h, the rest of strahl front.h and strahl/compile.h).
 *
 * The stream sits between the token arrays (one per file, lexed once by
 * grammar/scene.l; the main file's on demand, into a window that drops what
 * the parser has passed) and the parsers: it runs directives between any
 * two tokens, replays loops from the stored tokens and macro bodies from
 * their copies (no re-lexing), and hands identifiers out with a snapshot
 * of their current binding and their type, as POV-Ray's tokenizer does
 * (SDL_SUBSET 0, 4).
 * Names are interned and shallow-bound (name->bind is the innermost visible
 * binding), so a lookup is one pointer load.
 *
 * Values -- every float, vector, colour and string -- are read by the bison
 * grammar (grammar/expr.y, through sdl_lex of value.c) into trees that
 * src/eval evaluates.  The scene items (objects, textures, lights, camera,
 * settings) are read by the statement grammar (grammar/scene.y) and the
 * item functions, the way POV-Ray's own parser reads them: "the first token decides", items in any order,
 * the last one wins; each item builds its part of the scene graph from the
 * values the evaluator hands back.  Nested parses (#if conditions, #declare
 * values, macro arguments) are plain recursive calls.  Errors longjmp to
 * the statement loop, which skips the rest of the statement by brace
 * balance (no cascades); the compile runs on a thread with a 1 GiB stack
 * so that limits.max_nesting, not the C stack, bounds nesting.
 *
 * The files, by the language's areas:
 *   source.c     source files, the main file's token window, #include
 *   stream.c     readers and the token stream (directives between tokens)
 *   directive.c  #if #ifdef #switch #while #for #end #break #version #debug ...
 *   macro.c      #macro and macro calls
 *   scope.c      scopes and bindings
 *   declare.c    #declare #local #undef, arrays, right-hand sides
 *   value.c      the expression grammar's feed, the expression cache, the
 *                float/vector/string drivers
 *   blkmemo.c    the block memo: constant finishes of loop and macro bodies
 *                read once
 *   unsup.c      features strahl does not model
 *   stmt.c       the statement grammar's lexer, the statement loop
 *   object.c     objects, CSG, placing objects in the scene
 *   shape_data.c mesh, mesh2, polynomials, blob, text, polygon
 *   xform.c      transformations
 *   pigment.c    colours, pigments, patterns, colour and pigment maps
 *   texture.c    textures, finishes, interiors, material
 *   normal.c     normals, slope and normal maps
 *   camera.c     the camera;  light.c  light sources
 *   global.c     global_settings, background, sky_sphere, fog, #default
 *   syntax.c     diagnostics and the wording of syntax errors
 *   compile.c    strahl_compile and its thread
 */
#ifndef STRAHL_FRONT_PARSE_INT_H
#define STRAHL_FRONT_PARSE_INT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "eval/eval.h"
#include "eval/ast.h"
#include "eval/spline.h"
#include "front/features.h"
#include "front/front.h"
#include "front/items.h"
#include "front/keywords.h"
#include "expr.tab.h"
#include "scene.tab.h"
#include "util/arena.h"

#define EPS 1e-10
#define warn_at front_warn
#define fail_at front_fail

static inline void *fa(struct front *F, size_t n) { return arena_alloc(F->arena, n); }
static inline void *sa(struct front *F, size_t n) { return scene_alloc(F->scene, n); }

/* where placed objects go (object.c) */
struct objlist {
	struct scene_object **v;
	size_t n, cap;
};

/* a sky_sphere being read (global.c) */
struct item_sky {
	struct sky_sphere *sk;
	struct pigment base;
	struct pigment *pigs[256];
	size_t n;
};

/* the token stream's and the expression drivers' entries behind the
 * inline helpers at the end (stream.c, value.c) */
struct tv next_tok(struct front *F);
struct num expr_num(struct front *F, int start, int *terms, struct src_loc *first);
bool expr_unsup_fn(const struct token *t);

/* syntax.c */
const struct diag_file *dfile(void *user, unsigned idx);
void context_notes(struct front *F);
void check_error_limit(struct front *F);
FRONT_PRINTF(3, 4) void note_at(struct front *F, struct src_loc l, const char *fmt, ...);
FRONT_PRINTF(3, 4) void error_at(struct front *F, struct src_loc l, const char *fmt, ...);
void suggest(struct front *F, struct tv t);
FRONT_NORETURN void fail_expected(struct front *F, struct tv t, const char *what);
const char *tok_text(struct tv t);
/* the evaluator's environment and hooks, the expression trees' pool */
void front_eval_env(struct front *F);

/* source.c */
/* limit: the most bytes read from what has no size (standard input, a
 * pipe); more fail with errno EFBIG */
bool read_all(const char *path, char **text, size_t *len, bool *mapped, size_t limit);
/* why read_all(path) failed (errno e): what the path is when it is there
 * but no regular file (a directory, FIFO, device), else strerror(e) */
const char *read_error(const char *path, int e);
const char *file_kind(const char *path); /* "a directory", ...; NULL: regular or none */
/* --max-memory: the default (half the physical memory), and the limit on
 * the compiler's and the scene's arenas while the scene is parsed */
size_t mem_default(void);
void mem_budget_start(struct front *F);
void mem_budget_stop(struct front *F);
void src_free(struct srcfile *f);
unsigned add_file(struct front *F, const char *path, char *text, size_t len, bool mapped, bool main_file);
void stream_mark(struct front *F);
/* A long data list inside a statement (a mesh's vectors and indices):
 * stream_here at its start (SIZE_MAX: nothing to release), stream_release
 * now and then as it is read, which lets the memory of the main file's
 * tokens read since go (lex.h), while those before `from` stay. */
size_t stream_here(const struct front *F);
void stream_release(struct front *F, size_t from);
void stream_settle(struct front *F);
bool diag_before(void *user);
void stream_fill(struct front *F, size_t need);
char *find_include(struct front *F, const char *name, unsigned from);
/* the same; *kind: what a path it found that is no regular file is */
char *find_include_kind(struct front *F, const char *name, unsigned from, const char **kind);
void add_dep(struct front *F, const char *path);
void dir_include(struct front *F, struct src_loc at);

/* scope.c */
void scope_push(struct front *F);
void scope_pop(struct front *F);
struct binding *bind_new(struct front *F, struct name *nm, int scope, struct value *v);
void declare_global(struct front *F, struct name *nm, struct value *v);
void declare_local(struct front *F, struct name *nm, struct value *v);
void declare_local_in(struct front *F, struct name *nm, struct value *v, int top);
struct value *val_new(struct front *F, enum vkind k, struct src_loc l);
struct value *val_float(struct front *F, double x, struct src_loc l);

/* stream.c */
void rd_push(struct front *F, enum reader_kind k, unsigned file, size_t pos, size_t end,
		    struct src_loc from);
struct cond *cond_push(struct front *F, enum cond_kind k, struct src_loc l);
const char *cond_word(enum cond_kind k);
void rd_pop(struct front *F);
const struct token *raw_here(struct front *F);
const struct token *raw_peek_here(struct front *F);
int skip_block(struct front *F, struct src_loc open, const char *what, bool want_else, bool want_case,
		      int depth);
STRAHL_NORETURN void fail_silent(struct front *F);
struct tv peek(struct front *F);
void refresh_push(struct front *F, struct name *nm);
struct name *raw_name(struct front *F, const char *after);
void raw_expect(struct front *F, int ch, const char *after);
struct tv peek_nodir(struct front *F);
void expect(struct front *F, int ch, const char *ctx);
bool accept_punct(struct front *F, int ch);
bool accept_kw(struct front *F, int kw);
void optional_comma(struct front *F);

/* directive.c */
void directive(struct front *F, const struct token *hash);

/* macro.c */
void dir_macro(struct front *F, struct src_loc at);
void invoke_macro(struct front *F, const struct token *call, struct macro *m);

/* declare.c */
void dir_declare(struct front *F, struct src_loc at, bool local);
void dir_undef(struct front *F, struct src_loc at);
struct value **array_slot(struct front *F, struct array *a, struct src_loc l);
struct value *parse_rvalue(struct front *F, struct src_loc at);

/* blkmemo.c: constant blocks of loop and macro bodies read once */
enum { BM_FINISH = 1 };
struct bm_mark {
	int nrd;
	enum reader_kind kind;
	unsigned file;
	const struct macro *macro;
	size_t pos;
	const struct token *tok;
	int msgs;
};
bool bm_begin(struct front *F, struct bm_mark *mark);
const void *bm_take(struct front *F, int kind, const struct bm_mark *mark, const void *base, size_t size);
void bm_keep(struct front *F, int kind, const struct bm_mark *mark, const void *base, const void *res,
	     size_t size);
void bm_free(struct front *F);

/* value.c */
void xc_free(struct front *F);
/* whether reader r is replaying tokens: a loop's or a macro body's */
bool replaying(const struct front *F, const struct reader *r);
struct num parse_full(struct front *F, int *terms);
double parse_cond(struct front *F);
double parse_float(struct front *F);
vec3 parse_vector(struct front *F);
struct lstr *parse_string(struct front *F);
struct num promote(struct num a, int n);
struct lstr *lstr_make(struct front *F, const char *s, size_t n);

/* unsup.c */
bool is_unsup_shape(int kw);
bool is_unsup_pattern(int kw);
bool is_unsup_normal_pattern(int kw);
void mark_unsup(struct front *F, const struct unsup **u, const char *what, struct src_loc l);
void inherit_unsup(const struct unsup **u, const struct unsup *from);
void skip_rest(struct front *F);
/* global.c: radiosity { importance V } after its '{': V, or -1 */
double parse_rad_importance(struct front *F);
void skip_braces(struct front *F);
void error_unsup(struct front *F, const struct unsup *u, struct src_loc use);

/* photons.c: photons { } after its '{', through '}' (global_settings, an
 * object (NULL: checked, dropped), a light); the targets numbered and the
 * flags pushed down once the scene is read */
void photons_global_body(struct front *F, struct src_loc l);
void photons_object_body(struct front *F, struct scene_object *o);
void photons_light_body(struct front *F, struct light *L);
void photons_scene_finish(struct scene *s);

/* xform.c */
struct xform *xf_then(struct front *F, const struct xform *a, const struct xform *x);
vec3 scale_vector(struct front *F, struct src_loc l);
bool parse_transform_item(struct front *F, struct tv t, struct xform *out);
struct xform *xs_pop(struct front *F, int xi);

/* pigment.c */
bool is_colour_start(struct tv t);
struct colour parse_colour(struct front *F, bool rgb_only);
struct pigment *pig_xform(struct front *F, const struct pigment *p, const struct xform *x);
struct blend_map *parse_colour_map_body(struct front *F, struct src_loc l);
/* rainbow { ... } after its '{', through '}' (global.c) */
struct rainbow *parse_rainbow_body(struct front *F, struct src_loc l);
bool is_wave(int kw);
vec3 parse_gradient(struct front *F, struct tv kw);
bool parse_pattern_modifier(struct front *F, struct pigment *p, int kw);
bool parse_crackle_modifier(struct front *F, struct pigment *p, int kw);
void set_wave(struct front *F, struct pigment *p, int kw);
bool is_turb_kw(int kw);
void parse_turb_item(struct front *F, struct pigment *p, int kw);
struct pigment *parse_pigment_body(struct front *F, const struct pigment *base,
					  const struct unsup **u, struct src_loc l);
bool is_noise_pattern(int kw);
void set_noise_pattern(struct pigment *p, int kw);
void skip_to(struct front *F, int close);

/* pattern.c */
void check_uv_shapes(struct front *F, struct scene *s); /* uvcheck.c */
void set_uv_pattern(struct front *F, struct pigment *p, struct pigment *sub);
void parse_object_pattern(struct front *F, struct pigment *p, struct src_loc l, const struct unsup **u);
bool parse_later_pattern(struct front *F, struct pigment *p, struct tv t, const struct unsup **u);
void set_brick(struct front *F, struct pigment *p, struct blend_map *m);
void later_default_map(struct pigment *p);
bool parse_later_modifier(struct front *F, struct pigment *p, struct tv t);
void parse_warp(struct front *F, struct pigment *p);
void set_facets(struct front *F, struct pigment *p);
bool parse_facets_modifier(struct front *F, struct pigment *p, struct tv t);

/* texture.c */
struct texture *tex_copy(struct front *F, const struct texture *s);
struct texture *tex_uv_wrap(struct front *F, struct texture *t, struct src_loc l);
struct texture *tex_xform(struct front *F, const struct texture *s, const struct xform *x);
struct texture *tex_stack(struct front *F, const struct texture *top, const struct texture *bottom);
struct texture *tex_default(struct front *F, struct src_loc l);
struct finish *parse_finish_body(struct front *F, const struct finish *base, const struct unsup **u);
struct interior *parse_interior_body(struct front *F, const struct interior *base, const struct unsup **u);
struct texture *parse_texture_body(struct front *F, const struct unsup **u, struct src_loc l);
bool is_texture_pattern_kw(int kw);
bool is_pattern_kw(int kw);
void parse_material_body(struct front *F, struct material *m, const struct interior *base,
				const struct unsup **u);

/* normal.c */
struct normal *parse_normal_typed(struct front *F, const struct normal *base,
					 const struct unsup **u, struct src_loc l, bool *typed, int close);
struct normal *parse_normal_body(struct front *F, const struct normal *base,
					const struct unsup **u, struct src_loc l);

/* object.c */
struct objv *objv_new(struct front *F);
void objv_free(struct front *F, struct objv *v);
struct objv *objv_copy(struct front *F, const struct objv *s);
void obj_xform(struct front *F, struct scene_object *o, const struct xform *x);
bool opt_bool(struct front *F);
void positive(struct front *F, double r, struct src_loc l, const char *what);
bool degenerate_triangle(vec3 a, vec3 b, vec3 c);
vec3 *sa_realloc_guard(struct front *F, vec3 *old, size_t n, size_t cap);
void place(struct front *F, struct objv *v, struct src_loc start, struct objlist *out);

/* shape_data.c */
void parse_mesh(struct front *F, struct scene_object *o, struct src_loc l);
void parse_mesh2(struct front *F, struct scene_object *o, struct src_loc l);
void parse_poly(struct front *F, struct scene_object *o, int kw, struct src_loc l, const struct unsup **u);
void parse_blob(struct front *F, struct scene_object *o, const struct unsup **u);
void parse_text(struct front *F, struct scene_object *o, const struct unsup **u);
void parse_polygon(struct front *F, struct scene_object *o, struct src_loc l);
/* shape_spline.c: prism, lathe, sor after their '{' */
void parse_prism(struct front *F, struct scene_object *o, struct src_loc l);
void parse_lathe(struct front *F, struct scene_object *o, struct src_loc l);
void parse_sphere_sweep(struct front *F, struct scene_object *o);
/* meshcam.c: mesh_camera { ... } after the keyword */
void parse_mesh_camera(struct front *F, struct camera *c, struct src_loc l);
void parse_polynomial(struct front *F, struct scene_object *o, struct src_loc l, const struct unsup **u);
void parse_sor(struct front *F, struct scene_object *o, struct src_loc l);
void parse_patch(struct front *F, struct scene_object *o, struct src_loc l);

/* global.c */
struct sky_sphere *parse_sky_sphere_body(struct front *F, struct src_loc l, const struct unsup **u);
struct fog *parse_fog_body(struct front *F, struct src_loc l);
void parse_default(struct front *F);

/* media.c */
struct pigment *parse_density_body(struct front *F, struct src_loc l, const struct unsup **u);
void parse_density_file(struct front *F, struct pigment *p, struct tv kw);
void parse_density_interpolate(struct front *F, struct pigment *p);
struct scene_media *parse_media_body(struct front *F, struct src_loc l, const struct unsup **u);
void interior_add_media(struct front *F, struct interior *in, struct tv kw);
struct interior *interior_xform(struct front *F, struct interior *in, const struct xform *x);

/* stmt.c */
void scene_parse(struct front *F, int start);
struct objv *parse_object(struct front *F, struct tv first);
void give_back(struct front *F, struct tv t);
bool is_stmt_start(struct tv t);
void parse_scene(struct front *F, struct objlist *out);

/* camera.c */
struct camera *parse_camera_body(struct front *F, struct src_loc l);
/* spline.c: after "spline {" */
struct vspline *parse_spline_body(struct front *F, struct src_loc l);

/* ---- small helpers of the hot paths, inline in every file ------------- */

/* the binding b stands for (a by-reference macro parameter: the caller's) */
static inline struct binding *bref(struct binding *b)
{
	while (b && b->ref)
		b = b->ref;
	return b;
}

static inline struct reader *rd_top(struct front *F) { return &F->st.rd[F->st.nrd - 1]; }

static inline const struct token *rd_tokens(struct front *F, const struct reader *r)
{
	return r->kind == RD_MACRO ? r->macro->tok : F->src.files[r->file].tok;
}

/* The tokens of r through r->pos + k exist (or its TK_EOF does). */
static inline void rd_need(struct front *F, const struct reader *r, size_t k)
{
	if (r->pos + k >= F->src.shi && r->kind == RD_FILE && r->file == F->src.sfile)
		stream_fill(F, r->pos + k + 1);
}

static inline int tkw(struct tv t)
{
	return t.t->kind == TK_WORD ? t.t->u.name->kw : KW_NONE;
}

static inline bool tpunct(struct tv t, int ch)
{
	return t.t->kind == TK_PUNCT && t.t->ch == ch;
}

static inline bool is_punct(const struct token *t, int ch)
{
	return t->kind == TK_PUNCT && t->ch == ch;
}

static inline bool is_word(const struct token *t, int kw)
{
	return t->kind == TK_WORD && t->u.name->kw == kw;
}

/* The next token (a parser may hold the last one as its lookahead). */
static inline struct tv next(struct front *F)
{
	struct tv r = next_tok(F);
	F->st.tv_last = r.t;
	return r;
}

/* the objects being read, innermost last */
static inline struct item_cur *cur(struct front *F)
{
	return &F->it.cur[F->it.ncur - 1];
}

static inline void unget(struct front *F, struct tv t)
{
	if (F->st.npush == F->st.cappush) {
		F->st.cappush = F->st.cappush ? F->st.cappush * 2 : 16;
		F->st.push = xrealloc(F->st.push, (size_t)F->st.cappush * sizeof *F->st.push);
	}
	F->st.push[F->st.npush++] = t;
}

static inline struct num parse_sum(struct front *F, int *terms)
{
	struct src_loc l;
	return expr_num(F, START_SUM, terms, &l);
}

static inline bool is_colour_kw(int kw)
{
	switch (kw) {
	case KW_rgb: case KW_rgbf: case KW_rgbt: case KW_rgbft: case KW_srgb: case KW_srgbf:
	case KW_srgbt: case KW_srgbft: case KW_red: case KW_green: case KW_blue: case KW_filter:
	case KW_transmit: case KW_alpha: case KW_color: case KW_colour:
		return true;
	default:
		return false;
	}
}

static inline bool is_num_start(struct tv t)
{
	switch (t.t->kind) {
	case TK_NUM: return true;
	case TK_PUNCT: return t.t->ch == '<' || t.t->ch == '(' || t.t->ch == '+' || t.t->ch == '-' || t.t->ch == '!';
	case TK_WORD: break;
	default: return false;
	}
	if (t.val) /* a spline: S(t); a function: F(...) */
		return t.val->k == V_NUM || t.val->k == V_SPLINE || t.val->k == V_FN;
	switch (tkw(t)) {
	case KW_abs: case KW_acos: case KW_acosh: case KW_asc: case KW_asin: case KW_asinh: case KW_atan:
	case KW_atan2: case KW_atanh: case KW_bitwise_and: case KW_bitwise_or: case KW_bitwise_xor:
	case KW_ceil: case KW_clock: case KW_clock_on: case KW_cos: case KW_cosh: case KW_defined:
	case KW_degrees: case KW_div: case KW_exp: case KW_false: case KW_floor: case KW_int: case KW_ln:
	case KW_log: case KW_max: case KW_min: case KW_mod: case KW_no: case KW_off: case KW_on: case KW_pi:
	case KW_pow: case KW_radians: case KW_rand: case KW_seed: case KW_select: case KW_sin: case KW_sinh:
	case KW_sqrt: case KW_strcmp: case KW_strlen: case KW_tan: case KW_tanh: case KW_true: case KW_val:
	case KW_vdot: case KW_version: case KW_vlength: case KW_yes: case KW_vaxis_rotate: case KW_vcross:
	case KW_vnormalize: case KW_vrotate: case KW_x: case KW_y: case KW_z: case KW_t: case KW_u: case KW_v:
	case KW_dimension_size: case KW_dimensions: case KW_file_exists: case KW_inside: case KW_now:
	case KW_vturbulence: case KW_trace: case KW_min_extent: case KW_max_extent: case KW_sqr:
	case KW_sum: case KW_prod:
		return true;
	default:
		return false;
	}
}

static inline bool is_string_start(struct tv t)
{
	switch (tkw(t)) {
	case KW_str: case KW_concat: case KW_chr: case KW_substr: case KW_strupr: case KW_strlwr:
	case KW_vstr: case KW_datetime:
		return true;
	default:
		break;
	}
	return t.t->kind == TK_STR || (t.val && t.val->k == V_STR);
}

/* A stack of the statement grammar (n entries of size bytes at old, room
 * for *cap) with room for one more: doubled in the compiler's arena, so
 * that an error can leave it as it is. */
static inline void *it_grow(struct front *F, void *old, int n, int *cap, size_t size)
{
	int c;
	void *a;
	if (n < *cap)
		return old;
	c = *cap ? 2 * *cap : 16;
	a = fa(F, (size_t)c * size);
	if (n)
		memcpy(a, old, (size_t)n * size);
	*cap = c;
	return a;
}

#endif
