#!/bin/bash
# Submits a sweep as a job array of slices plus a merge job that runs once every slice
# succeeded (afterok). Prints ARRAY_JOB=, MERGE_JOB= and OUTPUT= lines.
#
#   jobs/slurm/submit_sweep.sh CONFIG SLICES [extra sbatch options for both jobs]
#
# Environment (defaults): THOM_RANKS (2) ranks per slice, THOM_TIME (02:00:00) per slice,
# THOM_MEM (cluster default) memory per slice as sbatch --mem, THOM_MERGE_TIME (00:15:00),
# THOM_OUTDIR (results/STEM), THOM_MPI (build/thom_mpi in the repository),
# THOM_LAUNCH (auto). See README.md.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/slices.sh"

if [[ $# -lt 2 || ! $2 =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: $0 CONFIG SLICES [sbatch options]  (SLICES a positive integer)" >&2
  exit 2
fi
if [[ ! -r $1 ]]; then
  echo "$0: cannot read config '$1'" >&2
  exit 2
fi
config=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
slices=$2
shift 2

# The jobs inherit this environment (sbatch --export=ALL): absolute paths only.
export THOM_REPO=$(cd "$here/../.." && pwd)
export THOM_SLICES=$slices
THOM_MPI=${THOM_MPI:-$THOM_REPO/build/thom_mpi}
if [[ ! -x $THOM_MPI ]]; then
  echo "$0: THOM_MPI=$THOM_MPI is not an executable (build target thom_mpi, or set THOM_MPI)" >&2
  exit 2
fi
export THOM_MPI=$(cd "$(dirname "$THOM_MPI")" && pwd)/$(basename "$THOM_MPI")
mkdir -p "${THOM_OUTDIR:=results/$(thom_stem "$config")}/logs"
export THOM_OUTDIR=$(cd "$THOM_OUTDIR" && pwd)

slice_files=()
for ((k = 0; k < slices; k++)); do
  slice_files+=("$(thom_slice_file "$THOM_OUTDIR" "$config" "$k" "$slices")")
done
merged=$(thom_merged_file "$THOM_OUTDIR" "$config")

array_job=$(sbatch --parsable --array="0-$((slices - 1))" \
  --ntasks="${THOM_RANKS:-2}" --time="${THOM_TIME:-02:00:00}" ${THOM_MEM:+--mem="$THOM_MEM"} \
  --output="$THOM_OUTDIR/logs/%x-%A_%a.out" "$@" \
  "$here/sweep_array.sbatch" "$config")
array_job=${array_job%%;*}   # --parsable prints "id" or "id;cluster"

merge_job=$(sbatch --parsable --dependency="afterok:$array_job" --kill-on-invalid-dep=yes \
  --ntasks=1 --time="${THOM_MERGE_TIME:-00:15:00}" \
  --output="$THOM_OUTDIR/logs/%x-%j.out" "$@" \
  "$here/merge.sbatch" "$merged" "${slice_files[@]}")
merge_job=${merge_job%%;*}

echo "ARRAY_JOB=$array_job"
echo "MERGE_JOB=$merge_job"
echo "OUTPUT=$merged"
