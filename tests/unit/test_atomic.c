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
	struct atomic_file af;
	char err[256];
	char target[256];
	snprintf(target, sizeof target, "%s", path_in("out.bin"));
	assert_true(atomic_open(&af, target, err, sizeof err));
	assert_non_null(af.temp);
	assert_non_null(strstr(af.temp, "/.out.bin.tmp"));
	fputs("payload", af.fp);
	assert_int_equal(access(target, F_OK), -1); /* not there before commit */
	assert_true(atomic_commit(&af, err, sizeof err));
	FILE *fp = fopen(target, "r");
	assert_non_null(fp);
	char buf[16] = "";
	assert_non_null(fgets(buf, sizeof buf, fp));
	fclose(fp);
	assert_string_equal(buf, "payload");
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
	assert_true(atomic_open(&af, target, err, sizeof err));
	fputs("new", af.fp);
	assert_int_equal(entries(), 2);
	atomic_abort(&af);
	assert_int_equal(entries(), 1);
	fp = fopen(target, "r");
	char buf[8] = "";
	assert_non_null(fgets(buf, sizeof buf, fp));
	fclose(fp);
	assert_string_equal(buf, "old");
}

static void atomic_cleanup_all__registered_temp__is_removed(void **state)
{
	(void)state;
	clear_dir();
	struct atomic_file af;
	char err[256];
	assert_true(atomic_open(&af, path_in("x.bin"), err, sizeof err));
	assert_int_equal(entries(), 1);
	atomic_cleanup_all();
	assert_int_equal(entries(), 0);
	atomic_abort(&af); /* harmless afterwards */
	assert_int_equal(entries(), 0);
}

static volatile sig_atomic_t stop;

/* First SIGINT only raises the flag; the second removes the temporary
 * file and exits with 130. */
static void signal_cleanup__second_sigint__removes_temp_and_exits_130(void **state)
{
	(void)state;
	clear_dir();
	fflush(NULL);
	pid_t pid = fork();
	assert_true(pid >= 0);
	if (pid == 0) {
		atomic_install_signal_cleanup(&stop);
		struct atomic_file af;
		char err[256];
		if (!atomic_open(&af, path_in("render.png"), err, sizeof err))
			_exit(10);
		fputs("partial", af.fp);
		fflush(af.fp);
		raise(SIGINT);
		if (!stop)
			_exit(11);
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
		cmocka_unit_test(signal_cleanup__second_sigint__removes_temp_and_exits_130),
		cmocka_unit_test(signal_cleanup__sigterm_without_flag__exits_at_once),
		cmocka_unit_test(oom_fail__during_write__removes_temp),
		cmocka_unit_test(atomic_open__dash__writes_standard_output),
		cmocka_unit_test(atomic_open__missing_folder__says_why),
	};
	return cmocka_run_group_tests(tests, make_dir, remove_dir);
}
