#include "search/joint_domain.hpp"

#include <algorithm>
#include <cmath>

#include "arith/constants.hpp"
#include "arith/rounding.hpp"

namespace thom {

Where locate_mod_2pi(const Interval& x, const Interval& a) {
  if (!(width(x) < kTwoPi) || !(width(a) < kTwoPi)) {
    // a covers the circle, or x wraps around it: only "inside the full circle" is certain.
    return width(a) >= hi(two_pi_interval()) ? Where::Inside : Where::Straddles;
  }
  const double k0 = std::round((mid(x) - mid(a)) / kTwoPi);
  bool any_overlap = false;
  for (double k = k0 - 1; k <= k0 + 1; k += 1.0) {
    const Interval xk = x - Interval(k) * two_pi_interval();
    if (subset(xk, a)) return Where::Inside;
    if (overlaps(xk, a)) any_overlap = true;
  }
  return any_overlap ? Where::Straddles : Where::Outside;
}

bool covers_circle(const Interval& theta) {
  UpwardRounding up;
  return lo(Interval(hi(theta)) - Interval(lo(theta))) >= hi(two_pi_interval());
}

JointDomain::JointDomain(const Interval& theta2, const Interval& theta3, std::vector<Interval> bands)
    : theta2_(theta2), theta3_(theta3), bands_(std::move(bands)),
      border_{!covers_circle(theta2), !covers_circle(theta3)} {
  std::sort(bands_.begin(), bands_.end(),
            [](const Interval& a, const Interval& b) { return lo(a) < lo(b); });
}

Where JointDomain::locate(const Box<2>& b) const {
  const Where w2 = locate_mod_2pi(b(0), theta2_), w3 = locate_mod_2pi(b(1), theta3_);
  if (w2 == Where::Outside || w3 == Where::Outside) return Where::Outside;
  if (w2 == Where::Inside && w3 == Where::Inside) return Where::Inside;
  return Where::Straddles;
}

Where JointDomain::locate_band(const Box<2>& b) const {
  bool straddles = false;
  for (const Interval& band : bands_) {
    const Where w = locate_mod_2pi(b(1), band);
    if (w == Where::Inside) return Where::Inside;
    if (w == Where::Straddles) straddles = true;
  }
  return straddles ? Where::Straddles : Where::Outside;
}

bool JointDomain::meets_border(const Box<2>& b) const {
  for (int i = 0; i < 2; ++i) {
    if (!border_[i]) continue;
    const Interval& t = theta(i);
    // b(i) may hold an end of θi modulo 2π (an end as a point interval: any lift).
    if (locate_mod_2pi(b(i), Interval(lo(t))) != Where::Outside) return true;
    if (locate_mod_2pi(b(i), Interval(hi(t))) != Where::Outside) return true;
  }
  return false;
}

std::vector<Box<2>> JointDomain::outside_bands() const {
  // Cut θ3 of J at the band edges and keep the pieces outside every band.
  std::vector<double> cuts = {lo(theta3_), hi(theta3_)};
  for (const Interval& band : bands_)
    for (double c : {lo(band), hi(band)})
      if (lo(theta3_) < c && c < hi(theta3_)) cuts.push_back(c);
  std::sort(cuts.begin(), cuts.end());
  std::vector<Box<2>> out;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (!(cuts[i] < cuts[i + 1])) continue;
    const Interval piece(cuts[i], cuts[i + 1], true);
    if (locate_band(Box<2>(theta2_, piece)) == Where::Inside) continue;
    out.emplace_back(theta2_, piece);
  }
  return out;
}

Box<2> JointDomain::reduce(const Box<2>& b) {
  Box<2> r;
  for (int i = 0; i < 2; ++i) {
    const double k = std::floor((mid(b(i)) + kPi) / kTwoPi);
    r(i) = b(i) - Interval(k) * two_pi_interval();
  }
  return r;
}

}  // namespace thom
