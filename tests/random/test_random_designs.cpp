// The random-design generator: deterministic (golden designs for seed 1), the documented
// ranges and grid, the fraction of r3 = 0 designs, and the mixed family's interleaving.
#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "random_designs.hpp"

using namespace random_designs;

namespace {

double value(const std::string& s) { return std::stod(s); }

void expect_grid(const std::string& s, double lo, double hi, const std::string& what) {
  static const std::regex grid(R"(0|-?[0-9]+\.[0-9]{4})");
  EXPECT_TRUE(std::regex_match(s, grid)) << what << " = '" << s << "' is not a 4-digit decimal";
  EXPECT_GE(value(s), lo) << what;
  EXPECT_LE(value(s), hi) << what;
}

}  // namespace

TEST(RandomDesigns, AreDeterministic) {
  // Golden values: a change of the generator changes every test and benchmark design.
  const RandomDesign o = draw_design(Family::Orthogonal, 1, 0);
  const RandomDesign g = draw_design(Family::General, 1, 0);
  EXPECT_EQ(o.describe(), "d2=1 d3=1.8265 d4=2.7782 r2=0.4945 r3=0.5704 beta2=0 beta3=0");
  EXPECT_EQ(g.describe(), "d2=1 d3=2.3352 d4=0.4169 r2=-0.8477 r3=0 beta2=-0.5041 beta3=0");
  for (std::uint64_t i = 0; i < 50; ++i)
    EXPECT_EQ(draw_design(Family::General, 7, i).describe(), draw_design(Family::General, 7, i).describe());
}

TEST(RandomDesigns, FollowTheDocumentedDistribution) {
  for (Family f : {Family::Orthogonal, Family::General}) {
    int r3_zero = 0;
    std::set<std::string> seen;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
      const RandomDesign d = draw_design(f, 3, i);
      EXPECT_EQ(d.family, f);
      EXPECT_EQ(d.d2, "1");
      expect_grid(d.d3, 0.3, 3.0, "d3");
      expect_grid(d.d4, 0.3, 3.0, "d4");
      expect_grid(d.r2, -1.0, 1.0, "r2");
      expect_grid(d.r3, -1.0, 1.0, "r3");
      if (f == Family::Orthogonal) {
        EXPECT_EQ(d.beta2, "0");
        EXPECT_EQ(d.beta3, "0");
      } else {
        expect_grid(d.beta2, -1.2, 1.2, "beta2");
        expect_grid(d.beta3, -1.2, 1.2, "beta3");
        // β3 = 0 exactly only with r3 = 0 (the internal-motion structure): a random β3
        // is never 0 on the grid except by a 1-in-24001 chance.
        if (d.beta3 == "0") {
          EXPECT_EQ(d.r3, "0") << d.describe();
        }
      }
      if (d.r3 == "0") ++r3_zero;
      seen.insert(d.describe());
    }
    // Probability 1/4: 1000 expected, standard deviation ≈ 27.
    EXPECT_GT(r3_zero, 880) << name_of(f);
    EXPECT_LT(r3_zero, 1120) << name_of(f);
    EXPECT_GT(seen.size(), std::size_t(n - 5)) << "designs repeat";
  }
}

TEST(RandomDesigns, SeedsAndFamiliesGiveDifferentStreams) {
  EXPECT_NE(draw_design(Family::General, 1, 0).describe(), draw_design(Family::General, 2, 0).describe());
  EXPECT_NE(draw_design(Family::General, 1, 5).d3, draw_design(Family::Orthogonal, 1, 5).d3);
}

TEST(RandomDesigns, MixedInterleavesOrthogonalAndGeneral) {
  for (std::uint64_t i = 0; i < 20; ++i) {
    const RandomDesign m = draw_design(Family::Mixed, 9, i);
    const RandomDesign e = draw_design(i % 2 ? Family::General : Family::Orthogonal, 9, i / 2);
    EXPECT_EQ(m.describe(), e.describe());
    EXPECT_EQ(m.tag(), e.tag());
  }
}
