/* atomic.h - output files that appear complete or not at all.
 *
 * atomic_open() writes into an unnamed temporary file (O_TMPFILE) in the
 * target's folder where the file system has it, so that no signal, not even
 * SIGKILL, leaves anything behind; atomic_commit() flushes and fdatasyncs it
 * and links it into place (under the target's name where there is none
 * yet, else under a hidden name renamed over the target).  Elsewhere it
 * creates a hidden ".NAME.tmpXXXXXX" (".strahl.tmpXXXXXX" where NAME is too
 * long for that) in the same folder, registered so that oom_fail() and the
 * signal handlers below remove it, and renames it over the target.
 * atomic_abort() closes and removes the temporary file.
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
	bool unnamed;  /* an O_TMPFILE file, linked in at commit */
	int slot;      /* registry slot, -1 when none */
	char *target;  /* resolved path written at commit */
	char *temp;    /* the hidden name (a template until used when unnamed); NULL when direct */
	const char *shown; /* the path as the caller gave it, for messages */
};

/* Open for writing.  On failure returns false with
 * "cannot write 'PATH': REASON" in err ("Interrupted system call" once a
 * signal has raised the flag). */
bool atomic_open(struct atomic_file *af, const char *path, char *err, size_t errlen);
/* Finish: returns false (and removes the temporary file) on any error,
 * also when a signal raised the flag meanwhile (the old file stays). */
bool atomic_commit(struct atomic_file *af, char *err, size_t errlen);
/* Give up: closes and removes the temporary file.  Safe after a failed open. */
void atomic_abort(struct atomic_file *af);

/* Before the work that makes a file: could path be written?  The folder
 * exists and takes a new file, the name is not too long, the path is not a
 * folder.  false with "cannot write 'PATH': REASON". */
bool atomic_check(const char *path, char *err, size_t errlen);
/* Are a and b (both existing) one file, by device and inode? */
bool atomic_same_file(const char *a, const char *b);

/* Handlers for SIGHUP SIGINT SIGTERM SIGQUIT SIGUSR1 SIGUSR2 SIGALRM;
 * SIGPIPE and SIGXFSZ are ignored, so a closed pipe or a file size limit
 * is a write error (EPIPE, EFBIG) that the writer reports.  A signal while
 * no atomic file is open and polling is on (the default) sets *flag (the
 * renderer and the compiler poll it and stop); a second one, one while a
 * file is being written, or any when flag is NULL, removes every
 * registered temporary file and calls _exit(128+sig).  Also registers the
 * out-of-memory cleanup hook. */
void atomic_install_signal_cleanup(volatile sig_atomic_t *flag);
/* Polling off: a signal exits at once (for commands that poll nothing). */
void atomic_signal_polling(bool on);
/* The number of the first signal caught, 0 when none. */
int atomic_signal_seen(void);
/* Remove every registered temporary file (async-signal-safe). */
void atomic_cleanup_all(void);

#endif
