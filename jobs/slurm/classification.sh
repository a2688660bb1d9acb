#!/bin/bash
# Submits the whole classification (issue 12) as SLURM job arrays: the (d3, d4, r2)
# volume at r3 = 0 and the (d3, d4, r3) sections at r2 = 0.5, each as SLICES array
# tasks plus a merge job (submit_sweep.sh). Prints what submit_sweep.sh prints.
#
#   jobs/slurm/classification.sh [SLICES] [extra sbatch options]
#
# SLICES (default 64): array tasks per volume. Each task runs THOM_RANKS ranks (default
# 32 here: one master, 31 workers) for THOM_TIME (default 04:00:00). The cost is in the
# README ("The whole classification"): 5.7 s of one core per 0.1-cell measured on 40
# random cells (tests/bench/run_classification_cells), so a volume of 27,436 cells is
# ~43 core-hours for the grid, ~110 with refinement, witnesses and verification.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
slices=${1:-64}
shift $(( $# > 0 ? 1 : 0 ))
export THOM_RANKS=${THOM_RANKS:-32} THOM_TIME=${THOM_TIME:-04:00:00}
for cfg in classification_r2.cfg classification_r3.cfg; do
  "$here/submit_sweep.sh" "$here/../cases/$cfg" "$slices" "$@"
done
