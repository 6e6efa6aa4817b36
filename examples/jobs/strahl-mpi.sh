#!/bin/sh
#SBATCH --job-name=strahl-mpi
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=16
# strahl-mpi.sh - one picture (or an animation) across the nodes of a Slurm
# allocation with Open MPI: one rank per node, one thread per core.
#   sbatch examples/jobs/strahl-mpi.sh
# Settings: SCENE (scene.pov), OUT (picture.png), STRAHL_MPI (strahl-mpi),
# STRAHL_FLAGS (any strahl render options: "+W3840 +H2160 +A0.3", or
# "+KFI1 +KFF500" for an animation, whose frames the ranks share).
set -eu
# --bind-to none: a rank's threads may use every core of its node
# shellcheck disable=SC2086 # STRAHL_FLAGS is a list of options
exec mpirun --map-by node --bind-to none "${STRAHL_MPI:-strahl-mpi}" render --quiet \
	--threads "${SLURM_CPUS_PER_TASK:-1}" ${STRAHL_FLAGS:-} -o "${OUT:-picture.png}" "${SCENE:-scene.pov}"
