#include "systems/map_readings.hpp"

namespace thom {

MapReadings::MapReadings(const KinematicMap& map)
    : all_({map.f(0), map.f(1), map.df(0, 0), map.df(0, 1), map.df(1, 0), map.df(1, 1),
            map.sigma(), map.dsigma(0), map.dsigma(1)}),
      cheap_({map.sigma(), map.f(0), map.f(1), map.df(0, 0), map.df(0, 1), map.df(1, 0), map.df(1, 1)}),
      axis_offset_({map.det_factors() ? map.axis2_offset(0) : TrigPoly()}),
      sigma_is_det_(!map.det_factors()) {}

// det Df as the product of the enclosures of Df: often much tighter than the expanded
// polynomial along the singular curve.
Interval MapReadings::narrowed_sigma(const Interval& sigma, const Interval& a, const Interval& b,
                                     const Interval& c, const Interval& d) const {
  return sigma_is_det_ ? narrower(sigma, a * d - b * c) : sigma;
}

MapReadings::Reading MapReadings::read(const Box<2>& theta) const {
  thread_local Harmonics h;
  evaluate_harmonics(all_.waves(), theta(0), theta(1), h);
  Reading r;
  r.f = IVector<2>(all_.value(kRho2, h), all_.value(kZ, h));
  r.df << all_.value(kDf11, h), all_.value(kDf12, h), all_.value(kDf21, h),
      all_.value(kDf22, h);
  r.sigma = narrowed_sigma(all_.value(kSigma, h), r.df(0, 0), r.df(0, 1), r.df(1, 0), r.df(1, 1));
  r.dsigma = IVector<2>(all_.value(kDs2, h), all_.value(kDs3, h));
  return r;
}

void MapReadings::sigma_and_image(const Box<2>& theta, Interval& sigma, IVector<2>& f) const {
  thread_local Harmonics h;
  evaluate_harmonics(cheap_.waves(), theta(0), theta(1), h);
  sigma = narrowed_sigma(cheap_.value(0, h), cheap_.value(3, h), cheap_.value(4, h), cheap_.value(5, h),
                         cheap_.value(6, h));
  f = IVector<2>(cheap_.value(1, h), cheap_.value(2, h));
}

bool MapReadings::may_meet_line(const Box<2>& theta) const {
  if (sigma_is_det_) return false;
  thread_local Harmonics h;
  evaluate_harmonics(axis_offset_.waves(), theta(0), theta(1), h);
  return contains_zero(axis_offset_.value(0, h));
}

}  // namespace thom
