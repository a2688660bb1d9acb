#include "trig/trig_bundle.hpp"

namespace thom {

TrigBundle::TrigBundle(const std::vector<TrigPoly>& polys) {
  std::vector<const TrigPoly*> ptrs;
  for (const TrigPoly& p : polys) ptrs.push_back(&p);
  waves_ = WaveSet(ptrs);
  entries_.resize(polys.size());
  for (std::size_t i = 0; i < polys.size(); ++i)
    for (const TrigPoly::Term& t : polys[i].terms())
      entries_[i].push_back({waves_.index_of(t.k), t.a, t.b});
}

Interval TrigBundle::value(int poly, const Harmonics& h) const {
  Interval sum(0.0);
  for (const Entry& e : entries_[poly]) {
    const UnitPair& w = h.at[e.wave];
    sum += e.a * w.c + e.b * w.s;
  }
  return sum;
}

}  // namespace thom
