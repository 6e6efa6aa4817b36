#!/bin/sh
# conformance_honesty.sh - the conformance harness must fail when it should.
#   sh tests/sh/conformance_honesty.sh        (from the repository root; make check)
#
# Runs tests/conformance.sh on a private scenes folder with private output
# folders (the real run and tests/scenes/README.md are not touched), with
# POV-Ray's own picture standing in for strahl's (a copy of the reference, and
# a fresh POV-Ray render through tools/conformance/im_strahl.sh), and shows:
#   - the unspoilt run passes (so the failures below are caused by the faults);
#   - a spoilt picture (STRAHL_CONFORMANCE_PERTURB: a red square, or 4 % too
#     bright) fails, and only that scene fails;
#   - a renderer that writes a wrong picture, crashes, fails or writes nothing fails;
#   - a missing reference and a POV-Ray failure are failures, not skips;
#   - figures that cannot be read, and an empty scenes folder, are failures;
#   - references are cached, and re-rendered when the scene changes.
# The figures come from `$STRAHL compare` when that works, otherwise from the
# ImageMagick stand-in (said so on the output).
set -u
ROOT=${ROOT:-$(pwd)}
cd "$ROOT" || exit 2
STRAHL=${STRAHL:-$ROOT/build/strahl}
IM_SH="$ROOT/tools/conformance/im_strahl.sh"
nbad=0
nok=0
tmp=$(mktemp -d "${TMPDIR:-/tmp}/strahl-honesty.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT INT TERM

check() { # DESCRIPTION CONDITION...
	d=$1; shift
	if "$@"; then nok=$((nok + 1)); else nbad=$((nbad + 1)); echo "NOT OK: $d"; fi
}

mkdir -p "$tmp/scenes" "$tmp/bin"
# the stand-in, runnable whatever its file mode
IM="$tmp/bin/im_strahl"
printf '#!/bin/sh\nexec sh "%s" "$@"\n' "$IM_SH" > "$IM"
chmod +x "$IM"
cat > "$tmp/scenes/ball.scene" <<'EOF'
// strahl: +W64 +H48
// features: sphere, plane
#version 3.7;
global_settings { assumed_gamma 1 }
background { rgb <0.3, 0.4, 0.6> }
camera { location <0, 1.5, -5> look_at <0, 0.8, 0> }
light_source { <4, 6, -5> rgb 1 }
sphere { <0, 1, 0>, 1 pigment { rgb <1, 0.4, 0.2> } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.3 } }
EOF
cat > "$tmp/scenes/boxes.scene" <<'EOF'
// strahl: +W64 +H48 min-psnr=30 max-bad=2
// features: box
#version 3.7;
global_settings { assumed_gamma 1 }
background { rgb <0.3, 0.4, 0.6> }
camera { location <0, 2, -5> look_at <0, 0.5, 0> }
light_source { <4, 6, -5> rgb 1 }
box { <-1.5, 0, -0.5>, <-0.3, 1.2, 0.7> pigment { rgb <0.2, 0.7, 0.9> } }
box { <0.3, 0, -0.5>, <1.5, 0.8, 0.7> rotate y*20 pigment { rgb <0.9, 0.9, 0.2> } }
plane { y, 0 pigment { rgb 0.7 } }
EOF

# Which compare makes the figures: strahl's own when it can compare a picture
# with itself, else the ImageMagick stand-in.
POV_INCLUDE=${POV_INCLUDE:-/usr/share/povray-3.7/include}
(cd "$tmp/scenes" && POVINI="$ROOT/tools/conformance/povray.ini" povray +Iball.scene "+O$tmp/probe.png" \
	-D -GA +W16 +H12) >/dev/null 2>&1
COMPARE=$IM
if [ -x "$STRAHL" ] && [ -s "$tmp/probe.png" ] &&
	"$STRAHL" compare --json "$tmp/probe.png" "$tmp/probe.png" 2>/dev/null | grep -q '"psnr"'; then
	COMPARE=$STRAHL
else
	echo "note: '$STRAHL compare' does not work yet; figures from the ImageMagick stand-in"
fi

# A perfect renderer: it hands back POV-Ray's own reference picture.
cat > "$tmp/bin/perfect" <<EOF
#!/bin/sh
out=""; scene=""
while [ \$# -gt 0 ]; do case \$1 in -o) out=\$2; shift ;; *.scene) scene=\$1 ;; esac; shift; done
cp "$tmp/refs/\$(basename "\$scene" .scene).png" "\$out"
EOF
chmod +x "$tmp/bin/perfect"

# run [VAR=VALUE...]: the harness on the private folders; output in $tmp/out.txt, status in $rc
run() {
	env SCENES_DIR="$tmp/scenes" OUT_DIR="$tmp/conf" REF_DIR="$tmp/refs" STRAHL="$tmp/bin/perfect" \
		STRAHL_COMPARE="$COMPARE" "$@" sh "$ROOT/tests/conformance.sh" build > "$tmp/out.txt" 2>&1
	rc=$?
}
has() { grep -q -e "$1" "$tmp/out.txt"; }
closing() { [ "$(grep -E '^[0-9]+ passed, [0-9]+ failed$' "$tmp/out.txt" | tail -n 1)" = "$1" ]; }
show() { sed 's/^/  | /' "$tmp/out.txt"; }

# 1. control: POV-Ray's picture as strahl's passes
run
check "the unspoilt run passes (exit $rc)" [ "$rc" -eq 0 ]
check "the unspoilt run says 2 passed, 0 failed" closing "2 passed, 0 failed"
check "each scene has a PASS line with its figures" has '^PASS ball .*psnr=.*bad='
check "the report page is written" [ -s "$tmp/conf/index.html" ]
check "the report shows the heat map" grep -q 'ball.diff.png' "$tmp/conf/index.html"
check "the coverage table lists the scene" grep -q '^| ball | sphere, plane | PASS' "$tmp/conf/README.md"
check "a stand-in renderer leaves the scenes' own table alone" [ ! -e "$tmp/scenes/README.md" ]
check "the references are made" has "references: 2 rendered, 0 cached"
run
check "the second run uses the cached references" has "references: 0 rendered, 2 cached"
check "and passes again" closing "2 passed, 0 failed"
run STRAHL="$IM"
check "POV-Ray rendering the scenes again passes too" closing "2 passed, 0 failed"
[ "$nbad" -eq 0 ] || show

# 2. a red square over 2 % of one picture
run STRAHL_CONFORMANCE_PERTURB=ball
check "a spoilt picture fails (exit $rc)" [ "$rc" -ne 0 ]
check "only the spoilt scene fails" closing "1 passed, 1 failed"
check "the FAIL line names the scene and its figures" has '^FAIL ball .*psnr='
check "the page puts the failure first" sh -c "grep -o 'tr id=\"[a-z]*\"' '$tmp/conf/index.html' | head -n 1 | grep -q ball"

# 3. every picture 4 % too bright
run STRAHL_CONFORMANCE_PERTURB=all STRAHL_CONFORMANCE_PERTURB_MODE=brighten
check "a slightly too bright picture fails" closing "0 passed, 2 failed"

# 4. wrong renderers
cat > "$tmp/bin/grey" <<EOF
#!/bin/sh
# writes a flat grey picture of the right size
out=""; while [ \$# -gt 0 ]; do [ "\$1" = -o ] && out=\$2; shift; done
convert -size 64x48 xc:'#808080' "\$out"
EOF
cat > "$tmp/bin/crash" <<'EOF'
#!/bin/sh
kill -SEGV $$
EOF
cat > "$tmp/bin/error" <<'EOF'
#!/bin/sh
echo "ball.scene:3:1: error: something is wrong" >&2
exit 1
EOF
cat > "$tmp/bin/silent" <<'EOF'
#!/bin/sh
exit 0
EOF
cat > "$tmp/bin/garbage" <<'EOF'
#!/bin/sh
echo "no figures here"
exit 0
EOF
chmod +x "$tmp/bin/"*
run STRAHL="$tmp/bin/grey"
check "a wrong picture fails" closing "0 passed, 2 failed"
run STRAHL="$tmp/bin/crash"
check "a crash fails" closing "0 passed, 2 failed"
check "a crash is reported as one" has '^FAIL ball .*crashed'
run STRAHL="$tmp/bin/error"
check "a strahl error fails" closing "0 passed, 2 failed"
check "the error message is quoted" has 'strahl exit 1: ball.scene:3:1: error'
run STRAHL="$tmp/bin/silent"
check "no picture fails" closing "0 passed, 2 failed"
check "no picture is reported" has 'wrote no picture'
run STRAHL="$tmp/nonexistent"
check "a missing strahl fails" closing "0 passed, 2 failed"
run STRAHL_COMPARE="$tmp/bin/garbage"
check "unreadable figures fail" closing "0 passed, 2 failed"
check "unreadable figures are reported" has 'compare gave no figures'

# 5. a missing reference (references.sh not run, picture removed)
rm -f "$tmp/refs/boxes.png"
run SKIP_REFERENCES=1
check "a missing reference fails" closing "1 passed, 1 failed"
check "a missing reference is reported" has '^FAIL boxes .*no reference'

# 6. references are re-rendered when a scene changes (and the lost one comes back)
echo "// changed" >> "$tmp/scenes/ball.scene"
run
check "a changed scene and a lost reference are rendered again" has 'references: 2 rendered, 0 cached'
check "and then pass" closing "2 passed, 0 failed"

# 7. a POV-Ray failure
printf '// strahl: +W64 +H48\n// features: broken\nsphere { 0, }\n' > "$tmp/scenes/broken.scene"
run
check "a POV-Ray failure fails" closing "2 passed, 1 failed"
check "a POV-Ray failure is reported with POV-Ray's message" has "^FAIL broken .*POV-Ray failed: .*Parse Error"
check "its messages are kept" [ -s "$tmp/refs/broken.fail" ]
rm -f "$tmp/scenes/broken.scene"

# 7b. a scene that shows nothing (POV-Ray draws one colour) proves nothing
printf '// strahl: +W64 +H48\n// features: nothing\n#version 3.7;\nbackground { rgb 0.5 }\n' > "$tmp/scenes/flat.scene"
run
check "a one-colour reference fails" has '^FAIL flat .*single colour'
rm -f "$tmp/scenes/flat.scene"

# 8. a scene without its options line
printf 'sphere { 0, 1 }\n' > "$tmp/scenes/noheader.scene"
run
check "a scene without '// strahl:' fails" has '^FAIL noheader .*first line'
rm -f "$tmp/scenes/noheader.scene"

# 9. no scenes at all
run SCENES_DIR="$tmp/empty"
check "an empty scenes folder fails" [ "$rc" -ne 0 ]
check "an empty scenes folder says 0 passed, 1 failed" closing "0 passed, 1 failed"

# 10. strahl itself: where it matches POV-Ray on these two scenes, spoiling
# its picture must make them fail.
if [ -x "$STRAHL" ]; then
	run STRAHL="$STRAHL"
	if [ "$rc" -eq 0 ] && closing "2 passed, 0 failed"; then
		run STRAHL="$STRAHL" STRAHL_CONFORMANCE_PERTURB=boxes
		check "strahl's spoilt picture fails" closing "1 passed, 1 failed"
		check "strahl's spoilt picture is the one that fails" has '^FAIL boxes '
		run STRAHL="$STRAHL" STRAHL_CONFORMANCE_PERTURB=all STRAHL_CONFORMANCE_PERTURB_MODE=brighten
		check "strahl's slightly too bright pictures fail" closing "0 passed, 2 failed"
	else
		echo "note: strahl does not pass the two small scenes yet; its perturbation check is left out:"
		grep -E '^(PASS|FAIL)' "$tmp/out.txt" | sed 's/^/  | /'
	fi
fi

echo "$nok passed, $nbad failed"
[ "$nbad" -eq 0 ]
