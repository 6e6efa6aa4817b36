/* objquery.h - the app layer's answers to the front end's parse-time
 * questions (strahl/compile.h struct compile_query): trace(), inside(),
 * min_extent()/max_extent(), vturbulence(), function calls. */
#ifndef STRAHL_APP_OBJQUERY_H
#define STRAHL_APP_OBJQUERY_H

#include <stddef.h>

#include "strahl/compile.h"

struct oq_entry;
struct oq_fn;

/* the objects lowered for trace() and inside(), one compilation's, and
 * the functions lowered for calls while the scene is read */
struct objquery {
	struct oq_entry *e;
	size_t n, cap;
	struct oq_fn *fn;
	size_t nfn;
};

/* q's callbacks into co->query (q must live until objquery_release) */
void objquery_install(struct objquery *q, struct compile_opts *co);
/* after the compilation: everything q holds goes, co->query is cleared */
void objquery_release(struct objquery *q, struct compile_opts *co);

#endif
