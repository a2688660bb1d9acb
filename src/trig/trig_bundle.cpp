#include "trig/trig_bundle.hpp"

namespace thom {
namespace {

bool exactly_zero(const Interval& x) { return lo(x) == 0.0 && hi(x) == 0.0; }

constexpr double kNegligible = 1e-13;  // relative to the largest coefficient

// Bound of |a cos + b sin| for the term over the parameter box.
double term_bound(const TrigPoly::Term& t, const ParamBox* box) {
  if (!box) return hi(Interval(mag(t.a.c0 + t.a.e)) + Interval(mag(t.b.c0 + t.b.e)));
  return hi(Interval(mag(t.a.range(*box))) + Interval(mag(t.b.range(*box))));
}

// p with its negligible terms replaced by a constant error bound.
TrigPoly fold_negligible(const TrigPoly& p) {
  const ParamBox* box = p.param_box();
  double largest = 0.0;
  for (const TrigPoly::Term& t : p.terms()) largest = std::max(largest, term_bound(t, box));
  TrigPoly kept;
  Interval folded(0.0);
  for (const TrigPoly::Term& t : p.terms()) {
    const double b = term_bound(t, box);
    if (!t.k.is_zero() && b <= kNegligible * largest) {
      folded += symmetric(b);
    } else if (t.k.is_zero()) {
      kept += TrigPoly::cos_wave(t.k, t.a);
    } else {
      kept += TrigPoly::cos_wave(t.k, t.a) + TrigPoly::sin_wave(t.k, t.b);
    }
  }
  ParamForm err;
  err.e = folded;
  if (!exactly_zero(folded)) kept += TrigPoly::constant(err);
  return kept;
}

}  // namespace

TrigBundle::TrigBundle(const std::vector<TrigPoly>& exact) {
  UpwardRounding up;
  std::vector<TrigPoly> polys;
  for (const TrigPoly& p : exact) polys.push_back(fold_negligible(p));
  std::vector<const TrigPoly*> ptrs;
  for (const TrigPoly& p : polys) ptrs.push_back(&p);
  waves_ = WaveSet(ptrs);
  layers_.resize(polys.size());
  for (std::size_t i = 0; i < polys.size(); ++i) {
    const TrigPoly& p = polys[i];
    const ParamBox* box = exact[i].param_box();
    // layer 0: centre values; layers 1..: one per active parameter; last: remainders.
    std::vector<Layer> layers(kParamCount + 2);
    layers[0].factor = Interval(1.0);
    for (int j = 0; j < kParamCount; ++j) {
      layers[1 + j].factor = box ? box->deviation[j] : Interval(0.0);
      layers[1 + j].parameter = j;
    }
    layers[kParamCount + 1].factor = Interval(1.0);
    for (const TrigPoly::Term& t : p.terms()) {
      const int w = waves_.index_of(t.k);
      auto put = [&](int layer, const Interval& a, const Interval& b) {
        if (!exactly_zero(a) || !exactly_zero(b)) layers[layer].entries.push_back({w, a, b});
      };
      put(0, t.a.c0, t.b.c0);
      for (int j = 0; j < kParamCount; ++j)
        if (box && box->active[j]) put(1 + j, t.a.d[j], t.b.d[j]);
      put(kParamCount + 1, t.a.e, t.b.e);
    }
    for (Layer& l : layers)
      if (!l.entries.empty()) layers_[i].push_back(std::move(l));
  }
}

namespace {
// Σ over layers of factor(layer) · Σ (a cos + b sin) of its entries.
template <class Factor>
Interval sum_layers(const std::vector<TrigBundle::Layer>& layers, const Harmonics& h, Factor factor) {
  Interval total(0.0);
  for (const TrigBundle::Layer& l : layers) {
    Interval sum(0.0);
    for (const TrigBundle::Entry& e : l.entries) {
      const UnitPair& w = h.at[e.wave];
      sum += e.a * w.c + e.b * w.s;
    }
    total += factor(l) * sum;
  }
  return total;
}
}  // namespace

Interval TrigBundle::value(int poly, const Harmonics& h) const {
  return sum_layers(layers_[poly], h, [](const Layer& l) { return l.factor; });
}

Interval TrigBundle::value(int poly, const Harmonics& h, const Deviations& deviation) const {
  return sum_layers(layers_[poly], h, [&](const Layer& l) { return factor(l, &deviation); });
}

Deviations deviations_of(const ParamBox& box, const std::array<Interval, kParamCount>& sub) {
  UpwardRounding up;
  Deviations d;
  for (int i = 0; i < kParamCount; ++i) d[i] = sub[i] - box.centre[i];
  return d;
}

}  // namespace thom
