#!/bin/sh
# The job-system examples of the README ("Beyond one machine") and
# examples/jobs/, run for real: the GNU parallel block and the make -j block
# as the README has them (with strahl and the make fragment from this
# build), the Slurm job-array scripts' bodies with SLURM_ARRAY_TASK_ID set by
# a loop (no Slurm here).  Each result is byte for byte what one strahl
# render writes.  GNU parallel is installed by the bootstrap: without it
# this test fails.
set -u
cd "$ROOT"
fail() { echo "FAIL: $*"; exit 1; }
command -v parallel >/dev/null 2>&1 || fail "GNU parallel missing (tools/bootstrap.sh installs it)"
T=$(mktemp -d "${TMPDIR:-/tmp}/strahl-jobs.XXXXXX")
trap 'rm -rf "$T"' EXIT
mkdir "$T/bin"
ln -s "$STRAHL" "$T/bin/strahl"
PATH="$T/bin:$PATH"
export PATH

# the fenced block after the N-th "<!-- tests/sh/jobs.sh runs this block -->"
block() {
	awk -v want="$1" '
		/^<!-- tests\/sh\/jobs.sh runs this block -->$/ { n++; next }
		n == want && /^```/ { if (inb) exit; inb = 1; next }
		n == want && inb { print }' README.md
}
scene() {
	cat <<'EOF'
#version 3.7;
camera { location <0, 1, -4> look_at 0 }
light_source { <3, 5, -4> color rgb 1 }
sphere { <clock * 2 - 1, 0, 0>, 0.7 pigment { rgb <1, clock, 0.2> } finish { phong 0.6 } }
plane { y, -1 pigment { checker rgb 1 rgb 0.2 } }
EOF
}
same_dirs() { # reference folder, folder, what
	[ "$(ls "$1")" = "$(ls "$2")" ] || fail "$3: wrote '$(ls "$2" | tr '\n' ' ')', strahl render '$(ls "$1" | tr '\n' ' ')'"
	for f in "$1"/*; do
		cmp -s "$f" "$2/$(basename "$f")" || fail "$3: $(basename "$f") differs from strahl render's"
	done
}

# references: the animation and the picture of one strahl render each
mkdir "$T/ref" "$T/ref/frames"
scene > "$T/ref/scene.pov"
(cd "$T/ref" && strahl render --quiet +W320 +H240 +KFI1 +KFF8 +Oframes/anim scene.pov &&
	strahl render --quiet +W320 +H240 -o picture.png scene.pov) || fail "reference renders"

# ---- GNU parallel ---------------------------------------------------------------
b=$(block 1)
printf '%s\n' "$b" | grep -q '^parallel ' || fail "no GNU parallel block in the README"
mkdir "$T/par"
scene > "$T/par/scene.pov"
(cd "$T/par" && printf '%s\n' "$b" | sh -e) > "$T/par.log" 2>&1 || fail "the README's parallel block: $(cat "$T/par.log")"
same_dirs "$T/ref/frames" "$T/par/frames" "GNU parallel, frames"
[ "$(ls "$T/par/tiles" | wc -l)" = 8 ] || fail "GNU parallel, tiles: $(ls "$T/par/tiles")"
cmp -s "$T/ref/picture.png" "$T/par/picture.png" || fail "GNU parallel, tiles merged: not strahl render's picture"

# ---- make -j ----------------------------------------------------------------------
b=$(block 2)
printf '%s\n' "$b" | grep -q 'strahl_animation' || fail "no make block in the README"
mkdir "$T/make"
scene > "$T/make/scene.pov"
printf '%s\n' "$b" | sed "s|^include /usr/local/share/strahl/strahl.mk|include $ROOT/share/strahl.mk|" > "$T/make/Makefile"
make -s -C "$T/make" -j 4 STRAHL_FLAGS=--quiet > "$T/make.log" 2>&1 || fail "the README's make block: $(cat "$T/make.log")"
mkdir "$T/make/frames"
mv "$T/make"/anim*.png "$T/make/frames/"
same_dirs "$T/ref/frames" "$T/make/frames" "make -j4"

# ---- Slurm job arrays, without Slurm --------------------------------------------
mkdir "$T/slurm"
scene > "$T/slurm/scene.pov"
for i in 1 2 3 4 5 6 7 8; do
	(cd "$T/slurm" && SLURM_ARRAY_TASK_ID=$i SLURM_ARRAY_TASK_COUNT=8 STRAHL_FLAGS="+W320 +H240" \
		sh "$ROOT/examples/jobs/slurm-frames.sh") || fail "slurm-frames.sh, task $i"
done
same_dirs "$T/ref/frames" "$T/slurm/frames" "slurm-frames.sh"
for i in 1 2 3 4 5; do
	(cd "$T/slurm" && SLURM_ARRAY_TASK_ID=$i SLURM_ARRAY_TASK_COUNT=5 STRAHL_FLAGS="+W320 +H240" \
		sh "$ROOT/examples/jobs/slurm-tiles.sh") || fail "slurm-tiles.sh, task $i"
done
[ "$(ls "$T/slurm/tiles" | wc -l)" = 5 ] || fail "slurm-tiles.sh: $(ls "$T/slurm/tiles")"
(cd "$T/slurm" && sh "$ROOT/examples/jobs/slurm-tiles.sh" merge) || fail "slurm-tiles.sh merge"
cmp -s "$T/ref/picture.png" "$T/slurm/picture.png" || fail "slurm-tiles.sh: the merged picture is not strahl render's"
# outside a job array the scripts say so and fail
(cd "$T/slurm" && env -u SLURM_ARRAY_TASK_ID sh "$ROOT/examples/jobs/slurm-frames.sh") 2>/dev/null &&
	fail "slurm-frames.sh without SLURM_ARRAY_TASK_ID succeeded"
# the README's sbatch lines name the scripts that are tested here
for s in slurm-frames.sh slurm-tiles.sh strahl-mpi.sh; do
	grep -q "examples/jobs/$s" README.md || fail "README does not show examples/jobs/$s"
	sh -n "examples/jobs/$s" || fail "examples/jobs/$s: syntax"
done
echo "jobs: ok"
