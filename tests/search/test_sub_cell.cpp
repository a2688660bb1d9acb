// The cache of sub-box systems (src/search/sub_cell.hpp): at most `kept_at_most`
// sub-boxes in the whole process, the least recently used dropped first, a sub-box read
// again not rebuilt, and what a box reads always the systems of its own sub-box.
#include <gtest/gtest.h>

#include "search/sub_cell.hpp"

namespace thom {
namespace {

Parameters cell() {
  Parameters p;
  p.d2 = Interval(1.0), p.r2 = Interval(0.5), p.r3 = Interval(0.0);
  p.d3 = Interval(2.0, 2.5, true), p.d4 = Interval(1.0, 1.5, true);
  return p;
}

// The k-th sub-box of a 4 x 4 grid of the cell (a sixteenth: systems of its own).
Parameters sub_box(int k) {
  Parameters p = cell();
  const double a = 2.0 + 0.125 * (k % 4), b = 1.0 + 0.125 * (k / 4);
  p.d3 = Interval(a, a + 0.125, true), p.d4 = Interval(b, b + 0.125, true);
  return p;
}

class SubCellCache : public ::testing::Test {
 protected:
  void SetUp() override { saved_ = SubCellSystems::kept_at_most; }
  void TearDown() override { SubCellSystems::kept_at_most = saved_; }
  std::size_t saved_ = 0;
  const CaseSystems whole{cell(), 0};
  const JointDomain domain{Interval(-4.0, 4.0, true), Interval(-4.0, 4.0, true), {}};
  const Swept swept{1, 2, -1};
};

TEST_F(SubCellCache, KeepsAtMostItsBoundAndDropsTheLeastRecentlyUsed) {
  SubCellSystems::kept_at_most = 3;
  SubCellSystems systems(whole, domain, swept);
  const std::size_t built = SubCellSystems::built();
  for (int k = 0; k < 3; ++k) systems.at(sub_box(k));
  EXPECT_EQ(SubCellSystems::built() - built, 3u);
  systems.at(sub_box(0));  // now the most recent: 1 is the least
  EXPECT_EQ(SubCellSystems::built() - built, 3u) << "a kept sub-box is not rebuilt";
  systems.at(sub_box(3));  // drops 1
  EXPECT_EQ(SubCellSystems::kept(), 3u);
  systems.at(sub_box(0)), systems.at(sub_box(2));
  EXPECT_EQ(SubCellSystems::built() - built, 4u) << "0 and 2 were kept";
  systems.at(sub_box(1));
  EXPECT_EQ(SubCellSystems::built() - built, 5u) << "1 was dropped";
  EXPECT_EQ(SubCellSystems::kept(), 3u);
}

TEST_F(SubCellCache, TheBoundHoldsForAllTheCellsOfAProcessAndACellsEndFreesItsOwn) {
  SubCellSystems::kept_at_most = 4;
  const std::size_t before = SubCellSystems::kept();
  {
    SubCellSystems a(whole, domain, swept), b(whole, domain, swept);
    for (int k = 0; k < 3; ++k) a.at(sub_box(k)), b.at(sub_box(k + 8));
    EXPECT_EQ(SubCellSystems::kept(), 4u);
  }
  EXPECT_EQ(SubCellSystems::kept(), before);
}

TEST_F(SubCellCache, ABoxReadsTheSystemsOfItsOwnSubBoxOrOfTheCell) {
  SubCellSystems::kept_at_most = 2;
  SubCellSystems systems(whole, domain, swept);
  Box<2> x;  // a box of joint space
  x(0) = Interval(0.3, 0.4, true), x(1) = Interval(-1.2, -1.1, true);
  auto same = [](const IVector<2>& a, const IVector<2>& b) {
    return lo(a(0)) == lo(b(0)) && hi(a(0)) == hi(b(0)) && lo(a(1)) == lo(b(1)) && hi(a(1)) == hi(b(1));
  };
  for (int round = 0; round < 2; ++round)  // the second round rebuilds what was dropped
    for (int k = 0; k < 6; ++k) {
      const ParameterSystems own(sub_box(k));
      ASSERT_TRUE(same(systems.at(sub_box(k)).cusp().value(x), own.cusp().value(x))) << "sub-box " << k;
    }
  Parameters most = cell();  // 0.6 of the cell: above kOwnSystems, the cell's own
  most.d3 = Interval(2.0, 2.3, true);
  EXPECT_EQ(&systems.at(most).cusp(), &whole.cusp());
  EXPECT_NE(&systems.at(sub_box(0)).cusp(), &whole.cusp());
}

}  // namespace
}  // namespace thom
