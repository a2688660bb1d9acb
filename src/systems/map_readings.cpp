#include "systems/map_readings.hpp"

namespace thom {

MapReadings::MapReadings(const KinematicMap& map)
    : all_({map.f(0), map.f(1), map.df(0, 0), map.df(0, 1), map.df(1, 0), map.df(1, 1),
            map.sigma(), map.dsigma(0), map.dsigma(1)}),
      cheap_({map.sigma(), map.f(0), map.f(1), map.df(0, 0), map.df(0, 1), map.df(1, 0), map.df(1, 1)}),
      axis_offset_({map.det_factors() ? map.axis2_offset(0) : TrigPoly()}),
      sigma_is_det_(!map.det_factors()),
      params_(map.param_box()) {}

namespace {
Interval value_of(const TrigBundle& b, int poly, const Harmonics& h, const Deviations* deviation) {
  return deviation ? b.value(poly, h, *deviation) : b.value(poly, h);
}
}  // namespace

// det Df as the product of the enclosures of Df: often much tighter than the expanded
// polynomial along the singular curve.
template <class Df>
Interval MapReadings::narrowed_sigma(const Interval& sigma, Df df) const {
  return sigma_is_det_ ? narrower(sigma, df(0) * df(3) - df(1) * df(2)) : sigma;
}

MapReadings::Reading MapReadings::read(const Box<2>& theta, const Deviations* dev) const {
  thread_local Harmonics h;
  evaluate_harmonics(all_.waves(), theta(0), theta(1), h);
  auto at = [&](int k) { return value_of(all_, k, h, dev); };
  Reading r;
  r.f = IVector<2>(at(kRho2), at(kZ));
  r.df << at(kDf11), at(kDf12), at(kDf21), at(kDf22);
  r.sigma = narrowed_sigma(at(kSigma), [&](int i) { return r.df(i / 2, i % 2); });
  r.dsigma = IVector<2>(at(kDs2), at(kDs3));
  return r;
}

void MapReadings::sigma_and_image(const Box<2>& theta, Interval& sigma, IVector<2>& f, const Deviations* dev,
                                  bool always_image) const {
  thread_local Harmonics h;
  evaluate_harmonics(cheap_.waves(), theta(0), theta(1), h);
  auto at = [&](int k) { return value_of(cheap_, k, h, dev); };
  sigma = narrowed_sigma(at(0), [&](int i) { return at(3 + i); });
  if (always_image || contains_zero(sigma)) f = IVector<2>(at(1), at(2));
}

bool MapReadings::may_meet_line(const Box<2>& theta) const {
  if (sigma_is_det_) return false;
  thread_local Harmonics h;
  evaluate_harmonics(axis_offset_.waves(), theta(0), theta(1), h);
  return contains_zero(axis_offset_.value(0, h));
}

}  // namespace thom
