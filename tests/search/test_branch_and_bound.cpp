// The serial branch and bound (src/search/branch_and_bound.hpp; src/DESIGN.md
// §Branch and bound): take_bottom hands out the requested number of boxes from the bottom of the
// stack and keeps the rest, and a search whose boxes are handed around between several
// stacks concludes exactly what one stack alone does — nothing lost, nothing twice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "search/branch_and_bound.hpp"

namespace thom_test {
namespace {

/// Boxes are integer ranges [lo, hi): a range is cut in two until it is one integer,
/// which is then "concluded" (recorded).
struct Range {
  int lo = 0, hi = 0;
  bool operator==(const Range&) const = default;
};

struct Splitter {
  using BoxType = Range;
  std::vector<int> concluded;
  void process(const Range& r, std::vector<Range>& children, thom::SearchStats& stats) {
    if (r.hi - r.lo == 1) {
      concluded.push_back(r.lo);
      ++stats.solutions;
      return;
    }
    const int m = r.lo + (r.hi - r.lo) / 2;
    children.push_back({r.lo, m});
    children.push_back({m, r.hi});
    ++stats.bisections;
  }
};

std::vector<Range> ranges(int n) {
  std::vector<Range> out;
  for (int i = 0; i < n; ++i) out.push_back({10 * i, 10 * i + 1});
  return out;
}

TEST(TakeBottom, TakesTheRequestedBoxesFromTheBottomAndKeepsTheRest) {
  Splitter p;
  thom::BranchAndBound<Splitter> bb(p);
  const std::vector<Range> pushed = ranges(10);
  for (const Range& r : pushed) bb.push(r);
  ASSERT_EQ(bb.pending(), 10u);

  const std::vector<Range> taken = bb.take_bottom(3);
  ASSERT_EQ(taken.size(), 3u);
  EXPECT_EQ(taken, std::vector<Range>(pushed.begin(), pushed.begin() + 3));  // the oldest
  EXPECT_EQ(bb.pending(), 7u);
  EXPECT_EQ(bb.pending_boxes(), std::vector<Range>(pushed.begin() + 3, pushed.end()));

  EXPECT_TRUE(bb.take_bottom(0).empty());
  EXPECT_EQ(bb.pending(), 7u);

  const std::vector<Range> rest = bb.take_bottom(100);  // more than there are: all of them
  EXPECT_EQ(rest, std::vector<Range>(pushed.begin() + 3, pushed.end()));
  EXPECT_TRUE(bb.done());
  EXPECT_TRUE(bb.take_bottom(5).empty());
  EXPECT_TRUE(p.concluded.empty());  // nothing was processed
}

TEST(TakeBottom, TheBottomOfARunningSearchIsItsLargestBoxes) {
  Splitter p;
  thom::BranchAndBound<Splitter> bb(p);
  bb.push({0, 64});
  EXPECT_EQ(bb.run(3), 3u);  // [0,64) → [0,32) [32,64); [0,32) → ...; [0,16) → ...
  const std::vector<Range> bottom = bb.take_bottom(1);
  ASSERT_EQ(bottom.size(), 1u);
  EXPECT_EQ(bottom[0], (Range{32, 64}));
  for (const Range& r : bb.pending_boxes()) EXPECT_LE(r.hi - r.lo, 32 / 2);
}

// Runs [0, n) with `donors` stacks: every few boxes, the busiest stack hands its bottom
// boxes to the emptiest. Returns everything concluded, in order, and the total count of
// boxes processed.
std::pair<std::vector<int>, std::uint64_t> run_shared(int n, int donors, std::size_t slice, std::size_t give) {
  std::vector<Splitter> problems(donors);
  std::vector<thom::BranchAndBound<Splitter>> stacks;
  for (Splitter& s : problems) stacks.emplace_back(s);
  stacks[0].push({0, n});
  for (int round = 0; round < 100000; ++round) {
    bool any = false;
    for (auto& bb : stacks) {
      bb.run(slice);
      any = any || !bb.done();
    }
    if (!any) break;
    auto busiest = std::max_element(stacks.begin(), stacks.end(),
                                    [](const auto& a, const auto& b) { return a.pending() < b.pending(); });
    auto idlest = std::min_element(stacks.begin(), stacks.end(),
                                   [](const auto& a, const auto& b) { return a.pending() < b.pending(); });
    if (busiest != idlest)
      for (const Range& r : busiest->take_bottom(give)) idlest->push(r);
  }
  std::vector<int> all;
  std::uint64_t boxes = 0;
  for (std::size_t i = 0; i < stacks.size(); ++i) {
    EXPECT_TRUE(stacks[i].done());
    all.insert(all.end(), problems[i].concluded.begin(), problems[i].concluded.end());
    boxes += stacks[i].stats().boxes;
  }
  std::sort(all.begin(), all.end());
  return {all, boxes};
}

TEST(TakeBottom, HandingBoxesAroundLosesNothingAndDuplicatesNothing) {
  const int n = 1000;
  std::vector<int> expected(n);
  for (int i = 0; i < n; ++i) expected[i] = i;
  const auto alone = run_shared(n, 1, 7, 0);
  ASSERT_EQ(alone.first, expected);
  EXPECT_EQ(alone.second, 2u * n - 1);  // a binary tree with n leaves
  for (const int donors : {2, 3, 5})
    for (const std::size_t give : {1u, 2u, 9u}) {
      const auto shared = run_shared(n, donors, 5, give);
      EXPECT_EQ(shared.first, expected) << donors << " stacks, " << give << " boxes a time";
      EXPECT_EQ(shared.second, alone.second) << donors << " stacks, " << give << " boxes a time";
    }
}

TEST(BranchAndBound, RunHonoursItsBudgetAndCountsEveryBox) {
  Splitter p;
  thom::BranchAndBound<Splitter> bb(p);
  bb.push({0, 8});
  EXPECT_EQ(bb.run(5), 5u);
  EXPECT_EQ(bb.stats().boxes, 5u);
  EXPECT_FALSE(bb.done());
  const thom::SearchStats first = bb.take_stats();
  EXPECT_EQ(first.boxes, 5u);
  EXPECT_EQ(bb.stats().boxes, 0u);
  bb.run();
  EXPECT_TRUE(bb.done());
  EXPECT_EQ(first.boxes + bb.stats().boxes, 15u);
  EXPECT_EQ(p.concluded, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));  // depth first, in order
}

}  // namespace
}  // namespace thom_test
