/* atomic.h - output files that appear complete or not at all.
 *
 * atomic_open() creates a temporary file beside the target (".NAME.tmpXXXXXX"
 * in the same folder, so rename() cannot cross file systems) and registers
 * it; atomic_commit() flushes, fsyncs, closes and renames it over the target;
 * atomic_abort() closes and removes it.  A registered temporary file is also
 * removed by oom_fail() and by the signal handler below.
 *
 * Targets that exist but are not regular files (/dev/null, /dev/full, a
 * FIFO, /dev/stdout) are written directly: renaming over them would replace
 * a device node.  The path "-" means standard output.  Symbolic links are
 * followed, so the file they point at is replaced and the link stays. */
#ifndef STRAHL_UTIL_ATOMIC_H
#define STRAHL_UTIL_ATOMIC_H

#include <signal.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

struct atomic_file {
	FILE *fp;
	bool direct;   /* writing straight into a non-regular target */
	bool is_stdout; /* path "-" */
	int slot;      /* registry slot, -1 when none */
	char *target;  /* resolved path written at commit */
	char *temp;    /* temporary path; NULL when direct */
	const char *shown; /* the path as the caller gave it, for messages */
};

/* Open for writing.  On failure returns false with
 * "cannot write 'PATH': REASON" in err. */
bool atomic_open(struct atomic_file *af, const char *path, char *err, size_t errlen);
/* Finish: returns false (and removes the temporary file) on any error. */
bool atomic_commit(struct atomic_file *af, char *err, size_t errlen);
/* Give up: closes and removes the temporary file.  Safe after a failed open. */
void atomic_abort(struct atomic_file *af);

/* Install SIGINT/SIGTERM handlers.  The first signal sets *flag (the
 * renderer polls it and stops); a second one, or the first when flag is
 * NULL, removes every registered temporary file and calls _exit(128+sig).
 * Also registers the out-of-memory cleanup hook. */
void atomic_install_signal_cleanup(volatile sig_atomic_t *flag);
/* Remove every registered temporary file (async-signal-safe). */
void atomic_cleanup_all(void);

#endif
