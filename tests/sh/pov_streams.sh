#!/bin/sh
# pov_streams.sh - where the stream files go and what +V/-V show, against
# POV-Ray 3.7 itself: a stream file named alone goes beside the picture
# (+Osub/x.png +GDd.txt: sub/d.txt; -F: here), a name with a folder is
# refused as POV-Ray refuses it; +V shows the progress off a terminal too
# (POV-Ray's "Rendered N of M pixels"), -V shows none.
set -u
STRAHL=${STRAHL:-build/strahl}
case $STRAHL in /*) ;; *) STRAHL=$(pwd)/$STRAHL ;; esac
T=$(mktemp -d /tmp/strahl-streams-XXXXXX) || exit 1
trap 'rm -rf "$T"' EXIT
cd "$T" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
cat > s.pov <<'SC'
#version 3.7;
global_settings { assumed_gamma 1 }
#debug "hello\n"
camera { location -3 * z look_at 0 }
light_source { <2, 4, -3> rgb 1 }
sphere { 0, 1 pigment { rgb 1 } }
SC
have_pov=false
command -v povray >/dev/null 2>&1 && have_pov=true
# where each renderer leaves the file: case-name switches...
where() {
	name=$1; shift
	for r in pov st; do
		rm -rf "$r" && mkdir -p "$r/sub" && cp s.pov "$r/" || exit 1
		if [ $r = pov ]; then
			$have_pov || continue
			(cd $r && povray -D +W8 +H8 "$@" s.pov > log 2>&1; echo $? > rc)
		else
			(cd $r && "$STRAHL" +W8 +H8 "$@" s.pov > log 2>&1; echo $? > rc)
		fi
		(cd $r && find . -name '*.txt' | sort > files)
	done
	if $have_pov; then
		cmp -s pov/files st/files || fail "$name: povray wrote $(tr '\n' ' ' < pov/files), strahl $(tr '\n' ' ' < st/files)"
		if [ "$(cat pov/rc)" = 0 ] && [ "$(cat st/rc)" != 0 ]; then fail "$name: strahl failed: $(head -2 st/log)"; fi
		if [ "$(cat pov/rc)" != 0 ] && [ "$(cat st/rc)" = 0 ]; then fail "$name: strahl accepted what povray refuses"; fi
	fi
}
where "beside the picture" +Osub/x.png +GDd.txt
[ -f st/sub/d.txt ] && grep -q hello st/sub/d.txt || fail "+Osub/x.png +GDd.txt: no sub/d.txt with the #debug text"
where "folder output" +Osub/ +GDd.txt
[ -f st/sub/d.txt ] || fail "+Osub/ +GDd.txt: no sub/d.txt"
where "no picture" -F +GDd.txt
[ -f st/d.txt ] || fail "-F +GDd.txt: no ./d.txt"
where "a folder in the name" +Osub/x.png +GDsub/d.txt
[ "$(cat st/rc)" = 2 ] && grep -q "stream file 'sub/d.txt'" st/log || fail "+GDsub/d.txt: not refused: $(head -1 st/log)"
where "Debug_File" +Osub/x.png Debug_File=dd.txt
[ -f st/sub/dd.txt ] || fail "Debug_File=dd.txt: no sub/dd.txt"
# +V / -V: the progress with +V (not a terminal here), none with -V
progress() { "$STRAHL" +W64 +H64 -F "$@" s.pov 2>&1 >/dev/null | tr '\r' '\n' | grep -c 'rays/s'; }
[ "$(progress +V)" -ge 1 ] || fail "+V: no progress line off a terminal"
[ "$(progress -V)" = 0 ] || fail "-V: a progress line"
[ "$(progress)" = 0 ] || fail "no +V, not a terminal: a progress line"
if $have_pov; then
	[ "$(povray -D +W64 +H64 -F +V s.pov 2>&1 | tr '\r' '\n' | grep -c '^Rendered')" -ge 1 ] &&
		[ "$(povray -D +W64 +H64 -F -V s.pov 2>&1 | tr '\r' '\n' | grep -c '^Rendered')" = 0 ] ||
		fail "povray's +V/-V are not what this test assumes"
fi
[ "$fails" -eq 0 ] && echo "pov_streams: ok"
exit "$fails"
