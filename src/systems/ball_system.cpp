#include "systems/ball_system.hpp"

#include <vector>

#include "arith/root_trig.hpp"
#include "arith/sincos.hpp"
#include "trig/rotation.hpp"

namespace thom {

BallSystem::BallSystem(const KinematicMap& map)
    : bundle_({map.f(0), map.f(1), map.sigma()}), params_(map.param_box()) {}

IVector<4> BallSystem::OnSubBox::value(const Box<4>& box) const {
  IVector<4> v;
  evaluate(box, &v, nullptr);
  return v;
}

IMatrix<4> BallSystem::OnSubBox::jacobian(const Box<4>& box) const {
  IMatrix<4> j;
  evaluate(box, nullptr, &j);
  return j;
}

IVector<4> BallSystem::value(const Box<4>& box) const {
  IVector<4> v;
  evaluate(box, &v, nullptr);
  return v;
}

IMatrix<4> BallSystem::jacobian(const Box<4>& box) const {
  IMatrix<4> j;
  evaluate(box, nullptr, &j);
  return j;
}

namespace {

// Per wave k, over the box: s = k·u, s⊥ = k·u⊥ and the factors of the sums below.
struct WaveFactors {
  Interval C;       // C(t), t = r s²
  Interval sS;      // s S(t)
  Interval s2S;     // −½ s² S(t)        (∂Σ/∂r)
  Interval s3dS;    // s³ S'(t)          (∂Δ/∂r)
  Interval rsspS;   // −r s s⊥ S(t)      (∂Σ/∂φ)
  Interval spC;     // s⊥ C(t)           (∂Δ/∂φ: S + 2tS' = C)
};

}  // namespace

void BallSystem::evaluate(const Box<4>& box, IVector<4>* value, IMatrix<4>* jac, const Deviations* deviation) const {
  thread_local Harmonics h;
  thread_local std::vector<WaveFactors> wf;
  const WaveSet& set = bundle_.waves();
  evaluate_harmonics(set, box(kM2), box(kM3), h);

  const Interval& r = box(kR);
  const double phic = mid(box(kPhi));
  const SinCos u = sincos_point(phic);
  const Rotor e = rotor(radius_about(box(kPhi), phic));
  wf.resize(set.size());
  const Interval half(0.5);
  for (int i = 0; i < set.size(); ++i) {
    const Wave& k = set.waves()[i];
    if (k.is_zero()) continue;
    const Interval k2(static_cast<double>(k.k2)), k3(static_cast<double>(k.k3));
    // s(φc + ε) = s_c cos ε + s⊥_c sin ε,  s⊥(φc + ε) = s⊥_c cos ε − s_c sin ε
    const Interval sc = k2 * u.cos + k3 * u.sin;
    const Interval spc = k3 * u.cos - k2 * u.sin;
    const Interval s = sc * e.cos_e + spc * e.sin_e;
    const Interval sp = spc * e.cos_e - sc * e.sin_e;
    const Interval s2 = sqr(s);
    const RootTrig rt = root_trig(r * s2);
    WaveFactors& f = wf[i];
    f.C = rt.c;
    f.sS = s * rt.s;
    if (jac) {
      f.s2S = -(half * s2 * rt.s);
      f.s3dS = s * s2 * rt.ds;
      f.rsspS = -(r * s * sp * rt.s);
      f.spC = sp * rt.c;
    }
  }

  const Interval zero(0.0);
  IVector<4> val = IVector<4>::Constant(zero);
  IMatrix<4> J = IMatrix<4>::Constant(zero);
  // Rows: Δf1, Δf2 from polynomials 0, 1; Σσ, Δσ from polynomial 2. Each polynomial's
  // sums are taken layer by layer (see TrigBundle) and weighted by the layer's factor.
  for (int g = 0; g < 3; ++g) {
    Interval sum_s(0.0), sum_d(0.0);                          // Σg, Δg
    Interval ds[4] = {zero, zero, zero, zero}, dd[4] = {zero, zero, zero, zero};  // ∂Σg, ∂Δg
    for (const TrigBundle::Layer& layer : bundle_.layers(g)) {
      Interval ls(0.0), ld(0.0);
      Interval lds[4] = {zero, zero, zero, zero}, ldd[4] = {zero, zero, zero, zero};
      for (const TrigBundle::Entry& en : layer.entries) {
        const Wave& k = set.waves()[en.wave];
        const UnitPair& w = h.at[en.wave];
        const Interval P = en.a * w.c + en.b * w.s;  // a cos(k·m) + b sin(k·m)
        if (k.is_zero()) {
          ls += P;
          continue;
        }
        const Interval Q = en.b * w.c - en.a * w.s;  // its derivative along k
        const WaveFactors& f = wf[en.wave];
        ls += P * f.C;
        ld += Q * f.sS;
        if (jac) {
          const Interval QC = Q * f.C, PsS = P * f.sS;
          const Interval k2(static_cast<double>(k.k2)), k3(static_cast<double>(k.k3));
          lds[kM2] += k2 * QC;
          lds[kM3] += k3 * QC;
          ldd[kM2] -= k2 * PsS;
          ldd[kM3] -= k3 * PsS;
          lds[kR] += P * f.s2S;
          ldd[kR] += Q * f.s3dS;
          lds[kPhi] += P * f.rsspS;
          ldd[kPhi] += Q * f.spC;
        }
      }
      const Interval factor = TrigBundle::factor(layer, deviation);
      sum_s += factor * ls;
      sum_d += factor * ld;
      if (jac)
        for (int v = 0; v < 4; ++v) {
          ds[v] += factor * lds[v];
          dd[v] += factor * ldd[v];
        }
    }
    if (g < 2) {
      val(g) = sum_d;
      J.row(g) << dd[0], dd[1], dd[2], dd[3];
    } else {
      val(2) = sum_s;
      val(3) = sum_d;
      J.row(2) << ds[0], ds[1], ds[2], ds[3];
      J.row(3) << dd[0], dd[1], dd[2], dd[3];
    }
  }
  if (value) *value = val;
  if (jac) *jac = J;
}

bool pair_points(const Box<4>& ball, Box<2>& plus, Box<2>& minus) {
  Interval r;
  if (!intersect(ball(kR), Interval(0.0, std::numeric_limits<double>::infinity()), r))
    return false;
  const Interval sr = sqrt_nonneg(r);
  const SinCos u = sincos(ball(kPhi));
  const Interval a = sr * u.cos, b = sr * u.sin;
  plus = Box<2>(ball(kM2) + a, ball(kM3) + b);
  minus = Box<2>(ball(kM2) - a, ball(kM3) - b);
  return true;
}

}  // namespace thom
