// The short report printed at the end of a run.
#pragma once

#include <ostream>

#include "io/run_record.hpp"

namespace thom {

/// Cells, counts, the verification line ([sweep] verify) and one loud line per
/// verification design that disagrees with its cell.
void print_summary(std::ostream& out, const RunRecord& run, const std::string& output_path);

/// Exit status of a complete run: 0, or 3 when a verification design disagrees.
int exit_status(const RunRecord& run);

}  // namespace thom
