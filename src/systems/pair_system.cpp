#include "systems/pair_system.hpp"

namespace thom {

IVector<4> PairSystem::value(const Box<4>& box) const {
  IVector<4> v;
  evaluate(box, &v, nullptr);
  return v;
}

IMatrix<4> PairSystem::jacobian(const Box<4>& box) const {
  IMatrix<4> j;
  evaluate(box, nullptr, &j);
  return j;
}

void PairSystem::evaluate(const Box<4>& box, IVector<4>* value, IMatrix<4>* jac) const {
  const Deviations* dev = deviation_ ? &*deviation_ : nullptr;
  const auto a = map_.read(Box<2>(box(0), box(1)), dev);
  const auto b = map_.read(Box<2>(box(2), box(3)), dev);
  if (value) *value = IVector<4>(a.f(0) - b.f(0), a.f(1) - b.f(1), a.sigma, b.sigma);
  if (jac) {
    const Interval z(0.0);
    *jac << a.df(0, 0), a.df(0, 1), -b.df(0, 0), -b.df(0, 1),  //
        a.df(1, 0), a.df(1, 1), -b.df(1, 0), -b.df(1, 1),      //
        a.dsigma(0), a.dsigma(1), z, z,                        //
        z, z, b.dsigma(0), b.dsigma(1);
  }
}

}  // namespace thom
