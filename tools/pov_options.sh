#!/bin/sh
# pov_options.sh - the table of POV-Ray's switches and INI keys that strahl
# knows (strahl render --pov-options), as the README's markdown rows or as
# strahl(1)'s man rows; tests/sh/pov_options.sh checks that both documents
# hold exactly these rows.
#   sh tools/pov_options.sh STRAHL readme|man
set -u
"$1" render --pov-options | awk -v fmt="$2" '
{
	key = $1; sw = $2; cls = $3
	note = $0; sub(/^[^ ]+ +[^ ]+ +[^ ]+ +/, "", note)
	if (fmt == "readme") {
		printf "| `%s` | %s | %s | %s |\n", key, sw == "-" ? "" : "`+" sw "`", cls, note
	} else {
		gsub(/-/, "\\-", note); gsub(/-/, "\\-", key)
		printf ".TP\n.B %s%s\n%s: %s\n", key, sw == "-" ? "" : " \\fR(+" sw ")\\fP", cls, note
	}
}'
