// Counters of one branch-and-bound search.
#pragma once

#include <cstdint>

namespace thom {

struct SearchStats {
  std::uint64_t boxes = 0;          // boxes processed
  std::uint64_t newton_calls = 0;   // interval Newton operator applications
  std::uint64_t bisections = 0;
  std::uint64_t excluded = 0;       // boxes proved root-free
  std::uint64_t solutions = 0;      // boxes proved to hold a unique root
  std::uint64_t indeterminate = 0;  // boxes left at the precision without conclusion

  SearchStats& operator+=(const SearchStats& o) {
    boxes += o.boxes;
    newton_calls += o.newton_calls;
    bisections += o.bisections;
    excluded += o.excluded;
    solutions += o.solutions;
    indeterminate += o.indeterminate;
    return *this;
  }
};

}  // namespace thom
