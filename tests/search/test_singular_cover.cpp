// The singular-set cover (src/search/singular_cover, src/DESIGN.md §Singular-set cover) on
// two of the paper's manipulators, case e (no internal motion) and case f (two
// internal-motion lines; det Df = p_x·σ). Points of the singular set are found without
// the cover: along vertical segments of the torus, σ (or det Df) has enclosures of
// opposite signs at two ends, so by the intermediate value theorem it vanishes between
// them; the bracket is narrowed by bisection. Every such point must lie in a kept leaf,
// and every box the cover says it does not touch must be free of the set at samples
// (σ of one proved sign at every sample of the box).
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "arith/constants.hpp"
#include "arith/rounding.hpp"
#include "model/kinematic_map.hpp"
#include "search/singular_cover.hpp"
#include "systems/map_readings.hpp"

namespace thom_test {
namespace {

using thom::Box;
using thom::Interval;
using thom::TrigPoly;

thom::Parameters case_params(char c) {
  thom::Parameters p;
  p.d2 = Interval(1.0);
  if (c == 'e') p.d3 = Interval(1.5), p.d4 = Interval(0.7), p.r2 = Interval(0.5);
  if (c == 'f') p.d3 = Interval(0.5), p.d4 = Interval(1.3), p.r2 = Interval(0.2);
  return p;
}

int sign_at(const TrigPoly& g, double t2, double t3) {
  const Interval v = g.at(t2, t3);
  return thom::certainly_positive(v) ? 1 : thom::certainly_negative(v) ? -1 : 0;
}

struct SingularPoint {
  double theta2;
  Interval theta3;  // g vanishes at (theta2, t) for some t of it
};

// Zeros of g on vertical segments of the base square, bracketed to ~1e-12.
std::vector<SingularPoint> zeros_of(const TrigPoly& g, int columns, int steps) {
  std::vector<SingularPoint> out;
  const double lo = -3.14, hi = 3.14;
  for (int i = 0; i < columns; ++i) {
    const double t2 = lo + (hi - lo) * (i + 0.5) / columns;
    for (int k = 0; k < steps; ++k) {
      double a = lo + (hi - lo) * k / steps, b = lo + (hi - lo) * (k + 1) / steps;
      const int sa = sign_at(g, t2, a), sb = sign_at(g, t2, b);
      if (sa == 0 || sb == 0 || sa == sb) continue;
      for (int it = 0; it < 60 && b - a > 1e-12; ++it) {
        const double m = 0.5 * (a + b);
        const int sm = sign_at(g, t2, m);
        if (sm == 0) break;
        (sm == sa ? a : b) = m;
      }
      out.push_back({t2, Interval(a, b)});
    }
  }
  return out;
}

bool in_some_leaf(const std::vector<Box<2>>& leaves, const SingularPoint& p) {
  for (const Box<2>& l : leaves)
    if (thom::contains(l(0), p.theta2) && thom::overlaps(l(1), p.theta3)) return true;
  return false;
}

struct CoverCase {
  char name;
  bool whole;  // the cover of {det Df = 0} (lines included) rather than of {σ = 0}
};

class Cover : public ::testing::TestWithParam<CoverCase> {};

TEST_P(Cover, EverySingularPointFoundLiesInAKeptLeaf) {
  thom::UpwardRounding up;
  const thom::KinematicMap map(case_params(GetParam().name));
  const thom::MapReadings readings(map);
  const thom::SingularCover cover(readings, 7, GetParam().whole);
  const std::vector<Box<2>> leaves = cover.leaves();
  ASSERT_FALSE(leaves.empty());
  EXPECT_EQ(leaves.size(), cover.leaf_images().size());
  const TrigPoly& g = GetParam().whole ? map.det() : map.sigma();
  const std::vector<SingularPoint> points = zeros_of(g, 97, 400);
  ASSERT_GT(points.size(), 100u);
  int missed = 0;
  for (const SingularPoint& p : points) {
    if (!in_some_leaf(leaves, p)) ++missed;
    // The query answers the same for the point's box in another lift of the torus.
    const Box<2> b(Interval(p.theta2), p.theta3);
    const Box<2> lifted(b(0) - thom::two_pi_interval(), b(1) + thom::two_pi_interval());
    EXPECT_TRUE(cover.query(b).touches && cover.query(lifted).touches) << p.theta2;
    // The query's image holds the point's image: so it meets f over the bracket.
    const thom::SingularCover::Query q = cover.query(b);
    Interval sigma;
    thom::IVector<2> f;
    readings.sigma_and_image(b, sigma, f, nullptr, /*always_image=*/true);
    EXPECT_TRUE(thom::box_overlaps<2>(q.image, f)) << p.theta2;
  }
  EXPECT_EQ(missed, 0);
}

TEST_P(Cover, BoxesTheCoverDoesNotTouchAreFreeOfTheSetAtSamples) {
  thom::UpwardRounding up;
  const thom::KinematicMap map(case_params(GetParam().name));
  const thom::MapReadings readings(map);
  const thom::SingularCover cover(readings, 7, GetParam().whole);
  const TrigPoly& g = GetParam().whole ? map.det() : map.sigma();
  const int n = 48, samples = 6;
  const double step = 2 * thom::kPi / n;
  int free_boxes = 0, touched = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double a2 = -thom::kPi + i * step, a3 = -thom::kPi + j * step;
      const Box<2> box(Interval(a2, a2 + step), Interval(a3, a3 + step));
      if (cover.query(box).touches) {
        ++touched;
        continue;
      }
      ++free_boxes;
      int first = 0;
      for (int u = 0; u <= samples; ++u)
        for (int v = 0; v <= samples; ++v) {
          const int s = sign_at(g, a2 + step * u / samples, a3 + step * v / samples);
          EXPECT_NE(s, 0) << "box at " << a2 << ", " << a3;
          if (first == 0) first = s;
          EXPECT_EQ(s, first) << "a sign change inside a box the cover excludes, at " << a2 << ", " << a3;
        }
    }
  // Neither answer is vacuous.
  EXPECT_GT(free_boxes, n * n / 4);
  EXPECT_GT(touched, n);
}

std::string cover_name(const ::testing::TestParamInfo<CoverCase>& info) {
  return std::string("Case") + static_cast<char>(std::toupper(info.param.name)) +
         (info.param.whole ? "DetDf" : "Sigma");
}

INSTANTIATE_TEST_SUITE_P(PaperCases, Cover,
                         ::testing::Values(CoverCase{'e', false}, CoverCase{'e', true}, CoverCase{'f', false},
                                           CoverCase{'f', true}),
                         cover_name);

}  // namespace
}  // namespace thom_test
