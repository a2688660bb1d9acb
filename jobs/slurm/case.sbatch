#!/bin/bash
# One thom case (or a whole sweep in one job) on the ranks of one allocation.
#
#   sbatch [--ntasks=R --time=T --mem=M ...] jobs/slurm/case.sbatch CONFIG [thom_mpi options]
#   sbatch [...] jobs/slurm/case.sbatch --resume OUTPUT.h5
#
# Without -o the result goes to $THOM_OUTDIR/STEM.h5 when THOM_OUTDIR is set, else where
# the config says. Environment: THOM_MPI, THOM_LAUNCH, THOM_OUTDIR (see README.md).
#SBATCH --job-name=thom-case
#SBATCH --ntasks=2
#SBATCH --time=02:00:00
set -euo pipefail

# sbatch runs a copy of this script from its spool folder: find the repository from
# THOM_REPO, else from the path that was submitted.
if [[ -z ${THOM_REPO:-} ]]; then
  script=$(scontrol show job "$SLURM_JOB_ID" | sed -n 's/^ *Command=\([^ ]*\).*/\1/p')
  THOM_REPO=$(cd "$(dirname "$script")/../.." && pwd)
fi
source "$THOM_REPO/jobs/slurm/launch.sh"
source "$THOM_REPO/jobs/slurm/slices.sh"

if [[ $# -lt 1 ]]; then
  echo "usage: sbatch jobs/slurm/case.sbatch CONFIG [thom_mpi options] | --resume OUTPUT.h5" >&2
  exit 2
fi
args=("$@")
if [[ $1 != -* && -n ${THOM_OUTDIR:-} && " $* " != *" -o "* ]]; then
  mkdir -p "$THOM_OUTDIR"
  args+=(-o "$(thom_merged_file "$THOM_OUTDIR" "$1")")
fi
thom_launch "${args[@]}"
