#include "io/boundary_witness.hpp"

#include <map>
#include <tuple>

#include "search/internal_motion.hpp"

namespace thom {
namespace {

using Class = std::tuple<std::int32_t, std::int32_t, bool>;  // cusps, nodes, internal motion
Class class_of(const VerifyRecord& w) { return {w.cusps, w.nodes, w.internal_motion != 0}; }

}  // namespace

std::vector<BoundaryRecord> certify_boundaries(const RunRecord& run) {
  std::map<std::int32_t, std::vector<const VerifyRecord*>> witnesses;
  std::map<std::int32_t, bool> open;
  for (const VerifyRecord& v : run.verified)
    if (v.role == CellRole::Witness) witnesses[v.cell].push_back(&v);
  for (const CellState& c : run.cells)
    if (c.role == CellRole::Witness && !c.complete) open[c.verifies] = true;
  std::vector<BoundaryRecord> out;
  for (std::size_t i = 0; i < run.cells.size(); ++i) {
    const CellState& c = run.cells[i];
    if (c.role != CellRole::Sweep || !c.complete || c.status != CellStatus::Boundary) continue;
    const auto cell = static_cast<std::int32_t>(i);
    if (!witnesses.count(cell) && !open.count(cell)) continue;  // no witnesses asked
    out.push_back(judge_boundary(c, cell, witnesses[cell], open.count(cell) > 0));
  }
  return out;
}

BoundaryRecord judge_boundary(const CellState& leaf, std::int32_t cell, const std::vector<const VerifyRecord*>& witnesses,
                              bool open) {
  BoundaryRecord b;
  b.cell = cell;
  std::vector<const VerifyRecord*> proved;
  for (const VerifyRecord* w : witnesses) {
    ++b.drawn;
    if (w->verdict == Verdict::Agrees) proved.push_back(w);
  }
  b.proved = static_cast<std::int32_t>(proved.size());
  for (std::size_t x = 0; x < proved.size() && b.first < 0; ++x)
    for (std::size_t y = x + 1; y < proved.size(); ++y)
      if (class_of(*proved[x]) != class_of(*proved[y])) {
        b.first = std::min(proved[x]->sample, proved[y]->sample);
        b.second = std::max(proved[x]->sample, proved[y]->sample);
        break;
      }
  if (b.first >= 0) b.verdict = BoundaryVerdict::Certified;
  else if (reaches_the_onset(leaf.params)) b.verdict = BoundaryVerdict::Onset;
  else if (open) b.verdict = BoundaryVerdict::Pending;
  else b.verdict = proved.size() >= 2 ? BoundaryVerdict::SameClass : BoundaryVerdict::TooFewProved;
  return b;
}

BoundaryTally tally_boundaries(const std::vector<BoundaryRecord>& records) {
  BoundaryTally t;
  for (const BoundaryRecord& b : records) {
    ++t.leaves;
    if (b.verdict == BoundaryVerdict::Onset) ++t.onset;
    if (b.verdict == BoundaryVerdict::Certified || b.verdict == BoundaryVerdict::Onset) ++t.certified;
    else if (b.verdict == BoundaryVerdict::Pending) ++t.pending;
    else ++t.unexplained;
  }
  return t;
}

}  // namespace thom
