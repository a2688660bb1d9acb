#include "trig/harmonics.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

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

// powers[n] = (cos nθ, sin nθ) at the point c, n = 0..count-1.
void powers(double c, int count, std::vector<UnitPair>& out) {
  out.resize(count);
  out[0] = {Interval(1.0), Interval(0.0)};
  if (count == 1) return;
  const SinCos sc = sincos_point(c);
  out[1] = {sc.cos, sc.sin};
  for (int n = 2; n < count; ++n) out[n] = clamp_unit(times(out[n - 1], out[1]));
}

}  // namespace

void evaluate_harmonics(const WaveSet& set, const Interval& theta2, const Interval& theta3,
                        Harmonics& h) {
  const double c2 = mid(theta2), c3 = mid(theta3);
  const double rho2 = radius_about(theta2, c2), rho3 = radius_about(theta3, c3);
  thread_local std::vector<UnitPair> p2, p3;
  powers(c2, set.max_k2() + 1, p2);
  powers(c3, set.max_k3() + 1, p3);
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
