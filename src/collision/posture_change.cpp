#include "collision/posture_change.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "arith/constants.hpp"
#include "arith/sincos.hpp"
#include "collision/injectivity.hpp"
#include "newton/interval_newton.hpp"
#include "trig/trig_bundle.hpp"

namespace thom {
namespace {


double wrap(double v) {  // into [−π, π)
  const double w = v - kTwoPi * std::floor((v + kPi) / kTwoPi);
  return w >= kPi ? w - kTwoPi : w;
}
double torus_distance(const std::array<double, 2>& a, const std::array<double, 2>& b) {
  return std::hypot(wrap(a[0] - b[0]), wrap(a[1] - b[1]));
}

// f(Y) − c and Df(Y) for the certificate's interval Newton.
class InverseSystem final : public SquareSystem<2> {
 public:
  InverseSystem(const TrigBundle& b, const IVector<2>& target) : b_(b), target_(target) {}
  IVector<2> value(const Box<2>& y) const override {
    thread_local Harmonics h;
    evaluate_harmonics(b_.waves(), y(0), y(1), h);
    return IVector<2>(b_.value(0, h) - target_(0), b_.value(1, h) - target_(1));
  }
  IMatrix<2> jacobian(const Box<2>& y) const override {
    thread_local Harmonics h;
    evaluate_harmonics(b_.waves(), y(0), y(1), h);
    IMatrix<2> j;
    j << b_.value(2, h), b_.value(3, h), b_.value(4, h), b_.value(5, h);
    return j;
  }
  IVector<2> image(const Box<2>& y) const {
    thread_local Harmonics h;
    evaluate_harmonics(b_.waves(), y(0), y(1), h);
    return IVector<2>(b_.value(0, h), b_.value(1, h));
  }
  Vec3I tip(const Box<2>& y) const {
    thread_local Harmonics h;
    evaluate_harmonics(b_.waves(), y(0), y(1), h);
    return {b_.value(6, h), b_.value(7, h), b_.value(8, h)};
  }

 private:
  const TrigBundle& b_;
  IVector<2> target_;
};

// U and the point x are distinct modulo 2π in some coordinate.
bool distinct_on_torus(const Box<2>& u, double x2, double x3) {
  const double x[2] = {x2, x3};
  for (int i = 0; i < 2; ++i) {
    const Interval d = u(i) - Interval(x[i]);
    const double turns = std::round(mid(d) / kTwoPi);
    const Interval r = d - Interval(turns) * two_pi_interval();
    if (!contains_zero(r)) {
      // also the neighbouring turns
      const Interval r1 = r - two_pi_interval(), r2 = r + two_pi_interval();
      if (!contains_zero(r1) && !contains_zero(r2)) return true;
    }
  }
  return false;
}

// θ1' with RotZ(θ1')·b = a (a, b the horizontal parts of two tips of equal ρ), near t0:
// 1-D interval Newton on g(t) = cross(R(t) b, a), with dot(R(t) b, a) > 0.
bool azimuth(const Interval& ax, const Interval& ay, const Interval& bx, const Interval& by, double t0, Interval& out) {
  const Interval t = Interval(t0) + symmetric(1e-9 * (1.0 + std::abs(t0)));
  const SinCos at = sincos(t), ac = sincos_point(t0);
  auto g = [&](const SinCos& r) { return (r.cos * bx - r.sin * by) * ay - (r.sin * bx + r.cos * by) * ax; };
  const Interval dot = (at.cos * bx - at.sin * by) * ax + (at.sin * bx + at.cos * by) * ay;
  if (!certainly_positive(dot)) return false;
  const Interval n = Interval(t0) - g(ac) / (-dot);
  if (!strict_subset(n, t)) return false;
  out = n;
  return true;
}

struct Search {
  const CollisionAnalysis& a;
  const PostureGraph& graph;
  const CollisionReport& report;
  ArmInDouble arm;
  TrigBundle bundle;
  PostureReport out;
  std::uint64_t tried = 0;

  // The free box with a proved det sign that holds point p, or −1.
  int free_box_at(const std::array<double, 3>& p) const {
    for (const int i : graph.index().containing(p, a.wraps()))
      if (graph.component(i) >= 0) return i;
    return -1;
  }

  // Tries x (a double point) against the candidate other solution y.
  bool certify(const std::array<double, 3>& x, int ix, const std::array<double, 2>& y0) {
    ++tried;
    UpwardRounding up;
    const int comp = graph.component(ix);
    // y and θ1' into the domain, in the 3-D case with the azimuth of x's tip.
    std::array<double, 3> y3 = {0.0, y0[0], y0[1]};
    if (a.uses_theta1()) {
      const auto px = arm.tip(x[1], x[2]), py = arm.tip(y0[0], y0[1]);
      y3[0] = x[0] + std::atan2(px[1], px[0]) - std::atan2(py[1], py[0]);
    }
    const int iy_guess = free_box_at(y3);
    if (iy_guess < 0 || graph.component(iy_guess) != comp) return false;
    const std::vector<int> hits = graph.index().containing(y3, a.wraps());
    // The point itself as the domain sees it (reduced by whole turns).
    const Box<3>& by = graph.boxes()[iy_guess];
    auto reduce_to = [](double v, const Interval& range) {
      for (double k = -2; k <= 2; k += 1.0)
        if (contains(range, v + k * kTwoPi)) return v + k * kTwoPi;
      return v;
    };
    const double y2 = reduce_to(y0[0], by(1)), yy3 = reduce_to(y0[1], by(2));
    const Box<2> x_box{Interval(x[1]), Interval(x[2])};
    const InverseSystem system(bundle, system_image(x_box));
    Box<2> u;
    const Box<2> around(Interval(y2) + symmetric(1e-10), Interval(yy3) + symmetric(1e-10));
    if (!prove_by_inflation<2>(system, around, Box<2>(by(1), by(2)), NewtonOperator::HansenSengupta, u)) return false;
    u = tighten<2>(system, u, NewtonOperator::HansenSengupta);
    if (!distinct_on_torus(u, x[1], x[2])) return false;
    Box<3> second(Interval(0.0), u(0), u(1));
    Vec3I tip_x = system.tip(x_box);
    if (a.uses_theta1()) {
      const SinCos r1 = sincos_point(x[0]);
      const Vec3I tx = tip_x;
      tip_x = {r1.cos * tx[0] - r1.sin * tx[1], r1.sin * tx[0] + r1.cos * tx[1], tx[2]};
      const Vec3I tu = system.tip(u);
      Interval t1;
      if (!azimuth(tip_x[0], tip_x[1], tu[0], tu[1], reduce_to(y3[0], by(0)), t1)) return false;
      second(0) = t1;
    }
    const int iy = graph.index().enclosing(second, a.wraps());
    if (iy < 0 || graph.component(iy) != comp) return false;
    out.verdict = PostureVerdict::Yes;
    out.first = Box<3>(Interval(a.uses_theta1() ? x[0] : 0.0), Interval(x[1]), Interval(x[2]));
    out.second = second;
    out.workspace = Box<2>(system_image(x_box)(0), system_image(x_box)(1));
    out.tip = tip_x;
    out.component = comp;
    out.det_sign = report.components[comp].det_sign;
    for (const int i : graph.chain(ix, iy)) out.chain.push_back(graph.boxes()[i]);
    (void)hits;
    return true;
  }

  IVector<2> system_image(const Box<2>& x) const {
    thread_local Harmonics h;
    evaluate_harmonics(bundle.waves(), x(0), x(1), h);
    return IVector<2>(bundle.value(0, h), bundle.value(1, h));
  }

  // Among the inverse solutions of one tip position (x's and the others found from
  // `starts`), a pair in one component.
  bool pair_among(const std::array<double, 3>& x, const std::vector<std::array<double, 2>>& starts,
                  const std::array<double, 2>* near, double radius) {
    std::vector<std::array<double, 2>> sols = {{x[1], x[2]}};
    for (const auto& y : inverse_solutions(arm, arm.f(x[1], x[2]), starts)) {
      if (near && torus_distance(y, *near) > radius) continue;
      bool seen = false;
      for (const auto& z : sols) seen = seen || torus_distance(y, z) < 1e-7;
      if (!seen) sols.push_back(y);
    }
    if (sols.size() < 2) return false;
    // θ1 of each solution (3-D: the azimuth of x's tip), its box and component.
    std::vector<std::array<double, 3>> points;
    std::vector<int> box;
    const auto px = arm.tip(x[1], x[2]);
    for (const auto& y : sols) {
      std::array<double, 3> p = {x[0], y[0], y[1]};
      if (a.uses_theta1()) {
        const auto py = arm.tip(y[0], y[1]);
        p[0] = x[0] + std::atan2(px[1], px[0]) - std::atan2(py[1], py[0]);
      }
      points.push_back(p);
      box.push_back(free_box_at(p));
    }
    for (std::size_t i = 0; i < sols.size(); ++i)
      for (std::size_t j = 0; j < sols.size(); ++j) {
        if (i == j || box[i] < 0 || box[j] < 0 || graph.component(box[i]) != graph.component(box[j])) continue;
        if (certify(points[i], box[i], sols[j])) return true;
      }
    return false;
  }

  // Around a collision-free cusp c (θ2, θ3) at θ1 = t1.
  bool around_cusp(double t1, const std::array<double, 2>& c) {
    for (const double delta : {0.16, 0.08, 0.04, 0.02, 0.01, 0.005}) {
      std::vector<std::array<double, 2>> starts;
      for (const double rho : {0.0, 0.5 * delta, delta, 1.5 * delta, 2.5 * delta})
        for (int b = 0; b < (rho == 0.0 ? 1 : 12); ++b)
          starts.push_back({c[0] + rho * std::cos(kTwoPi * b / 12 + 0.1), c[1] + rho * std::sin(kTwoPi * b / 12 + 0.1)});
      for (int k = 0; k < 24; ++k) {
        const std::array<double, 3> x = {t1, c[0] + delta * std::cos(kTwoPi * k / 24),
                                         c[1] + delta * std::sin(kTwoPi * k / 24)};
        if (pair_among(x, starts, &c, 5 * delta)) return true;
      }
    }
    return false;
  }

  // Anywhere in the largest components.
  bool in_components() {
    std::vector<int> order(report.components.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int i, int j) { return report.components[i].measure > report.components[j].measure; });
    if (order.size() > 12) order.resize(12);
    std::vector<std::array<double, 2>> starts;
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j) starts.push_back({-kPi + kTwoPi * (i + 0.5) / 8, -kPi + kTwoPi * (j + 0.5) / 8});
    for (const int comp : order) {
      std::vector<int> boxes;
      for (std::size_t i = 0; i < graph.boxes().size(); ++i)
        if (graph.component(static_cast<int>(i)) == comp) boxes.push_back(static_cast<int>(i));
      auto volume = [&](int i) {
        double v = 1.0;
        for (int k = a.uses_theta1() ? 0 : 1; k < 3; ++k) v *= width(graph.boxes()[i](k));
        return v;
      };
      std::stable_sort(boxes.begin(), boxes.end(), [&](int i, int j) { return volume(i) > volume(j); });
      if (boxes.size() > 16) boxes.resize(16);
      for (const int ix : boxes) {
        const Box<3>& b = graph.boxes()[ix];
        if (pair_among({mid(b(0)), mid(b(1)), mid(b(2))}, starts, nullptr, 0.0)) return true;
      }
    }
    return false;
  }
};

std::vector<TrigPoly> certificate_polys(const KinematicMap& m) {
  return {m.f(0), m.f(1), m.df(0, 0), m.df(0, 1), m.df(1, 0), m.df(1, 1), m.tip()[0], m.tip()[1], m.tip()[2]};
}

}  // namespace

ArmInDouble::ArmInDouble(const Parameters& p)
    : d2(mid(p.d2)), d3(mid(p.d3)), d4(mid(p.d4)), r2(mid(p.r2)), r3(mid(p.r3)) {
  ca2 = std::sin(mid(p.beta2)), sa2 = std::cos(mid(p.beta2));
  ca3 = std::sin(mid(p.beta3)), sa3 = -std::cos(mid(p.beta3));
}

std::array<double, 3> ArmInDouble::tip(double t2, double t3) const {
  const double c2 = std::cos(t2), s2 = std::sin(t2), c3 = std::cos(t3), s3 = std::sin(t3);
  const double px = d4 * c3 + d3, py = ca3 * d4 * s3 - sa3 * r3, pz = sa3 * d4 * s3 + ca3 * r3 - r2;
  const double u = px * c2 - py * s2 + d2, v = px * s2 + py * c2;
  return {u, ca2 * v - sa2 * pz, sa2 * v + ca2 * pz};
}

std::array<double, 2> ArmInDouble::f(double t2, double t3) const {
  const auto p = tip(t2, t3);
  return {p[0] * p[0] + p[1] * p[1], p[2]};
}

std::array<double, 4> ArmInDouble::df(double t2, double t3) const {
  const double c2 = std::cos(t2), s2 = std::sin(t2), c3 = std::cos(t3), s3 = std::sin(t3);
  const double px = d4 * c3 + d3, py = ca3 * d4 * s3 - sa3 * r3, pz = sa3 * d4 * s3 + ca3 * r3 - r2;
  const double dpx = -d4 * s3, dpy = ca3 * d4 * c3, dpz = sa3 * d4 * c3;
  const double u = px * c2 - py * s2 + d2, v = px * s2 + py * c2;
  const double x = u, y = ca2 * v - sa2 * pz;
  // ∂/∂θ2: du = −v, dv = u − d2, dpz = 0.
  const double x2 = -v, y2 = ca2 * (u - d2), z2 = sa2 * (u - d2);
  const double du3 = dpx * c2 - dpy * s2, dv3 = dpx * s2 + dpy * c2;
  const double x3 = du3, y3 = ca2 * dv3 - sa2 * dpz, z3 = sa2 * dv3 + ca2 * dpz;
  return {2 * (x * x2 + y * y2), 2 * (x * x3 + y * y3), z2, z3};
}

std::vector<std::array<double, 2>> inverse_solutions(const ArmInDouble& arm, const std::array<double, 2>& target,
                                                     const std::vector<std::array<double, 2>>& starts) {
  std::vector<std::array<double, 2>> out;
  const double scale = 1.0 + std::abs(target[0]) + std::abs(target[1]);
  for (const auto& s : starts) {
    double t2 = s[0], t3 = s[1];
    bool ok = false;
    for (int it = 0; it < 40; ++it) {
      const auto f = arm.f(t2, t3);
      const double e0 = f[0] - target[0], e1 = f[1] - target[1];
      const auto j = arm.df(t2, t3);
      const double det = j[0] * j[3] - j[1] * j[2];
      if (!(std::abs(det) > 1e-14)) break;
      double s2 = (j[3] * e0 - j[1] * e1) / det, s3 = (-j[2] * e0 + j[0] * e1) / det;
      const double n = std::hypot(s2, s3);
      if (n > 0.5) s2 *= 0.5 / n, s3 *= 0.5 / n;
      t2 -= s2, t3 -= s3;
      if (n < 1e-13 && std::hypot(e0, e1) < 1e-11 * scale) {
        ok = true;
        break;
      }
    }
    if (!ok) continue;
    const std::array<double, 2> y = {wrap(t2), wrap(t3)};
    bool seen = false;
    for (const auto& z : out) seen = seen || torus_distance(y, z) < 1e-8;
    if (!seen) out.push_back(y);
  }
  return out;
}

PostureReport decide_posture_change(const CollisionAnalysis& a, const PostureGraph& graph,
                                    const CollisionReport& report, const CaseReport& cases) {
  Search s{a, graph, report, ArmInDouble(a.map().parameters()), TrigBundle(certificate_polys(a.map())), {}, 0};
  // Around the collision-free cusps.
  int free_cusps = 0;
  for (std::size_t i = 0; i < cases.cusps.size() && i < report.cusps.size(); ++i) {
    const Accessibility& acc = report.cusps[i];
    if (acc.verdict != Access::Free && acc.verdict != Access::PartlyFree) continue;
    ++free_cusps;
    const std::array<double, 2> c = {mid(cases.cusps[i].tight(0)), mid(cases.cusps[i].tight(1))};
    double t1 = 0.0;
    if (a.uses_theta1()) {
      const Interval* widest = &acc.free_theta1.front();
      for (const Interval& t : acc.free_theta1)
        if (width(t) > width(*widest)) widest = &t;
      t1 = mid(*widest);
    }
    if (s.around_cusp(t1, c)) {
      s.out.candidates = s.tried;
      s.out.reason = "two inverse solutions of one tip position, near collision-free cusp c" + std::to_string(i + 1) +
                     ", proved by interval Newton and joined by " + std::to_string(s.out.chain.size()) +
                     " collision-free boxes with det Df " + (s.out.det_sign > 0 ? "> 0" : "< 0");
      return s.out;
    }
  }
  if (s.in_components()) {
    s.out.candidates = s.tried;
    s.out.reason = "two inverse solutions of one tip position, proved by interval Newton and joined by " +
                   std::to_string(s.out.chain.size()) + " collision-free boxes with det Df " +
                   (s.out.det_sign > 0 ? "> 0" : "< 0");
    return s.out;
  }
  PostureReport r;
  r.candidates = s.tried;
  const InjectivityResult no = prove_injective_aspects(a, report);
  if (no.proved) {
    r.verdict = PostureVerdict::No;
    r.reason = "proved: on the collision-free part of each aspect f is one-to-one (" + no.detail + ")";
    return r;
  }
  r.verdict = PostureVerdict::Undecided;
  std::string cusps_part;
  if (!cases.cusps_searched) cusps_part = "cusps not searched";
  else if (cases.cusps.empty()) cusps_part = "no certified cusp";
  else cusps_part = std::to_string(free_cusps) + " of " + std::to_string(cases.cusps.size()) + " cusps collision-free";
  r.reason = "no certificate among " + std::to_string(s.tried) + " candidate pairs (" + cusps_part +
             "); no proof of the contrary: " + no.detail;
  return r;
}

}  // namespace thom
