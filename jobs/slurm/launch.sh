# Sourced by the batch scripts: how to start thom_mpi on the ranks of a SLURM allocation.
#
# thom_launch ARGS...   runs "$THOM_MPI ARGS..." with one MPI rank per SLURM task.
# Inputs (environment):
#   THOM_REPO    the thom repository (set by the caller)
#   THOM_MPI     thom_mpi binary; default $THOM_REPO/build/thom_mpi
#   THOM_LAUNCH  srun | mpirun | auto (default): srun needs SLURM's PMIx plugin, because
#                Debian's Open MPI speaks PMIx only (under --mpi=pmi2 it aborts in MPI_Init)
#   THOM_SRUN_MPI  the srun --mpi plugin when THOM_LAUNCH=srun; default pmix

THOM_MPI=${THOM_MPI:-$THOM_REPO/build/thom_mpi}
if [[ ! -x $THOM_MPI ]]; then
  echo "thom: THOM_MPI=$THOM_MPI is not an executable (build target thom_mpi, or set THOM_MPI)" >&2
  exit 2
fi

# Open MPI refuses root without both variables; jobs only run as root on test clusters.
if [[ $(id -u) == 0 ]]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi

thom_launch_mode() {
  case ${THOM_LAUNCH:-auto} in
    srun | mpirun) echo "$THOM_LAUNCH" ;;
    auto)
      if srun --mpi=list 2>&1 | grep -qw pmix; then echo srun; else echo mpirun; fi ;;
    *)
      echo "thom: THOM_LAUNCH must be srun, mpirun or auto, not '$THOM_LAUNCH'" >&2
      return 2 ;;
  esac
}

thom_launch() {
  local mode
  mode=$(thom_launch_mode) || exit 2
  local ranks=${SLURM_NTASKS:-1}
  echo "thom: $(date -u +%FT%TZ) $mode, $ranks ranks: $THOM_MPI $*"
  if [[ $mode == srun ]]; then
    srun --mpi="${THOM_SRUN_MPI:-pmix}" --ntasks="$ranks" "$THOM_MPI" "$@"
  else
    # Inside an allocation mpirun takes its slots from SLURM; oversubscribe covers
    # allocations of more tasks than physical cores (OverSubscribe partitions).
    mpirun --oversubscribe -np "$ranks" "$THOM_MPI" "$@"
  fi
}
