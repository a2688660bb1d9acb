#include "mpi/cell_order.hpp"

#include <algorithm>
#include <numeric>

namespace thom {

std::vector<int> canonical_order(const std::vector<const Parameters*>& params, const SweepSpec& spec) {
  std::vector<int> order(params.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return cell_before(*params[a], *params[b], spec); });
  return order;
}

void put_in_canonical_order(RunRecord& run, const SweepSpec& spec) {
  std::vector<const Parameters*> params;
  for (const CellState& c : run.cells) params.push_back(&c.params);
  const std::vector<int> order = canonical_order(params, spec);
  std::vector<std::int32_t> index_of(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) index_of[order[i]] = static_cast<std::int32_t>(i);
  std::vector<CellState> cells;
  cells.reserve(order.size());
  for (const int c : order) {
    cells.push_back(std::move(run.cells[c]));
    if (cells.back().parent >= 0) cells.back().parent = index_of[cells.back().parent];
  }
  run.cells = std::move(cells);
  for (WorkItem& w : run.outstanding) w.cell = index_of[w.cell];
}

}  // namespace thom
