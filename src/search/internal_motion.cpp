#include "search/internal_motion.hpp"

#include <algorithm>

#include "arith/interval_eigen.hpp"
#include "search/cancel.hpp"
#include "trig/trig_bundle.hpp"

namespace thom {
namespace {

constexpr double kMinWidth = 1e-12;
// At most this many θ3-intervals are examined. The lines of a manipulator, or of a
// parameter box of a sweep, take a few dozen; only a box so wide that p_x and p_y may
// vanish on a whole range of θ3 (d4 = [0.5, 3] with d3 = 1.5) would be cut to kMinWidth
// everywhere there (10^12 intervals). The intervals not examined then are reported as
// lines whose bands are set aside: undecided (reason 4), which is sound, and quick.
constexpr std::size_t kMaxIntervals = std::size_t{1} << 16;

struct AxisOffset {
  TrigBundle bundle;  // p_x, p_y, p_x'
  IVector<3> at(const Interval& t3) const {
    thread_local Harmonics h;
    evaluate_harmonics(bundle.waves(), Interval(0.0), t3, h);
    return IVector<3>(bundle.value(0, h), bundle.value(1, h), bundle.value(2, h));
  }
};

// p_x has strictly opposite signs at two values of θ3 a little outside the enclosure,
// for every parameter of the box: each robot has a zero of p_x between them (where p_y ≡ 0,
// a line). The enclosure holds the zeros tightly, so its own ends may not be signed.
bool crosses_for_every_robot(const AxisOffset& p, const Interval& line) {
  for (const double step : {1e-12, 1e-9, 1e-6, 1e-3}) {
    const Interval a = p.at(Interval(lo(line) - step))(0), b = p.at(Interval(hi(line) + step))(0);
    if ((hi(a) < 0.0 && lo(b) > 0.0) || (lo(a) > 0.0 && hi(b) < 0.0)) return true;
  }
  return false;
}

}  // namespace

bool reaches_the_onset(const Parameters& p) {
  const auto zero = [](const Interval& x) { return lo(x) == 0.0 && hi(x) == 0.0; };
  return zero(p.r3) && zero(p.beta3) && !(hi(p.d3) < lo(p.d4)) && !(hi(p.d4) < lo(p.d3));
}

InternalMotion find_internal_motion(const KinematicMap& map, const Interval& theta3,
                                    double band_width, bool set_aside_unproved) {
  UpwardRounding up;
  const AxisOffset p{TrigBundle({map.axis2_offset(0), map.axis2_offset(1),
                                 map.axis2_offset(0).derivative(1)})};
  std::vector<Interval> stack = {theta3}, found;
  std::size_t examined = 0;
  bool capped = false;
  while (!stack.empty()) {
    if (++examined % 1024 == 0) throw_if_cancelled();
    if (examined > kMaxIntervals) {
      capped = true;
      found.insert(found.end(), stack.begin(), stack.end());
      break;
    }
    Interval x = stack.back();
    stack.pop_back();
    IVector<3> v = p.at(x);
    if (!contains_zero(v(0)) || !contains_zero(v(1))) continue;
    // 1-D interval Newton on p_x narrows x to the hull of the zeros over the parameters.
    bool stalled = false, empty = false;
    while (!contains_zero(v(2))) {
      const double c = mid(x);
      const Interval n = Interval(c) - p.at(Interval(c))(0) / v(2);
      Interval next;
      if (!intersect(n, x, next)) {
        empty = true;
        break;
      }
      stalled = !(width(next) < 0.9 * width(x));
      x = next;
      v = p.at(x);
      if (stalled) break;
    }
    if (empty || !contains_zero(v(0)) || !contains_zero(v(1))) continue;
    if (stalled || width(x) < kMinWidth) {
      found.push_back(x);
      continue;
    }
    const double m = mid(x);
    stack.push_back(Interval(m, hi(x), true));
    stack.push_back(Interval(lo(x), m, true));
  }
  std::sort(found.begin(), found.end(),
            [](const Interval& a, const Interval& b) { return lo(a) < lo(b); });
  InternalMotion im;
  for (const Interval& f : found) {
    if (!im.lines.empty() && lo(f) <= hi(im.lines.back()))
      im.lines.back() = hull(im.lines.back(), f);
    else
      im.lines.push_back(f);
  }
  for (const Interval& line : im.lines)
    im.proved.push_back(!capped && map.det_factors() && crosses_for_every_robot(p, line) ? 1 : 0);
  // Running through a line needs p_x to cross zero there (line_roots.hpp proves roots on
  // it by Newton on p_x): where some robot may have no zero, or a double one (the onset
  // d4 = d3 at r3 = 0, where the two lines are one), the searches would cut the pairs of
  // that line down to the floor. A point manipulator's (set_aside_unproved) are set aside
  // like accidental ones; over a box the continuation runs through them (case_analysis.cpp).
  const bool all_proved = std::find(im.proved.begin(), im.proved.end(), 0) == im.proved.end();
  im.set_aside = (capped || !map.det_factors() || (set_aside_unproved && !all_proved)) && !im.lines.empty();
  for (const Interval& line : im.lines) {
    const double half = im.set_aside ? 0.5 * std::max(band_width - width(line), 0.0) : 0.0;
    im.bands.push_back(line + symmetric(half));
  }
  return im;
}

}  // namespace thom
