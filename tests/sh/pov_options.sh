#!/bin/sh
# The README and strahl(1) list exactly the POV-Ray switches and INI keys
# that strahl knows, as `strahl render --pov-options` prints them; and each
# one does what the list says: an honoured key is taken without a warning,
# an ignored one with a warning naming it, a refused one is an error naming it.
set -u
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
sh "$ROOT/tools/pov_options.sh" "$STRAHL" readme > "$T/readme.want"
sed -n '/^<!-- pov-options begin -->$/,/^<!-- pov-options end -->$/p' "$ROOT/README.md" | grep '^| `' > "$T/readme.got"
diff "$T/readme.want" "$T/readme.got" > "$T/d" || { echo "FAIL: README's table differs from --pov-options:"; head -n 10 "$T/d"; fails=$((fails + 1)); }
sh "$ROOT/tools/pov_options.sh" "$STRAHL" man > "$T/man.want"
sed -n '/^\.\\" pov-options begin$/,/^\.\\" pov-options end$/p' "$ROOT/man/strahl.1" | sed '1d;$d' > "$T/man.got"
diff "$T/man.want" "$T/man.got" > "$T/d" || { echo "FAIL: strahl.1's table differs from --pov-options:"; head -n 10 "$T/d"; fails=$((fails + 1)); }
[ "$(wc -l < "$T/readme.want")" -ge 60 ] || { echo "FAIL: the table is short"; fails=$((fails + 1)); }

cd "$T" || exit 1
cat > s.pov <<'SC'
camera { location <0, 0, -3> look_at 0 }
light_source { <2, 4, -3> color rgb 1 }
sphere { 0, 1 pigment { rgb 1 } }
SC
# a value each key takes
value() {
	case $1 in
	Width|Height) echo 8 ;;
	Input_File_Name) echo s.pov ;;
	Output_File_Name) echo out ;;
	Output_File_Type) echo N ;;
	Output_to_File) echo off ;;
	Bits_Per_Color) echo 8 ;;
	Antialias_Threshold|Jitter_Amount) echo 0.3 ;;
	Antialias_Gamma) echo 2.5 ;;
	Antialias_Depth|Sampling_Method|Work_Threads) echo 2 ;;
	Quality) echo 9 ;;
	Library_Path) echo "$T" ;;
	Declare) echo N=1 ;;
	Render_Block_Size) echo 16 ;;
	Initial_Frame|Final_Frame|Subset_Start_Frame|Subset_End_Frame) echo 1 ;;
	Initial_Clock|Final_Clock|Clock) echo 0 ;;
	Start_Column|Start_Row) echo 1 ;;
	End_Column|End_Row) echo 1.0 ;;
	*_File) echo stream.txt ;;
	Display|Pause_When_Done) echo off ;;
	*_Command) echo "echo hi" ;;
	*) echo on ;;
	esac
}
"$STRAHL" render --pov-options > list
n=0
while read -r key sw cls note; do
	n=$((n + 1))
	v=$(value "$key")
	"$STRAHL" +W8 +H6 -F s.pov "$key=$v" > out 2> err; rc=$?
	case $cls in
	honoured)
		if [ "$rc" != 0 ] || grep -q 'warning: .*ignored' err; then
			echo "FAIL: $key=$v (honoured): exit $rc"; sed 's/^/  | /' err | head -n 3; fails=$((fails + 1)); fi ;;
	ignored)
		if [ "$rc" != 0 ] || ! grep -q "warning: '$key=$v' ignored" err; then
			echo "FAIL: $key=$v (ignored): exit $rc, no warning"; sed 's/^/  | /' err | head -n 3; fails=$((fails + 1)); fi ;;
	refused)
		if [ "$rc" != 2 ] || ! grep -q "error: '$key=$v' is not supported by strahl" err; then
			echo "FAIL: $key=$v (refused): exit $rc"; sed 's/^/  | /' err | head -n 3; fails=$((fails + 1)); fi ;;
	*) echo "FAIL: $key: class '$cls'"; fails=$((fails + 1)) ;;
	esac
	# the switch reads as the key does
	if [ "$sw" != - ] && [ "$cls" != honoured ]; then
		"$STRAHL" +W8 +H6 -F s.pov "+$sw" > out 2> err; rc2=$?
		[ "$rc2" = "$rc" ] || { echo "FAIL: +$sw: exit $rc2, $key=$v exit $rc"; fails=$((fails + 1)); }
	fi
done < list
# an unknown key is a warning, an unknown switch an error naming it
"$STRAHL" +W8 +H6 -F s.pov Frobnicate=3 2> err || { echo "FAIL: an unknown key is an error"; fails=$((fails + 1)); }
grep -q "unknown INI key 'Frobnicate'" err || { echo "FAIL: no warning for an unknown key"; fails=$((fails + 1)); }
"$STRAHL" +W8 +H6 -F s.pov +ZZ 2> err; rc=$?
[ "$rc" = 2 ] && grep -q "'+ZZ'" err || { echo "FAIL: an unknown switch: exit $rc"; fails=$((fails + 1)); }
[ "$fails" -eq 0 ] && echo "pov_options: ok ($n keys)"
[ "$fails" -eq 0 ]
