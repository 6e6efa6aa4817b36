#!/bin/sh
# samples.sh BUILD [FILTER] - render POV-Ray's own sample scenes with POV-Ray
# 3.7 and with strahl, compare the pictures and report (issue #9).
#
#   BUILD    the build folder: strahl is BUILD/strahl; everything is written
#            under BUILD/samples/ (pov/ is the cache of POV-Ray's pictures,
#            keyed by scene path, mtime and size; strahl/ is redone each run)
#   FILTER   only scenes whose path below the sample folder matches the
#            shell pattern *FILTER* (e.g. "advanced/", "chess"); a filtered
#            run makes no table for tests/samples/README.md
#
# Writes BUILD/samples/index.html and BUILD/samples/README.md (never the work
# tree: after a full run, `make tables` copies the table to tests/samples/).  Prints the summary line and the ranking of
# unmodelled features; a picture that differs gets its cause, when one was
# found, from tests/samples/causes.tsv.  Environment: SAMPLES_DIR (the sample folder),
# SAMPLES_JOBS (2), SAMPLES_W/SAMPLES_H (160x120), SAMPLES_POV_TIMEOUT and
# SAMPLES_TIMEOUT (60 s for POV-Ray and for strahl),
# SAMPLES_MATCH_DB (30), STRAHL (the binary; default BUILD/strahl),
# SAMPLES_LIST (a file of scene paths below the sample folder, one a line:
# only those scenes, like a FILTER).
set -u
case ${1:-} in -h|--help) sed -n '2,/^set -u/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;; esac
if [ $# -lt 1 ] || [ $# -gt 2 ] || [ -z "$1" ]; then
	echo "usage: sh tools/samples.sh BUILD [FILTER]" >&2
	exit 2
fi
build=$1 filter=${2:-}
here=$(cd "$(dirname "$0")" && pwd) || exit 3
top=$(cd "$here/.." && pwd)
case $build in /*) ;; *) build=$(pwd)/$build ;; esac
jobs=${SAMPLES_JOBS:-2}
W=${SAMPLES_W:-160} H=${SAMPLES_H:-120}
thr=${SAMPLES_MATCH_DB:-30}
export SAMPLES_W="$W" SAMPLES_H="$H" SAMPLES_MATCH_DB="$thr"
strahl=${STRAHL:-$build/strahl}

# The sample folder.  POV-Ray's povray.conf lets it read below
# /usr/share/doc/povray/examples, so prefer that spelling of the path.
root=${SAMPLES_DIR:-}
if [ -z "$root" ]; then
	for d in /usr/share/doc/povray/examples /usr/share/povray-3.7/scenes; do
		[ -d "$d" ] && { root=$d; break; }
	done
fi
if [ -z "$root" ] || [ ! -d "$root" ]; then
	echo "samples: no POV-Ray sample scenes (install povray-examples, or set SAMPLES_DIR)" >&2
	exit 3
fi
for t in povray timeout nice identify compare xargs; do
	command -v $t >/dev/null 2>&1 || { echo "samples: '$t' is missing (run tools/bootstrap.sh)" >&2; exit 3; }
done

out=$build/samples
mkdir -p "$out/pov" "$out/strahl" || exit 3
list=$out/scenes.txt
# FILTER is a shell pattern (plain text matches as a substring)
(cd "$root" && find . -name '*.pov' -type f) | sed 's|^\./||' | LC_ALL=C sort |
while IFS= read -r rel; do
	# shellcheck disable=SC2254
	case $rel in *$filter*) ;; *) continue ;; esac
	if [ -n "${SAMPLES_LIST:-}" ]; then
		grep -qxF "$rel" "$SAMPLES_LIST" || continue
	fi
	printf '%s\n' "$rel"
done >"$list"
total=$(wc -l <"$list" | tr -d ' ')
if [ "$total" -eq 0 ]; then
	echo "samples: no scene in $root matches '$filter'" >&2
	exit 2
fi

namefor() { printf '%s' "${1%.pov}" | sed 's|/|__|g'; }

# ---- 1. POV-Ray (cached) ----------------------------------------------
echo "samples: $total scenes from $root; POV-Ray renders those its cache lacks ($jobs at a time, ${SAMPLES_POV_TIMEOUT:-60} s each)"
tr '\n' '\0' <"$list" | xargs -0 -n 1 -P "$jobs" sh "$here/samples/pov_one.sh" "$build" "$root" |
	tee "$out/pov_new.txt"
echo "samples: POV-Ray: $(wc -l <"$out/pov_new.txt" | tr -d ' ') rendered now, the rest from the cache"

# ---- 2. strahl ----------------------------------------------------------
okl=$out/pov_ok.txt
while IFS= read -r rel; do
	n=$(namefor "$rel")
	if [ "$(sed -n 2p "$out/pov/$n.info" 2>/dev/null)" = ok ] && [ -s "$out/pov/$n.png" ]; then
		printf '%s\n' "$rel"
	fi
done <"$list" >"$okl"
nok=$(wc -l <"$okl" | tr -d ' ')
if [ -x "$strahl" ] && [ ! -d "$strahl" ]; then
	echo "samples: strahl: rendering the $nok scenes POV-Ray rendered"
else
	echo "samples: warning: no strahl binary at $strahl; its half is recorded as not-run" >&2
fi
tr '\n' '\0' <"$okl" | STRAHL=$strahl xargs -0 -n 1 -P "$jobs" sh "$here/samples/strahl_one.sh" "$build" "$root"

rmdir "$out/work/pov" "$out/work/strahl" "$out/work" 2>/dev/null

# ---- 3. report ----------------------------------------------------------
tsv=$out/results.tsv
clean() { printf '%s' "$1" | tr '\t\r\n' '   '; }
while IFS= read -r rel; do
	n=$(namefor "$rel")
	info=$out/pov/$n.info res=$out/strahl/$n.result
	pst=$(sed -n 2p "$info" 2>/dev/null)
	hp=0 hs=0 hh=0
	[ -s "$out/pov/$n.png" ] && hp=1
	if [ "$pst" != ok ] || [ $hp = 0 ]; then
		why=$(sed -n 3p "$info" 2>/dev/null)
		[ "$pst" = timeout ] && why="POV-Ray timeout: $why"
		st=skipped-by-povray ps=- ft=- nt=${why:-POV-Ray did not render it}
	elif [ -f "$res" ]; then
		st=$(sed -n 1p "$res") ps=$(sed -n 2p "$res") ft=$(sed -n 3p "$res") nt=$(sed -n 4p "$res")
		case $st in match|differs|rejected|crashed|timeout|not-run) ;;
			*) st=crashed ps=- ft=- nt="no result from the strahl run" ;; esac
	else
		st=crashed ps=- ft=- nt="no result from the strahl run"
	fi
	# a picture that differs: the cause found, from tests/samples/causes.tsv
	if [ "$st" = differs ] && { [ -z "$nt" ] || [ "$nt" = - ]; } && [ -f "$top/tests/samples/causes.tsv" ]; then
		nt=$(awk -F '\t' -v r="$rel" '$1 == r { print $2; exit }' "$top/tests/samples/causes.tsv")
	fi
	if [ "$st" != skipped-by-povray ]; then
		[ -s "$out/strahl/$n.png" ] && hs=1
		[ -s "$out/strahl/$n.heat.png" ] && hh=1
	fi
	printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$rel" "$n" "$st" "${ps:--}" \
		"$(clean "${ft:--}")" "$(clean "${nt:--}")" $hp $hs $hh
done <"$list" >"$tsv"

cmd="make samples"
[ -n "${SAMPLES_LIST:-}" ] && filter="${filter:-list $SAMPLES_LIST}"
[ -z "$filter" ] && [ "$1" = build ] || cmd="sh tools/samples.sh $*"
povver=$(povray --version 2>&1 | awk '/^POV-Ray/ { print $1, $2; exit }')
[ -n "$povver" ] || povver="POV-Ray 3.7"
strahlver=$("$strahl" --version 2>/dev/null | awk 'NF { print; exit }')
[ -n "$strahlver" ] || strahlver="strahl (version unknown)"
awk -v md="$out/README.md" -v html="$out/index.html" -v cmd="$cmd" -v thr="$thr" \
	-v W="$W" -v H="$H" -v povver="$povver" -v strahlver="$strahlver" \
	-v html_rel="build/samples/index.html" -f "$here/samples/report.awk" "$tsv" >"$out/summary.txt" || exit 3
if [ -z "$filter" ]; then
	: > "$out/README.full"   # a whole run: `make tables` may copy README.md to tests/samples/
	echo "samples: wrote $out/index.html and $out/README.md (make tables copies it to tests/samples/README.md)"
else
	rm -f "$out/README.full"
	echo "samples: wrote $out/index.html and $out/README.md (filtered: not a table for tests/samples)"
fi
cat "$out/summary.txt"
