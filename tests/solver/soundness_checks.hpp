// The checks every solver test makes on thom's report, against the oracle: each
// certified box holds the oracle's root (MPFR Newton from the box midpoint lands inside
// it), the images too, and thom's roots and the oracle's are in one-to-one
// correspondence.
#pragma once

#include <vector>

#include "census.hpp"
#include "search/resolve.hpp"

namespace thom_test {

/// Every cusp box of `r` holds the oracle's cusp started from its midpoint (in `tight`,
/// hence in `unique`), with its image in `workspace`; and each of `expected` lies in
/// exactly one cusp box. Failures are reported through GoogleTest.
void check_cusps(const thom::CaseReport& r, const reference::Design& d,
                 const std::vector<reference::JointPoint>& expected, const std::string& label);

/// The same for nodes: the oracle's node pair (Newton on system (3) from the midpoints
/// of `first`, `second`) lies in the two boxes, its image in `workspace`; each expected
/// pair lies in exactly one node record (either order).
void check_nodes(const thom::CaseReport& r, const reference::Design& d,
                 const std::vector<std::pair<reference::JointPoint, reference::JointPoint>>& expected,
                 const std::string& label);

/// The oracle census's roots, in the shape the checks take.
std::vector<reference::JointPoint> cusp_points(const reference::Census& c);
std::vector<std::pair<reference::JointPoint, reference::JointPoint>> node_pairs(
    const reference::Census& c);

}  // namespace thom_test
