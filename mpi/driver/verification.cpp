#include "mpi/driver/verification.hpp"

#include <algorithm>
#include <bit>
#include <cfenv>

namespace thom {
namespace {

// SplitMix64 (Steele, Lea, Flood 2014): a small generator whose output is fixed by its
// definition, unlike the standard library's distributions.
std::uint64_t splitmix(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// The seed of a cell: its 14 bounds, bit for bit, mixed in parameter order.
std::uint64_t seed_of(const Parameters& cell) {
  std::uint64_t state = 0x7468'6f6d'7665'7269ull;  // "thomveri"
  for (int p = 0; p < kParamCount; ++p)
    for (const double b : {lo(cell[p]), hi(cell[p])}) {
      std::uint64_t mixed = state ^ std::bit_cast<std::uint64_t>(b);
      state = splitmix(mixed);
    }
  return state;
}

// A double in [l, h]: l + (h - l)·u with u uniform on the 2^53 doubles k·2^-53 of [0, 1),
// rounded to nearest (whatever mode the caller runs in) and kept inside [l, h].
double draw(std::uint64_t& state, double l, double h) {
  const double u = static_cast<double>(splitmix(state) >> 11) * 0x1p-53;
  const int saved = std::fegetround();
  std::fesetround(FE_TONEAREST);
  const double x = l + (h - l) * u;
  std::fesetround(saved);
  return std::clamp(x, l, h);
}

std::vector<Parameters> draw_designs(const Parameters& cell, const SweepSpec& spec, int n, std::uint64_t state,
                                     double margin) {
  std::vector<Parameters> designs;
  for (int k = 0; k < n; ++k) {
    Parameters d = cell;
    for (const SweepAxis& a : spec.axes) {
      const double l = lo(cell[a.parameter]), h = hi(cell[a.parameter]), m = margin * (h - l);
      const double x = draw(state, l + m, h - m);
      d[a.parameter] = Interval(x, x, true);
    }
    designs.push_back(d);
  }
  return designs;
}

}  // namespace

std::vector<Parameters> verification_designs(const Parameters& cell, const SweepSpec& spec, int n) {
  return draw_designs(cell, spec, n, seed_of(cell), 0.0);
}

std::vector<Parameters> witness_designs(const Parameters& cell, const SweepSpec& spec, int n) {
  std::uint64_t mixed = seed_of(cell) ^ 0x7769'746e'6573'7365ull;  // "witnesse"
  return draw_designs(cell, spec, n, splitmix(mixed), 0.05);
}

SearchSettings cell_settings(const JobConfig& config, CellRole role) {
  SearchSettings s = config.search;
  s.skip_straddling = role == CellRole::Sweep && config.sweep.active();
  s.give_up_unproved = s.skip_straddling && config.sweep.give_up;
  if (role != CellRole::Sweep) {
    s.band_width = config.search.band();
    s.cusp_precision = std::min(config.search.cusp_precision, kVerifyCuspPrecision);
  }
  return s;
}

SearchCounts counts_of(const CaseReport& r) {
  return {r.cusps_searched && !r.given_up ? static_cast<std::int32_t>(r.cusps.size()) : -1,
          r.nodes_searched && !r.given_up ? static_cast<std::int32_t>(r.nodes.size()) : -1};
}

bool fully_proved(const CaseReport& r) {
  return (!r.cusps_searched || r.cusps_proved()) && (!r.nodes_searched || r.nodes_proved());
}

Verdict verification_verdict(const SearchCounts& cell, const SearchCounts& design, bool design_proved) {
  if (!design_proved) return Verdict::Inconclusive;
  auto differ = [](std::int32_t a, std::int32_t b) { return a >= 0 && b >= 0 && a != b; };
  return differ(cell.cusps, design.cusps) || differ(cell.nodes, design.nodes) ? Verdict::Disagrees : Verdict::Agrees;
}

}  // namespace thom
