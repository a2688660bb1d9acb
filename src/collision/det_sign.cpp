#include "collision/det_sign.hpp"

namespace thom {
namespace {
std::vector<TrigPoly> polys(const KinematicMap& map) {
  std::vector<TrigPoly> p = {map.sigma(), map.df(0, 0), map.df(0, 1), map.df(1, 0), map.df(1, 1)};
  if (map.det_factors()) p.push_back(map.axis2_offset(0));
  return p;
}
}  // namespace

DetSign::DetSign(const KinematicMap& map) : bundle_(polys(map)), factors_(map.det_factors()) {}

Interval DetSign::det(const Box<2>& theta) const {
  thread_local Harmonics h;
  evaluate_harmonics(bundle_.waves(), theta(0), theta(1), h);
  const Interval sigma = bundle_.value(0, h);
  const Interval a = bundle_.value(1, h), b = bundle_.value(2, h), c = bundle_.value(3, h), d = bundle_.value(4, h);
  const Interval product = a * d - b * c;
  const Interval expanded = factors_ ? bundle_.value(5, h) * sigma : sigma;
  return narrower(expanded, product);
}

}  // namespace thom
