/* test_atomic.c - temporary output files: commit, abort, and cleanup on
 * signals and out of memory. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <dirent.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "util/arena.h"
#include "util/atomic.h"

#include "tmpdir.h"

static int entries(void)
{
	DIR *d = opendir(tmpdir);
	int n = 0;
	struct dirent *e;
	while (d && (e = readdir(d)))
		if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
			n++;
	if (d)
		closedir(d);
	return n;
}

/* the first line of the file at path is want */
static void assert_file_says(const char *path, const char *want)
{
	FILE *fp = fopen(path, "r");
	char buf[64] = "";
	assert_non_null(fp);
	assert_non_null(fgets(buf, sizeof buf, fp));
	fclose(fp);
	assert_string_equal(buf, want);
}

/* The hidden named temporary file (where O_TMPFILE is missing). */
static void named_temp(bool on)
{
	if (on)
		setenv("STRAHL_TMPFILE", "0", 1);
	else
		unsetenv("STRAHL_TMPFILE");
}

static void clear_dir(void)
{
	char cmd[600];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'/* '%s'/.[!.]*", tmpdir, tmpdir);
	assert_int_equal(system(cmd), 0);
}

static void atomic_commit__complete_file__appears_under_target_name(void **state)
{
	(void)state;
	clear_dir();
	named_temp(true);
	struct atomic_file af;
	char err[256];
	char target[256];
	snprintf(target, sizeof target, "%s", path_in("out.bin"));
	assert_true(atomic_open(&af, target, err, sizeof err));
	named_temp(false);
	assert_non_null(af.temp);
	assert_false(af.unnamed);
	assert_non_null(strstr(af.temp, "/.out.bin.tmp"));
	fputs("payload", af.fp);
	assert_int_equal(access(target, F_OK), -1); /* not there before commit */
	assert_true(atomic_commit(&af, err, sizeof err));
	assert_file_says(target, "payload");
	assert_int_equal(entries(), 1);
}

static void atomic_abort__after_writing__removes_temp_and_keeps_old(void **state)
{
	(void)state;
	clear_dir();
	char target[256];
	snprintf(target, sizeof target, "%s", path_in("keep.bin"));
	FILE *fp = fopen(target, "w");
	fputs("old", fp);
	fclose(fp);
	struct atomic_file af;
	char err[256];
	named_temp(true);
	assert_true(atomic_open(&af, target, err, sizeof err));
	named_temp(false);
	fputs("new", af.fp);
	assert_int_equal(entries(), 2);
	atomic_abort(&af);
	assert_int_equal(entries(), 1);
	assert_file_says(target, "old");
}

static void atomic_cleanup_all__registered_temp__is_removed(void **state)
{
	(void)state;
	clear_dir();
	struct atomic_file af;
	char err[256];
	named_temp(true);
	assert_true(atomic_open(&af, path_in("x.bin"), err, sizeof err));
	named_temp(false);
	assert_int_equal(entries(), 1);
	atomic_cleanup_all();
	assert_int_equal(entries(), 0);
	atomic_abort(&af); /* harmless afterwards */
	assert_int_equal(entries(), 0);
}

static volatile sig_atomic_t stop;

/* With no file open the first SIGINT only raises the flag (the renderer
 * stops); while a file is written the next removes it and exits 130. */
static void signal_cleanup__sigint_while_writing__removes_temp_and_exits_130(void **state)
{
	(void)state;
	clear_dir();
	fflush(NULL);
	pid_t pid = fork();
	assert_true(pid >= 0);
	if (pid == 0) {
		atomic_install_signal_cleanup(&stop);
		raise(SIGINT);
		if (!stop)
			_exit(11);
		stop = 0;
		struct atomic_file af;
		char err[256];
		named_temp(true);
		if (!atomic_open(&af, path_in("render.png"), err, sizeof err))
			_exit(10);
		fputs("partial", af.fp);
		fflush(af.fp);
		if (access(af.temp, F_OK) != 0)
			_exit(12);
		raise(SIGINT);
		_exit(13); /* not reached */
	}
	int st = 0;
	assert_int_equal(waitpid(pid, &st, 0), pid);
	assert_true(WIFEXITED(st));
	assert_int_equal(WEXITSTATUS(st), 130);
	assert_int_equal(entries(), 0);
}

static void signal_cleanup__sigterm_without_flag__exits_at_once(void **state)
{
	(void)state;
	clear_dir();
	fflush(NULL);
	pid_t pid = fork();
	assert_true(pid >= 0);
	if (pid == 0) {
		atomic_install_signal_cleanup(NULL);
		struct atomic_file af;
		char err[256];
		if (!atomic_open(&af, path_in("render.exr"), err, sizeof err))
			_exit(10);
		raise(SIGTERM);
		_exit(13);
	}
	int st = 0;
	assert_int_equal(waitpid(pid, &st, 0), pid);
	assert_true(WIFEXITED(st));
	assert_int_equal(WEXITSTATUS(st), 128 + SIGTERM);
	assert_int_equal(entries(), 0);
}

/* A signal that raised the flag while the file was written (the signal
 * came from another thread's view): commit refuses, the old file stays. */
static void atomic_commit__after_the_flag__keeps_the_old_file(void **state)
{
	(void)state;
	clear_dir();
	fflush(NULL);
	pid_t pid = fork();
	assert_true(pid >= 0);
	if (pid == 0) {
		atomic_install_signal_cleanup(&stop);
		FILE *fp = fopen(path_in("keep.png"), "w");
		fputs("old", fp);
		fclose(fp);
		struct atomic_file af;
		char err[256];
		if (!atomic_open(&af, path_in("keep.png"), err, sizeof err))
			_exit(10);
		fputs("new", af.fp);
		stop = 1;
		if (atomic_commit(&af, err, sizeof err))
			_exit(11);
		if (!strstr(err, "Interrupted"))
			_exit(12);
		_exit(0);
	}
	int st = 0;
	assert_int_equal(waitpid(pid, &st, 0), pid);
	assert_true(WIFEXITED(st));
	assert_int_equal(WEXITSTATUS(st), 0);
	assert_int_equal(entries(), 1);
	assert_file_says(path_in("keep.png"), "old");
}

/* O_TMPFILE (ext4, tmpfs, xfs, btrfs have it): nothing in the folder until
 * commit, nothing after SIGKILL. */
static void atomic_open__unnamed__nothing_in_the_folder_until_commit(void **state)
{
	(void)state;
	clear_dir();
	struct atomic_file af;
	char err[256];
	assert_true(atomic_open(&af, path_in("u.png"), err, sizeof err));
	if (!af.unnamed) {
		atomic_abort(&af);
		skip(); /* this file system has no O_TMPFILE */
	}
	fputs("data", af.fp);
	assert_int_equal(entries(), 0);
	assert_true(atomic_commit(&af, err, sizeof err));
	assert_int_equal(entries(), 1);
	/* again over the existing file: replaced, still one entry */
	assert_true(atomic_open(&af, path_in("u.png"), err, sizeof err));
	fputs("more", af.fp);
	assert_true(atomic_commit(&af, err, sizeof err));
	assert_int_equal(entries(), 1);
	assert_file_says(path_in("u.png"), "more");
	fflush(NULL);
	pid_t pid = fork();
	assert_true(pid >= 0);
	if (pid == 0) {
		if (!atomic_open(&af, path_in("u.png"), err, sizeof err))
			_exit(10);
		fputs("partial", af.fp);
		fflush(af.fp);
		raise(SIGKILL);
		_exit(13);
	}
	int st = 0;
	assert_int_equal(waitpid(pid, &st, 0), pid);
	assert_true(WIFSIGNALED(st));
	assert_int_equal(entries(), 1);
}

static void atomic_check__before_the_work__says_why(void **state)
{
	(void)state;
	clear_dir();
	char err[512] = "", p[600], want[700];
	assert_true(atomic_check(path_in("fine.png"), err, sizeof err));
	assert_int_equal(entries(), 0);
	snprintf(p, sizeof p, "%s/none/x.png", tmpdir);
	assert_false(atomic_check(p, err, sizeof err));
	snprintf(want, sizeof want, "cannot write '%s': No such file or directory", p);
	assert_string_equal(err, want);
	assert_false(atomic_check(tmpdir, err, sizeof err));
	assert_non_null(strstr(err, "Is a directory"));
	char name[300];
	memset(name, 'n', 299);
	name[299] = 0;
	snprintf(p, sizeof p, "%s/", tmpdir);
	strncat(p, name, sizeof p - strlen(p) - 1);
	assert_false(atomic_check(p, err, sizeof err));
	assert_non_null(strstr(err, "File name too long"));
	assert_true(atomic_check("-", err, sizeof err));
	assert_true(atomic_check("/dev/null", err, sizeof err));
}

static void atomic_same_file__by_inode__not_by_name(void **state)
{
	(void)state;
	clear_dir();
	char a[300], b[300];
	snprintf(a, sizeof a, "%s", path_in("s.pov"));
	snprintf(b, sizeof b, "%s", path_in("link.png"));
	FILE *fp = fopen(a, "w");
	fputs("x", fp);
	fclose(fp);
	assert_int_equal(link(a, b), 0);
	assert_true(atomic_same_file(a, b));
	assert_int_equal(unlink(b), 0);
	assert_false(atomic_same_file(a, b)); /* b does not exist */
	assert_false(atomic_same_file("-", a));
}

static void oom_fail__during_write__removes_temp(void **state)
{
	(void)state;
	clear_dir();
	fflush(NULL);
	pid_t pid = fork();
	assert_true(pid >= 0);
	if (pid == 0) {
		struct atomic_file af;
		char err[256];
		if (!freopen("/dev/null", "w", stderr))
			_exit(9);
		named_temp(true);
		if (!atomic_open(&af, path_in("big.png"), err, sizeof err))
			_exit(10);
		oom_fail();
	}
	int st = 0;
	assert_int_equal(waitpid(pid, &st, 0), pid);
	assert_true(WIFEXITED(st));
	assert_int_equal(WEXITSTATUS(st), 3);
	assert_int_equal(entries(), 0);
}

static void atomic_open__dash__writes_standard_output(void **state)
{
	(void)state;
	struct atomic_file af;
	char err[256];
	assert_true(atomic_open(&af, "-", err, sizeof err));
	assert_ptr_equal(af.fp, stdout);
	assert_null(af.temp);
	assert_true(atomic_commit(&af, err, sizeof err));
}

static void atomic_open__missing_folder__says_why(void **state)
{
	(void)state;
	struct atomic_file af;
	char err[256] = "";
	char p[300];
	snprintf(p, sizeof p, "%s/none/x.png", tmpdir);
	assert_false(atomic_open(&af, p, err, sizeof err));
	char want[400];
	snprintf(want, sizeof want, "cannot write '%s': No such file or directory", p);
	assert_string_equal(err, want);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(atomic_commit__complete_file__appears_under_target_name),
		cmocka_unit_test(atomic_abort__after_writing__removes_temp_and_keeps_old),
		cmocka_unit_test(atomic_cleanup_all__registered_temp__is_removed),
		cmocka_unit_test(signal_cleanup__sigint_while_writing__removes_temp_and_exits_130),
		cmocka_unit_test(atomic_commit__after_the_flag__keeps_the_old_file),
		cmocka_unit_test(atomic_open__unnamed__nothing_in_the_folder_until_commit),
		cmocka_unit_test(atomic_check__before_the_work__says_why),
		cmocka_unit_test(atomic_same_file__by_inode__not_by_name),
		cmocka_unit_test(signal_cleanup__sigterm_without_flag__exits_at_once),
		cmocka_unit_test(oom_fail__during_write__removes_temp),
		cmocka_unit_test(atomic_open__dash__writes_standard_output),
		cmocka_unit_test(atomic_open__missing_folder__says_why),
	};
	return cmocka_run_group_tests(tests, make_dir, remove_dir);
}
