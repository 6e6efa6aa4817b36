#!/bin/sh
# Regenerates tests/fuzz/sdl.dict (libFuzzer -dict= and afl-fuzz -x format)
# from the reserved-word table in src/front/keywords.c, plus the directives
# and the punctuation of the language.  Run from the repository root.
set -u
{
	echo '# SDL keywords, generated from src/front/keywords.c, plus directives and punctuation'
	sed -n '/names\[KW_COUNT\]/,/^};/p' src/front/keywords.c | grep -o '"[a-z_0-9]*"' |
		sed 's/^"\(.*\)"$/kw_\1="\1"/'
	for d in declare local macro end if ifdef ifndef else elseif while for switch case range \
		break include version default undef error warning debug fopen fclose read write; do
		echo "dir_$d=\"#$d\""
	done
	i=0
	for p in '{' '}' '<' '>' '(' ')' ',' ';' '=' '+' '-' '*' '/' '"' '.' '?' ':' '!=' '<=' '>=' \
		'&' '|' '//' '/*' '*/' '1e999' '0.5' '-1' '#declare A=' '<0,0,0>' 'x' 'y' 'z'; do
		i=$((i + 1))
		printf 'p%d="%s"\n' $i "$(printf '%s' "$p" | sed 's/\\/\\\\/g; s/"/\\"/g')"
	done
} > tests/fuzz/sdl.dict
