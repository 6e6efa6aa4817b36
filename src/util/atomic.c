/* atomic.c - output files that appear complete or not at all: an unnamed
 * temporary file (O_TMPFILE) linked into place when complete where the
 * file system has it, else a hidden named one renamed into place; a
 * registry of the named ones that the signal handlers and oom_fail()
 * remove. */
#define _GNU_SOURCE /* O_TMPFILE, linkat's AT_EMPTY_PATH */
#include "util/atomic.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "util/arena.h"

#ifndef PATH_MAX
#define PATH_MAX 4096
#endif

/* The registry: plain static storage so a signal handler can read it.  A
 * slot's path is written completely before its flag is raised. */
#define ATOMIC_SLOTS 8
static struct {
	volatile sig_atomic_t live;
	char path[PATH_MAX];
} registry[ATOMIC_SLOTS];

static volatile sig_atomic_t *stop_flag;
static volatile sig_atomic_t polling = 1;  /* a signal may only raise *stop_flag */
static volatile sig_atomic_t signal_first; /* the first signal's number */
static volatile sig_atomic_t open_files;   /* atomic files being written */
static volatile sig_atomic_t critical;     /* creating or committing a file */
static volatile sig_atomic_t pending;      /* a signal that came meanwhile */

static int registry_add(const char *path)
{
	size_t n = strlen(path);
	if (n >= PATH_MAX)
		return -1;
	for (int i = 0; i < ATOMIC_SLOTS; i++) {
		if (!registry[i].live) {
			memcpy(registry[i].path, path, n + 1);
			registry[i].live = 1;
			return i;
		}
	}
	return -1;
}

static void registry_drop(int slot)
{
	if (slot >= 0 && slot < ATOMIC_SLOTS)
		registry[slot].live = 0;
}

void atomic_cleanup_all(void)
{
	for (int i = 0; i < ATOMIC_SLOTS; i++) {
		if (registry[i].live) {
			unlink(registry[i].path);
			registry[i].live = 0;
		}
	}
}

/* ---- signals ------------------------------------------------------------ */

/* What a signal does (async-signal-safe): while a file is created or
 * committed, wait for that to finish; while a render or compile polls the
 * flag and no file is open, raise it; else remove every temporary file
 * and exit with 128 + the signal. */
static void dispatch(int sig)
{
	if (!signal_first)
		signal_first = sig;
	if (critical) {
		pending = sig;
		return;
	}
	if (stop_flag && polling && !*stop_flag && open_files == 0) {
		*stop_flag = 1;
		return;
	}
	atomic_cleanup_all();
	if (open_files > 0) {
		static const char msg[] = "strahl: interrupted by a signal while writing; no file was changed\n";
		if (write(2, msg, sizeof msg - 1) < 0) {
			/* nothing more to do */
		}
	}
	_exit(128 + sig);
}

static void enter_critical(void)
{
	critical = 1;
}

static void leave_critical(void)
{
	critical = 0;
	if (pending) {
		int sig = pending;
		pending = 0;
		dispatch(sig);
	}
}

static void on_signal(int sig)
{
	dispatch(sig);
}

void atomic_install_signal_cleanup(volatile sig_atomic_t *flag)
{
	static const int caught[] = { SIGHUP, SIGINT, SIGTERM, SIGQUIT, SIGUSR1, SIGUSR2, SIGALRM };
	stop_flag = flag;
	signal_first = 0;
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_signal;
	sigemptyset(&sa.sa_mask);
	sa.sa_flags = SA_RESTART;
	for (size_t i = 0; i < sizeof caught / sizeof caught[0]; i++)
		sigaction(caught[i], &sa, NULL);
	/* a closed pipe and a file size limit (ulimit -f) become write errors
	 * (EPIPE, EFBIG) that the writer reports, instead of killing */
	sa.sa_handler = SIG_IGN;
	sigaction(SIGPIPE, &sa, NULL);
	sigaction(SIGXFSZ, &sa, NULL);
	oom_set_cleanup(atomic_cleanup_all);
}

void atomic_signal_polling(bool on)
{
	polling = on;
}

int atomic_signal_seen(void)
{
	return signal_first;
}

/* ---- helpers ------------------------------------------------------------- */

static void put_err(char *err, size_t errlen, const char *path, int e)
{
	if (err && errlen)
		snprintf(err, errlen, "cannot write '%s': %s", path, strerror(e));
}

static char *dup_str(const char *s)
{
	size_t n = strlen(s) + 1;
	char *p = malloc(n);
	if (!p)
		oom_fail();
	return memcpy(p, s, n);
}

static mode_t new_file_mode(void)
{
	mode_t m = umask(0);
	umask(m);
	return (mode_t)(0666 & ~m);
}

static void release(struct atomic_file *af)
{
	free(af->target);
	free(af->temp);
	af->target = af->temp = NULL;
	af->fp = NULL;
	af->slot = -1;
	af->unnamed = false;
}

/* The folder of path: "." for a bare name, "/" for "/name". */
static bool folder_of(const char *path, char *dir, size_t n)
{
	const char *slash = strrchr(path, '/');
	size_t len = slash ? (size_t)(slash - path) : 1;
	if (slash && len == 0)
		len = 1;
	if (len >= n)
		return false;
	memcpy(dir, slash ? path : ".", len);
	dir[len] = '\0';
	return true;
}

static long name_max(const char *dir)
{
	long n = pathconf(dir, _PC_NAME_MAX);
	return n > 0 ? n : 255;
}

/* The hidden temporary name beside target, ending in "XXXXXX":
 * ".NAME.tmpXXXXXX", or ".strahl.tmpXXXXXX" where that would be longer
 * than a name may be. */
static char *temp_name(const char *target)
{
	char dir[PATH_MAX];
	const char *slash = strrchr(target, '/');
	size_t dirlen = slash ? (size_t)(slash - target) + 1 : 0;
	const char *base = slash ? slash + 1 : target;
	if (!folder_of(target, dir, sizeof dir))
		strcpy(dir, ".");
	bool fits = (long)(strlen(base) + sizeof ".tmpXXXXXX") <= name_max(dir);
	size_t n = dirlen + 1 + (fits ? strlen(base) : sizeof "strahl") + sizeof ".tmpXXXXXX";
	char *t = malloc(n);
	if (!t)
		oom_fail();
	snprintf(t, n, "%.*s.%s.tmpXXXXXX", (int)dirlen, target, fits ? base : "strahl");
	return t;
}

/* O_TMPFILE in dir with a way to link it (/proc/self/fd), or -1.
 * STRAHL_TMPFILE=0 in the environment turns it off (the named fallback's
 * tests use it). */
static int open_unnamed(const char *dir)
{
#ifdef O_TMPFILE
	const char *env = getenv("STRAHL_TMPFILE");
	if (env && strcmp(env, "0") == 0)
		return -1;
	int fd = open(dir, O_TMPFILE | O_WRONLY | O_CLOEXEC, 0600);
	if (fd < 0)
		return -1;
	char proc[64];
	snprintf(proc, sizeof proc, "/proc/self/fd/%d", fd);
	if (access(proc, F_OK) != 0) {
		close(fd);
		return -1;
	}
	return fd;
#else
	(void)dir;
	return -1;
#endif
}

/* ---- open, commit, abort ----------------------------------------------------- */

/* A device, FIFO, socket or standard output: written as it is. */
static bool open_direct(struct atomic_file *af, const char *path, char *err, size_t errlen)
{
	if (strcmp(path, "-") == 0) {
		af->fp = stdout;
		af->is_stdout = true;
	} else if (!(af->fp = fopen(path, "wb"))) {
		put_err(err, errlen, path, errno);
		return false;
	}
	af->direct = true;
	open_files++;
	return true;
}

bool atomic_open(struct atomic_file *af, const char *path, char *err, size_t errlen)
{
	memset(af, 0, sizeof *af);
	af->slot = -1;
	oom_set_cleanup(atomic_cleanup_all);
	af->shown = path;
	if (stop_flag && *stop_flag) {
		put_err(err, errlen, path, EINTR);
		return false;
	}
	if (path[0] == '\0') {
		put_err(err, errlen, path, ENOENT);
		return false;
	}
	struct stat st;
	bool exists = strcmp(path, "-") != 0 && stat(path, &st) == 0;
	if (exists && S_ISDIR(st.st_mode)) {
		put_err(err, errlen, path, EISDIR);
		return false;
	}
	if (strcmp(path, "-") == 0 || (exists && !S_ISREG(st.st_mode)))
		return open_direct(af, path, err, errlen);
	char *resolved = NULL;
	struct stat lst;
	if (exists && lstat(path, &lst) == 0 && S_ISLNK(lst.st_mode))
		resolved = realpath(path, NULL);
	af->target = resolved ? resolved : dup_str(path);
	af->temp = temp_name(af->target);
	mode_t mode = exists ? (st.st_mode & 07777) : new_file_mode();
	char dir[PATH_MAX];
	int fd = folder_of(af->target, dir, sizeof dir) ? open_unnamed(dir) : -1;
	int e = 0;
	enter_critical();
	if (fd >= 0) {
		af->unnamed = true;
	} else {
		fd = mkstemp(af->temp);
		e = errno;
		if (fd >= 0)
			af->slot = registry_add(af->temp);
	}
	if (fd >= 0)
		open_files++;
	leave_critical();
	if (fd < 0) {
		release(af);
		put_err(err, errlen, path, e);
		return false;
	}
	if (fchmod(fd, mode) != 0) {
		/* not fatal: the file keeps its private mode */
	}
	af->fp = fdopen(fd, "wb");
	if (!af->fp) {
		e = errno;
		close(fd);
		if (!af->unnamed)
			unlink(af->temp);
		registry_drop(af->slot);
		open_files--;
		release(af);
		put_err(err, errlen, path, e);
		return false;
	}
	return true;
}

/* Fill the "XXXXXX" at the end of name with letters. */
static void fill_template(char *name, unsigned seed)
{
	static const char abc[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
	size_t n = strlen(name);
	for (size_t i = n - 6; i < n; i++) {
		seed = seed * 1103515245u + 12345u;
		name[i] = abc[(seed >> 16) % (sizeof abc - 1)];
	}
}

/* Give the unnamed file fd the name target: directly where target does not
 * exist, else under a hidden name renamed over it. */
static int link_unnamed(struct atomic_file *af, int fd)
{
	char proc[64];
	snprintf(proc, sizeof proc, "/proc/self/fd/%d", fd);
	if (linkat(AT_FDCWD, proc, AT_FDCWD, af->target, AT_SYMLINK_FOLLOW) == 0)
		return 0;
	if (errno != EEXIST)
		return errno;
	struct timespec ts;
	clock_gettime(CLOCK_REALTIME, &ts);
	unsigned seed = (unsigned)getpid() * 2654435761u ^ (unsigned)ts.tv_nsec;
	for (int tries = 0; tries < 100; tries++) {
		fill_template(af->temp, seed + (unsigned)tries * 7919u);
		af->slot = registry_add(af->temp);
		if (linkat(AT_FDCWD, proc, AT_FDCWD, af->temp, AT_SYMLINK_FOLLOW) == 0) {
			if (rename(af->temp, af->target) == 0)
				return 0;
			int e = errno;
			unlink(af->temp);
			return e;
		}
		int e = errno;
		registry_drop(af->slot);
		af->slot = -1;
		if (e != EEXIST)
			return e;
	}
	return EEXIST;
}

/* The named or unnamed temporary file into place: 0 or an errno. */
static int put_in_place(struct atomic_file *af, int fd)
{
	if (stop_flag && *stop_flag)
		return EINTR;
	if (af->unnamed)
		return link_unnamed(af, fd);
	return rename(af->temp, af->target) == 0 ? 0 : errno;
}

bool atomic_commit(struct atomic_file *af, char *err, size_t errlen)
{
	if (!af->fp)
		return false;
	int e = 0;
	errno = 0;
	if (fflush(af->fp) != 0)
		e = errno ? errno : EIO;
	if (af->direct) {
		if (ferror(af->fp) && !e)
			e = EIO;
		if (!af->is_stdout && fclose(af->fp) != 0 && !e)
			e = errno ? errno : EIO;
		if (af->is_stdout)
			clearerr(stdout); /* reported here, not again at exit */
		af->fp = NULL;
		open_files--;
		if (e)
			put_err(err, errlen, af->shown, e);
		return e == 0;
	}
	/* the data (and the size that reading it needs) on the disk before
	 * the name points at it: fdatasync, not fsync, since no other metadata
	 * bears on that.  The folder is not synced after the link: that would
	 * only make the new name itself survive a power loss, which nothing
	 * promises (complete or absent is the promise), and it cost a second
	 * flush of 1 to 4 ms on every small render */
	if (!e && fdatasync(fileno(af->fp)) != 0 && errno != EINVAL)
		e = errno;
	if (ferror(af->fp) && !e)
		e = EIO;
	/* a copy of the descriptor keeps the unnamed file for linkat after
	 * fclose has said whether closing failed */
	int keep = af->unnamed ? dup(fileno(af->fp)) : -1;
	if (af->unnamed && keep < 0 && !e)
		e = errno;
	errno = 0;
	if (fclose(af->fp) != 0 && !e)
		e = errno ? errno : EIO;
	af->fp = NULL;
	enter_critical();
	if (!e)
		e = put_in_place(af, keep);
	if (e && !af->unnamed)
		unlink(af->temp);
	registry_drop(af->slot);
	open_files--;
	leave_critical();
	if (keep >= 0)
		close(keep);
	if (e) {
		put_err(err, errlen, af->shown, e);
		release(af);
		return false;
	}
	release(af);
	return true;
}

void atomic_abort(struct atomic_file *af)
{
	bool was_open = af->fp != NULL;
	if (af->fp && !af->is_stdout)
		fclose(af->fp);
	if (af->is_stdout)
		clearerr(stdout); /* the caller reports the failure */
	if (af->temp && !af->direct && !af->unnamed)
		unlink(af->temp);
	registry_drop(af->slot);
	if (was_open)
		open_files--;
	release(af);
}

/* ---- before the work ---------------------------------------------------------- */

bool atomic_check(const char *path, char *err, size_t errlen)
{
	if (strcmp(path, "-") == 0)
		return true;
	if (path[0] == '\0') {
		put_err(err, errlen, path, ENOENT);
		return false;
	}
	struct stat st;
	if (stat(path, &st) == 0) {
		if (S_ISDIR(st.st_mode)) {
			put_err(err, errlen, path, EISDIR);
			return false;
		}
		if (!S_ISREG(st.st_mode)) {
			if (access(path, W_OK) != 0) {
				put_err(err, errlen, path, errno);
				return false;
			}
			return true;
		}
	}
	char dir[PATH_MAX];
	const char *slash = strrchr(path, '/');
	const char *base = slash ? slash + 1 : path;
	if (strlen(path) >= PATH_MAX || !folder_of(path, dir, sizeof dir) ||
	    (long)strlen(base) > name_max(dir)) {
		put_err(err, errlen, path, ENAMETOOLONG);
		return false;
	}
	if (stat(dir, &st) != 0) {
		put_err(err, errlen, path, errno);
		return false;
	}
	if (!S_ISDIR(st.st_mode)) {
		put_err(err, errlen, path, ENOTDIR);
		return false;
	}
	int fd = open_unnamed(dir); /* the truest test: the file the write makes */
	if (fd >= 0) {
		close(fd);
		return true;
	}
	if (access(dir, W_OK | X_OK) != 0) {
		put_err(err, errlen, path, errno);
		return false;
	}
	return true;
}

bool atomic_same_file(const char *a, const char *b)
{
	struct stat sa, sb;
	if (!a || !b || strcmp(a, "-") == 0 || strcmp(b, "-") == 0)
		return false;
	if (stat(a, &sa) != 0 || stat(b, &sb) != 0)
		return false;
	return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino && S_ISREG(sa.st_mode);
}
