// A guaranteed covering of the singular set {σ = 0} of the torus by a quadtree: a cell is
// kept when σ may vanish on it, down to leaves of a given size. Each node also holds the
// hull of the images f(cell) of its kept leaves. So for any joint box B:
//   - if no kept leaf meets B, B holds no singular point;
//   - f(S ∩ B) lies in the hull of the images of the kept nodes that meet B,
// which is far tighter than f(B) when B is large. Both node searches use it as their
// first test, and its leaves are the /singular_set of the output. src/DESIGN.md
// §Singular-set cover.
#pragma once

#include <optional>
#include <vector>

#include "arith/box.hpp"
#include "systems/map_readings.hpp"

namespace thom {

class SingularCover {
 public:
  /// Leaves of side 2π / 2^depth. With `whole_singular_set` the cover is of
  /// {det Df = 0}, internal-motion lines included (the output's /singular_set); without,
  /// of {σ = 0} only (the node searches: nodes lie on σ = 0).
  SingularCover(const MapReadings& map, int depth, bool whole_singular_set = false);

  struct Query {
    bool touches = false;  // some kept cell meets the box
    Box<2> image;          // valid when touches: encloses f(S ∩ box)
  };
  /// For a box of any lift of the torus (angles taken modulo 2π). Nodes inside the box,
  /// or no larger than a quarter of it, are used whole (a superset: still an enclosure).
  Query query(const Box<2>& box) const;

  /// The kept leaves and their images.
  std::vector<Box<2>> leaves() const;
  std::vector<Box<2>> leaf_images() const;
  double leaf_size() const { return leaf_size_; }

 private:
  struct Node {
    Box<2> cell;
    Box<2> image;  // hull of the images of the kept leaves below
    int child = -1;  // index of the first of 4 children, -1 for a leaf
  };
  int build(const MapReadings& map, const Box<2>& cell, int level, int depth, bool whole);
  void collect(int node, const Box<2>& box, double min_size, Query& q) const;

  std::vector<Node> nodes_;
  int root_ = -1;
  double leaf_size_;
};

/// Boxes of side at most `precision` (at least 2π/2^14) covering the singular set of
/// the torus: outside them det Df ≠ 0 is proved. The output's /singular_set.
std::vector<Box<2>> singular_set_boxes(const MapReadings& map, double precision);

}  // namespace thom
