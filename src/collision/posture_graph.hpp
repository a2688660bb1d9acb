// The free boxes of the paving with a proved sign of det Df, joined when they share a
// face (a piece of positive measure of their common boundary; across ±π when the domain
// covers a whole turn of that joint). Two joint points in boxes of one connected
// component are joined by a path inside the component's boxes: collision-free and with
// det Df of one sign, so without meeting a singularity. The components are the
// collision-free aspects (inner approximations).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "collision/paving_box.hpp"

namespace thom {

struct ComponentInfo {
  std::int8_t det_sign = 0;
  std::uint64_t boxes = 0;
  double measure = 0.0;  // summed volume of its boxes (rad² or rad³)
};

/// Locates points in a set of boxes (a uniform grid of cells over the domain).
class BoxIndex {
 public:
  /// `axes`: the coordinates that matter (1, 2 for a 2-D paving; 0, 1, 2 for 3-D).
  BoxIndex(const std::vector<Box<3>>& boxes, const Box<3>& domain, int first_axis);
  /// Boxes that contain the point (angles reduced into the domain modulo 2π when
  /// `wraps`); most one, two or four on shared faces or corners.
  std::vector<int> containing(const std::array<double, 3>& p, const std::array<bool, 3>& wraps) const;
  /// A box that contains the whole box b (its lift into the domain), or −1.
  int enclosing(const Box<3>& b, const std::array<bool, 3>& wraps) const;

 private:
  int cell(int axis, double v) const;
  const std::vector<Box<3>>& boxes_;
  Box<3> domain_;
  int first_axis_;
  int n_;
  std::vector<std::vector<int>> cells_;
};

class PostureGraph {
 public:
  /// `free`: the free boxes, sorted; dimension 2 (θ1 ignored) or 3.
  PostureGraph(const std::vector<PavingBox>& free, int dimension, const std::array<bool, 3>& wraps,
               const Box<3>& domain);

  /// Component of free box i, −1 when its det sign is not proved.
  int component(int i) const { return component_[i]; }
  const std::vector<std::int32_t>& components_of_boxes() const { return component_; }
  const std::vector<ComponentInfo>& components() const { return info_; }
  const std::vector<std::vector<int>>& neighbours() const { return adjacent_; }
  /// A shortest chain of boxes from `from` to `to` (both in one component), ends included.
  std::vector<int> chain(int from, int to) const;
  const BoxIndex& index() const { return index_; }
  const std::vector<Box<3>>& boxes() const { return boxes_; }

 private:
  std::vector<Box<3>> boxes_;
  std::vector<std::int32_t> component_;
  std::vector<ComponentInfo> info_;
  std::vector<std::vector<int>> adjacent_;
  BoxIndex index_;
};

/// For the boxes of a paving (disjoint interiors) marked in `keep`: the pairs that share a
/// piece of face of positive measure, or with `closed`, that meet at all (corners too);
/// across the ends of an axis that wraps. Adjacency lists, sorted.
std::vector<std::vector<int>> box_contacts(const std::vector<Box<3>>& boxes, const std::vector<char>& keep,
                                           int first_axis, const std::array<bool, 3>& wraps, const Box<3>& domain,
                                           bool closed);

/// a and b share a piece of face of positive measure (in the axes from `first_axis`),
/// directly or across the ends of a domain axis that wraps.
bool share_face(const Box<3>& a, const Box<3>& b, int first_axis, const std::array<bool, 3>& wraps,
                const Box<3>& domain);

}  // namespace thom
