// The short report printed at the end of a run.
#pragma once

#include <ostream>

#include "io/run_record.hpp"

namespace thom {

void print_summary(std::ostream& out, const RunRecord& run, const std::string& output_path);

}  // namespace thom
