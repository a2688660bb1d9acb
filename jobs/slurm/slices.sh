# Sourced by submit_sweep.sh and sweep_array.sbatch: where the files of a sliced sweep go.
#
# A sweep CONFIG run as N slices into folder OUTDIR writes
#   OUTDIR/STEM.slice-K-of-N.h5   one per array task K = 0..N-1
#   OUTDIR/STEM.h5                the merged sweep
# where STEM is the config file name without its extension.

thom_stem() { local name=${1##*/}; echo "${name%.*}"; }

thom_slice_file() {  # OUTDIR CONFIG K N
  echo "$1/$(thom_stem "$2").slice-$3-of-$4.h5"
}

thom_merged_file() {  # OUTDIR CONFIG
  echo "$1/$(thom_stem "$2").h5"
}
