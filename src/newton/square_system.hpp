// A square system F: R^N → R^N given by interval enclosures of F and of its Jacobian.
#pragma once

#include "arith/box.hpp"

namespace thom {

template <int N>
class SquareSystem {
 public:
  virtual ~SquareSystem() = default;
  /// Encloses {F(x) : x ∈ box} (for every parameter of the parameter box).
  virtual IVector<N> value(const Box<N>& box) const = 0;
  /// Encloses {F'(x) : x ∈ box}.
  virtual IMatrix<N> jacobian(const Box<N>& box) const = 0;
};

}  // namespace thom
