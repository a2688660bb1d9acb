#include "search/sweep.hpp"

namespace thom {
namespace {

// Bound i of n equal parts of [l, h]; the end bounds are l and h themselves.
double grid_bound(double l, double h, int i, int n) {
  if (i == 0) return l;
  if (i == n) return h;
  return l + (h - l) * (static_cast<double>(i) / n);
}

std::vector<Parameters> product(const Parameters& base, const SweepSpec& spec,
                                const std::vector<std::pair<Interval, int>>& ranges) {
  std::vector<Parameters> out;
  std::vector<int> idx(ranges.size(), 0);
  while (true) {
    Parameters p = base;
    for (std::size_t a = 0; a < ranges.size(); ++a) {
      const double l = lo(ranges[a].first), h = hi(ranges[a].first);
      const int n = ranges[a].second;
      p[spec.axes[a].parameter] =
          Interval(grid_bound(l, h, idx[a], n), grid_bound(l, h, idx[a] + 1, n), true);
    }
    out.push_back(p);
    int a = static_cast<int>(ranges.size()) - 1;  // last axis fastest
    while (a >= 0 && ++idx[a] == ranges[a].second) idx[a--] = 0;
    if (a < 0) break;
  }
  return out;
}

}  // namespace

std::vector<Parameters> sweep_grid(const Parameters& base, const SweepSpec& spec) {
  std::vector<std::pair<Interval, int>> ranges;
  for (const SweepAxis& a : spec.axes) ranges.push_back({a.range, a.cells});
  return product(base, spec, ranges);
}

std::uint64_t sweep_cell_count(const SweepSpec& spec) {
  std::uint64_t n = 1;
  for (const SweepAxis& a : spec.axes) {
    const auto c = static_cast<std::uint64_t>(a.cells);
    if (c != 0 && n > UINT64_MAX / c) return UINT64_MAX;
    n *= c;
  }
  return n;
}

Parameters sweep_cell(const Parameters& base, const SweepSpec& spec, std::uint64_t k) {
  Parameters p = base;
  for (std::size_t a = spec.axes.size(); a-- > 0;) {  // last axis fastest
    const SweepAxis& axis = spec.axes[a];
    const auto n = static_cast<std::uint64_t>(axis.cells);
    const int i = static_cast<int>(k % n);
    k /= n;
    const double l = lo(axis.range), h = hi(axis.range);
    p[axis.parameter] = Interval(grid_bound(l, h, i, axis.cells), grid_bound(l, h, i + 1, axis.cells), true);
  }
  return p;
}

std::vector<Parameters> refine_cell(const Parameters& cell, const SweepSpec& spec) {
  std::vector<std::pair<Interval, int>> ranges;
  for (const SweepAxis& a : spec.axes) ranges.push_back({cell[a.parameter], 2});
  return product(cell, spec, ranges);
}

bool cell_before(const Parameters& a, const Parameters& b, const SweepSpec& spec) {
  for (const SweepAxis& ax : spec.axes) {
    const Interval &x = a[ax.parameter], &y = b[ax.parameter];
    if (lo(x) != lo(y)) return lo(x) < lo(y);
    if (hi(x) != hi(y)) return hi(x) > hi(y);  // a parent before its children
  }
  return false;
}

}  // namespace thom
