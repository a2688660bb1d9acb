#include "systems/cusp_system.hpp"

namespace thom {

CuspSystem::CuspSystem(const KinematicMap& map)
    : params_(map.param_box()), sigma_is_det_(!map.det_factors()) {
  UpwardRounding up;
  const TrigPoly w1 = -map.dsigma(1);
  const TrigPoly w2 = map.dsigma(0);
  const TrigPoly F1 = map.df(0, 0) * w1 + map.df(0, 1) * w2;
  const TrigPoly F2 = map.df(1, 0) * w1 + map.df(1, 1) * w2;
  bundle_ = TrigBundle({F1, F2, F1.derivative(0), F1.derivative(1), F2.derivative(0),
                        F2.derivative(1), map.sigma(), w1, w2, map.df(0, 0), map.df(0, 1),
                        map.df(1, 0), map.df(1, 1), map.f(0), map.f(1)});
  if (map.det_factors())
    lines_ = TrigBundle({map.axis2_offset(0), map.axis2_offset(0).derivative(1), w2.derivative(0)});
}

namespace {
Harmonics& scratch() {
  thread_local Harmonics h;
  return h;
}
}  // namespace

IVector<2> CuspSystem::value(const Box<2>& box) const {
  Harmonics& h = scratch();
  evaluate_harmonics(bundle_.waves(), box(0), box(1), h);
  return IVector<2>(bundle_.value(kF1, h), bundle_.value(kF2, h));
}

template <class At>
IMatrix<2> CuspSystem::jacobian_with(const Box<2>& box, At at) const {
  Harmonics& h = scratch();
  evaluate_harmonics(bundle_.waves(), box(0), box(1), h);
  IMatrix<2> j;
  j << at(kJ11, h), at(kJ12, h), at(kJ21, h), at(kJ22, h);
  return j;
}

IMatrix<2> CuspSystem::jacobian(const Box<2>& box) const {
  return jacobian_with(box, [&](int k, const Harmonics& h) { return bundle_.value(k, h); });
}

template <class At>
CuspSystem::Reading CuspSystem::read_with(const Box<2>& box, At at) const {
  Harmonics& h = scratch();
  evaluate_harmonics(bundle_.waves(), box(0), box(1), h);
  Reading r;
  r.F = IVector<2>(at(kF1, h), at(kF2, h));
  r.sigma = at(kSigma, h);
  r.w = IVector<2>(at(kW1, h), at(kW2, h));
  r.df << at(kDf11, h), at(kDf12, h), at(kDf21, h), at(kDf22, h);
  r.image = IVector<2>(at(kRho2, h), at(kZ, h));
  // Df·w (and det Df) also as products of the enclosures of their factors: along the
  // singular curve these are often much tighter than the expanded polynomials. Both
  // enclose the same real range, so their intersection does too.
  for (int i = 0; i < 2; ++i) r.F(i) = narrower(r.F(i), r.df(i, 0) * r.w(0) + r.df(i, 1) * r.w(1));
  if (sigma_is_det_) r.sigma = narrower(r.sigma, r.df(0, 0) * r.df(1, 1) - r.df(0, 1) * r.df(1, 0));
  return r;
}

template <class At>
CuspSystem::LineReading CuspSystem::lines_with(const Box<2>& box, At at) const {
  if (sigma_is_det_) return {};
  thread_local Harmonics h;  // apart from scratch(): callers may hold a reading from it
  evaluate_harmonics(lines_.waves(), box(0), box(1), h);
  return {at(kPx, h), at(kDpx, h), at(kDw2, h)};
}

CuspSystem::LineReading CuspSystem::read_lines(const Box<2>& box) const {
  return lines_with(box, [&](int k, const Harmonics& h) { return lines_.value(k, h); });
}

CuspSystem::LineReading CuspSystem::OnSubBox::read_lines(const Box<2>& box) const {
  return whole_.lines_with(box, [&](int k, const Harmonics& h) { return whole_.lines_.value(k, h, deviation_); });
}

CuspSystem::Reading CuspSystem::read(const Box<2>& box) const {
  return read_with(box, [&](int k, const Harmonics& h) { return bundle_.value(k, h); });
}

CuspSystem::OnSubBox::OnSubBox(const CuspSystem& whole, const Parameters& sub)
    : whole_(whole), deviation_(deviations_of(whole.params_, sub.values())) {}

IVector<2> CuspSystem::OnSubBox::value(const Box<2>& box) const {
  Harmonics& h = scratch();
  evaluate_harmonics(whole_.bundle_.waves(), box(0), box(1), h);
  return IVector<2>(whole_.bundle_.value(kF1, h, deviation_), whole_.bundle_.value(kF2, h, deviation_));
}

IMatrix<2> CuspSystem::OnSubBox::jacobian(const Box<2>& box) const {
  return whole_.jacobian_with(box, [&](int k, const Harmonics& h) { return whole_.bundle_.value(k, h, deviation_); });
}

CuspSystem::Reading CuspSystem::OnSubBox::read(const Box<2>& box) const {
  return whole_.read_with(box, [&](int k, const Harmonics& h) { return whole_.bundle_.value(k, h, deviation_); });
}

IVector<2> CuspSystem::image(const Box<2>& box) const {
  Harmonics& h = scratch();
  evaluate_harmonics(bundle_.waves(), box(0), box(1), h);
  return IVector<2>(bundle_.value(kRho2, h), bundle_.value(kZ, h));
}

}  // namespace thom
