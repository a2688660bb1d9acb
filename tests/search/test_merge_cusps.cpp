// Cusp merging (src/search/resolve: merge_cusps, src/DESIGN.md §Resolution): two
// certified records of one cusp — across an item border, or in two lifts of the torus —
// become one record; distinct cusps stay apart; two records that overlap without a proof
// that they are one root are kept once and the other is reported undecided.
#include <gtest/gtest.h>

#include <vector>

#include "arith/constants.hpp"
#include "arith/rounding.hpp"
#include "search/resolve.hpp"

namespace thom_test {
namespace {

using thom::Box;
using thom::CuspRecord;
using thom::Interval;

Box<2> square(double cx, double cy, double r) {
  return Box<2>(Interval(cx - r, cx + r), Interval(cy - r, cy + r));
}

CuspRecord cusp(double cx, double cy, double unique_radius, double tight_radius) {
  CuspRecord c;
  c.unique = square(cx, cy, unique_radius);
  c.tight = square(cx, cy, tight_radius);
  c.workspace = square(1.0, 0.5, 1e-9);
  return c;
}

bool same_box(const Box<2>& a, const Box<2>& b) { return thom::box_subset<2>(a, b) && thom::box_subset<2>(b, a); }

TEST(MergeCusps, TwoRecordsOfOneCuspBecomeOne) {
  thom::UpwardRounding up;
  // The same root certified from two items: different uniqueness boxes around it, each
  // tight box inside the other's uniqueness box.
  const CuspRecord a = cusp(1.0, 2.0, 0.1, 1e-9);
  const CuspRecord b = cusp(1.0 + 2e-10, 2.0 - 1e-10, 0.03, 2e-10);
  std::vector<thom::UndecidedBox<2>> undecided;
  for (const auto& raw : {std::vector<CuspRecord>{a, b}, std::vector<CuspRecord>{b, a}}) {
    const std::vector<CuspRecord> merged = thom::merge_cusps(raw, undecided);
    ASSERT_EQ(merged.size(), 1u);
    EXPECT_TRUE(same_box(merged[0].tight, a.tight));  // the first in canonical order, whatever the input order
    EXPECT_TRUE(undecided.empty());
  }
}

TEST(MergeCusps, OneCuspInTwoLiftsOfTheTorusBecomesOne) {
  thom::UpwardRounding up;
  // A J that covers the circle holds a root on its seam twice: θ2 and θ2 + 2π.
  const CuspRecord a = cusp(-3.14159, 0.5, 0.01, 1e-9);
  CuspRecord b = a;
  for (Box<2>* x : {&b.unique, &b.tight}) (*x)(0) += thom::two_pi_interval();
  std::vector<thom::UndecidedBox<2>> undecided;
  const std::vector<CuspRecord> merged = thom::merge_cusps({b, a}, undecided);
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_TRUE(undecided.empty());
}

TEST(MergeCusps, DistinctCuspsStayApart) {
  thom::UpwardRounding up;
  // Four cusps, as in case e: symmetric pairs, each certified twice.
  const std::vector<CuspRecord> raw = {
      cusp(-2.3768, 1.3465, 0.01, 1e-9), cusp(-1.8682, 2.8859, 0.01, 1e-9), cusp(1.8682, 2.8859, 0.01, 1e-9),
      cusp(2.3768, 1.3465, 0.01, 1e-9),  cusp(2.3768, 1.3465, 0.02, 5e-10), cusp(-1.8682, 2.8859, 0.005, 2e-10)};
  std::vector<thom::UndecidedBox<2>> undecided;
  const std::vector<CuspRecord> merged = thom::merge_cusps(raw, undecided);
  ASSERT_EQ(merged.size(), 4u);
  EXPECT_TRUE(undecided.empty());
  // Sorted by tight box, and each of the four is there.
  for (std::size_t i = 1; i < merged.size(); ++i) EXPECT_LT(thom::lo(merged[i - 1].tight(0)), thom::lo(merged[i].tight(0)));
  for (const CuspRecord& c : {raw[0], raw[1], raw[2], raw[3]}) {
    int hits = 0;
    for (const CuspRecord& m : merged) hits += thom::box_overlaps<2>(m.tight, c.tight) ? 1 : 0;
    EXPECT_EQ(hits, 1);
  }
}

TEST(MergeCusps, CloseButProvedDistinctCuspsStayApart) {
  thom::UpwardRounding up;
  // Uniqueness boxes that overlap, but each tight box lies outside the other's uniqueness
  // box and the tight boxes are disjoint: two roots.
  const CuspRecord a = cusp(0.0, 0.0, 0.02, 1e-6);
  const CuspRecord b = cusp(0.03, 0.0, 0.02, 1e-6);
  std::vector<thom::UndecidedBox<2>> undecided;
  EXPECT_EQ(thom::merge_cusps({a, b}, undecided).size(), 2u);
  EXPECT_TRUE(undecided.empty());
}

TEST(MergeCusps, OverlappingRecordsWithoutAProofAreReportedUndecided) {
  thom::UpwardRounding up;
  // Tight boxes that overlap, neither inside the other's uniqueness box: they cannot be
  // told apart, and are not counted twice.
  CuspRecord a, b;
  a.unique = Box<2>(Interval(1.000, 1.005), Interval(1.000, 1.005));
  a.tight = Box<2>(Interval(1.003, 1.005), Interval(1.003, 1.005));
  b.unique = Box<2>(Interval(1.004, 1.010), Interval(1.004, 1.010));
  b.tight = Box<2>(Interval(1.004, 1.006), Interval(1.004, 1.006));
  std::vector<thom::UndecidedBox<2>> undecided;
  const std::vector<CuspRecord> merged = thom::merge_cusps({a, b}, undecided);
  ASSERT_EQ(merged.size(), 1u);
  ASSERT_EQ(undecided.size(), 1u);
  EXPECT_EQ(undecided[0].why, thom::Undecided::Degenerate);
  EXPECT_TRUE(same_box(undecided[0].box, b.tight));
}

}  // namespace
}  // namespace thom_test
