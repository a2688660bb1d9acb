// The canonical order of sweep cells in a result file, so that a file does not depend
// on the order in which cells were finished, nor on how the sweep was sliced.
#pragma once

#include <vector>

#include "io/run_record.hpp"
#include "search/sweep.hpp"

namespace thom {

/// Indices of `params` in canonical order.
std::vector<int> canonical_order(const std::vector<const Parameters*>& params, const SweepSpec& spec);

/// Reorders the sweep cells, then the verification cells after them (by the cell they
/// verify, then by sample), and the verification records likewise; remaps every index
/// that refers to a cell (parents, verified cells, outstanding items).
void put_in_canonical_order(RunRecord& run, const SweepSpec& spec);

}  // namespace thom
