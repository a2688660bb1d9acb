// Case c of the paper: d2, d3, d4, r2 intervals of width 1e-3 around case a. thom must
// prove 4 cusps for the whole box, and each certified box must hold the oracle's cusp of
// every manipulator in it: the 16 corners and the centre (tests/data), and random
// interior points.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "census.hpp"
#include "paper_cases.hpp"
#include "thom_oracle.hpp"

namespace thom_test {
namespace {

using reference::JointPoint;
using reference::Real;

const std::vector<reference::PaperCase>& cases() {
  static const auto c = reference::load_paper_cases(THOM_TEST_DATA "/paper_cases_reference.json");
  return c;
}

thom::Parameters case_c() {
  thom::Parameters p;
  p.d2 = decimal_hull("1", "1.001");
  p.d3 = decimal_hull("2", "2.001");
  p.d4 = decimal_hull("1.5", "1.501");
  p.r2 = decimal_hull("1", "1.001");
  p.r3 = decimal("0");
  return p;
}

const thom::CaseReport& report() {
  static const thom::CaseReport r = [] {
    double seconds = 0.0;
    thom::CaseReport rep = run_case(case_c(), paper_settings(1e-4, false), &seconds);
    std::cout << "case c cusps: " << rep.cusps.size() << " in " << seconds << " s\n";
    return rep;
  }();
  return r;
}

// The cusp of manipulator d started from `start` (a reference root or a box midpoint)
// lies in exactly one certified box, and its image in that box's workspace box.
void expect_held_once(const reference::Design& d, const JointPoint& start, const std::string& label) {
  const reference::DesignValues<Real> p = d.exact();
  const auto root = reference::newton_cusp(p, start);
  ASSERT_TRUE(root) << label;
  const reference::PointReading<Real> at = reference::evaluate(p, (*root)[0], (*root)[1], 1);
  int holders = 0;
  for (const thom::CuspRecord& c : report().cusps)
    if (contains_angles(c.tight, *root)) {
      ++holders;
      EXPECT_TRUE(contains(c.workspace(0), at.f[0]) && contains(c.workspace(1), at.f[1]))
          << label << ": image outside " << describe(c.workspace);
    }
  EXPECT_EQ(holders, 1) << label << ": cusp (" << reference::to_string((*root)[0]) << ", "
                        << reference::to_string((*root)[1]) << ") in " << holders << " boxes";
}

TEST(ParameterBoxC, FourCuspsProvedForTheWholeBox) {
  EXPECT_TRUE(report().cusps_proved()) << report().cusp_undecided.size() << " boxes undecided";
  EXPECT_EQ(report().cusps.size(), 4u);
}

TEST(ParameterBoxC, EachCornerAndTheCentreHasItsCuspsInTheBoxes) {
  int manipulators = 0;
  for (const reference::PaperCase& ref : cases()) {
    if (ref.name.rfind("c_", 0) != 0) continue;
    ASSERT_EQ(ref.cusps.size(), 4u) << ref.name;
    for (const JointPoint& c : ref.cusps) expect_held_once(ref.design, c, ref.name);
    // The reference decimals themselves lie in the boxes too.
    for (const JointPoint& c : ref.cusps) {
      int holders = 0;
      for (const thom::CuspRecord& k : report().cusps) holders += contains_angles(k.tight, c) ? 1 : 0;
      EXPECT_EQ(holders, 1) << ref.name;
    }
    ++manipulators;
  }
  EXPECT_EQ(manipulators, 17);
}

TEST(ParameterBoxC, RandomInteriorManipulators) {
  // Each certified box, for a manipulator drawn inside the parameter box, holds exactly
  // one oracle cusp started from the box midpoint — and these are all the census finds.
  std::mt19937_64 rng(42);
  std::uniform_int_distribution<int> thousandths(0, 1000);
  auto draw = [&](const char* base, int digits) {
    // base followed by k (k in [0, 1000]) on `digits` digits: lower end + k·1e-6
    const int k = thousandths(rng);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%0*d", base, digits, k);
    return std::string(buf);
  };
  for (int trial = 0; trial < 4; ++trial) {
    reference::Design d;
    d.d2 = draw("1.", 6), d.d3 = draw("2.", 6), d.d4 = draw("1.5", 5), d.r2 = draw("1.", 6);
    const thom::Parameters box = case_c();
    for (const auto& [in, text] : {std::pair{box.d2, d.d2}, {box.d3, d.d3}, {box.d4, d.d4}, {box.r2, d.r2}})
      ASSERT_TRUE(thom::subset(decimal(text), in)) << text;
    const reference::Census census = reference::take_census(d);
    ASSERT_EQ(census.cusps.size(), 4u) << d.describe();
    for (const reference::CuspRoot& c : census.cusps) expect_held_once(d, c.theta, d.describe());
    for (const thom::CuspRecord& c : report().cusps)
      expect_held_once(d, midpoint_of(c.tight), d.describe() + " from " + describe(c.tight));
  }
}

}  // namespace
}  // namespace thom_test
