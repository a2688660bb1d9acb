// The canonical order of sweep cells in a result file, so that a file does not depend
// on the order in which cells were finished, nor on how the sweep was sliced.
#pragma once

#include <vector>

#include "io/run_record.hpp"
#include "search/sweep.hpp"

namespace thom {

/// Indices of `params` in canonical order.
std::vector<int> canonical_order(const std::vector<const Parameters*>& params, const SweepSpec& spec);

/// Reorders cells (and remaps their parent links and the items that refer to them).
void put_in_canonical_order(RunRecord& run, const SweepSpec& spec);

}  // namespace thom
