#include "collision/pair_test.hpp"

#include <algorithm>
#include <cmath>

namespace thom {
namespace {

using D3 = std::array<double, 3>;

double ddot(const D3& a, const D3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
D3 dsub(const D3& a, const D3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
D3 lerp(const D3& a, const D3& b, double s) {
  return {a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2])};
}
double clamp01(double x) { return std::isfinite(x) ? std::clamp(x, 0.0, 1.0) : 0.0; }

// (1 − s)·a + s·b of two enclosures of body points: encloses the body point at s.
CentredPoint combine(const CentredPoint& a, const CentredPoint& b, double s) {
  if (s == 0.0) return a;
  if (s == 1.0) return b;
  const Interval u = Interval(1.0) - Interval(s), v(s);
  CentredPoint r;
  for (int i = 0; i < 3; ++i) r.value[i] = u * a.value[i] + v * b.value[i];
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) r.slope[k][i] = u * a.slope[k][i] + v * b.slope[k][i];
  return r;
}
Vec3I combine(const Vec3I& a, const Vec3I& b, double s) {
  if (s == 0.0) return a;
  if (s == 1.0) return b;
  const Interval u = Interval(1.0) - Interval(s), v(s);
  return {u * a[0] + v * b[0], u * a[1] + v * b[1], u * a[2] + v * b[2]};
}

// n·p(θ) over the box, by the centred form.
Interval along(const Vec3I& n, const CentredPoint& p, const Vec3I& offset) {
  Interval r = dot(n, p.value);
  for (int k = 0; k < 3; ++k)
    if (lo(offset[k]) != 0.0 || hi(offset[k]) != 0.0) r += dot(n, p.slope[k]) * offset[k];
  return r;
}

// A sub-segment [s0, s1] of a capsule's segment: its end enclosures and approximate ends.
struct Piece {
  CentredPoint a, b;
  D3 mid_a, mid_b;
};

Piece half(const Piece& p, int which) {
  const CentredPoint m = combine(p.a, p.b, 0.5);
  const D3 md = lerp(p.mid_a, p.mid_b, 0.5);
  return which == 0 ? Piece{p.a, m, p.mid_a, md} : Piece{m, p.b, md, p.mid_b};
}

// The separating plane at the midpoint's closest points, proved over the box.
bool separated(const Piece& a, const Piece& b, const Interval& radius, const Vec3I& offset) {
  const auto st = closest_parameters(a.mid_a, a.mid_b, b.mid_a, b.mid_b);
  const D3 nd = dsub(lerp(b.mid_a, b.mid_b, st[1]), lerp(a.mid_a, a.mid_b, st[0]));
  const double len = std::sqrt(ddot(nd, nd));
  if (!(len > 0.0) || !std::isfinite(len)) return false;
  const Vec3I n{Interval(nd[0] / len), Interval(nd[1] / len), Interval(nd[2] / len)};
  const Interval na0 = along(n, a.a, offset), na1 = along(n, a.b, offset);
  const Interval nb0 = along(n, b.a, offset), nb1 = along(n, b.b, offset);
  const Interval gap = Interval(std::min(lo(nb0), lo(nb1))) - Interval(std::max(hi(na0), hi(na1)));
  // |n| ≠ 1 after rounding: the plane separates by gap / |n|.
  const Interval norm = sqrt_nonneg(dot(n, n));
  return lo(gap) > hi(Interval(hi(radius)) * Interval(hi(norm)));
}

bool separated_split(const Piece& a, const Piece& b, const Interval& radius, const Vec3I& offset, int splits) {
  if (separated(a, b, radius, offset)) return true;
  if (splits == 0) return false;
  const D3 da = dsub(a.mid_b, a.mid_a), db = dsub(b.mid_b, b.mid_a);
  if (ddot(da, da) >= ddot(db, db))
    return separated_split(half(a, 0), b, radius, offset, splits - 1) &&
           separated_split(half(a, 1), b, radius, offset, splits - 1);
  return separated_split(a, half(b, 0), radius, offset, splits - 1) &&
         separated_split(a, half(b, 1), radius, offset, splits - 1);
}

// Bounds of the distance between two boxes.
Interval box_distance(const Vec3I& a, const Vec3I& b) {
  Interval near(0.0), far(0.0);
  for (int i = 0; i < 3; ++i) {
    const double gap = std::max({0.0, lo(Interval(lo(b[i])) - Interval(hi(a[i]))),
                                 lo(Interval(lo(a[i])) - Interval(hi(b[i])))});
    near += sqr(Interval(gap));
    const double span = std::max(mag(Interval(hi(b[i])) - Interval(lo(a[i]))),
                                 mag(Interval(hi(a[i])) - Interval(lo(b[i]))));
    far += sqr(Interval(span));
  }
  return Interval(lo(sqrt_nonneg(Interval(lo(near)))), hi(sqrt_nonneg(Interval(hi(far)))), true);
}

Vec3I box_hull(const Vec3I& a, const Vec3I& b) { return {hull(a[0], b[0]), hull(a[1], b[1]), hull(a[2], b[2])}; }

}  // namespace

std::array<double, 2> closest_parameters(const D3& p0, const D3& p1, const D3& q0, const D3& q1) {
  const D3 d1 = dsub(p1, p0), d2 = dsub(q1, q0), r = dsub(p0, q0);
  const double a = ddot(d1, d1), e = ddot(d2, d2), f = ddot(d2, r);
  constexpr double eps = 1e-300;
  if (a <= eps && e <= eps) return {0.0, 0.0};
  if (a <= eps) return {0.0, clamp01(f / e)};
  const double c = ddot(d1, r);
  if (e <= eps) return {clamp01(-c / a), 0.0};
  const double b = ddot(d1, d2), denom = a * e - b * b;
  double s = denom > 0.0 ? clamp01((b * f - c * e) / denom) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0.0) {
    t = 0.0;
    s = clamp01(-c / a);
  } else if (t > 1.0) {
    t = 1.0;
    s = clamp01((b - c) / a);
  }
  return {s, clamp01(t)};
}

PairTester::PairTester(const CollisionSpec& spec, const Parameters& params) : spec_(spec), chain_(params) {
  UpwardRounding up;
  for (const auto& [i, j] : spec.pairs) {
    const CapsuleSpec& a = spec.solids[i];
    const CapsuleSpec& b = spec.solids[j];
    // Bodies 0 (fixed) … 3; joint k+1 turns bodies k+1 and beyond relative to body k.
    const int ba = moving(a) ? static_cast<int>(a.body) : 0, bb = moving(b) ? static_cast<int>(b.body) : 0;
    unsigned joints = 0;
    for (int k = std::min(ba, bb); k < std::max(ba, bb); ++k) joints |= 1u << k;
    // θ1 turns everything about axis 1: it changes nothing for a fixed capsule on the axis.
    if ((joints & 1u) && !on_axis1(ba == 0 ? a : b)) joints |= 1u;
    else joints &= ~1u;
    pairs_.push_back({i, j, a.radius + b.radius, joints});
  }
}

PairTester::OnBox::OnBox(const PairTester& tester) : t_(tester), solids_(tester.spec_.solids.size()) {}

void PairTester::OnBox::reset(const Box<3>& x) {
  t_.chain_.over(x, state_, t_.spec_.method == PairMethod::SubSegments);
  for (int k = 0; k < 3; ++k) offset_[k] = x(k) - Interval(mid(x(k)));
  for (Solid& s : solids_) s.ready = false;
}

PairTester::OnBox::Solid& PairTester::OnBox::solid(int i) {
  Solid& s = solids_[i];
  if (s.ready) return s;
  const CapsuleSpec& c = t_.spec_.solids[i];
  const BodyMotion& m = state_[static_cast<int>(c.body)];
  if (t_.spec_.method == PairMethod::SubSegments) {
    s.whole_a = m.whole.apply(c.a);
    s.whole_b = m.whole.apply(c.b);
  } else {
    s.a = centred(m, c.a);
    s.b = centred(m, c.b);
    for (int k = 0; k < 3; ++k) s.mid_a[k] = mid(s.a.value[k]), s.mid_b[k] = mid(s.b.value[k]);
  }
  s.ready = true;
  return s;
}

PairVerdict PairTester::OnBox::test(int pair) {
  return t_.spec_.method == PairMethod::SubSegments ? subsegment_test(pair) : plane_test(pair);
}

PairVerdict PairTester::OnBox::plane_test(int pair) {
  const Pair& p = t_.pairs_[pair];
  const Solid& a = solid(p.a);
  const Solid& b = solid(p.b);
  const Piece pa{a.a, a.b, a.mid_a, a.mid_b}, pb{b.a, b.b, b.mid_a, b.mid_b};
  const auto st = closest_parameters(a.mid_a, a.mid_b, b.mid_a, b.mid_b);
  const D3 gap = dsub(lerp(b.mid_a, b.mid_b, st[1]), lerp(a.mid_a, a.mid_b, st[0]));
  if (std::sqrt(ddot(gap, gap)) > mid(p.radius)) {
    return separated_split(pa, pb, p.radius, offset_, kPlaneSplits) ? PairVerdict::Free : PairVerdict::Unknown;
  }
  // The witness pair at the midpoint's closest points.
  const Vec3I v = enclose(combine(a.a, a.b, st[0]), offset_);
  const Vec3I w = enclose(combine(b.a, b.b, st[1]), offset_);
  const Vec3I d = sub(v, w);
  const Interval dist2 = sqr(d[0]) + sqr(d[1]) + sqr(d[2]);
  const Interval r = Interval(lo(p.radius));
  if (lo(p.radius) >= 0.0 && hi(dist2) <= lo(sqr(r))) return PairVerdict::Colliding;
  return PairVerdict::Unknown;
}

PairVerdict PairTester::OnBox::subsegment_test(int pair) {
  const Pair& p = t_.pairs_[pair];
  const Solid& a = solid(p.a);
  const Solid& b = solid(p.b);
  struct Work {
    double s0, s1, t0, t1;
    int depth;
  };
  std::vector<Work> stack = {{0.0, 1.0, 0.0, 1.0, 0}};
  bool unknown = false;
  while (!stack.empty()) {
    const Work w = stack.back();
    stack.pop_back();
    const Vec3I ba = box_hull(combine(a.whole_a, a.whole_b, w.s0), combine(a.whole_a, a.whole_b, w.s1));
    const Vec3I bb = box_hull(combine(b.whole_a, b.whole_b, w.t0), combine(b.whole_a, b.whole_b, w.t1));
    const Interval d = box_distance(ba, bb);
    if (lo(p.radius) >= 0.0 && hi(d) <= lo(p.radius)) return PairVerdict::Colliding;
    if (lo(d) > hi(p.radius)) continue;
    if (w.depth == kSubSegmentDepth) {
      unknown = true;
      continue;
    }
    const double sm = 0.5 * (w.s0 + w.s1), tm = 0.5 * (w.t0 + w.t1);
    for (const auto& [s0, s1] : {std::pair{w.s0, sm}, std::pair{sm, w.s1}})
      for (const auto& [t0, t1] : {std::pair{w.t0, tm}, std::pair{tm, w.t1}}) stack.push_back({s0, s1, t0, t1, w.depth + 1});
  }
  return unknown ? PairVerdict::Unknown : PairVerdict::Free;
}

}  // namespace thom
