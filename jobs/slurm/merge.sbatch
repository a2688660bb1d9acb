#!/bin/bash
# Combines the slice files of one sweep into one sweep file (thom_mpi --merge), one rank.
#
#   sbatch jobs/slurm/merge.sbatch OUTPUT.h5 SLICE_0.h5 ... SLICE_{N-1}.h5
#
# submit_sweep.sh submits it with --dependency=afterok on the slice array.
#SBATCH --job-name=thom-merge
#SBATCH --ntasks=1
#SBATCH --time=00:15:00
set -euo pipefail

if [[ -z ${THOM_REPO:-} ]]; then
  script=$(scontrol show job "$SLURM_JOB_ID" | sed -n 's/^ *Command=\([^ ]*\).*/\1/p')
  THOM_REPO=$(cd "$(dirname "$script")/../.." && pwd)
fi
source "$THOM_REPO/jobs/slurm/launch.sh"

if [[ $# -lt 2 ]]; then
  echo "usage: sbatch jobs/slurm/merge.sbatch OUTPUT.h5 SLICE.h5..." >&2
  exit 2
fi
thom_launch --merge "$@"
