#!/bin/sh
# POV-Ray command lines (forms from POV-Ray's documentation and example INI
# files) given to povray and to strahl, each in a fresh copy of the same
# folder: the same files must be written under the same names, and each
# picture must match (PSNR >= 40 dB by strahl compare; anti-aliasing with
# full jitter is random in POV-Ray, so those forms say -J).  The formats other
# than PNG and OpenEXR are tried when this strahl writes them.
set -u
command -v povray >/dev/null 2>&1 || { echo "pov_cmdline: povray is not installed"; exit 1; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0 forms=0
mkdir -p "$T/src/sub"
cat > "$T/src/g.pov" <<'SC'
#version 3.7;
global_settings { assumed_gamma 1 }
#ifndef (R) #declare R = 1; #end
camera { location <0, 0, -3> look_at 0 }
light_source { <2, 3, -4> color rgb 1 }
sphere { <clock, 0, 0>, R pigment { rgb <1, 0.5, 0.2> } }
background { rgb <0.1, 0.2, 0.6> }
#debug "debug text\n"
SC
sed 's/sphere { <clock, 0, 0>/sphere { <clock - 0.5, 0, 0>/' "$T/src/g.pov" > "$T/src/anim.pov"
cat > "$T/src/low.ini" <<'INI'
; a quick test render
Input_File_Name=g.pov
Width=32   ; pixels
Height=24
Antialias=Off
INI
cat > "$T/src/sec.ini" <<'INI'
Input_File_Name = "g.pov"
Output_File_Name=pic
[Small]
Width=24
Height=18
[Big]
Width=48
Height=36
Antialias=On
Antialias_Threshold=0.2
+J
INI
cat > "$T/src/anim.ini" <<'INI'
Antialias=On
Antialias_Threshold=0.3
Antialias_Depth=3
Jitter=off
Input_File_Name=anim.pov
Width=16
Height=12
Initial_Frame=1
Final_Frame=4
Initial_Clock=0
Final_Clock=1
Cyclic_Animation=on
Pause_when_Done=off
INI
: > "$T/empty.ini"
POVINI=$T/empty.ini
export POVINI

# form ARGS...: run both programs on ARGS in fresh copies of src; povray
# runs in the background (it mostly waits), the results are checked at the end
form() {
	forms=$((forms + 1))
	d=$T/f$forms
	mkdir -p "$d"
	printf '%s\n' "$*" > "$d/args"
	cp -rp "$T/src" "$d/p"
	cp -rp "$T/src" "$d/s"
	(cd "$d/p" && povray -D "$@" >/dev/null 2>"$d/p.err"; echo $? > "$d/p.rc") &
	(cd "$d/s" && "$STRAHL" "$@" >/dev/null 2>"$d/s.err"; echo $? > "$d/s.rc")
}

check_form() {
	d=$1
	args=$(cat "$d/args")
	prc=$(cat "$d/p.rc") src=$(cat "$d/s.rc")
	if [ "$prc" -ne 0 ] || [ "$src" -ne 0 ]; then
		echo "FAIL: '$args': povray exit $prc, strahl exit $src"; sed 's/^/  | /' "$d/s.err" | head -n 4
		fails=$((fails + 1)); return
	fi
	pf=$(cd "$d/p" && find . -type f -newer "$T/empty.ini" | sort)
	sf=$(cd "$d/s" && find . -type f -newer "$T/empty.ini" | sort)
	if [ "$pf" != "$sf" ]; then
		echo "FAIL: '$args': povray wrote [$(echo $pf)], strahl [$(echo $sf)]"; fails=$((fails + 1)); return
	fi
	for f in $pf; do
		case $f in *.txt|*.out)
			# a stream file: the #debug text in both
			if grep -q 'debug text' "$d/p/$f" && ! grep -q 'debug text' "$d/s/$f"; then
				echo "FAIL: '$args': $f lacks the #debug text"; fails=$((fails + 1))
			fi
			continue ;;
		esac
		if ! "$STRAHL" compare --quiet --min-psnr 40 "$d/p/$f" "$d/s/$f"; then
			echo "FAIL: '$args': $f differs:"; "$STRAHL" compare "$d/p/$f" "$d/s/$f" 2>&1 | sed 's/^/  | /' | head -n 4
			fails=$((fails + 1))
		fi
	done
}
# the sources are older than anything the programs write
touch -d '-10 seconds' "$T/src"/* "$T/src/sub"
touch -d '-5 seconds' "$T/empty.ini"

form g.pov +W32 +H24
form +W32 +H24 g.pov
form +Ig +W32 +H24
form +Ig.pov +W32 +H24 +Oout
form +W32 +Ig.pov +H24 +Oout.png
form +Ig.pov +W32 +H24 +Oout.PNG
form +Ig.pov +W32 +H24 +Osub/
form g.pov Width=32 Height=24
form g.pov Width=32 Height=24 Antialias=on Antialias_Threshold=0.1
form g.pov +w32 +h24 +a0.1 +r2 -j
form g.pov +W32 +H24 +A0.1 +AM2 +R2
form g.pov +W32 +H24 +A0.3 +J0.5
form g.pov +W32 +H24 +FE
form g.pov +W32 +H24 +FE +Oz.png
form g.pov +W32 +H24 -F
form g.pov +W32 +H24 Output_to_File=off
form g.pov +W32 +H24 +FN16
form g.pov +W32 +H24 +UA
form g.pov +W32 +H24 Declare=R=0.5
form g.pov +W32 +H24 +K0.5
form g.pov +W32 +H24 +Q5
form -GA g.pov +W32 +H24
form -V g.pov +W32 +H24 -GD
form g.pov +W32 +H24 +GDdbg.txt
form g.pov +W32 +H24 Debug_File=true
form g.pov +W32 +H24 +GAall.txt
form low.ini
form low
form low.ini +W40
form 'sec.ini[Small]'
form 'sec.ini[big]'
form +W40 'sec.ini[Big]'
form anim.pov +W16 +H12 +KFF3
form anim.pov +W16 +H12 +KFI3 +KFF12 +SF10 +EF12 +Ofr
form anim.pov +W16 +H12 +KFF4 +KC +KI0 +KF2
form anim.ini
form anim.ini Final_Frame=2 +Osub/
form g.pov +W32 +H24 +SR10 +ER20
form g.pov +W32 +H24 +SC0.25 +EC0.5
form g.pov +W32 +H24 +SC5 +EC20 +SR0.5
form g.pov +W32 +H24 Start_Row=3 End_Row=0.5 Start_Column=0.1
if (cd "$T" && "$STRAHL" src/g.pov +W2 +H2 +FT +Oprobe >/dev/null 2>&1); then
	for t in T C P H B J; do form g.pov +W32 +H24 +F$t; done
	form g.pov +W32 +H24 +FT +Ox.tga
	form g.pov +W32 +H24 +FJ +Oj.jpeg
else
	echo "pov_cmdline: this strahl writes PNG and OpenEXR only: +FT +FC +FP +FH +FB +FJ not tried"
fi
wait
i=1
while [ "$i" -le "$forms" ]; do check_form "$T/f$i"; i=$((i + 1)); done
# the clock and declared numbers as POV-Ray hands them to the scene: 32-bit
# floats (frame 6 of 1..51 has clock 0.1f, so ceil(clock*10-5) is -3), a
# declare and clock_delta printed with 6 digits
mkdir -p "$T/clk" && cd "$T/clk" || exit 1
cat > clk.pov <<'SC'
#version 3.7;
#debug concat(str(clock, 0, 12), " ", str(ceil(clock * 10 - 5), 0, 0), " ", str(floor(clock * 10 - 5), 0, 0), " ",
	str(clock_delta, 0, 12), " ", str(final_clock, 0, 12), " ", str(X, 0, 12), "\n")
SC
povray -D -F +W4 +H4 +KFI1 +KFF51 +SF6 +EF6 Declare=X=0.123456789 +GDp.txt +Iclk.pov >/dev/null 2>&1
"$STRAHL" -F +W4 +H4 +KFI1 +KFF51 +SF6 +EF6 Declare=X=0.123456789 +GDs.txt clk.pov >/dev/null 2>&1
if [ ! -s p.txt ] || ! cmp -s p.txt s.txt; then
	echo "FAIL: clock and Declare values: povray '$(cat p.txt 2>/dev/null)', strahl '$(cat s.txt 2>/dev/null)'"
	fails=$((fails + 1))
fi
cd "$T" || exit 1
echo "pov_cmdline: $forms forms, $fails failed"
[ "$fails" -eq 0 ]
