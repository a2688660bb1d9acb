#include "search/singular_cover.hpp"

#include <cmath>

#include "arith/constants.hpp"
#include "search/cancel.hpp"

namespace thom {
namespace {
// Nodes of one cover at most (about 150 MB). A cover of the output's depth 14 over a
// parameter box so wide that σ may vanish almost everywhere would take 4^14 nodes;
// past this bound cells are no longer split, so the kept leaves are larger: still a
// cover (every singular point lies in a kept leaf), only a coarser one.
constexpr std::size_t kMaxNodes = std::size_t{1} << 21;
}  // namespace

SingularCover::SingularCover(const MapReadings& map, int depth, bool whole_singular_set)
    : leaf_size_(kTwoPi / std::ldexp(1.0, depth)) {
  UpwardRounding up;
  const Interval side(-hi(pi_interval()), hi(pi_interval()));
  root_ = build(map, Box<2>(side, side), 0, depth, whole_singular_set);
}

// Returns the node index, or −1 when σ (with `whole`: det Df) cannot vanish on the cell.
int SingularCover::build(const MapReadings& map, const Box<2>& cell, int level, int depth, bool whole) {
  Interval sigma;
  IVector<2> f;
  map.sigma_and_image(cell, sigma, f, nullptr, whole);
  if (!contains_zero(sigma) && !(whole && map.may_meet_line(cell))) return -1;
  const int me = static_cast<int>(nodes_.size());
  nodes_.push_back({cell, f, -1});
  if (nodes_.size() % 4096 == 0) throw_if_cancelled();
  if (level == depth || nodes_.size() >= kMaxNodes) return me;
  const double m0 = mid(cell(0)), m1 = mid(cell(1));
  const Interval h0[2] = {Interval(lo(cell(0)), m0, true), Interval(m0, hi(cell(0)), true)};
  const Interval h1[2] = {Interval(lo(cell(1)), m1, true), Interval(m1, hi(cell(1)), true)};
  int kids[4];
  bool any = false;
  for (int i = 0; i < 4; ++i) {
    kids[i] = build(map, Box<2>(h0[i / 2], h1[i % 2]), level + 1, depth, whole);
    any = any || kids[i] >= 0;
  }
  if (!any) {  // σ ∌ 0 on every child: the cell holds no singular point after all
    nodes_.resize(me);
    return -1;
  }
  // Store the children contiguously (placeholders for the pruned ones).
  const int first = static_cast<int>(nodes_.size());
  std::optional<Box<2>> image;
  for (int i = 0; i < 4; ++i) {
    if (kids[i] >= 0) {
      const Node kid = nodes_[kids[i]];  // copied first: push_back may reallocate
      nodes_.push_back(kid);
      image = image ? box_hull<2>(*image, nodes_[kids[i]].image) : nodes_[kids[i]].image;
    } else {
      nodes_.push_back({Box<2>(), Box<2>(), -2});  // -2: pruned
    }
  }
  nodes_[me].child = first;
  nodes_[me].image = *image;
  return me;
}

void SingularCover::collect(int n, const Box<2>& box, double min_size, Query& q) const {
  const Node& node = nodes_[n];
  if (node.child == -2 || !box_overlaps<2>(node.cell, box)) return;
  if (node.child == -1 || box_subset<2>(node.cell, box) || width(node.cell(0)) <= min_size) {
    q.image = q.touches ? box_hull<2>(q.image, node.image) : node.image;
    q.touches = true;
    return;
  }
  for (int i = 0; i < 4; ++i) collect(node.child + i, box, min_size, q);
}

SingularCover::Query SingularCover::query(const Box<2>& box) const {
  Query q;
  if (root_ < 0) return q;
  if (!(width(box(0)) < kTwoPi) || !(width(box(1)) < kTwoPi)) {
    q.touches = true;
    q.image = nodes_[root_].image;
    return q;
  }
  const double min_size = 0.25 * std::max(width(box(0)), width(box(1)));
  // The lifts of the box that meet the base square [−π, π]².
  const double k0 = std::round(mid(box(0)) / kTwoPi), k1 = std::round(mid(box(1)) / kTwoPi);
  for (double a = k0 - 1; a <= k0 + 1; a += 1.0)
    for (double b = k1 - 1; b <= k1 + 1; b += 1.0) {
      const Box<2> lift(box(0) - Interval(a) * two_pi_interval(), box(1) - Interval(b) * two_pi_interval());
      collect(root_, lift, min_size, q);
    }
  return q;
}

std::vector<Box<2>> SingularCover::leaves() const {
  std::vector<Box<2>> out;
  for (const Node& n : nodes_)
    if (n.child == -1) out.push_back(n.cell);
  return out;
}

std::vector<Box<2>> SingularCover::leaf_images() const {
  std::vector<Box<2>> out;
  for (const Node& n : nodes_)
    if (n.child == -1) out.push_back(n.image);
  return out;
}

std::vector<Box<2>> singular_set_boxes(const MapReadings& map, double precision) {
  int depth = 0;
  while (depth < 14 && kTwoPi / std::ldexp(1.0, depth) > precision) ++depth;
  return SingularCover(map, depth, true).leaves();
}

}  // namespace thom
