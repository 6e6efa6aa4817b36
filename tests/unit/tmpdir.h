/* tmpdir.h - a scratch folder for a test program: make_dir and remove_dir
 * as cmocka group setup/teardown, path_in(NAME) for a file in it, and
 * count_hidden() for the temporary files a failed write must not leave. */
#ifndef STRAHL_TESTS_TMPDIR_H
#define STRAHL_TESTS_TMPDIR_H

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char tmpdir[256];

static inline int make_dir(void **state)
{
	(void)state;
	snprintf(tmpdir, sizeof tmpdir, "/tmp/strahl-test-XXXXXX");
	return mkdtemp(tmpdir) ? 0 : -1;
}

static inline int remove_dir(void **state)
{
	(void)state;
	char cmd[600];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
	return system(cmd) == 0 ? 0 : -1;
}

/* NAME in the scratch folder (four results live at once) */
static inline const char *path_in(const char *name)
{
	static char buf[4][400];
	static int k;
	k = (k + 1) & 3;
	snprintf(buf[k], sizeof buf[k], "%s/%s", tmpdir, name);
	return buf[k];
}

/* Files in the scratch folder whose name starts with '.' (temporary files). */
static inline int count_hidden(void)
{
	DIR *d = opendir(tmpdir);
	int n = 0;
	struct dirent *e;
	while (d && (e = readdir(d)))
		if (e->d_name[0] == '.' && strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
			n++;
	if (d)
		closedir(d);
	return n;
}

#endif
