// Geometric parameters of a 3R manipulator (modified Denavit–Hartenberg, src/DESIGN.md §Model),
// each an interval: a point manipulator is a box of zero width.
#pragma once

#include <array>
#include <string_view>

#include "arith/interval.hpp"
#include "arith/param_form.hpp"  // kParamCount

namespace thom {

struct Parameters {
  Interval d2{1.0}, d3{0.0}, d4{0.0}, r2{0.0}, r3{0.0}, beta2{0.0}, beta3{0.0};

  static constexpr std::array<std::string_view, kParamCount> kNames = {"d2", "d3", "d4", "r2",
                                                                       "r3", "beta2", "beta3"};
  Interval& operator[](int i);
  const Interval& operator[](int i) const;
  /// Every parameter is a single double.
  bool is_point() const;
  std::array<Interval, kParamCount> values() const;
};

inline Interval& Parameters::operator[](int i) {
  Interval* p[] = {&d2, &d3, &d4, &r2, &r3, &beta2, &beta3};
  return *p[i];
}
inline const Interval& Parameters::operator[](int i) const {
  return const_cast<Parameters&>(*this)[i];
}
inline std::array<Interval, kParamCount> Parameters::values() const {
  std::array<Interval, kParamCount> v;
  for (int i = 0; i < kParamCount; ++i) v[i] = (*this)[i];
  return v;
}
inline bool Parameters::is_point() const {
  for (int i = 0; i < kParamCount; ++i)
    if (lo((*this)[i]) != hi((*this)[i])) return false;
  return true;
}

}  // namespace thom
