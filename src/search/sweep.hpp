// Parameter sweeps: a grid of parameter boxes over chosen parameters, and the adaptive
// refinement of a cell into 2^P children (every swept parameter halved).
#pragma once

#include <cstdint>
#include <vector>

#include "model/parameters.hpp"

namespace thom {

/// One swept parameter: `range` cut into `cells` equal parameter intervals.
struct SweepAxis {
  int parameter = 0;  // index into Parameters::kNames
  Interval range;
  int cells = 1;
};

struct SweepSpec {
  std::vector<SweepAxis> axes;
  int refine_depth = 0;  // adaptive refinement of cells whose counts are not proved
  bool give_up = true;   // a cell's search stops at its first undecided box
  std::uint64_t cell_budget = 0;  // > 0: a cell whose searches need more boxes gives up
  // > 0: the cusp precision of the cells at refine_depth, which are never refined: their
  // continuation may cut boxes finer before it gives up (src/DESIGN.md §Continuation).
  double leaf_precision = 0.0;
  // > 0: a leaf whose witnesses have all finished without certifying it (unexplained:
  // its class may well be one) is searched once more, at this cusp precision and within
  // retry_budget boxes (0: cell_budget), the cost spent only where the witnesses see no
  // class change (src/DESIGN.md §Continuation, "A second search").
  double retry_precision = 0.0;
  std::uint64_t retry_budget = 0;
  bool active() const { return !axes.empty(); }
};

/// The grid cells, the first axis varying slowest. Cell bounds are computed from the
/// grid index, so neighbours share their common bound exactly.
std::vector<Parameters> sweep_grid(const Parameters& base, const SweepSpec& spec);

/// The number of grid cells (the product of the axes' cells; UINT64_MAX if larger).
std::uint64_t sweep_cell_count(const SweepSpec& spec);

/// Grid cell k (0 <= k < sweep_cell_count) of sweep_grid, computed from its index alone:
/// a sweep never needs its whole grid in memory.
Parameters sweep_cell(const Parameters& base, const SweepSpec& spec, std::uint64_t k);

/// The 2^P children of a cell, in the same order convention.
std::vector<Parameters> refine_cell(const Parameters& cell, const SweepSpec& spec);

/// Order of cells in output: by the lower bounds of the swept parameters, in axis order.
bool cell_before(const Parameters& a, const Parameters& b, const SweepSpec& spec);

}  // namespace thom
