#include "search/sub_cell.hpp"

#include <algorithm>

namespace thom {
namespace {
std::size_t built_so_far = 0;
}  // namespace

SubCellSystems::UseOrder& SubCellSystems::use_order() {
  static UseOrder order;
  return order;
}

std::size_t SubCellSystems::kept_at_most = 8192;
std::size_t SubCellSystems::kept() { return use_order().size(); }
std::size_t SubCellSystems::built() { return built_so_far; }

SubCellSystems::SubCellSystems(const CaseSystems& cell, const JointDomain& domain, const Swept& swept)
    : cell_(cell), domain_(domain), swept_(swept) {}

SubCellSystems::~SubCellSystems() {
  for (auto& entry : kept_) use_order().erase(entry.second.use);
}

CellSystems SubCellSystems::at(const Parameters& p) {
  const Parameters& whole = cell_.map.parameters();
  double share = 1.0;  // the sub-box's part of the cell, swept parameters only
  for (int q : swept_)
    if (q >= 0 && width(whole[q]) > 0.0) share *= width(p[q]) / width(whole[q]);
  if (share > kOwnSystems) return CellSystems{cell_, cell_.cover, domain_};
  Key key{};
  for (int k = 0; k < kSwept; ++k)
    if (swept_[k] >= 0) key[2 * k] = lo(p[swept_[k]]), key[2 * k + 1] = hi(p[swept_[k]]);
  UseOrder& order = use_order();
  auto it = kept_.find(key);
  if (it != kept_.end()) {
    order.splice(order.begin(), order, it->second.use);
  } else {
    order.emplace_front(this, key);
    it = kept_.emplace(key, Kept{std::make_unique<ParameterSystems>(p), order.begin()}).first;
    ++built_so_far;
    while (order.size() > std::max<std::size_t>(kept_at_most, 1)) {  // never the one just built: it is first
      const auto [owner, old] = order.back();
      order.pop_back();
      owner->kept_.erase(old);
    }
  }
  const ParameterSystems& s = *it->second.systems;
  return CellSystems{s, cell_.cover, domain_};
}

}  // namespace thom
