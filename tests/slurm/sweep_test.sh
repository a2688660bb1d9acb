#!/bin/bash
# End-to-end test of jobs/slurm on a real, private one-node SLURM cluster:
#   1. a direct `mpirun -np 2 thom_mpi` run of a small sweep (the reference);
#   2. the same sweep through submit_sweep.sh: a 3-task job array of slices (launched with
#      srun --mpi=pmix where SLURM has PMIx) and a dependent merge job;
#   3. the same sweep as one case.sbatch job launched with mpirun (THOM_LAUNCH=mpirun);
# then the /sweep and /verify datasets of 2 and 3 must equal those of 1, and no
# verification design ([sweep] verify = 2) may disagree with its cell.
#
#   sweep_test.sh THOM_MPI REPO     (exit 0 pass, 1 fail, 77 skip: SLURM not installable)
# THOM_SLURM_KEEP=1 keeps the output folder for inspection.
set -uo pipefail

THOM_MPI_BIN=$(realpath "${1:?usage: sweep_test.sh THOM_MPI REPO}")
REPO=$(realpath "${2:?usage: sweep_test.sh THOM_MPI REPO}")
HERE=$REPO/tests/slurm
CONFIG=$HERE/small_sweep.cfg
SLICES=3
JOB_TIMEOUT=150

source "$HERE/cluster.sh"

fail() { echo "FAIL: $*"; exit 1; }

slurm_ensure_installed
/usr/bin/python3 -c 'import h5py' || fail "/usr/bin/python3 has no h5py (python3-h5py)"
[[ -x $THOM_MPI_BIN ]] || fail "no thom_mpi at $THOM_MPI_BIN"

WORK=$(mktemp -d "${TMPDIR:-/tmp}/thom-slurm-out.XXXXXX")
cleanup() {
  cluster_stop
  if [[ ${THOM_SLURM_KEEP:-0} == 1 ]]; then echo "kept $WORK"; else rm -rf "$WORK"; fi
}
trap cleanup EXIT
trap 'exit 1' INT TERM

if [[ $(id -u) == 0 ]]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi

start=$SECONDS
timeout 120 mpirun --oversubscribe -np 2 "$THOM_MPI_BIN" "$CONFIG" -o "$WORK/direct.h5" \
  > "$WORK/direct.log" 2>&1 || { cat "$WORK/direct.log"; fail "direct mpirun run failed"; }
echo "direct run: $((SECONDS - start)) s"

start=$SECONDS
cluster_start || fail "could not start the SLURM cluster"
echo "cluster up: $((SECONDS - start)) s"
echo "srun --mpi=list: $(srun --mpi=list 2>&1 | tr '\n' ' ')"

start=$SECONDS
submitted=$(THOM_MPI=$THOM_MPI_BIN THOM_OUTDIR=$WORK/sliced THOM_RANKS=2 THOM_TIME=00:05:00 \
  "$REPO/jobs/slurm/submit_sweep.sh" "$CONFIG" "$SLICES") \
  || { echo "$submitted"; fail "submit_sweep.sh failed"; }
echo "$submitted"
array_job=$(sed -n 's/^ARRAY_JOB=//p' <<< "$submitted")
merge_job=$(sed -n 's/^MERGE_JOB=//p' <<< "$submitted")
merged=$(sed -n 's/^OUTPUT=//p' <<< "$submitted")

mkdir -p "$WORK/whole"
case_job=$(cd "$WORK/whole" && THOM_MPI=$THOM_MPI_BIN THOM_LAUNCH=mpirun THOM_OUTDIR=$WORK/whole \
  sbatch --parsable --ntasks=2 --time=00:05:00 --output="$WORK/whole/case-%j.out" \
  "$REPO/jobs/slurm/case.sbatch" "$CONFIG") || fail "sbatch case.sbatch failed"
echo "CASE_JOB=$case_job"

print_job_logs() {
  local f
  for f in "$WORK"/sliced/logs/* "$WORK"/whole/*.out; do
    [[ -e $f ]] || continue
    echo "----- $f"
    cat "$f"
  done
}

if ! cluster_wait_jobs "$JOB_TIMEOUT" "$array_job" "$merge_job" "$case_job"; then
  print_job_logs
  cluster_dump_logs
  fail "SLURM jobs did not finish in $JOB_TIMEOUT s"
fi
echo "jobs: $((SECONDS - start)) s"

states=$(cluster_job_states "$array_job" "$merge_job" "$case_job")
echo "$states"
if [[ $(wc -l <<< "$states") -ne $((SLICES + 2)) ]] || grep -qv ' COMPLETED$' <<< "$states"; then
  print_job_logs
  fail "expected $SLICES array tasks, the merge and the case job all COMPLETED"
fi
grep -h '^thom: .* ranks: ' "$WORK"/sliced/logs/* "$WORK"/whole/*.out

for ((k = 0; k < SLICES; k++)); do
  slice=$WORK/sliced/small_sweep.slice-$k-of-$SLICES.h5
  [[ -s $slice ]] || fail "slice file $slice missing"
done
/usr/bin/python3 "$HERE/compare_sweeps.py" --min-cells "$SLICES" --min-designs 2 \
  "$WORK/direct.h5" "$merged" "$WORK/whole/small_sweep.h5" \
  || { print_job_logs; fail "SLURM results differ from the direct run"; }
echo "PASS"
