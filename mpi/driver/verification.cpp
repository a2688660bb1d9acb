#include "mpi/driver/verification.hpp"

#include <algorithm>
#include <bit>
#include <cfenv>

#include "search/swept.hpp"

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

// l + (h - l)·u rounded to nearest (whatever mode the caller runs in), kept inside [l, h].
double between(double l, double h, double u) {
  const int saved = std::fegetround();
  std::fesetround(FE_TONEAREST);
  const double x = l + (h - l) * u;
  std::fesetround(saved);
  return std::clamp(x, l, h);
}

// A double in [l, h], u uniform on the 2^53 doubles k·2^-53 of [0, 1).
double draw(std::uint64_t& state, double l, double h) {
  return between(l, h, static_cast<double>(splitmix(state) >> 11) * 0x1p-53);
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

// Designs near the corners of the cell's swept ranges, in pairs of opposite corners: 0
// and its complement, 1 and its complement, … (bit j of a corner's number: axis j at its
// upper end). Each coordinate is drawn between `margin` and twice `margin` of its range
// from its face: never exactly at a corner, where a symmetric grid puts special designs
// (a square leaf's corners (a, a) lie on the onset d4 = d3, where the lines are double).
std::vector<Parameters> corner_designs(const Parameters& cell, const SweepSpec& spec, int n, std::uint64_t& state,
                                       double margin) {
  const int k = static_cast<int>(spec.axes.size());
  if (k == 0) return {};
  const unsigned all = (1u << k) - 1;
  std::vector<Parameters> designs;
  for (unsigned pair = 0; pair <= all / 2 && static_cast<int>(designs.size()) < n; ++pair)
    for (const unsigned corner : {pair, all ^ pair}) {
      if (static_cast<int>(designs.size()) == n) break;
      Parameters d = cell;
      for (int j = 0; j < k; ++j) {
        const int p = spec.axes[j].parameter;
        const double in = draw(state, margin, 2.0 * margin);
        const double x = between(lo(cell[p]), hi(cell[p]), (corner >> j & 1u) ? 1.0 - in : in);
        d[p] = Interval(x, x, true);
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
  std::uint64_t state = splitmix(mixed);
  std::vector<Parameters> designs = corner_designs(cell, spec, n, state, kWitnessMargin);
  const int more = n - static_cast<int>(designs.size());
  for (Parameters& d : draw_designs(cell, spec, more, state, kWitnessMargin)) designs.push_back(d);
  return designs;
}

SearchSettings cell_settings(const JobConfig& config, CellRole role, int depth, bool retried) {
  SearchSettings s = config.search;
  // A sweep cell, or a single box of wide parameters (tolerances), that may straddle the
  // onset of internal motion holds robots of two classes: no count holds for all of them,
  // and the continuation would run through lines that only some have, for minutes.
  const bool wide = config.sweep.active() || interval_parameters(config.manipulator).has_value();
  s.skip_straddling = role == CellRole::Sweep && wide;
  const bool sweep_cell = role == CellRole::Sweep && config.sweep.active();
  s.give_up_unproved = sweep_cell && config.sweep.give_up;
  s.give_up_after_boxes = sweep_cell ? config.sweep.cell_budget : 0;
  s.give_up_continuation = role == CellRole::Sweep && !config.sweep.active();
  s.band_width = config.search.band();
  if (role != CellRole::Sweep) s.cusp_precision = std::min(config.search.cusp_precision, kVerifyCuspPrecision);
  if (sweep_cell && depth >= config.sweep.refine_depth && config.sweep.leaf_precision > 0.0)
    s.cusp_precision = config.sweep.leaf_precision;
  if (sweep_cell && retried) {
    s.cusp_precision = config.sweep.retry_precision;
    if (config.sweep.retry_budget > 0) s.give_up_after_boxes = config.sweep.retry_budget;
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
