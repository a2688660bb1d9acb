#include "search/swept.hpp"

#include <algorithm>

namespace thom {

bool wide_parameter(const Interval& x) { return width(x) > kThinParameter * std::max(1.0, mag(x)); }

std::optional<Swept> interval_parameters(const Parameters& p) {
  auto relative = [&](int i) { return width(p[i]) / std::max(1.0, mag(p[i])); };
  constexpr int kCount = static_cast<int>(Parameters::kNames.size());
  std::array<bool, kCount> taken{};
  int kept = 0;
  for (; kept < kSwept; ++kept) {  // the widest not yet taken (ties: the lowest index)
    int best = -1;
    for (int i = 0; i < kCount; ++i)
      if (!taken[i] && wide_parameter(p[i]) && (best < 0 || relative(i) > relative(best))) best = i;
    if (best < 0) break;
    taken[best] = true;
  }
  if (kept == 0) return std::nullopt;
  Swept q;
  q.fill(-1);
  for (int i = 0, k = 0; i < kCount; ++i)  // in index order
    if (taken[i]) q[k++] = i;
  return q;
}

}  // namespace thom
