#include "search/sub_cell.hpp"

#include <set>

namespace thom {
namespace {
// Every SubCellSystems of the process and the sub-boxes they keep together (no threads
// share them: each rank is one process, one thread).
std::set<SubCellSystems*>& instances() {
  static std::set<SubCellSystems*> all;
  return all;
}
std::size_t process_kept = 0;
}  // namespace

SubCellSystems::SubCellSystems(const CaseSystems& cell, const JointDomain& domain, const Swept& swept)
    : cell_(cell), domain_(domain), swept_(swept) {
  instances().insert(this);
}

SubCellSystems::~SubCellSystems() {
  drop();
  instances().erase(this);
}

void SubCellSystems::drop() {
  process_kept -= kept_.size();
  kept_.clear();
}

CellSystems SubCellSystems::at(const Parameters& p) {
  const Parameters& whole = cell_.map.parameters();
  double share = 1.0;  // the sub-box's part of the cell, swept parameters only
  for (int q : swept_)
    if (q >= 0 && width(whole[q]) > 0.0) share *= width(p[q]) / width(whole[q]);
  if (share > kOwnSystems) return CellSystems{cell_.cusp, cell_.ball, cell_.readings, cell_.cover, domain_};
  std::array<double, 2 * kSwept> key{};  // the sub-box: its swept parameters' bounds
  for (int k = 0; k < kSwept; ++k)
    if (swept_[k] >= 0) key[2 * k] = lo(p[swept_[k]]), key[2 * k + 1] = hi(p[swept_[k]]);
  auto it = kept_.find(key);
  if (it == kept_.end()) {
    if (kept_.size() >= kKept) drop();
    if (process_kept >= kProcessKept)
      for (SubCellSystems* s : instances()) s->drop();
    it = kept_.emplace(key, std::make_unique<ParameterSystems>(p)).first;
    ++process_kept;
  }
  const ParameterSystems& s = *it->second;
  return CellSystems{s.cusp, s.ball, s.readings, cell_.cover, domain_};
}

}  // namespace thom
