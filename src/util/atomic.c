/* atomic.c - temporary output files, renamed into place when complete, and
 * a registry of them that signal handlers and oom_fail() can clean up. */
#include "util/atomic.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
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
static volatile sig_atomic_t signals_seen;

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
}

bool atomic_open(struct atomic_file *af, const char *path, char *err, size_t errlen)
{
	memset(af, 0, sizeof *af);
	af->slot = -1;
	oom_set_cleanup(atomic_cleanup_all);
	af->shown = path;
	if (strcmp(path, "-") == 0) {
		af->fp = stdout;
		af->direct = af->is_stdout = true;
		return true;
	}
	if (path[0] == '\0') {
		put_err(err, errlen, path, ENOENT);
		return false;
	}
	struct stat st;
	bool exists = stat(path, &st) == 0;
	if (exists && S_ISDIR(st.st_mode)) {
		put_err(err, errlen, path, EISDIR);
		return false;
	}
	if (exists && !S_ISREG(st.st_mode)) {
		/* a device, FIFO or socket: write into it as it is */
		af->fp = fopen(path, "wb");
		if (!af->fp) {
			put_err(err, errlen, path, errno);
			return false;
		}
		af->direct = true;
		return true;
	}
	char *resolved = NULL;
	struct stat lst;
	if (exists && lstat(path, &lst) == 0 && S_ISLNK(lst.st_mode))
		resolved = realpath(path, NULL);
	af->target = resolved ? resolved : dup_str(path);

	const char *slash = strrchr(af->target, '/');
	size_t dirlen = slash ? (size_t)(slash - af->target) + 1 : 0;
	const char *base = slash ? slash + 1 : af->target;
	size_t n = dirlen + 1 + strlen(base) + sizeof ".tmpXXXXXX";
	af->temp = malloc(n);
	if (!af->temp)
		oom_fail();
	snprintf(af->temp, n, "%.*s.%s.tmpXXXXXX", (int)dirlen, af->target, base);

	mode_t mode = exists ? (st.st_mode & 07777) : new_file_mode();
	int fd = mkstemp(af->temp);
	if (fd < 0) {
		int e = errno;
		release(af);
		put_err(err, errlen, path, e);
		return false;
	}
	af->slot = registry_add(af->temp);
	if (fchmod(fd, mode) != 0) {
		/* not fatal: the file keeps mkstemp's private mode */
	}
	af->fp = fdopen(fd, "wb");
	if (!af->fp) {
		int e = errno;
		close(fd);
		unlink(af->temp);
		registry_drop(af->slot);
		release(af);
		put_err(err, errlen, path, e);
		return false;
	}
	return true;
}

static void sync_folder(const char *target)
{
	const char *slash = strrchr(target, '/');
	char dir[PATH_MAX];
	if (!slash) {
		strcpy(dir, ".");
	} else {
		size_t n = (size_t)(slash - target);
		if (n == 0)
			n = 1; /* "/name" */
		if (n >= sizeof dir)
			return;
		memcpy(dir, target, n);
		dir[n] = '\0';
	}
	int fd = open(dir, O_RDONLY);
	if (fd >= 0) {
		fsync(fd); /* best effort: some file systems refuse */
		close(fd);
	}
}

bool atomic_commit(struct atomic_file *af, char *err, size_t errlen)
{
	if (!af->fp)
		return false;
	int e = 0;
	if (fflush(af->fp) != 0)
		e = errno ? errno : EIO;
	if (af->is_stdout) {
		af->fp = NULL;
		if (e)
			put_err(err, errlen, af->shown, e);
		return e == 0;
	}
	if (!e && !af->direct && fsync(fileno(af->fp)) != 0 && errno != EINVAL)
		e = errno;
	if (ferror(af->fp) && !e)
		e = EIO;
	errno = 0;
	if (fclose(af->fp) != 0 && !e)
		e = errno ? errno : EIO;
	af->fp = NULL;
	if (!e && !af->direct && rename(af->temp, af->target) != 0)
		e = errno;
	if (e) {
		if (!af->direct)
			unlink(af->temp);
		registry_drop(af->slot);
		put_err(err, errlen, af->shown, e);
		release(af);
		return false;
	}
	registry_drop(af->slot);
	if (!af->direct)
		sync_folder(af->target);
	release(af);
	return true;
}

void atomic_abort(struct atomic_file *af)
{
	if (af->fp && !af->is_stdout)
		fclose(af->fp);
	if (af->temp && !af->direct)
		unlink(af->temp);
	registry_drop(af->slot);
	release(af);
}

static void on_signal(int sig)
{
	if (stop_flag && signals_seen == 0) {
		signals_seen = 1;
		*stop_flag = 1;
		return;
	}
	atomic_cleanup_all();
	_exit(128 + sig);
}

void atomic_install_signal_cleanup(volatile sig_atomic_t *flag)
{
	stop_flag = flag;
	signals_seen = 0;
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_signal;
	sigemptyset(&sa.sa_mask);
	sa.sa_flags = SA_RESTART;
	sigaction(SIGINT, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
	oom_set_cleanup(atomic_cleanup_all);
}
