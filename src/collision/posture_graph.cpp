#include "collision/posture_graph.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <unordered_map>

#include "arith/constants.hpp"

namespace thom {
namespace {


bool positive_overlap(const Interval& a, const Interval& b) {
  return std::max(lo(a), lo(b)) < std::min(hi(a), hi(b));
}

// v moved by whole turns into [l, h] (when it can be), else unchanged.
double into(double v, double l, double h) {
  if (v >= l && v <= h) return v;
  const double k = std::floor((v - l) / kTwoPi);
  for (double j = k - 1; j <= k + 1; j += 1.0) {
    const double w = v - j * kTwoPi;
    if (w >= l && w <= h) return w;
  }
  return v;
}

}  // namespace

bool share_face(const Box<3>& a, const Box<3>& b, int first, const std::array<bool, 3>& wraps, const Box<3>& domain) {
  for (int k = first; k < 3; ++k) {
    bool touch = hi(a(k)) == lo(b(k)) || hi(b(k)) == lo(a(k));
    if (!touch && wraps[k])
      touch = (hi(a(k)) == hi(domain(k)) && lo(b(k)) == lo(domain(k))) ||
              (hi(b(k)) == hi(domain(k)) && lo(a(k)) == lo(domain(k)));
    if (!touch) continue;
    bool rest = true;
    for (int j = first; j < 3; ++j)
      if (j != k && !positive_overlap(a(j), b(j))) rest = false;
    if (rest) return true;
  }
  return false;
}

BoxIndex::BoxIndex(const std::vector<Box<3>>& boxes, const Box<3>& domain, int first_axis)
    : boxes_(boxes), domain_(domain), first_axis_(first_axis), n_(first_axis == 0 ? 32 : 128) {
  const int dims = 3 - first_axis_;
  cells_.resize(static_cast<std::size_t>(std::pow(n_, dims)));
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    std::array<int, 3> a{0, 0, 0}, b{0, 0, 0};
    for (int k = first_axis_; k < 3; ++k) a[k] = cell(k, lo(boxes_[i](k))), b[k] = cell(k, hi(boxes_[i](k)));
    for (int x = a[0]; x <= b[0]; ++x)
      for (int y = a[1]; y <= b[1]; ++y)
        for (int z = a[2]; z <= b[2]; ++z) {
          const std::size_t c = first_axis_ == 0 ? (static_cast<std::size_t>(x) * n_ + y) * n_ + z
                                                 : static_cast<std::size_t>(y) * n_ + z;
          cells_[c].push_back(static_cast<int>(i));
        }
  }
}

int BoxIndex::cell(int axis, double v) const {
  const double l = lo(domain_(axis)), h = hi(domain_(axis));
  if (!(h > l)) return 0;
  const int c = static_cast<int>(std::floor((v - l) / (h - l) * n_));
  return std::clamp(c, 0, n_ - 1);
}

std::vector<int> BoxIndex::containing(const std::array<double, 3>& p, const std::array<bool, 3>& wraps) const {
  std::array<double, 3> q = p;
  for (int k = first_axis_; k < 3; ++k)
    if (wraps[k] || q[k] < lo(domain_(k)) || q[k] > hi(domain_(k))) q[k] = into(q[k], lo(domain_(k)), hi(domain_(k)));
  std::vector<int> out;
  for (int k = first_axis_; k < 3; ++k)
    if (q[k] < lo(domain_(k)) || q[k] > hi(domain_(k))) return out;
  const std::size_t c = first_axis_ == 0
                            ? (static_cast<std::size_t>(cell(0, q[0])) * n_ + cell(1, q[1])) * n_ + cell(2, q[2])
                            : static_cast<std::size_t>(cell(1, q[1])) * n_ + cell(2, q[2]);
  for (const int i : cells_[c]) {
    bool in = true;
    for (int k = first_axis_; k < 3; ++k)
      if (!contains(boxes_[i](k), q[k])) in = false;
    if (in) out.push_back(i);
  }
  return out;
}

int BoxIndex::enclosing(const Box<3>& b, const std::array<bool, 3>& wraps) const {
  UpwardRounding up;
  std::array<double, 3> q{};
  Box<3> lift = b;
  for (int k = first_axis_; k < 3; ++k) {
    const double m = mid(b(k));
    q[k] = into(m, lo(domain_(k)), hi(domain_(k)));
    const double turns = std::round((m - q[k]) / kTwoPi);
    if (turns != 0.0) lift(k) = b(k) - Interval(turns) * two_pi_interval();
  }
  for (const int i : containing(q, wraps)) {
    bool in = true;
    for (int k = first_axis_; k < 3; ++k)
      if (!subset(lift(k), boxes_[i](k))) in = false;
    if (in) return i;
  }
  return -1;
}

std::vector<std::vector<int>> box_contacts(const std::vector<Box<3>>& boxes, const std::vector<char>& keep,
                                           int first, const std::array<bool, 3>& wraps, const Box<3>& domain,
                                           bool closed) {
  const int n = static_cast<int>(boxes.size());
  std::vector<std::vector<int>> adjacent(n);
  auto meets = [&](const Interval& a, const Interval& b) {
    return closed ? std::max(lo(a), lo(b)) <= std::min(hi(a), hi(b)) : positive_overlap(a, b);
  };
  for (int k = first; k < 3; ++k) {
    const int j = k == first ? first + 1 : first;  // another axis to sort by
    std::unordered_map<double, std::vector<int>> by_lo;
    for (int i = 0; i < n; ++i)
      if (keep[i]) by_lo[lo(boxes[i](k))].push_back(i);
    std::unordered_map<double, double> widest;
    for (auto& [v, list] : by_lo) {
      std::sort(list.begin(), list.end(), [&](int a, int b) { return lo(boxes[a](j)) < lo(boxes[b](j)); });
      double w = 0.0;
      for (const int i : list) w = std::max(w, width(boxes[i](j)));
      widest[v] = w;
    }
    for (int i = 0; i < n; ++i) {
      if (!keep[i]) continue;
      double v = hi(boxes[i](k));
      if (wraps[k] && v == hi(domain(k))) v = lo(domain(k));
      const auto it = by_lo.find(v);
      if (it == by_lo.end()) continue;
      const std::vector<int>& list = it->second;
      const double from = lo(boxes[i](j)) - widest[v];
      auto at = std::lower_bound(list.begin(), list.end(), from,
                                 [&](int a, double x) { return lo(boxes[a](j)) < x; });
      for (; at != list.end() && lo(boxes[*at](j)) <= hi(boxes[i](j)); ++at) {
        const int b = *at;
        if (b == i) continue;
        bool rest = true;
        for (int l = first; l < 3; ++l)
          if (l != k && !meets(boxes[i](l), boxes[b](l))) rest = false;
        if (!rest) continue;
        adjacent[i].push_back(b);
        adjacent[b].push_back(i);
      }
    }
  }
  for (auto& a : adjacent) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  return adjacent;
}

PostureGraph::PostureGraph(const std::vector<PavingBox>& free, int dimension, const std::array<bool, 3>& wraps,
                           const Box<3>& domain)
    : boxes_([&] {
        std::vector<Box<3>> b;
        for (const PavingBox& p : free) b.push_back(p.box);
        return b;
      }()),
      index_(boxes_, domain, dimension == 3 ? 0 : 1) {
  const int first = dimension == 3 ? 0 : 1;
  const int n = static_cast<int>(free.size());
  std::vector<char> keep(n);
  for (int i = 0; i < n; ++i) keep[i] = free[i].det_sign != 0;
  adjacent_ = box_contacts(boxes_, keep, first, wraps, domain, false);
  for (int i = 0; i < n; ++i)
    std::erase_if(adjacent_[i], [&](int b) { return free[b].det_sign != free[i].det_sign; });
  component_.assign(n, -1);
  for (int s = 0; s < n; ++s) {
    if (free[s].det_sign == 0 || component_[s] >= 0) continue;
    const int id = static_cast<int>(info_.size());
    ComponentInfo c;
    c.det_sign = free[s].det_sign;
    std::deque<int> queue = {s};
    component_[s] = id;
    while (!queue.empty()) {
      const int i = queue.front();
      queue.pop_front();
      ++c.boxes;
      double v = 1.0;
      for (int k = first; k < 3; ++k) v *= hi(free[i].box(k)) - lo(free[i].box(k));
      c.measure += v;
      for (const int b : adjacent_[i])
        if (component_[b] < 0) component_[b] = id, queue.push_back(b);
    }
    info_.push_back(c);
  }
}

std::vector<int> PostureGraph::chain(int from, int to) const {
  std::vector<int> prev(boxes_.size(), -2);
  std::deque<int> queue = {from};
  prev[from] = -1;
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    if (i == to) break;
    for (const int b : adjacent_[i])
      if (prev[b] == -2) prev[b] = i, queue.push_back(b);
  }
  std::vector<int> out;
  if (prev[to] == -2) return out;
  for (int i = to; i >= 0; i = prev[i]) out.push_back(i);
  std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace thom
