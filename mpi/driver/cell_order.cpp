#include "mpi/driver/cell_order.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace thom {

std::vector<int> canonical_order(const std::vector<const Parameters*>& params, const SweepSpec& spec) {
  std::vector<int> order(params.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return cell_before(*params[a], *params[b], spec); });
  return order;
}

void put_in_canonical_order(RunRecord& run, const SweepSpec& spec) {
  std::vector<int> sweep, verification;
  for (std::size_t i = 0; i < run.cells.size(); ++i)
    (run.cells[i].role == CellRole::Sweep ? sweep : verification).push_back(static_cast<int>(i));
  std::vector<const Parameters*> params;
  for (const int i : sweep) params.push_back(&run.cells[i].params);
  std::vector<int> order;
  for (const int k : canonical_order(params, spec)) order.push_back(sweep[k]);
  std::vector<std::int32_t> index_of(run.cells.size(), -1);
  for (std::size_t i = 0; i < order.size(); ++i) index_of[order[i]] = static_cast<std::int32_t>(i);
  // Verification cells after the sweep cells, by the cell they verify, then by sample.
  auto verified_row = [&](std::int32_t cell) {
    if (cell < 0 || static_cast<std::size_t>(cell) >= index_of.size() || index_of[cell] < 0)
      throw std::logic_error("a verification design refers to no sweep cell");
    return index_of[cell];
  };
  std::stable_sort(verification.begin(), verification.end(), [&](int a, int b) {
    const CellState &x = run.cells[a], &y = run.cells[b];
    const std::int32_t cx = verified_row(x.verifies), cy = verified_row(y.verifies);
    return cx != cy ? cx < cy : x.sample < y.sample;
  });
  for (const int v : verification) {
    index_of[v] = static_cast<std::int32_t>(order.size());
    order.push_back(v);
  }
  std::vector<CellState> cells;
  cells.reserve(order.size());
  for (const int c : order) {
    cells.push_back(std::move(run.cells[c]));
    if (cells.back().parent >= 0) cells.back().parent = index_of[cells.back().parent];
    if (cells.back().verifies >= 0) cells.back().verifies = index_of[cells.back().verifies];
  }
  for (VerifyRecord& v : run.verified) v.cell = verified_row(v.cell);
  std::stable_sort(run.verified.begin(), run.verified.end(), [](const VerifyRecord& a, const VerifyRecord& b) {
    return a.cell != b.cell ? a.cell < b.cell : a.sample < b.sample;
  });
  run.cells = std::move(cells);
  for (WorkItem& w : run.outstanding) w.cell = index_of[w.cell];
}

}  // namespace thom
