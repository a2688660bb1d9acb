// Systems over the parameter sub-boxes of a cell, for the continuation searches
// (src/DESIGN.md §Continuation, "Sub-cell systems").
//
// A continuation box carries a parameter sub-box of its cell. The cell's systems read on
// it (OnSubBox) shrink the first-order terms of their coefficients with the sub-box but
// keep the cell's remainder, which grows with the square of the cell's width: on a wide
// cell the regularity tests stall at the precision however small the sub-box. Systems
// built over the sub-box itself have a remainder of the sub-box's width squared. They
// are built once a sub-box is at most half the cell (area of the swept parameters) and
// kept for the boxes that share it (bisection makes the sub-boxes dyadic, so few are
// distinct), the least recently used dropped first. Which systems a box reads
// depends on the box alone, so results do not depend on the cache.
#pragma once

#include <array>
#include <list>
#include <map>
#include <memory>

#include "search/case_systems.hpp"
#include "search/joint_domain.hpp"
#include "search/swept.hpp"

namespace thom {

/// What a continuation search reads on one box: systems valid for every parameter of
/// the box (read on its sub-box with OnSubBox, Deviations), the cell's singular-set cover
/// (it encloses {σ = 0} for every parameter of the cell, so of the sub-box) and domain.
struct CellSystems {
  const ParameterSystems& systems;  // the sub-box's own (ball, readings), or the cell's
  const SingularCover& cover;
  const JointDomain& domain;
  const CuspSystem& cusp() const { return systems.cusp(); }
};

class SubCellSystems {
 public:
  /// The systems of the whole cell (kept by reference) and the parameters that are
  /// coordinates of the continuation boxes.
  SubCellSystems(const CaseSystems& cell, const JointDomain& domain, const Swept& swept);
  /// The systems for the parameter sub-box `p` of the cell; valid until the next call.
  CellSystems at(const Parameters& p);
  ~SubCellSystems();
  SubCellSystems(const SubCellSystems&) = delete;
  SubCellSystems& operator=(const SubCellSystems&) = delete;
  /// A sub-box at most this share of the cell gets systems of its own.
  static constexpr double kOwnSystems = 0.5;
  /// Sub-boxes kept by all the cells of a process together at most (about 90 KB each);
  /// past it the least recently used is dropped (a cache: results do not change). A
  /// cell 0.19 wide of the chart reads about 6,500 distinct sub-boxes (src/DESIGN.md
  /// §Continuation).
  static std::size_t kept_at_most;
  /// Sub-boxes kept now, and built so far, by the whole process.
  static std::size_t kept();
  static std::size_t built();

 private:
  using Key = std::array<double, 2 * kSwept>;  // a sub-box: its swept parameters' bounds
  using UseOrder = std::list<std::pair<SubCellSystems*, Key>>;
  /// The sub-boxes of every SubCellSystems of the process, most recently used first (no
  /// threads share them: each rank is one process, one thread).
  static UseOrder& use_order();
  struct Kept {
    std::unique_ptr<ParameterSystems> systems;
    UseOrder::iterator use;  // its place in the use order
  };
  const CaseSystems& cell_;
  const JointDomain& domain_;
  const Swept swept_;
  std::map<Key, Kept> kept_;
};

}  // namespace thom
