#include "census.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "singular_curves.hpp"

namespace reference {
namespace {

constexpr double kOnLine = 1e-6;       // a root this close to an internal-motion line is on it
constexpr double kOnLineReduced = 1e-20;  // the same for roots of the reduced systems
constexpr double kSameRoot = 1e-20;    // two polished roots this close are one
constexpr double kDistinctPair = 1e-8; // a node's two points are at least this far apart
const Real kNonZero("1e-30");          // |w|, |Df| of a cusp (polished roots reach ~1e-70)

JointPoint reduced(const Real& a, const Real& b) { return {reduce_angle(a), reduce_angle(b)}; }

Vec2<double> lerp(const Vec2<double>& a, const Vec2<double>& b, double s) {
  const Vec2<double> d = torus_difference(a, b);
  return {a[0] + s * d[0], a[1] + s * d[1]};
}

double dot(const Vec2<double>& a, const Vec2<double>& b) { return a[0] * b[0] + a[1] * b[1]; }

bool lex_less(const JointPoint& a, const JointPoint& b) {
  return a[0] != b[0] ? a[0] < b[0] : a[1] < b[1];
}

// Proper crossing of the segments pq and rs in the plane: parameters (u, v) on each.
bool chords_cross(const Vec2<double>& p, const Vec2<double>& q, const Vec2<double>& r,
                  const Vec2<double>& s, double& u, double& v) {
  const double d1x = q[0] - p[0], d1y = q[1] - p[1], d2x = s[0] - r[0], d2y = s[1] - r[1];
  const double den = d1x * d2y - d1y * d2x;
  if (den == 0.0) return false;
  const double ex = r[0] - p[0], ey = r[1] - p[1];
  u = (ex * d2y - ey * d2x) / den;
  v = (ex * d1y - ey * d1x) / den;
  return u >= 0.0 && u <= 1.0 && v >= 0.0 && v <= 1.0;
}

// The point of {G = 0} near x: Newton along ∇G (double; G is exact on the lines too).
Vec2<double> onto_reduced_curve(const DesignValues<double>& p, Vec2<double> x) {
  for (int it = 0; it < 20; ++it) {
    const PointReading<double> r = evaluate_reduced(p, x[0], x[1], 2);
    const double n = dot(r.grad_g, r.grad_g);
    if (!(n > 0.0)) break;
    const double k = r.g / n;
    x = {x[0] - k * r.grad_g[0], x[1] - k * r.grad_g[1]};
    if (std::abs(k) * std::sqrt(n) < 1e-15) break;
  }
  return x;
}

// Where H = Df·w_G reverses along {G = 0} between the curve's points a and b (the ends
// of one segment, H(a)·H(b) < 0): bisection along the chord, each point projected on
// the curve, on the sign of H·H(a). Near a line, H also vanishes at the line's points
// where ∂G/∂θ2 = 0, and a cusp can come arbitrarily close to one (two cusps meet on a
// line when their count changes there): Newton must start at the cusp, not merely on
// the segment, to converge to it.
Vec2<double> reduced_reversal(const DesignValues<double>& p, const Vec2<double>& a,
                              const Vec2<double>& b, const Vec2<double>& ha) {
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 60 && hi - lo > 1e-16; ++it) {
    const double mid = 0.5 * (lo + hi);
    const Vec2<double> x = onto_reduced_curve(p, lerp(a, b, mid));
    if (dot(evaluate_reduced(p, x[0], x[1], 2).reduced_cusp, ha) > 0.0)
      lo = mid;
    else
      hi = mid;
  }
  return onto_reduced_curve(p, lerp(a, b, 0.5 * (lo + hi)));
}

}  // namespace

bool JointBox::contains(const JointPoint& t) const {
  return parse_real(lo2) <= t[0] && t[0] <= parse_real(hi2) && parse_real(lo3) <= t[1] &&
         t[1] <= parse_real(hi3);
}

double distance(const JointPoint& a, const JointPoint& b) {
  return double(std::max(angle_distance(a[0], b[0]), angle_distance(a[1], b[1])));
}

double pair_distance(const NodeRoot& n, const JointPoint& a, const JointPoint& b) {
  return std::min(std::max(distance(n.first, a), distance(n.second, b)),
                  std::max(distance(n.first, b), distance(n.second, a)));
}

std::vector<Real> internal_motion_lines(const DesignValues<Real>& p) {
  const DesignValues<double> pd = {double(p.d2), double(p.d3), double(p.d4), double(p.r2),
                                   double(p.r3), double(p.beta2), double(p.beta3)};
  constexpr int kSamples = 4096;
  const double h = 2.0 * std::numbers::pi / kSamples;
  std::vector<Real> lines;
  auto add_line = [&](const Real& x) {
    const auto q = joint2_tip(p, x);
    if (abs(q[0][0]) < Real("1e-40") && abs(q[1][0]) < Real("1e-40")) {
      const Real r = reduce_angle(x);
      bool seen = false;
      for (const Real& l : lines) seen = seen || angle_distance(l, r) < Real("1e-30");
      if (!seen) lines.push_back(r);
    }
  };
  // A line where p_x touches 0 without changing sign (d3 = d4 for r3 = β3 = 0: the two
  // lines ±arccos(−d3/d4) meet at θ3 = π): at a sampled local minimum of |p_x|, the
  // zero of p_x′ bracketed by the neighbouring samples, by bisection in MPFR.
  std::vector<double> px(kSamples);
  for (int i = 0; i < kSamples; ++i) px[i] = std::abs(joint2_tip(pd, -std::numbers::pi + h * i)[0][0]);
  for (int i = 0; i < kSamples; ++i) {
    const double before = px[(i + kSamples - 1) % kSamples], after = px[(i + 1) % kSamples];
    if (!(px[i] <= before && px[i] <= after)) continue;
    Real a = -pi() + h * (i - 1), b = -pi() + h * (i + 1);
    const Vec2<Real> ta = joint2_tip(p, a)[0], tb = joint2_tip(p, b)[0];
    if ((ta[0] > 0) != (tb[0] > 0)) continue;  // a sign change: found below
    const bool a_rising = ta[1] > 0;
    if (a_rising == (tb[1] > 0)) continue;
    for (int it = 0; it < 300; ++it) {
      const Real m = (a + b) / 2;
      ((joint2_tip(p, m)[0][1] > 0) == a_rising ? a : b) = m;
    }
    add_line((a + b) / 2);
  }
  double prev = joint2_tip(pd, -std::numbers::pi)[0][0];
  for (int i = 1; i <= kSamples; ++i) {
    const double t = -std::numbers::pi + h * i;
    const double cur = joint2_tip(pd, t)[0][0];
    if ((prev >= 0.0) != (cur >= 0.0)) {
      Real x = t - 0.5 * h;  // Newton on p_x(θ3) = 0 in MPFR
      for (int it = 0; it < 100; ++it) {
        const Vec2<Real> px = joint2_tip(p, x)[0];
        if (px[1] == 0) break;
        const Real step = px[0] / px[1];
        x -= step;
        if (abs(step) < Real("1e-60")) break;
      }
      add_line(x);
    }
    prev = cur;
  }
  std::sort(lines.begin(), lines.end());
  return lines;
}

Census take_census(const Design& design, const CensusOptions& o) {
  const DesignValues<Real> P = design.exact();
  const DesignValues<double> p = design.approximate();
  Census c;
  c.internal_motion = internal_motion_lines(P);
  std::vector<double> lines;
  for (const Real& l : c.internal_motion) lines.push_back(double(l));
  c.factored = !lines.empty() && has_factored_determinant(P);
  const bool factored = c.factored;
  const double on_line_tolerance = factored ? kOnLineReduced : kOnLine;

  const SingularCurves s = trace_singular_curves(p, o.grid, factored);
  const double h = s.step;
  auto near_line = [&](const Vec2<double>& x, double tol) {
    for (const double l : lines)
      if (std::abs(reduce_angle(x[1] - l)) < tol) return true;
    return false;
  };
  auto on_line = [&](const JointPoint& x) {
    for (const Real& l : c.internal_motion)
      if (angle_distance(x[1], l) < on_line_tolerance) return true;
    return false;
  };

  std::vector<PointReading<double>> at(s.points.size());
  for (std::size_t i = 0; i < s.points.size(); ++i)
    at[i] = factored ? evaluate_reduced(p, s.points[i][0], s.points[i][1], 2)
                    : evaluate(p, s.points[i][0], s.points[i][1], 2);
  // The image tangent along the curves: Df·w on S, Df·w_G on {G = 0}.
  auto tangent = [factored](const PointReading<double>& r) -> const Vec2<double>& {
    return factored ? r.reduced_cusp : r.cusp;
  };
  // Without the factorisation, segments of S near an internal-motion line are left out:
  // on the line Df·w ≡ 0 and its image is a single point. {G = 0} holds no line.
  std::vector<std::array<int, 2>> segments;
  for (const auto& seg : s.segments)
    if (factored || (!near_line(s.points[seg[0]], 3 * h) && !near_line(s.points[seg[1]], 3 * h)))
      segments.push_back(seg);

  NewtonOptions newton;
  newton.max_travel = std::max(4 * h, 0.05);

  // --- cusps: reversals of the image tangent Df·w (Df·w_G) along S ({G = 0}) ---
  for (const auto& seg : segments) {
    const Vec2<double>& Fa = tangent(at[seg[0]]);
    const Vec2<double>& Fb = tangent(at[seg[1]]);
    if (dot(Fa, Fb) >= 0.0) continue;
    ++c.cusp_candidates;
    const double ga = dot(Fa, Fa), gb = dot(Fb, Fa);
    const Vec2<double> start =
        factored ? reduced_reversal(p, s.points[seg[0]], s.points[seg[1]], Fa)
                 : lerp(s.points[seg[0]], s.points[seg[1]], ga / (ga - gb));
    const JointPoint x0 = {Real(start[0]), Real(start[1])};
    const auto root = factored ? newton_reduced_cusp(P, x0, newton) : newton_cusp(P, x0, newton);
    if (!root) {
      ++c.unresolved_cusp_candidates;
      continue;
    }
    const PointReading<Real> r = factored ? evaluate_reduced(P, (*root)[0], (*root)[1], 2)
                                         : evaluate(P, (*root)[0], (*root)[1], 2);
    const Vec2<Real>& rw = factored ? r.w_g : r.w;
    const Real wn = std::max(abs(rw[0]), abs(rw[1]));
    Real dfn = 0;
    for (const auto& row : r.df)
      for (const Real& e : row) dfn = std::max(dfn, Real(abs(e)));
    if (wn < kNonZero || dfn < kNonZero) {
      ++c.critical_points;
      continue;
    }
    const JointPoint t = reduced((*root)[0], (*root)[1]);
    if (on_line(t)) {
      // Reduced: a reversal of H along {G = 0} is a cusp; Newton slid onto a line's root.
      if (factored) ++c.unresolved_cusp_candidates;
      continue;
    }
    if (!o.joints.contains(t)) continue;
    bool seen = false;
    for (const CuspRoot& k : c.cusps) seen = seen || distance(k.theta, t) < kSameRoot;
    if (!seen) c.cusps.push_back({t, r.f});
  }
  std::sort(c.cusps.begin(), c.cusps.end(),
            [](const CuspRoot& a, const CuspRoot& b) { return lex_less(a.theta, b.theta); });

  // --- nodes: crossings of the image chords of S, bucketed in the image plane ---
  const std::size_t m = segments.size();
  if (m == 0) return c;
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const auto& r : at) {
    xmin = std::min(xmin, r.f[0]), xmax = std::max(xmax, r.f[0]);
    ymin = std::min(ymin, r.f[1]), ymax = std::max(ymax, r.f[1]);
  }
  const int nb = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(m))));
  const double bx = (xmax - xmin) / nb * (1 + 1e-9) + 1e-300,
               by = (ymax - ymin) / nb * (1 + 1e-9) + 1e-300;
  auto bucket_of = [&](double x, double y) {
    const int i = std::clamp(static_cast<int>((x - xmin) / bx), 0, nb - 1);
    const int j = std::clamp(static_cast<int>((y - ymin) / by), 0, nb - 1);
    return std::pair<int, int>(i, j);
  };
  std::vector<std::vector<int>> buckets(static_cast<std::size_t>(nb) * nb);
  for (std::size_t k = 0; k < m; ++k) {
    const Vec2<double>& A = at[segments[k][0]].f;
    const Vec2<double>& B = at[segments[k][1]].f;
    const auto [i0, j0] = bucket_of(std::min(A[0], B[0]), std::min(A[1], B[1]));
    const auto [i1, j1] = bucket_of(std::max(A[0], B[0]), std::max(A[1], B[1]));
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j) buckets[static_cast<std::size_t>(i) * nb + j].push_back(static_cast<int>(k));
  }
  for (int bi = 0; bi < nb; ++bi)
    for (int bj = 0; bj < nb; ++bj) {
      const std::vector<int>& list = buckets[static_cast<std::size_t>(bi) * nb + bj];
      for (std::size_t x = 0; x < list.size(); ++x)
        for (std::size_t y = x + 1; y < list.size(); ++y) {
          const auto& s1 = segments[list[x]];
          const auto& s2 = segments[list[y]];
          const Vec2<double>&a1 = s.points[s1[0]], &b1 = s.points[s1[1]];
          const Vec2<double>&a2 = s.points[s2[0]], &b2 = s.points[s2[1]];
          // Neighbours on S: their chords touch or cross without a node.
          const double gap = std::min({torus_distance(a1, a2), torus_distance(a1, b2),
                                       torus_distance(b1, a2), torus_distance(b1, b2)});
          if (gap < 2.5 * h) continue;
          double u, v;
          const Vec2<double>&A1 = at[s1[0]].f, &B1 = at[s1[1]].f;
          const Vec2<double>&A2 = at[s2[0]].f, &B2 = at[s2[1]].f;
          if (!chords_cross(A1, B1, A2, B2, u, v)) continue;
          const auto [ci, cj] =
              bucket_of(A1[0] + u * (B1[0] - A1[0]), A1[1] + u * (B1[1] - A1[1]));
          if (ci != bi || cj != bj) continue;  // counted in the bucket of the crossing
          ++c.node_candidates;
          const Vec2<double> x1 = lerp(a1, b1, u), x2 = lerp(a2, b2, v);
          const JointPair x0 = {Real(x1[0]), Real(x1[1]), Real(x2[0]), Real(x2[1])};
          const auto root =
              factored ? newton_reduced_node(P, x0, newton) : newton_node(P, x0, newton);
          if (!root) {
            if (torus_distance(x1, x2) < 8 * h)
              ++c.diagonal_candidates;
            else
              ++c.unresolved_node_candidates;
            continue;
          }
          JointPoint t1 = reduced((*root)[0], (*root)[1]), t2 = reduced((*root)[2], (*root)[3]);
          if (distance(t1, t2) < kDistinctPair) {
            ++c.diagonal_candidates;
            continue;
          }
          if (lex_less(t2, t1)) std::swap(t1, t2);
          // Two points of one line share the line's image without being a node; a node
          // may have one point on a line (where the line crosses the curve).
          if ((on_line(t1) && on_line(t2) && angle_distance(t1[1], t2[1]) < on_line_tolerance) ||
              !o.joints.contains(t1) || !o.joints.contains(t2))
            continue;
          bool seen = false;
          for (const NodeRoot& k : c.nodes)
            seen = seen || std::max(distance(k.first, t1), distance(k.second, t2)) < kSameRoot;
          if (!seen) c.nodes.push_back({t1, t2, evaluate(P, t1[0], t1[1], 1).f});
        }
    }
  std::sort(c.nodes.begin(), c.nodes.end(),
            [](const NodeRoot& a, const NodeRoot& b) { return lex_less(a.first, b.first); });
  return c;
}

}  // namespace reference
