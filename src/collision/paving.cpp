#include "collision/paving.hpp"

namespace thom {

FlatBox flatten(const PavingState& s) {
  FlatBox f{};
  for (int i = 0; i < 3; ++i) f[2 * i] = lo(s.box(i)), f[2 * i + 1] = hi(s.box(i));
  f[6] = static_cast<double>(s.free_pairs);
  f[7] = s.free ? 1.0 : 0.0;
  return f;
}

PavingState unflatten_paving(const FlatBox& f) {
  PavingState s;
  for (int i = 0; i < 3; ++i) s.box(i) = Interval(f[2 * i], f[2 * i + 1], true);
  const double mask = f[6];
  s.free_pairs = mask >= 0.0 && mask < 0x1p52 ? static_cast<std::uint64_t>(mask) : 0;
  s.free = f[7] == 1.0;
  return s;
}

std::array<std::uint64_t, 2> mask_words(const PairMask& m) {
  static_assert(kMaxPairs == 128);
  if (m.none()) return {0, 0};
  return {(m & PairMask(~std::uint64_t{0})).to_ullong(), (m >> 64).to_ullong()};
}
PairMask mask_of(const std::array<std::uint64_t, 2>& w) {
  PairMask m;
  for (int p = 0; p < kMaxPairs; ++p) m[p] = (w[p / 64] >> (p % 64)) & 1u;
  return m;
}

BoxVerdict test_box(PairTester::OnBox& on_box, const Box<3>& x, int pairs) {
  on_box.reset(x);
  BoxVerdict v;
  for (int p = 0; p < pairs; ++p) {
    const PairVerdict r = on_box.test(p);
    if (r == PairVerdict::Colliding) v.colliding[p] = true;
    else if (r == PairVerdict::Unknown) v.unknown[p] = true;
  }
  return v;
}

PavingProblem::PavingProblem(const PairTester& tester, const DetSign& det, double precision,
                             double singular_precision, bool uses_theta1)
    : tester_(tester),
      det_(det),
      precision_(precision),
      singular_precision_(singular_precision),
      first_axis_(uses_theta1 ? 0 : 1),
      on_box_(tester) {}

void PavingProblem::emit(const PavingState& x, PavingClass kind, const PairMask& pairs, int det_sign,
                         SearchStats& stats) {
  PavingBox b;
  b.box = x.box;
  b.kind = kind;
  b.det_sign = static_cast<std::int8_t>(det_sign);
  b.pairs = mask_words(pairs);
  boxes.push_back(b);
  if (kind == PavingClass::Free) ++stats.excluded;
  else if (kind == PavingClass::Colliding) ++stats.solutions;
  else ++stats.indeterminate;
}

void PavingProblem::process(const PavingState& x, std::vector<PavingState>& children, SearchStats& stats) {
  PavingState next = x;
  if (!x.free) {
    on_box_.reset(x.box);
    PairMask colliding, unknown;
    for (int p = 0; p < tester_.pair_count(); ++p) {
      if (p < kInheritedPairs && ((x.free_pairs >> p) & 1u)) continue;
      const PairVerdict r = on_box_.test(p);
      if (r == PairVerdict::Colliding) colliding[p] = true;
      else if (r == PairVerdict::Unknown) unknown[p] = true;
      else if (p < kInheritedPairs) next.free_pairs |= std::uint64_t{1} << p;
    }
    const Box<2> joint(x.box(1), x.box(2));
    if (colliding.any()) return emit(x, PavingClass::Colliding, colliding, det_.sign(joint), stats);
    if (unknown.any()) {
      // Only the joints the undecided pairs depend on are cut (and measured).
      unsigned joints = 0;
      for (int p = 0; p < tester_.pair_count(); ++p)
        if (unknown[p]) joints |= tester_.joints_of(p);
      if (first_axis_ == 1) joints &= ~1u;
      int axis = -1;
      for (int i = first_axis_; i < 3; ++i)
        if (((joints >> i) & 1u) && (axis < 0 || width(x.box(i)) > width(x.box(axis)))) axis = i;
      if (axis < 0 || width(x.box(axis)) < precision_)
        return emit(x, PavingClass::Undecided, unknown, det_.sign(joint), stats);
      ++stats.bisections;
      const auto halves = bisect<3>(x.box, axis);
      PavingState a = next, b = next;
      a.box = halves.first;
      b.box = halves.second;
      children.push_back(a);
      children.push_back(b);
      return;
    } else {
      next.free = true;
      next.free_pairs = 0;
    }
  }
  if (next.free) {
    const Box<2> joint(x.box(1), x.box(2));
    const int sign = det_.sign(joint);
    if (sign != 0 || max_width<2>(joint) < singular_precision_) return emit(x, PavingClass::Free, PairMask(), sign, stats);
  }
  // A free box is cut for the det sign only: over (θ2, θ3).
  int axis = 1;
  for (int i = 1; i < 3; ++i)
    if (width(x.box(i)) > width(x.box(axis))) axis = i;
  ++stats.bisections;
  const auto halves = bisect<3>(x.box, axis);
  PavingState a = next, b = next;
  a.box = halves.first;
  b.box = halves.second;
  children.push_back(a);
  children.push_back(b);
}

}  // namespace thom
