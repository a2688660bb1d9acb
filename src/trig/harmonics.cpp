#include "trig/harmonics.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

#include "arith/rounding.hpp"
#include "arith/sincos.hpp"

namespace thom {

WaveSet::WaveSet(const std::vector<const TrigPoly*>& polys) {
  waves_.push_back({0, 0});
  for (const TrigPoly* p : polys)
    for (const TrigPoly::Term& t : p->terms()) waves_.push_back(t.k);
  std::sort(waves_.begin(), waves_.end());
  waves_.erase(std::unique(waves_.begin(), waves_.end()), waves_.end());
  for (const Wave& k : waves_) {
    max_k2_ = std::max(max_k2_, std::abs(k.k2));
    max_k3_ = std::max(max_k3_, std::abs(k.k3));
  }
}

int WaveSet::index_of(Wave k) const {
  const auto it = std::lower_bound(waves_.begin(), waves_.end(), k);
  if (it == waves_.end() || *it != k) throw std::logic_error("wave not in set");
  return static_cast<int>(it - waves_.begin());
}

namespace {

// at[n] = (cos nθ, sin nθ) at the point c, n = 0..size-1. Kept between calls: boxes cut
// along the other variable, and a box's midpoint, share their centre c. at[n] does not
// depend on how many powers are asked for, so a longer table serves a shorter request.
struct Powers {
  bool valid = false;
  std::uint64_t c_bits = 0;
  std::vector<UnitPair> at;
};

const std::vector<UnitPair>& powers(double c, int count, Powers& p) {
  const auto bits = std::bit_cast<std::uint64_t>(c);
  const bool upward = rounding_is_upward();  // kept only from, and for, the mode required
  if (upward && p.valid && p.c_bits == bits && static_cast<int>(p.at.size()) >= count) return p.at;
  p.valid = upward;
  p.c_bits = bits;
  std::vector<UnitPair>& out = p.at;
  out.resize(count);
  out[0] = {Interval(1.0), Interval(0.0)};
  if (count == 1) return out;
  const SinCos sc = sincos_point(c);
  out[1] = {sc.cos, sc.sin};
  for (int n = 2; n < count; ++n) out[n] = clamp_unit(times(out[n - 1], out[1]));
  return out;
}

}  // namespace

void evaluate_harmonics(const WaveSet& set, const Interval& theta2, const Interval& theta3,
                        Harmonics& h) {
  const double c2 = mid(theta2), c3 = mid(theta3);
  const double rho2 = radius_about(theta2, c2), rho3 = radius_about(theta3, c3);
  thread_local Powers of2, of3;
  const std::vector<UnitPair>& p2 = powers(c2, set.max_k2() + 1, of2);
  const std::vector<UnitPair>& p3 = powers(c3, set.max_k3() + 1, of3);
  const std::vector<Wave>& waves = set.waves();
  h.at.resize(waves.size());
  for (std::size_t i = 0; i < waves.size(); ++i) {
    const Wave& k = waves[i];
    const UnitPair& a = p2[k.k2];  // k2 ≥ 0 for normalised waves
    const UnitPair b = k.k3 >= 0 ? p3[k.k3] : conj(p3[-k.k3]);
    const UnitPair centre = times(a, b);
    const double rho = k.k2 * rho2 + std::abs(k.k3) * rho3;  // rounded upward
    h.at[i] = clamp_unit(rho == 0.0 ? centre : rotate(centre, rotor(rho)));
  }
}

}  // namespace thom
