#include "systems/pair_system.hpp"

namespace thom {

IVector<4> PairSystem::value(const Box<4>& box) const {
  const auto a = map_.read(Box<2>(box(0), box(1)));
  const auto b = map_.read(Box<2>(box(2), box(3)));
  return IVector<4>(a.f(0) - b.f(0), a.f(1) - b.f(1), a.sigma, b.sigma);
}

IMatrix<4> PairSystem::jacobian(const Box<4>& box) const {
  const auto a = map_.read(Box<2>(box(0), box(1)));
  const auto b = map_.read(Box<2>(box(2), box(3)));
  const Interval z(0.0);
  IMatrix<4> j;
  j << a.df(0, 0), a.df(0, 1), -b.df(0, 0), -b.df(0, 1),  //
      a.df(1, 0), a.df(1, 1), -b.df(1, 0), -b.df(1, 1),   //
      a.dsigma(0), a.dsigma(1), z, z,                     //
      z, z, b.dsigma(0), b.dsigma(1);
  return j;
}

}  // namespace thom
