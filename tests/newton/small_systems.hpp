// Small square systems whose roots are known in closed form, for the Newton tests.
#pragma once

#include <cmath>

#include "newton/square_system.hpp"

namespace thom_test {

/// The unit circle cut by the diagonal: F(x, y) = (x² + y² − 1 + c, x − y). With c = 0
/// the roots are ±(1/√2, 1/√2); with c > 0 (say 2) there is no real root at all.
class CircleAndDiagonal final : public thom::SquareSystem<2> {
 public:
  explicit CircleAndDiagonal(double c = 0.0) : c_(c) {}
  thom::IVector<2> value(const thom::Box<2>& b) const override {
    return thom::IVector<2>(thom::sqr(b(0)) + thom::sqr(b(1)) - thom::Interval(1.0) + thom::Interval(c_),
                            b(0) - b(1));
  }
  thom::IMatrix<2> jacobian(const thom::Box<2>& b) const override {
    thom::IMatrix<2> j;
    j << thom::Interval(2.0) * b(0), thom::Interval(2.0) * b(1), thom::Interval(1.0), thom::Interval(-1.0);
    return j;
  }
  /// The positive root's coordinates (1/√2, as a double: the root is within an ulp).
  static double root() { return 1.0 / std::sqrt(2.0); }

 private:
  double c_;
};

/// Four decoupled squares: F_i(x) = x_i² − (i + 1), roots (±1, ±√2, ±√3, ±2).
class FourSquares final : public thom::SquareSystem<4> {
 public:
  thom::IVector<4> value(const thom::Box<4>& b) const override {
    thom::IVector<4> v;
    for (int i = 0; i < 4; ++i) v(i) = thom::sqr(b(i)) - thom::Interval(i + 1.0);
    return v;
  }
  thom::IMatrix<4> jacobian(const thom::Box<4>& b) const override {
    thom::IMatrix<4> j = thom::IMatrix<4>::Constant(thom::Interval(0.0));
    for (int i = 0; i < 4; ++i) j(i, i) = thom::Interval(2.0) * b(i);
    return j;
  }
  static double root(int i) { return std::sqrt(i + 1.0); }
};

/// x contains v up to `slack`: the exact roots are irrational, `root()` is a double within
/// an ulp of them.
inline bool holds(const thom::Interval& x, double v, double slack = 1e-15) {
  return x.lower() <= v + slack && v - slack <= x.upper();
}

}  // namespace thom_test
