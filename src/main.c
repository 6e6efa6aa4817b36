/* main.c - the strahl program: which command runs.
 *
 *   strahl render [options] [FILE]        compile and render a picture
 *   strahl FILE.pov|FILE.ini|+SWITCH ...  the same, as POV-Ray's command line
 *   strahl check [options] FILE           compile only: diagnostics
 *   strahl export [-o OUT] FILE           the evaluated scene as flat SDL
 *   strahl compare [options] A B          image metrics
 *   strahl merge -o OUT PIECE...          partial renders into one picture
 *
 * The commands live in src/app/.  Exit status: 0 success, 1 errors in the
 * scene (or images differ), 2 usage errors, 3 I/O or system errors (also a
 * write to standard output that fails), 128 + N stopped by signal N (130
 * SIGINT, 143 SIGTERM).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include "app/app.h"
#include "strahl/cli.h"
#include "util/atomic.h"

#define STRAHL_VERSION "0.1.0"

static void main_help(void)
{
	printf("Usage: %s COMMAND [OPTION]... [FILE]\n"
	       "       %s [OPTION | +SWITCH | KEY=VALUE | FILE.ini[SECTION]]... FILE.pov\n"
	       "strahl compiles POV-Ray scene files and renders them.\n\n"
	       "Commands:\n"
	       "  render [FILE]         render a picture (the built-in demo without FILE)\n"
	       "  check FILE            compile only: diagnostics and exit status\n"
	       "  export FILE           write the evaluated scene as flat POV-Ray SDL\n"
	       "  compare A B           compare two pictures (PSNR, RMSE, heat map)\n"
	       "  merge -o OUT PIECE... put partial renders (+SR +ER ...) together\n\n"
	       "Without a command, the arguments are a POV-Ray command line to render.\n\n"
	       "  -h, --help            show this help ('%s COMMAND --help' for more)\n"
	       "      --version         show the version\n\n"
	       "Exit status: 0 success, 1 errors in the scene or images differ,\n"
	       "2 usage errors, 3 I/O or system errors, 128+N stopped by signal N.\n",
	       progname, progname, progname);
}

/* Does the first argument start a POV-Ray command line (a switch, an INI
 * key or file, a scene file) rather than name a command? */
static bool pov_command_line(const char *a)
{
	struct stat st;
	static const char *const ext[] = { ".pov", ".scene", ".inc", ".ini", ".mcr" };
	if (a[0] == '+' || (a[0] == '-' && a[1]) || strchr(a, '=') || ini_is_arg(a))
		return true;
	if (stat(a, &st) == 0 && !S_ISDIR(st.st_mode))
		return true;
	const char *dot = strrchr(a, '.');
	for (size_t i = 0; dot && i < sizeof ext / sizeof ext[0]; i++)
		if (strcasecmp(dot, ext[i]) == 0)
			return true;
	char buf[4096];
	snprintf(buf, sizeof buf, "%s.pov", a);
	if (stat(buf, &st) == 0)
		return true;
	snprintf(buf, sizeof buf, "%s.ini", a);
	return stat(buf, &st) == 0;
}

int main(int argc, char **argv)
{
	static const struct { const char *name; int (*run)(int, char **); } cmds[] = {
		{ "render", cmd_render }, { "check", cmd_check }, { "export", cmd_export },
		{ "compare", cmd_compare }, { "merge", cmd_merge },
	};
	atomic_install_signal_cleanup(&app_interrupted);
	atexit(app_close_stdout);
	if (argc < 2) {
		main_help();
		return EXIT_USAGE;
	}
	const char *cmd = argv[1];
	if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0 || strcmp(cmd, "help") == 0) {
		main_help();
		return 0;
	}
	if (strcmp(cmd, "--version") == 0 || (strcmp(cmd, "-V") == 0 && argc == 2)) {
		printf("strahl %s\n", STRAHL_VERSION);
		return 0;
	}
	for (size_t i = 0; i < sizeof cmds / sizeof cmds[0]; i++)
		if (strcmp(cmd, cmds[i].name) == 0)
			return app_exit_status(cmds[i].run(argc - 1, argv + 1));
	if (pov_command_line(cmd)) {
		argv[0] = (char *)"render";
		return app_exit_status(cmd_render(argc, argv));
	}
	usage_error(NULL, "unknown command '%s'", cmd);
	return EXIT_USAGE;
}
