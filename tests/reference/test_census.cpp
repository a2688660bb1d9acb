// The oracle's counting method (census.hpp) reproduces the paper's counts and finds
// exactly the reference roots of tests/data/paper_cases_reference.json, for every case
// there, including r3 ≠ 0, internal motion (f) and the 17 points of parameter box c.
// Near internal-motion lines it finds the cusps and nodes however close they come to a
// line: checked on a design whose cusps the old 3-step margin left out, on a sweep
// through the two parameter values where a pair of cusps meets on a line, and against a
// brute-force search (Newton from a dense grid, no curve tracing).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "census.hpp"
#include "paper_cases.hpp"

namespace reference {
namespace {

const std::vector<PaperCase>& cases() {
  static const std::vector<PaperCase> c = load_paper_cases(THOM_TEST_DATA "/paper_cases_reference.json");
  return c;
}

void expect_matches_reference(const PaperCase& ref, const Census& got) {
  ASSERT_EQ(got.cusps.size(), ref.cusps.size()) << ref.name;
  ASSERT_EQ(got.nodes.size(), ref.nodes.size()) << ref.name;
  for (const JointPoint& r : ref.cusps) {
    double best = 1e9;
    for (const CuspRoot& c : got.cusps) best = std::min(best, distance(c.theta, r));
    EXPECT_LT(best, 1e-25) << ref.name << " cusp " << to_string(r[0]) << ", " << to_string(r[1]);
  }
  for (const ReferencePair& r : ref.nodes) {
    double best = 1e9;
    for (const NodeRoot& n : got.nodes) best = std::min(best, pair_distance(n, r.first, r.second));
    EXPECT_LT(best, 1e-25) << ref.name << " node at " << to_string(r.first[0]);
  }
  EXPECT_EQ(got.unresolved_cusp_candidates, 0) << ref.name;
  EXPECT_EQ(got.unresolved_node_candidates, 0) << ref.name;
}

class CensusOfPaperCase : public ::testing::TestWithParam<std::string> {};

TEST_P(CensusOfPaperCase, ReproducesTheReference) {
  const PaperCase& ref = find_case(cases(), GetParam());
  const auto t0 = std::chrono::steady_clock::now();
  const Census got = take_census(ref.design);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("census_seconds", std::to_string(seconds));
  expect_matches_reference(ref, got);
}

INSTANTIATE_TEST_SUITE_P(PaperCases, CensusOfPaperCase,
                         ::testing::Values("a", "b", "d", "e", "f", "e_r3=0.5"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

TEST(Census, TableOneCounts) {
  const std::pair<const char*, std::pair<std::size_t, std::size_t>> table[] = {
      {"a", {4, 0}}, {"b", {4, 0}}, {"d", {0, 0}}, {"e", {4, 2}}, {"f", {0, 2}}, {"e_r3=0.5", {4, 2}}};
  for (const auto& [name, counts] : table) {
    const Census got = take_census(find_case(cases(), name).design);
    EXPECT_EQ(got.cusps.size(), counts.first) << name;
    EXPECT_EQ(got.nodes.size(), counts.second) << name;
  }
}

TEST(Census, CaseFHasTwoInternalMotionLinesAtArccosMinusFiveThirteenths) {
  const Census got = take_census(find_case(cases(), "f").design);
  ASSERT_EQ(got.internal_motion.size(), 2u);
  const Real line = acos(Real(-5) / 13);  // d3 + d4 cos θ3 = 0.5 + 1.3 cos θ3 = 0
  EXPECT_LT(abs(got.internal_motion[0] + line), Real("1e-50"));
  EXPECT_LT(abs(got.internal_motion[1] - line), Real("1e-50"));
  for (const double t : find_case(cases(), "f").internal_motion_theta3) {
    EXPECT_TRUE(std::abs(t - double(got.internal_motion[0])) < 1e-13 ||
                std::abs(t - double(got.internal_motion[1])) < 1e-13);
  }
  // Without internal motion there is none.
  EXPECT_TRUE(take_census(find_case(cases(), "e").design).internal_motion.empty());
}

TEST(Census, CaseCCornersAndCentre) {
  int seen = 0;
  for (const PaperCase& ref : cases()) {
    if (ref.name.rfind("c_", 0) != 0) continue;
    expect_matches_reference(ref, take_census(ref.design));
    ++seen;
  }
  EXPECT_EQ(seen, 17);
}

TEST(Census, CountsDoNotDependOnTheGrid) {
  // A convergence check of the method itself: a coarser and a finer grid agree.
  for (const char* name : {"e", "f", "e_r3=0.5"}) {
    const PaperCase& ref = find_case(cases(), name);
    for (const int grid : {300, 1024}) {
      CensusOptions o;
      o.grid = grid;
      const Census got = take_census(ref.design, o);
      EXPECT_EQ(got.cusps.size(), ref.cusps.size()) << name << " grid " << grid;
      EXPECT_EQ(got.nodes.size(), ref.nodes.size()) << name << " grid " << grid;
    }
  }
}

TEST(Census, RestrictingTheJointBoxDropsTheRootsOutsideIt) {
  // Case e with θ2 ≥ 0 only: the two cusps with θ2 > 0 remain; each node has a point
  // with θ2 < 0 except one (θ2 = 1.279.., 2.734..).
  CensusOptions o;
  o.joints.lo2 = "0";
  const Census got = take_census(find_case(cases(), "e").design, o);
  EXPECT_EQ(got.cusps.size(), 2u);
  EXPECT_EQ(got.nodes.size(), 1u);
  for (const CuspRoot& c : got.cusps) EXPECT_GT(c.theta[0], 0);
}

// ---------------------------------------------------------------------------------------
// Internal motion: roots near the lines. The family d2 = 1, r2 = 0.5, r3 = 0, d4 > d3 has
// the lines θ3 = ±arccos(−d3/d4); at d3 = 0.45 it has 4 cusps up to d4 = 0.476.., 2 up to
// d4 = 0.608.., none beyond, and at both values a symmetric pair of cusps meets ON a line
// (at θ2 = 0 and θ2 = π).

const char* const kPi = "3.14159265358979323846264338327950288";
const double kOldMargin = 3 * 2 * std::numbers::pi / 512;  // the band the census once left out

CensusOptions torus(int grid = 512) {
  CensusOptions o;
  o.grid = grid;
  o.joints.lo2 = o.joints.lo3 = std::string("-") + kPi;
  o.joints.hi2 = o.joints.hi3 = kPi;
  return o;
}

Design family(const std::string& d3, const std::string& d4) {
  Design d;
  d.d2 = "1", d.r2 = "0.5", d.r3 = "0", d.d3 = d3, d.d4 = d4;
  return d;
}

double line_distance(const Census& c, const JointPoint& t) {
  double best = 1e9;
  for (const Real& l : c.internal_motion) best = std::min(best, double(angle_distance(t[1], l)));
  return best;
}

Real max_abs(const Vec2<Real>& v) { return std::max(abs(v[0]), abs(v[1])); }

// A cusp of the unreduced definition: F = Df·w = 0 with w ≠ 0, and a regular root of F
// (Newton on F, started there, stays there).
void expect_unreduced_cusp(const Design& d, const JointPoint& t) {
  const DesignValues<Real> p = d.exact();
  const PointReading<Real> r = evaluate(p, t[0], t[1], 2);
  EXPECT_LT(max_abs(r.cusp), Real("1e-45")) << d.describe();
  EXPECT_GT(max_abs(r.w), Real("1e-12")) << d.describe();
  NewtonOptions o;
  o.max_travel = 1e-10;
  const auto again = newton_cusp(p, t, o);
  ASSERT_TRUE(again.has_value()) << d.describe();
  EXPECT_LT(distance(*again, t), 1e-40) << d.describe();
}

TEST(CensusNearLines, FindsTheTwoCuspsInsideTheOldThreeStepMargin) {
  const Design d = family("0.45", "0.58");
  for (const int grid : {512, 300, 1024}) {
    const Census c = take_census(d, torus(grid));
    EXPECT_TRUE(c.factored);
    ASSERT_EQ(c.internal_motion.size(), 2u);
    EXPECT_EQ(c.unresolved_cusp_candidates, 0) << grid;
    ASSERT_EQ(c.cusps.size(), 2u) << "grid " << grid;
    EXPECT_EQ(c.nodes.size(), 0u) << "grid " << grid;
    const JointPoint expected[2] = {{Real("-2.94191162715223136293"), Real("2.42175926459404125525")},
                                    {Real("2.94191162715223136293"), Real("2.42175926459404125525")}};
    for (int k = 0; k < 2; ++k) {
      EXPECT_LT(distance(c.cusps[k].theta, expected[k]), 1e-18) << "grid " << grid;
      // The segments of S through it reach into the band the old census left out (of
      // 3 grid steps about the line: it dropped every segment with an end in it), yet
      // it is clear of the line.
      EXPECT_LT(line_distance(c, c.cusps[k].theta), kOldMargin + 2 * std::numbers::pi / 512);
      EXPECT_GT(line_distance(c, c.cusps[k].theta), 0.03);
      expect_unreduced_cusp(d, c.cusps[k].theta);
    }
  }
}

// The value of d4 in [lo, hi] at which the point (θ2, sign·arccos(−d3/d4)) of the line lies
// on {G = 0}: there det = p_x·G vanishes to second order, i.e. ∂det/∂θ3 = p_x′·G = 0.
// Found by bisection on the plain determinant's slope (no reduced reading, no tracing).
Real meeting_d4(const std::string& d3, Real lo, Real hi, const Real& theta2, int sign) {
  auto slope = [&](const Real& d4) {
    DesignValues<Real> p = family(d3, "1").exact();
    p.d4 = d4;
    return evaluate(p, theta2, Real(sign * acos(-p.d3 / p.d4)), 2).grad_det[1];
  };
  const bool lo_positive = slope(lo) > 0;
  EXPECT_NE(lo_positive, slope(hi) > 0) << "no meeting in the bracket";
  for (int it = 0; it < 150; ++it) {
    const Real mid = (lo + hi) / 2;
    ((slope(mid) > 0) == lo_positive ? lo : hi) = mid;
  }
  return lo;
}

std::string decimal_of(const Real& x) { return x.str(20, std::ios_base::fixed); }

TEST(CensusNearLines, CountStepsExactlyWhereACuspPairMeetsALine) {
  const Real low = meeting_d4("0.45", Real("0.47"), Real("0.48"), Real(0), -1);  // 4 → 2
  const Real high = meeting_d4("0.45", Real("0.6"), Real("0.61"), pi(), 1);      // 2 → 0
  EXPECT_LT(abs(low - Real("0.47600260293655")), Real("1e-13"));
  EXPECT_LT(abs(high - Real("0.60815735784485")), Real("1e-13"));
  struct Point {
    Real d4;
    std::size_t cusps;
  };
  const Point sweep[] = {{Real("0.46"), 4},       {low - Real("1e-4"), 4},  {low - Real("1e-9"), 4},
                         {low + Real("1e-9"), 2}, {low + Real("1e-4"), 2},  {Real("0.55"), 2},
                         {Real("0.58"), 2},       {high - Real("1e-4"), 2}, {high - Real("1e-9"), 2},
                         {high + Real("1e-9"), 0}, {high + Real("1e-4"), 0}, {Real("0.65"), 0}};
  for (const Point& s : sweep) {
    const Design d = family("0.45", decimal_of(s.d4));
    const Census c = take_census(d, torus());
    EXPECT_EQ(c.unresolved_cusp_candidates, 0) << d.describe();
    EXPECT_EQ(c.critical_points, 0) << d.describe();
    ASSERT_EQ(c.cusps.size(), s.cusps) << d.describe();
    double nearest = 1e9;
    for (const CuspRoot& k : c.cusps) {
      nearest = std::min(nearest, line_distance(c, k.theta));
      expect_unreduced_cusp(d, k.theta);
    }
    // 1e-9 before a meeting the pair is about 1e-9 from the line: far inside the old
    // margin and the old on-line tolerance (1e-6), yet a pair of genuine cusps.
    const auto just_before = [&](const Real& event) { return s.d4 < event && event - s.d4 < Real("1e-8"); };
    if (just_before(low) || just_before(high)) {
      EXPECT_LT(nearest, 1e-8) << d.describe();
    }
  }
}

// Brute force, sharing nothing with the census but the plain reading: Newton from a
// dense grid of starts (denser in a band about each line) on
//   E(θ) = (G, ∂ρ²/∂θ·w_G),   G, ∇G by the quotient rule (reduced_determinant),
// with central-difference Jacobians, in double, then in MPFR. On G = 0, Df has rank one,
// so E = 0 is the cusp condition Df·w_G = 0 (checked on the second row at the end);
// roots on a line are left out.
template <class T>
Vec2<T> brute_system(const DesignValues<T>& p, const T& t2, const T& t3) {
  const ReducedDeterminant<T> g = reduced_determinant(p, t2, t3);
  const PointReading<T> r = evaluate(p, t2, t3, 1);
  return {g.value, r.df[0][0] * (-g.grad[1]) + r.df[0][1] * g.grad[0]};
}

template <class T>
bool brute_newton(const DesignValues<T>& p, Vec2<T>& x, const T& h, const T& tol, int iterations) {
  for (int it = 0; it < iterations; ++it) {
    const Vec2<T> e = brute_system(p, x[0], x[1]);
    Mat2<T> j;
    for (int k = 0; k < 2; ++k) {
      Vec2<T> a = x, b = x;
      a[k] += h, b[k] -= h;
      const Vec2<T> ea = brute_system(p, a[0], a[1]), eb = brute_system(p, b[0], b[1]);
      for (int i = 0; i < 2; ++i) j[i][k] = (ea[i] - eb[i]) / (2 * h);
    }
    const T det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
    if (det == 0) return false;
    Vec2<T> step = {(j[1][1] * e[0] - j[0][1] * e[1]) / det, (j[0][0] * e[1] - j[1][0] * e[0]) / det};
    using std::abs;
    const T size = std::max(abs(step[0]), abs(step[1]));
    if (!(size < T(100))) return false;
    if (size > T(0.1)) step = {step[0] * T(0.1) / size, step[1] * T(0.1) / size};
    x = {x[0] - step[0], x[1] - step[1]};
    if (size < tol) return true;
  }
  return false;
}

std::vector<JointPoint> brute_force_cusps(const Design& d, const std::vector<Real>& lines) {
  const DesignValues<double> p = d.approximate();
  const DesignValues<Real> P = d.exact();
  std::vector<Vec2<double>> starts;
  const double pi_d = std::numbers::pi;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) starts.push_back({-pi_d + (i + 0.5) * 2 * pi_d / 40, -pi_d + (j + 0.5) * 2 * pi_d / 40});
  for (const Real& l : lines)
    for (int i = 0; i < 96; ++i)
      for (int j = -8; j <= 8; ++j)
        if (j != 0) starts.push_back({-pi_d + (i + 0.5) * 2 * pi_d / 96, double(l) + 0.006 * j});
  auto off_lines = [&](const Real& t3, const Real& tol) {
    for (const Real& l : lines)
      if (angle_distance(t3, l) < tol) return false;
    return true;
  };
  std::vector<Vec2<double>> rough;
  for (Vec2<double> x : starts) {
    if (!brute_newton<double>(p, x, 1e-7, 1e-11, 40)) continue;
    x = {reduce_angle(x[0]), reduce_angle(x[1])};
    if (!off_lines(Real(x[1]), Real("1e-7"))) continue;
    bool seen = false;
    for (const auto& y : rough)
      seen = seen || std::max(std::abs(reduce_angle(x[0] - y[0])), std::abs(reduce_angle(x[1] - y[1]))) < 1e-6;
    if (!seen) rough.push_back(x);
  }
  std::vector<JointPoint> found;
  for (const auto& x : rough) {
    JointPoint t = {Real(x[0]), Real(x[1])};
    if (!brute_newton<Real>(P, t, Real("1e-30"), Real("1e-45"), 40)) {
      ADD_FAILURE() << "MPFR polishing failed at " << x[0] << ", " << x[1] << " " << d.describe();
      continue;
    }
    t = {reduce_angle(t[0]), reduce_angle(t[1])};
    const ReducedDeterminant<Real> g = reduced_determinant(P, t[0], t[1]);
    const PointReading<Real> r = evaluate(P, t[0], t[1], 1);
    if (!off_lines(t[1], Real("1e-20"))) continue;
    if (std::max(abs(g.grad[0]), abs(g.grad[1])) < Real("1e-20")) continue;  // critical point of G
    // The second row of Df·w_G: E = 0 with a zero first row of Df is no cusp.
    if (abs(r.df[1][0] * (-g.grad[1]) + r.df[1][1] * g.grad[0]) > Real("1e-35")) continue;
    bool seen = false;
    for (const auto& y : found) seen = seen || distance(y, t) < 1e-25;
    if (!seen) found.push_back(t);
  }
  return found;
}

TEST(CensusNearLines, AgreesWithABruteForceSearchNearLines) {
  // Cusps 0.027, 0.037, 0.0038, 0.0059 from a line (the last with d3 = 0.6), and none.
  const std::pair<const char*, const char*> designs[] = {
      {"0.45", "0.47"}, {"0.45", "0.58"}, {"0.45", "0.605"}, {"0.6", "0.95"}, {"0.45", "0.62"}};
  const std::size_t expected[] = {4, 2, 2, 2, 0};
  for (int k = 0; k < 5; ++k) {
    const Design d = family(designs[k].first, designs[k].second);
    const Census c = take_census(d, torus());
    const std::vector<JointPoint> brute = brute_force_cusps(d, c.internal_motion);
    EXPECT_EQ(c.cusps.size(), expected[k]) << d.describe();
    ASSERT_EQ(brute.size(), c.cusps.size()) << d.describe();
    double nearest = 1e9;
    for (const JointPoint& b : brute) {
      double best = 1e9;
      for (const CuspRoot& r : c.cusps) best = std::min(best, distance(r.theta, b));
      EXPECT_LT(best, 1e-25) << d.describe();
      nearest = std::min(nearest, line_distance(c, b));
    }
    if (!brute.empty()) {
      EXPECT_LT(nearest, 0.04) << d.describe();  // the test is near a line
    }
  }
}

TEST(CensusNearLines, ATangentialLineAtDThreeEqualsDFourIsFoundAndLeavesTheCuspsAlone) {
  // d3 = d4: p_x = d3·(1 + cos θ3) touches 0 at θ3 = π without changing sign (the two
  // lines ±arccos(−d3/d4) have met). The census must see that line (and trace {G = 0});
  // its cusps are those of its neighbours d4 = d3 ± 1e-9, with and without lines.
  const Census at = take_census(family("0.3", "0.3"), torus());
  ASSERT_EQ(at.internal_motion.size(), 1u);
  EXPECT_LT(abs(abs(at.internal_motion[0]) - pi()), Real("1e-50"));
  EXPECT_TRUE(at.factored);
  EXPECT_EQ(at.unresolved_cusp_candidates, 0);
  ASSERT_EQ(at.cusps.size(), 4u);
  for (const auto& [d4, lines] : {std::pair<const char*, std::size_t>{"0.299999999", 0}, {"0.300000001", 2}}) {
    const Census near = take_census(family("0.3", d4), torus());
    EXPECT_EQ(near.internal_motion.size(), lines) << d4;
    ASSERT_EQ(near.cusps.size(), 4u) << d4;
    for (int k = 0; k < 4; ++k) EXPECT_LT(distance(near.cusps[k].theta, at.cusps[k].theta), 1e-7) << d4;
  }
}

TEST(CensusNearLines, NodesNearALineAreFoundAndTheLinesOwnCrossingsAreNot) {
  // d3 = 0.7, d4 = 1.35: 2 cusps 0.003 from a line and 2 nodes. The curves {G = 0}
  // cross the lines, and every crossing maps to the line's single image point, where the
  // images of the curves cross: those chord crossings polish to pairs on the line.
  const Design d = family("0.7", "1.35");
  const DesignValues<Real> p = d.exact();
  for (const int grid : {512, 300, 1024}) {
    const Census c = take_census(d, torus(grid));
    EXPECT_EQ(c.unresolved_node_candidates, 0) << grid;
    EXPECT_EQ(c.unresolved_cusp_candidates, 0) << grid;
    EXPECT_EQ(c.cusps.size(), 2u) << grid;
    ASSERT_EQ(c.nodes.size(), 2u) << grid;
    EXPECT_GT(c.node_candidates, static_cast<int>(c.nodes.size()));  // the lines' crossings
    for (const CuspRoot& k : c.cusps) {
      EXPECT_LT(line_distance(c, k.theta), 0.01);
      expect_unreduced_cusp(d, k.theta);
    }
    for (const NodeRoot& n : c.nodes) {
      // A root of the unreduced node system (3), with both points off the lines.
      const auto v = node_system(p, {n.first[0], n.first[1], n.second[0], n.second[1]});
      for (const Real& e : v) EXPECT_LT(abs(e), Real("1e-45"));
      EXPECT_GT(line_distance(c, n.first), 1e-3);
      EXPECT_GT(line_distance(c, n.second), 1e-3);
      // Not the image of a line.
      for (const Real& l : c.internal_motion) {
        const Vec2<Real> image = evaluate(p, Real(0), l, 1).f;
        EXPECT_GT(max_abs({n.image[0] - image[0], n.image[1] - image[1]}), Real("1e-6"));
      }
    }
  }
}

}  // namespace
}  // namespace reference
