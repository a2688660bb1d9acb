// Reproducible random doubles for the arith tests. Only the raw output of mt19937_64 (fixed
// by the C++ standard) is used, never <random>'s distributions (whose algorithms differ
// between standard libraries), and only exact operations (scaling by powers of two, ulp
// steps) or round-to-nearest ones run outside any rounding guard, so a seed names the same
// cases everywhere.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace thom_test {

class RandomDoubles {
 public:
  explicit RandomDoubles(std::uint64_t seed) : gen_(seed) {}

  std::uint64_t bits() { return gen_(); }
  /// Uniform in [0, 1), 53 random bits.
  double unit() { return static_cast<double>(gen_() >> 11) * 0x1p-53; }
  /// Uniform integer in [lo, hi] (tiny modulo bias, irrelevant here).
  long long integer(long long lo, long long hi) {
    return lo + static_cast<long long>(gen_() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool coin() { return (gen_() & 1) != 0; }
  double sign() { return coin() ? 1.0 : -1.0; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  /// 10^u with u uniform in [e_lo, e_hi]: a magnitude spread evenly over the decades.
  double log_uniform(double e_lo, double e_hi) { return std::pow(10.0, uniform(e_lo, e_hi)); }
  /// A full-precision significand in [1, 2) times 2^e, e uniform in [e_lo, e_hi];
  /// e below −1022 gives subnormals.
  double binary(int e_lo, int e_hi) {
    const double m = 1.0 + static_cast<double>(gen_() >> 12) * 0x1p-52;
    return std::ldexp(m, static_cast<int>(integer(e_lo, e_hi)));
  }
  /// x moved k ulps (k may be negative).
  static double ulps(double x, int k) {
    const double dir = k >= 0 ? std::numeric_limits<double>::infinity()
                              : -std::numeric_limits<double>::infinity();
    for (int i = 0; i < std::abs(k); ++i) x = std::nextafter(x, dir);
    return x;
  }

 private:
  std::mt19937_64 gen_;
};

}  // namespace thom_test
