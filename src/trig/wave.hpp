// A wave vector k = (k2, k3) of the term cos(k·θ) or sin(k·θ), θ = (θ2, θ3).
// Normalised so that k and −k are stored once: k2 > 0, or k2 = 0 and k3 ≥ 0.
#pragma once

#include <compare>

namespace thom {

struct Wave {
  int k2 = 0;
  int k3 = 0;

  bool is_zero() const { return k2 == 0 && k3 == 0; }
  bool is_normal() const { return k2 > 0 || (k2 == 0 && k3 >= 0); }
  Wave operator-() const { return {-k2, -k3}; }
  Wave operator+(Wave o) const { return {k2 + o.k2, k3 + o.k3}; }
  Wave operator-(Wave o) const { return {k2 - o.k2, k3 - o.k3}; }
  int operator[](int var) const { return var == 0 ? k2 : k3; }
  auto operator<=>(const Wave&) const = default;
};

}  // namespace thom
