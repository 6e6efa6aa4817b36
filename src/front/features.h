/* features.h - which POV-Ray features a scene uses (strahl check
 * --features): every feature keyword the token stream delivers, its first
 * location, and whether strahl models it.  Recording is on only when
 * compile_opts.features is set; the list lands in compile_result. */
#ifndef STRAHL_FRONT_FEATURES_H
#define STRAHL_FRONT_FEATURES_H

#include <stdbool.h>
#include <stdio.h>

#include "strahl/compile.h"

struct front;
struct token;

/* The token stream's hook: t was just read from a file or macro body.
 * Cheap when recording is off; a keyword is looked up in an index. */
void feature_seen(struct front *F, const struct token *t);

/* The table: for keyword kw, its kind ("shape", "pattern" ...) and whether
 * strahl models it; false when kw is not a feature keyword. */
bool feature_info(int kw, const char **kind, bool *modelled);
/* The same for kw as a pattern inside a normal { } block. */
bool feature_info_in_normal(int kw, const char **kind, bool *modelled);

/* Write r's list in the contract of strahl(1), one feature a line:
 * NAME TAB KIND TAB "modelled"|"not modelled" TAB FILE:LINE:COL */
void feature_print(FILE *out, const struct compile_result *r);

#endif
