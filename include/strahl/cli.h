/* cli.h - the commands of the strahl program (the application layer,
 * src/app).  Each takes the command's own argv (argv[0] is its name) and
 * returns the exit status: 0 success, 1 errors in the scene (or pictures
 * differ), 2 usage errors, 3 I/O or system errors, 130 interrupted (main
 * turns it into 128 + the signal's number, app_exit_status). */
#ifndef STRAHL_CLI_H
#define STRAHL_CLI_H

/* strahl render [options, POV-Ray switches, INI keys and files] [FILE]. */
int cmd_render(int argc, char **argv);
/* strahl check [options] FILE: compile only. */
int cmd_check(int argc, char **argv);
/* strahl export [-o OUT] FILE: the evaluated scene as flat SDL. */
int cmd_export(int argc, char **argv);
/* strahl compare [options] A B: 0 compared (and matched, when --min-psnr or
 * --max-bad were given), 1 did not match, 2 usage error, 3 unreadable file,
 * different sizes, or an output picture that could not be written. */
int cmd_compare(int argc, char **argv);
/* strahl merge -o OUT PIECE...: partial renders into the whole picture. */
int cmd_merge(int argc, char **argv);

#endif
