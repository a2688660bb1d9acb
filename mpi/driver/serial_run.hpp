// The serial driver: one process takes the job's units one after the other and runs them
// itself, with the same budget and the same cuts as a worker rank (work_units.hpp), so a
// serial run and a run on any number of ranks give identical results. Used when
// thom_mpi runs without mpirun, or on a single rank.
#pragma once

#include "mpi/driver/job_state.hpp"
#include "mpi/driver/run_file.hpp"

namespace thom {

/// Runs the job to its end (or until SIGINT/SIGTERM: then the checkpoint is written).
RunOutcome run_serial(JobState& job, RunFile& file, bool quiet);

}  // namespace thom
