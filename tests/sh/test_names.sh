#!/bin/sh
# Tests follow the layout: every unit suite tests/unit/test_NAME.c is named
# after the file it tests (NAME, or NAME_ASPECT, names a src/*/NAME.[ch] or
# grammar/NAME.[yl]), and the suites' shared helpers live in the fixture
# headers (tests/unit/*_fixtures.h, tmpdir.h), not in copies.
set -u
ROOT=${ROOT:-$(pwd)}
cd "$ROOT" || exit 2
fail=0
for t in tests/unit/test_*.c; do
	n=$(basename "$t" .c); n=${n#test_}
	p=$n found=""
	while :; do
		for f in src/*/"$p".c src/*/"$p".h src/"$p".c grammar/"$p".y grammar/"$p".l; do
			[ -e "$f" ] && found=$p
		done
		[ -n "$found" ] && break
		case $p in *_*) p=${p%_*} ;; *) break ;; esac
	done
	[ -n "$found" ] || { echo "test_names: $t names no file of src/ or grammar/"; fail=1; }
done
for h in tests/unit/*.h; do
	case $(basename "$h") in *_fixtures.h|tmpdir.h) ;; *) echo "test_names: $h is not a fixture header (NAME_fixtures.h)"; fail=1 ;; esac
done
# the scratch folder of a suite and the capture of standard error are
# written once (tmpdir.h, app_fixtures.h)
for t in tests/unit/*.c tests/unit/*.h; do
	case $(basename "$t") in tmpdir.h|app_fixtures.h) continue ;; esac
	if grep -q "rm -rf '%s'\"" "$t"; then echo "test_names: $t removes its own scratch folder (use tmpdir.h)"; fail=1; fi
	if grep -q 'dup2(fileno(' "$t"; then echo "test_names: $t captures standard error itself (use app_fixtures.h)"; fail=1; fi
done
[ "$fail" -eq 0 ] && echo "test_names: ok"
exit "$fail"
