/* cli.h - subcommands implemented outside src/main.c.  Each takes the
 * subcommand's own argv (argv[0] is its name) and returns the exit status. */
#ifndef STRAHL_CLI_H
#define STRAHL_CLI_H

/* strahl compare [options] A B: 0 compared (and matched, when --min-psnr or
 * --max-bad were given), 1 did not match, 2 usage error, 3 unreadable file,
 * different sizes, or an output picture that could not be written. */
int cmd_compare(int argc, char **argv);

#endif
