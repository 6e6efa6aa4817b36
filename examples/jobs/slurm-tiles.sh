#!/bin/sh
#SBATCH --job-name=strahl-tiles
#SBATCH --cpus-per-task=4
#SBATCH --output=strahl-tiles-%a.log
# slurm-tiles.sh - one picture as a Slurm job array, one band of rows per
# task, and a job that merges the bands when they are all done:
#   jid=$(sbatch --parsable --array=1-16 examples/jobs/slurm-tiles.sh)
#   sbatch --dependency=afterok:$jid examples/jobs/slurm-tiles.sh merge
# Task I renders band I of PIECES (default: the array's size) into
# TILES/piece-I.png ('strahl render --region=I/N'); 'merge' puts them
# together into OUT, byte for byte the picture of one 'strahl render'.
# Settings (environment, sbatch --export): SCENE (scene.pov), OUT
# (picture.png), TILES (tiles), PIECES, STRAHL (strahl), STRAHL_FLAGS.
set -eu
STRAHL=${STRAHL:-strahl}
TILES=${TILES:-tiles}
if [ "${1:-}" = merge ]; then
	exec "$STRAHL" merge -o "${OUT:-picture.png}" "$TILES"/piece-*.png
fi
i=${SLURM_ARRAY_TASK_ID:?run me as a job array: sbatch --array=1-N $0}
PIECES=${PIECES:-${SLURM_ARRAY_TASK_COUNT:?set PIECES}}
mkdir -p "$TILES"
# shellcheck disable=SC2086 # STRAHL_FLAGS is a list of options
exec "$STRAHL" render --quiet --threads "${SLURM_CPUS_PER_TASK:-1}" ${STRAHL_FLAGS:-} \
	--region="$i/$PIECES" -o "$TILES/piece-$i.png" "${SCENE:-scene.pov}"
