#include "collision/injectivity.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "arith/constants.hpp"

namespace thom {
namespace {

constexpr double kHullMax = 0.6;       // local tests only on boxes at most this wide
constexpr int kDepth = 16;             // halvings of a pair of boxes
constexpr std::int64_t kBudget = 250000;  // pair tests in all

std::vector<TrigPoly> local_polys(const KinematicMap& m) {
  std::vector<TrigPoly> p = {m.f(0), m.f(1), m.df(0, 0), m.df(0, 1), m.df(1, 0), m.df(1, 1)};
  for (int i = 0; i < 2; ++i) {
    p.push_back(m.df(i, 0).derivative(0));
    p.push_back(m.df(i, 0).derivative(1));
    p.push_back(m.df(i, 1).derivative(1));
  }
  p.push_back(m.det());
  p.push_back(m.det().derivative(0));
  p.push_back(m.det().derivative(1));
  return p;
}
enum { kF0, kF1, kJ00, kJ01, kJ10, kJ11, kH0_22, kH0_23, kH0_33, kH1_22, kH1_23, kH1_33, kDet, kDet2, kDet3 };

// b moved by whole turns next to `near`.
Box<2> lift_near(const Box<2>& b, const Box<2>& near) {
  Box<2> r = b;
  for (int i = 0; i < 2; ++i) {
    const double k = std::round((mid(near(i)) - mid(b(i))) / kTwoPi);
    if (k != 0.0) r(i) = b(i) + Interval(k) * two_pi_interval();
  }
  return r;
}

bool images_meet(const Box<2>& a, const Box<2>& b) { return overlaps(a(0), b(0)) && overlaps(a(1), b(1)); }

// Union–find.
struct Sets {
  std::vector<int> parent;
  explicit Sets(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

struct Prover {
  const CollisionAnalysis& a;
  LocalInjectivity local;
  std::int64_t budget = kBudget;

  bool check(const Box<2>& b1, const Box<2>& b2, int s, int depth, bool same, bool images_known = false) {
    if (--budget < 0) return false;
    if (!images_known && !images_meet(local.image(b1), local.image(b2))) return true;
    if (a.det_sign().sign(b1) == -s || a.det_sign().sign(b2) == -s) return true;
    const Box<2> l2 = lift_near(b2, b1);
    Box<2> meet;
    if (!same && !box_intersect<2>(b1, l2, meet) && local.separated(b1, l2)) return true;
    const Box<2> h = box_hull<2>(b1, l2);
    if (max_width<2>(h) <= kHullMax && (local.regular(h) || local.fold_separates(h))) return true;
    if (depth == 0) return false;
    if (same) {
      const int axis = width(b1(0)) >= width(b1(1)) ? 0 : 1;
      const auto [x, y] = bisect<2>(b1, axis);
      return check(x, x, s, depth - 1, true) && check(x, y, s, depth - 1, false) && check(y, y, s, depth - 1, true);
    }
    if (max_width<2>(b1) >= max_width<2>(b2)) {
      const auto [x, y] = bisect<2>(b1, width(b1(0)) >= width(b1(1)) ? 0 : 1);
      return check(x, b2, s, depth - 1, false) && check(y, b2, s, depth - 1, false);
    }
    const auto [x, y] = bisect<2>(b2, width(b2(0)) >= width(b2(1)) ? 0 : 1);
    return check(b1, x, s, depth - 1, false) && check(b1, y, s, depth - 1, false);
  }
};

std::string show(const Box<2>& b) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "[%.4f, %.4f] x [%.4f, %.4f]", lo(b(0)), hi(b(0)), lo(b(1)), hi(b(1)));
  return buf;
}

}  // namespace

LocalInjectivity::LocalInjectivity(const KinematicMap& map)
    : light_({map.f(0), map.f(1), map.df(0, 0), map.df(0, 1), map.df(1, 0), map.df(1, 1)}), bundle_(local_polys(map)) {}

// The bundle's range of f over h, narrowed by the mean-value form f(m) + Df(h)(h − m)
// (much tighter where the terms of ρ² cancel, near axis 1).
Box<2> LocalInjectivity::image(const Box<2>& h) const {
  thread_local Harmonics hv;
  evaluate_harmonics(light_.waves(), h(0), h(1), hv);
  const Interval f0 = light_.value(kF0, hv), f1 = light_.value(kF1, hv);
  const Interval j00 = light_.value(kJ00, hv), j01 = light_.value(kJ01, hv);
  const Interval j10 = light_.value(kJ10, hv), j11 = light_.value(kJ11, hv);
  const double m0 = mid(h(0)), m1 = mid(h(1));
  const Interval d0 = h(0) - Interval(m0), d1 = h(1) - Interval(m1);
  evaluate_harmonics(light_.waves(), Interval(m0), Interval(m1), hv);
  const Interval c0 = light_.value(kF0, hv) + j00 * d0 + j01 * d1;
  const Interval c1 = light_.value(kF1, hv) + j10 * d0 + j11 * d1;
  return Box<2>(narrower(f0, c0), narrower(f1, c1));
}

bool LocalInjectivity::separated(const Box<2>& b1, const Box<2>& b2) const {
  thread_local Harmonics hv;
  evaluate_harmonics(light_.waves(), Interval(mid(b1(0))), Interval(mid(b1(1))), hv);
  const double f10 = mid(light_.value(kF0, hv)), f11 = mid(light_.value(kF1, hv));
  evaluate_harmonics(light_.waves(), Interval(mid(b2(0))), Interval(mid(b2(1))), hv);
  const Interval l0(mid(light_.value(kF0, hv)) - f10), l1(mid(light_.value(kF1, hv)) - f11);
  // ℓ·(f(x2) − f(x1)) = Σ_k ∫ over t ∈ T_k of ℓ·Df(x1 + t d)·d dt, d = x2 − x1 ∈ D; the
  // points x1 + t d, t ∈ T_k, lie in b1 + T_k·D.
  constexpr int kPieces = 8;
  const Box<2> d(b2(0) - b1(0), b2(1) - b1(1));
  Interval change(0.0);
  for (int k = 0; k < kPieces; ++k) {
    const Interval t = Interval(k, k + 1) / Interval(kPieces);
    evaluate_harmonics(light_.waves(), b1(0) + t * d(0), b1(1) + t * d(1), hv);
    const Interval g0 = l0 * light_.value(kJ00, hv) + l1 * light_.value(kJ10, hv);
    const Interval g1 = l0 * light_.value(kJ01, hv) + l1 * light_.value(kJ11, hv);
    change += (g0 * d(0) + g1 * d(1)) / Interval(kPieces);
  }
  return !contains_zero(change);
}

bool LocalInjectivity::regular(const Box<2>& h) const {
  thread_local Harmonics hv;
  evaluate_harmonics(light_.waves(), h(0), h(1), hv);
  const Interval a = light_.value(kJ00, hv), b = light_.value(kJ01, hv), c = light_.value(kJ10, hv),
                 d = light_.value(kJ11, hv);
  if (!contains_zero(a * d - b * c)) return true;
  // Preconditioned: with R ≈ mid(Df)⁻¹, ‖I − R·Df(H)‖∞ < 1 makes R·A, hence A, nonsingular
  // for every matrix A of the interval matrix.
  const double ma = mid(a), mb = mid(b), mc = mid(c), md = mid(d), det = ma * md - mb * mc;
  if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return false;
  const Interval r00(md / det), r01(-mb / det), r10(-mc / det), r11(ma / det);
  const Interval e00 = Interval(1.0) - (r00 * a + r01 * c), e01 = -(r00 * b + r01 * d);
  const Interval e10 = -(r10 * a + r11 * c), e11 = Interval(1.0) - (r10 * b + r11 * d);
  const Interval row0 = Interval(mag(e00)) + Interval(mag(e01)), row1 = Interval(mag(e10)) + Interval(mag(e11));
  return hi(row0) < 1.0 && hi(row1) < 1.0;
}

bool LocalInjectivity::fold_separates(const Box<2>& h) const {
  thread_local Harmonics hv;
  // Df at the centre, in double: ℓ, the left singular vector of its largest singular value.
  evaluate_harmonics(light_.waves(), Interval(mid(h(0))), Interval(mid(h(1))), hv);
  const double j00 = mid(light_.value(kJ00, hv)), j01 = mid(light_.value(kJ01, hv));
  const double j10 = mid(light_.value(kJ10, hv)), j11 = mid(light_.value(kJ11, hv));
  const double p = j00 * j00 + j01 * j01, q = j00 * j10 + j01 * j11, r = j10 * j10 + j11 * j11;
  const double lambda = 0.5 * (p + r) + std::sqrt(0.25 * (p - r) * (p - r) + q * q);
  double l0 = q, l1 = lambda - p;
  if (std::hypot(lambda - r, q) > std::hypot(l0, l1)) l0 = lambda - r, l1 = q;
  const double ln = std::hypot(l0, l1);
  if (!(ln > 0.0)) return false;
  l0 /= ln, l1 /= ln;
  const double g0 = l0 * j00 + l1 * j10, g1 = l0 * j01 + l1 * j11;  // ∇g1 at the centre
  if (!(std::hypot(g0, g1) > 0.0)) return false;
  const double phi = std::atan2(g1, g0) - 0.7853981633974483;
  const double nc = std::cos(phi), ns = std::sin(phi);
  // θ = N y, N = [[nc, −ns], [ns, nc]]; y = Nᵀθ / (nc² + ns²) over the corners of h.
  const Interval norm = sqr(Interval(nc)) + sqr(Interval(ns));
  Box<2> y;
  for (int k = 0; k < 4; ++k) {
    const Interval t2(k & 1 ? hi(h(0)) : lo(h(0))), t3(k & 2 ? hi(h(1)) : lo(h(1)));
    const Interval y0 = (Interval(nc) * t2 + Interval(ns) * t3) / norm;
    const Interval y1 = (Interval(-ns) * t2 + Interval(nc) * t3) / norm;
    y(0) = k == 0 ? y0 : hull(y(0), y0);
    y(1) = k == 0 ? y1 : hull(y(1), y1);
  }
  const Box<2> theta(Interval(nc) * y(0) - Interval(ns) * y(1), Interval(ns) * y(0) + Interval(nc) * y(1));
  evaluate_harmonics(bundle_.waves(), theta(0), theta(1), hv);
  auto v = [&](int i) { return bundle_.value(i, hv); };
  const Interval L0(l0), L1(l1);
  const Interval gr0 = L0 * v(kJ00) + L1 * v(kJ10), gr1 = L0 * v(kJ01) + L1 * v(kJ11);
  const Interval h22 = L0 * v(kH0_22) + L1 * v(kH1_22), h23 = L0 * v(kH0_23) + L1 * v(kH1_23),
                 h33 = L0 * v(kH0_33) + L1 * v(kH1_33);
  const Interval det = v(kDet), det2 = v(kDet2), det3 = v(kDet3);
  // Columns of N: the θ-directions of y_0 and y_1.
  const std::array<std::array<Interval, 2>, 2> col = {{{Interval(nc), Interval(ns)}, {Interval(-ns), Interval(nc)}}};
  for (int a = 0; a < 2; ++a) {
    const auto& na = col[a];
    const auto& nb = col[1 - a];
    const Interval P = na[0] * gr0 + na[1] * gr1, Q = nb[0] * gr0 + nb[1] * gr1;
    if (contains_zero(P) || contains_zero(Q)) continue;
    const Interval Paa = na[0] * (h22 * na[0] + h23 * na[1]) + na[1] * (h23 * na[0] + h33 * na[1]);
    const Interval Pab = na[0] * (h22 * nb[0] + h23 * nb[1]) + na[1] * (h23 * nb[0] + h33 * nb[1]);
    const Interval Da = na[0] * det2 + na[1] * det3, Db = nb[0] * det2 + nb[1] * det3;
    const Interval W = P * (P * Db - det * Pab) - Q * (P * Da - det * Paa);
    if (!contains_zero(W)) return true;
  }
  return false;
}

InjectivityResult prove_injective_aspects(const CollisionAnalysis& a, const CollisionReport& report) {
  UpwardRounding up;
  InjectivityResult res;
  Prover prover{a, LocalInjectivity(a.map())};
  const int first = a.uses_theta1() ? 0 : 1;
  std::uint64_t pairs_checked = 0, components = 0;
  for (const int s : {1, -1}) {
    std::vector<Box<3>> boxes;
    for (const auto* list : {&report.free, &report.undecided})
      for (const PavingBox& b : *list)
        if (b.det_sign != -s) boxes.push_back(b.box);
    const int n = static_cast<int>(boxes.size());
    // Components of O_s: boxes that meet (corners too).
    Sets sets(n);
    const std::vector<std::vector<int>> contacts =
        box_contacts(boxes, std::vector<char>(n, 1), first, a.wraps(), a.domain(), true);
    for (int i = 0; i < n; ++i)
      for (const int j : contacts[i]) sets.join(i, j);
    std::vector<std::vector<int>> members(n);
    for (int i = 0; i < n; ++i) members[sets.find(i)].push_back(i);
    for (const auto& comp : members) {
      if (comp.empty()) continue;
      ++components;
      // The component's boxes on (θ2, θ3), their images, and every pair whose images meet.
      std::vector<Box<2>> flat;
      for (const int i : comp) flat.push_back(Box<2>(boxes[i](1), boxes[i](2)));
      std::sort(flat.begin(), flat.end(), [](const Box<2>& x, const Box<2>& y) {
        return std::make_tuple(lo(x(0)), hi(x(0)), lo(x(1)), hi(x(1))) < std::make_tuple(lo(y(0)), hi(y(0)), lo(y(1)), hi(y(1)));
      });
      flat.erase(std::unique(flat.begin(), flat.end(),
                             [](const Box<2>& x, const Box<2>& y) {
                               return lo(x(0)) == lo(y(0)) && hi(x(0)) == hi(y(0)) && lo(x(1)) == lo(y(1)) &&
                                      hi(x(1)) == hi(y(1));
                             }),
                 flat.end());
      std::vector<Box<2>> image;
      for (const Box<2>& b : flat) image.push_back(prover.local.image(b));
      std::vector<int> order(flat.size());
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(), [&](int x, int y) { return lo(image[x](0)) < lo(image[y](0)); });
      for (std::size_t u = 0; u < order.size(); ++u) {
        const int i = order[u];
        for (std::size_t w = u; w < order.size(); ++w) {
          const int j = order[w];
          if (lo(image[j](0)) > hi(image[i](0))) break;
          if (!overlaps(image[i](1), image[j](1))) continue;
          ++pairs_checked;
          if (!prover.check(flat[i], flat[j], s, kDepth, i == j, true)) {
            res.detail = prover.budget < 0
                             ? "the injectivity proof ran out of budget after " + std::to_string(pairs_checked) + " box pairs"
                             : "boxes " + show(flat[i]) + " and " + show(flat[j]) +
                                   " of a collision-free region with det Df " + (s > 0 ? ">= 0" : "<= 0") +
                                   " may hold two solutions of one position";
            return res;
          }
        }
      }
    }
  }
  res.proved = true;
  res.detail = std::to_string(components) + " regions, " + std::to_string(pairs_checked) + " box pairs";
  return res;
}

}  // namespace thom
