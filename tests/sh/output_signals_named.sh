#!/bin/sh
# output_signals_named.sh - output_signals.sh's cases with the hidden named
# temporary file (STRAHL_TMPFILE=0, as where the file system has no
# O_TMPFILE): SIGHUP SIGQUIT SIGUSR1 SIGALRM SIGINT while writing remove it.
SIGNAL_NAMED=1
. "$(dirname "$0")/output_signals.sh"
