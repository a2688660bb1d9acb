// The serial branch and bound: a stack of boxes, each processed by the problem into
// children or a conclusion. It knows nothing of the problem nor of any parallel layer;
// a parallel driver runs it in slices and may take boxes off the bottom of its stack.
// src/DESIGN.md §Branch and bound; the drivers: mpi/PROTOCOL.md.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "search/stats.hpp"

namespace thom {

/// Problem needs `using BoxType = …;` and
/// `void process(const BoxType&, std::vector<BoxType>& children, SearchStats&)`.
/// Each box's fate depends on the box alone, so the set of conclusions is the same
/// whatever the order or the split of the work.
template <class Problem>
class BranchAndBound {
 public:
  using BoxType = typename Problem::BoxType;

  explicit BranchAndBound(Problem& problem) : problem_(problem) {}

  void push(const BoxType& b) { stack_.push_back(b); }
  bool done() const { return stack_.empty(); }
  std::size_t pending() const { return stack_.size(); }
  const SearchStats& stats() const { return stats_; }
  /// Returns the counters so far and starts them again from zero.
  SearchStats take_stats() {
    const SearchStats s = stats_;
    stats_ = SearchStats();
    return s;
  }

  /// Processes at most `budget` boxes (depth first); returns how many it processed.
  std::size_t run(std::size_t budget = std::numeric_limits<std::size_t>::max()) {
    std::size_t n = 0;
    std::vector<BoxType> children;
    while (!stack_.empty() && n < budget) {
      const BoxType b = stack_.back();
      stack_.pop_back();
      children.clear();
      problem_.process(b, children, stats_);
      ++stats_.boxes;
      ++n;
      // Pushed in reverse so the first child is processed first.
      for (auto it = children.rbegin(); it != children.rend(); ++it) stack_.push_back(*it);
    }
    return n;
  }

  /// Removes up to `count` boxes from the bottom of the stack (the largest, oldest ones)
  /// and returns them, for another worker.
  std::vector<BoxType> take_bottom(std::size_t count) {
    count = std::min(count, stack_.size());
    std::vector<BoxType> out(stack_.begin(), stack_.begin() + count);
    stack_.erase(stack_.begin(), stack_.begin() + count);
    return out;
  }

  /// All pending boxes (for checkpoints), bottom first.
  const std::vector<BoxType>& pending_boxes() const { return stack_; }

 private:
  Problem& problem_;
  std::vector<BoxType> stack_;
  SearchStats stats_;
};

}  // namespace thom
