#include "collision/accessibility.hpp"

#include <algorithm>
#include <limits>

namespace thom {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int widest_axis(const Box<3>& x, int first) {
  int axis = first;
  for (int i = first; i < 3; ++i)
    if (width(x(i)) > width(x(axis))) axis = i;
  return axis;
}

// Consecutive intervals [a, b], [b, c] merged.
std::vector<Interval> merged(std::vector<Interval> v) {
  std::sort(v.begin(), v.end(), [](const Interval& a, const Interval& b) { return lo(a) < lo(b); });
  std::vector<Interval> out;
  for (const Interval& x : v) {
    if (!out.empty() && lo(x) <= hi(out.back())) out.back() = hull(out.back(), x);
    else out.push_back(x);
  }
  return out;
}
}  // namespace

PavingClass classify_box(PairTester::OnBox& on_box, const Box<3>& x, int pairs, int depth, int first_axis) {
  const BoxVerdict v = test_box(on_box, x, pairs);
  const PavingClass k = v.kind();
  if (k != PavingClass::Undecided || depth == 0) return k;
  const auto halves = bisect<3>(x, widest_axis(x, first_axis));
  const PavingClass a = classify_box(on_box, halves.first, pairs, depth - 1, first_axis);
  if (a == PavingClass::Undecided) return a;
  const PavingClass b = classify_box(on_box, halves.second, pairs, depth - 1, first_axis);
  return a == b ? a : PavingClass::Undecided;
}

Accessibility point_access(const CollisionAnalysis& a, PairTester::OnBox& on_box, const Box<2>& joint) {
  UpwardRounding up;
  const int pairs = a.tester().pair_count();
  Accessibility r;
  if (!a.uses_theta1()) {
    const PavingClass k = classify_box(on_box, Box<3>(Interval(0.0), joint(0), joint(1)), pairs, 6, 1);
    r.verdict = k == PavingClass::Free ? Access::Free : k == PavingClass::Colliding ? Access::Colliding : Access::Undecided;
    return r;
  }
  std::vector<Interval> stack = {a.spec().theta1}, free;
  bool all_free = true, all_colliding = true;
  while (!stack.empty()) {
    const Interval t = stack.back();
    stack.pop_back();
    const PavingClass k = classify_box(on_box, Box<3>(t, joint(0), joint(1)), pairs, 2, 1);
    if (k == PavingClass::Free) {
      free.push_back(t);
      all_colliding = false;
      continue;
    }
    if (k == PavingClass::Colliding) {
      all_free = false;
      continue;
    }
    if (width(t) >= a.spec().precision) {
      const double m = mid(t);
      stack.push_back(Interval(m, hi(t), true));
      stack.push_back(Interval(lo(t), m, true));
      continue;
    }
    all_free = all_colliding = false;
  }
  r.free_theta1 = merged(free);
  r.verdict = all_free ? Access::Free
              : all_colliding ? Access::Colliding
              : r.free_theta1.empty() ? Access::Undecided
                                      : Access::PartlyFree;
  if (r.verdict == Access::Free) r.free_theta1 = {a.spec().theta1};
  return r;
}

Box<3> segment_box(const Vec3I& w0, const Vec3I& w1, double t0, double t1) {
  Box<3> b;
  for (int i = 0; i < 3; ++i) {
    const Interval at0 = (Interval(1.0) - Interval(t0)) * w0[i] + Interval(t0) * w1[i];
    const Interval at1 = (Interval(1.0) - Interval(t1)) * w0[i] + Interval(t1) * w1[i];
    b(i) = hull(at0, at1);
  }
  return b;
}

PathReport path_report(const CollisionAnalysis& a, PairTester::OnBox& on_box, const PathSpec& path) {
  UpwardRounding up;
  const int pairs = a.tester().pair_count();
  const int first = a.uses_theta1() ? 0 : 1;
  const double precision = a.spec().precision;
  PathReport r;
  r.name = path.name;
  struct Piece {
    double u0, u1;  // global path parameter
    int verdict;    // collision: PavingClass; det: sign or 2 (unknown)
  };
  std::vector<Piece> collision, det;
  for (std::size_t k = 0; k + 1 < path.waypoints.size(); ++k) {
    const Vec3I& w0 = path.waypoints[k];
    const Vec3I& w1 = path.waypoints[k + 1];
    auto box_of = [&](double t0, double t1) {
      Box<3> b = segment_box(w0, w1, t0, t1);
      if (!a.uses_theta1()) b(0) = Interval(0.0);
      return b;
    };
    auto narrow = [&](const Box<3>& b, int from) {
      double w = 0.0;
      for (int i = from; i < 3; ++i) w = std::max(w, width(b(i)));
      return w < precision;
    };
    // Parameter intervals in order (depth first, left first).
    std::vector<std::pair<double, double>> stack = {{1.0, 0.0}};
    stack.back() = {0.0, 1.0};
    while (!stack.empty()) {
      const auto [t0, t1] = stack.back();
      stack.pop_back();
      const Box<3> b = box_of(t0, t1);
      const PavingClass c = test_box(on_box, b, pairs).kind();
      if (c == PavingClass::Undecided && !narrow(b, first) && t1 - t0 > 1e-15) {
        const double m = 0.5 * (t0 + t1);
        stack.push_back({m, t1});
        stack.push_back({t0, m});
        continue;
      }
      collision.push_back({k + t0, k + t1, static_cast<int>(c)});
    }
    stack = {{0.0, 1.0}};
    while (!stack.empty()) {
      const auto [t0, t1] = stack.back();
      stack.pop_back();
      const Box<3> b = box_of(t0, t1);
      const int s = a.det_sign().sign(Box<2>(b(1), b(2)));
      if (s == 0 && !narrow(b, 1) && t1 - t0 > 1e-15) {
        const double m = 0.5 * (t0 + t1);
        stack.push_back({m, t1});
        stack.push_back({t0, m});
        continue;
      }
      det.push_back({k + t0, k + t1, s == 0 ? 2 : s});
    }
  }
  // Collision: the first piece not proved free.
  r.collision = 0;
  r.first_collision = Interval(kNaN, kNaN, true);
  for (std::size_t i = 0; i < collision.size(); ++i) {
    const Piece& p = collision[i];
    if (p.verdict == static_cast<int>(PavingClass::Free)) continue;
    if (p.verdict == static_cast<int>(PavingClass::Colliding)) {
      r.collision = 1;
      r.first_collision = Interval(p.u0, p.u0, true);  // every u of the piece collides
      // Undecided pieces before it: the first collision may come earlier.
      for (std::size_t j = 0; j < i; ++j)
        if (collision[j].verdict != static_cast<int>(PavingClass::Free)) {
          r.first_collision = Interval(collision[j].u0, p.u0, true);
          break;
        }
      break;
    }
    if (r.collision == 0) {
      r.collision = 2;
      r.first_collision = Interval(p.u0, p.u1, true);
    }
  }
  if (r.collision == 2) {
    // A proved collision after the undecided piece makes the path colliding.
    for (const Piece& p : collision)
      if (p.verdict == static_cast<int>(PavingClass::Colliding)) {
        r.collision = 1;
        r.first_collision = Interval(lo(r.first_collision), p.u0, true);
        break;
      }
  }
  // Singularities: sign changes between proved pieces, unknown pieces between equal signs.
  int last_sign = 0;
  double last_end = 0.0;
  std::vector<Interval> unknown_since;
  double unknown_from = kNaN;
  for (const Piece& p : det) {
    if (p.verdict == 2) {
      if (std::isnan(unknown_from)) unknown_from = p.u0;
      continue;
    }
    if (last_sign != 0 && p.verdict != last_sign) {
      r.crossings.push_back(Interval(last_end, p.u0, true));
    } else if (!std::isnan(unknown_from)) {
      r.may_vanish.push_back(Interval(unknown_from, p.u0, true));
    }
    unknown_from = kNaN;
    last_sign = p.verdict;
    last_end = p.u1;
  }
  if (!std::isnan(unknown_from)) r.may_vanish.push_back(Interval(unknown_from, det.back().u1, true));
  if (!r.crossings.empty()) r.singular = 1;
  else if (!r.may_vanish.empty()) r.singular = 2;
  else {
    r.singular = 0;
    r.det_sign = static_cast<std::int8_t>(last_sign);
  }
  return r;
}

}  // namespace thom
