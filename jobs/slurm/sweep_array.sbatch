#!/bin/bash
# One slice of a sweep per array task: task K runs `thom_mpi CONFIG --slice K/N` into
# its own file (slices.sh names it). Normally submitted by submit_sweep.sh:
#
#   THOM_SLICES=N THOM_OUTDIR=DIR sbatch --array=0-$((N-1)) [--ntasks=R ...] \
#       jobs/slurm/sweep_array.sbatch CONFIG
#
# A single task can be rerun alone (--array=K) because N comes from THOM_SLICES.
#SBATCH --job-name=thom-sweep
#SBATCH --ntasks=2
#SBATCH --time=02:00:00
set -euo pipefail

if [[ -z ${THOM_REPO:-} ]]; then
  script=$(scontrol show job "$SLURM_JOB_ID" | sed -n 's/^ *Command=\([^ ]*\).*/\1/p')
  THOM_REPO=$(cd "$(dirname "$script")/../.." && pwd)
fi
source "$THOM_REPO/jobs/slurm/launch.sh"
source "$THOM_REPO/jobs/slurm/slices.sh"

config=${1:?usage: sweep_array.sbatch CONFIG}
slices=${THOM_SLICES:?set THOM_SLICES to the number of slices of the sweep}
task=${SLURM_ARRAY_TASK_ID:?sweep_array.sbatch must run as an array job (--array)}
if (( task >= slices )); then
  echo "thom: array task $task but only $slices slices" >&2
  exit 2
fi
outdir=${THOM_OUTDIR:-.}
mkdir -p "$outdir"
thom_launch "$config" -o "$(thom_slice_file "$outdir" "$config" "$task" "$slices")" \
  --slice "$task/$slices"
