// A worker rank: asks for items, searches them, answers donation requests.
#pragma once

#include <boost/mpi/communicator.hpp>

#include "io/job_config.hpp"

namespace thom {

int run_worker(const boost::mpi::communicator& world, const JobConfig& config);

}  // namespace thom
