// thom_mpi --merge: slice files of one sweep (written with --slice K/N) into one file
// with the same cells as a single run.
#pragma once

#include <string>
#include <vector>

namespace thom {

/// Exit status: 0, or 2 with one line on stderr for bad input.
int merge_slices(const std::string& output, const std::vector<std::string>& inputs);

}  // namespace thom
