// A worker rank: says Hello, runs the batches of units the master sends (under the
// job's budget, as the serial driver does: mpi/driver/work_units.hpp), sends their
// outcomes back, answers donation requests, stops when told. mpi/PROTOCOL.md.
#pragma once

#include <boost/mpi/communicator.hpp>

#include "io/job_config.hpp"

namespace thom {

/// For tests/bench only (never set by thom_mpi): a worker that does not search but
/// sleeps per unit and returns an empty outcome, to measure the master. An item sleeps
/// `item_seconds` per box and comes back cut at its budget: each of its boxes whose
/// generation (kept in the last bound, FlatBox[7]) is below `item_generations` returns
/// as 4 boxes of the next generation; a cell sleeps `cell_seconds`.
struct SyntheticUnits {
  bool enabled = false;
  double item_seconds = 0.0, cell_seconds = 0.0;
  int item_generations = 0;
};

int run_worker(const boost::mpi::communicator& world, const JobConfig& config, SyntheticUnits synthetic = {});

}  // namespace thom
