#include "singular_curves.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "real.hpp"

namespace reference {
namespace {

// The function whose zero set is traced: det Df, or the reduced determinant G.
struct CurveFunction {
  const DesignValues<double>& p;
  bool reduced;
  double operator()(double t2, double t3) const {
    return reduced ? evaluate_reduced(p, t2, t3, 1).g : evaluate(p, t2, t3, 1).det;
  }
};

// The root of det on the segment a + s·(b − a), s ∈ [0, 1], with det(a), det(b) of
// opposite signs (Illinois variant of regula falsi, then bisection safeguard).
Vec2<double> edge_root(const CurveFunction& det_at, Vec2<double> a, Vec2<double> b,
                       double da, double db) {
  double s0 = 0.0, s1 = 1.0, v0 = da, v1 = db;
  int side = 0;
  for (int it = 0; it < 100 && s1 - s0 > 1e-15; ++it) {
    double s = (s0 * v1 - s1 * v0) / (v1 - v0);
    if (!(s > s0 && s < s1)) s = 0.5 * (s0 + s1);
    const double v = det_at(a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]));
    if (v == 0.0) { s0 = s1 = s; break; }
    if ((v > 0) == (v0 > 0)) {
      s0 = s, v0 = v;
      if (side == -1) v1 *= 0.5;
      side = -1;
    } else {
      s1 = s, v1 = v;
      if (side == 1) v0 *= 0.5;
      side = 1;
    }
  }
  const double s = 0.5 * (s0 + s1);
  return {a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])};
}

}  // namespace

Vec2<double> torus_difference(const Vec2<double>& a, const Vec2<double>& b) {
  return {reduce_angle(b[0] - a[0]), reduce_angle(b[1] - a[1])};
}

double torus_distance(const Vec2<double>& a, const Vec2<double>& b) {
  const Vec2<double> d = torus_difference(a, b);
  return std::max(std::abs(d[0]), std::abs(d[1]));
}

SingularCurves trace_singular_curves(const DesignValues<double>& p, int n, bool reduced) {
  const CurveFunction det_at{p, reduced};
  SingularCurves out;
  out.grid = n;
  out.step = 2.0 * std::numbers::pi / n;
  const double h = out.step;
  auto angle = [h](int i) { return -std::numbers::pi + h * i; };
  auto wrap = [n](int i) { return ((i % n) + n) % n; };

  std::vector<double> v(static_cast<std::size_t>(n) * n);
  auto at = [&](int i, int j) -> double& { return v[static_cast<std::size_t>(wrap(i)) * n + wrap(j)]; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) at(i, j) = det_at(angle(i), angle(j));
  auto positive = [&](int i, int j) { return at(i, j) >= 0.0; };

  // Edge (i, j)→(i+1, j) is 2·(i·n + j), edge (i, j)→(i, j+1) is 2·(i·n + j) + 1.
  std::vector<int> edge_point(2 * static_cast<std::size_t>(n) * n, -1);
  auto edge = [&](int i, int j, bool vertical) -> int {
    const std::size_t id = 2 * (static_cast<std::size_t>(wrap(i)) * n + wrap(j)) + (vertical ? 1 : 0);
    if (edge_point[id] >= 0) return edge_point[id];
    const int i2 = vertical ? i : i + 1, j2 = vertical ? j + 1 : j;
    if (positive(i, j) == positive(i2, j2)) return -1;
    const Vec2<double> q = edge_root(det_at, {angle(i), angle(j)}, {angle(i2), angle(j2)}, at(i, j),
                                     at(i2, j2));
    edge_point[id] = static_cast<int>(out.points.size());
    out.points.push_back({reduce_angle(q[0]), reduce_angle(q[1])});
    return edge_point[id];
  };

  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const bool s00 = positive(i, j), s10 = positive(i + 1, j), s11 = positive(i + 1, j + 1),
                 s01 = positive(i, j + 1);
      if (s00 == s10 && s10 == s11 && s11 == s01) continue;
      // Edges: bottom, right, top, left.
      const int e[4] = {edge(i, j, false), edge(i + 1, j, true), edge(i, j + 1, false),
                        edge(i, j, true)};
      std::vector<int> hit;
      for (int k = 0; k < 4; ++k)
        if (e[k] >= 0) hit.push_back(k);
      if (hit.size() == 2) {
        out.segments.push_back({e[hit[0]], e[hit[1]]});
        continue;
      }
      // Saddle cell: the sign at the centre decides which corners are joined.
      const double centre = det_at(angle(i) + 0.5 * h, angle(j) + 0.5 * h);
      if ((centre >= 0.0) == s00) {
        out.segments.push_back({e[0], e[1]});  // cuts off corner (i+1, j)
        out.segments.push_back({e[2], e[3]});  // cuts off corner (i, j+1)
      } else {
        out.segments.push_back({e[3], e[0]});  // cuts off corner (i, j)
        out.segments.push_back({e[1], e[2]});  // cuts off corner (i+1, j+1)
      }
    }
  return out;
}

}  // namespace reference
