// Seeded random 3R designs for tests and benchmarks (issue 11, part 4). Header-only and
// free of thom's code, so that the oracle's tests, thom's tests, the benchmark and users
// (through thom_random_designs) all draw the same designs.
//
// The distribution. Every design has d2 = 1 and, uniformly on a grid of 1e-4 (each value
// a decimal with exactly 4 digits after the point, so that thom and the MPFR oracle read
// the same number; 0 is written "0"):
//   d3, d4 ∈ [0.3, 3],  r2 ∈ [−1, 1].
// Family "orthogonal": β2 = β3 = 0, and r3 ∈ [−1, 1], except that with probability 1/4
//   r3 = 0 exactly (then det Df = p_x·G and the tip can sweep joint axis 2: internal
//   motion along θ3 = ±arccos(−d3/d4) whenever d4 ≥ d3).
// Family "general": β2, β3 ∈ [−1.2, 1.2] and r3 ∈ [−1, 1], except that with probability
//   1/4 r3 = β3 = 0 exactly (β2 stays random: the internal-motion structure of a
//   non-orthogonal arm).
// Family "mixed": design i is orthogonal design i/2 (i even) or general design i/2
//   (i odd) of the same seed.
// Design i of a family and seed depends on (seed, family, i) only (a SplitMix64 stream
// seeded by their hash), so the first N designs of a longer list are the same N designs.
#pragma once

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace random_designs {

enum class Family { Orthogonal, General, Mixed };

inline const char* name_of(Family f) {
  return f == Family::Orthogonal ? "orthogonal" : f == Family::General ? "general" : "mixed";
}
inline Family family_of(const std::string& s) {
  if (s == "orthogonal") return Family::Orthogonal;
  if (s == "general") return Family::General;
  if (s == "mixed") return Family::Mixed;
  throw std::invalid_argument("unknown family '" + s + "' (orthogonal, general or mixed)");
}

/// One design: the seven parameters as decimal strings, and where it came from.
struct RandomDesign {
  Family family = Family::Orthogonal;  // orthogonal or general (never mixed)
  std::uint64_t seed = 0;
  std::uint64_t index = 0;  // within its own family's stream
  std::string d2, d3, d4, r2, r3, beta2, beta3;

  /// "o17" / "g3": family letter and index.
  std::string tag() const {
    return (family == Family::Orthogonal ? "o" : "g") + std::to_string(index);
  }
  /// "d2=1 d3=... beta3=..." (the oracle's reference::Design::describe() format).
  std::string describe() const {
    return "d2=" + d2 + " d3=" + d3 + " d4=" + d4 + " r2=" + r2 + " r3=" + r3 +
           " beta2=" + beta2 + " beta3=" + beta3;
  }
};

/// SplitMix64 (Steele, Lea, Flood 2014): the same sequence on every platform.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t state) : state_(state) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [a, b] (unbiased: rejection of the incomplete top range).
  std::int64_t uniform(std::int64_t a, std::int64_t b) {
    const std::uint64_t n = static_cast<std::uint64_t>(b - a) + 1;
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t x;
    do x = next(); while (x >= limit);
    return a + static_cast<std::int64_t>(x % n);
  }

 private:
  std::uint64_t state_;
};

/// k · 10⁻⁴ with exactly four digits after the point ("0" for k = 0).
inline std::string grid_decimal(std::int64_t k) {
  if (k == 0) return "0";
  const std::int64_t a = k < 0 ? -k : k;
  char buf[40];
  std::snprintf(buf, sizeof buf, "%s%lld.%04lld", k < 0 ? "-" : "", static_cast<long long>(a / 10000),
                static_cast<long long>(a % 10000));
  return buf;
}

/// Design `index` of `family` (orthogonal or general) for `seed`.
inline RandomDesign draw_design(Family family, std::uint64_t seed, std::uint64_t index) {
  if (family == Family::Mixed)
    return draw_design(index % 2 == 0 ? Family::Orthogonal : Family::General, seed, index / 2);
  // The stream of this design: hash of (seed, family, index).
  SplitMix64 h(seed);
  std::uint64_t state = h.next() ^ (family == Family::Orthogonal ? 0x6f7274686f676f6eULL : 0x67656e6572616cULL);
  state = SplitMix64(state).next() ^ index;
  SplitMix64 rng(SplitMix64(state).next());
  RandomDesign d;
  d.family = family, d.seed = seed, d.index = index;
  d.d2 = "1";
  d.d3 = grid_decimal(rng.uniform(3000, 30000));
  d.d4 = grid_decimal(rng.uniform(3000, 30000));
  d.r2 = grid_decimal(rng.uniform(-10000, 10000));
  const std::int64_t r3 = rng.uniform(-10000, 10000);
  const std::int64_t b2 = rng.uniform(-12000, 12000), b3 = rng.uniform(-12000, 12000);
  const bool internal_motion_structure = rng.uniform(0, 3) == 0;  // probability 1/4
  d.r3 = grid_decimal(internal_motion_structure ? 0 : r3);
  if (family == Family::Orthogonal) {
    d.beta2 = d.beta3 = "0";
  } else {
    d.beta2 = grid_decimal(b2);
    d.beta3 = grid_decimal(internal_motion_structure ? 0 : b3);
  }
  return d;
}

}  // namespace random_designs
