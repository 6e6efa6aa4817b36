#!/bin/sh
#SBATCH --job-name=strahl-frames
#SBATCH --cpus-per-task=4
#SBATCH --output=strahl-frames-%a.log
# slurm-frames.sh - an animation as a Slurm job array, one frame per task:
#   sbatch --array=1-100 examples/jobs/slurm-frames.sh
# Task I renders frame I of FRAMES (default: the array's size) with
# --cpus-per-task threads; together the tasks write the files one
# 'strahl render +KFI1 +KFF<FRAMES> +O<OUT> SCENE' writes, byte for byte.
# Settings (environment, sbatch --export): SCENE (scene.pov), OUT
# (frames/anim: frames/anim001.png ...), FRAMES, STRAHL (strahl),
# STRAHL_FLAGS (say "+W1920 +H1080 +A0.3").  No MPI needed.
set -eu
i=${SLURM_ARRAY_TASK_ID:?run me as a job array: sbatch --array=1-N $0}
FRAMES=${FRAMES:-${SLURM_ARRAY_TASK_COUNT:?set FRAMES}}
OUT=${OUT:-frames/anim}
mkdir -p "$(dirname "$OUT")"
# shellcheck disable=SC2086 # STRAHL_FLAGS is a list of options
exec "${STRAHL:-strahl}" render --quiet --threads "${SLURM_CPUS_PER_TASK:-1}" ${STRAHL_FLAGS:-} \
	+KFI1 +KFF"$FRAMES" +SF"$i" +EF"$i" +O"$OUT" "${SCENE:-scene.pov}"
