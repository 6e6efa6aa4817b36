#!/bin/sh
# pov_one.sh BUILD ROOT REL - render one sample scene with POV-Ray 3.7 into
# the cache BUILD/samples/pov/NAME.{png,info}, unless the cache already holds
# a picture (or a failure) for this scene path, mtime and size.  Prints a
# line for each scene it renders.
#
# NAME.info, four lines: cache key (scene path, mtime:size, picture size),
# ok|failed|timeout, seconds or the reason, the time limit used.
# Environment: SAMPLES_W, SAMPLES_H (160x120), SAMPLES_POV_TIMEOUT (60 s),
# POV_INCLUDE (/usr/share/povray-3.7/include).
set -u
build=$1 root=$2 rel=$3
W=${SAMPLES_W:-160} H=${SAMPLES_H:-120} T=${SAMPLES_POV_TIMEOUT:-60}
inc=${POV_INCLUDE:-/usr/share/povray-3.7/include}

scene=$root/$rel
dir=$(dirname "$scene")
name=$(printf '%s' "${rel%.pov}" | sed 's|/|__|g')
cache=$build/samples/pov
info=$cache/$name.info
key="$scene $(stat -c %Y:%s "$scene") ${W}x$H"

if [ -f "$info" ] && [ "$(sed -n 1p "$info")" = "$key" ]; then
	st=$(sed -n 2p "$info")
	case $st in
	ok) [ -s "$cache/$name.png" ] && exit 0 ;;
	timeout) [ "$(sed -n 4p "$info")" = "$T" ] && exit 0 ;;  # a new limit: try again
	*) exit 0 ;;
	esac
fi

# POV-Ray may only write into '.' and /tmp (povray.conf): render in a
# scratch folder of our own; the scene folder and the include folder are
# on the library path, so the scene's local includes resolve.
work=$build/samples/work/pov/$name.$$
rm -rf "$work" && mkdir -p "$work" || exit 1
start=$(date +%s)
(cd "$work" && exec nice -n 19 timeout -k 5 "$T" povray +I"$scene" +Oout.png \
	+W"$W" +H"$H" -D +FN8 +WT1 +L"$dir" +L"$inc" >log.txt 2>&1 </dev/null)
rc=$?
secs=$(( $(date +%s) - start ))
if [ $rc -eq 124 ] || [ $rc -eq 137 ]; then
	st=timeout reason="POV-Ray did not finish within ${T} s"
elif [ $rc -eq 0 ] && [ -s "$work/out.png" ]; then
	st=ok reason=$secs
else
	# POV-Ray's own message: the first error line, without file paths.
	reason=$(tr '\r' '\n' <"$work/log.txt" | awk '
		# Messages "File \047PATH\047 line N: Parse Error: ..." are wrapped
		# at 80 columns (continuation lines start with a space).  The
		# reason: the first real parse error, else the first "Cannot ..."
		# among the possible ones, else the fatal line.
		function flush() {
			if (r == "") return
			gsub(/[ \t]+/, " ", r); sub(/^File \047([^\047]*\/)?/, "", r); sub(/\047 line /, ":", r)
			if (r ~ /Parse Error/ && r !~ /Possible Parse Error/) { if (e == "") e = r }
			else if (r ~ /Possible Parse Error: Cannot/) { if (c == "") c = r }
			r = ""
		}
		/^ / && r != "" { r = r $0; next }
		{ flush() }
		/^File \047/ { r = $0; next }
		/Fatal|Error:|error:/ && f == "" { f = $0 }
		END { flush(); m = e != "" ? e : c != "" ? c : f; gsub(/[ \t]+/, " ", m); print m }')
	case $reason in
		'') if [ $rc -gt 128 ]; then reason="POV-Ray died of signal $((rc - 128))"
		    elif [ $rc -eq 0 ]; then reason="POV-Ray wrote no picture"
		    else reason="POV-Ray failed (exit $rc)"; fi ;;
	esac
	st=failed
	[ -f "${scene%.pov}.ini" ] && reason="$reason (the scene comes with an .ini file, which is not read)"
fi
mkdir -p "$cache"
if [ $st = ok ]; then
	mv -f "$work/out.png" "$cache/$name.png" || exit 1
else
	rm -f "$cache/$name.png"
	cp "$work/log.txt" "$cache/$name.log" 2>/dev/null
fi
printf "%s\n%s\n%s\n%s\n" "$key" "$st" "$reason" "$T" >"$info.tmp" && mv -f "$info.tmp" "$info"
rm -rf "$work"
printf '  povray  %-50s %s\n' "$rel" "$([ $st = ok ] && echo "ok, $secs s" || echo "$st")"
exit 0
